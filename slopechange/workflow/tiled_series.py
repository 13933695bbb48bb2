"""Change Series on surveys larger than the memory limit, tile by tile, with the numbers of
the in-memory series (:func:`.series.run_series`; issue 10).

Pass 1 measures each period with :func:`.steps.run_normal_distance` straight into its
``.copc.laz`` and reads the distances inside the stable areas back from it tile by tile
(:func:`.tiled_zones.stable_distances_tiled`): the same values in the same order as the
in-memory run, so :func:`.series.period_lods` gives the same levels of detection. Pass 2
finds each period's zones with :func:`.tiled_zones.zones_in_tiles` on the bias-corrected
distances, keeping every zone's points (their coordinates and distances: 32 bytes per
zone point of every period) for following the zones across periods. No survey is ever
whole in memory. The period clouds carry every Normal Distance (and Morphometry)
attribute, so both passes read them in tiles planned for :data:`PERIOD_BYTES_PER_POINT`.
With REGISTER, each later survey is first registered onto the first one tile by tile
(:mod:`.tiled_registration`) into a temporary ``.copc.laz`` in the scratch folder, removed
at the end; its registration error enters the periods' REGISTRATION_ERROR as in memory.
"""

from __future__ import annotations

import contextlib
import datetime
import os
from dataclasses import dataclass
from typing import Callable

from ..engine import Period, Progress
from ..i18n import tr
from ..io.atomic import current_transaction
from .change import DISTANCE_BYTES_PER_POINT
from .lod import StableAreas
from .log import Log
from .registration import moved_metadata
from .series import (
    MEASURE_PROGRESS,
    ZONES_PROGRESS,
    SeriesResult,
    add_period_zones,
    announce_period,
    check_distance_field,
    follow_zones,
    period_distance_settings,
    period_lods,
    period_metadata,
    period_progress,
    series_periods,
)
from .settings import SeriesSettings
from .steps import Outputs, run_normal_distance
from .survey import Survey, check_same_crs
from .tiled import TiledSettings, TiledSummary
from .tiled_registration import coregister_tiled, write_moved_tiled
from .tiled_zones import stable_distances_tiled, zones_in_tiles

#: what a task is taken to hold per point of a period cloud read with every dimension:
#: measured ~370 bytes (3 M points read in one tile), more than the 200 of a bare distance
#: cloud (tiled_zones.ZONES_BYTES_PER_POINT); so pass 2 plans its tiles as pass 1 does
PERIOD_BYTES_PER_POINT = DISTANCE_BYTES_PER_POINT


@dataclass
class TiledSeriesIO:
    """The callbacks of :func:`run_series_tiled`: ``header(path, label) -> Survey`` a
    survey from its file's headers (no point read); ``period_path(period) -> str`` where
    a period's distances are written (a ``.copc.laz`` or ``.vpc``); ``written(path) ->
    str`` where that output is until the run's outputs are committed;
    ``stable_areas(survey)`` the stable polygons in its CRS; ``temp_folder`` a folder for
    the temporary tiles (shared with the workers on a Dask cluster)."""

    header: Callable[[str, str], Survey]
    period_path: Callable[[Period], str]
    written: Callable[[str], str]
    stable_areas: Callable[[Survey], StableAreas | None]
    temp_folder: str


def run_series_tiled(
    paths: list[str],
    dates: list[datetime.date],
    settings: SeriesSettings,
    tiled: TiledSettings,
    io: TiledSeriesIO,
    log: Log,
    progress: Progress,
) -> tuple[SeriesResult, TiledSummary]:
    """The whole series tile by tile (see the module's docstring): the result of
    :func:`.series.run_series` (its ``surveys`` the period clouds' headers) and the
    summary of the period measured in the most tiles."""
    series = series_periods(paths, dates, settings.mode, log)
    with _surveys(series, settings, tiled, io, log, progress) as survey:
        return _run_series(series, settings, tiled, io, survey, log, progress)


@contextlib.contextmanager
def _surveys(series, settings, tiled, io, log, progress):
    """Yield ``survey(index, label) -> Survey``: the header of the series' survey
    ``index``, registered onto the first survey (tile by tile, into the scratch folder)
    when REGISTER is on; the registered files are removed at the end."""
    registered = {}

    def survey(index, label):
        path = series.paths[index]
        if settings.registration is None or index == 0:
            return io.header(path, label)
        if path not in registered:
            registered[path] = _registered(series, index, settings, tiled, io, log, progress)
        return io.header(io.written(registered[path]), label)

    if settings.registration is not None:
        series.registration_errors[series.paths[0]] = 0.0
    try:
        yield survey
    finally:
        transaction = current_transaction()
        for path in registered.values():
            if transaction is not None:
                transaction.discard(path)
            with contextlib.suppress(OSError):
                os.remove(path)


def _registered(series, index, settings, tiled, io, log, progress) -> str:
    """Register the series' survey ``index`` onto the first one tile by tile, into a
    temporary ``.copc.laz``: its path (its registration error kept in the series)."""
    path = series.paths[index]
    first, survey = io.header(series.paths[0], "reference"), io.header(path, "compared")
    log.info(tr("Registering {path} onto the reference").format(path=path))
    result = coregister_tiled(
        first,
        survey,
        io.stable_areas(survey),
        settings.registration,
        tiled,
        io.temp_folder,
        log,
        Progress(None, progress.canceled),
    )
    series.registration_errors[path] = result.fit.registration_error
    moved = os.path.join(io.temp_folder, f"registered_{index}.copc.laz")
    metadata = moved_metadata(survey.cloud, series.paths[0], settings.registration, result.fit)
    write_moved_tiled(
        survey, result.matrix_file, moved, metadata, tiled, Progress(None, progress.canceled)
    )
    return moved


def _run_series(series, settings, tiled, io, survey, log, progress):
    """The two passes of :func:`run_series_tiled` on the surveys ``survey`` gives."""
    outputs, stable_values, summaries = [], [], []
    for number, period in enumerate(series.periods):
        step = period_progress(progress, MEASURE_PROGRESS, number, len(series.periods))
        announce_period(period, series.paths, log)
        reference, compared = (
            survey(index, label)
            for index, label in ((period.reference, "reference"), (period.compared, "compared"))
        )
        check_same_crs(reference, compared)
        path = io.period_path(period)
        distance = period_distance_settings(
            settings,
            series.registration_errors,
            series.paths[period.reference],
            series.paths[period.compared],
        )
        metadata = period_metadata(period, series.paths, distance)
        summary = run_normal_distance(
            reference, compared, distance, tiled, Outputs(path), log, step.sub(0, 0.8), metadata
        ).summary
        output = io.header(io.written(path), "period")
        check_distance_field(settings.lod.field, output.cloud.attributes)
        values, stable, _ = stable_distances_tiled(
            output,
            io.stable_areas(output),
            settings.lod,
            tiled,
            io.temp_folder,
            step.sub(0.8, 1),
            PERIOD_BYTES_PER_POINT,
        )
        outputs.append(output)
        summaries.append(summary)
        stable_values.append((values, stable))
    lod_results = period_lods(series, stable_values, settings, log)
    series.lods = [result.lod for result in lod_results]
    points = []
    for number, (period, output, lod) in enumerate(zip(series.periods, outputs, lod_results)):
        step = period_progress(progress, ZONES_PROGRESS, number, len(series.periods))
        with zones_in_tiles(
            output,
            lod.lod,
            settings.lod.field,
            settings.zones,
            tiled,
            log,
            io.temp_folder,
            True,
            step,
            lod.bias,
            PERIOD_BYTES_PER_POINT,
        ) as run:
            zones, xyz = run.result.zones, run.result.zone_xyz
        add_period_zones(series, period, lod, zones, output, log)
        points.append([(zone.sign, xyz[zone.member_index]) for zone in zones])
    follow_zones(series, points, settings)
    return series, max(summaries, key=lambda summary: summary.tiles)

"""Change Series: a reference and later surveys, period by period, with THE SAME steps as
the single algorithms (Normal Distance, Level of Detection, Cluster Zones), zones followed
across periods, rates and alert levels.

The clouds come through callbacks, so that the loop runs without QGIS (a script, a Dask
worker): ``load(path, label, progress) -> Survey`` reads a survey; ``write_period(period,
survey, attributes, metadata, progress) -> handle`` writes a period's distances and
``read_period(handle, progress) -> Survey`` reads them back for the zones (the zones are
found on the cloud as written, as Cluster Zones finds them on a Normal Distance output);
``stable_areas(survey) -> StableAreas | None`` gives the stable polygons in its CRS.
"""

from __future__ import annotations

import dataclasses
import datetime
import math
from dataclasses import dataclass, field
from typing import Callable

from ..engine import (
    Period,
    Progress,
    Zone,
    epoch_order,
    evolution_rows,
    make_periods,
    track_zones,
)
from ..errors import InputError, ParameterError
from ..i18n import tr
from ..io import file_survey_date
from .change import measure_change
from .guard import engine_refusals
from .lod import (
    LodResult,
    StableAreas,
    StablePoints,
    compute_lod,
    distance_values,
    pooled_lod,
    stable_points,
)
from .log import Log
from .registration import coregister
from .settings import SeriesSettings
from .survey import Survey
from .zones import find_zones

#: the evolution table's fields and kinds, in order (engine.series.evolution_rows); each
#: name says its unit (m, m2, m3, days, m_per_day, mm_per_h) so that the header row of
#: evolution.csv does, in names QGIS's delimited-text provider and spreadsheets take as they are
EVOLUTION_FIELDS = {
    "track_id": "int",
    "period": "string",
    "start_date": "string",
    "end_date": "string",
    "days": "int",
    "zone_id": "int",
    "sign": "int",
    "n_points": "int",
    "area_m2": "double",
    "mean_dist_m": "double",
    "volume_m3": "double",
    "rate_m_per_day": "double",
    "rate_mm_per_h": "double",
    "cumulative_dist_m": "double",
    "interval_days": "int",
    "interval_change_m": "double",
    "interval_rate_mm_per_h": "double",
    "alert": "string",
    "lod_m": "double",
}

#: fields the zones layer of a series has before the usual zone fields
PERIOD_FIELDS = {
    "period": "string",
    "track_id": "int",
    "start_date": "string",
    "end_date": "string",
}


@dataclass
class SeriesIO:
    """The callbacks of :func:`run_series` (see the module's docstring)."""

    load: Callable[[str, str, Progress], Survey]
    write_period: Callable
    read_period: Callable[[object, Progress], Survey]
    stable_areas: Callable[[Survey], StableAreas | None]


@dataclass
class SeriesResult:
    """The surveys in date order, the periods, each period's LoD (m), zones and the survey
    they lie on, each zone's track, and the evolution table's rows."""

    paths: list[str]
    dates: list[datetime.date]
    periods: list[Period]
    lods: list[float] = field(default_factory=list)
    zones: list[list[Zone]] = field(default_factory=list)
    surveys: list[Survey] = field(default_factory=list)
    track_ids: list[list[int]] = field(default_factory=list)
    rows: list[dict] = field(default_factory=list)
    registration_errors: dict[str, float] = field(default_factory=dict)  # m, per survey path

    @property
    def tracks(self) -> int:
        """How many zones were followed."""
        return max((max(ids) for ids in self.track_ids if ids), default=0)


def survey_dates(text: str, paths: list[str]) -> list[datetime.date]:
    """The survey date of each file: from ``text`` (YYYY-MM-DD, the reference first),
    else from the file's header."""
    text = (text or "").strip()
    if text:
        parts = [part for part in text.replace(";", ",").replace(" ", ",").split(",") if part]
        if len(parts) != len(paths):
            raise ParameterError(
                tr(
                    "DATES has {dates} dates but there are {surveys} surveys (the reference and "
                    "{later} later ones): give one date YYYY-MM-DD per survey, the reference "
                    "first."
                ).format(dates=len(parts), surveys=len(paths), later=len(paths) - 1)
            )
        try:
            return [datetime.date.fromisoformat(part) for part in parts]
        except ValueError:
            raise ParameterError(
                tr("The dates must be written YYYY-MM-DD (got '{text}').").format(text=text)
            ) from None
    dates = []
    for path in paths:
        date = file_survey_date(path)
        if date is None:
            raise InputError(
                tr(
                    "The survey {path} has no date in its header: give every survey's date in "
                    "DATES (YYYY-MM-DD, the reference first)."
                ).format(path=path)
            )
        dates.append(date)
    return dates


def series_periods(paths, dates, mode, log: Log) -> SeriesResult:
    """The surveys in date order (the reference must be the oldest) and their periods."""
    with engine_refusals():
        order = epoch_order(dates)
    if order[0] != 0:
        raise InputError(
            tr(
                "The survey {path} ({date}) is older than the reference {reference} "
                "({reference_date}): the reference must be the first survey. Give the oldest "
                "survey as REFERENCE, or correct DATES."
            ).format(
                path=paths[order[0]],
                date=dates[order[0]],
                reference=paths[0],
                reference_date=dates[0],
            )
        )
    if order != sorted(order):
        log.info(tr("The later surveys were not in date order; they are taken in date order."))
    paths = [paths[index] for index in order]
    dates = [dates[index] for index in order]
    periods = make_periods(dates, mode)
    listed = "; ".join(
        tr("{period} {start} → {end} ({days} days)").format(
            period=p.label, start=p.start, end=p.end, days=p.days
        )
        for p in periods
    )
    log.info(tr("{count} periods: {periods}").format(count=len(periods), periods=listed))
    return SeriesResult(paths, dates, periods)


def period_attributes(period: Period, track: int) -> dict:
    """The period fields of a zone of ``period`` followed as ``track``."""
    return {
        "period": period.label,
        "track_id": track,
        "start_date": period.start.isoformat(),
        "end_date": period.end.isoformat(),
    }


def run_series(
    paths: list[str],
    dates: list[datetime.date],
    settings: SeriesSettings,
    io: SeriesIO,
    log: Log,
    progress: Progress,
) -> SeriesResult:
    """The whole series: distances of every period (pass 1), the levels of detection,
    then the zones of every period followed across periods (pass 2)."""
    series = series_periods(paths, dates, settings.mode, log)
    stable_of = _StableIndex(io.stable_areas, settings)
    first = io.load(series.paths[0], "reference", progress.sub(0.0, 0.05))
    stable_of(series.paths[0], first)  # stable areas that miss the surveys stop at once
    load = io.load
    if settings.registration is not None:
        series.registration_errors[series.paths[0]] = 0.0
        load = _registering(io, first, settings, series.registration_errors, log)
    handles, stable_values = _measure_periods(
        series, first, settings, load, io, stable_of, log, progress
    )
    lod_results = period_lods(series, stable_values, settings, log)
    series.lods = [result.lod for result in lod_results]
    _zones_of_periods(series, handles, lod_results, settings, io, log, progress)
    return series


class _StableIndex:
    """The stable points of each reference survey, computed once per reference."""

    def __init__(self, areas_of, settings: SeriesSettings):
        self.areas_of, self.settings, self.cache = areas_of, settings, {}

    def __call__(self, path: str, survey: Survey) -> StablePoints:
        if path not in self.cache:
            areas = self.areas_of(survey)
            self.cache[path] = stable_points(survey, areas, self.settings.lod, None)
        return self.cache[path]


def _registering(io, first, settings, errors, log):
    """A ``load`` that registers each later survey onto ``first`` on its stable areas (the
    Co-registration step), keeping its registration error (m) in ``errors`` by path."""

    def load(path, label, progress):
        survey = io.load(path, label, progress.sub(0.0, 0.3))
        log.info(tr("Registering {path} onto the reference").format(path=path))
        result = coregister(
            first, survey, io.stable_areas(survey), settings.registration, log, progress.sub(0.3, 1)
        )
        errors[path] = result.fit.registration_error
        return result.moved

    return load


def period_distance_settings(settings, errors, reference, compared):
    """The Normal Distance settings of a period: with registration, the registration
    error is that of both surveys of the period combined (sqrt(e_ref² + e_comp²))."""
    if settings.registration is None:
        return settings.distance
    error = math.hypot(errors[reference], errors[compared])
    return dataclasses.replace(settings.distance, registration_error=error)


def _measure_periods(series, first, settings, load, io, stable_of, log, progress):
    """Pass 1: the normal distances of every period, written, and their stable distances
    (the later surveys read by ``load``, registered or not)."""
    paths, periods, field_name = series.paths, series.periods, settings.lod.field
    clouds = {paths[0]: first}
    handles, stable_values = [], []
    for number, period in enumerate(periods):
        step = period_progress(progress, MEASURE_PROGRESS, number, len(periods))
        announce_period(period, paths, log)
        reference = _cached(clouds, paths[period.reference], "reference", load, step.sub(0.0, 0.1))
        compared = _cached(clouds, paths[period.compared], "compared", load, step.sub(0.1, 0.2))
        distance = period_distance_settings(
            settings, series.registration_errors, paths[period.reference], paths[period.compared]
        )
        attributes = measure_change(reference, compared, distance, log, step.sub(0.2, 0.85))
        metadata = period_metadata(period, paths, distance)
        handles.append(io.write_period(period, reference, attributes, metadata, step.sub(0.85, 1)))
        stable = stable_of(paths[period.reference], reference)
        check_distance_field(field_name, attributes)
        stable_values.append((attributes[field_name].astype(float), stable))
        # keep in memory only the cloud the next period reads again
        kept = period.reference if settings.mode == "previous" else period.compared
        clouds.pop(paths[kept], None)
    return handles, stable_values


def _cached(clouds, path, label, load, progress) -> Survey:
    """The survey at ``path``, read once by ``load`` and kept in ``clouds``."""
    if path not in clouds:
        clouds[path] = load(path, label, progress)
    return clouds[path]


#: the share of the progress bar each pass of a series takes (start, end)
MEASURE_PROGRESS, ZONES_PROGRESS = (0.05, 0.65), (0.65, 0.9)


def period_progress(progress: Progress, part: tuple, number: int, count: int) -> Progress:
    """The progress of period ``number`` of ``count`` in the ``part`` (start, end) of a pass."""
    start, end = part
    width = (end - start) / count
    return progress.sub(start + width * number, start + width * (number + 1))


def announce_period(period: Period, paths: list[str], log: Log) -> None:
    """Log which surveys a period compares."""
    log.info(
        tr("Period {period}: {reference} → {compared}").format(
            period=period.label,
            reference=paths[period.reference],
            compared=paths[period.compared],
        )
    )


def period_metadata(period: Period, paths: list[str], distance) -> dict:
    """The metadata of a period's distances cloud (a Normal Distance output's, with the
    period)."""
    return {
        "algorithm": "normaldistance",
        "compared": paths[period.compared],
        "period": period.label,
        **distance.metadata(),
    }


def check_distance_field(name: str, attributes) -> None:
    """Refuse a level-of-detection field that the period clouds (``attributes``: their
    attribute names) do not have."""
    if name not in attributes:
        raise ParameterError(
            tr(
                "Normal Distance writes no attribute '{name}': choose avg_distance or distance."
            ).format(name=name)
        )


def period_lods(series, stable_values, settings, log) -> list[LodResult]:
    """One level of detection per period, or one of all periods' stable distances pooled
    (the same :func:`~.lod.compute_lod` as Level of Detection, so every option acts alike)."""
    if settings.shared_lod:
        values = [values for values, _ in stable_values]
        result = pooled_lod(values, [stable for _, stable in stable_values], settings.lod, log)
        return [result] * len(series.periods)
    results = []
    for period, (values, stable) in zip(series.periods, stable_values):
        log.info(tr("Level of detection of period {period}").format(period=period.label))
        results.append(compute_lod(values, stable, settings.lod, log))
    return results


def _zones_of_periods(series, handles, lod_results, settings, io, log, progress):
    """Pass 2: the zones of every period (bias-corrected as Level of Detection's output),
    followed across periods, and the evolution table."""
    periods, points = series.periods, []
    for number, (period, handle, lod) in enumerate(zip(periods, handles, lod_results)):
        step = period_progress(progress, ZONES_PROGRESS, number, len(periods))
        survey = io.read_period(handle, step.sub(0.0, 0.3))
        values = lod.corrected(distance_values(survey, settings.lod.field))
        result = find_zones(
            survey, values, lod.lod, settings.lod.field, settings.zones, log, step.sub(0.3, 1.0)
        )
        add_period_zones(series, period, lod, result.zones, survey, log)
        points.append([(zone.sign, survey.xyz_metres[zone.member_index]) for zone in result.zones])
    follow_zones(series, points, settings)


def add_period_zones(series, period, lod: LodResult, zones: list[Zone], survey, log) -> None:
    """Keep a period's zones and the survey they lie on in ``series``, and log them."""
    log.info(
        tr("Period {period}: LoD {lod:.3f} m, {zones} zones").format(
            period=period.label, lod=lod.lod, zones=len(zones)
        )
    )
    series.zones.append(zones)
    series.surveys.append(survey)


def follow_zones(series: SeriesResult, points: list, settings: SeriesSettings) -> None:
    """Follow the zones across the periods (``points``: each period's zones as (sign, their
    points in m)) and fill the evolution table."""
    periods = series.periods
    tolerance = 2.0 * settings.distance.base_half_side
    series.track_ids = track_zones(points, tolerance)
    series.rows = evolution_rows(
        periods,
        series.zones,
        series.track_ids,
        series.lods,
        settings.mode,
        settings.pre_alarm,
        settings.alarm,
    )

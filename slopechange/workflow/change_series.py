"""The Change Series entry (thesis 5.1): the method's steps over a reference and later
surveys, planned like every step — surveys that fit the memory budget are read whole, one
period after the other (:func:`.series.run_series`), larger ones tile by tile
(:func:`.tiled_series.run_series_tiled`, whose periods are measured by
:func:`.steps.run_normal_distance`)."""

from __future__ import annotations

import datetime
import os
from dataclasses import dataclass
from typing import Callable

from ..engine import Progress
from ..io import write_point_cloud
from ..io.atomic import temporary_folder
from ..io.regions import cloud_extent, empty_cloud
from .change import DISTANCE_BYTES_PER_POINT
from .log import Log
from .series import SeriesIO, SeriesResult, run_series
from .settings import SeriesSettings
from .survey import make_survey, open_survey
from .tiled import TiledSettings, log_plan, log_tiles, needs_tiles
from .tiled_series import TiledSeriesIO, run_series_tiled


@dataclass(frozen=True)
class SeriesFiles:
    """Where a Change Series reads and writes: ``crs_of(cloud)`` the :class:`.survey.Crs`
    of a survey's cloud (None: unknown); ``folder`` the folder of the period clouds
    (``distances_<period>.copc.laz``); ``written(path)`` where an output is until the
    run's outputs are committed; ``stable_areas(survey)`` the stable polygons in the
    survey's CRS."""

    crs_of: Callable
    folder: str
    written: Callable[[str], str]
    stable_areas: Callable

    def period_path(self, label: str) -> str:
        """The file of the period ``label``'s distances."""
        return os.path.join(self.folder, f"distances_{label}.copc.laz")


def run_change_series(
    paths: list[str],
    dates: list[datetime.date],
    settings: SeriesSettings,
    run: TiledSettings,
    files: SeriesFiles,
    log: Log,
    progress: Progress | None = None,
) -> SeriesResult:
    """Change Series (thesis 5.1): a reference and later surveys (``paths``, surveyed on
    ``dates``), each period's distances and zones under one level of detection (per
    period or pooled), zones followed across periods with their rates (m/day) and alert
    levels; optionally each later survey registered onto the reference first."""
    progress = Progress.optional(progress)
    points = max(cloud_extent(path).point_count for path in paths)
    if not needs_tiles(points, DISTANCE_BYTES_PER_POINT, run):
        return run_series(paths, dates, settings, _series_io(files, log), log, progress)
    log_plan(points, run, log)
    with temporary_folder(files.period_path("tiles")) as scratch:
        io = TiledSeriesIO(
            lambda path, label: _header_survey(path, label, files, log),
            lambda period: files.period_path(period.label),
            files.written,
            files.stable_areas,
            scratch,
        )
        series, summary = run_series_tiled(paths, dates, settings, run, io, log, progress)
    log_tiles(summary, log)
    return series


def _header_survey(path: str, label: str, files: SeriesFiles, log: Log):
    """The survey ``path`` from its headers only (no point read), in its CRS."""
    cloud = empty_cloud(path)
    return make_survey(cloud, files.crs_of(cloud), label, log)


def _series_io(files: SeriesFiles, log: Log) -> SeriesIO:
    """The callbacks of a series whose surveys are each one tile: surveys read whole,
    period clouds written into the folder and read back from where they were written."""

    def load(path, label, progress):
        return open_survey(path, files.crs_of, label, log, progress)

    def write_period(period, survey, attributes, metadata, progress):
        path = files.period_path(period.label)
        write_point_cloud(
            path,
            survey.cloud,
            attributes,
            metadata=metadata,
            crs_wkt=survey.crs_wkt,
            progress=progress,
        )
        return path

    def read_period(path, progress):
        return load(files.written(path), "period", progress)

    return SeriesIO(load, write_period, read_period, files.stable_areas)

"""Cleaning a survey before comparison (thesis 2, 5.1.2: vegetation and outliers removed):
chosen LAS classes and returns kept, exclusion polygons, statistical outliers and isolated
points removed (engine.cleaning), distances in metres."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..engine.cleaning import CleaningResult, Reason, clean
from ..engine.cleaning import CleaningSettings as EngineSettings
from ..engine.progress import Progress
from ..errors import InputError, ParameterError
from ..i18n import tr, translatable
from ..io import PointCloud
from .guard import engine_refusals
from .lod import StableAreas, stable_points
from .log import Log
from .settings import CleaningSettings, LodSettings
from .survey import Survey
from .tiled import subset

#: the words of each removal reason (log, report, help; translated where shown); the
#: ``reason`` attribute holds the code
REASON_NAMES = {
    Reason.KEPT: translatable("kept"),
    Reason.CLASSIFICATION: translatable("classification not kept"),
    Reason.RETURN: translatable("return not kept"),
    Reason.EXCLUDED_AREA: translatable("inside an exclusion area"),
    Reason.STATISTICAL_OUTLIER: translatable("statistical outlier"),
    Reason.ISOLATED: translatable("isolated point"),
}


@dataclass
class Cleaned:
    """The engine's ``result`` (keep mask, reason per point, counts), the ``kept`` cloud and
    the ``removed`` cloud (its ``reason`` given apart, uint8)."""

    result: CleaningResult
    kept: PointCloud
    removed: PointCloud
    removed_reason: np.ndarray


def clean_survey(
    survey: Survey,
    settings: CleaningSettings,
    exclude_areas: StableAreas | None,
    log: Log,
    progress: Progress,
) -> Cleaned:
    """The points of ``survey`` kept by the filters of ``settings`` (engine.cleaning.clean)
    and those removed, with their reason; logs the counts per reason."""
    cloud = survey.cloud
    classification, returns = check_dimensions(cloud, settings)
    exclude = None
    if exclude_areas is not None:
        exclude = stable_points(
            survey, exclude_areas, LodSettings(), progress.sub(0.0, 0.05)
        ).inside
    with engine_refusals():
        result = clean(
            survey.xyz_metres,
            engine_settings(settings),
            classification,
            returns,
            exclude,
            progress.sub(0.05, 1.0),
        )
    log_counts(result.counts, cloud.source, log)
    removed = ~result.keep
    return Cleaned(
        result, subset(cloud, result.keep), subset(cloud, removed), result.reason[removed]
    )


def check_neighbour_counts(settings: CleaningSettings, point_count: int) -> None:
    """Refuse a neighbour count (SOR's k, the isolated points' minimum) that is not below
    the survey's ``point_count``: every point needs that many other points."""
    for count, name in (
        (settings.sor_neighbours, tr("Statistical outlier removal's k")),
        (settings.min_neighbours, tr("The isolated points' minimum neighbours")),
    ):
        if count and count >= point_count:
            raise ParameterError(
                tr(
                    "{name} ({count:,}) is not less than the number of points of the survey "
                    "({points:,}): each point needs that many other points. Give a number "
                    "well below the point count (6 to 24 neighbours are usual)."
                ).format(name=name, count=count, points=point_count)
            )


def engine_settings(settings: CleaningSettings) -> EngineSettings:
    """The engine's settings for ``settings``."""
    return EngineSettings(
        classes=settings.classes,
        returns=settings.returns,
        outlier_neighbours=settings.sor_neighbours,
        outlier_std_ratio=settings.sor_std_ratio,
        isolated_neighbours=settings.min_neighbours,
        isolated_radius=settings.radius,
    )


def log_counts(counts: dict, source: str, log: Log) -> None:
    """Log the points kept and removed per reason (``counts`` by :class:`Reason`) of the
    cloud ``source``; refused when no point is kept."""
    total = sum(counts.values())
    if counts[Reason.KEPT] == 0:
        raise InputError(
            tr(
                "The filters remove all {count:,} points of {cloud}: keep more classes or "
                "returns, or loosen the outlier filters."
            ).format(count=total, cloud=source)
        )
    removed_counts = ", ".join(
        f"{counts[why]:,} {tr(REASON_NAMES[why])}" for why in Reason if why != Reason.KEPT
    )
    log.info(
        tr("Kept {kept:,} of {count:,} points; removed: {removed}").format(
            kept=counts[Reason.KEPT], count=total, removed=removed_counts
        )
    )


def check_dimensions(cloud: PointCloud, settings: CleaningSettings) -> tuple:
    """The classification and (return number, number of returns) of ``cloud`` the filters
    of ``settings`` need (None when off); refused when the cloud lacks one."""
    classification = _dimension(
        cloud, "classification", tr("keep chosen classes"), settings.classes
    )
    returns = None
    if settings.returns != "all":
        returns = tuple(
            _dimension(
                cloud, name, tr("keep the {returns} returns").format(returns=settings.returns), True
            )
            for name in ("return_number", "number_of_returns")
        )
    return classification, returns


def _dimension(cloud: PointCloud, name: str, purpose: str, wanted) -> np.ndarray | None:
    """The cloud's dimension ``name`` when ``wanted`` (None otherwise); refused when absent."""
    if wanted is None:
        return None
    if name not in cloud.attributes:
        raise InputError(
            tr(
                "The cloud {cloud} has no '{name}' dimension, needed to {purpose}: leave that "
                "filter off for this cloud."
            ).format(cloud=cloud.source, name=name, purpose=purpose)
        )
    return cloud.attributes[name]

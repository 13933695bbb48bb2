"""One entry per step of the method: what the QGIS algorithms, the Python API and a
script call. Each entry takes the surveys, the step's typed settings, the run's memory
budget and scheduler (:class:`.tiled.TiledSettings`), the outputs to write, a log and a
progress, and plans its own run (:func:`.tiled.run_step`): a cloud that fits the budget
is one tile, a larger one many tiles, on threads or on a Dask cluster — the same step
either way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..engine import Progress
from ..io import write_point_cloud
from .change import (
    DISTANCE_BYTES_PER_POINT,
    MORPHOMETRY_BYTES_PER_POINT,
    MORPHOMETRY_DTYPES,
    MorphometryStep,
    NormalDistanceStep,
    check_distance_inputs,
    check_overlap,
    check_planes,
)
from .cleaning import clean_survey
from .lod import (
    FlagStep,
    LodResult,
    StableAreas,
    distance_values,
    level_of_detection,
    lod_values,
)
from .log import Log
from .reports import (
    cleaning_report,
    distance_report,
    lod_report,
    morphometry_report,
    zones_report,
)
from .settings import CleaningSettings, DistanceSettings, LodSettings, NormalSettings, ZoneSettings
from .survey import Survey
from .tiled import (
    TiledSettings,
    TiledSummary,
    fits_one_tile,
    load_survey,
    log_plan,
    log_tiles,
    run_step,
    scratch_folder,
    survey_points,
)
from .tiled_cleaning import clean_tiled, cleaning_bytes_per_point
from .tiled_zones import ZONES_BYTES_PER_POINT, level_of_detection_tiled, zones_in_tiles
from .zones import find_zones, zone_totals


@dataclass(frozen=True)
class Outputs:
    """What a step writes: ``cloud``, the output point cloud (any format: .copc.laz,
    .las, .laz, text, .vpc; None: kept in memory only, for a cloud that fits the budget)
    and ``report``, the HTML report (None: none); Clean Cloud's ``removed``, the cloud of
    the points it removed (None: not written)."""

    cloud: str | None = None
    report: str | None = None
    removed: str | None = None


@dataclass
class DistanceRun:
    """A Normal Distance run: its :class:`.tiled.TiledSummary` and the counts it reports
    (points, no_data, significant, significant_m3c2, median distance in m)."""

    summary: TiledSummary
    counts: dict


def run_morphometry(
    survey: Survey,
    settings: NormalSettings,
    run: TiledSettings,
    outputs: Outputs,
    log: Log,
    progress: Progress | None = None,
) -> TiledSummary:
    """Morphometry (thesis 4.1.2.1) of every point of ``survey``: the SVD plane of its
    neighbours in a cube of half-side R — normal, azimuth, slope (°), roughness (m),
    density (points/m³), neighbours; refuses a cloud where no plane fits."""
    step = MorphometryStep.of(settings, survey)
    summary = run_step(
        step,
        [survey],
        [step.halo_m],
        outputs.cloud,
        MORPHOMETRY_DTYPES,
        {"algorithm": "morphometry", **settings.metadata()},
        run,
        MORPHOMETRY_BYTES_PER_POINT,
        log,
        progress,
        check=lambda done: check_planes(done.points, done.counts, settings, log),
    )
    if outputs.report:
        morphometry_report(survey.cloud.source, settings, summary.sample).write(outputs.report)
    return summary


def run_normal_distance(
    reference: Survey,
    compared: Survey,
    settings: DistanceSettings,
    run: TiledSettings,
    outputs: Outputs,
    log: Log,
    progress: Progress | None = None,
    metadata: dict | None = None,
) -> DistanceRun:
    """Normal Distance (thesis 4.1.2.2) of every reference point: the signed distance
    along its normal to the barycentre of the compared points in its prism (base half-side
    r, full length Za), its x/y/z components, its average over a cube of half-side Ra and
    its uncertainty (lod95, and M3C2's lod95_m3c2 for comparisons), in metres.
    ``metadata``: what the output stores (default: the step's name, the compared file and
    the settings)."""
    check_distance_inputs(reference, compared, settings)
    step = NormalDistanceStep.of(settings, reference, log)
    summary = run_step(
        step,
        [reference, compared],
        list(step.halos_m()),
        outputs.cloud,
        step.new_dtypes,
        metadata
        or {
            "algorithm": "normaldistance",
            "compared": compared.cloud.source,
            **settings.metadata(),
        },
        run,
        DISTANCE_BYTES_PER_POINT,
        log,
        progress,
        check=lambda done: check_overlap(reference, compared, done.points, done.counts["no_data"]),
    )
    distances = summary.sample.get("distance", np.zeros(0))
    finite = np.isfinite(distances).any()
    counts = {
        **summary.counts,
        "points": summary.points,
        "median": float(np.nanmedian(distances)) if finite else None,
    }
    if outputs.report:
        source = f"{reference.cloud.source} → {compared.cloud.source}"
        distance_report(source, settings, summary.sample).write(outputs.report)
    return DistanceRun(summary, counts)


@dataclass
class LodRun:
    """A Level of Detection run: the :class:`.lod.LodResult`, the distances of the stable
    points (m, file order) and the :class:`.tiled.TiledSummary` of its last pass."""

    result: LodResult
    stable_values: np.ndarray
    summary: TiledSummary


def run_level_of_detection(
    survey: Survey,
    areas: StableAreas | None,
    settings: LodSettings,
    run: TiledSettings,
    outputs: Outputs,
    log: Log,
    progress: Progress | None = None,
) -> LodRun:
    """Level of Detection (thesis 4.2) of a Normal Distance output: the threshold between
    real change and noise from the distances ``settings.field`` inside the stable
    ``areas`` (σ, 1.96σ or the 95th percentile of |d|, or the user's value), with
    statistics per polygon; ``outputs.cloud`` gets the distances (corrected when
    CORRECT_BIAS) flagged ``stable`` and ``significant``."""
    progress = Progress.optional(progress)
    points = survey_points(survey)
    if fits_one_tile(points, ZONES_BYTES_PER_POINT, run, outputs.cloud):
        survey = load_survey(survey, log, progress.sub(0, 0.3))
        values, stable, result = level_of_detection(
            survey, areas, settings, log, progress.sub(0.3, 0.6)
        )
        stable_values = values[stable.inside]
        summary = TiledSummary(survey.cloud.n, {}, 1, {})
    else:
        log_plan(points, run, log)
        lod_values(survey, settings, log)  # the header's dimensions: refused as in one tile
        with scratch_folder([outputs.cloud, outputs.report]) as folder:
            result, stable_values, summary = level_of_detection_tiled(
                survey, areas, settings, run, log, folder, progress.sub(0, 0.5)
            )
    if outputs.cloud:
        step = FlagStep(settings.field, areas.parts if areas is not None else [], result)
        summary = run_step(
            step,
            [survey],
            [0.0],
            outputs.cloud,
            step.new_dtypes,
            {
                **survey.cloud.metadata,
                "level_of_detection": result.lod,
                "lod_field": settings.field,
            },
            run,
            ZONES_BYTES_PER_POINT,
            log,
            progress.sub(0.6, 0.98),
            announced=True,
        )
    elif summary.tiles > 1:
        log_tiles(summary, log)
    if outputs.report:
        lod_report(survey.cloud.source, settings, result, stable_values).write(outputs.report)
    return LodRun(result, stable_values, summary)


@dataclass
class ZonesRun:
    """A Cluster Zones run: what the clustering found (``result.zones``; an
    :class:`..engine.ClusterResult` for one tile, a :class:`.tiled_zones.TiledZonesResult`
    for many), the totals per sign (areas m², volumes m³) and the tiles."""

    result: object
    totals: dict
    tiles: int


def run_cluster_zones(
    survey: Survey,
    lod: float,
    field: str,
    settings: ZoneSettings,
    run: TiledSettings,
    outputs: Outputs,
    log: Log,
    progress: Progress | None = None,
    on_zone=None,
) -> ZonesRun:
    """Cluster Zones (thesis 4.3): the points whose distance ``field`` exceeds ±``lod``
    grouped into negative and positive zones, each with its best-fit plane, true area,
    map area and volume; ``on_zone(zone)`` gets each zone as soon as it is described
    (to write the zones layer), ``outputs.cloud`` every point's ``zone_id`` (0: none)."""
    progress = Progress.optional(progress)
    on_zone = on_zone or (lambda zone: None)
    settings_metadata = {**settings.metadata(), "field": field, "lod": lod}
    metadata = {**survey.cloud.metadata, "cluster_zones": settings_metadata}
    points = survey_points(survey)
    if fits_one_tile(points, ZONES_BYTES_PER_POINT, run, outputs.cloud):
        survey = load_survey(survey, log, progress.sub(0, 0.2))
        values = distance_values(survey, field)
        result = find_zones(survey, values, lod, field, settings, log, progress.sub(0.2, 0.8))
        for zone in result.zones:
            on_zone(zone)
        if outputs.cloud:
            write_point_cloud(
                outputs.cloud,
                survey.cloud,
                {"zone_id": result.point_zone_id.astype(np.int32)},
                metadata=metadata,
                crs_wkt=survey.crs_wkt,
                progress=progress.sub(0.8, 0.95),
            )
        tiles = 1
    else:
        log_plan(points, run, log)
        keep = bool(outputs.report)  # the report's distributions need the zones' values
        with (
            scratch_folder([outputs.cloud, outputs.report]) as folder,
            zones_in_tiles(
                survey,
                lod,
                field,
                settings,
                run,
                log,
                folder,
                keep,
                progress.sub(0, 0.7),
                on_zone=on_zone,
            ) as tiled_run,
        ):
            result = tiled_run.result
            if outputs.cloud:
                write_settings = {"metadata": metadata, "crs_wkt": survey.crs_wkt}
                tiled_run.write_zone_ids(outputs.cloud, write_settings, progress.sub(0.7, 0.95))
        values, tiles = result.zone_values, result.tiles
        log_tiles(TiledSummary(0, {}, result.tiles, {}, result.tile_side_m), log)
    totals = zone_totals(result.zones)
    if outputs.report:
        report = zones_report(
            survey.cloud.source, settings, field, lod, result, totals, survey, values
        )
        report.write(outputs.report)
    return ZonesRun(result, totals, tiles)


def run_clean_cloud(
    survey: Survey,
    settings: CleaningSettings,
    exclude_areas: StableAreas | None,
    run: TiledSettings,
    outputs: Outputs,
    log: Log,
    progress: Progress | None = None,
):
    """Clean Cloud: the points of ``survey`` kept by the filters of ``settings`` (LAS
    classes, return numbers, exclusion areas, statistical outliers, isolated points) into
    ``outputs.cloud``, and those removed with their ``reason`` into ``outputs.removed``;
    the engine's counts and outlier limit (m) in the result's ``result``."""
    progress = Progress.optional(progress)
    metadata = {**survey.cloud.metadata, "cleaning": settings.metadata()}
    paths = [outputs.cloud, outputs.removed]
    bytes_per_point = cleaning_bytes_per_point(settings)
    points = survey_points(survey)
    if all(fits_one_tile(points, bytes_per_point, run, path) for path in paths):
        survey = load_survey(survey, log, progress.sub(0.0, 0.2))
        cleaned = clean_survey(survey, settings, exclude_areas, log, progress.sub(0.2, 0.7))
        written = [(cleaned.kept, {}), (cleaned.removed, {"reason": cleaned.removed_reason})]
        for path, (cloud, attributes), part in zip(paths, written, ((0.7, 0.9), (0.9, 0.98))):
            if path:
                write_point_cloud(
                    path,
                    cloud,
                    attributes,
                    metadata=metadata,
                    crs_wkt=survey.crs_wkt,
                    progress=progress.sub(*part),
                )
    else:
        log_plan(points, run, log)
        cleaned = clean_tiled(survey, settings, exclude_areas, *paths, run, metadata, log, progress)
        log_tiles(cleaned.summary, log)
    if outputs.report:
        cleaning_report(survey.cloud.source, settings, cleaned.result).write(outputs.report)
    return cleaned

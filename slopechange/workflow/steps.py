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
from .log import Log
from .reports import distance_report, morphometry_report
from .settings import DistanceSettings, NormalSettings
from .survey import Survey
from .tiled import TiledSettings, TiledSummary, run_step


@dataclass(frozen=True)
class Outputs:
    """What a step writes: ``cloud``, the output point cloud (any format: .copc.laz,
    .las, .laz, text, .vpc; None: kept in memory only, for a cloud that fits the budget)
    and ``report``, the HTML report (None: none)."""

    cloud: str | None = None
    report: str | None = None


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

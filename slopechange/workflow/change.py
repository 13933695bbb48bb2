"""Morphometry and Normal Distance (thesis 4.1.2, Routine 1): planes and change along them."""

from __future__ import annotations

import numpy as np

from ..engine import Progress, morphometry, normal_distance, prism_scratch_rows
from ..errors import InputError, ParameterError
from ..i18n import tr
from .guard import engine_refusals
from .log import Log
from .settings import DistanceSettings, NormalSettings
from .survey import Survey, check_same_crs

#: the units of the Morphometry attributes (report and reuse)
MORPHOMETRY_UNITS = {
    "azimuth": "°",
    "slope": "°",
    "roughness": "m",
    "density": "points/m³",
    "neighbours": "points",
}

#: the units of the Normal Distance attributes
DISTANCE_UNITS = {
    "distance": "m",
    "avg_distance": "m",
    "distance_x": "m",
    "distance_y": "m",
    "distance_z": "m",
    "compared_points": "points",
    "reference_points": "points",
    "spread_reference": "m",
    "spread_compared": "m",
    "lod95": "m",
    "lod95_m3c2": "m",
}

#: the most memory (bytes) the prism search's buffers of cell columns may take per thread
PRISM_BUFFER_BYTES = 2**30

#: the Morphometry settings that must match for its normals to be reused
NORMAL_SETTINGS = ("cube_half_side", "min_points", "orientation", "sensor_position")


def compute_morphometry(
    survey: Survey, settings: NormalSettings, log: Log, progress: Progress
) -> dict[str, np.ndarray]:
    """Best-fit plane of every point's neighbourhood cube (thesis 4.1.2.1): normal,
    azimuth, slope (°), roughness (m), density; refuses a cloud where no plane fits."""
    attributes = fit_planes(survey, settings, progress)
    check_planes(survey.cloud.n, plane_counts(attributes, settings), settings, log)
    return attributes


def plane_counts(attributes: dict, settings: NormalSettings) -> dict:
    """Points with fewer than N_min neighbours ("sparse") and without a plane ("no_data")."""
    return {
        "sparse": int((attributes["neighbours"] < settings.min_points).sum()),
        "no_data": int(np.isnan(attributes["normal_x"]).sum()),
    }


def check_planes(n: int, counts: dict, settings: NormalSettings, log: Log) -> None:
    """Refuse a cloud of ``n`` points where no plane fits; warn of the points without one
    (``counts``: see :func:`plane_counts`)."""
    sparse, no_data, min_points = counts["sparse"], counts["no_data"], settings.min_points
    if sparse == n:
        raise InputError(
            tr(
                "No point has {min_points} neighbours within {size} m: the cloud is too sparse "
                "for this cube. Increase the cube half-side R or lower the minimum number of "
                "points."
            ).format(min_points=min_points, size=settings.cube_half_side)
        )
    if no_data == n:
        raise InputError(
            tr(
                "No plane could be fitted: around every point the neighbours lie on one line or "
                "at one spot (duplicated or gridded points?). Check the cloud, or increase the "
                "cube half-side R."
            )
        )
    if sparse:
        log.warning(
            tr(
                "{sparse:,} of {count:,} points have fewer than {min_points} neighbours in the "
                "cube: their attributes are no-data."
            ).format(sparse=sparse, count=n, min_points=min_points)
        )
    if no_data > sparse:
        log.warning(
            tr(
                "{count:,} points have neighbours on one line or at one spot only: their "
                "attributes are no-data."
            ).format(count=no_data - sparse)
        )


def fit_planes(survey: Survey, settings: NormalSettings, progress: Progress) -> dict:
    """The engine's Morphometry of ``survey`` in metres (the sensor position converted
    like the coordinates)."""
    sensor = survey.position_in_metres(settings.sensor_position)
    with engine_refusals():
        return morphometry(
            survey.xyz_metres,
            settings.cube_half_side,
            settings.min_points,
            settings.orientation,
            sensor,
            progress,
        )


def measure_change(
    reference: Survey, compared: Survey, settings: DistanceSettings, log: Log, progress: Progress
) -> dict[str, np.ndarray]:
    """Morphometry (or vertical normals) of ``reference`` and the normal distances to
    ``compared`` (thesis 4.1.2.2): the attributes of a Normal Distance output, in metres."""
    check_same_crs(reference, compared)
    if settings.normal_mode == "vertical":
        attributes = {}
        normals = np.zeros((reference.cloud.n, 3))
        normals[:, 2] = 1.0
    else:
        attributes = reference_morphometry(reference, settings.normal, log)
        if attributes is None:
            log.info(tr("Fitting the reference's local planes"))
            attributes = fit_planes(reference, settings.normal, progress.sub(0.0, 0.4))
        normals = np.column_stack(
            [attributes["normal_x"], attributes["normal_y"], attributes["normal_z"]]
        ).astype(float)
    check_prism_shape(settings)
    log.info(tr("Measuring along the normals in the prisms"))
    with engine_refusals():
        distances = normal_distance(
            reference.xyz_metres,
            compared.xyz_metres,
            normals,
            settings.base_half_side,
            settings.prism_full_length,
            settings.average_half_side,
            settings.registration_error,
            progress.sub(0.4, 1.0),
        )
    if not np.isfinite(distances["distance"]).any():
        raise InputError(
            tr(
                "No reference point found any compared point in its prism: the clouds {} and {} "
                "do not overlap. Check that both clouds are in the same CRS and cover the same "
                "area (reference x {:.1f}–{:.1f}, y {:.1f}–{:.1f}; compared x {:.1f}–{:.1f}, "
                "y {:.1f}–{:.1f}), or lengthen the prism (Za)."
            ).format(
                reference.cloud.source,
                compared.cloud.source,
                *_extent(reference.cloud.xyz),
                *_extent(compared.cloud.xyz),
            )
        )
    attributes.update(distances)
    return attributes


def check_prism_shape(settings: DistanceSettings) -> None:
    """Refuse a prism so long for its base that the search's buffers of cell columns
    (:data:`PRISM_BUFFER_BYTES` per thread at most) would not fit in memory."""
    half_base, length = settings.base_half_side, settings.prism_full_length
    needed = 32 * prism_scratch_rows(half_base, 0.5 * length, half_base)
    if needed > PRISM_BUFFER_BYTES:
        raise ParameterError(
            tr(
                "The prism is too long for its base: Za = {length:g} m on r = {base:g} m would "
                "need {size:.3g} GB of search buffers per thread. Shorten MAX_LENGTH (Za) or "
                "widen BASE_HALF_SIDE (r); Za up to about 5000 × r works."
            ).format(length=length, base=half_base, size=needed / 1e9)
        )


def reference_morphometry(reference: Survey, settings: NormalSettings, log: Log) -> dict | None:
    """The reference's Morphometry attributes when it is a Morphometry output made with
    the same R, N_min and orientation; None when they have to be computed."""
    cloud = reference.cloud
    metadata = cloud.metadata or {}
    names = ("normal_x", "normal_y", "normal_z") + tuple(MORPHOMETRY_UNITS)
    if metadata.get("algorithm") not in ("morphometry", "normaldistance"):
        return None
    wanted = settings.metadata()
    if any(metadata.get(key) != wanted[key] for key in NORMAL_SETTINGS):
        log.info(
            tr(
                "The reference is a Morphometry output made with other parameters: its planes "
                "are computed again with R = {size} m."
            ).format(size=settings.cube_half_side)
        )
        return None
    if not all(name in cloud.attributes for name in names):
        return None
    log.info(tr("Reusing the reference's Morphometry normals"))
    return {name: cloud.attributes[name] for name in names}


def change_summary(attributes: dict[str, np.ndarray], n: int) -> dict:
    """The counts a Normal Distance run reports: points without distance, points beyond
    lod95 and beyond M3C2's lod95_m3c2, and the median distance (m)."""
    return {
        "no_data": int((~np.isfinite(attributes["distance"])).sum()),
        "significant": int(attributes["significant"].sum()),
        "significant_m3c2": int(attributes["significant_m3c2"].sum()),
        "median": float(np.nanmedian(attributes["distance"])),
        "points": n,
    }


def _extent(xyz):
    return xyz[:, 0].min(), xyz[:, 0].max(), xyz[:, 1].min(), xyz[:, 1].max()

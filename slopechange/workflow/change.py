"""Morphometry and Normal Distance (thesis 4.1.2, Routine 1): planes and change along them."""

from __future__ import annotations

import math
from dataclasses import dataclass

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


def prism_reach_m(base_half_side: float, full_length: float) -> float:
    """The farthest a point of a square prism (half-base r, full length Za, any axis) can
    be from its centre: √(2r² + (Za/2)²) m."""
    return math.sqrt(2.0 * base_half_side**2 + (0.5 * full_length) ** 2)


@dataclass(frozen=True)
class MorphometryStep:
    """Morphometry (thesis 4.1.2.1) of the points of a tile (or of a whole cloud, its one
    tile): cube half-side R (m), N_min, orientation ("up" or "sensor") and the sensor
    position (m) when oriented so."""

    cube_half_side: float
    min_points: int
    orientation: str = "up"
    sensor_position_m: tuple | None = None

    @classmethod
    def of(cls, settings: NormalSettings, survey) -> MorphometryStep:
        """The step for ``settings`` on ``survey`` (the sensor position converted to metres
        like the survey's coordinates)."""
        sensor = survey.position_in_metres(settings.sensor_position)
        sensor = None if sensor is None else tuple(sensor)
        return cls(settings.cube_half_side, settings.min_points, settings.orientation, sensor)

    @property
    def halo_m(self) -> float:
        return self.cube_half_side

    def counts(self, attributes: dict) -> dict:
        """Points without a plane and with too few neighbours (summed over the tiles)."""
        return plane_counts(attributes, NormalSettings(self.cube_half_side, self.min_points))

    def __call__(self, clouds, xyz_m, progress):
        with engine_refusals():
            return morphometry(
                xyz_m[0],
                self.cube_half_side,
                self.min_points,
                self.orientation,
                self.sensor_position_m,
                progress,
            )


@dataclass(frozen=True)
class NormalDistanceStep:
    """Normal Distance (thesis 4.1.2.2) of a tile's reference points (or of the whole
    reference, its one tile) to the compared cloud: normals fitted by ``normals`` (None:
    vertical, or the reference's own Morphometry attributes when ``reuse_normals``), prism
    half-base r (m) and full length Za (m), averaging cube half-side Ra (m, 0: none),
    registration error (m)."""

    normals: MorphometryStep | None
    base_half_side: float
    full_length: float
    average_half_side: float
    registration_error: float = 0.0
    reuse_normals: bool = False

    @classmethod
    def of(cls, settings: DistanceSettings, reference: Survey, log: Log) -> NormalDistanceStep:
        """The step for ``settings`` from ``reference`` (its own normals reused when it is
        a Morphometry output made with the same R, N_min and orientation)."""
        vertical = settings.normal_mode == "vertical"
        reuse = not vertical and reuses_morphometry(reference, settings.normal, log)
        return cls(
            None if vertical else MorphometryStep.of(settings.normal, reference),
            settings.base_half_side,
            settings.prism_full_length,
            settings.average_half_side,
            settings.registration_error,
            reuse,
        )

    @property
    def new_dtypes(self) -> dict:
        """The attributes the step writes, with their output types (the planes' too, fitted
        or reused, unless the normals are vertical)."""
        if self.normals is None:
            return dict(DISTANCE_DTYPES)
        return {**DISTANCE_DTYPES, **MORPHOMETRY_DTYPES}

    def counts(self, attributes: dict) -> dict:
        """Points without distance, beyond lod95 and beyond lod95_m3c2 (summed over tiles)."""
        return {
            "no_data": int((~np.isfinite(attributes["distance"])).sum()),
            "significant": int(attributes["significant"].sum()),
            "significant_m3c2": int(attributes["significant_m3c2"].sum()),
        }

    def halos_m(self) -> tuple[float, float]:
        """How far around a tile the reference and the compared points are needed: the
        averaged distances of points up to Ra away need their own prisms (and planes)."""
        reach = prism_reach_m(self.base_half_side, self.full_length)
        fitted = self.normals is not None and not self.reuse_normals
        planes = self.normals.cube_half_side if fitted else 0.0
        return self.average_half_side + max(reach, planes), self.average_half_side + reach

    def __call__(self, clouds, xyz_m, progress):
        reference, compared = xyz_m
        if self.normals is None:
            attributes = {}
            normals = np.zeros((len(reference), 3))
            normals[:, 2] = 1.0
        else:
            if self.reuse_normals:
                attributes = {name: clouds[0].attributes[name] for name in MORPHOMETRY_DTYPES}
            else:
                attributes = self.normals(clouds[:1], xyz_m[:1], progress.sub(0.0, 0.4))
            normals = np.column_stack([attributes[f"normal_{axis}"] for axis in "xyz"])
        with engine_refusals():
            attributes.update(
                normal_distance(
                    reference,
                    compared,
                    normals.astype(float),
                    self.base_half_side,
                    self.full_length,
                    self.average_half_side,
                    self.registration_error,
                    progress.sub(0.4, 1.0),
                )
            )
        return attributes


#: what one task holds per point of its halo box, measured with bench/bench_tiled.py (the
#: whole process stays under the budget plus a fixed overhead for these figures)
MORPHOMETRY_BYTES_PER_POINT = 400.0
DISTANCE_BYTES_PER_POINT = 700.0  # per reference point, with the compared points around it


#: the attributes the steps add, with their types in the output (as write_point_cloud stores
#: them after the engine: float32 angles and lengths, int32 counts, uint8 flags)
MORPHOMETRY_DTYPES = {
    **{f"normal_{axis}": np.dtype(np.float32) for axis in "xyz"},
    "azimuth": np.dtype(np.float32),
    "slope": np.dtype(np.float32),
    "roughness": np.dtype(np.float32),
    "density": np.dtype(np.float32),
    "neighbours": np.dtype(np.int32),
}
DISTANCE_DTYPES = {
    **{
        name: np.dtype(np.float32)
        for name in ("distance", "distance_x", "distance_y", "distance_z")
    },
    "avg_distance": np.dtype(np.float32),
    "compared_points": np.dtype(np.int32),
    "reference_points": np.dtype(np.int32),
    "spread_reference": np.dtype(np.float32),
    "spread_compared": np.dtype(np.float32),
    "lod95": np.dtype(np.float32),
    "lod95_m3c2": np.dtype(np.float32),
    "significant": np.dtype(np.uint8),
    "significant_m3c2": np.dtype(np.uint8),
}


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
    """The Morphometry step on the whole of ``survey`` (its one tile), in metres."""
    return MorphometryStep.of(settings, survey)([survey.cloud], [survey.xyz_metres], progress)


def measure_change(
    reference: Survey, compared: Survey, settings: DistanceSettings, log: Log, progress: Progress
) -> dict[str, np.ndarray]:
    """The Normal Distance step (thesis 4.1.2.2) on the whole of ``reference`` and
    ``compared`` (their one tile): the attributes of a Normal Distance output, in metres."""
    check_distance_inputs(reference, compared, settings)
    step = NormalDistanceStep.of(settings, reference, log)
    if step.normals is not None and not step.reuse_normals:
        log.info(tr("Fitting the reference's local planes"))
    log.info(tr("Measuring along the normals in the prisms"))
    attributes = step(
        [reference.cloud, compared.cloud], [reference.xyz_metres, compared.xyz_metres], progress
    )
    check_overlap(reference, compared, reference.cloud.n, step.counts(attributes)["no_data"])
    return attributes


def check_distance_inputs(reference: Survey, compared: Survey, settings: DistanceSettings):
    """Refuse surveys in different CRSs and a prism whose search would not fit in memory."""
    check_same_crs(reference, compared)
    check_prism_shape(settings)


def check_overlap(reference: Survey, compared: Survey, points: int, no_data: int) -> None:
    """Refuse a run where none of the ``points`` reference points found a compared point
    in its prism (``no_data`` of them have no distance): the clouds do not overlap."""
    if no_data < points:
        return
    raise InputError(
        tr(
            "No reference point found any compared point in its prism: the clouds {} and {} "
            "do not overlap. Check that both clouds are in the same CRS and cover the same "
            "area (reference x {:.1f}–{:.1f}, y {:.1f}–{:.1f}; compared x {:.1f}–{:.1f}, "
            "y {:.1f}–{:.1f}), or lengthen the prism (Za)."
        ).format(
            reference.cloud.source,
            compared.cloud.source,
            *_extent(reference),
            *_extent(compared),
        )
    )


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


def reuses_morphometry(reference: Survey, settings: NormalSettings, log: Log) -> bool:
    """True when the reference is a Morphometry (or Normal Distance) output made with the
    same R, N_min and orientation, so that its planes are reused, not fitted again."""
    cloud = reference.cloud
    metadata = cloud.metadata or {}
    if metadata.get("algorithm") not in ("morphometry", "normaldistance"):
        return False
    wanted = settings.metadata()
    if any(metadata.get(key) != wanted[key] for key in NORMAL_SETTINGS):
        log.info(
            tr(
                "The reference is a Morphometry output made with other parameters: its planes "
                "are computed again with R = {size} m."
            ).format(size=settings.cube_half_side)
        )
        return False
    if not all(name in cloud.attributes for name in MORPHOMETRY_DTYPES):
        return False
    log.info(tr("Reusing the reference's Morphometry normals"))
    return True


def reference_morphometry(reference: Survey, settings: NormalSettings, log: Log) -> dict | None:
    """The reference's Morphometry attributes when they are reused (see
    :func:`reuses_morphometry`); None when its planes have to be fitted."""
    if not reuses_morphometry(reference, settings, log):
        return None
    return {name: reference.cloud.attributes[name] for name in MORPHOMETRY_DTYPES}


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


def _extent(survey: Survey):
    """x and y bounds (file units) of the survey's points, or of its file's header when
    only the header was read."""
    if survey.cloud.n:
        xyz = survey.cloud.xyz
        return xyz[:, 0].min(), xyz[:, 0].max(), xyz[:, 1].min(), xyz[:, 1].max()
    from ..io.regions import cloud_extent

    extent = cloud_extent(survey.cloud.source)
    return extent.mins[0], extent.maxs[0], extent.mins[1], extent.maxs[1]

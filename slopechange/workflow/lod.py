"""The level of detection (thesis 4.2, 5.1.4.3): the threshold between change and noise,
from the distances on areas known to be stable."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..engine import Progress, lod_from_stable_values, points_in_polygons, stable_statistics
from ..errors import InputError, ParameterError
from ..i18n import tr
from .guard import engine_refusals
from .log import Log
from .settings import DISTANCE_FIELDS, LodSettings
from .survey import Survey

#: fewer stable points than this give a warning: the statistics are unreliable
FEW_STABLE_POINTS = 30


@dataclass
class StableAreas:
    """Stable-area polygons in the cloud's CRS: ``parts`` (each a list of rings, (k, 2)
    arrays, the first the outline), the polygon each part belongs to, the polygons' names."""

    parts: list[list[np.ndarray]]
    part_owner: list[int]
    names: list[str]


@dataclass
class StablePoints:
    """For each point, the index of the stable polygon it lies in (-1: none), and the
    polygons' names (empty without stable areas)."""

    polygon_index: np.ndarray
    names: list[str] = field(default_factory=list)

    @property
    def inside(self) -> np.ndarray:
        return self.polygon_index >= 0


@dataclass
class LodResult:
    """A level of detection ``lod`` (m) and the stable distances' ``mean``, ``std``,
    ``rmse`` (m) and count; ``bias`` (m) is what CORRECT_BIAS subtracts (0 when off);
    ``statistics`` per polygon and overall (engine.stable_areas.stable_statistics)."""

    lod: float
    mean: float
    std: float
    rmse: float
    stable_points: int
    bias: float
    statistics: dict
    names: list[str]

    def corrected(self, values: np.ndarray) -> np.ndarray:
        """``values`` (m) with the bias removed."""
        return bias_removed(values, self.bias)

    def flags(self, field: str, values: np.ndarray, stable: np.ndarray) -> dict:
        """The attributes of Level of Detection's flagged cloud: the distances ``values``
        (m, the attribute ``field``) corrected, and ``stable`` (a mask) and ``significant``
        (|corrected| > LoD) as 0/1."""
        corrected = self.corrected(values)
        return {
            field: corrected.astype(np.float32),
            "stable": stable.astype(np.uint8),
            "significant": (np.abs(np.nan_to_num(corrected)) > self.lod).astype(np.uint8),
        }


def bias_removed(values: np.ndarray, bias: float) -> np.ndarray:
    """The distances ``values`` (m) as float64 with CORRECT_BIAS's ``bias`` (m, the mean
    stable distance; 0 when off) subtracted: the one place the correction is made."""
    return np.asarray(values, dtype=np.float64) - bias


def distance_values(survey: Survey, name: str) -> np.ndarray:
    """The numeric single-valued attribute ``name`` of the survey's cloud as float64."""
    attributes = survey.cloud.attributes
    numeric = sorted(n for n, v in attributes.items() if np.issubdtype(v.dtype, np.number))
    if name not in attributes:
        raise InputError(
            tr(
                "The cloud has no attribute '{name}'. Run Normal Distance first, or choose one "
                "of its numeric attributes: {names}."
            ).format(name=name, names=", ".join(numeric) or tr("none"))
        )
    if name not in numeric:
        raise InputError(
            tr("The attribute '{name}' is not numeric; choose one of: {names}.").format(
                name=name, names=", ".join(numeric)
            )
        )
    if attributes[name].ndim != 1:
        raise InputError(
            tr(
                "The attribute '{name}' holds {count} numbers per point, not one distance: "
                "choose a single-valued attribute such as avg_distance or distance."
            ).format(name=name, count=attributes[name].shape[1])
        )
    return attributes[name].astype(np.float64)


def stable_points(
    survey: Survey, areas: StableAreas | None, settings: LodSettings, progress: Progress | None
) -> StablePoints:
    """The stable polygon of every point of ``survey`` (a point counts once where polygons
    overlap); without areas only the method 'user' is possible."""
    n = survey.cloud.n
    if areas is None:
        if settings.method != "user":
            raise ParameterError(
                tr(
                    "Draw the stable areas as polygons (areas known not to have moved) and give "
                    "them as STABLE_AREAS, or choose the method 'User value'."
                )
            )
        return StablePoints(np.full(n, -1, dtype=np.int32))
    xyz = survey.cloud.xyz
    part_index = points_in_polygons(xyz[:, :2], areas.parts, progress)
    polygon_index = np.full(n, -1, dtype=np.int32)
    inside = part_index >= 0
    polygon_index[inside] = np.asarray(areas.part_owner, dtype=np.int32)[part_index[inside]]
    if not inside.any():
        raise outside_the_cloud(areas, survey, xyz.min(axis=0), xyz.max(axis=0))
    return StablePoints(polygon_index, list(areas.names))


def outside_the_cloud(areas: StableAreas, survey: Survey, mins, maxs) -> InputError:
    """The error of stable areas holding no point of ``survey`` (extent ``mins``, ``maxs``
    in file units)."""
    crs = survey.crs.name if survey.crs is not None else tr("unknown")
    return InputError(
        tr(
            "None of the {count} stable-area polygons contains a point of the cloud "
            "{cloud}. The cloud's extent is x {x_min:.1f}–{x_max:.1f}, y {y_min:.1f}–"
            "{y_max:.1f} (in its CRS {crs}): draw the polygons over that area, or check the "
            "layers' CRSs."
        ).format(
            count=len(areas.names),
            cloud=survey.cloud.source,
            x_min=mins[0],
            x_max=maxs[0],
            y_min=mins[1],
            y_max=maxs[1],
            crs=crs,
        )
    )


def compute_lod(
    values: np.ndarray, stable: StablePoints, settings: LodSettings, log: Log
) -> LodResult:
    """The level of detection from the ``values`` (m) inside the stable polygons (or the
    user's value), with the statistics per polygon; logs what it found."""
    names = stable.names
    statistics = stable_statistics(values, stable.polygon_index, len(names))
    inside = stable.inside
    valid = int(np.isfinite(values[inside]).sum())
    if names and valid == 0:
        raise InputError(
            tr(
                "The {count:,} points inside the stable areas all have no-data in '{field}' (no "
                "compared point in their prism). Draw the stable areas where both surveys have "
                "points."
            ).format(count=int(inside.sum()), field=settings.field)
        )
    if names and valid < FEW_STABLE_POINTS:
        log.warning(
            tr(
                "Only {count} stable points have a distance: the level of detection is "
                "unreliable with fewer than {few}. Draw larger stable areas if you can."
            ).format(count=valid, few=FEW_STABLE_POINTS)
        )
    with engine_refusals():
        found = lod_from_stable_values(
            values[inside],
            settings.method,
            user_value=settings.user_value,
            correct_bias=settings.correct_bias,
        )
    mean = float(found["mean"])
    result = LodResult(
        lod=float(found["lod"]),
        mean=mean,
        std=float(found["std"]),
        rmse=float(found["rmse"]),
        stable_points=int(found["stable_points"]),
        bias=mean if settings.correct_bias and mean == mean else 0.0,
        statistics=statistics,
        names=list(names),
    )
    _log_lod(result, settings, valid, log)
    return result


def _log_lod(result: LodResult, settings: LodSettings, valid: int, log: Log) -> None:
    """What the level of detection came from, and a warning of a registration offset."""
    if not result.names:
        log.info(
            tr("Level of detection {lod:.4f} m (user value; no stable areas)").format(
                lod=result.lod
            )
        )
        return
    log.info(
        tr(
            "Stable points: {count:,}; mean {mean:.4f} m, σ {std:.4f} m, RMSE {rmse:.4f} m → "
            "level of detection {lod:.4f} m ({method})"
        ).format(
            count=result.stable_points,
            mean=result.mean,
            std=result.std,
            rmse=result.rmse,
            lod=result.lod,
            method=settings.method,
        )
    )
    offset = abs(result.mean) > 0.5 * result.std and valid >= FEW_STABLE_POINTS
    if offset and not settings.correct_bias:
        log.warning(
            tr(
                "The stable areas moved by {mean:.3f} m on average: a registration offset. "
                "Consider CORRECT_BIAS, or registering the clouds better."
            ).format(mean=result.mean)
        )


def pooled_lod(
    values: list[np.ndarray], stable: list[StablePoints], settings: LodSettings, log: Log
) -> LodResult:
    """One level of detection from the stable distances of several periods pooled."""
    pooled = StablePoints(
        np.concatenate([np.where(points.inside, 0, -1) for points in stable]),
        ["all periods"] if any(points.names for points in stable) else [],
    )
    return compute_lod(np.concatenate(values), pooled, settings, log)


def lod_values(survey: Survey, settings: LodSettings, log: Log) -> np.ndarray:
    """The distances ``settings.field`` of the survey's cloud (refused when it has no such
    numeric attribute); warns when the field is not one of Normal Distance's distances."""
    values = distance_values(survey, settings.field)
    if settings.field not in DISTANCE_FIELDS:
        log.warning(
            tr(
                "'{field}' is not one of Normal Distance's distances ({distances}): the level "
                "of detection is in the units of '{field}'."
            ).format(field=settings.field, distances=", ".join(DISTANCE_FIELDS))
        )
    return values


def level_of_detection(
    survey: Survey,
    areas: StableAreas | None,
    settings: LodSettings,
    log: Log,
    progress: Progress,
) -> tuple[np.ndarray, StablePoints, LodResult]:
    """Level of Detection of a Normal Distance output: its distances (``settings.field``),
    the stable points and the level of detection."""
    values = lod_values(survey, settings, log)
    stable = stable_points(survey, areas, settings, progress)
    return values, stable, compute_lod(values, stable, settings, log)


@dataclass(frozen=True)
class FlagStep:
    """Level of Detection's flagged cloud (:meth:`LodResult.flags`) of a tile's points (or
    of a whole cloud, its one tile): the distances ``field`` corrected by ``result``,
    inside the stable ``parts`` (rings in file units) or not, significant or not."""

    field: str
    parts: list
    result: LodResult
    halo_m: float = 0.0

    @property
    def new_dtypes(self) -> dict:
        """The attributes the step writes, with their output types."""
        empty = self.result.flags(self.field, np.empty(0), np.empty(0, bool))
        return {name: values.dtype for name, values in empty.items()}

    def counts(self, attributes: dict) -> dict:
        """Stable and significant points (summed over the tiles)."""
        return {name: int(attributes[name].sum()) for name in ("stable", "significant")}

    def __call__(self, clouds, xyz_m, progress):
        cloud = clouds[0]
        values = cloud.attributes[self.field].astype(np.float64)
        inside = points_in_polygons(cloud.xyz[:, :2], self.parts, progress) >= 0
        return self.result.flags(self.field, values, inside)

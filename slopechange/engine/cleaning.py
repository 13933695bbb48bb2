"""Cleaning a survey before comparison (thesis 2, 5.1.2: vegetation and outliers removed).

The filters run in this order, each on the points the previous ones kept, and a removed
point carries the reason of the first filter that removed it:

1. LAS classification: only the chosen classes are kept (e.g. 2 = ground);
2. returns: all, first (return number 1), last (return number = number of returns) or
   single (number of returns 1);
3. exclusion areas: points inside polygons drawn by hand (vegetation), given as a mask;
4. statistical outlier removal: the mean distance of each point to its k nearest
   neighbours; points whose mean lies beyond the mean + n·σ of all these means (σ with
   ddof 1) are removed;
5. isolated points: fewer than N other points within the radius (distance ≤ radius).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from ..i18n import tr
from .neighbours import nearest_neighbours, neighbour_grid
from .progress import Progress

RETURNS = ("all", "first", "last", "single")


class Reason(enum.IntEnum):
    """Why a point was removed (0: kept). Stored as uint8 in the ``reason`` attribute."""

    KEPT = 0
    CLASSIFICATION = 1
    RETURN = 2
    EXCLUDED_AREA = 3
    STATISTICAL_OUTLIER = 4
    ISOLATED = 5


@dataclass
class CleaningSettings:
    """Which points to keep. None switches a filter off. Distances in metres."""

    classes: tuple[int, ...] | None = None  # LAS classes kept, e.g. (2,) for ground
    returns: str = "all"  # "all", "first", "last" or "single"
    outlier_neighbours: int | None = None  # k of statistical outlier removal
    outlier_std_ratio: float = 2.0  # n: the limit is mean + n·σ of the mean distances
    isolated_neighbours: int | None = None  # N: fewer other points within the radius
    isolated_radius: float = 1.0  # m


@dataclass
class CleaningResult:
    """Per point: ``keep`` (bool) and ``reason`` (uint8 :class:`Reason`, 0 when kept);
    ``counts``: points per reason (KEPT included), ``outlier_limit`` (m): the mean + n·σ
    limit of statistical outlier removal (NaN when not run)."""

    keep: np.ndarray
    reason: np.ndarray
    counts: dict
    outlier_limit: float


def check_settings(settings: CleaningSettings) -> None:
    """Refuse (ValueError) unknown returns, k or N not a positive whole number, n < 0 or
    a radius ≤ 0."""
    if settings.returns not in RETURNS:
        raise ValueError(f"Unknown returns {settings.returns!r}; use one of {', '.join(RETURNS)}.")
    for value, what in (
        (settings.outlier_neighbours, tr("k of outlier removal")),
        (settings.isolated_neighbours, tr("N of isolated points")),
    ):
        if value is not None and (int(value) != value or value <= 0):
            raise ValueError(
                tr(
                    "The number of neighbours {what} must be a positive whole number (got {value})."
                ).format(what=what, value=value)
            )
    if settings.outlier_neighbours is not None:
        if not (np.isfinite(settings.outlier_std_ratio) and settings.outlier_std_ratio >= 0):
            raise ValueError(tr("The standard deviation multiplier n must be a number ≥ 0."))
    if settings.isolated_neighbours is not None:
        if not (np.isfinite(settings.isolated_radius) and settings.isolated_radius > 0):
            raise ValueError(
                tr("The radius of isolated points must be a positive number of metres.")
            )


def _check(settings: CleaningSettings, count: int, classification, returns, exclude_mask):
    check_settings(settings)
    if settings.classes is not None and classification is None:
        raise ValueError(tr("Keeping chosen classes needs the classification of the points."))
    if settings.returns != "all" and returns is None:
        raise ValueError(tr("Keeping chosen returns needs the return numbers of the points."))
    arrays = [classification, exclude_mask, *(returns or ())]
    if any(a is not None and np.shape(a) != (count,) for a in arrays):
        raise ValueError("There must be one classification, return and mask value per point.")


def _return_kept(mode: str, return_number: np.ndarray, number_of_returns: np.ndarray):
    """Points of the chosen returns (``mode`` of :data:`RETURNS`, not "all")."""
    if mode == "first":
        return return_number == 1
    if mode == "last":
        return return_number == number_of_returns
    return number_of_returns == 1


def statistical_outliers(xyz: np.ndarray, k: int, std_ratio: float, progress=None):
    """Statistical outlier removal: (outlier mask, mean distance (m) of each point to its
    ``k`` nearest other points, limit (m) = mean + ``std_ratio`` · σ (ddof 1) of those)."""
    check_outlier_count(xyz.shape[0], k)
    mean, _ = mean_distances(xyz, k, progress)
    limit = float(mean.mean() + std_ratio * mean.std(ddof=1)) if mean.size > 1 else np.inf
    return mean > limit, mean, limit


def check_outlier_count(count: int, k: int) -> None:
    """Refuse (ValueError) statistical outlier removal on ``count`` ≤ ``k`` points."""
    if count <= k:
        raise ValueError(
            tr(
                "Statistical outlier removal with k = {k} needs more than {k} points; {count} "
                "are left."
            ).format(k=k, count=count)
        )


def mean_distances(xyz: np.ndarray, k: int, progress=None) -> tuple[np.ndarray, np.ndarray]:
    """The mean distance (m) of each point of ``xyz`` to its ``k`` nearest other points,
    and the distance to its k-th (inf when there are fewer)."""
    progress = Progress.optional(progress)
    mean, kth = np.empty(xyz.shape[0]), np.empty(xyz.shape[0])
    if xyz.shape[0] == 0:
        return mean, kth
    grid = neighbour_grid(xyz, k, progress=progress.sub(0.0, 0.2))
    distance, _ = nearest_neighbours(grid, None, k, progress=progress.sub(0.2, 1.0))
    mean[grid.order] = distance.mean(axis=1)
    kth[grid.order] = distance[:, k - 1]
    return mean, kth


def moments(values: np.ndarray) -> tuple[int, float, float]:
    """(count, mean, sum of squared deviations from the mean) of ``values``: what
    :func:`combined_limit` adds up over the parts of a cloud."""
    if values.size == 0:
        return 0, 0.0, 0.0
    mean = float(values.mean())
    return int(values.size), mean, float(np.square(values - mean).sum())


def combined_limit(parts: list, std_ratio: float) -> float:
    """The limit mean + ``std_ratio`` · σ (ddof 1) of statistical outlier removal over
    values given as parts' :func:`moments`, combined as Chan, Golub and LeVeque (1979) do
    (sums added exactly): the whole-array limit to the rounding of a sum."""
    parts = [part for part in parts if part[0]]
    count = sum(part[0] for part in parts)
    if count <= 1:
        return np.inf
    mean = math.fsum(n * m for n, m, _ in parts) / count
    squares = math.fsum([*(s for _, _, s in parts), *(n * (m - mean) ** 2 for n, m, _ in parts)])
    return float(mean + std_ratio * math.sqrt(squares / (count - 1)))


def isolated_points(xyz: np.ndarray, n: int, radius: float, progress=None) -> np.ndarray:
    """Points with fewer than ``n`` other points within ``radius`` (m, distance ≤ radius)."""
    progress = Progress.optional(progress)
    grid = neighbour_grid(xyz, n, progress=progress.sub(0.0, 0.2))
    _, index = nearest_neighbours(grid, None, n, radius, progress.sub(0.2, 1.0))
    isolated = np.empty(xyz.shape[0], dtype=bool)
    isolated[grid.order] = index[:, n - 1] < 0
    return isolated


def point_reasons(
    count: int, settings: CleaningSettings, classification, returns, exclude_mask
) -> np.ndarray:
    """The reason (uint8) of each of ``count`` points after the filters of one point at a
    time (1–3 of the module docstring; 0: kept so far); arguments as :func:`clean`'s."""
    reason = np.zeros(count, dtype=np.uint8)
    if settings.classes is not None:
        classes = np.asarray(settings.classes, dtype=np.int64)
        reason[~np.isin(np.asarray(classification), classes)] = Reason.CLASSIFICATION
    if settings.returns != "all":
        kept = _return_kept(settings.returns, *(np.asarray(a) for a in returns))
        reason[(reason == Reason.KEPT) & ~kept] = Reason.RETURN
    if exclude_mask is not None:
        reason[(reason == Reason.KEPT) & np.asarray(exclude_mask, dtype=bool)] = (
            Reason.EXCLUDED_AREA
        )
    return reason


def clean(
    xyz: np.ndarray,
    settings: CleaningSettings,
    classification: np.ndarray | None = None,
    returns: tuple[np.ndarray, np.ndarray] | None = None,
    exclude_mask: np.ndarray | None = None,
    progress: Progress | None = None,
) -> CleaningResult:
    """Keep mask and removal reason of each point of ``xyz`` (n, 3, m), filters in the
    order of the module docstring.

    ``classification`` (n,) LAS classes; ``returns`` (return_number, number_of_returns),
    each (n,); ``exclude_mask`` (n,) bool, True inside the exclusion areas. Raises
    ValueError for k, N ≤ 0, a radius ≤ 0 or a filter missing its attribute.
    """
    progress = Progress.optional(progress)
    xyz = np.ascontiguousarray(xyz, dtype=np.float64)
    count = xyz.shape[0]
    _check(settings, count, classification, returns, exclude_mask)
    reason = point_reasons(count, settings, classification, returns, exclude_mask)

    def remove(alive, removed, why):
        """Mark the points ``removed`` (mask over ``alive``) with ``why``."""
        reason[alive[removed]] = why

    progress.step(0.05)
    limit = float("nan")
    if settings.outlier_neighbours is not None:
        alive = np.flatnonzero(reason == Reason.KEPT)
        outliers, _, limit = statistical_outliers(
            xyz[alive],
            int(settings.outlier_neighbours),
            float(settings.outlier_std_ratio),
            progress.sub(0.05, 0.55),
        )
        remove(alive, outliers, Reason.STATISTICAL_OUTLIER)
    if settings.isolated_neighbours is not None:
        alive = np.flatnonzero(reason == Reason.KEPT)
        isolated = isolated_points(
            xyz[alive],
            int(settings.isolated_neighbours),
            float(settings.isolated_radius),
            progress.sub(0.55, 1.0),
        )
        remove(alive, isolated, Reason.ISOLATED)
    progress.step(1.0)
    tally = np.bincount(reason, minlength=len(Reason))
    return CleaningResult(
        keep=reason == Reason.KEPT,
        reason=reason,
        counts={why: int(tally[why]) for why in Reason},
        outlier_limit=limit,
    )

"""Planning square XY tiles with halos for a bounded-memory run, free of QGIS and of I/O.

A plan covers the XY extent of a cloud with a grid of square tiles (full Z). Each tile
has a *core* box, half-open ``[min, max)`` on both axes except at the extent's maximum
(the last column and row are closed there), so every point of the extent lies in exactly
one core; and a *halo* box, the core grown by ``halo`` on every side and closed, which
holds every point a core point's result may depend on. All lengths are in file units
(the cloud's coordinate unit): a caller with a halo in metres divides it by the metres
per unit of the CRS first.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..i18n import tr

#: a tile's halo box is sized for this many times the mean XY density of the cloud, so
#: that a tile twice as dense as the average (a denser scan, a steeper face) still fits
DENSITY_SAFETY = 2.0


def round_up_gb(gigabytes: float) -> float:
    """``gigabytes`` rounded up to 2 significant digits (at least 0.001 GB, the smallest
    MEMORY_LIMIT): a minimum to quote, e.g. 0.0042 → 0.0042, 1.234 → 1.3."""
    if gigabytes <= 0.001:
        return 0.001
    step = 10.0 ** (math.floor(math.log10(gigabytes)) - 1)
    return round(math.ceil(gigabytes / step - 1e-9) * step, 12)


class MemoryBudgetError(ValueError):
    """The memory budget cannot hold even one tile with its halo; the message names the
    smallest budget that can (``needed_gb``)."""

    def __init__(self, message: str, needed_gb: float):
        super().__init__(message)
        self.needed_gb = needed_gb


@dataclass(frozen=True)
class Extent:
    """What a cloud's header tells without reading its points (file units)."""

    point_count: int
    mins: tuple[float, float, float]
    maxs: tuple[float, float, float]
    crs_wkt: str | None = None


@dataclass(frozen=True)
class Box:
    """An XY rectangle ``[xmin, xmax] x [ymin, ymax]`` (file units), any Z."""

    xmin: float
    ymin: float
    xmax: float
    ymax: float

    def contains(self, xy: np.ndarray, closed_x: bool = True, closed_y: bool = True) -> np.ndarray:
        """Mask of the points ``xy`` (n, >=2) inside; the maxima count as inside only
        when ``closed_x`` / ``closed_y``."""
        x, y = xy[:, 0], xy[:, 1]
        inside_x = (x <= self.xmax) if closed_x else (x < self.xmax)
        inside_y = (y <= self.ymax) if closed_y else (y < self.ymax)
        return (x >= self.xmin) & (y >= self.ymin) & inside_x & inside_y

    def overlaps(self, other: Box) -> bool:
        """True when the two closed boxes share at least one point."""
        return (
            self.xmin <= other.xmax
            and other.xmin <= self.xmax
            and self.ymin <= other.ymax
            and other.ymin <= self.ymax
        )

    def grown(self, margin: float) -> Box:
        """This box grown by ``margin`` on every side."""
        return Box(self.xmin - margin, self.ymin - margin, self.xmax + margin, self.ymax + margin)


@dataclass(frozen=True)
class Tile:
    """One tile of a plan: grid position, core box (see module doc) and halo box."""

    column: int
    row: int
    core: Box
    halo: Box
    closed_x: bool  # the core includes its xmax (last column)
    closed_y: bool  # the core includes its ymax (last row)

    @property
    def index(self) -> tuple[int, int]:
        """(column, row) in the plan's grid, from the extent's minimum corner."""
        return self.column, self.row

    def in_core(self, xy: np.ndarray) -> np.ndarray:
        """Mask of the points ``xy`` whose results this tile owns."""
        return self.core.contains(xy, self.closed_x, self.closed_y)

    def in_halo(self, xy: np.ndarray) -> np.ndarray:
        """Mask of the points ``xy`` this tile reads."""
        return self.halo.contains(xy)


def mean_density(extent: Extent) -> float:
    """Points per square file unit over the XY extent (a side of zero counts as one
    millionth of the other side, or 1e-9 units, so that a line of points stays finite)."""
    width, height = (extent.maxs[i] - extent.mins[i] for i in range(2))
    floor = max(max(width, height) * 1e-6, 1e-9)
    return extent.point_count / (max(width, floor) * max(height, floor))


def halo_points(side: float, halo: float, density: float, safety: float = DENSITY_SAFETY) -> float:
    """Points expected in the halo box of a tile of ``side`` (file units) at ``density``
    points per square unit, times the safety factor."""
    return (side + 2.0 * halo) ** 2 * density * safety


def plan_tiles(
    extent: Extent,
    halo: float,
    memory_limit_bytes: float,
    bytes_per_point: float,
    safety: float = DENSITY_SAFETY,
) -> list[Tile]:
    """Square tiles covering ``extent`` such that the points of one halo box, estimated
    by :func:`halo_points`, times ``bytes_per_point`` fit in ``memory_limit_bytes``.

    ``halo`` is in file units. One tile when the whole cloud fits. Tiles are listed row
    after row from the minimum corner. Raises :class:`MemoryBudgetError` when not even a
    tile of side ``2 * halo`` fits.
    """
    if halo < 0 or bytes_per_point <= 0 or memory_limit_bytes <= 0:
        raise ValueError("The halo, the bytes per point and the memory limit must be positive.")
    lo, hi = np.asarray(extent.mins[:2], float), np.asarray(extent.maxs[:2], float)
    size = hi - lo
    density = mean_density(extent)
    budget_points = memory_limit_bytes / bytes_per_point
    if extent.point_count <= budget_points:
        return [_tile(0, 0, 1, 1, lo, hi, float(size.max()), halo)]
    smallest = 2.0 * halo
    if halo_points(smallest, halo, density, safety) > budget_points:
        needed = halo_points(smallest, halo, density, safety) * bytes_per_point / 1e9
        raise MemoryBudgetError(
            tr(
                "The memory limit of {limit:.3g} GB is too small: one tile with its halo of "
                "{halo:g} units holds about {points:,.0f} points and needs at least "
                "{needed:g} GB. Raise the memory limit to at least that, or use a smaller "
                "neighbourhood."
            ).format(
                limit=memory_limit_bytes / 1e9,
                halo=halo,
                points=needed * 1e9 / bytes_per_point,
                needed=round_up_gb(needed),
            ),
            needed,
        )
    side = math.sqrt(budget_points / (density * safety)) - 2.0 * halo
    columns, rows = (max(1, math.ceil(s / side)) for s in size)
    side = max(size[0] / columns, size[1] / rows)  # as many tiles, evenly sized
    columns, rows = (max(1, math.ceil(s / side - 1e-9)) for s in size)
    return [
        _tile(c, r, columns, rows, lo, hi, side, halo) for r in range(rows) for c in range(columns)
    ]


def _tile(
    column: int,
    row: int,
    columns: int,
    rows: int,
    lo: np.ndarray,
    hi: np.ndarray,
    side: float,
    halo: float,
) -> Tile:
    last_x, last_y = column == columns - 1, row == rows - 1
    xmax = float(hi[0]) if last_x else float(lo[0] + (column + 1) * side)
    ymax = float(hi[1]) if last_y else float(lo[1] + (row + 1) * side)
    core = Box(float(lo[0] + column * side), float(lo[1] + row * side), xmax, ymax)
    return Tile(column, row, core, core.grown(halo), last_x, last_y)

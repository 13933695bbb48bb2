"""Ground filter for bare or vegetated 2.5D slopes, needing no training: the Simple
Morphological Filter (SMRF, Pingel, Vincent & Mitchell 2013).

1. The lowest point of each square cell of side c makes a raster of minimum heights (empty
   cells filled from their nearest filled cell).
2. The raster is opened (grey erosion then dilation) with discs of radius 1, 2, … cells up
   to the largest window W. A cell whose opened height drops by more than tan(θ) × r × c
   from the previous opening, θ the steepest terrain slope, is an object (a tree, a bush,
   a boulder); an inclined plane comes out of an opening unchanged, so a steep but smooth
   slope stays ground.
3. The ground cells' minimum heights are interpolated (linearly, nearest beyond their hull)
   into the ground surface G.
4. A point is ground when |z − G(x, y)| ≤ h + s × |∇G|: the height threshold h, widened by
   s times the surface's own slope (rise over run), where a cell's height varies most.

Cells are those of one grid over all space (cell ``floor(x / c)``), so a tile with a halo
of W + a few cells and the whole cloud see the same cells around its core.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import interpolate, ndimage

from .progress import Progress

#: the surface's cells read beyond the widest window on each side: the interpolation of a
#: tile's edge uses the ground cells that far out
MARGIN_CELLS = 4


@dataclass(frozen=True)
class GroundSurface:
    """A raster of ground heights: the x, y of cell (0, 0)'s lower corner, the cell side
    (file units as the points), the heights (rows along y) and their slope (rise / run)."""

    origin_x: float
    origin_y: float
    cell_size: float
    heights: np.ndarray
    slopes: np.ndarray

    def _sample(self, raster: np.ndarray, xyz: np.ndarray) -> np.ndarray:
        """``raster`` at the points (bilinear between cell centres, nearest beyond them)."""
        col = (xyz[:, 0] - self.origin_x) / self.cell_size - 0.5
        row = (xyz[:, 1] - self.origin_y) / self.cell_size - 0.5
        return ndimage.map_coordinates(raster, [row, col], order=1, mode="nearest")

    def height_above(self, xyz: np.ndarray) -> np.ndarray:
        """Height of the points above the ground surface (negative below it)."""
        return xyz[:, 2] - self._sample(self.heights, xyz)

    def slope_at(self, xyz: np.ndarray) -> np.ndarray:
        """The surface's slope (rise / run) under the points."""
        return self._sample(self.slopes, xyz)


def lowest_raster(xyz: np.ndarray, cell_size: float):
    """The minimum height of the points in each cell of side ``cell_size`` (NaN where
    empty), with the x, y of cell (0, 0)'s lower corner."""
    first = np.floor(xyz[:, :2].min(axis=0) / cell_size)
    index = (np.floor(xyz[:, :2] / cell_size) - first).astype(np.int64)
    shape = (int(index[:, 1].max()) + 1, int(index[:, 0].max()) + 1)
    flat = index[:, 1] * shape[1] + index[:, 0]
    lowest = np.full(shape[0] * shape[1], np.inf)
    np.minimum.at(lowest, flat, xyz[:, 2])
    lowest[np.isinf(lowest)] = np.nan
    return lowest.reshape(shape), first[0] * cell_size, first[1] * cell_size


def fill_nearest(raster: np.ndarray) -> np.ndarray:
    """``raster`` with each NaN cell given its nearest filled cell's value."""
    empty = np.isnan(raster)
    if not empty.any() or empty.all():
        return raster.copy()
    _, (rows, cols) = ndimage.distance_transform_edt(empty, return_indices=True)
    return raster[rows, cols]


def disc(radius: int) -> np.ndarray:
    """The cells within ``radius`` cells of the centre of a (2 radius + 1)² window."""
    offsets = np.arange(-radius, radius + 1)
    return offsets[:, None] ** 2 + offsets[None, :] ** 2 <= radius * radius


def object_cells(lowest: np.ndarray, cell_size: float, max_window: float, slope: float):
    """The cells SMRF's progressive opening marks as objects (step 2): ``max_window`` the
    largest window radius (same units as ``cell_size``), ``slope`` tan θ (rise / run)."""
    surface = fill_nearest(lowest)
    objects = np.zeros(lowest.shape, dtype=bool)
    for radius in range(1, max(1, math.ceil(max_window / cell_size)) + 1):
        opened = ndimage.grey_opening(surface, footprint=disc(radius), mode="nearest")
        objects |= surface - opened > slope * radius * cell_size
        surface = opened
    return objects


def interpolate_cells(values: np.ndarray, known: np.ndarray) -> np.ndarray:
    """The raster of ``values`` at the ``known`` cells interpolated linearly to every cell
    (nearest known cell beyond their convex hull)."""
    if known.sum() < 3:
        return fill_nearest(np.where(known, values, np.nan))
    rows, cols = np.nonzero(known)
    points = np.column_stack([rows, cols]).astype(float)
    grid_rows, grid_cols = np.indices(values.shape)
    try:
        linear = interpolate.griddata(points, values[known], (grid_rows, grid_cols), "linear")
    except Exception:  # noqa: BLE001 - the known cells on one line: qhull finds no triangle
        linear = np.full(values.shape, np.nan)
    nearest = fill_nearest(np.where(known, values, np.nan))
    return np.where(np.isnan(linear), nearest, linear)


def ground_surface(
    xyz: np.ndarray, cell_size: float, max_window: float, slope: float
) -> GroundSurface:
    """SMRF's ground surface G (steps 1–3) of the points ``xyz`` (n, 3): cells of side
    ``cell_size``, windows up to ``max_window`` (both in the points' units), objects
    rising faster than ``slope`` (tan θ)."""
    lowest, x0, y0 = lowest_raster(xyz, cell_size)
    ground = ~np.isnan(lowest) & ~object_cells(lowest, cell_size, max_window, slope)
    heights = interpolate_cells(lowest, ground)
    gradient_rows, gradient_cols = np.gradient(heights, cell_size)
    slopes = np.hypot(gradient_rows, gradient_cols)
    return GroundSurface(x0, y0, cell_size, heights, slopes)


def ground_filter(
    xyz: np.ndarray,
    cell_size: float = 1.0,
    max_window: float = 18.0,
    slope: float = 1.0,
    height_threshold: float = 0.5,
    slope_scalar: float = 1.25,
    progress: Progress | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """SMRF (Pingel et al. 2013) of the points ``xyz`` (n, 3, metres): a mask of the ground
    points, |z − G| ≤ ``height_threshold`` + ``slope_scalar`` × |∇G| (step 4), and the
    points' height above G (m). See the module for the steps."""
    progress = Progress.optional(progress)
    xyz = np.asarray(xyz, dtype=np.float64)
    if not len(xyz):
        return np.zeros(0, dtype=bool), np.zeros(0)
    surface = ground_surface(xyz, cell_size, max_window, slope)
    progress.step(0.8)
    height = surface.height_above(xyz)
    ground = np.abs(height) <= height_threshold + slope_scalar * surface.slope_at(xyz)
    progress.step(1.0)
    return ground, height

"""Ground filter for bare or vegetated 2.5D slopes, needing no training: the Simple
Morphological Filter (SMRF, Pingel, Vincent & Mitchell 2013).

1. The lowest point of each square cell of side c makes a raster of minimum heights (empty
   cells filled from their nearest filled cell).
2. The raster is opened (grey erosion then dilation) with discs of radius 1, 2, … cells up
   to the largest window W. A cell whose opened height drops by more than tan(θ) × r × c
   from the previous opening, θ the steepest terrain slope, is an object (a tree, a bush,
   a boulder); an inclined plane comes out of an opening unchanged, so a steep but smooth
   slope stays ground.
3. The ground cells' lowest points are interpolated (linearly between them, at their own
   positions, not their cells' centres, so that a steep plane is kept exactly; nearest
   beyond their hull) into the ground surface G.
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


@dataclass(frozen=True)
class GroundSurface:
    """The ground surface: the lowest point of each ground cell (``points``, (k, 3)),
    interpolated linearly between them, and the slope (rise / run) of that surface on a
    raster of cells of ``cell_size`` whose cell (0, 0) has its lower corner at
    (``origin_x``, ``origin_y``)."""

    points: np.ndarray
    origin_x: float
    origin_y: float
    cell_size: float
    slopes: np.ndarray

    def heights(self, xy: np.ndarray) -> np.ndarray:
        """The surface's height at the map positions ``xy`` (n, 2): linear between the
        ground points, the nearest one's beyond their convex hull."""
        return interpolate_heights(self.points, xy)

    def height_above(self, xyz: np.ndarray) -> np.ndarray:
        """Height of the points above the ground surface (negative below it)."""
        return xyz[:, 2] - self.heights(xyz[:, :2])

    def slope_at(self, xyz: np.ndarray) -> np.ndarray:
        """The surface's slope (rise / run) under the points (bilinear between the cell
        centres, nearest beyond them)."""
        col = (xyz[:, 0] - self.origin_x) / self.cell_size - 0.5
        row = (xyz[:, 1] - self.origin_y) / self.cell_size - 0.5
        return ndimage.map_coordinates(self.slopes, [row, col], order=1, mode="nearest")


def interpolate_heights(points: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """The heights of ``points`` (k, 3) interpolated linearly (Delaunay triangles) at
    ``xy`` (n, 2), the nearest point's beyond their convex hull."""
    if len(points) == 0:
        return np.full(len(xy), np.nan)
    centre = points[:, :2].mean(axis=0)  # map coordinates are large: triangulate near 0
    known, wanted = points[:, :2] - centre, np.asarray(xy, dtype=np.float64) - centre
    nearest = interpolate.NearestNDInterpolator(known, points[:, 2])
    if len(points) < 3:
        return nearest(wanted)
    try:
        heights = interpolate.LinearNDInterpolator(known, points[:, 2])(wanted)
    except Exception:  # noqa: BLE001 - qhull finds no triangle (the points on one line)
        return nearest(wanted)
    missing = np.isnan(heights)
    heights[missing] = nearest(wanted[missing])
    return heights


def lowest_points(xyz: np.ndarray, cell_size: float):
    """The minimum height of the points in each cell of side ``cell_size`` (NaN where
    empty), the index of the point giving it (-1 where empty), and the x, y of cell
    (0, 0)'s lower corner."""
    first = np.floor(xyz[:, :2].min(axis=0) / cell_size)
    index = (np.floor(xyz[:, :2] / cell_size) - first).astype(np.int64)
    shape = (int(index[:, 1].max()) + 1, int(index[:, 0].max()) + 1)
    flat = index[:, 1] * shape[1] + index[:, 0]
    order = np.lexsort((xyz[:, 2], flat))
    starts = np.flatnonzero(np.diff(flat[order], prepend=-1))
    lowest = np.full(shape[0] * shape[1], np.nan)
    which = np.full(shape[0] * shape[1], -1, dtype=np.int64)
    which[flat[order[starts]]] = order[starts]
    lowest[flat[order[starts]]] = xyz[order[starts], 2]
    return lowest.reshape(shape), which.reshape(shape), first[0] * cell_size, first[1] * cell_size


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


def ground_surface(
    xyz: np.ndarray, cell_size: float, max_window: float, slope: float
) -> GroundSurface:
    """SMRF's ground surface G (steps 1–3) of the points ``xyz`` (n, 3): cells of side
    ``cell_size``, windows up to ``max_window`` (both in the points' units), objects
    rising faster than ``slope`` (tan θ)."""
    lowest, which, x0, y0 = lowest_points(xyz, cell_size)
    ground = ~np.isnan(lowest) & ~object_cells(lowest, cell_size, max_window, slope)
    points = xyz[which[ground]]
    rows, cols = np.indices(lowest.shape)
    centres = np.column_stack(
        [x0 + (cols.ravel() + 0.5) * cell_size, y0 + (rows.ravel() + 0.5) * cell_size]
    )
    heights = interpolate_heights(points, centres).reshape(lowest.shape)
    gradient_rows, gradient_cols = np.gradient(heights, cell_size)
    return GroundSurface(points, x0, y0, cell_size, np.hypot(gradient_rows, gradient_cols))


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

"""Uniform cell grid over a point cloud and the numba search kernels built on it.

Points are sorted by cell (cell number = column number × nz + iz), so the occupied cells of
one vertical column of cells form one contiguous run of the sorted points. Columns are
numbered tile by tile (tiles of 16 × 16 columns), so that the points a block of queries
visits stay close in memory. A search region is visited column by column: a dense index of
the columns (or two binary searches, for a sparse cloud over a huge extent) gives the run of
points of a column between two cell heights, which the caller then filters exactly. No dense
3-D cell index and no neighbour list is ever built: memory stays O(points).

Both the neighbourhood cube (morphometry, cube averaging) and the square prism (normal
distance) use this module; the numba kernels are compiled once and cached on disk.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numba import prange

from ..i18n import tr
from .jit import KERNEL_LOCK, inline_jit, jit, parallel_jit
from .progress import Canceled, Progress

#: Query points handed to one kernel call: the first call's, then doubled or halved (never
#: past the largest, nor below the smallest) so that a call takes about
#: :data:`BLOCK_SECONDS`, however many neighbours a point has and however busy the machine.
FIRST_BLOCK, SMALLEST_BLOCK, LARGEST_BLOCK = 1 << 12, 1 << 8, 1 << 16
BLOCK_SECONDS = 0.2

#: Query points per parallel work item (scratch buffers are allocated once per item).
CHUNK_SIZE = 256

#: Cell size of cube searches, as a fraction of the cube's half-side R. Measured on the
#: synthetic slope: cells of R/2 (5×5 columns) visit ~30 % fewer candidates than cells of R
#: (3×3), for 15 % less time; the prism uses cells of its base half-side r.
CUBE_CELL_FRACTION = 0.5

_MAX_CELLS = 1 << 62

#: Columns per side of a tile of the column numbering.
_TILE = 16

#: Columns always given a dense index (8 bytes each) on top of one per point.
_DENSE_COLUMNS = 1 << 22


class CellGrid(NamedTuple):
    """The arrays of a :class:`Grid` the kernels read, passed to them as one argument."""

    xyz: np.ndarray  # (n, 3) float64, the points in cell order
    keys: np.ndarray  # (m,) int64, sorted numbers of the occupied cells
    starts: np.ndarray  # (m + 1,) int64, first sorted point of each occupied cell
    columns: np.ndarray  # (nx * ny + 1,) int64, first occupied cell of each column, or (0,)
    first_cell: np.ndarray  # (3,) float64, floor(coordinate / cell_size) of cell (0, 0, 0)
    dims: np.ndarray  # (3,) int64, number of cells along x, y, z
    cell_size: float  # m


@dataclass
class Grid:
    """Points of a cloud sorted by the cell of side ``cell_size`` (m) holding them."""

    xyz: np.ndarray  # (n, 3) float64, the points in cell order
    order: np.ndarray  # (n,) int64, index in the input of each sorted point
    keys: np.ndarray  # (m,) int64, sorted numbers of the occupied cells
    starts: np.ndarray  # (m + 1,) int64, first sorted point of each occupied cell
    columns: np.ndarray  # (nx * ny + 1,) int64, first occupied cell of each column, or (0,)
    first_cell: np.ndarray  # (3,) float64, floor(coordinate / cell_size) of cell (0, 0, 0)
    dims: np.ndarray  # (3,) int64, number of cells along x, y, z
    cell_size: float

    @property
    def cells(self) -> CellGrid:
        """The grid as the kernels take it."""
        return CellGrid(
            self.xyz,
            self.keys,
            self.starts,
            self.columns,
            self.first_cell,
            self.dims,
            self.cell_size,
        )


@inline_jit
def _column_number(ix, iy, dims):
    """Number of column (ix, iy), tile-major (``dims`` x and y are multiples of the tile)."""
    return (
        ((ix // _TILE) * (dims[1] // _TILE) + iy // _TILE) * (_TILE * _TILE)
        + (ix % _TILE) * _TILE
        + iy % _TILE
    )


@jit
def _cell_numbers(xyz, first_cell, cell_size, dims):
    keys = np.empty(xyz.shape[0], dtype=np.int64)
    for i in range(xyz.shape[0]):
        ix = np.int64(np.floor(xyz[i, 0] / cell_size) - first_cell[0])
        iy = np.int64(np.floor(xyz[i, 1] / cell_size) - first_cell[1])
        iz = np.int64(np.floor(xyz[i, 2] / cell_size) - first_cell[2])
        keys[i] = _column_number(ix, iy, dims) * dims[2] + iz
    return keys


@jit
def _cell_runs(sorted_keys):
    n = sorted_keys.shape[0]
    count = 1 if n else 0
    for i in range(1, n):
        if sorted_keys[i] != sorted_keys[i - 1]:
            count += 1
    keys = np.empty(count, dtype=np.int64)
    starts = np.empty(count + 1, dtype=np.int64)
    j = 0
    for i in range(n):
        if i == 0 or sorted_keys[i] != sorted_keys[i - 1]:
            keys[j] = sorted_keys[i]
            starts[j] = i
            j += 1
    starts[count] = n
    return keys, starts


@parallel_jit
def _gather_rows(xyz, order):
    """``xyz[order]`` for (n, 3) points, in parallel (5× faster than numpy's indexing)."""
    out = np.empty((order.shape[0], 3))
    for i in prange(order.shape[0]):
        j = order[i]
        out[i, 0] = xyz[j, 0]
        out[i, 1] = xyz[j, 1]
        out[i, 2] = xyz[j, 2]
    return out


def bounds(*clouds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper corners (3,) of the points of all ``clouds`` ((n, 3) each)."""
    filled = [c for c in clouds if len(c)]
    if not filled:
        return np.zeros(3), np.zeros(3)
    return (
        np.min([c.min(axis=0) for c in filled], axis=0),
        np.max([c.max(axis=0) for c in filled], axis=0),
    )


#: Point pairs a cube search may visit before it is refused as a mistaken size (at a few
#: hundred million pairs per second here, about 5–10 minutes).
MAX_CUBE_PAIRS = 1e11


def check_cube_size(xyz, half_side, what, samples=64, subset=200_000):
    """Refuse (ValueError) a cube of ``half_side`` (m) holding so many points that the search
    would run for a very long time, e.g. R typed in centimetres. The mean count in the cube
    around ``samples`` random points, counted on a random ``subset`` of the cloud and scaled
    up, times the number of points must stay below MAX_CUBE_PAIRS."""
    count = xyz.shape[0]
    if float(count) * count <= MAX_CUBE_PAIRS:
        return
    rng = np.random.default_rng(0)
    candidates = xyz[rng.choice(count, min(subset, count), replace=False)]
    inside = [
        np.count_nonzero(np.all(np.abs(candidates - point) <= half_side, axis=1))
        for point in xyz[rng.choice(count, samples, replace=False)]
    ]
    neighbours = float(np.mean(inside)) * count / candidates.shape[0]
    if neighbours * count > MAX_CUBE_PAIRS:
        raise ValueError(
            tr(
                "With a {what} of {size:g} m each point has about {neighbours:,.0f} neighbours: "
                "the search would visit about {pairs:.1e} pairs of points and run for a very "
                "long time. Choose a smaller {what} (10 to a few hundred neighbours is usual; "
                "the thesis used 0.5–1 m on TLS and UAV clouds)."
            ).format(what=what, size=half_side, neighbours=neighbours, pairs=neighbours * count)
        )


def build_grid(
    xyz: np.ndarray, cell_size: float, corners=None, progress: Progress | None = None
) -> Grid:
    """Sort the points ``xyz`` (n, 3) by cells of side ``cell_size`` (m).

    ``corners`` (lower, upper), covering ``xyz``, puts several clouds on the same cells.
    ``progress`` is stepped between the phases (about 0.5 s apart at 10 M points).

    The cells are those of one grid over all space (cell ``floor(x / cell_size)`` along
    each axis), whatever part of a cloud is sorted: a tile of a cloud and the whole cloud
    put a point and its neighbours in the same cells, so the kernels visit the neighbours
    in the same order (cell after cell, then in input order) and their sums are the same
    to the last bit.
    """
    progress = Progress.optional(progress)
    if not cell_size > 0:
        raise ValueError("The cell size must be positive.")
    xyz = np.ascontiguousarray(xyz, dtype=np.float64)
    lower, upper = bounds(xyz) if corners is None else corners
    first_cell = np.floor(np.asarray(lower, dtype=np.float64) / cell_size)
    dims = (np.floor(np.asarray(upper, dtype=np.float64) / cell_size) - first_cell + 1).astype(
        np.int64
    )
    dims[:2] = -(-dims[:2] // _TILE) * _TILE
    if float(np.prod(dims.astype(np.float64))) >= _MAX_CELLS:
        raise ValueError("The cloud is too large for this cell size.")
    keys = _cell_numbers(xyz, first_cell, float(cell_size), dims)
    progress.step(0.2)
    order = np.argsort(keys, kind="stable")
    progress.step(0.6)
    keys = keys[order]
    cell_keys, starts = _cell_runs(keys)
    del keys
    column_count = int(dims[0] * dims[1])
    if column_count <= xyz.shape[0] + _DENSE_COLUMNS:
        columns = np.searchsorted(cell_keys, np.arange(column_count + 1) * dims[2])
    else:  # sparse cloud over a huge extent: columns are found by binary search
        columns = np.empty(0, dtype=np.int64)
    progress.step(0.8)
    with KERNEL_LOCK:
        sorted_xyz = _gather_rows(xyz, order)
    progress.step(1.0)
    return Grid(sorted_xyz, order, cell_keys, starts, columns, first_cell, dims, float(cell_size))


@inline_jit
def _cell_index(value, first_cell, cell_size, size):
    """Index of the cell holding coordinate ``value``, clamped to ``[-1, size]``."""
    i = np.floor(value / cell_size) - first_cell
    if i < -1.0:
        return np.int64(-1)
    if i > size:
        return np.int64(size)
    return np.int64(i)


@inline_jit
def _column_run(grid, ix, iy, iz_low, iz_high):
    """Sorted-point run ``(first, end)`` of column (ix, iy) between two cell heights."""
    keys, starts, columns, dims = grid.keys, grid.starts, grid.columns, grid.dims
    column = _column_number(ix, iy, dims)
    low = column * dims[2] + iz_low
    high = column * dims[2] + iz_high
    if columns.shape[0] == 0:
        a = np.searchsorted(keys, low, side="left")
        b = np.searchsorted(keys, high, side="right")
        return starts[a], starts[b]
    a = columns[column]
    b = columns[column + 1]
    if b - a > 8:  # tall column (cliff): binary search within it
        return (
            starts[a + np.searchsorted(keys[a:b], low, side="left")],
            starts[a + np.searchsorted(keys[a:b], high, side="right")],
        )
    while a < b and keys[a] < low:
        a += 1
    first = a
    while a < b and keys[a] <= high:
        a += 1
    return starts[first], starts[a]


@inline_jit
def _append_run(grid, ix, iy, iz_low, iz_high, runs, count):
    """Append the run of column (ix, iy) between two cell heights to the first ``count``
    rows of ``runs`` when it holds points; returns the new count."""
    first, end = _column_run(grid, ix, iy, iz_low, iz_high)
    if end > first:
        runs[count, 0] = first
        runs[count, 1] = end
        count += 1
    return count


@inline_jit
def box_runs(grid, low, high, runs):
    """Point runs of the cells of ``grid`` (a :class:`CellGrid`) overlapping the box
    ``[low, high]``; returns their count."""
    first, dims, cell_size = grid.first_cell, grid.dims, grid.cell_size
    ix0 = max(_cell_index(low[0], first[0], cell_size, dims[0]), 0)
    ix1 = min(_cell_index(high[0], first[0], cell_size, dims[0]), dims[0] - 1)
    iy0 = max(_cell_index(low[1], first[1], cell_size, dims[1]), 0)
    iy1 = min(_cell_index(high[1], first[1], cell_size, dims[1]), dims[1] - 1)
    iz0 = max(_cell_index(low[2], first[2], cell_size, dims[2]), 0)
    iz1 = min(_cell_index(high[2], first[2], cell_size, dims[2]), dims[2] - 1)
    count = np.int64(0)
    if iz0 > iz1:
        return count
    for ix in range(ix0, ix1 + 1):
        for iy in range(iy0, iy1 + 1):
            count = _append_run(grid, ix, iy, iz0, iz1, runs, count)
    return count


@inline_jit
def cube_runs(grid, centre, half_side, low, high, runs):
    """:func:`box_runs` of the cube of ``half_side`` (m) around ``centre`` (3,), widened by a
    hair so that points on its faces are candidates; ``low``/``high`` (3,) are scratch."""
    pad = 1e-6 * grid.cell_size
    for k in range(3):
        low[k] = centre[k] - half_side - pad
        high[k] = centre[k] + half_side + pad
    return box_runs(grid, low, high, runs)


def box_scratch_rows(half_side: float, cell_size: float) -> int:
    """Rows of the ``runs`` buffer :func:`box_runs` needs for a cube of ``half_side``, and
    :func:`cell_cube_runs` for the cubes around the points of one cell (one cell wider)."""
    per_axis = int(np.floor(2.0 * half_side * (1.0 + 1e-6) / cell_size)) + 4
    return per_axis * per_axis


@inline_jit
def cell_cube_runs(grid, first, end, half_side, ranges, shell, inner):
    """Candidate runs shared by the cubes of ``half_side`` (m) around each of the points
    ``first``..``end - 1`` of ``grid`` (the points of one cell), split in two.

    ``inner`` gets the runs of the block of cells lying wholly inside every one of those
    cubes (by more than a hair, 1e-6 cell: rounding cannot move a point out), whose points
    need no test; ``shell`` gets the runs of the other cells overlapping the union of the
    cubes (faces widened by a hair, as :func:`cube_runs`), to be tested point by point.
    ``ranges`` (4, 3) int64 is scratch (the candidate and inner cell ranges along each
    axis); ``shell`` needs twice the rows of :func:`box_scratch_rows`, ``inner`` once.
    Returns ``(shell count, inner count)``. Shared by the queries of one cell, the search
    of their columns is done once per cell instead of once per query.
    """
    xyz, origin, dims, cell_size = grid.xyz, grid.first_cell, grid.dims, grid.cell_size
    pad = 1e-6 * cell_size
    has_inner = True
    for k in range(3):
        low = xyz[first, k]
        high = low
        for j in range(first + 1, end):
            low = min(low, xyz[j, k])
            high = max(high, xyz[j, k])
        ranges[0, k] = max(_cell_index(low - half_side - pad, origin[k], cell_size, dims[k]), 0)
        ranges[1, k] = min(
            _cell_index(high + half_side + pad, origin[k], cell_size, dims[k]), dims[k] - 1
        )
        # cell c is inner when its lower face >= high - R + pad and upper face <= low + R - pad
        ranges[2, k] = max(
            np.int64(np.ceil((high - half_side + pad) / cell_size - origin[k])), ranges[0, k]
        )
        ranges[3, k] = min(
            np.int64(np.floor((low + half_side - pad) / cell_size - origin[k])) - 1, ranges[1, k]
        )
        has_inner = has_inner and ranges[2, k] <= ranges[3, k]
    shells = np.int64(0)  # not a literal 0: the helpers it feeds compile once
    inners = np.int64(0)
    for ix in range(ranges[0, 0], ranges[1, 0] + 1):
        for iy in range(ranges[0, 1], ranges[1, 1] + 1):
            if (
                has_inner
                and ranges[2, 0] <= ix <= ranges[3, 0]
                and ranges[2, 1] <= iy <= ranges[3, 1]
            ):
                shells = _append_run(grid, ix, iy, ranges[0, 2], ranges[2, 2] - 1, shell, shells)
                inners = _append_run(grid, ix, iy, ranges[2, 2], ranges[3, 2], inner, inners)
                shells = _append_run(grid, ix, iy, ranges[3, 2] + 1, ranges[1, 2], shell, shells)
            else:
                shells = _append_run(grid, ix, iy, ranges[0, 2], ranges[1, 2], shell, shells)
    return shells, inners


@inline_jit
def cell_of_point(starts, point):
    """The occupied cell holding sorted point ``point`` (its index in ``starts``)."""
    return np.searchsorted(starts, point, side="right") - 1


def prism_scratch_rows(half_base: float, half_length: float, cell_size: float) -> int:
    """Rows of the buffers :func:`prism_columns` needs for a prism of these half sizes."""
    return box_scratch_rows(half_base * np.sqrt(2.0) + half_length, cell_size)


@jit
def _widen_heights(keys, columns, nz, heights):
    for c in range(columns.shape[0] - 1):
        if columns[c] < columns[c + 1]:
            heights[c, 0] = min(heights[c, 0], keys[columns[c]] - c * nz)
            heights[c, 1] = max(heights[c, 1], keys[columns[c + 1] - 1] - c * nz)


def column_heights(*grids: Grid) -> np.ndarray:
    """Lowest and highest occupied cell height of each column (ncolumns, 2) int64 over
    ``grids`` (on the same cells; empty columns get low > high), for :func:`prism_columns`
    to skip the columns a prism crosses above or below every point; (0, 2) when a grid has
    no dense column index (sparse cloud over a huge extent)."""
    if any(grid.columns.size == 0 for grid in grids):
        return np.empty((0, 2), dtype=np.int64)
    nz = int(grids[0].dims[2])
    heights = np.empty((grids[0].columns.size - 1, 2), dtype=np.int64)
    heights[:, 0] = nz
    heights[:, 1] = -1
    for grid in grids:
        _widen_heights(grid.keys, grid.columns, nz, heights)
    return heights


@inline_jit
def _slab_interval(offset, spread, w, half_width, pad):
    """Values of the coordinate of weight ``w`` along which the slab |a + c·w| ≤ half_width
    may hold a point, a ranging over ``offset`` ± ``spread`` (the slab's other terms over a
    cell); (−inf, inf) when ``w`` is about 0 and the slab is met, (inf, −inf) when missed."""
    if abs(w) > 1e-12:
        first = (-half_width - pad - offset - spread) / w
        second = (half_width + pad - offset + spread) / w
        return min(first, second), max(first, second)
    if offset - spread > half_width + pad or offset + spread < -half_width - pad:
        return np.inf, -np.inf
    return -np.inf, np.inf


@inline_jit
def prism_columns(grid, heights, p, n, u, v, half_base, half_length, columns):
    """Columns of cells of ``grid`` the prism centred on ``p`` may cross, each with its range
    of cell heights, in ``columns`` (rows ``ix, iy, iz_low, iz_high``); returns their count.

    The prism has axis ``n``, square base of half-side ``half_base`` spanned by ``u``
    (horizontal) and ``v`` (all unit vectors) and half-length ``half_length``. Its shadow on
    the ground is a rectangle, |·u| ≤ half_base across and |·d| ≤ half_length·|n_xy| +
    half_base·|n_z| along the horizontal d ⊥ u: each row of columns (one ix) takes the iy
    between the two slabs. In a column, the heights are those where the slabs of n and v
    (|·n| ≤ half_length, |·v| ≤ half_base) meet over the column's square, so a long prism
    costs the columns its shadow crosses, each a few operations, and only cells near the
    prism's hull are searched, never its bounding box. Every bound is widened by a hair
    (1e-6 cell) so that rounding loses no point on a face. Columns are listed ix-major,
    iy ascending (the order of the runs, hence of the sums, does not depend on Za).
    ``heights`` (:func:`column_heights` of the grids searched) narrows each column to its
    occupied heights, so the columns the prism crosses far above or below the surface are
    not listed.
    """
    first, dims, cell_size = grid.first_cell, grid.dims, grid.cell_size
    pad = 1e-6 * cell_size
    half = 0.5 * cell_size
    dx_, dy_ = -u[1], u[0]  # horizontal, across u
    along = half_length * np.hypot(n[0], n[1]) + half_base * abs(n[2])
    hx = half_base * (abs(u[0]) + abs(v[0])) + half_length * abs(n[0]) + pad
    hy = half_base * (abs(u[1]) + abs(v[1])) + half_length * abs(n[1]) + pad
    ix0 = max(_cell_index(p[0] - hx, first[0], cell_size, dims[0]), 0)
    ix1 = min(_cell_index(p[0] + hx, first[0], cell_size, dims[0]), dims[0] - 1)
    iy0 = max(_cell_index(p[1] - hy, first[1], cell_size, dims[1]), 0)
    iy1 = min(_cell_index(p[1] + hy, first[1], cell_size, dims[1]), dims[1] - 1)
    count = 0
    for ix in range(ix0, ix1 + 1):
        x = (first[0] + ix) * cell_size + half - p[0]  # column centre, from p
        low = -np.inf
        high = np.inf
        for wx, wy, width in ((u[0], u[1], half_base), (dx_, dy_, along)):
            a, b = _slab_interval(x * wx, half * abs(wx), wy, width, pad)
            low = max(low, a)
            high = min(high, b)
        if low > high:
            continue
        ky0 = max(_cell_index(p[1] + low, first[1], cell_size, dims[1]), iy0)
        ky1 = min(_cell_index(p[1] + high, first[1], cell_size, dims[1]), iy1)
        for iy in range(ky0, ky1 + 1):
            y = (first[1] + iy) * cell_size + half - p[1]
            z_low = -np.inf
            z_high = np.inf
            for w, width in ((n, half_length), (v, half_base)):
                a, b = _slab_interval(
                    x * w[0] + y * w[1], half * (abs(w[0]) + abs(w[1])), w[2], width, pad
                )
                z_low = max(z_low, a)
                z_high = min(z_high, b)
            if z_low > z_high:
                continue
            kz0 = max(_cell_index(p[2] + z_low, first[2], cell_size, dims[2]), 0)
            kz1 = min(_cell_index(p[2] + z_high, first[2], cell_size, dims[2]), dims[2] - 1)
            if heights.shape[0]:
                column = _column_number(ix, iy, dims)
                kz0 = max(kz0, heights[column, 0])
                kz1 = min(kz1, heights[column, 1])
            if kz0 > kz1:
                continue
            columns[count, 0] = ix
            columns[count, 1] = iy
            columns[count, 2] = kz0
            columns[count, 3] = kz1
            count += 1
    return count


@jit
def prism_axes(n, u, v):
    """Fill the base axes ``u``, ``v`` (3,) of the prism of unit axis ``n`` (3,): u = n × z
    normalised (the horizontal strike direction; +x when n is vertical), v = n × u."""
    horizontal = np.hypot(n[0], n[1])
    if horizontal > 1e-12:
        u[0] = n[1] / horizontal
        u[1] = -n[0] / horizontal
    else:
        u[0] = 1.0
        u[1] = 0.0
    u[2] = 0.0
    v[0] = n[1] * u[2] - n[2] * u[1]
    v[1] = n[2] * u[0] - n[0] * u[2]
    v[2] = n[0] * u[1] - n[1] * u[0]


@inline_jit
def column_runs(grid, columns, count, runs):
    """Point runs of the first ``count`` ``columns`` (from :func:`prism_columns`) between
    their cell heights; returns their count."""
    found = np.int64(0)
    for c in range(count):
        found = _append_run(
            grid, columns[c, 0], columns[c, 1], columns[c, 2], columns[c, 3], runs, found
        )
    return found


@inline_jit
def chunk_count(first, end):
    """Parallel work items of the queries ``first``..``end - 1``, CHUNK_SIZE each."""
    return (end - first + CHUNK_SIZE - 1) // CHUNK_SIZE


@inline_jit
def chunk_queries(first, end, item):
    """First and end (excluded) query of work item ``item`` (see :func:`chunk_count`)."""
    return first + item * CHUNK_SIZE, min(first + (item + 1) * CHUNK_SIZE, end)


def run_blocks(kernel, count: int, arguments: tuple, progress: Progress | None = None) -> None:
    """Call ``kernel(*arguments, first, end)`` over ``count`` queries in blocks.

    The kernel call holds :data:`KERNEL_LOCK`; ``progress.step`` runs between blocks, sized
    to take about :data:`BLOCK_SECONDS` each, so a cancellation is seen within a fraction
    of a second, and once more when the lock is won: a task that waited for another's
    block does not start one after a cancel.
    """
    progress = Progress.optional(progress)
    first, size = 0, FIRST_BLOCK
    while first < count:
        end = min(first + size, count)
        with KERNEL_LOCK:
            if progress.canceled():
                raise Canceled()
            start = time.perf_counter()
            kernel(*arguments, first, end)
            seconds = time.perf_counter() - start
        progress.step(end / count)
        first = end
        if seconds < 0.5 * BLOCK_SECONDS:
            size = min(2 * size, LARGEST_BLOCK)
        elif seconds > 2.0 * BLOCK_SECONDS:
            size = max(size // 2, SMALLEST_BLOCK)


@jit
def _prism_candidates(grid, heights, points, normals, half_base, half_length, rows):
    """Candidate points the prism search visits (the runs of :func:`column_runs`) in one
    grid for each of ``points`` (k, 3) with its ``normals`` (k, 3, unit)."""
    visited = np.zeros(points.shape[0])
    runs = np.empty((rows, 2), dtype=np.int64)
    columns = np.empty((rows, 4), dtype=np.int64)
    u = np.empty(3)
    v = np.empty(3)
    for i in range(points.shape[0]):
        n = normals[i]
        prism_axes(n, u, v)
        count = prism_columns(grid, heights, points[i], n, u, v, half_base, half_length, columns)
        found = column_runs(grid, columns, count, runs)
        for r in range(found):
            visited[i] += runs[r, 1] - runs[r, 0]
    return visited


def prism_search_work(grids, points, normals, half_base, half_length, samples=256):
    """Work of one prism search (base half-side ``half_base``, half-length ``half_length``,
    m) over ``grids`` (the clouds searched, on cells of ``half_base``), as the search does
    it: the cell columns of the prism's bounding block (at most :func:`prism_scratch_rows`,
    scanned in each grid) plus the candidate points in the cells the prism crosses along
    its normal, counted exactly for ``samples`` random ``points`` (k, 3) with their
    ``normals`` (k, 3; NaN normals skipped) and averaged."""
    cell_size = grids[0].cell_size
    rows = prism_scratch_rows(half_base, half_length, cell_size)
    columns = min(float(rows), float(grids[0].dims[0]) * float(grids[0].dims[1]))
    work = len(grids) * columns
    lengths = np.linalg.norm(normals, axis=1)
    usable = np.flatnonzero(lengths > 0)
    if not usable.size:
        return work
    pick = np.random.default_rng(0).choice(usable, min(samples, usable.size), replace=False)
    unit = np.ascontiguousarray(normals[pick] / lengths[pick, None])
    where = np.ascontiguousarray(points[pick], dtype=np.float64)
    for grid in grids:
        visited = _prism_candidates(
            grid.cells, column_heights(grid), where, unit, half_base, half_length, rows
        )
        work += float(np.mean(visited))
    return work


def check_prism_size(grids, points, normals, half_base, half_length, queries=None):
    """Refuse (ValueError) a prism whose search would run for a very long time, e.g. r typed
    in millimetres or Za in centimetres: :func:`prism_search_work` times ``queries``
    (default: the number of ``points``) must stay below MAX_CUBE_PAIRS. The columns are
    checked first, so that an absurd size is refused before any scratch buffer is made."""
    queries = points.shape[0] if queries is None else int(queries)
    columns = min(
        float(prism_scratch_rows(half_base, half_length, grids[0].cell_size)),
        float(grids[0].dims[0]) * float(grids[0].dims[1]),
    )
    total_points = float(sum(grid.xyz.shape[0] for grid in grids))
    if queries * (len(grids) * columns + total_points) <= MAX_CUBE_PAIRS:
        return
    per_query = len(grids) * columns
    if queries * per_query <= MAX_CUBE_PAIRS:
        per_query = prism_search_work(grids, points, normals, half_base, half_length)
    if queries * per_query > MAX_CUBE_PAIRS:
        raise ValueError(
            tr(
                "With a prism size of r = {base:g} m and Za = {length:g} m the search of each "
                "of the {count:,} points visits about {visits:,.0f} points and cell columns: "
                "about {total:.1e} in all, a very long run. Choose a smaller prism base "
                "half-side r or length Za (r of a few point spacings, Za a little more than "
                "twice the largest change; the thesis used r = 0.5 m and Za = 5 m on TLS and "
                "UAV clouds)."
            ).format(
                base=half_base,
                length=2 * half_length,
                count=queries,
                visits=per_query,
                total=queries * per_query,
            )
        )

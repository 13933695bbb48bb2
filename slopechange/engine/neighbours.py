"""The k nearest neighbours of query points among a cloud, on the cell grid of ``grid.py``.

A query visits the cells of a box of half-side h around it and keeps its k closest points;
when the k-th closest lies farther than h (a point outside the box could be closer), h is
doubled and the box visited again, up to the largest distance searched. A first h close to
the typical distance of the k-th neighbour (:func:`search_start`) makes one visit the rule.
Used by registration (the nearest reference point, k = 1) and cleaning (statistical outlier
removal, isolated points).
"""

from __future__ import annotations

import numpy as np
from numba import prange

from ..i18n import tr
from .grid import Grid, build_grid, chunk_count, chunk_queries, cube_runs, run_blocks
from .jit import jit, parallel_jit
from .progress import Progress


@jit
def _insert(best_d2, best_j, found, k, d2, j):
    """Insert the point ``j`` at squared distance ``d2`` into the ascending lists of the
    ``found`` closest so far (at most ``k``); returns the new count."""
    if found == k:
        if d2 >= best_d2[k - 1]:
            return found
        slot = k - 1
    else:
        slot = found
        found += 1
    while slot > 0 and best_d2[slot - 1] > d2:
        best_d2[slot] = best_d2[slot - 1]
        best_j[slot] = best_j[slot - 1]
        slot -= 1
    best_d2[slot] = d2
    best_j[slot] = j
    return found


@parallel_jit
def _knn_kernel(grid, queries, k, start_half, max_distance, skip_self, distance, index, first, end):
    gxyz, cell_size = grid.xyz, grid.cell_size
    pad = 1e-6 * cell_size
    max2 = max_distance * max_distance
    for item in prange(chunk_count(first, end)):
        rows = (np.int64(np.floor(2.0 * start_half / cell_size)) + 3) ** 2
        runs = np.empty((rows, 2), dtype=np.int64)
        low = np.empty(3)
        high = np.empty(3)
        best_d2 = np.empty(k)
        best_j = np.empty(k, dtype=np.int64)
        start, stop = chunk_queries(first, end, item)
        for i in range(start, stop):
            h = min(start_half, max_distance)
            while True:
                need = (np.int64(np.floor(2.0 * (h + pad) / cell_size)) + 3) ** 2
                if need > runs.shape[0]:
                    runs = np.empty((need, 2), dtype=np.int64)
                nruns = cube_runs(grid, queries[i], h, low, high, runs)
                found = 0
                for r in range(nruns):
                    for j in range(runs[r, 0], runs[r, 1]):
                        if skip_self and j == i:
                            continue
                        dx = gxyz[j, 0] - queries[i, 0]
                        dy = gxyz[j, 1] - queries[i, 1]
                        dz = gxyz[j, 2] - queries[i, 2]
                        d2 = dx * dx + dy * dy + dz * dz
                        if d2 <= max2:
                            found = _insert(best_d2, best_j, found, k, d2, j)
                # Every point within h of the query lies in the box: the list is final when
                # its k-th point is within h, or when h reached the largest distance.
                if (found == k and best_d2[k - 1] <= h * h) or h >= max_distance:
                    break
                h = min(2.0 * h, max_distance)
            for m in range(k):
                if m < found:
                    distance[i, m] = np.sqrt(best_d2[m])
                    index[i, m] = best_j[m]
                else:
                    distance[i, m] = np.inf
                    index[i, m] = -1


def typical_spacing(xyz: np.ndarray) -> float:
    """Typical distance (m) between neighbouring points of a surface cloud: the square root of
    the area per point, the area being the product of the two largest extents of the box
    around the points (a slope, a cliff face). Only a first guess for the searches."""
    if xyz.shape[0] < 2:
        return 1.0
    extents = np.sort(np.ptp(xyz, axis=0))
    area = extents[1] * extents[2]
    spacing = np.sqrt(area / xyz.shape[0]) if area > 0 else extents[2] / xyz.shape[0]
    return float(spacing) if spacing > 0 else 1.0


def search_start(spacing: float, k: int) -> float:
    """First half-side (m) of the search box: about 1.5 times the radius of the disc holding
    k points of a surface whose points are ``spacing`` apart."""
    return 1.5 * spacing * np.sqrt(max(k, 1) / np.pi) + spacing


def neighbour_grid(
    xyz: np.ndarray, k: int, progress: Progress | None = None, spacing: float | None = None
) -> Grid:
    """The cell grid of ``xyz`` for k-nearest searches: cells as wide as :func:`search_start`.
    ``spacing`` (m): the points' typical spacing when they are patches picked from a cloud
    (default: :func:`typical_spacing` of ``xyz``)."""
    spacing = typical_spacing(xyz) if spacing is None else spacing
    return build_grid(xyz, search_start(spacing, k), progress=progress)


def nearest_neighbours(
    grid: Grid,
    queries: np.ndarray | None,
    k: int,
    max_distance: float = np.inf,
    progress: Progress | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Distances (m) and grid indices of the ``k`` nearest points of ``grid`` to each query,
    nearest first, within ``max_distance`` (m); missing neighbours are inf and -1.

    ``queries`` (q, 3); None queries the grid's own points in grid order (``grid.xyz``),
    each point not counting as its own neighbour. Indices are rows of ``grid.xyz``
    (``grid.order`` gives the input rows).
    """
    if int(k) < 1:
        raise ValueError(tr("The number of neighbours must be at least 1."))
    skip_self = queries is None
    queries = grid.xyz if skip_self else np.ascontiguousarray(queries, dtype=np.float64)
    count = queries.shape[0]
    distance = np.empty((count, int(k)))
    index = np.empty((count, int(k)), dtype=np.int64)
    if max_distance == np.inf and grid.xyz.shape[0]:
        max_distance = float(np.linalg.norm(grid.dims * grid.cell_size)) + grid.cell_size
    arguments = (
        grid.cells,
        queries,
        int(k),
        float(grid.cell_size),
        float(max_distance),
        skip_self,
        distance,
        index,
    )
    run_blocks(_knn_kernel, count, arguments, progress)
    return distance, index

"""Cluster analysis of the significant points into change zones (thesis 4.3.1).

The thesis links a point to the current cluster when its smallest distance to it is below
F × mean(minDist). :func:`single_linkage` gives the same zones independent of point order:
two points share a zone when a chain of points with gaps ≤ the link distance joins them.
:func:`dbscan` is the density-based alternative that leaves isolated points out.

Both work on a grid of cubic cells of side d/√3 (d = link distance or eps): any two points
of one cell are within d, so a cell is linked as a whole, and only cells at most two cells
apart need a point-pair test, which stops at the first pair found. Points are first put in
lexicographic (x, y, z) order and zones numbered by descending size, ties by their smallest
point, so shuffling the input does not change the zones nor their numbers.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from ..i18n import tr
from .jit import jit
from .progress import Progress

_REACH = 2  # cells of side d/√3 within distance d of a cell: at most 2 cells away per axis
_CELLS_PER_CHUNK = 1 << 16
_QUERY_CHUNK = 1 << 18


def _check_xyz(xyz) -> np.ndarray:
    xyz = np.ascontiguousarray(xyz, dtype=np.float64)
    if xyz.ndim != 2 or xyz.shape[1] != 3:
        raise ValueError("Point coordinates must be an (n, 3) array of x, y, z.")
    if not np.isfinite(xyz).all():
        raise ValueError("Point coordinates contain NaN or infinite values.")
    return xyz


def _check_distance(value: float, name: str) -> float:
    if not np.isfinite(value) or value <= 0:
        raise ValueError(
            tr("The {name} must be a positive number of metres (got {value}).").format(
                name=name, value=value
            )
        )
    return float(value)


def mean_nearest_neighbour_distance(xyz, progress=None) -> float:
    """Mean over the points of the distance (m) to their nearest other point (thesis
    mean(minDist)); NaN for fewer than two points."""
    xyz = _check_xyz(xyz)
    progress = Progress.optional(progress)
    if xyz.shape[0] < 2:
        return float("nan")
    tree = cKDTree(xyz)
    total = 0.0
    for start in range(0, xyz.shape[0], _QUERY_CHUNK):
        distances, _ = tree.query(xyz[start : start + _QUERY_CHUNK], k=2, workers=-1)
        total += distances[:, 1].sum()
        progress.step(min(start + _QUERY_CHUNK, xyz.shape[0]) / xyz.shape[0])
    return float(total / xyz.shape[0])


class _CellGrid:
    """Points (in canonical order) grouped by cubic cell: CSR cells sorted by (i, j, k)."""

    def __init__(self, xyz: np.ndarray, side: float):
        self.origin = xyz.min(axis=0)
        self.side = side
        ijk = self.cell_of(xyz)
        self.dims = ijk.max(axis=0) + 1
        if float(np.prod(self.dims.astype(np.float64))) >= 2.0**62:
            raise ValueError(tr("The link distance is too small for the extent of the points."))
        key = (ijk[:, 0] * self.dims[1] + ijk[:, 1]) * self.dims[2] + ijk[:, 2]
        self.order = np.argsort(key, kind="stable")
        sorted_key = key[self.order]
        first = np.flatnonzero(np.r_[True, sorted_key[1:] != sorted_key[:-1]])
        self.keys = sorted_key[first]
        self.start = np.r_[first, key.size].astype(np.int64)
        self.points = np.ascontiguousarray(xyz[self.order])

    def cell_of(self, xyz: np.ndarray) -> np.ndarray:
        return np.floor((xyz - self.origin) / self.side).astype(np.int64)

    @property
    def n_cells(self) -> int:
        return self.keys.size


@jit
def _find(parent, i):
    root = i
    while parent[root] != root:
        root = parent[root]
    while parent[i] != root:
        up = parent[i]
        parent[i] = root
        i = up
    return root


@jit
def _any_pair_within(points, a0, a1, b0, b1, limit2):
    for i in range(a0, a1):
        xi, yi, zi = points[i, 0], points[i, 1], points[i, 2]
        for j in range(b0, b1):
            dx = points[j, 0] - xi
            dy = points[j, 1] - yi
            dz = points[j, 2] - zi
            if dx * dx + dy * dy + dz * dz <= limit2:
                return True
    return False


#: Cells at most _REACH cells away along each axis: the stencil of every cell search.
_STENCIL = (2 * _REACH + 1) ** 3


@jit
def _cell_ijk(key, dims):
    """Cell indices (i, j, k) of the cell number ``key`` of a grid of ``dims`` cells."""
    nz = dims[2]
    return key // (nz * dims[1]), (key // nz) % dims[1], key % nz


@jit
def _neighbour_cells(keys, dims, i, j, k, forward, found):
    """Occupied cells (rows of the sorted cell numbers ``keys``) at most _REACH cells away
    from cell (i, j, k) along each axis, which may lie outside the grid; fills ``found``
    (_STENCIL,) in ascending order and returns their count. ``forward`` keeps only the
    cells whose column (i, j) comes at or after the cell's own, so a pass over all cells
    meets each pair of neighbouring columns once."""
    ny, nz = dims[1], dims[2]
    k_lo = max(k - _REACH, 0)
    k_hi = min(k + _REACH, nz - 1)
    count = 0
    if k_lo > k_hi:
        return 0
    for di in range(0 if forward else -_REACH, _REACH + 1):
        ii = i + di
        if ii < 0 or ii >= dims[0]:
            continue
        for dj in range(-_REACH, _REACH + 1):
            jj = j + dj
            if (forward and di == 0 and dj < 0) or jj < 0 or jj >= ny:
                continue
            base = (ii * ny + jj) * nz
            d = np.searchsorted(keys, base + k_lo)
            while d < keys.shape[0] and keys[d] <= base + k_hi:
                found[count] = d
                count += 1
                d += 1
    return count


@jit
def _link_cells(keys, start, points, dims, limit2, parent, c0, c1):
    """Union the cells c0..c1-1 with later cells holding a pair of points within the limit."""
    found = np.empty(_STENCIL, dtype=np.int64)
    for c in range(c0, c1):
        i, j, k = _cell_ijk(keys[c], dims)
        for f in range(_neighbour_cells(keys, dims, i, j, k, True, found)):
            d = found[f]
            if d > c:
                rc = _find(parent, c)
                rd = _find(parent, d)
                if rc != rd and _any_pair_within(
                    points, start[c], start[c + 1], start[d], start[d + 1], limit2
                ):
                    parent[max(rc, rd)] = min(rc, rd)


@jit
def _count_neighbours(keys, start, points, dims, limit2, enough, c0, c1, counts):
    """Neighbours within the limit of each point of cells c0..c1-1, counted up to enough."""
    found = np.empty(_STENCIL, dtype=np.int64)
    for c in range(c0, c1):
        for p in range(start[c], start[c + 1]):
            counts[p] = start[c + 1] - start[c] - 1
        i, j, k = _cell_ijk(keys[c], dims)
        for f in range(_neighbour_cells(keys, dims, i, j, k, False, found)):
            d = found[f]
            if d == c:
                continue
            for p in range(start[c], start[c + 1]):
                if counts[p] >= enough:
                    continue
                for q in range(start[d], start[d + 1]):
                    dx = points[q, 0] - points[p, 0]
                    dy = points[q, 1] - points[p, 1]
                    dz = points[q, 2] - points[p, 2]
                    if dx * dx + dy * dy + dz * dz <= limit2:
                        counts[p] += 1


@jit
def _nearest_in_cells(query, cells, keys, start, points, dims, limit2):
    """Index (grid order) of the nearest grid point within the limit of each query, -1 if none;
    ties go to the lower index."""
    nearest = np.full(query.shape[0], -1, dtype=np.int64)
    found = np.empty(_STENCIL, dtype=np.int64)
    for p in range(query.shape[0]):
        best = limit2
        count = _neighbour_cells(keys, dims, cells[p, 0], cells[p, 1], cells[p, 2], False, found)
        for f in range(count):
            d = found[f]
            for q in range(start[d], start[d + 1]):
                dx = points[q, 0] - query[p, 0]
                dy = points[q, 1] - query[p, 1]
                dz = points[q, 2] - query[p, 2]
                dist2 = dx * dx + dy * dy + dz * dz
                if dist2 < best or (dist2 == best and (nearest[p] < 0 or q < nearest[p])):
                    best = dist2
                    nearest[p] = q
    return nearest


def _cell_side(distance: float) -> float:
    # slightly below d/√3 so that rounding never puts two points farther than d in one cell
    return distance / np.sqrt(3.0) * (1.0 - 1e-9)


def _chunks(n: int):
    return [(c, min(c + _CELLS_PER_CHUNK, n)) for c in range(0, n, _CELLS_PER_CHUNK)]


def _components(grid: _CellGrid, distance: float, progress) -> np.ndarray:
    """Connected component (a root cell) of each grid point under single linkage."""
    parent = np.arange(grid.n_cells, dtype=np.int64)
    chunks = _chunks(grid.n_cells)
    for n_done, (c0, c1) in enumerate(chunks, 1):
        _link_cells(
            grid.keys, grid.start, grid.points, grid.dims, distance * distance, parent, c0, c1
        )
        progress.step(n_done / len(chunks))
    return np.repeat(_all_roots(parent), np.diff(grid.start))


@jit
def _all_roots(parent):
    roots = np.empty(parent.shape[0], dtype=np.int64)
    for c in range(parent.shape[0]):
        roots[c] = _find(parent, c)
    return roots


def _canonical_labels(group: np.ndarray) -> np.ndarray:
    """Number groups (any ids, -1 = none) of points in canonical order 0..k-1 by descending
    size, ties by the smallest (first) point of the group."""
    labels = np.full(group.shape[0], -1, dtype=np.int32)
    member = np.flatnonzero(group >= 0)
    if member.size == 0:
        return labels
    ids, first, inverse, counts = np.unique(
        group[member], return_index=True, return_inverse=True, return_counts=True
    )
    rank = np.lexsort((member[first], -counts))
    new_id = np.empty(ids.size, dtype=np.int32)
    new_id[rank] = np.arange(ids.size, dtype=np.int32)
    labels[member] = new_id[inverse]
    return labels


def _canonical_order(xyz: np.ndarray) -> np.ndarray:
    return np.lexsort((xyz[:, 2], xyz[:, 1], xyz[:, 0]))


def single_linkage(xyz, link_distance, progress=None) -> np.ndarray:
    """Zone label (int32, 0..k-1) of each point: points joined by a chain of points with
    gaps ≤ ``link_distance`` (m) share a zone (thesis 4.3.1, F × mean(minDist))."""
    xyz = _check_xyz(xyz)
    link_distance = _check_distance(link_distance, tr("link distance"))
    if xyz.shape[0] == 0:
        return np.zeros(0, dtype=np.int32)
    canonical = _canonical_order(xyz)
    grid = _CellGrid(xyz[canonical], _cell_side(link_distance))
    in_canonical = np.empty(xyz.shape[0], dtype=np.int64)
    in_canonical[grid.order] = _components(grid, link_distance, Progress.optional(progress))
    labels = np.empty(xyz.shape[0], dtype=np.int32)
    labels[canonical] = _canonical_labels(in_canonical)
    return labels


def dbscan(xyz, eps, min_neighbours, progress=None) -> np.ndarray:
    """DBSCAN zone label (int32, 0..k-1, -1 noise) of each point.

    Core points have at least ``min_neighbours`` other points within ``eps`` (m); cores
    within eps of each other share a zone; a border point (not core, a core within eps)
    joins the zone of its nearest core; the other points are noise.
    """
    xyz = _check_xyz(xyz)
    eps = _check_distance(eps, tr("DBSCAN radius (eps)"))
    if int(min_neighbours) < 1:
        raise ValueError(tr("DBSCAN needs at least 1 neighbour for a core point."))
    n = xyz.shape[0]
    if n == 0:
        return np.zeros(0, dtype=np.int32)
    progress = Progress.optional(progress)
    canonical = _canonical_order(xyz)
    ordered = xyz[canonical]
    side = _cell_side(eps)
    grid = _CellGrid(ordered, side)
    counts = np.zeros(n, dtype=np.int64)
    chunks = _chunks(grid.n_cells)
    for n_done, (c0, c1) in enumerate(chunks, 1):
        _count_neighbours(
            grid.keys,
            grid.start,
            grid.points,
            grid.dims,
            eps * eps,
            int(min_neighbours),
            c0,
            c1,
            counts,
        )
        progress.step(0.5 * n_done / len(chunks))
    core = np.zeros(n, dtype=bool)
    core[grid.order] = counts >= int(min_neighbours)
    group = np.full(n, -1, dtype=np.int64)
    core_index = np.flatnonzero(core)
    if core_index.size:
        core_grid = _CellGrid(ordered[core_index], side)
        core_group = np.empty(core_index.size, dtype=np.int64)
        core_group[core_grid.order] = _components(core_grid, eps, progress.sub(0.5, 0.9))
        group[core_index] = core_group
        other = np.flatnonzero(~core)
        nearest = _nearest_in_cells(
            ordered[other],
            core_grid.cell_of(ordered[other]),
            core_grid.keys,
            core_grid.start,
            core_grid.points,
            core_grid.dims,
            eps * eps,
        )
        border = nearest >= 0
        group[other[border]] = core_group[core_grid.order[nearest[border]]]
    progress.step(1.0)
    labels = np.empty(n, dtype=np.int32)
    labels[canonical] = _canonical_labels(group)
    return labels

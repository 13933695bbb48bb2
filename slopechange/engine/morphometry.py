"""Point cloud analysis (thesis 4.1.2.1): local plane of the neighbourhood cube.

For every point the neighbours in the axis-aligned cube of half-side ``cube_half_side``
(the thesis' "search neighbourhood cube", Figure 15a) are fitted with a least-squares plane
through their centroid (SVD, eqs 7–12), which gives the local normal, the azimuth (dip
direction) and slope of the plane (eqs 13–15), the roughness and the point density.
"""

from __future__ import annotations

import numpy as np
from numba import prange

from ..i18n import tr
from .grid import (
    CUBE_CELL_FRACTION,
    box_scratch_rows,
    build_grid,
    cell_cube_runs,
    cell_of_point,
    check_cube_size,
    chunk_count,
    chunk_queries,
    run_blocks,
)
from .jit import jit, parallel_jit
from .orientation import azimuth_slope, orient_normals
from .progress import Progress


@jit
def smallest_eigenvector(c):
    """Smallest eigenvalue, middle eigenvalue and unit eigenvector of the smallest eigenvalue
    of the symmetric 3×3 matrix ``c``.

    Cyclic Jacobi rotations, accurate to rounding for eigenvectors of separated eigenvalues.
    """
    a = c.copy()
    v = np.eye(3)
    for _sweep in range(50):
        off = a[0, 1] ** 2 + a[0, 2] ** 2 + a[1, 2] ** 2
        diag = a[0, 0] ** 2 + a[1, 1] ** 2 + a[2, 2] ** 2
        if off <= 1e-36 * diag or off == 0.0:
            break
        for p, q in ((0, 1), (0, 2), (1, 2)):
            if a[p, q] == 0.0:
                continue
            theta = (a[q, q] - a[p, p]) / (2.0 * a[p, q])
            t = np.sign(theta) / (abs(theta) + np.sqrt(theta * theta + 1.0))
            if theta == 0.0:
                t = 1.0
            cs = 1.0 / np.sqrt(t * t + 1.0)
            sn = t * cs
            for k in range(3):
                akp = a[k, p]
                akq = a[k, q]
                a[k, p] = cs * akp - sn * akq
                a[k, q] = sn * akp + cs * akq
            for k in range(3):
                apk = a[p, k]
                aqk = a[q, k]
                a[p, k] = cs * apk - sn * aqk
                a[q, k] = sn * apk + cs * aqk
            for k in range(3):
                vkp = v[k, p]
                vkq = v[k, q]
                v[k, p] = cs * vkp - sn * vkq
                v[k, q] = sn * vkp + cs * vkq
    j = 0
    if a[1, 1] < a[j, j]:
        j = 1
    if a[2, 2] < a[j, j]:
        j = 2
    middle = min(a[(j + 1) % 3, (j + 1) % 3], a[(j + 2) % 3, (j + 2) % 3])
    return a[j, j], middle, v[:, j].copy()


@jit
def cube_moments(xyz, runs, count, px, py, pz, half_side, moments):
    """Count, sums and sums of products (10,) of the offsets from (px, py, pz) of the points
    of ``count`` runs of ``xyz`` that lie in the cube of ``half_side`` (m) around it (inf:
    every point). Without a branch: a point outside adds exact zeros, and the CPU never
    mispredicts the ~1 in 3 candidates that fall outside."""
    m = 0
    sx = sy = sz = 0.0
    sxx = sxy = sxz = syy = syz = szz = 0.0
    for r in range(count):
        for j in range(runs[r, 0], runs[r, 1]):
            dx = xyz[j, 0] - px
            dy = xyz[j, 1] - py
            dz = xyz[j, 2] - pz
            inside = (abs(dx) <= half_side) & (abs(dy) <= half_side) & (abs(dz) <= half_side)
            m += inside
            dx = dx if inside else 0.0
            dy = dy if inside else 0.0
            dz = dz if inside else 0.0
            sx += dx
            sy += dy
            sz += dz
            sxx += dx * dx
            sxy += dx * dy
            sxz += dx * dz
            syy += dy * dy
            syz += dy * dz
            szz += dz * dz
    moments[0] = m
    moments[1] = sx
    moments[2] = sy
    moments[3] = sz
    moments[4] = sxx
    moments[5] = sxy
    moments[6] = sxz
    moments[7] = syy
    moments[8] = syz
    moments[9] = szz


@jit
def _add_moved(sums, block, dx, dy, dz):
    """Add to ``sums`` the moments ``block`` (of :func:`cube_moments`) of points taken about
    an origin that lies at (dx, dy, dz) from the query: Σ(q−p) = S + m·d,
    Σ(q−p)(q−p)ᵀ = T + S·dᵀ + d·Sᵀ + m·d·dᵀ."""
    m = block[0]
    sums[0] += m
    sums[1] += block[1] + m * dx
    sums[2] += block[2] + m * dy
    sums[3] += block[3] + m * dz
    sums[4] += block[4] + 2.0 * block[1] * dx + m * dx * dx
    sums[5] += block[5] + block[1] * dy + block[2] * dx + m * dx * dy
    sums[6] += block[6] + block[1] * dz + block[3] * dx + m * dx * dz
    sums[7] += block[7] + 2.0 * block[2] * dy + m * dy * dy
    sums[8] += block[8] + block[2] * dz + block[3] * dy + m * dy * dz
    sums[9] += block[9] + 2.0 * block[3] * dz + m * dz * dz


@parallel_jit
def _plane_fit_kernel(grid, half_side, min_points, rows, normal, rough, counts, first, end):
    """Plane of the cube around each sorted point ``first``..``end - 1``. The queries of one
    cell share their candidate runs (:func:`~.grid.cell_cube_runs`): the block of cells
    wholly inside every cube of the cell is summed once, about the cell's first point, and
    moved to each query (:func:`_add_moved`); only the shell of cells around it is tested
    point by point."""
    gxyz, starts = grid.xyz, grid.starts
    for item in prange(chunk_count(first, end)):
        shell = np.empty((2 * rows, 2), dtype=np.int64)
        inner = np.empty((rows, 2), dtype=np.int64)
        ranges = np.empty((4, 3), dtype=np.int64)
        block = np.empty(10)
        sums = np.empty(10)
        scatter = np.empty((3, 3))
        start, stop = chunk_queries(first, end, item)
        cell = cell_of_point(starts, start)
        while start < stop:
            origin = starts[cell]
            nshell, ninner = cell_cube_runs(
                grid, origin, starts[cell + 1], half_side, ranges, shell, inner
            )
            ox = gxyz[origin, 0]
            oy = gxyz[origin, 1]
            oz = gxyz[origin, 2]
            cube_moments(gxyz, inner, ninner, ox, oy, oz, np.inf, block)
            cell_stop = min(starts[cell + 1], stop)
            for i in range(start, cell_stop):
                px = gxyz[i, 0]
                py = gxyz[i, 1]
                pz = gxyz[i, 2]
                cube_moments(gxyz, shell, nshell, px, py, pz, half_side, sums)
                if block[0] > 0:
                    _add_moved(sums, block, ox - px, oy - py, oz - pz)
                _plane_of_sums(i, sums, min_points, scatter, normal, rough, counts)
            start = cell_stop
            cell += 1


@jit
def _plane_of_sums(i, sums, min_points, scatter, normal, rough, counts):
    """Store the neighbour count, normal and roughness of query ``i`` from the moments
    ``sums`` (of :func:`cube_moments`) of its neighbours' offsets (eqs 7–12)."""
    m = np.int64(sums[0])
    counts[i] = m
    if m < min_points:
        for k in range(3):
            normal[i, k] = np.nan
        rough[i] = np.nan
        return
    sx, sy, sz = sums[1], sums[2], sums[3]
    scatter[0, 0] = sums[4] - sx * sx / m
    scatter[0, 1] = scatter[1, 0] = sums[5] - sx * sy / m
    scatter[0, 2] = scatter[2, 0] = sums[6] - sx * sz / m
    scatter[1, 1] = sums[7] - sy * sy / m
    scatter[1, 2] = scatter[2, 1] = sums[8] - sy * sz / m
    scatter[2, 2] = sums[9] - sz * sz / m
    smallest, middle, vec = smallest_eigenvector(scatter)
    if not middle > 1e-12 * (scatter[0, 0] + scatter[1, 1] + scatter[2, 2]):
        # Neighbours in one spot or on one line: no plane.
        for k in range(3):
            normal[i, k] = np.nan
        rough[i] = np.nan
        return
    for k in range(3):
        normal[i, k] = vec[k]
    # λ_min is the residual sum of squares of the plane (distances have mean 0).
    rough[i] = np.sqrt(max(smallest, 0.0) / (m - 1))


def morphometry(
    xyz,
    cube_half_side,
    min_points=10,
    orientation="up",
    sensor_position=None,
    progress: Progress | None = None,
) -> dict[str, np.ndarray]:
    """Normals, azimuth, slope, roughness and density of a cloud (thesis 4.1.2.1).

    ``xyz`` (n, 3) in metres; the neighbours of p are the points q (p included) with
    |q − p| ≤ ``cube_half_side`` along each axis. Normal: eigenvector of the smallest
    eigenvalue of the neighbours' scatter matrix about their centroid, the right singular
    vector of the smallest singular value of the centred neighbours (eqs 7–12), oriented by
    :func:`orient_normals`. ``azimuth``/``slope`` (degrees): :func:`azimuth_slope`
    (eqs 14–15). ``roughness`` (m): standard deviation (ddof 1) of the neighbours' distances
    to the plane, sqrt(λ_min / (n − 1)). ``density`` (points/m³): neighbours / (2R)³.
    ``neighbours`` (int32) counts p itself. Fewer than ``min_points`` neighbours (at least 3
    are always needed), or neighbours all on one line, give NaN in every float attribute.
    """
    xyz = np.ascontiguousarray(xyz, dtype=np.float64)
    half_side = float(cube_half_side)
    if not half_side > 0:
        raise ValueError(tr("The cube half-side must be positive."))
    check_cube_size(xyz, half_side, tr("neighbourhood cube half-side R"))
    progress = Progress.optional(progress)
    count = xyz.shape[0]
    grid = build_grid(xyz, CUBE_CELL_FRACTION * half_side, progress=progress.sub(0.0, 0.05))
    normal = np.empty((count, 3))
    rough = np.empty(count)
    counts = np.empty(count, dtype=np.int32)
    rows = box_scratch_rows(half_side, grid.cell_size)
    arguments = (grid.cells, half_side, max(int(min_points), 3), rows, normal, rough, counts)
    run_blocks(_plane_fit_kernel, count, arguments, progress.sub(0.05, 0.95))
    order = grid.order
    del grid
    normals = np.empty_like(normal)
    normals[order] = normal
    del normal
    normals = orient_normals(normals, xyz, orientation, sensor_position)
    azimuth, slope = azimuth_slope(normals)
    neighbours = np.empty(count, dtype=np.int32)
    neighbours[order] = counts
    roughness = np.empty(count, dtype=np.float32)
    roughness[order] = rough
    density = (neighbours / (2.0 * half_side) ** 3).astype(np.float32)
    density[np.isnan(roughness)] = np.nan
    progress.step(1.0)
    return {
        "normal_x": normals[:, 0].astype(np.float32),
        "normal_y": normals[:, 1].astype(np.float32),
        "normal_z": normals[:, 2].astype(np.float32),
        "azimuth": azimuth.astype(np.float32),
        "slope": slope.astype(np.float32),
        "roughness": roughness,
        "density": density,
        "neighbours": neighbours,
    }

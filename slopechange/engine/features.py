"""Multi-scale dimensionality of a point cloud (Brodu & Lague 2012, CANUPO).

For every point and every scale (cube half-side R, the neighbourhood cube of
:mod:`.morphometry`) the neighbours' covariance has eigenvalues λ1 ≥ λ2 ≥ λ3 ≥ 0; with the
proportions pᵢ = λᵢ / (λ1 + λ2 + λ3) the neighbourhood is 1D (a line: a branch, a wire),
2D (a plane: bare ground, a rock face) or 3D (a volume: a bush, a crown) by the barycentric
coordinates of CANUPO's triangle

    linearity = p1 − p2,   planarity = 2 (p2 − p3),   scattering = 3 p3   (they sum to 1).

All scales are measured in one visit of the largest cube per point.
"""

from __future__ import annotations

import numpy as np
from numba import prange

from .grid import (
    CUBE_CELL_FRACTION,
    box_scratch_rows,
    build_grid,
    chunk_count,
    chunk_queries,
    cube_runs,
    run_blocks,
)
from .jit import inline_jit, parallel_jit
from .progress import Progress
from .scales import check_scales


@inline_jit
def symmetric_eigenvalues(a00, a01, a02, a11, a12, a22, out):
    """The eigenvalues of the symmetric 3×3 matrix into ``out`` (3,), largest first:
    the trigonometric solution of its characteristic cubic (Smith 1961)."""
    p1 = a01 * a01 + a02 * a02 + a12 * a12
    q = (a00 + a11 + a22) / 3.0
    if p1 <= 1e-30 * (a00 * a00 + a11 * a11 + a22 * a22 + 1e-300):
        e0, e1, e2 = a00, a11, a22
        if e0 < e1:
            e0, e1 = e1, e0
        if e1 < e2:
            e1, e2 = e2, e1
        if e0 < e1:
            e0, e1 = e1, e0
        out[0], out[1], out[2] = e0, e1, e2
        return
    b00, b11, b22 = a00 - q, a11 - q, a22 - q
    p2 = b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * p1
    p = np.sqrt(p2 / 6.0)
    det = b00 * (b11 * b22 - a12 * a12) - a01 * (a01 * b22 - a12 * a02)
    det += a02 * (a01 * a12 - b11 * a02)
    r = det / (2.0 * p * p * p)
    r = min(max(r, -1.0), 1.0)
    phi = np.arccos(r) / 3.0
    out[0] = q + 2.0 * p * np.cos(phi)
    out[2] = q + 2.0 * p * np.cos(phi + 2.0 * np.pi / 3.0)
    out[1] = 3.0 * q - out[0] - out[2]


@parallel_jit
def _dimensionality_kernel(grid, scales, rows, features, first, end):
    gxyz = grid.xyz
    count = scales.shape[0]
    largest = scales[count - 1]
    for item in prange(chunk_count(first, end)):
        runs = np.empty((rows, 2), dtype=np.int64)
        low = np.empty(3)
        high = np.empty(3)
        sums = np.empty((count, 10))
        values = np.empty(3)
        start, stop = chunk_queries(first, end, item)
        for i in range(start, stop):
            sums[:, :] = 0.0
            nruns = cube_runs(grid, gxyz[i], largest, low, high, runs)
            for r in range(nruns):
                for j in range(runs[r, 0], runs[r, 1]):
                    dx = gxyz[j, 0] - gxyz[i, 0]
                    dy = gxyz[j, 1] - gxyz[i, 1]
                    dz = gxyz[j, 2] - gxyz[i, 2]
                    reach = max(abs(dx), abs(dy), abs(dz))
                    for s in range(count - 1, -1, -1):
                        if reach > scales[s]:
                            break
                        sums[s, 0] += 1.0
                        sums[s, 1] += dx
                        sums[s, 2] += dy
                        sums[s, 3] += dz
                        sums[s, 4] += dx * dx
                        sums[s, 5] += dx * dy
                        sums[s, 6] += dx * dz
                        sums[s, 7] += dy * dy
                        sums[s, 8] += dy * dz
                        sums[s, 9] += dz * dz
            for s in range(count):
                m = sums[s, 0]
                if m < 3.0:
                    for k in range(3):
                        features[i, 3 * s + k] = np.nan
                    continue
                sx, sy, sz = sums[s, 1], sums[s, 2], sums[s, 3]
                symmetric_eigenvalues(
                    sums[s, 4] - sx * sx / m,
                    sums[s, 5] - sx * sy / m,
                    sums[s, 6] - sx * sz / m,
                    sums[s, 7] - sy * sy / m,
                    sums[s, 8] - sy * sz / m,
                    sums[s, 9] - sz * sz / m,
                    values,
                )
                total = max(values[0], 0.0) + max(values[1], 0.0) + max(values[2], 0.0)
                if not total > 0.0:
                    for k in range(3):
                        features[i, 3 * s + k] = np.nan
                    continue
                p1 = max(values[0], 0.0) / total
                p2 = max(values[1], 0.0) / total
                p3 = max(values[2], 0.0) / total
                features[i, 3 * s] = p1 - p2
                features[i, 3 * s + 1] = 2.0 * (p2 - p3)
                features[i, 3 * s + 2] = 3.0 * p3


def dimensionality(xyz, scales, progress: Progress | None = None) -> np.ndarray:
    """(n, 3 × scales) float32: linearity, planarity and scattering of every point at each
    of ``scales`` (cube half-sides R, m, as :func:`check_scales` orders them; the point's
    neighbours q have |q − p| ≤ R along each axis, p included). Fewer than 3 neighbours, or
    neighbours all in one spot, give NaN."""
    xyz = np.ascontiguousarray(xyz, dtype=np.float64)
    scales = np.asarray(check_scales(scales))
    progress = Progress.optional(progress)
    count = xyz.shape[0]
    largest = float(scales[-1])
    grid = build_grid(xyz, CUBE_CELL_FRACTION * largest, progress=progress.sub(0.0, 0.05))
    sorted_features = np.empty((count, 3 * scales.size))
    rows = box_scratch_rows(largest, grid.cell_size)
    arguments = (grid.cells, scales, rows, sorted_features)
    run_blocks(_dimensionality_kernel, count, arguments, progress.sub(0.05, 1.0))
    features = np.empty((count, 3 * scales.size), dtype=np.float32)
    features[grid.order] = sorted_features
    return features

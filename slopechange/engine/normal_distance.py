"""Point cloud comparison along the local normal (thesis 4.1.2.2) and cube averaging.

For every reference point p with normal n, the compared points inside a square prism
(parallelepiped) of base half-side r and full length Za along n, centred on p, give the
distance from p to their barycentre along n (Figure 16, eqs 16–17: the rotation into the
local frame of the cluster). The same prism on the reference cloud gives the reference
spread; the level of detection is that of a distance from one point (the point's own
scatter whole), with M3C2's mean-to-mean one (Lague et al. 2013) kept for comparison.
Distances are then averaged in a cube of half-side Ra (thesis: "average cube half-side").
"""

from __future__ import annotations

import numpy as np
from numba import prange

from ..i18n import tr
from .grid import (
    CUBE_CELL_FRACTION,
    bounds,
    box_scratch_rows,
    build_grid,
    cell_cube_runs,
    cell_of_point,
    check_cube_size,
    check_prism_size,
    chunk_count,
    chunk_queries,
    column_heights,
    column_runs,
    prism_axes,
    prism_columns,
    prism_scratch_rows,
    run_blocks,
)
from .jit import jit, parallel_jit
from .progress import Progress

#: Two-sided 95 % quantile of the normal distribution (Lague et al., 2013).
Z95 = 1.96


@jit
def _prism_stats(xyz, runs, count, p, n, u, v, half_base, half_length):
    """Count, mean and standard deviation (ddof 1) along n of the prism points among the
    ``count`` candidate runs of one cloud."""
    inside = 0
    s1 = 0.0
    s2 = 0.0
    for r in range(count):
        for j in range(runs[r, 0], runs[r, 1]):
            dx = xyz[j, 0] - p[0]
            dy = xyz[j, 1] - p[1]
            dz = xyz[j, 2] - p[2]
            t = dx * n[0] + dy * n[1] + dz * n[2]
            # Without a branch (as in the plane fit): outside points add exact zeros.
            kept = (
                (abs(t) <= half_length)
                & (abs(dx * u[0] + dy * u[1] + dz * u[2]) <= half_base)
                & (abs(dx * v[0] + dy * v[1] + dz * v[2]) <= half_base)
            )
            inside += kept
            t = t if kept else 0.0
            s1 += t
            s2 += t * t
    mean = np.nan
    spread = np.nan
    if inside > 0:
        mean = s1 / inside
    if inside > 1:
        spread = np.sqrt(max(s2 - s1 * mean, 0.0) / (inside - 1))
    return inside, mean, spread


@parallel_jit
def _prism_kernel(
    reference, compared, heights, normals, half_base, half_length, rows, distance, n_compared,
    n_reference, spread_compared, spread_reference, first, end,
):  # fmt: skip
    """Both clouds are on the same cells: the columns of a prism serve both grids."""
    rxyz = reference.xyz
    for item in prange(chunk_count(first, end)):
        runs = np.empty((rows, 2), dtype=np.int64)
        columns = np.empty((rows, 4), dtype=np.int64)
        n = np.empty(3)
        u = np.empty(3)
        v = np.empty(3)
        start, stop = chunk_queries(first, end, item)
        for i in range(start, stop):
            p = rxyz[i]
            norm = np.sqrt(normals[i, 0] ** 2 + normals[i, 1] ** 2 + normals[i, 2] ** 2)
            if not norm > 0.0:  # NaN normal (too few neighbours) or zero
                distance[i] = spread_compared[i] = spread_reference[i] = np.nan
                n_compared[i] = n_reference[i] = 0
                continue
            for k in range(3):
                n[k] = normals[i, k] / norm
            prism_axes(n, u, v)
            listed = prism_columns(reference, heights, p, n, u, v, half_base, half_length, columns)
            found = column_runs(compared, columns, listed, runs)
            count, mean, spread = _prism_stats(
                compared.xyz, runs, found, p, n, u, v, half_base, half_length
            )
            n_compared[i] = count
            distance[i] = mean
            spread_compared[i] = spread
            found = column_runs(reference, columns, listed, runs)
            count, mean, spread = _prism_stats(
                rxyz, runs, found, p, n, u, v, half_base, half_length
            )
            n_reference[i] = count
            spread_reference[i] = spread


def point_level_of_detection(spread_reference, spread_compared, n_compared, error=0.0):
    """Level of detection at 95 % (m) of this tool's distance, which starts at the reference
    point itself rather than at the mean of the reference points (thesis 4.1.2.2): the
    point's own scatter σ₁ counts whole, 1.96 · sqrt(σ₁² + σ₂²/n₂) + registration error,
    the registration error being already a 95 % bound (Co-registration's
    REGISTRATION_ERROR: the largest displacement its fit leaves, at 95 %), so it is added as
    it is, not scaled by 1.96 again. On unchanged ground with white noise 5 % of the points
    exceed it. NaN where a spread is NaN."""
    with np.errstate(divide="ignore", invalid="ignore"):
        sigma = np.sqrt(
            np.asarray(spread_reference, dtype=np.float64) ** 2
            + np.asarray(spread_compared, dtype=np.float64) ** 2 / n_compared
        )
    return Z95 * sigma + error


def m3c2_level_of_detection(spread_reference, n_reference, spread_compared, n_compared, error=0.0):
    """M3C2's level of detection at 95 % (m), Lague et al. (2013) eq. 1:
    1.96 · (sqrt(σ₁²/n₁ + σ₂²/n₂) + registration error), the uncertainty of a distance
    between the two prism means (for comparisons with CloudCompare, PDAL, py4dgeo; far too
    small for :func:`point_level_of_detection`'s distance). NaN where a spread is NaN."""
    with np.errstate(divide="ignore", invalid="ignore"):
        sigma = np.sqrt(
            np.asarray(spread_reference, dtype=np.float64) ** 2 / n_reference
            + np.asarray(spread_compared, dtype=np.float64) ** 2 / n_compared
        )
    return Z95 * (sigma + error)


@jit
def _cube_total(xyz, values, runs, count, px, py, pz, half_side):
    """Sum and count of the non-NaN ``values`` of the points of ``count`` runs that lie in
    the cube of ``half_side`` (m) around (px, py, pz) (inf: every point), without a branch."""
    total = 0.0
    found = 0
    for r in range(count):
        for j in range(runs[r, 0], runs[r, 1]):
            kept = (
                (abs(xyz[j, 0] - px) <= half_side)
                & (abs(xyz[j, 1] - py) <= half_side)
                & (abs(xyz[j, 2] - pz) <= half_side)
                & (not np.isnan(values[j]))
            )
            total += values[j] if kept else 0.0
            found += kept
    return total, found


@parallel_jit
def _cube_average_kernel(grid, half_side, rows, values, mean, first, end):
    """Mean of the values in the cube around each sorted point ``first``..``end - 1``: the
    queries of one cell share their candidate runs, the block of cells wholly inside every
    cube of the cell is summed once (:func:`~.grid.cell_cube_runs`), its shell tested."""
    gxyz, starts = grid.xyz, grid.starts
    for item in prange(chunk_count(first, end)):
        shell = np.empty((2 * rows, 2), dtype=np.int64)
        inner = np.empty((rows, 2), dtype=np.int64)
        ranges = np.empty((4, 3), dtype=np.int64)
        start, stop = chunk_queries(first, end, item)
        cell = cell_of_point(starts, start)
        while start < stop:
            nshell, ninner = cell_cube_runs(
                grid, starts[cell], starts[cell + 1], half_side, ranges, shell, inner
            )
            # every point of the inner block counts: no test (an infinite cube)
            inner_total, inner_count = _cube_total(
                gxyz, values, inner, ninner, 0.0, 0.0, 0.0, np.inf
            )
            cell_stop = min(starts[cell + 1], stop)
            for i in range(start, cell_stop):
                total, count = _cube_total(
                    gxyz, values, shell, nshell, gxyz[i, 0], gxyz[i, 1], gxyz[i, 2], half_side
                )
                total += inner_total
                count += inner_count
                mean[i] = total / count if count > 0 else np.nan
            start = cell_stop
            cell += 1


def cube_average(xyz, values, half_side, progress: Progress | None = None) -> np.ndarray:
    """Mean (float64) of the non-NaN ``values`` of the points in the cube of ``half_side``
    (m) around each point (thesis 4.1.2.2, "average cube half-side" Ra; the point itself
    included); NaN where there is none. ``half_side`` 0 returns a copy of ``values``."""
    values = np.asarray(values, dtype=np.float64)
    if half_side <= 0:
        return values.copy()
    progress = Progress.optional(progress)
    half_side = float(half_side)
    check_cube_size(xyz, half_side, tr("averaging cube half-side Ra"))
    grid = build_grid(xyz, CUBE_CELL_FRACTION * half_side, progress=progress.sub(0.0, 0.1))
    sorted_mean = np.empty(values.shape[0])
    rows = box_scratch_rows(half_side, grid.cell_size)
    arguments = (grid.cells, half_side, rows, values[grid.order], sorted_mean)
    run_blocks(_cube_average_kernel, values.shape[0], arguments, progress.sub(0.1, 1.0))
    mean = np.empty_like(sorted_mean)
    mean[grid.order] = sorted_mean
    return mean


def _prism_search(reference_xyz, compared_xyz, normals, half_base, half_length, progress):
    """Prism counts, mean distance and spreads along the normals (see :func:`normal_distance`)
    of every reference point, in input order, as a dict of arrays."""
    count = reference_xyz.shape[0]
    corners = bounds(reference_xyz, compared_xyz)
    reference = build_grid(reference_xyz, half_base, corners, progress.sub(0.0, 0.0375))
    compared = build_grid(compared_xyz, half_base, corners, progress.sub(0.0375, 0.075))
    sorted_normals = np.ascontiguousarray(normals[reference.order])
    check_prism_size((reference, compared), reference.xyz, sorted_normals, half_base, half_length)
    distance = np.empty(count)
    n_compared = np.empty(count, dtype=np.int32)
    n_reference = np.empty(count, dtype=np.int32)
    spread_compared = np.empty(count)
    spread_reference = np.empty(count)
    rows = prism_scratch_rows(half_base, half_length, half_base)
    arguments = (
        reference.cells,
        compared.cells,
        column_heights(reference, compared),
        sorted_normals,
        half_base,
        half_length,
        rows,
        distance,
        n_compared,
        n_reference,
        spread_compared,
        spread_reference,
    )
    run_blocks(_prism_kernel, count, arguments, progress.sub(0.075, 1.0))
    del sorted_normals, compared
    order = reference.order
    del reference
    result = {}
    for name, values in (
        ("distance", distance),
        ("compared_points", n_compared),
        ("reference_points", n_reference),
        ("spread_compared", spread_compared),
        ("spread_reference", spread_reference),
    ):
        result[name] = np.empty_like(values)
        result[name][order] = values
    del distance, n_compared, n_reference, spread_compared, spread_reference, order
    return result


def normal_distance(
    reference_xyz,
    compared_xyz,
    normals,
    base_half_side,
    prism_full_length,
    average_half_side,
    registration_error=0.0,
    progress: Progress | None = None,
) -> dict[str, np.ndarray]:
    """Distances along the normals from the reference to the compared cloud (thesis 4.1.2.2).

    For reference point p with unit normal n (``normals`` (n, 3), oriented), a point q is in
    the prism when |(q−p)·u| ≤ r, |(q−p)·v| ≤ r and |(q−p)·n| ≤ Za/2, with r =
    ``base_half_side`` (m), Za = ``prism_full_length`` (m, the FULL length of the prism,
    centred on p: Za/2 on each side; the QGIS parameter MAX_LENGTH) and u, v from
    :func:`prism_axes` (the local frame of eqs 16–17). ``distance`` (m) = n · (barycentre of
    the compared prism points − p), positive along n, NaN for an empty prism; unlike M3C2 it
    starts at p, not at the reference barycentre. ``distance_x/y/z`` = distance · n.
    ``compared_points``/``reference_points``: prism counts in each cloud;
    ``spread_compared``/``spread_reference``: their standard deviation along n (ddof 1, NaN
    below 2 points); ``lod95``: :func:`point_level_of_detection` with ``registration_error`` (m),
    the 95 % uncertainty of ``distance``, and ``significant`` = |distance| > lod95;
    ``lod95_m3c2``: :func:`m3c2_level_of_detection`, M3C2's mean-to-mean threshold, and
    ``significant_m3c2`` = |distance| > lod95_m3c2 (for comparisons only); ``avg_distance``:
    :func:`cube_average` of the distances with half-side ``average_half_side`` Ra (m), which
    no flag qualifies (its uncertainty is that of an average: take it from stable areas).
    NaN normals give NaN and 0 counts.
    """
    reference_xyz = np.ascontiguousarray(reference_xyz, dtype=np.float64)
    compared_xyz = np.ascontiguousarray(compared_xyz, dtype=np.float64)
    normals = np.asarray(normals, dtype=np.float64)
    half_base = float(base_half_side)
    half_length = 0.5 * float(prism_full_length)
    if not (half_base > 0 and half_length > 0):
        raise ValueError(tr("The prism base half-side and length must be positive."))
    if normals.shape != reference_xyz.shape:
        raise ValueError(tr("There must be one normal (x, y, z) per reference point."))
    progress = Progress.optional(progress)
    result = _prism_search(
        reference_xyz, compared_xyz, normals, half_base, half_length, progress.sub(0.0, 0.8)
    )
    distance = result["distance"]
    lod95 = point_level_of_detection(
        result["spread_reference"],
        result["spread_compared"],
        result["compared_points"],
        float(registration_error),
    )
    lod95_m3c2 = m3c2_level_of_detection(
        result["spread_reference"],
        result["reference_points"],
        result["spread_compared"],
        result["compared_points"],
        float(registration_error),
    )
    with np.errstate(invalid="ignore"):
        significant = (np.abs(distance) > lod95).astype(np.uint8)
        significant_m3c2 = (np.abs(distance) > lod95_m3c2).astype(np.uint8)
    with np.errstate(divide="ignore", invalid="ignore"):
        unit = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    average = cube_average(reference_xyz, distance, average_half_side, progress.sub(0.8, 1.0))
    progress.step(1.0)
    return {
        "distance": distance.astype(np.float32),
        "distance_x": (distance * unit[:, 0]).astype(np.float32),
        "distance_y": (distance * unit[:, 1]).astype(np.float32),
        "distance_z": (distance * unit[:, 2]).astype(np.float32),
        "compared_points": result["compared_points"],
        "reference_points": result["reference_points"],
        "spread_reference": result["spread_reference"].astype(np.float32),
        "spread_compared": result["spread_compared"].astype(np.float32),
        "lod95": lod95.astype(np.float32),
        "lod95_m3c2": lod95_m3c2.astype(np.float32),
        "significant": significant,
        "significant_m3c2": significant_m3c2,
        "avg_distance": average.astype(np.float32),
    }

"""Slow pure-numpy references of the engine searches, written straight from the definitions.

Used only by the tests, on a few thousand points: every point is compared with every other.
"""

from __future__ import annotations

import numpy as np

from slopechange.io import copc
from slopechange.io.tiled_output import _node_code, _node_index


def cube_members(xyz, p, half_side):
    """Boolean mask of the points of ``xyz`` in the axis-aligned cube of ``half_side`` at p."""
    return np.all(np.abs(xyz - p) <= half_side, axis=1)


def plane_fit(xyz, half_side, min_points):
    """Per point: neighbour count, SVD normal (sign arbitrary) and roughness (thesis eqs 7–12)."""
    count = xyz.shape[0]
    neighbours = np.zeros(count, dtype=np.int64)
    normals = np.full((count, 3), np.nan)
    roughness = np.full(count, np.nan)
    for i in range(count):
        members = xyz[cube_members(xyz, xyz[i], half_side)]
        neighbours[i] = len(members)
        if len(members) < max(min_points, 3):
            continue
        centred = members - members.mean(axis=0)
        normal = np.linalg.svd(centred, full_matrices=False)[2][-1]
        normals[i] = normal
        roughness[i] = np.std(centred @ normal, ddof=1)
    return neighbours, normals, roughness


def prism_frame(n):
    """Prism base axes u (horizontal strike, +x for a vertical n) and v = n × u."""
    u = np.cross(n, [0.0, 0.0, 1.0])
    u = u / np.linalg.norm(u) if np.linalg.norm(u) > 1e-12 else np.array([1.0, 0.0, 0.0])
    return u, np.cross(n, u)


def prism_members(xyz, p, n, half_base, max_length):
    """Along-normal offsets of the points of ``xyz`` in the square prism at p (thesis 4.1.2.2)."""
    u, v = prism_frame(n)
    d = xyz - p
    inside = (
        (np.abs(d @ u) <= half_base)
        & (np.abs(d @ v) <= half_base)
        & (np.abs(d @ n) <= 0.5 * max_length)
    )
    return d[inside] @ n


def prism_comparison(reference, compared, normals, half_base, max_length):
    """distance, compared/reference counts and spreads of every reference point."""
    count = reference.shape[0]
    out = {
        "distance": np.full(count, np.nan),
        "compared_points": np.zeros(count, dtype=np.int64),
        "reference_points": np.zeros(count, dtype=np.int64),
        "spread_compared": np.full(count, np.nan),
        "spread_reference": np.full(count, np.nan),
    }
    for i in range(count):
        n = normals[i] / np.linalg.norm(normals[i])
        t_compared = prism_members(compared, reference[i], n, half_base, max_length)
        t_reference = prism_members(reference, reference[i], n, half_base, max_length)
        out["compared_points"][i] = len(t_compared)
        out["reference_points"][i] = len(t_reference)
        if len(t_compared):
            out["distance"][i] = t_compared.mean()
        if len(t_compared) > 1:
            out["spread_compared"][i] = np.std(t_compared, ddof=1)
        if len(t_reference) > 1:
            out["spread_reference"][i] = np.std(t_reference, ddof=1)
    return out


def cube_average(xyz, values, half_side):
    """Mean of the non-NaN values in the cube of ``half_side`` around each point."""
    mean = np.full(xyz.shape[0], np.nan)
    for i in range(xyz.shape[0]):
        selected = values[cube_members(xyz, xyz[i], half_side)]
        selected = selected[~np.isnan(selected)]
        if len(selected):
            mean[i] = selected.mean()
    return mean


def octree_nodes(xyz, corner, side, full_depth):
    """Depth, key (x, y, z) and voxel Morton code of each point's COPC node, level by level
    in plain numpy (the rules of ``io.tiled_output.assign_nodes``: each node keeps the first
    point of each voxel of its GRID³ grid, from ``full_depth`` on a node of at most
    LEAF_POINTS points keeps them all; a point outside a child's bounds as readers compute
    them, lower = corner + index × side / 2^depth and upper = lower + side / 2^depth, stays
    in the parent), with the writer's numpy node index and code of one axis / level."""
    n = len(xyz)
    depth = np.full(n, -1, dtype=np.int8)
    keys = np.zeros((n, 3), dtype=np.int64)
    voxel = np.zeros(n, dtype=np.uint64)
    left = np.arange(n)
    for level in range(copc.MAX_DEPTH + 1):
        points = xyz[left]
        index = np.column_stack(
            [_node_index(points[:, a], corner[a], side, level) for a in range(3)]
        )
        step = side / (1 << level)
        lower = index * step + corner
        inside = ((lower <= points) & (points <= lower + step)).all(axis=1) | (level == 0)
        depth[left[~inside]] = level - 1  # stays in its parent node
        left, index, points, lower = left[inside], index[inside], points[inside], lower[inside]
        keys[left] = index
        cells = np.clip(np.floor((points - lower) / (step / copc.GRID)), 0, copc.GRID - 1)
        cells = cells.astype(np.uint64)
        morton = sum(copc._spread_bits(cells[:, a]) << np.uint64(2 - a) for a in range(3))
        code = (
            _node_code(np.full(len(left), level), index) << np.uint64(3 * copc._GRID_BITS)
        ) | morton
        order = np.argsort(code)
        code = code[order]
        stays = np.empty(len(left), dtype=bool)
        stays[order] = np.r_[True, code[1:] != code[:-1]]  # the first point of each voxel
        if level >= full_depth or level == copc.MAX_DEPTH:
            node = code >> np.uint64(3 * copc._GRID_BITS)
            starts = np.flatnonzero(np.r_[True, node[1:] != node[:-1]])
            counts = np.diff(np.r_[starts, len(node)])
            small = np.repeat((counts <= copc.LEAF_POINTS) | (level == copc.MAX_DEPTH), counts)
            stays[order] |= small
        depth[left[stays]] = level
        voxel[left[stays]] = morton[stays]
        left = left[~stays]
        if not len(left):
            break
    return depth, keys, voxel

"""COPC (Cloud Optimized Point Cloud 1.0) writer on lazrs, free of QGIS.

laspy reads COPC but cannot write it, so this module writes the file itself:
a LAS 1.4 header whose first VLR is the COPC ``info`` VLR, the LAZ VLR for
variable-size chunks, the point records as one LAZ chunk per octree node, the
LAZ chunk table, and the COPC ``hierarchy`` EVLR listing every node.

The octree is sampled level by level: each node keeps one point per voxel of a
``GRID``³ grid over its cube, the rest go down to its eight children, and a node
holding at most ``LEAF_POINTS`` points keeps them all. Coarse levels thus hold a
thinned copy of the cloud, which lets QGIS draw large files progressively. The points
are stored node after node, so a COPC read back sequentially is in octree order.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import Callable

import laspy
import lazrs
import numpy as np

from ..engine.progress import Progress

GRID = 128  # voxels per node side; a power of two
LEAF_POINTS = 100_000  # a node with at most this many points is not split

_GRID_BITS = GRID.bit_length() - 1
_FINEST_BITS = 21  # voxels per axis at the deepest level: 2**21 (63-bit Morton codes)
MAX_DEPTH = _FINEST_BITS - _GRID_BITS  # here all remaining points stay in the node
_ENTRY = np.dtype(
    [
        ("level", "<i4"),
        ("x", "<i4"),
        ("y", "<i4"),
        ("z", "<i4"),
        ("offset", "<u8"),
        ("byte_size", "<i4"),
        ("point_count", "<i4"),
    ]
)
_EVLR_HEADER = struct.Struct("<H16sHQ32s")
_COPC_INFO = struct.Struct("<5d2Q2d88x")


@dataclass
class Octree:
    """Point order and nodes of a COPC octree.

    ``order`` lists the point indices node after node; node ``i`` holds
    ``counts[i]`` points and has key ``keys[i] = (depth, x, y, z)``.
    """

    corner: np.ndarray  # (3,) file units, the stored coordinates' minimum
    top: np.ndarray  # (3,) file units, their maximum
    center: np.ndarray  # (3,) file units
    halfsize: float  # file units; the cube's corner is the points' minimum
    spacing: float  # file units, distance between root node points
    order: np.ndarray  # (n,) int64
    keys: np.ndarray  # (nodes, 4) int32
    counts: np.ndarray  # (nodes,) int64


def stored_coordinates(xyz: np.ndarray, axis: int, scales=None, offsets=None) -> np.ndarray:
    """The ``axis`` coordinates of ``xyz`` as a LAS reader computes them from the integers
    stored with ``scales`` and ``offsets`` (unchanged without them)."""
    if scales is None:
        return xyz[:, axis]
    return np.round((xyz[:, axis] - offsets[axis]) / scales[axis]) * scales[axis] + offsets[axis]


def build_octree(
    xyz: np.ndarray, progress: Progress | None = None, scales=None, offsets=None
) -> Octree:
    """Sort the points ``xyz`` (n, 3, file units) into a COPC octree (see module doc).

    The octree holds the coordinates as stored with ``scales`` and ``offsets`` (on the LAS
    grid). The root cube starts at their minimum, its side is their largest extent (COPC
    readers such as copclib take it from the header bounds), and every point lies in the
    cubes of its nodes as readers compute them (corner + index × side / 2^depth, edges
    included). The points are sorted once along a Morton (Z-order) curve of the finest voxels, in
    which every node and every voxel of every depth is a run of consecutive points.
    """
    lo, hi = np.empty(3), np.empty(3)
    for axis in range(3):  # one axis at a time in memory
        values = stored_coordinates(xyz, axis, scales, offsets)
        lo[axis], hi[axis] = values.min(), values.max()
    side = float((hi - lo).max())
    finest = (side or 1.0) / (1 << _FINEST_BITS)
    top = (1 << _FINEST_BITS) - 1
    morton = np.zeros(len(xyz), dtype=np.uint64)
    deepest = np.full(len(xyz), MAX_DEPTH, dtype=np.int8)  # deepest node that holds the point
    for axis in range(3):
        values = stored_coordinates(xyz, axis, scales, offsets)
        cell = np.clip(np.floor((values - lo[axis]) / finest), 0, top)
        cell -= cell * finest + lo[axis] > values  # below the cell's lower edge
        cell += ((cell + 1) * finest + lo[axis] < values) & (cell < top)  # above its upper
        _limit_at_upper_edges(values, cell, lo[axis], side, deepest)
        morton |= _spread_bits(cell.astype(np.uint64)) << np.uint64(2 - axis)
    order = np.argsort(morton)
    deepest = deepest[order]
    morton = morton[order]
    node_of = np.empty(len(xyz), dtype=np.int64)  # by position along the curve
    keys: list[np.ndarray] = []  # of the nodes of each depth
    created = 0  # nodes of the depths done
    position = np.arange(len(xyz))  # points not yet in a node
    for depth in range(MAX_DEPTH + 1):
        code = morton[position]
        node_code = code >> np.uint64(3 * (_FINEST_BITS - depth))
        new_node = np.empty(len(code), dtype=bool)
        new_node[0] = True
        np.not_equal(node_code[1:], node_code[:-1], out=new_node[1:])
        starts = np.flatnonzero(new_node)
        counts = np.diff(np.append(starts, len(code)))
        dense = np.repeat(np.arange(len(starts)), counts)
        stays = ((counts <= LEAF_POINTS) | (depth == MAX_DEPTH))[dense]
        voxel_code = code >> np.uint64(3 * (_FINEST_BITS - depth - _GRID_BITS))
        stays[1:] |= voxel_code[1:] != voxel_code[:-1]  # first point of each voxel
        stays[0] = True
        stays |= deepest[position] <= depth
        node_of[position[stays]] = created + dense[stays]
        created += len(starts)
        node_xyz = [_compact_bits(node_code[starts] >> np.uint64(2 - axis)) for axis in range(3)]
        corner = np.column_stack(node_xyz).astype(np.int32)
        keys.append(np.hstack([np.full((len(starts), 1), depth, dtype=np.int32), corner]))
        position = position[~stays]
        if progress is not None:
            progress.step(1.0 - len(position) / len(xyz))
        if not len(position):
            break
    all_keys = np.vstack(keys)
    counts = np.bincount(node_of, minlength=len(all_keys))
    used = counts > 0
    return Octree(
        corner=lo,
        top=hi,
        center=lo + side / 2.0,
        halfsize=side / 2.0,
        spacing=side / GRID,
        order=order[_stable_argsort(node_of, len(all_keys))],
        keys=all_keys[used],
        counts=counts[used],
    )


def _limit_at_upper_edges(values, cell, corner, side, deepest):
    """Lower ``deepest`` for the points of the last finest cell of a node that lie above the
    node's upper edge as readers compute it (lower edge + side, rounded twice): they stay in
    the parent node."""
    edge = np.arange(len(values))
    for depth in range(MAX_DEPTH, 0, -1):  # each depth's edge cells are among the deeper's
        cells = float(1 << (_FINEST_BITS - depth))  # finest cells per node side
        edge = edge[(cell[edge] + 1) % cells == 0]
        step = side / (1 << depth)
        upper = (np.floor(cell[edge] / cells) * step + corner) + step
        above = edge[values[edge] > upper]
        deepest[above] = np.minimum(deepest[above], depth - 1)


def _stable_argsort(values: np.ndarray, bound: int) -> np.ndarray:
    """Stable argsort of integers below ``bound``; numpy radix-sorts 16-bit integers."""
    return np.argsort(values.astype(np.uint16) if bound <= 1 << 16 else values, kind="stable")


_SPREAD_STEPS = (
    (32, 0x1F00000000FFFF),
    (16, 0x1F0000FF0000FF),
    (8, 0x100F00F00F00F00F),
    (4, 0x10C30C30C30C30C3),
    (2, 0x1249249249249249),
)


def _spread_bits(values: np.ndarray) -> np.ndarray:
    """Moves bit i of each 21-bit integer (uint64) to bit 3 i, for Morton codes."""
    for shift, mask in _SPREAD_STEPS:
        values = (values | (values << np.uint64(shift))) & np.uint64(mask)
    return values


def _compact_bits(values: np.ndarray) -> np.ndarray:
    """Inverse of :func:`_spread_bits`: bit 3 i of each uint64 back to bit i."""
    values = values & np.uint64(_SPREAD_STEPS[-1][1])
    masks = [mask for _, mask in _SPREAD_STEPS[-2::-1]] + [(1 << _FINEST_BITS) - 1]
    for (shift, _), mask in zip(_SPREAD_STEPS[::-1], masks):
        values = (values | (values >> np.uint64(shift))) & np.uint64(mask)
    return values


def write_copc(
    path: str,
    header: laspy.LasHeader,
    xyz: np.ndarray,
    records: Callable[[np.ndarray], laspy.ScaleAwarePointRecord],
    progress: Progress | None = None,
) -> None:
    """Write a COPC file at ``path``.

    ``header`` is a LAS 1.4 header with point format 6, 7 or 8, its scales,
    offsets and VLRs (WKT, extra bytes, ...); ``xyz`` (n, 3) holds the point
    coordinates in file units, and ``records(indices)`` returns the point
    records of those points. Point counts, bounds and the COPC and LAZ VLRs are
    filled in here.
    """
    if header.point_format.id not in (6, 7, 8) or str(header.version) != "1.4":
        raise ValueError("COPC needs LAS 1.4 with point format 6, 7 or 8")
    progress = progress or Progress()
    octree = build_octree(xyz, progress.sub(0.0, 0.3), header.scales, header.offsets)
    header.mins, header.maxs = octree.corner, octree.top
    laz_vlr = lazrs.LazVlr.new_for_compression(
        header.point_format.id, header.point_format.num_extra_bytes, True
    )
    info = laspy.VLR("copc", 1, "COPC info", bytes(_COPC_INFO.size))
    header.vlrs.insert(0, info)
    header.vlrs.append(laspy.vlrs.known.LasZipVlr(laz_vlr.record_data()))
    header.are_points_compressed = True
    header.point_count = len(xyz)
    by_return = np.zeros(16, dtype=np.int64)
    gps_range = [np.inf, -np.inf]
    writing = progress.sub(0.3, 1.0)

    with open(path, "w+b") as dest:
        header.write_to(dest)
        compressor = lazrs.LasZipCompressor(dest, laz_vlr)
        starts = np.concatenate([[0], np.cumsum(octree.counts)])
        for i in range(len(octree.counts)):
            record = records(octree.order[starts[i] : starts[i + 1]])
            by_return += np.bincount(record.return_number, minlength=16)[:16]
            gps_range = [
                min(gps_range[0], float(record.gps_time.min())),
                max(gps_range[1], float(record.gps_time.max())),
            ]
            compressor.compress_many(np.frombuffer(record.array, np.uint8))
            if i + 1 < len(octree.counts):
                compressor.finish_current_chunk()
            writing.step((i + 1) / len(octree.counts))
        compressor.done()

        entries = _hierarchy_entries(dest, header, laz_vlr, octree)
        dest.seek(0, 2)
        evlr_start = dest.tell()
        dest.write(_EVLR_HEADER.pack(0, b"copc", 1000, entries.nbytes, b"COPC hierarchy"))
        dest.write(entries.tobytes())

        info.record_data = _COPC_INFO.pack(
            *octree.center,
            octree.halfsize,
            octree.spacing,
            evlr_start + _EVLR_HEADER.size,
            entries.nbytes,
            *gps_range,
        )
        header.start_of_first_evlr = evlr_start
        header.number_of_evlrs = 1
        header.number_of_points_by_return = by_return[1:16]
        dest.seek(0)
        header.write_to(dest, ensure_same_size=True)


def _hierarchy_entries(dest, header: laspy.LasHeader, laz_vlr, octree: Octree) -> np.ndarray:
    """The COPC hierarchy entries of the nodes written to ``dest``: key, byte offset and
    size (from the LAZ chunk table, one chunk per node) and point count."""
    dest.seek(header.offset_to_point_data)
    chunk_table = lazrs.read_chunk_table(dest, laz_vlr)
    sizes = np.array([size for _, size in chunk_table], dtype=np.int64)
    if len(sizes) != len(octree.counts):
        raise RuntimeError("LAZ chunk table does not match the octree nodes")
    entries = np.zeros(len(sizes), dtype=_ENTRY)
    for j, name in enumerate(("level", "x", "y", "z")):
        entries[name] = octree.keys[:, j]
    entries["offset"] = header.offset_to_point_data + 8 + np.concatenate([[0], sizes[:-1]]).cumsum()
    entries["byte_size"] = sizes
    entries["point_count"] = octree.counts
    return entries

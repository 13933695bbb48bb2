"""Reading a point cloud region by region in bounded memory, free of QGIS.

:func:`cloud_extent` tells a cloud's point count, bounds and CRS from its headers;
:func:`open_region_reader` reads the points whose XY lie in a box (or in a tile's halo box,
see :mod:`..engine.tiles`) with every dimension, so a region can be written back with
``write_point_cloud`` like a whole cloud:

- COPC: only the octree nodes overlapping the box are decompressed;
- EPT: only the data files whose key cube overlaps the box are read;
- VPC: only the assets whose ``proj:bbox`` (native CRS; without one, the asset's LAS
  header bounds) overlaps the box; a COPC asset is read through its octree;
- LAS/LAZ/text have no index: given the tiles, one streaming pass copies every point into
  the temporary file of each tile whose halo box holds it (a :class:`TileStore`), and a
  tile is then read from its file; any other box is read by a streaming pass.

Points come in the order of the whole-cloud read (``read_point_cloud``), and
``read_with_index`` also gives each point's position in that order. Coordinates are in
file units.
"""

from __future__ import annotations

import collections
import contextlib
import hashlib
import itertools
import json
import os
import re
import shutil
import socket
import sys
import tempfile
import threading
import uuid
import weakref
from dataclasses import dataclass
from typing import Iterator

import laspy
import numpy as np

from ..engine.progress import Progress
from ..engine.tiles import Box, Extent, Tile
from ..i18n import tr
from .cloud import CHUNK_POINTS, PointCloud, PointCloudError, take_rows
from .collections import collection_files
from .formats import output_format
from .las import header_crs_wkt, header_metadata, read_las
from .text import is_number, parse_rows

#: the store flushes its tile buffers to disk once they hold this many bytes together
BUFFER_BYTES = 32 * 2**20
#: a COPC reader keeps at most this many bytes of decompressed octree nodes
NODE_CACHE_BYTES = 64 * 2**20
STORE_PREFIX = ".sc-tiles-"
_STORE_NAME = re.compile(r"^\.sc-tiles-([0-9a-f]{6})-(\d+)-[0-9a-f]+$")
_EVERYWHERE = (-np.inf, np.inf)
#: the attributes a read keeps besides x, y, z: names, or None for every one
Dimensions = tuple[str, ...] | None


def _kind(path: str) -> str:
    """The kind of cloud: copc, las, ept, vpc or text (a .las/.laz with an octree is copc)."""
    if not os.path.isfile(path):
        raise PointCloudError(
            tr("The point cloud file '{path}' does not exist. Check the path.").format(path=path)
        )
    name = os.path.basename(path).lower()
    if name.endswith(".json"):
        return "ept"
    if name.endswith(".vpc"):
        return "vpc"
    if output_format(path) == "text":
        return "text"
    return "copc" if _is_copc(_las_header(path)) else "las"


def _las_header(path: str) -> laspy.LasHeader:
    try:
        with laspy.open(path) as reader:
            return reader.header
    except (laspy.LaspyException, OSError, ValueError) as error:
        raise PointCloudError(
            tr("'{path}' is not a readable LAS/LAZ file ({error}).").format(path=path, error=error)
        ) from error


def _is_copc(header: laspy.LasHeader) -> bool:
    return bool(header.vlrs) and isinstance(header.vlrs[0], laspy.copc.CopcInfoVlr)


def _header_box(header: laspy.LasHeader) -> Box:
    return Box(header.mins[0], header.mins[1], header.maxs[0], header.maxs[1])


# ----------------------------------------------------------------------------- extents


def cloud_extent(path: str) -> Extent:
    """Point count, XYZ bounds (file units) and CRS WKT of the cloud ``path``, from its
    headers (LAS/LAZ/COPC header, ``ept.json``, the VPC items); a text file is read once
    in chunks, without keeping its points."""
    kind = _kind(path)
    if kind in ("copc", "las"):
        header = _las_header(path)
        return Extent(
            header.point_count, tuple(header.mins), tuple(header.maxs), header_crs_wkt(header)
        )
    if kind == "text":
        source = _TextSource(path)
        count, lo, hi = 0, np.full(3, np.inf), np.full(3, -np.inf)
        for table in source.chunks():
            xyz = table[:, source.xyz_columns]
            count += len(xyz)
            lo, hi = np.minimum(lo, xyz.min(axis=0)), np.maximum(hi, xyz.max(axis=0))
        return Extent(count, tuple(lo), tuple(hi), None)
    files, wkt = collection_files(path)  # first: it checks the description's structure
    description = _description(path)
    counts_and_bounds = _ept_summary(description) if kind == "ept" else _vpc_summary(description)
    if not files:
        raise PointCloudError(tr("'{path}' lists no point data file.").format(path=path))
    if counts_and_bounds is None:  # not declared: from the data files' headers
        headers = [_las_header(name) for name in files]
        lo = np.min([h.mins for h in headers], axis=0)
        hi = np.max([h.maxs for h in headers], axis=0)
        counts_and_bounds = sum(h.point_count for h in headers), lo, hi
    wkt = wkt or header_crs_wkt(_las_header(files[0]))  # as read_point_cloud does
    count, lo, hi = counts_and_bounds
    return Extent(int(count), tuple(map(float, lo)), tuple(map(float, hi)), wkt)


def _description(path: str) -> dict:
    try:
        with open(path, encoding="utf-8") as stream:
            return json.load(stream)
    except (OSError, ValueError) as error:
        raise PointCloudError(
            tr("'{path}' is not a readable EPT or VPC description ({error}).").format(
                path=path, error=error
            )
        ) from error


def _ept_summary(description: dict):
    bounds = description.get("boundsConforming") or description.get("bounds")
    return _declared([description.get("points")], [bounds])


def _vpc_summary(description: dict):
    properties = [f.get("properties") for f in description.get("features", [])]
    if not properties or not all(isinstance(p, dict) for p in properties):
        return None
    return _declared(
        [p.get("pc:count") for p in properties], [p.get("proj:bbox") for p in properties]
    )


def _declared(counts: list, boxes: list):
    """The point count and (min, max) corners that a description declares, from each part's
    count and 6-number box; None when one is missing or not numbers (read from the files)."""
    try:
        if not counts or not all(isinstance(c, int) and c >= 0 for c in counts):
            return None
        corners = np.array(boxes, dtype=float)
    except (TypeError, ValueError):
        return None
    if corners.shape != (len(boxes), 6) or not np.isfinite(corners).all():
        return None
    return sum(counts), corners[:, :3].min(0), corners[:, 3:].max(0)


# ----------------------------------------------------------------------------- readers


def open_region_reader(
    path: str,
    tiles: list[Tile] | None = None,
    keep_index: bool = False,
    temp_folder: str | None = None,
    progress: Progress | None = None,
    partial: bool = False,
) -> RegionReader:
    """A reader of the regions of the cloud ``path``; use it in a ``with`` block.

    For LAS/LAZ/text, the ``tiles`` of a plan of several tiles are copied in one streaming
    pass into a :class:`TileStore` inside ``temp_folder`` (default: the system's temporary
    folder; give the output's folder to keep the data on its disk), which ``progress``
    follows and may cancel; ``keep_index`` also stores each point's position for
    ``read_with_index`` of a tile; ``partial``: the tiles cover only part of the cloud
    (the points in no tile's halo box are not stored). Indexed formats ignore these
    arguments.
    """
    kind = _kind(path)
    if kind == "copc":
        return _CopcRegions(path)
    if kind in ("ept", "vpc"):
        return _CollectionRegions(path, kind)
    return _StreamRegions(_source(path, kind), tiles, keep_index, temp_folder, progress, partial)


def _source(path: str, kind: str):
    """The streaming source of a cloud without index."""
    return _TextSource(path) if kind == "text" else _LasSource(path)


class RegionReader:
    """Reads the points whose XY lie in a box; a context manager."""

    def read(self, region: Box | Tile, dimensions: Dimensions = None) -> PointCloud:
        """The points in ``region`` (a box, or a tile: its halo box) with every dimension,
        or with x, y, z and those of ``dimensions`` the cloud has (names; fewer to copy)."""
        return self.read_with_index(region, dimensions)[0]

    def read_with_index(
        self, region: Box | Tile, dimensions: Dimensions = None
    ) -> tuple[PointCloud, np.ndarray]:
        """The points of ``region`` (as :meth:`read`) and their positions (int64) in the
        whole cloud."""
        raise NotImplementedError

    def close(self) -> None:
        """Release the files (and remove temporary tiles)."""

    def for_workers(self):
        """What a task on a cluster worker reads this cloud from, for
        :func:`open_shared_reader`: the file's path (an indexed format is read by region
        there too), or the temporary tiles of a LAS/LAZ/text, which the workers then read
        from the folder they share with this process instead of streaming the file again
        for every tile."""
        return self.path

    def __enter__(self) -> RegionReader:
        return self

    def __exit__(self, *exc_info) -> None:
        self.close()


def open_shared_reader(shared) -> RegionReader:
    """A reader, on a cluster worker, of what :meth:`RegionReader.for_workers` gave."""
    if isinstance(shared, SharedTiles):
        return _StreamRegions.of_shared(shared)
    return open_region_reader(shared)


@dataclass(frozen=True)
class SharedTiles:
    """The temporary tiles of a LAS/LAZ/text cloud (a :class:`TileStore`'s folder and tile
    numbers) as a cluster worker reads them: the folder is beside the output, on the path
    the workers share with the client."""

    path: str
    kind: str
    folder: str
    number: dict
    keep_index: bool


def _box(region: Box | Tile) -> Box:
    return region.halo if isinstance(region, Tile) else region


def _wanted(name: str, dimensions: Dimensions) -> bool:
    return dimensions is None or name in dimensions


def _alone(region: Box | Tile) -> Box | None:
    """The part of a tile's halo box no other tile of its plan reads: its core shrunk by
    its halo's width (None for a box, which any other read may overlap)."""
    if not isinstance(region, Tile):
        return None
    core, halo = region.core, region.halo
    width = max(core.xmin - halo.xmin, core.ymin - halo.ymin, halo.xmax - core.xmax)
    width = max(width, halo.ymax - core.ymax)
    return Box(core.xmin + width, core.ymin + width, core.xmax - width, core.ymax - width)


def _inside(bounds, box: Box) -> bool:
    """Whether the XY of an octree node's ``bounds`` lie inside ``box``."""
    return (
        box.xmin <= bounds.mins[0]
        and bounds.maxs[0] <= box.xmax
        and box.ymin <= bounds.mins[1]
        and bounds.maxs[1] <= box.ymax
    )


def _subset(cloud: PointCloud, keep: np.ndarray, dimensions: Dimensions = None) -> PointCloud:
    """The points ``keep`` (mask or indices) of ``cloud`` with the attributes
    ``dimensions``, same CRS, metadata and header."""
    return PointCloud(
        np.ascontiguousarray(cloud.xyz[keep]),
        {
            name: values[keep]
            for name, values in cloud.attributes.items()
            if _wanted(name, dimensions)
        },
        cloud.crs_wkt,
        cloud.metadata,
        cloud.source,
        cloud._header,
    )


def _las_cloud(points, header: laspy.LasHeader, path: str, dimensions: Dimensions = None):
    """Points of a LAS file (a ``laspy.ScaleAwarePointRecord``) as ``read_point_cloud``
    gives them (same fields and types), with the attributes ``dimensions``."""
    xyz = np.empty((len(points), 3), dtype=np.float64)
    for axis, name in enumerate("xyz"):
        xyz[:, axis] = points[name]
    attributes = {}
    for name in points.point_format.dimension_names:
        if name not in ("X", "Y", "Z") and _wanted(name, dimensions):
            values = points[name]
            attributes[name] = np.empty((len(points), *values.shape[1:]), values.dtype)
            attributes[name][:] = values
    return PointCloud(
        xyz, attributes, header_crs_wkt(header), header_metadata(header, path), path, header
    )


class _CopcRegions(RegionReader):
    """COPC through its octree: only the nodes overlapping the box are decompressed.
    Threads may share it: each thread reads the file through its own handle, in parallel,
    and the cache of decompressed nodes is shared."""

    def __init__(self, path: str):
        self.path, self.header, self.lock = path, _las_header(path), threading.Lock()
        self.cache: collections.OrderedDict[int, np.ndarray] = collections.OrderedDict()
        self.local, self.readers = threading.local(), []
        nodes = self._nodes(None)
        counts = np.array([node.point_count for node in nodes], dtype=np.int64)
        self.first_point = dict(zip((node.offset for node in nodes), np.cumsum(counts) - counts))

    @property
    def reader(self) -> laspy.CopcReader:
        """This thread's handle of the file."""
        if getattr(self.local, "reader", None) is None:
            try:
                self.local.reader = laspy.CopcReader.open(self.path)
            except (laspy.LaspyException, OSError, ValueError) as error:
                raise PointCloudError(
                    tr("'{path}' is not a readable COPC file ({error}).").format(
                        path=self.path, error=error
                    )
                ) from error
            with self.lock:
                self.readers.append(self.local.reader)
        return self.local.reader

    def _nodes(self, box: Box | None) -> list:
        """The octree nodes (overlapping ``box``) in file order."""
        bounds = None
        if box is not None:
            bounds = laspy.copc.Bounds(
                np.array([box.xmin, box.ymin, _EVERYWHERE[0]]),
                np.array([box.xmax, box.ymax, _EVERYWHERE[1]]),
            )
        reader = self.reader
        nodes = laspy.copc.load_octree_for_query(
            reader.source, reader.copc_info, reader.root_page, query_bounds=bounds
        )
        return sorted(nodes, key=lambda node: node.offset)

    def read_with_index(self, region, dimensions=None):
        box = _box(region)
        nodes = [node for node in self._nodes(box) if node.point_count > 0]
        scales, offsets = self.header.scales, self.header.offsets
        parts, index = [np.empty(0, self.header.point_format.dtype())], [np.empty(0, np.int64)]
        for node, records in zip(nodes, self._records(nodes, _alone(region))):
            xy = np.column_stack([records[n] * scales[i] + offsets[i] for i, n in enumerate("XY")])
            keep = np.flatnonzero(box.contains(xy))
            parts.append(records if keep.size == len(records) else take_rows(records, keep))
            index.append(keep + self.first_point[node.offset])
        points = laspy.ScaleAwarePointRecord(
            np.concatenate(parts), self.header.point_format, scales, offsets
        )
        return _las_cloud(points, self.header, self.path, dimensions), np.concatenate(index)

    def _records(self, nodes: list, alone: Box | None) -> list[np.ndarray]:
        """The point records of each of ``nodes`` (in file order). Decompressed nodes are
        kept up to :data:`NODE_CACHE_BYTES` for the reads that follow (the coarse nodes of
        the octree overlap many tiles), except those inside ``alone``, the part of the
        region no other tile reads."""
        with self.lock:
            found = {
                node.offset: self.cache[node.offset] for node in nodes if node.offset in self.cache
            }
        missing = [node for node in nodes if node.offset not in found]
        shared = {}
        if missing:
            # the public query() decompresses the same nodes but hides which point is whose
            array = self.reader._fetch_and_decompress_points_of_nodes(missing).array
            starts = np.cumsum([0] + [node.point_count for node in missing])
            for node, start, stop in zip(missing, starts[:-1], starts[1:]):
                records = array[start:stop]
                if alone is None or not _inside(node.bounds, alone):
                    records = shared[node.offset] = records.copy()  # not a view of the rest
                found[node.offset] = records
        with self.lock:
            for offset in found.keys() & (self.cache.keys() | shared.keys()):
                self.cache[offset] = found[offset]
                self.cache.move_to_end(offset)
            total = sum(records.nbytes for records in self.cache.values())
            while self.cache and total > NODE_CACHE_BYTES:
                total -= self.cache.popitem(last=False)[1].nbytes
        return [found[node.offset] for node in nodes]

    def close(self):
        with self.lock:
            for reader in self.readers:
                reader.__exit__(None, None, None)
            self.readers.clear()


@dataclass
class _Asset:
    """One data file of an EPT or a VPC."""

    path: str
    box: Box
    header: laspy.LasHeader
    first_point: int  # position of its first point in the whole collection


class _CollectionRegions(RegionReader):
    """EPT or VPC: only the files overlapping the box are read."""

    def __init__(self, path: str, kind: str):
        self.path = path
        files, wkt = collection_files(path)
        if not files:
            raise PointCloudError(tr("'{path}' lists no point data file.").format(path=path))
        description = _description(path)
        boxes = _ept_boxes(description, files) if kind == "ept" else _vpc_boxes(description)
        self.assets, first = [], 0
        for name, box in zip(files, boxes):
            header = _las_header(name)
            self.assets.append(_Asset(name, box or _header_box(header), header, first))
            first += header.point_count
        header = self.assets[0].header
        empty = _las_cloud(laspy.ScaleAwarePointRecord.zeros(0, header=header), header, path)
        self.empty = {  # the dimensions common to all files, as read_point_cloud keeps them
            name: values
            for name, values in empty.attributes.items()
            if all(name in a.header.point_format.dimension_names for a in self.assets)
        }
        self.crs_wkt = wkt or header_crs_wkt(self.assets[0].header)
        self.metadata = header_metadata(self.assets[0].header, self.assets[0].path)

    def read_with_index(self, region, dimensions=None):
        box = _box(region)
        parts, indices = [], []
        for asset in self.assets:
            if not asset.box.overlaps(box):
                continue
            if _is_copc(asset.header):
                with _CopcRegions(asset.path) as copc:
                    part, index = copc.read_with_index(box, dimensions)
            else:
                whole = read_las(asset.path, None)
                index = np.flatnonzero(box.contains(whole.xyz))
                part = _subset(whole, index, dimensions)
            parts.append(part)
            indices.append(index + asset.first_point)
        xyz = np.concatenate([p.xyz for p in parts] or [np.empty((0, 3))])
        attributes = {
            name: np.concatenate([p.attributes[name] for p in parts] or [empty])
            for name, empty in self.empty.items()
            if _wanted(name, dimensions)
        }
        cloud = PointCloud(xyz, attributes, self.crs_wkt, self.metadata, self.path)
        return cloud, np.concatenate(indices or [np.empty(0, np.int64)])


def _ept_boxes(description: dict, files: list[str]) -> list[Box | None]:
    """Each EPT data file's key cube ``D-X-Y-Z`` in the root ``bounds`` (None if unknown)."""
    bounds = description.get("bounds")
    boxes = []
    for name in files:
        key = re.fullmatch(r"(\d+)-(\d+)-(\d+)-(\d+)\.laz", os.path.basename(name))
        if not key or not bounds or len(bounds) != 6:
            boxes.append(None)
            continue
        depth, x, y, _ = map(int, key.groups())
        side = (bounds[3] - bounds[0]) / 2**depth, (bounds[4] - bounds[1]) / 2**depth
        x0, y0 = bounds[0] + x * side[0], bounds[1] + y * side[1]
        boxes.append(Box(x0, y0, x0 + side[0], y0 + side[1]))
    return boxes


def _vpc_boxes(description: dict) -> list[Box | None]:
    """Each VPC asset's ``proj:bbox`` (native CRS), in the order of ``collection_files``;
    the STAC ``bbox`` is in WGS 84 degrees, so it is not used."""
    boxes = []
    for feature in description["features"]:
        properties = feature.get("properties")
        values = properties.get("proj:bbox") if isinstance(properties, dict) else None
        box = None
        with contextlib.suppress(TypeError, ValueError):  # not numbers: the file's header
            numbers = [float(value) for value in values] if isinstance(values, list) else []
            if len(numbers) in (4, 6):
                half = len(numbers) // 2
                box = Box(numbers[0], numbers[1], numbers[half], numbers[half + 1])
        boxes.extend([box] * len(feature["assets"]))
    return boxes


# ----------------------------------------------------------------------------- streaming


class _LasSource:
    """A LAS/LAZ file read in chunks of raw point records."""

    def __init__(self, path: str):
        self.path, self.header = path, _las_header(path)
        self.dtype = self.header.point_format.dtype()
        self.size = self.header.point_count

    def chunks(self, progress: Progress | None = None) -> Iterator[np.ndarray]:
        """The point records (structured array) in chunks, in file order."""
        done = 0
        with laspy.open(self.path) as reader:
            for chunk in reader.chunk_iterator(CHUNK_POINTS):
                done += len(chunk)
                yield chunk.array
                if progress is not None:
                    progress.step(done / max(self.size, 1))

    def xy(self, records: np.ndarray) -> np.ndarray:
        """X and Y of ``records`` in file units."""
        scales, offsets = self.header.scales, self.header.offsets
        return np.column_stack([records[n] * scales[i] + offsets[i] for i, n in enumerate("XY")])

    def cloud(self, records: np.ndarray, dimensions: Dimensions = None) -> PointCloud:
        """The records as a cloud like ``read_point_cloud`` gives, with the attributes
        ``dimensions``."""
        header = self.header
        points = laspy.ScaleAwarePointRecord(
            records, header.point_format, header.scales, header.offsets
        )
        return _las_cloud(points, header, self.path, dimensions)


class _TextSource:
    """An ASCII text cloud read in chunks of lines (rows of float64 columns), with the
    layout rules of ``read_point_cloud``: an optional header line names the columns."""

    def __init__(self, path: str):
        self.path = path
        with open(path, encoding="utf-8", errors="replace") as lines:
            lines = [*itertools.islice((line for line in lines if line.strip()), 2), "", ""]
        first, second = lines[:2]
        self.separator = next((s for s in (",", ";", "\t") if s in first), None)
        tokens = [t.strip().strip("\"'") for t in first.lstrip("/# ").split(self.separator)]
        self.has_header = not all(is_number(t) for t in tokens)
        data = second if self.has_header else first
        columns = parse_rows([data], self.separator, path).shape[1] if data else len(tokens)
        if columns < 3:
            raise PointCloudError(
                tr(
                    "'{path}' does not hold at least three numeric columns x y z on every line. "
                    "Save the points as text with one point per line: x y z [more columns]."
                ).format(path=path)
            )
        names = tokens if self.has_header and len(tokens) == columns else []
        self.names = names or ["x", "y", "z"] + [f"column_{i + 1}" for i in range(3, columns)]
        lower = [name.lower() for name in self.names]
        self.xyz_columns = [lower.index(a) if a in lower else i for i, a in enumerate("xyz")]
        self.dtype = np.dtype((np.float64, (columns,)))
        self.size = max(os.path.getsize(path), 1)

    def chunks(self, progress: Progress | None = None) -> Iterator[np.ndarray]:
        """Rows (n, columns) float64 in chunks of lines, in file order."""
        consumed, row = 0, 1 if self.has_header else 0
        with open(self.path, encoding="utf-8", errors="replace") as lines:
            rows = (line for line in lines if line.strip())
            if self.has_header:
                consumed = len(next(rows))
            while block := list(itertools.islice(rows, CHUNK_POINTS)):
                table = parse_rows(block, self.separator, self.path)
                if table.shape[1] != self.dtype.shape[0]:
                    raise PointCloudError(
                        tr(
                            "'{path}' does not hold the same number of columns on every line. "
                            "Save the points as text with one point per line."
                        ).format(path=self.path)
                    )
                self._check_numbers(table, row)
                row += len(block)
                consumed += sum(map(len, block))
                yield table
                if progress is not None:
                    progress.step(consumed / self.size)

    def _check_numbers(self, table: np.ndarray, row: int) -> None:
        broken = ~np.isfinite(table[:, self.xyz_columns]).all(axis=1)
        if broken.any():
            raise PointCloudError(
                tr(
                    "'{path}' has points whose x, y or z is not a number (nan, inf or empty), the "
                    "first on line {line}. Remove those lines and run again."
                ).format(path=self.path, line=row + int(np.argmax(broken)) + 1)
            )

    def xy(self, table: np.ndarray) -> np.ndarray:
        """X and Y of the rows."""
        return table[:, self.xyz_columns[:2]]

    def cloud(self, table: np.ndarray, dimensions: Dimensions = None) -> PointCloud:
        """The rows as a cloud like ``read_point_cloud`` gives, with the attributes
        ``dimensions``."""
        xyz = np.ascontiguousarray(table[:, self.xyz_columns])
        attributes = {
            name: np.ascontiguousarray(table[:, i])
            for i, name in enumerate(self.names)
            if i not in self.xyz_columns and _wanted(name, dimensions)
        }
        return PointCloud(xyz, attributes, None, {}, self.path)


class _StreamRegions(RegionReader):
    """LAS/LAZ/text: tiles from a :class:`TileStore`, other boxes by a streaming pass."""

    def __init__(self, source, tiles, keep_index, temp_folder, progress, partial=False):
        self.source, self.path = source, source.path
        self.store = None
        if tiles and len(tiles) > 1:  # one tile is read by one streaming pass, like any box
            self.store = TileStore(source, tiles, temp_folder, keep_index, progress, partial)

    @classmethod
    def of_shared(cls, shared: SharedTiles) -> _StreamRegions:
        """A reader of the tiles another process stored (see :class:`SharedTiles`)."""
        reader = cls(_source(shared.path, shared.kind), None, shared.keep_index, None, None)
        reader.store = TileStore.of_shared(reader.source, shared)
        return reader

    def for_workers(self):
        if self.store is None:
            return self.path
        store = self.store
        kind = "text" if isinstance(self.source, _TextSource) else "las"
        return SharedTiles(self.path, kind, store.folder, store.number, store.keep_index)

    def _stored(self, region) -> bool:
        return self.store is not None and isinstance(region, Tile) and region in self.store

    def read(self, region, dimensions=None):
        if self._stored(region):
            return self.source.cloud(self.store.read(region)[0], dimensions)
        return super().read(region, dimensions)

    def read_with_index(self, region, dimensions=None):
        if self._stored(region):
            records, index = self.store.read(region)
            if index is None:
                raise ValueError("The tile store keeps the positions only with keep_index.")
            return self.source.cloud(records, dimensions), index
        box, parts, indices, first = _box(region), [], [], 0
        for records in self.source.chunks():
            keep = np.flatnonzero(box.contains(self.source.xy(records)))
            parts.append(take_rows(records, keep))
            indices.append(keep + first)
            first += len(records)
        records = np.concatenate(parts or [np.empty(0, self.source.dtype)])
        return (
            self.source.cloud(records, dimensions),
            np.concatenate(indices or [np.empty(0, np.int64)]),
        )

    def close(self):
        if self.store is not None:
            self.store.remove()


class TileStore:
    """The points of a cloud without spatial index copied, in one streaming pass, into one
    temporary file per tile holding every point of its halo box (so halo points are in
    several files), as raw records in file order. Memory: one chunk plus
    :data:`BUFFER_BYTES` of buffers.

    The files live in a new folder ``.sc-tiles-<host>-<pid>-<random>`` of ``parent``
    (default: the system's temporary folder), removed by :meth:`remove`, on any error or
    cancel while filling, and at the latest when the store is garbage collected or Python
    exits; folders left by dead processes of this host are removed on creation.
    """

    def __init__(self, source, tiles, parent=None, keep_index=False, progress=None, partial=False):
        self.source, self.keep_index = source, keep_index
        self.number = {tile: i for i, tile in enumerate(tiles)}
        self.folder = _new_store_folder(parent or tempfile.gettempdir())
        self._remover = weakref.finalize(self, shutil.rmtree, self.folder, True)
        try:
            self._fill(_HaloGrid(tiles, partial), progress)
        except BaseException:
            self.remove()
            raise

    @classmethod
    def of_shared(cls, source, shared: SharedTiles) -> TileStore:
        """The store another process filled, read from its folder (not removed here: the
        process that filled it removes it)."""
        store = cls.__new__(cls)
        store.source, store.keep_index = source, shared.keep_index
        store.number, store.folder = shared.number, shared.folder
        store._remover = lambda: None
        return store

    def __contains__(self, tile: Tile) -> bool:
        return tile in self.number

    def _file(self, number: int, suffix: str) -> str:
        return os.path.join(self.folder, f"{number}.{suffix}")

    def _fill(self, grid: _HaloGrid, progress: Progress | None) -> None:
        buffers: dict[str, list[bytes]] = {}  # file name -> bytes to append
        buffered, first = 0, 0
        for records in self.source.chunks(progress):
            tile_of, point_of = grid.members(self.source.xy(records), self.source.path)
            copies = take_rows(records, point_of)  # every tile's records, tile after tile
            starts = np.flatnonzero(np.diff(tile_of, prepend=-1))
            for start, stop in zip(starts, [*starts[1:], len(tile_of)]):
                points, number = point_of[start:stop], int(tile_of[start])
                parts = [(self._file(number, "bin"), copies[start:stop].tobytes())]
                if self.keep_index:
                    parts.append((self._file(number, "idx"), (points + first).tobytes()))
                for name, data in parts:
                    buffers.setdefault(name, []).append(data)
                    buffered += len(data)
            first += len(records)
            if buffered > BUFFER_BYTES:
                _append(buffers)
                buffered = 0
        _append(buffers)

    def read(self, tile: Tile) -> tuple[np.ndarray, np.ndarray | None]:
        """The records of ``tile``'s halo box in file order, and their positions in the
        file (None unless the store keeps them)."""
        data, index = (self._file(self.number[tile], suffix) for suffix in ("bin", "idx"))
        records = np.fromfile(data, self.source.dtype) if os.path.exists(data) else None
        positions = np.fromfile(index, np.int64) if os.path.exists(index) else None
        if records is None:  # no point in this halo box
            records, positions = np.empty(0, self.source.dtype), np.empty(0, np.int64)
        return records, positions if self.keep_index else None

    def remove(self) -> None:
        """Remove the folder and its tiles."""
        self._remover()


def _append(buffers: dict[str, list[bytes]]) -> None:
    """Append the buffered bytes to their files and empty the buffers."""
    for name, parts in buffers.items():
        with open(name, "ab") as out:
            out.write(b"".join(parts))
    buffers.clear()


class _HaloGrid:
    """Which halo boxes of a grid plan (or, ``partial``, of a block of its tiles: a point
    outside them is in none) hold each point (tiles overlap by their halos)."""

    def __init__(self, tiles: list[Tile], partial: bool = False):
        columns = {t.column: (t.halo.xmin, t.halo.xmax) for t in tiles}
        rows = {t.row: (t.halo.ymin, t.halo.ymax) for t in tiles}
        self.x_lo, self.x_hi = (np.array([columns[c][i] for c in sorted(columns)]) for i in (0, 1))
        self.y_lo, self.y_hi = (np.array([rows[r][i] for r in sorted(rows)]) for i in (0, 1))
        self.number = np.full((len(rows), len(columns)), -1, dtype=np.int64)
        column, row = min(columns), min(rows)
        for i, tile in enumerate(tiles):
            self.number[tile.row - row, tile.column - column] = i
        self.partial = partial

    def members(self, xy: np.ndarray, path: str) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (tile number, point position) of every point in every halo box holding it,
        sorted by tile and then by point."""
        spans = []
        for values, lo, hi in ((xy[:, 0], self.x_lo, self.x_hi), (xy[:, 1], self.y_lo, self.y_hi)):
            first = np.searchsorted(hi, values, side="left")  # first halo with max >= value
            last = np.searchsorted(lo, values, side="right") - 1  # last halo with min <= value
            spans.append((first, last))
        (c0, c1), (r0, r1) = spans
        if not self.partial and ((c0 > c1) | (r0 > r1)).any():
            raise PointCloudError(
                tr(
                    "'{path}' holds points outside the bounds its header declares. The header is "
                    "wrong; export the file again (e.g. with CloudCompare or PDAL)."
                ).format(path=path)
            )
        widest = max(int((c1 - c0).max(initial=0)), int((r1 - r0).max(initial=0))) + 1
        candidates = np.full((len(xy), widest * widest), -1, dtype=np.int64)
        for k, (dc, dr) in enumerate(itertools.product(range(widest), repeat=2)):
            column, row = c0 + dc, r0 + dr
            inside = (column <= c1) & (row <= r1)
            candidates[inside, k] = self.number[row[inside], column[inside]]
        candidates = candidates.ravel()  # point after point
        pairs = np.flatnonzero(candidates >= 0)
        tile_of, point_of = candidates[pairs], pairs // (widest * widest)
        small = tile_of.astype(np.uint16) if self.number.size <= 1 << 16 else tile_of
        order = np.argsort(small, kind="stable")  # a radix sort for 16-bit numbers
        return tile_of[order], point_of[order]


def _host() -> str:
    return hashlib.sha1(socket.gethostname().encode()).hexdigest()[:6]


def _new_store_folder(parent: str) -> str:
    """A new store folder in ``parent``, after removing those of dead local processes."""
    if not os.path.isdir(parent):
        raise PointCloudError(
            tr("The folder '{folder}' for temporary tiles does not exist.").format(folder=parent)
        )
    host = _host()
    for name in os.listdir(parent):
        match = _STORE_NAME.match(name)
        if match and match.group(1) == host and not _process_alive(int(match.group(2))):
            shutil.rmtree(os.path.join(parent, name), ignore_errors=True)
    folder = os.path.join(parent, f"{STORE_PREFIX}{host}-{os.getpid()}-{uuid.uuid4().hex[:6]}")
    os.mkdir(folder)
    return folder


def _process_alive(pid: int) -> bool:
    """True when a process ``pid`` runs on this machine."""
    if sys.platform == "win32":  # os.kill would stop it there
        import ctypes

        kernel = ctypes.windll.kernel32
        handle = kernel.OpenProcess(0x1000, False, pid)  # PROCESS_QUERY_LIMITED_INFORMATION
        if not handle:
            return False
        code = ctypes.c_ulong()
        kernel.GetExitCodeProcess(handle, ctypes.byref(code))
        kernel.CloseHandle(handle)
        return code.value == 259  # STILL_ACTIVE
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def empty_cloud(path: str) -> PointCloud:
    """A cloud of no point with every dimension, header, CRS and metadata the whole cloud
    ``path`` has (a template for writing its points), from its headers alone."""
    kind = _kind(path)
    if kind in ("copc", "las"):
        source = _LasSource(path)
        return source.cloud(np.empty(0, source.dtype))
    if kind == "text":
        source = _TextSource(path)
        return source.cloud(np.empty((0, len(source.names)), np.float64))
    reader = _CollectionRegions(path, kind)
    header = reader.assets[0].header
    return PointCloud(
        np.empty((0, 3)), dict(reader.empty), reader.crs_wkt, reader.metadata, path, header
    )

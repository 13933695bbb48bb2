"""Output point clouds written tile by tile, so that no output cloud is ever whole in memory.

:func:`open_tiled_writer` gives a writer whose :meth:`~TiledWriter.add_tile` takes the points of
one tile (a :class:`PointCloud` subset and its new attributes) and writes them at once:

* ``.vpc``: a virtual point cloud, the STAC ItemCollection that QGIS (3.32 and later) opens as
  one layer and that pdal_wrench writes: one COPC file per tile in the folder named as the
  output without ``.vpc`` (pdal_wrench's convention: ``survey.vpc`` -> ``survey/``), one STAC
  item per tile with its bounding box, point count, CRS and dimensions.
* ``.copc.laz``: one COPC file assembled from the tiles. Its octree's root cube is known in
  advance from the total bounds, and the tiles are whole columns of the octree's nodes at depth
  ``tile_depth`` (see :meth:`TiledWriter.tile_index`): the nodes from that depth down are
  compressed and appended to the file as each tile arrives; the few points of the coarser
  nodes (the level-of-detail sample QGIS draws first) wait in a temporary file and are written,
  with the hierarchy, when the writer closes.

Each node keeps one point per voxel of a ``copc.GRID``³ grid over its cube and passes the rest to
its children (a node from ``tile_depth`` down with at most ``copc.LEAF_POINTS`` points keeps
them all), and every point lies in the cubes of its nodes as readers compute them.

Every output of a run is committed together through the run's output transaction (see
``atomic``); a failed or cancelled write leaves nothing.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import json
import os
import shutil
import struct
from dataclasses import dataclass

import laspy
import lazrs
import numpy as np

from ..i18n import tr
from . import copc
from .atomic import atomic_destination, current_transaction, output_extension, replace_path
from .cloud import PointCloud, PointCloudError, plain_write_errors, take_rows
from .crs import stored_wkt
from .formats import output_format
from .las import _ExtraBytesRanges, _las_layout, _point_records, text_scales_offsets

#: depth of the octree nodes whose columns are the tiles of a ``.copc.laz`` (4^2 = 16 tiles)
TILE_DEPTH = 2
_ALL = slice(None)  # every point of a tile
_STAC_EXTENSIONS = [
    "https://stac-extensions.github.io/pointcloud/v1.0.0/schema.json",
    "https://stac-extensions.github.io/projection/v1.1.0/schema.json",
]
#: PDAL's names of the LAS dimensions whose name is not laspy's in CamelCase
_PDAL_NAMES = {"scan_angle": "ScanAngleRank", "scanner_channel": "ScanChannel", "nir": "Infrared"}
_PDAL_TYPES = {"f": "floating", "i": "signed", "u": "unsigned", "b": "unsigned"}


@contextlib.contextmanager
def open_tiled_writer(
    path: str,
    template: PointCloud,
    attribute_dtypes: dict[str, np.dtype],
    total_bounds: tuple[np.ndarray, np.ndarray],
    crs_wkt: str | None = None,
    metadata: dict | None = None,
    tile_depth: int = TILE_DEPTH,
):
    """Yield a :class:`TiledWriter` for the output ``path`` (``.vpc``, ``.copc.laz``, or
    ``.las``, ``.laz`` and text, see :mod:`.streamed`).

    ``template`` gives the input's dimensions and LAS header (its points are not used);
    ``attribute_dtypes`` the new attributes each tile brings; ``total_bounds`` the (min, max)
    corners (file units) of all the points to be written (from the input's header: when they
    are the points' own bounds, the output header's bounds equal the data). ``crs_wkt`` and
    ``metadata`` default to the template's, as in ``write_point_cloud``; ``tile_depth`` sets
    the tile grid (4^tile_depth tiles, see :meth:`TiledWriter.tile_index`). The output appears
    when the block ends (with the run's other outputs inside an output transaction); an error
    or cancel in the block leaves nothing.
    """
    kind = "vpc" if path.lower().endswith(".vpc") else output_format(path)
    if os.path.abspath(path) == os.path.abspath(template.source):
        raise PointCloudError(
            tr(
                "The output '{path}' is the input point cloud. Choose another output file; the "
                "input is never overwritten."
            ).format(path=path)
        )
    with plain_write_errors(path):
        layout = _Layout(template, attribute_dtypes, total_bounds, crs_wkt, metadata, kind)
    with atomic_destination(path) as temporary:
        if kind == "vpc":
            with _vpc_writer(path, temporary, layout, tile_depth) as writer:
                yield writer
        elif kind in ("las", "laz", "text"):
            from .streamed import streamed_writer

            with streamed_writer(path, temporary, layout, tile_depth) as writer:
                yield writer
        else:
            with plain_write_errors(path):
                writer = _CopcStreamWriter(path, temporary, layout, tile_depth)
            with contextlib.closing(writer):
                yield writer
                writer.finish()


def write_vpc(path, kind, cloud, new_attributes, metadata, crs_wkt, progress) -> None:
    """Write a whole cloud as a virtual point cloud (the ``.vpc`` writer of io.formats): its
    points in the COPC tiles of the output's tile grid, in the folder beside it."""
    dtypes = {name: values.dtype for name, values in new_attributes.items()}
    bounds = (cloud.xyz.min(axis=0), cloud.xyz.max(axis=0))
    with open_tiled_writer(path, cloud, dtypes, bounds, crs_wkt, metadata) as writer:
        tiles = writer.tile_index(cloud.xyz)
        order = np.argsort(tiles, kind="stable")
        starts = np.flatnonzero(np.diff(tiles[order], prepend=-1))
        for number, members in enumerate(np.split(order, starts[1:])):
            tile = dataclasses.replace(
                cloud,
                xyz=cloud.xyz[members],
                attributes={name: values[members] for name, values in cloud.attributes.items()},
            )
            writer.add_tile(
                tile, {name: values[members] for name, values in new_attributes.items()}
            )
            progress.step((number + 1) / len(starts))


class _Layout:
    """The output's LAS header and the point records of each tile in that layout."""

    def __init__(self, template, attribute_dtypes, total_bounds, crs_wkt, metadata, kind):
        self.kind = "copc" if kind == "vpc" else kind  # a VPC's tiles are COPC files
        lo, hi = (np.asarray(corner, dtype=np.float64) for corner in total_bounds)
        # two points at the corners: text inputs get their scales and offsets from them
        corners = np.vstack([lo, hi])
        self._template = PointCloud(
            corners,
            {name: np.zeros(2, values.dtype) for name, values in template.attributes.items()},
            template.crs_wkt,
            template.metadata,
            template.source,
            template._header,
        )
        self._new = {name: np.zeros(2, dtype) for name, dtype in attribute_dtypes.items()}
        self.metadata = template.metadata if metadata is None else metadata
        self.crs_wkt = stored_wkt(crs_wkt, template.crs_wkt)
        if self.kind == "text":  # no LAS header: a grid to place the tiles on
            self.scales, self.offsets = text_scales_offsets(corners)
        else:
            header = self.header()
            self.scales, self.offsets = header.scales, header.offsets
        self.lo = self.stored(lo)
        self.hi = self.stored(hi)

    @property
    def template(self) -> PointCloud:
        """The output's points at the two corners of the total bounds, with the template's
        dimensions (zeros), header, CRS and metadata."""
        return self._template

    @property
    def new_dtypes(self) -> dict[str, np.dtype]:
        """The dtype of each new attribute, by name."""
        return {name: values.dtype for name, values in self._new.items()}

    def header(self) -> laspy.LasHeader:
        """A new LAS header of the output (scales, offsets, VLRs, extra bytes)."""
        return _las_layout(self._template, self._new, self.kind, self.metadata, self.crs_wkt)[0]

    def stored(self, xyz: np.ndarray) -> np.ndarray:
        """``xyz`` as a LAS reader gives them back from the stored integers."""
        return np.round((xyz - self.offsets) / self.scales) * self.scales + self.offsets

    def check(self, tile: PointCloud, new_attributes: dict[str, np.ndarray]) -> None:
        """Refuse new attributes that are not the output's, or not one value per point."""
        if set(new_attributes) != set(self._new):
            raise ValueError(f"a tile brings {sorted(new_attributes)}, not {sorted(self._new)}")
        for name, values in new_attributes.items():
            if values.shape != (tile.n,):
                raise ValueError(f"attribute '{name}' has {values.shape} values for {tile.n}")

    def columns(self, tile: PointCloud, new_attributes: dict[str, np.ndarray]) -> dict:
        """The values of every output dimension but X, Y, Z for the points of ``tile``."""
        self.check(tile, new_attributes)
        new = {
            name: values.astype(self._new[name].dtype) for name, values in new_attributes.items()
        }
        return _las_layout(tile, new, self.kind, {}, None)[1]

    def records(self, header, tile, columns, index=_ALL) -> laspy.ScaleAwarePointRecord:
        """The point records of the points ``index`` of ``tile`` in the layout of ``header``."""
        record = _point_records(header, columns, tile.xyz, index)
        xyz = np.column_stack([record.x, record.y, record.z]) if len(record) else np.zeros((0, 3))
        if ((xyz < self.lo - 0.5 * self.scales) | (xyz > self.hi + 0.5 * self.scales)).any():
            raise ValueError("a tile holds points outside the total bounds given to the writer")
        return record


class TiledWriter:
    """Writes an output cloud one tile at a time (see :func:`open_tiled_writer`).

    A tile is written in two steps: :meth:`encoder` gives a :class:`TileEncoder` that a
    task (a thread or a Dask worker) uses to turn the tile's points into what the output
    stores, in a scratch file; :meth:`add_encoded` then adds that file to the output, in
    this process. :meth:`add_tile` does both here."""

    def __init__(self, path: str, layout: _Layout, depth: int, scratch: str):
        self.path, self.layout, self.depth, self.scratch = path, layout, depth, scratch
        self.corner = layout.lo  # the octree's root cube (file units)
        self.side = float((layout.hi - layout.lo).max()) or 1.0

    @property
    def tile_count(self) -> int:
        """Number of tiles: the columns of the octree's depth-``tile_depth`` nodes."""
        return 4**self.depth

    def tile_index(self, xyz: np.ndarray) -> np.ndarray:
        """The tile (0 .. tile_count - 1) of each point ``xyz`` (n, 3, file units). A tile given
        to :meth:`add_tile` of a ``.copc.laz`` must hold every point of the tiles it covers and
        only those; a ``.vpc`` takes any tiles."""
        return column_index(self.layout.stored(xyz), self.corner, self.side, self.depth)

    def add_tile(self, tile: PointCloud, new_attributes: dict[str, np.ndarray]) -> None:
        """Write the points of ``tile`` with their ``new_attributes`` (one array per name
        given to :func:`open_tiled_writer`, one value per point)."""
        if tile.n:
            self.add_encoded(self.encoder().encode(tile, new_attributes, self.scratch))

    def encoder(self) -> TileEncoder:
        """What encodes a tile for this output (picklable: it can run on a Dask worker)."""
        raise NotImplementedError

    def add_encoded(self, encoded) -> None:
        """Add a tile encoded by :meth:`encoder` to the output; its scratch file goes."""
        raise NotImplementedError


class TileEncoder:
    """Turns the points of one tile into what a tiled output stores (see
    :meth:`TiledWriter.encoder`), for the output ``path`` in ``layout``."""

    def __init__(self, path: str, layout: _Layout):
        self.path, self.layout = path, layout

    def encode(self, tile: PointCloud, new_attributes: dict[str, np.ndarray], scratch: str):
        """Encode the points of ``tile`` with their ``new_attributes`` into the file
        ``scratch``; what :meth:`TiledWriter.add_encoded` takes, or None for no point."""
        if tile.n == 0:
            return None
        self.layout.check(tile, new_attributes)
        with plain_write_errors(self.path):
            return self._encode(tile, new_attributes, scratch)

    def _encode(self, tile: PointCloud, new_attributes: dict[str, np.ndarray], scratch: str):
        raise NotImplementedError


@dataclass(frozen=True)
class _TileStats:
    """What the header sums over the tiles: extra-bytes ranges, points by return, GPS time
    range."""

    low: dict
    high: dict
    by_return: np.ndarray
    gps_range: tuple[float, float]

    @classmethod
    def of(cls, record: laspy.ScaleAwarePointRecord, ranges: _ExtraBytesRanges) -> _TileStats:
        times = np.asarray(record.gps_time)
        return cls(
            *ranges.ranges_of(record),
            np.bincount(record.return_number, minlength=16)[:16],
            (float(times.min()), float(times.max())),
        )


# ----------------------------------------------------------------------------- VPC


def vpc_tile_folder(path: str) -> str:
    """The folder of the tiles of the virtual point cloud ``path``: its name without ``.vpc``."""
    return path[: len(path) - len(output_extension(path))]


@contextlib.contextmanager
def _vpc_writer(path: str, temporary: str, layout: _Layout, depth: int):
    """The VPC writer into ``temporary``; its tiles go to the folder of ``temporary`` (a
    companion that the transaction renames with it) and their links to the final folder."""
    folder = vpc_tile_folder(temporary)
    with plain_write_errors(path):
        os.mkdir(folder)
    try:
        writer = _VpcWriter(path, layout, depth, folder)
        yield writer
        with plain_write_errors(path):
            writer.write_collection(temporary)
            if current_transaction() is None:  # alone, the folder goes in place before the file
                replace_path(folder, vpc_tile_folder(path))
    except BaseException:
        shutil.rmtree(folder, ignore_errors=True)
        raise


class _VpcWriter(TiledWriter):
    def __init__(self, path: str, layout: _Layout, depth: int, folder: str):
        super().__init__(path, layout, depth, os.path.join(folder, ".tile.copc.laz"))
        self.folder, self.link_folder = folder, os.path.basename(vpc_tile_folder(path))
        self.items: list[dict] = []

    def encoder(self) -> TileEncoder:
        return _VpcTileEncoder(self.path, self.layout)

    def add_encoded(self, encoded) -> None:
        if encoded is None:
            return
        name = f"tile-{len(self.items) + 1:04d}.copc.laz"
        with plain_write_errors(self.path):
            os.replace(encoded.path, os.path.join(self.folder, name))
        self.items.append(self._item(name, encoded.header))

    def _item(self, name: str, header: laspy.LasHeader) -> dict:
        """The STAC item of the tile file ``name`` (as pdal_wrench's build_vpc writes it)."""
        box = [*map(float, header.mins), *map(float, header.maxs)]
        geometry, bbox = _wgs84_footprint(box, self.layout.crs_wkt)
        properties = {
            "datetime": f"{header.creation_date or '1970-01-01'}T00:00:00Z",
            "pc:count": int(header.point_count),
            "pc:type": "lidar",
            "pc:encoding": "?",
            "pc:schemas": _pdal_schema(header.point_format),
            "proj:bbox": box,
            "proj:geometry": _polygon(box),
        }
        if self.layout.crs_wkt:
            properties["proj:wkt2"] = self.layout.crs_wkt
        return {
            "type": "Feature",
            "stac_version": "1.0.0",
            "stac_extensions": _STAC_EXTENSIONS,
            "id": name[: -len(".copc.laz")],
            "geometry": geometry,
            "bbox": bbox,
            "properties": properties,
            "links": [],
            "assets": {"data": {"href": f"./{self.link_folder}/{name}", "roles": ["data"]}},
        }

    def write_collection(self, path: str) -> None:
        """Write the FeatureCollection of the tiles written to ``path``."""
        if not self.items:
            raise PointCloudError(tr("No tile holds any point: there is nothing to write."))
        with open(path, "w", encoding="utf-8") as stream:
            json.dump({"type": "FeatureCollection", "features": self.items}, stream)


@dataclass(frozen=True)
class _EncodedVpcTile:
    """A tile of a VPC: its COPC file and header."""

    path: str
    header: laspy.LasHeader


class _VpcTileEncoder(TileEncoder):
    """Writes a tile of a VPC as its own COPC file."""

    def _encode(self, tile, new_attributes, scratch):
        header = self.layout.header()
        ranges = _ExtraBytesRanges(header)
        columns = self.layout.columns(tile, new_attributes)

        def records(index):
            record = self.layout.records(header, tile, columns, index)
            ranges.grow(record)
            return record

        copc.write_copc(scratch, header, tile.xyz, records)
        return _EncodedVpcTile(scratch, header)


def _polygon(box: list[float]) -> dict:
    """The GeoJSON polygon of the horizontal rectangle of ``box`` (x0, y0, z0, x1, y1, z1)."""
    x0, y0, _, x1, y1, _ = box
    return {"type": "Polygon", "coordinates": [[[x0, y0], [x1, y0], [x1, y1], [x0, y1], [x0, y0]]]}


def _wgs84_footprint(box: list[float], crs_wkt: str | None) -> tuple[dict, list[float]]:
    """GeoJSON geometry and bbox of ``box`` in WGS 84 longitude/latitude, as STAC asks; in the
    cloud's own CRS when it is unknown or GDAL's osr cannot transform it (as pdal_wrench)."""
    try:
        from osgeo import osr
    except ImportError:
        return _polygon(box), box
    source, wgs84 = osr.SpatialReference(), osr.SpatialReference()
    wgs84.ImportFromEPSG(4326)
    for srs in (source, wgs84):
        srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    try:
        if not crs_wkt or source.ImportFromWkt(crs_wkt) != 0:
            return _polygon(box), box
        transform = osr.CoordinateTransformation(source, wgs84)
        x0, y0, z0, x1, y1, z1 = box
        corners = transform.TransformPoints([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
    except (RuntimeError, TypeError, AttributeError):  # no transformation to WGS 84
        return _polygon(box), box
    lon, lat = [c[0] for c in corners], [c[1] for c in corners]
    ring = [[x, y] for x, y in zip(lon, lat)]
    geometry = {"type": "Polygon", "coordinates": [ring + ring[:1]]}
    return geometry, [min(lon), min(lat), z0, max(lon), max(lat), z1]


def _pdal_schema(point_format) -> list[dict]:
    """The dimensions of ``point_format`` as PDAL names and types them (``pc:schemas``)."""
    schema = []
    extra = set(point_format.extra_dimension_names)
    for dimension in point_format.dimensions:
        name = dimension.name
        if name in ("X", "Y", "Z"):  # PDAL gives the coordinates as doubles
            schema.append({"name": name, "type": "floating", "size": 8})
            continue
        if name not in extra:
            name = _PDAL_NAMES.get(name, "".join(p.title() for p in name.split("_")))
        size = max(dimension.num_bits // 8, 1)
        kind = "b" if dimension.num_bits < 8 else dimension.dtype.base.kind
        schema.append({"name": name, "type": _PDAL_TYPES[kind], "size": size})
    return schema


# ----------------------------------------------------------------------------- COPC


class _CopcStreamWriter(TiledWriter):
    """One COPC file from tiles that are whole columns of depth-``depth`` octree nodes.

    The LAZ point data is written here as LAZ lays it out (the offset of the chunk table,
    the chunks, the chunk table); each tile's chunks come compressed by its task."""

    def __init__(self, path: str, temporary: str, layout: _Layout, depth: int):
        super().__init__(path, layout, depth, f"{temporary}.tile")
        self.header = header = layout.header()
        header.mins, header.maxs = layout.lo, layout.hi
        self.laz_vlr = _prepare_copc_header(header)
        self.ranges = _ExtraBytesRanges(header)
        self.by_return = np.zeros(16, dtype=np.int64)
        self.gps_range = [np.inf, -np.inf]
        self.keys: list[np.ndarray] = []  # of the nodes written, in file order
        self.chunks: list[np.ndarray] = []  # (points, bytes) of each node's chunk
        self.columns_done: set[int] = set()
        self.lod_nodes: list[np.ndarray] = []
        self.lod_path = f"{temporary}.lod"  # the coarse nodes' points until finish()
        self.dest = open(temporary, "w+b")  # closed by close()
        try:
            self.lod = open(self.lod_path, "w+b")
            header.write_to(self.dest)
            self.dest.write(bytes(_CHUNK_TABLE_OFFSET.size))  # filled in by finish()
        except BaseException:
            self.close()
            raise

    def encoder(self) -> TileEncoder:
        return _CopcTileEncoder(self.path, self.layout, self.corner, self.side, self.depth)

    def add_encoded(self, encoded) -> None:
        if encoded is None:
            return
        columns_here = set(encoded.columns)
        if columns_here & self.columns_done:
            raise ValueError("a tile holds points of an earlier tile's column (see tile_index)")
        self.columns_done |= columns_here
        stats = encoded.stats
        self.ranges.include(stats.low, stats.high)
        self.by_return += stats.by_return
        self.gps_range = [
            min(self.gps_range[0], stats.gps_range[0]),
            max(self.gps_range[1], stats.gps_range[1]),
        ]
        with plain_write_errors(self.path):
            with open(encoded.path, "rb") as stream:
                _copy(stream, self.dest, int(encoded.chunks[:, 1].sum()))
                _copy(stream, self.lod, -1)
            os.remove(encoded.path)
        self.chunks.append(encoded.chunks)
        self.keys.append(encoded.keys)
        self.lod_nodes.append(encoded.coarse_nodes)

    def finish(self) -> None:
        """Write the coarse nodes, the chunk table and the hierarchy; complete the header."""
        with plain_write_errors(self.path):
            self._finish()

    def _finish(self) -> None:
        self.lod.flush()
        nodes = np.vstack(self.lod_nodes) if self.lod_nodes else np.zeros((0, 5), np.int64)
        if len(nodes):  # in memory one depth at a time
            stored = np.memmap(self.lod_path, dtype=self.header.point_format.dtype(), mode="r")
            for depth in np.unique(nodes[:, 0]):
                index = np.flatnonzero(nodes[:, 0] == depth)
                record = laspy.ScaleAwarePointRecord(
                    np.array(stored[index]),
                    self.header.point_format,
                    self.header.scales,
                    self.header.offsets,
                )
                depth_nodes = nodes[index]
                data, chunks, keys = compress_nodes(
                    record.array, depth_nodes, chunk_order(depth_nodes), self.laz_vlr
                )
                self.dest.write(data)
                self.chunks.append(chunks)
                self.keys.append(keys)
            del stored
        chunks = np.vstack(self.chunks) if self.chunks else np.zeros((0, 2), np.int64)
        if not len(chunks):
            raise PointCloudError(tr("No tile holds any point: there is nothing to write."))
        table = self.dest.tell()
        lazrs.write_chunk_table(self.dest, [tuple(map(int, row)) for row in chunks], self.laz_vlr)
        self.dest.seek(self.header.offset_to_point_data)
        self.dest.write(_CHUNK_TABLE_OFFSET.pack(table))
        self.dest.seek(0, 2)
        _write_hierarchy(self.dest, self.header, np.vstack(self.keys), chunks)
        info = self.header.vlrs[0]
        info.record_data = copc._COPC_INFO.pack(
            *(self.corner + self.side / 2.0),
            self.side / 2.0,
            self.side / copc.GRID,
            self.header.start_of_first_evlr + copc._EVLR_HEADER.size,
            len(chunks) * copc._ENTRY.itemsize,
            *self.gps_range,
        )
        self.header.point_count = int(chunks[:, 0].sum())
        self.header.number_of_points_by_return = self.by_return[1:16]
        self.dest.seek(0)
        self.header.write_to(self.dest, ensure_same_size=True)

    def close(self) -> None:
        """Close the file and remove the temporary stores of the coarse nodes and tiles."""
        self.dest.close()
        if hasattr(self, "lod"):
            self.lod.close()
        for path in (self.lod_path, self.scratch):
            with contextlib.suppress(OSError):
                os.remove(path)


#: the first 8 bytes of LAZ point data: where the chunk table starts
_CHUNK_TABLE_OFFSET = struct.Struct("<q")


@dataclass(frozen=True)
class _EncodedCopcTile:
    """A tile of a streamed COPC: its scratch file holds the compressed chunks of its fine
    nodes, then the raw records of its coarse points."""

    path: str
    chunks: np.ndarray  # (points, bytes) of each chunk, in the file's order
    keys: np.ndarray  # (depth, x, y, z) of each chunk's node
    coarse_nodes: np.ndarray  # depth, x, y, z and voxel of each coarse point
    columns: tuple  # the octree columns the tile holds
    stats: _TileStats


class _CopcTileEncoder(TileEncoder):
    """Assigns a tile's points to the octree's nodes and compresses the nodes from the
    tile depth down; the coarser nodes' points are kept raw for the writer's finish."""

    def __init__(self, path, layout, corner, side, depth):
        super().__init__(path, layout)
        self.corner, self.side, self.depth = corner, side, depth

    def _encode(self, tile, new_attributes, scratch):
        header = self.layout.header()
        laz_vlr = _prepare_copc_header(header)
        record = self.layout.records(header, tile, self.layout.columns(tile, new_attributes))
        stats = _TileStats.of(record, _ExtraBytesRanges(header))
        xyz = np.column_stack([record.x, record.y, record.z])
        depth, keys, voxel, sequence = assign_nodes(xyz, self.corner, self.side, self.depth)
        nodes = np.column_stack([depth, keys, voxel.astype(np.int64)])
        fine = depth >= self.depth
        shift = (depth[fine] - self.depth).astype(np.int64)
        column = (keys[fine, 0] >> shift) * (1 << self.depth) + (keys[fine, 1] >> shift)
        data, chunks, chunk_keys = compress_nodes(
            record.array, nodes, sequence[fine[sequence]], laz_vlr
        )
        coarse = np.flatnonzero(~fine)
        with open(scratch, "wb") as stream:
            stream.write(data)
            stream.write(take_rows(record.array, coarse).tobytes())
        return _EncodedCopcTile(
            scratch, chunks, chunk_keys, nodes[coarse], tuple(np.unique(column).tolist()), stats
        )


def chunk_order(nodes: np.ndarray) -> np.ndarray:
    """The points ordered node after node (by node code) and by voxel in each node;
    ``nodes`` holds the depth, x, y, z and voxel of each point (see :func:`assign_nodes`)."""
    code = _node_code(nodes[:, 0], nodes[:, 1:4])
    return np.lexsort((nodes[:, 4].astype(np.uint64), code))


def compress_nodes(
    records: np.ndarray, nodes: np.ndarray, order: np.ndarray, laz_vlr
) -> tuple[bytes, np.ndarray, np.ndarray]:
    """The points ``order`` of the raw point ``records`` compressed node by node, one LAZ
    chunk per node, in that order (each node's points consecutive, as
    :func:`chunk_order` gives them); ``nodes`` holds the depth, x, y, z and voxel of each
    point. Returns the chunks' bytes, (points, bytes) of each chunk and its node's
    (depth, x, y, z)."""
    if not len(order):
        return b"", np.zeros((0, 2), np.int64), np.zeros((0, 4), np.int64)
    code = _node_code(nodes[order, 0], nodes[order, 1:4])
    starts = np.flatnonzero(np.r_[True, code[1:] != code[:-1]])
    stops = np.r_[starts[1:], len(order)]
    data = take_rows(records, order).view(np.uint8).reshape(len(order), -1)
    buffer = io.BytesIO()
    compressor = lazrs.LasZipCompressor(buffer, laz_vlr)
    for number, (start, stop) in enumerate(zip(starts, stops)):
        if number:
            compressor.finish_current_chunk()
        compressor.compress_many(data[start:stop].reshape(-1))
    compressor.done()
    buffer.seek(0)
    chunks = np.array(lazrs.read_chunk_table(buffer, laz_vlr), dtype=np.int64)
    head = _CHUNK_TABLE_OFFSET.size
    compressed = buffer.getbuffer()[head : head + int(chunks[:, 1].sum())].tobytes()
    return compressed, chunks, nodes[order[starts], :4]


def _copy(source, dest, size: int) -> None:
    """Copy ``size`` bytes (-1: the rest) of ``source`` to ``dest`` in blocks."""
    block = 1 << 24
    while size:
        data = source.read(block if size < 0 else min(block, size))
        if not data:
            break
        dest.write(data)
        size -= len(data) if size > 0 else 0


def _prepare_copc_header(header: laspy.LasHeader):
    """Add the COPC info VLR (first) and the LAZ VLR to ``header``; returns the LAZ VLR."""
    laz_vlr = lazrs.LazVlr.new_for_compression(
        header.point_format.id, header.point_format.num_extra_bytes, True
    )
    header.vlrs.insert(0, laspy.VLR("copc", 1, "COPC info", bytes(copc._COPC_INFO.size)))
    header.vlrs.append(laspy.vlrs.known.LasZipVlr(laz_vlr.record_data()))
    header.are_points_compressed = True
    return laz_vlr


def _write_hierarchy(dest, header, keys: np.ndarray, chunks: np.ndarray) -> None:
    """Append the COPC hierarchy EVLR of the nodes ``keys`` (depth, x, y, z), whose chunks
    ((points, bytes) each) lie in this order in ``dest``; sets the header's EVLR fields."""
    sizes = chunks[:, 1]
    entries = np.zeros(len(sizes), dtype=copc._ENTRY)
    for j, name in enumerate(("level", "x", "y", "z")):
        entries[name] = keys[:, j]
    entries["offset"] = header.offset_to_point_data + 8 + np.r_[0, sizes[:-1]].cumsum()
    entries["byte_size"] = sizes
    entries["point_count"] = chunks[:, 0]
    dest.seek(0, 2)
    header.start_of_first_evlr = dest.tell()
    header.number_of_evlrs = 1
    dest.write(copc._EVLR_HEADER.pack(0, b"copc", 1000, entries.nbytes, b"COPC hierarchy"))
    dest.write(entries.tobytes())


def column_index(stored_xyz: np.ndarray, corner, side: float, depth: int) -> np.ndarray:
    """The column of depth-``depth`` octree nodes (x index × 2^depth + y index) of a root
    cube (``corner``, ``side``) holding each point of ``stored_xyz`` (as stored, file units):
    the tiles of a tiled output."""
    keys = [_node_index(stored_xyz[:, axis], corner[axis], side, depth) for axis in (0, 1)]
    return keys[0] * (1 << depth) + keys[1]


def _node_index(values: np.ndarray, corner: float, side: float, depth: int) -> np.ndarray:
    """Index along one axis of the depth-``depth`` node holding each of ``values``, with the
    node bounds as readers compute them (lower = corner + index × side / 2^depth, upper =
    lower + side / 2^depth, edges included)."""
    step = side / (1 << depth)
    top = (1 << depth) - 1
    index = np.clip(np.floor((values - corner) / step), 0, top)
    index -= (index * step + corner > values) & (index > 0)
    index += ((index * step + corner) + step < values) & (index < top)
    return index.astype(np.int64)


def _node_code(depth: np.ndarray, keys: np.ndarray) -> np.ndarray:
    """One integer per node (depth, x, y, z), unique over all depths (uint64)."""
    depth = depth.astype(np.uint64)
    keys = keys.astype(np.uint64)
    packed = (keys[:, 0] << (2 * depth)) | (keys[:, 1] << depth) | keys[:, 2]
    return (depth << np.uint64(58)) | packed


def assign_nodes(
    xyz: np.ndarray, corner: np.ndarray, side: float, full_depth: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Depth (n,), key (n, 3) and voxel (n,) of the octree node of each point ``xyz`` (stored
    coordinates) in the cube at ``corner`` with ``side``: each node keeps the first point of
    each voxel of its ``copc.GRID``³ grid, the rest go down; from ``full_depth`` on, a node of
    at most ``copc.LEAF_POINTS`` points keeps them all. A point outside a child's bounds as
    readers compute them stays in the parent. ``voxel`` is the Morton code of the point's voxel
    in its node: the order of the points in the node's chunk (neighbours close, as LAZ likes).
    Also the points in :func:`chunk_order` (by depth, node code and voxel), found on the way."""
    from ..engine.jit import jit

    global _level_codes
    if _level_codes is None:  # compiled on first use: the plugin loads without numba
        _level_codes = jit(_level_codes_kernel)
    n = len(xyz)
    xyz = np.ascontiguousarray(xyz, dtype=np.float64)
    corner = np.ascontiguousarray(corner, dtype=np.float64)
    depth = np.full(n, -1, dtype=np.int8)
    keys = np.zeros((n, 3), dtype=np.int64)
    voxel = np.zeros(n, dtype=np.uint64)
    left = np.arange(n)
    sequence = []  # of each depth, the points that stay, in chunk order
    late = False  # a point left in its parent after the parent's points were ordered
    for level in range(copc.MAX_DEPTH + 1):
        index = np.empty((len(left), 3), dtype=np.int64)
        inside = np.empty(len(left), dtype=np.bool_)
        morton = np.empty(len(left), dtype=np.uint64)
        code = np.empty(len(left), dtype=np.uint64)
        _level_codes(xyz, left, corner, float(side), level, index, inside, morton, code)
        if not inside.all():
            depth[left[~inside]] = level - 1  # stays in its parent node
            late = True
            left, index, morton, code = left[inside], index[inside], morton[inside], code[inside]
        keys[left] = index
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
        sequence.append(left[order[stays[order]]])
        left = left[~stays]
        if not len(left):
            break
    if late:
        return depth, keys, voxel, chunk_order(np.column_stack([depth, keys, voxel]))
    return depth, keys, voxel, np.concatenate(sequence)


def _level_codes_kernel(xyz, left, corner, side, level, index, inside, morton, code):
    """For the points ``left`` of ``xyz`` at depth ``level``: the key of the node holding
    each (``index``, bounds as :func:`_node_index` computes them), whether the point lies
    in that node's bounds as readers compute them (``inside``; always at the root), the
    Morton code of its voxel in the node's ``copc.GRID``³ grid (``morton``) and the sort key
    (node code, then voxel) of the level (``code``)."""
    step = side / (1 << level)
    top = float((1 << level) - 1)
    voxel_side = step / GRID
    grid_top = float(GRID - 1)
    voxel_bits = np.uint64(3 * GRID_BITS)
    shifts = (np.uint64(2 * level), np.uint64(level), np.uint64(0))
    for k in range(len(left)):
        point = left[k]
        inside[k] = True
        packed = np.uint64(0)
        bits = np.uint64(0)
        for axis in range(3):
            value = xyz[point, axis]
            node = min(max(np.floor((value - corner[axis]) / step), 0.0), top)
            if node * step + corner[axis] > value and node > 0:
                node -= 1.0
            if (node * step + corner[axis]) + step < value and node < top:
                node += 1.0
            lower = node * step + corner[axis]
            if level > 0 and not (lower <= value and value <= lower + step):
                inside[k] = False
            index[k, axis] = np.int64(node)
            packed |= np.uint64(node) << shifts[axis]
            cell = np.uint64(min(max(np.floor((value - lower) / voxel_side), 0.0), grid_top))
            for bit in range(GRID_BITS):
                bit_value = (cell >> np.uint64(bit)) & np.uint64(1)
                bits |= bit_value << np.uint64(3 * bit + 2 - axis)
        morton[k] = bits
        code[k] = (packed << voxel_bits) | bits


_level_codes = None  # _level_codes_kernel compiled (see assign_nodes)
GRID, GRID_BITS = copc.GRID, copc._GRID_BITS

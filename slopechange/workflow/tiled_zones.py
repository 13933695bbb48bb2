"""Level of Detection and Cluster Zones over a Normal Distance output of any size, tile by
tile, with the numbers of the in-memory run (issue 10).

Cluster Zones (thesis 4.3) runs in three passes over the tiles of a plan (see
:mod:`..engine.tiled_clustering` for why each gives the whole-cloud result):

1. spacing: each tile reads its halo box once and keeps its significant points (their
   coordinates and fields, in read order) in a temporary file for the later passes; it
   finds, for the significant points of its core, the nearest other point of their sign
   in its halo box and sums the distances; the few whose answer is not certain there (an
   isolated point near the border) are looked up in the kept points of every tile near
   enough. The sums give each sign's mean nearest-neighbour distance, hence the link
   distance (or DBSCAN eps) F × mean(minDist);
2. clusters: each tile clusters the significant points of its core grown by the link
   distance (2·eps for DBSCAN), taken from the points pass 1 kept when that is within the
   spacing halo (the cloud is read again only when it is wider), writes its core's
   clustered points to a temporary file,
   and tells which of its clusters hold points other tiles own (identified by their
   position in the file); a union–find over those shared points and the canonical order of
   :func:`..engine.clustering._canonical_labels` give each cluster its zone;
3. zones: each zone's points are read back from the tiles' files, in file order, and
   described once by :func:`..engine.zones.describe_zones`, numbered as
   :func:`..engine.zones.cluster_zones` numbers them (negative zones first); each zone is
   handed to the caller's ``on_zone`` as soon as it is described (the adapter writes it
   into the zones layer then), so the outlines are never all in memory. The ids depend on
   every cluster's size, so no zone can be given before pass 2 has seen every tile.

The link distance equals the in-memory one to the rounding of a sum (≈ 1e-15 relative;
the tiles' partial sums are added exactly). With DBSCAN, a border point exactly as far
from core points of two zones may join the other zone than in memory (ties are broken by
an internal grid order). Memory: one tile's halo box, read with every dimension, plus the
significant points of one tile; the union–find holds the significant points of the halo
rings only; pass 3 holds one zone at a time. Zones' members are kept only when asked
(``keep_members``: their distances, 8 bytes per zone point, for the report); a tile's
zone ids are read back by :meth:`TiledZones.zone_ids_of_tile` and written into an output
cloud tile by tile by :meth:`TiledZones.write_zone_ids`. Disk: pass 1 keeps 104 bytes per
significant point of each halo box, pass 2 80 bytes per clustered point.

Level of Detection (thesis 4.2) keeps, tile by tile, the values of the core points inside
the stable polygons, in file order (a tile reads only the part of its core inside the
polygons' bounding box; tiles outside it are not read), and computes the statistics and
the LoD once from them (the same array as in memory, so the same numbers bit for bit:
:func:`.lod.compute_lod` takes them). The 95th percentile needs the values themselves, so
they are kept (12 bytes per stable point) rather than streaming moments; a run whose
stable points alone exceed the budget stops with a clear message. The flagged cloud is
then written tile by tile.

:func:`level_of_detection_tiled` and :func:`zones_in_tiles` are the steps the algorithms
call for a cloud larger than the memory limit, with the checks, logs and results of
:func:`.lod.level_of_detection` and :func:`.zones.find_zones`.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import os
import shutil
import tempfile
import uuid
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from ..engine.progress import Progress
from ..engine.stable_areas import points_in_polygons
from ..engine.tiled_clustering import (
    box_margin_m,
    core_points,
    local_clusters,
    merge_clusters,
    nearest_in_box,
    tile_labels,
)
from ..engine.tiles import Box, Tile, plan_tiles
from ..engine.zones import SIGNS, check_zone_settings, describe_zones
from ..errors import InputError, ParameterError
from ..execution import run_tasks
from ..i18n import tr
from ..io.regions import cloud_extent
from .guard import engine_refusals
from .lod import (
    LodResult,
    StableAreas,
    StablePoints,
    bias_removed,
    compute_lod,
    distance_values,
    lod_values,
    outside_the_cloud,
    stable_points,
)
from .log import Log
from .settings import LodSettings, ZoneSettings
from .tiled import (
    TiledSettings,
    TiledSummary,
    TileInput,
    _read,
    budget_refusal,
    run_to_output,
    subset,
    task_reader,
)
from .zones import check_lod, log_zones

#: the spacing pass reads this many mean point spacings around each tile
SPACING_HALO = 8.0
#: bytes per stable point kept for the Level of Detection (value, position, polygon)
STABLE_POINT_BYTES = 20
#: what a task holds per point of its box (every dimension read, the fields in float64):
#: measured about 370 bytes on a Normal Distance output that carries the Morphometry
#: attributes too (bench/bench_tiled_series.py); also what an in-memory run of Level of
#: Detection or Cluster Zones is taken to need per point
ZONES_BYTES_PER_POINT = 400.0
#: one significant point in a tile's temporary file
_RECORD = np.dtype(
    [
        ("position", "<i8"),
        ("xyz", "<f8", 3),
        ("value", "<f8"),
        ("components", "<f8", 3),
        ("roughness", "<f8"),
        ("density", "<f8"),
    ]
)
#: one significant point of a tile's halo box kept by pass 1 for the later passes: XY in
#: file units, then the fields of a record
_SIGNIFICANT = np.dtype([("xy", "<f8", 2), *_RECORD.descr])
#: the attributes Cluster Zones reads besides the distance field (those the cloud has)
_ZONE_FIELDS = ("distance_x", "distance_y", "distance_z", "roughness", "density")


@dataclass(frozen=True)
class DistanceInput:
    """A Normal Distance output: its file, the distance field, metres per file unit
    (x, y, z) and the bias (m) Level of Detection's CORRECT_BIAS subtracts from the
    distances (0: none)."""

    path: str
    field: str
    factors: tuple[float, float, float] = (1.0, 1.0, 1.0)
    bias: float = 0.0

    def corrected(self, values: np.ndarray) -> np.ndarray:
        """The distances ``values`` (m) with the bias removed (:func:`.lod.bias_removed`)."""
        return bias_removed(values, self.bias)

    @property
    def metres_per_unit(self) -> float:
        """The XY scale a distance in metres is turned into file units with (the smaller
        one, so that a halo is never too narrow)."""
        return float(min(self.factors[:2]))


@dataclass
class TiledZonesResult:
    """What :class:`TiledZones` found; the fields of :class:`..engine.zones.ClusterResult`
    but the whole-cloud ``point_zone_id`` (see :meth:`TiledZones.zone_ids_of_tile`); with
    ``keep_members``, ``zone_values`` holds the distances of every zone's points (zone
    after zone, in file order) and each zone's ``member_index`` indexes it (as the
    in-memory ``member_index`` indexes the whole cloud's distances) and ``zone_xyz``
    their coordinates (m; 24 bytes more per zone point). ``tiles`` and ``tile_side_m`` (m)
    describe the plan."""

    zones: list = field(default_factory=list)
    dropped_small: dict = field(default_factory=dict)
    degenerate: list = field(default_factory=list)
    link_distance: dict = field(default_factory=dict)
    n_significant: dict = field(default_factory=dict)
    tiles: int = 0
    tile_side_m: float = 0.0
    zone_values: np.ndarray = field(default_factory=lambda: np.empty(0))
    zone_xyz: np.ndarray = field(default_factory=lambda: np.empty((0, 3)))


def plan_zone_tiles(
    source: DistanceInput, settings: TiledSettings, bytes_per_point: float = ZONES_BYTES_PER_POINT
):
    """Tiles over the cloud's extent sized for the spacing halo (the clustering halo is
    known only after the spacing pass; it is usually a few spacings too)."""
    extent = cloud_extent(source.path)
    halo = spacing_halo(extent)
    with budget_refusal(settings, halo):
        return plan_tiles(extent, halo, settings.task_budget_bytes(), bytes_per_point)


def spacing_halo(extent) -> float:
    """:data:`SPACING_HALO` mean XY point spacings of the cloud (file units)."""
    width, height = (extent.maxs[i] - extent.mins[i] for i in range(2))
    return SPACING_HALO * math.sqrt(max(width * height, 1e-18) / max(extent.point_count, 1))


class TiledZones:
    """Cluster Zones of ``source`` beyond ``lod`` (m) with ``settings`` over ``tiles``; a
    context manager that keeps the tiles' temporary files (in a new folder of
    ``temp_folder``) until it is closed, so that :meth:`zone_ids_of_tile` can give each
    tile's zone ids. :meth:`run` does the work. On a Dask cluster, ``temp_folder`` must be
    a folder the workers share with this process. Settings the engine refuses raise its
    ValueError."""

    def __init__(
        self,
        source: DistanceInput,
        settings: ZoneSettings,
        lod: float,
        tiles: list[Tile],
        tiled: TiledSettings | None = None,
        temp_folder: str | None = None,
    ):
        check_zone_settings(lod, settings.factor, settings.method, settings.hull)
        self.source, self.zones, self.lod, self.tiles = source, settings, lod, tiles
        self.tiled = tiled or TiledSettings()
        parent = temp_folder or tempfile.gettempdir()
        self.folder = os.path.join(parent, f".sc-zones-{uuid.uuid4().hex[:8]}")
        os.mkdir(self.folder)
        self.zone_of_node: dict = {}
        self.tables: list = []
        self.result: TiledZonesResult | None = None

    def __enter__(self) -> TiledZones:
        return self

    def __exit__(self, *exc_info) -> None:
        self.close()

    def close(self) -> None:
        """Remove the temporary files."""
        shutil.rmtree(self.folder, ignore_errors=True)

    def run(self, keep_members: bool = False, progress: Progress | None = None, on_zone=None):
        """The zones, numbered as the in-memory run numbers them (also kept as
        ``self.result``). ``on_zone(zone)``, when given, gets each zone as soon as it is
        described, in the order of the result (ids 1, 2, …); the zones kept in the result
        then hold no outline (``ring`` None) unless ``keep_members`` (the report draws
        them)."""
        progress = progress or Progress()
        extent = cloud_extent(self.source.path)
        side = self.tiles[0].core.xmax - self.tiles[0].core.xmin if self.tiles else 0.0
        result = TiledZonesResult(
            tiles=len(self.tiles), tile_side_m=side * self.source.metres_per_unit
        )
        if keep_members:
            result.zone_values, result.zone_xyz = [], []
        links = {}
        for sign, (total, count) in self._spacing(extent, progress.sub(0.0, 0.35)).items():
            links[sign] = self.zones.factor * total / count if count > 1 else np.nan
            result.n_significant[sign] = int(count)
            result.link_distance[sign] = float(links[sign])
        reach = 2.0 if self.zones.method == "dbscan" else 1.0
        halo_m = max([reach * v for v in links.values() if v > 0] or [0.0])
        clusters = self._clusters(links, halo_m, spacing_halo(extent), progress.sub(0.35, 0.7))
        describe = progress.sub(0.7, 1.0)
        for part, sign in enumerate(SIGNS):
            tables = [c[sign][0] for c in clusters]
            pairs = self._shared_pairs(sign, tables, [c[sign][1] for c in clusters])
            zone, dropped = merge_clusters(
                tables, pairs, not links[sign] > 0, self.zones.min_zone_points
            )
            result.dropped_small[sign] = dropped
            self.tables.append((sign, tables))
            self.zone_of_node[sign] = self._describe(
                sign,
                tables,
                zone,
                result,
                (keep_members, on_zone),
                describe.sub(part / 2, (part + 1) / 2),
            )
        if keep_members:
            result.zone_values = np.concatenate(result.zone_values or [np.empty(0)])
            result.zone_xyz = np.concatenate(result.zone_xyz or [np.empty((0, 3))])
        self.result = result
        return result

    def zone_ids_of_tile(self, number: int) -> tuple[np.ndarray, np.ndarray]:
        """Positions in the file of the core points of tile ``number`` that lie in a zone,
        and their zone ids (after :meth:`run`)."""
        positions, ids = [], []
        for sign, tables in self.tables:
            records = self._records(number, sign)
            labels = np.repeat(np.arange(tables[number].counts.size), tables[number].counts)
            first = sum(t.counts.size for t in tables[:number])
            zone_id = self.zone_of_node[sign][first + labels]
            positions.append(records["position"][zone_id > 0])
            ids.append(zone_id[zone_id > 0])
        return np.concatenate(positions), np.concatenate(ids).astype(np.int32)

    def write_zone_ids(
        self, output_path: str, write_settings: dict, progress: Progress | None = None
    ) -> TiledSummary:
        """Write the cloud with every point's ``zone_id`` (0: none) into ``output_path``
        (.copc.laz or .vpc) tile by tile (after :meth:`run`); ``write_settings``:
        ``metadata`` and ``crs_wkt``."""
        for number in range(len(self.tiles)):
            positions, ids = self.zone_ids_of_tile(number)
            order = np.argsort(positions)
            np.save(self._ids_file(number, "positions"), positions[order])
            np.save(self._ids_file(number, "ids"), ids[order])
        step = ZoneIdStep(self.folder, tuple(tile.core for tile in self.tiles))
        inputs = [TileInput(self.source.path, self.source.factors, 0.0)]
        return run_to_output(
            step,
            inputs,
            output_path,
            {"zone_id": np.dtype(np.int32)},
            write_settings,
            self.tiled,
            ZONES_BYTES_PER_POINT,
            progress,
        )

    def _ids_file(self, number: int, what: str) -> str:
        return zone_ids_file(self.folder, number, what)

    # -- passes

    @property
    def execution(self):
        """Where the tasks run (:class:`..execution.ExecutionSettings`)."""
        return self.tiled.execution

    @contextlib.contextmanager
    def _reading(self, grow: float, progress: Progress):
        """A reader shared by the tasks (a path for cluster workers) and the tiles, their
        halo ``grow`` file units."""
        tiles = [dataclasses.replace(t, halo=t.core.grown(grow)) for t in self.tiles]
        with task_reader(
            self.source.path, tiles, True, self.folder, self.tiled, progress
        ) as reader:
            yield reader, tiles

    def _clusters(self, links: dict, halo_m: float, spacing: float, progress: Progress) -> list:
        """Pass 2: every tile's clusters, with a halo of ``halo_m`` metres; from the
        significant points pass 1 kept when its halo (``spacing`` file units) is as wide,
        otherwise read again."""
        grid = _CoreGrid(self.tiles)
        grow = halo_m / self.source.metres_per_unit
        reading = self._reading(grow, progress.sub(0, 0.3))
        if grow <= spacing:
            tiles = [dataclasses.replace(t, halo=t.core.grown(grow)) for t in self.tiles]
            reading = contextlib.nullcontext((None, tiles))
        with reading as (reader, tiles):
            work = [
                (reader, tile, self.source, self.lod, self.zones, links, grid, self._file(k))
                for k, tile in enumerate(tiles)
            ]
            return run_tasks(_cluster_task, work, self.execution, progress.sub(0.3, 1.0))

    def _spacing(self, extent, progress: Progress) -> dict:
        """Pass 1: per sign, the sum of the nearest-neighbour distances (m) of the
        significant points, and their number. The points whose nearest neighbour may lie
        beyond their tile's halo are looked up in the cores of every tile near enough."""
        whole = Box(extent.mins[0], extent.mins[1], extent.maxs[0], extent.maxs[1])
        with self._reading(spacing_halo(extent), progress.sub(0.0, 0.3)) as (reader, tiles):
            work = [
                (reader, tile, self.source, self.lod, whole, self._file(k))
                for k, tile in enumerate(tiles)
            ]
            parts = run_tasks(_spacing_task, work, self.execution, progress.sub(0.3, 0.8))
            unsure = {
                sign: [np.concatenate([p[sign][k] for p in parts]) for k in range(2, 6)]
                for sign in SIGNS
            }
            work = [
                (None, tile, self.source, self.lod, unsure, self._file(k))
                for k, tile in enumerate(tiles)
                if _any_near(tile.core, unsure, self.source)
            ]
            farther = run_tasks(_nearest_task, work, self.execution, progress.sub(0.8, 1.0))
        sums = {}
        for sign in SIGNS:
            found = [unsure[sign][3]] + [f[sign] for f in farther]
            nearest = np.minimum.reduce(found)
            total = math.fsum([*(p[sign][0] for p in parts), math.fsum(nearest)])
            sums[sign] = (total, sum(p[sign][1] for p in parts))
        return sums

    def _file(self, number: int) -> str:
        return os.path.join(self.folder, f"tile_{number}")

    def _records(self, number: int, sign: int, start: int = 0, count: int = -1):
        path = f"{self._file(number)}_{sign:+d}.bin"
        if not os.path.exists(path):
            return np.empty(0, _RECORD)
        return np.fromfile(path, _RECORD, count=count, offset=start * _RECORD.itemsize)

    def _shared_pairs(self, sign, tables, shared) -> np.ndarray:
        """Pairs of cluster numbers (tile after tile) holding one same point."""
        first = np.cumsum([0] + [t.counts.size for t in tables])
        pairs = []
        owners = np.concatenate([s[2] for s in shared] or [np.empty(0, np.int64)])
        for owner in np.unique(owners):
            records = self._records(int(owner), sign)
            labels = np.repeat(np.arange(tables[owner].counts.size), tables[owner].counts)
            order = np.argsort(records["position"])
            for number, (positions, labels_here, owned_by) in enumerate(shared):
                mine = owned_by == owner
                if not mine.any():
                    continue
                found = np.searchsorted(records["position"], positions[mine], sorter=order)
                where = order[np.minimum(found, max(order.size - 1, 0))]
                if not np.array_equal(records["position"][where], positions[mine]):
                    raise RuntimeError("A shared point is missing from the tile that owns it.")
                pairs.append(
                    np.column_stack(
                        [first[number] + labels_here[mine], first[owner] + labels[where]]
                    )
                )
        return np.concatenate(pairs or [np.empty((0, 2), np.int64)])

    def _describe(self, sign, tables, zone, result, keeping, progress) -> np.ndarray:
        """Describe the zones of ``sign`` one at a time, each given to ``on_zone`` at once
        (``keeping``: ``keep_members`` and ``on_zone`` of :meth:`run`); the zone id of
        every cluster (``result.zone_values`` is a list of each zone's distances here)."""
        keep_members, on_zone = keeping
        first = np.cumsum([0] + [t.counts.size for t in tables])
        starts = [np.cumsum(np.r_[0, t.counts]) for t in tables]
        tile_of = np.repeat(np.arange(len(tables)), np.diff(first))
        zone_id = np.zeros(zone.size, dtype=np.int64)
        order = np.argsort(zone, kind="stable")
        order = order[zone[order] >= 0]
        groups = np.split(order, np.flatnonzero(np.diff(zone[order])) + 1) if order.size else []
        for rank, nodes in enumerate(groups):
            progress.step(rank / max(len(groups), 1))
            parts = []
            for node in nodes:
                tile, label = int(tile_of[node]), int(node - first[tile_of[node]])
                start, stop = starts[tile][label], starts[tile][label + 1]
                if stop > start:
                    parts.append(self._records(tile, sign, int(start), int(stop - start)))
            points = np.concatenate(parts)
            points = points[np.argsort(points["position"], kind="stable")]
            zones, degenerate = describe_zones(
                points["xyz"],
                np.zeros(len(points), dtype=np.int32),
                sign,
                points["value"],
                *(_column(points, name) for name in ("components", "roughness", "density")),
                self.zones.hull,
                self.zones.concave_ratio,
                first_zone_id=len(result.zones) + 1,
            )
            members = np.empty(0, np.int64)
            if keep_members:
                first_member = sum(len(values) for values in result.zone_values)
                members = first_member + np.arange(len(points))
                result.zone_values.append(points["value"])
                result.zone_xyz.append(points["xyz"])
            for item in zones:
                item.member_index = members
                zone_id[nodes] = item.zone_id
                if on_zone is not None:
                    on_zone(item)
                    if not keep_members:
                        item.ring = None
            for info in degenerate:
                info.update(label=rank, member_index=members)
            result.zones.extend(zones)
            result.degenerate.extend(degenerate)
        return zone_id


def _column(points, name):
    """A field of the zone's records; None when the cloud does not have it."""
    values = points[name]
    return None if np.isnan(values).all() else values


class _CoreGrid:
    """Which tile's core holds a point (the plan's grid of half-open cores)."""

    def __init__(self, tiles: list[Tile]):
        columns = sorted({(t.column, t.core.xmin) for t in tiles})
        rows = sorted({(t.row, t.core.ymin) for t in tiles})
        self.x_starts = np.array([x for _, x in columns])
        self.y_starts = np.array([y for _, y in rows])
        self.number = np.full((len(rows), len(columns)), -1, dtype=np.int64)
        for k, tile in enumerate(tiles):
            self.number[tile.row, tile.column] = k

    def owner(self, xy: np.ndarray) -> np.ndarray:
        """Tile number of each point (x, y in the plan's extent)."""
        column = np.searchsorted(self.x_starts, xy[:, 0], side="right") - 1
        row = np.searchsorted(self.y_starts, xy[:, 1], side="right") - 1
        return self.number[np.maximum(row, 0), np.maximum(column, 0)]


def _distances(cloud, source: DistanceInput) -> dict:
    """The cloud's points in metres and the fields Cluster Zones uses, as the adapter
    passes them to the engine."""
    attributes = cloud.attributes
    _check_field(cloud, source)
    n = len(cloud.xyz)
    data = {
        "xyz": cloud.xyz * np.asarray(source.factors),
        "value": source.corrected(attributes[source.field]),
        "components": np.full((n, 3), np.nan),
        "roughness": np.full(n, np.nan),
        "density": np.full(n, np.nan),
    }
    if all(f"distance_{axis}" in attributes for axis in "xyz"):
        data["components"] = np.column_stack(
            [attributes[f"distance_{axis}"] for axis in "xyz"]
        ).astype(float)
    for name in ("roughness", "density"):
        if name in attributes:
            data[name] = attributes[name].astype(float)
    return data


def _check_field(cloud, source: DistanceInput) -> None:
    """Refuse a cloud without the distance field."""
    if source.field not in cloud.attributes:
        raise InputError(
            tr(
                "'{path}' has no field '{field}': choose the distance field of a Normal Distance "
                "output."
            ).format(path=source.path, field=source.field)
        )


def _signed(values: np.ndarray, lod: float, sign: int) -> np.ndarray:
    """Indices of the significant points of ``sign`` (|d| > LoD)."""
    with np.errstate(invalid="ignore"):
        return np.flatnonzero((np.abs(values) > lod) & (sign * values > 0))


def _significant(cloud, positions, source: DistanceInput, lod: float) -> np.ndarray:
    """The significant points (|d| > LoD) of ``cloud`` as :data:`_SIGNIFICANT` records, in
    the cloud's order."""
    _check_field(cloud, source)
    with np.errstate(invalid="ignore"):
        keep = np.abs(source.corrected(cloud.attributes[source.field])) > lod
    cloud = subset(cloud, keep)
    values = _distances(cloud, source)
    records = np.empty(len(cloud.xyz), _SIGNIFICANT)
    records["xy"] = cloud.xyz[:, :2]
    records["position"] = positions[keep]
    for name in ("xyz", "value", "components", "roughness", "density"):
        records[name] = values[name]
    return records


def _read_distances(reader, tile: Tile, source: DistanceInput) -> tuple:
    """The points of ``tile``'s halo with the attributes Cluster Zones uses, and their
    positions in the file."""
    return _read(reader, tile, True, (source.field, *_ZONE_FIELDS))


def _significant_file(path: str) -> str:
    return f"{path}_significant.npy"


def _significant_in(reader, tile, source: DistanceInput, lod: float, path: str) -> np.ndarray:
    """The significant points of ``tile``'s halo box: read from ``reader``, or, when it is
    None, those pass 1 kept in ``path``'s file (a box at least as wide), in the same
    order."""
    if reader is not None:
        return _significant(*_read_distances(reader, tile, source), source, lod)
    kept = np.load(_significant_file(path))
    return kept[tile.halo.contains(kept["xy"])]


def _spacing_task(reader, tile, source, lod, whole, path, progress=None) -> dict:
    """Pass 1 in a tile, per sign: the exactly rounded sum of the nearest-neighbour
    distances (m) of its core significant points that are certain, their number, and the
    others' positions, coordinates (m), XY (file units) and nearest distance found so far
    (m). The significant points of the halo box are kept in ``path``'s file for the later
    passes."""
    points = _significant(*_read_distances(reader, tile, source), source, lod)
    np.save(_significant_file(path), points)
    core = tile.in_core(points["xy"])
    sums = {}
    for sign in SIGNS:
        index = _signed(points["value"], lod, sign)
        query = np.flatnonzero(core[index])
        margin = box_margin_m(points["xy"][index[query]], tile.halo, source.metres_per_unit, whole)
        found, certain = nearest_in_box(points["xyz"][index], query, margin)
        unsure = index[query[~certain]]
        sums[sign] = (
            math.fsum(found[certain]),
            int(query.size),
            points["position"][unsure],
            points["xyz"][unsure],
            points["xy"][unsure],
            found[~certain],
        )
        if progress is not None:
            progress.step((sign + 2) / 3)
    return sums


def _any_near(core: Box, unsure: dict, source: DistanceInput) -> bool:
    """Whether the nearest neighbour of a point ``unsure`` may lie in the ``core`` box."""
    for _, _, xy, found in unsure.values():
        reach = found / source.metres_per_unit
        near = (
            (xy[:, 0] + reach >= core.xmin)
            & (xy[:, 0] - reach <= core.xmax)
            & (xy[:, 1] + reach >= core.ymin)
            & (xy[:, 1] - reach <= core.ymax)
        )
        if near.any():
            return True
    return False


def _nearest_task(reader, tile, source, lod, unsure, path, progress=None) -> dict:
    """Per sign, the distance (m) from each point ``unsure`` to the nearest other
    significant point of its sign in the tile's core (inf: none); the tile's points as
    :func:`_significant_in` gives them."""
    points = _significant_in(reader, tile, source, lod, path)
    core = tile.in_core(points["xy"])
    nearest = {}
    for sign, (wanted, xyz_m, _, _) in unsure.items():
        index = _signed(points["value"], lod, sign)
        index = index[core[index]]
        nearest[sign] = np.full(wanted.size, np.inf)
        if index.size and wanted.size:
            distances, found = cKDTree(points["xyz"][index]).query(xyz_m, k=2, workers=1)
            position = np.append(points["position"][index], -1)[found]  # -1: no such neighbour
            itself = position[:, 0] == wanted
            nearest[sign] = np.where(itself, distances[:, 1], distances[:, 0])
        if progress is not None:
            progress.step((sign + 2) / 3)
    return nearest


def _cluster_task(reader, tile, source, lod, settings, links, grid, path, progress=None) -> dict:
    """Pass 2: per sign, the tile's clusters (:class:`LocalClusters`) and the points of its
    halo other tiles own (positions, cluster labels, owner tiles); the core's clustered
    points go to ``path_<sign>.bin`` sorted by cluster label, then by file position. The
    tile's points as :func:`_significant_in` gives them."""
    points = _significant_in(reader, tile, source, lod, path)
    positions = points["position"]
    core = tile.in_core(points["xy"])
    out = {}
    for sign in SIGNS:
        index = _signed(points["value"], lod, sign)
        xyz = points["xyz"][index]
        labels = tile_labels(xyz, settings.method, links[sign], settings.min_neighbours)
        owned = core[index]
        table = local_clusters(labels, xyz, positions[index], owned)
        shared = np.flatnonzero(~owned & (labels >= 0))
        if settings.method == "dbscan" and links[sign] > 0:
            shared = shared[core_points(xyz, shared, links[sign], settings.min_neighbours)]
        owner = grid.owner(points["xy"][index[shared]])
        out[sign] = (table, (positions[index[shared]], labels[shared], owner))
        kept = np.flatnonzero(owned & (labels >= 0))
        kept = kept[np.lexsort((positions[index[kept]], labels[kept]))]
        records = np.empty(kept.size, _RECORD)
        for name in _RECORD.names:
            records[name] = points[name][index[kept]]
        records.tofile(f"{path}_{sign:+d}.bin")
        if progress is not None:
            progress.step((sign + 2) / 3)
    return out


def stable_values_in_tiles(
    source: DistanceInput,
    areas: StableAreas,
    tiles: list[Tile],
    settings: TiledSettings | None = None,
    temp_folder: str | None = None,
    progress: Progress | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The distances (float64) of the points inside the stable ``areas`` (rings in the
    cloud's file units) and the polygon each lies in, in file order (the values and
    :attr:`StablePoints.polygon_index` of the in-memory run restricted to its stable
    points), read tile by tile."""
    settings = settings or TiledSettings()
    progress = progress or Progress()
    cores = _cores_over(tiles, areas.parts)
    reading = task_reader(
        source.path, cores, True, temp_folder, settings, progress.sub(0, 0.3), True
    )
    with reading as reader:
        arguments = [(reader, tile, source, areas.parts) for tile in cores]
        parts = run_tasks(_stable_task, arguments, settings.execution, progress.sub(0.3, 1.0))
    count = sum(len(p[0]) for p in parts)
    if not settings.holds(count, STABLE_POINT_BYTES):
        raise ParameterError(
            tr(
                "The stable areas hold {count:,} points, more than the memory limit of {limit:g} "
                "GB can keep for the Level of Detection. Draw smaller stable areas, or raise the "
                "memory limit."
            ).format(count=count, limit=settings.memory_limit_gb)
        )
    positions = np.concatenate([p[0] for p in parts] or [np.empty(0, np.int64)])
    order = np.argsort(positions, kind="stable")
    values = np.concatenate([p[1] for p in parts] or [np.empty(0)])[order]
    part = np.concatenate([p[2] for p in parts] or [np.empty(0, np.int32)])[order]
    owners = np.asarray(areas.part_owner, dtype=np.int32)
    return values, owners[part]


def _cores_over(tiles: list[Tile], polygons: list) -> list[Tile]:
    """The tiles whose core meets the bounding box of the ``polygons`` (rings in file
    units), each read over that part of its core only (its "halo")."""
    rings = [np.asarray(ring, dtype=np.float64)[:, :2] for rings in polygons for ring in rings]
    if not rings:
        return []
    rings = np.concatenate(rings)
    xmin, ymin = rings.min(axis=0)
    xmax, ymax = rings.max(axis=0)
    bounds = Box(float(xmin), float(ymin), float(xmax), float(ymax))
    return [
        dataclasses.replace(
            t,
            halo=Box(
                max(t.core.xmin, bounds.xmin),
                max(t.core.ymin, bounds.ymin),
                min(t.core.xmax, bounds.xmax),
                min(t.core.ymax, bounds.ymax),
            ),
        )
        for t in tiles
        if t.core.overlaps(bounds)
    ]


def _stable_task(reader, tile, source, polygons, progress=None):
    """The positions, distances and polygon part of the tile's core points in a polygon."""
    cloud, positions = _read(reader, tile, True, (source.field,))
    _check_field(cloud, source)
    core = np.flatnonzero(tile.in_core(cloud.xyz))
    polygon = points_in_polygons(cloud.xyz[core, :2], polygons, progress)
    inside = polygon >= 0
    values = cloud.attributes[source.field][core[inside]].astype(np.float64)
    return positions[core[inside]], values, polygon[inside]


def level_of_detection_tiled(
    survey,
    areas: StableAreas | None,
    settings: LodSettings,
    tiled: TiledSettings,
    log: Log,
    temp_folder: str | None = None,
    progress: Progress | None = None,
) -> tuple[LodResult, np.ndarray, TiledSummary]:
    """Level of Detection (thesis 4.2) of the survey's file (``survey``: its headers, see
    :func:`..io.regions.empty_cloud`) read tile by tile: the result of
    :func:`.lod.level_of_detection`, the stable distances in file order, and the stable
    points and tiles read."""
    lod_values(survey, settings, log)  # the header's dimensions: refused as in memory
    values, stable, summary = stable_distances_tiled(
        survey, areas, settings, tiled, temp_folder, progress
    )
    return compute_lod(values, stable, settings, log), values, summary


def stable_distances_tiled(
    survey,
    areas: StableAreas | None,
    settings: LodSettings,
    tiled: TiledSettings,
    temp_folder: str | None = None,
    progress: Progress | None = None,
    bytes_per_point: float = ZONES_BYTES_PER_POINT,
) -> tuple[np.ndarray, StablePoints, TiledSummary]:
    """The distances ``settings.field`` of the survey's file inside the stable ``areas``
    in file order and their :class:`StablePoints` (what :func:`.lod.compute_lod` takes),
    read tile by tile (tiles planned for ``bytes_per_point``), and the stable points and
    tiles read."""
    if areas is None:  # the user's value (refused for the other methods, as in memory)
        stable = stable_points(survey, None, settings, None)
        return np.empty(0), stable, TiledSummary(0, {}, 0, {})
    source = DistanceInput(survey.cloud.source, settings.field, survey.factors)
    extent = cloud_extent(source.path)
    tiles = plan_tiles(extent, 0.0, tiled.task_budget_bytes(), bytes_per_point)
    values, polygon = stable_values_in_tiles(source, areas, tiles, tiled, temp_folder, progress)
    if values.size == 0:
        raise outside_the_cloud(areas, survey, extent.mins, extent.maxs)
    side_m = (tiles[0].core.xmax - tiles[0].core.xmin) * source.metres_per_unit
    stable = StablePoints(polygon, list(areas.names))
    return values, stable, TiledSummary(values.size, {}, len(tiles), {}, side_m)


def zone_ids_file(folder: str, number: int, what: str) -> str:
    """The file of tile ``number``'s zone-point ``what`` ("positions" or "ids")."""
    return os.path.join(folder, f"zone_{what}_{number}.npy")


@dataclass(frozen=True)
class ZoneIdStep:
    """The ``zone_id`` of a tile's points, from the files :meth:`TiledZones.write_zone_ids`
    saved in ``folder`` for the zones' tiles of ``cores``."""

    folder: str
    cores: tuple
    halo_m: float = 0.0
    uses_positions: bool = True

    def counts(self, attributes: dict) -> dict:
        """Points in a zone (summed over the tiles)."""
        return {"in_zones": int((attributes["zone_id"] > 0).sum())}

    def __call__(self, clouds, xyz_m, progress, positions):
        xyz = clouds[0].xyz
        zone_id = np.zeros(len(xyz), dtype=np.int32)
        box = Box(*xyz[:, :2].min(axis=0), *xyz[:, :2].max(axis=0)) if len(xyz) else None
        for number, core in enumerate(self.cores):
            if box is None or not core.overlaps(box):
                continue
            known = np.load(zone_ids_file(self.folder, number, "positions"))
            if not known.size:
                continue
            ids = np.load(zone_ids_file(self.folder, number, "ids"))
            found = np.minimum(np.searchsorted(known, positions), known.size - 1)
            hit = known[found] == positions
            zone_id[hit] = ids[found[hit]]
        return {"zone_id": zone_id}


@contextlib.contextmanager
def zones_in_tiles(
    survey,
    lod: float,
    field: str,
    settings: ZoneSettings,
    tiled: TiledSettings,
    log: Log,
    temp_folder: str | None = None,
    keep_members: bool = False,
    progress: Progress | None = None,
    bias: float = 0.0,
    bytes_per_point: float = ZONES_BYTES_PER_POINT,
    on_zone=None,
):
    """Cluster Zones (thesis 4.3) of the survey's file (``survey``: its headers) tile by
    tile, with the checks and logs of :func:`.zones.find_zones`: yields the
    :class:`TiledZones` after its run (``.result``; its temporary files are removed at the
    end of the block). ``bias`` (m) is subtracted from the distances first; the tiles are
    planned for ``bytes_per_point``; ``on_zone`` gets each zone as soon as it is
    described (see :meth:`TiledZones.run`)."""
    distance_values(survey, field)  # the header's dimensions: refused as in memory
    check_lod(lod)
    source = DistanceInput(survey.cloud.source, field, survey.factors, bias)
    tiles = plan_zone_tiles(source, tiled, bytes_per_point)
    with engine_refusals():
        run = TiledZones(source, settings, lod, tiles, tiled, temp_folder)
    with run:
        with engine_refusals():
            run.run(keep_members, progress, on_zone)
        log_zones(run.result, settings, lod, field, log)
        yield run

"""Level of Detection and Cluster Zones over a Normal Distance output of any size, tile by
tile, with the numbers of the in-memory run (issue 10).

Cluster Zones (thesis 4.3) runs in three passes over the tiles of a plan (see
:mod:`..engine.tiled_clustering` for why each gives the whole-cloud result):

1. spacing: each tile finds, for the significant points of its core, the nearest other
   point of their sign in its halo box and sums the distances; the few whose answer is not
   certain there (an isolated point near the border) are looked up in one more read of
   every tile near enough. The sums give each sign's mean nearest-neighbour distance,
   hence the link distance (or DBSCAN eps) F × mean(minDist);
2. clusters: each tile clusters the significant points of its core grown by the link
   distance (2·eps for DBSCAN), writes its core's clustered points to a temporary file,
   and tells which of its clusters hold points other tiles own (identified by their
   position in the file); a union–find over those shared points and the canonical order of
   :func:`..engine.clustering._canonical_labels` give each cluster its zone;
3. zones: each zone's points are read back from the tiles' files, in file order, and
   described once by :func:`..engine.zones.describe_zones`, numbered as
   :func:`..engine.zones.cluster_zones` numbers them (negative zones first).

The link distance equals the in-memory one to the rounding of a sum (≈ 1e-15 relative;
the tiles' partial sums are added exactly). With DBSCAN, a border point exactly as far
from core points of two zones may join the other zone than in memory (ties are broken by
an internal grid order). Memory: one tile's halo box, read with every dimension, plus the
significant points of one tile; the union–find holds the significant points of the halo
rings only; pass 3 holds one zone at a time. Zones' member positions are kept only when
asked (``keep_members``); a tile's zone ids are read back by
:meth:`TiledZones.zone_ids_of_tile`. A significant point whose nearest neighbour of its
sign lies beyond the spacing halo makes its tile read a wider box (for LAS/LAZ/text, one
more streaming pass of the file).

Level of Detection (thesis 4.2) keeps, tile by tile, the values of the core points inside
the stable polygons, in file order, and computes the statistics and the LoD once from them
(the same array as in memory, so the same numbers bit for bit). The 95th percentile needs
the values themselves, so they are kept (12 bytes per stable point) rather than streaming
moments; a run whose stable points alone exceed the budget stops with a clear message.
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
from ..engine.stable_areas import lod_from_stable_values, points_in_polygons, stable_statistics
from ..engine.tiled_clustering import (
    box_margin_m,
    core_points,
    local_clusters,
    merge_clusters,
    nearest_in_box,
    tile_labels,
)
from ..engine.tiles import Box, Tile, plan_tiles
from ..engine.zones import CLUSTER_METHODS, HULLS, SIGNS, describe_zones
from ..execution import run_tasks
from ..io.regions import cloud_extent, open_region_reader
from .tiled import TiledSettings

#: the spacing pass reads this many mean point spacings around each tile
SPACING_HALO = 8.0
#: bytes per stable point kept for the Level of Detection (value, position, polygon)
STABLE_POINT_BYTES = 20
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


@dataclass(frozen=True)
class DistanceInput:
    """A Normal Distance output: its file, the distance field and metres per file unit
    (x, y, z)."""

    path: str
    field: str
    factors: tuple[float, float, float] = (1.0, 1.0, 1.0)

    @property
    def metres_per_unit(self) -> float:
        """The XY scale a distance in metres is turned into file units with (the smaller
        one, so that a halo is never too narrow)."""
        return float(min(self.factors[:2]))


@dataclass(frozen=True)
class ZoneOptions:
    """The settings of :func:`..engine.zones.cluster_zones`: LoD (m), method, F, DBSCAN
    neighbours, smallest zone (points), hull and concave ratio."""

    lod: float
    method: str = "linkage"
    factor: float = 10.0
    min_neighbours: int = 5
    min_zone_points: int = 10
    hull: str = "convex"
    concave_ratio: float = 0.3

    def check(self) -> None:
        """The errors :func:`..engine.zones.cluster_zones` raises for the same settings."""
        if not np.isfinite(self.lod) or self.lod <= 0:
            raise ValueError(
                f"The Level of Detection must be a positive distance in metres (got {self.lod})."
            )
        if not np.isfinite(self.factor) or self.factor <= 0:
            raise ValueError(
                "The multiplication factor F of the mean point spacing must be positive "
                f"(got {self.factor})."
            )
        if self.method not in CLUSTER_METHODS:
            raise ValueError(
                f"Unknown clustering method {self.method!r}; use one of "
                f"{', '.join(CLUSTER_METHODS)}."
            )
        if self.hull not in HULLS:
            raise ValueError(f"Unknown hull {self.hull!r}; use one of {', '.join(HULLS)}.")


@dataclass
class TiledZonesResult:
    """What :class:`TiledZones` found; the fields of :class:`..engine.zones.ClusterResult`
    but the whole-cloud ``point_zone_id`` (see :meth:`TiledZones.zone_ids_of_tile`)."""

    zones: list = field(default_factory=list)
    dropped_small: dict = field(default_factory=dict)
    degenerate: list = field(default_factory=list)
    link_distance: dict = field(default_factory=dict)
    n_significant: dict = field(default_factory=dict)
    tile_count: int = 0


def plan_zone_tiles(source: DistanceInput, settings: TiledSettings, bytes_per_point: float):
    """Tiles over the cloud's extent sized for the spacing halo (the clustering halo is
    known only after the spacing pass; it is usually a few spacings too)."""
    extent = cloud_extent(source.path)
    return plan_tiles(extent, spacing_halo(extent), settings.task_budget_bytes(), bytes_per_point)


def spacing_halo(extent) -> float:
    """:data:`SPACING_HALO` mean XY point spacings of the cloud (file units)."""
    width, height = (extent.maxs[i] - extent.mins[i] for i in range(2))
    return SPACING_HALO * math.sqrt(max(width * height, 1e-18) / max(extent.point_count, 1))


class TiledZones:
    """Cluster Zones of ``source`` over ``tiles``; a context manager that keeps the tiles'
    temporary files (in a new folder of ``temp_folder``) until it is closed, so that
    :meth:`zone_ids_of_tile` can give each tile's zone ids. :meth:`run` does the work. On a
    Dask cluster, ``temp_folder`` must be a folder the workers share with this process."""

    def __init__(
        self,
        source: DistanceInput,
        options: ZoneOptions,
        tiles: list[Tile],
        settings: TiledSettings | None = None,
        temp_folder: str | None = None,
    ):
        options.check()
        self.source, self.options, self.tiles = source, options, tiles
        self.settings = settings or TiledSettings()
        parent = temp_folder or tempfile.gettempdir()
        self.folder = os.path.join(parent, f".sc-zones-{uuid.uuid4().hex[:8]}")
        os.mkdir(self.folder)
        self.zone_of_node: dict = {}
        self.tables: list = []

    def __enter__(self) -> TiledZones:
        return self

    def __exit__(self, *exc_info) -> None:
        self.close()

    def close(self) -> None:
        """Remove the temporary files."""
        shutil.rmtree(self.folder, ignore_errors=True)

    def run(self, keep_members: bool = False, progress: Progress | None = None):
        """The zones, numbered as the in-memory run numbers them."""
        progress = progress or Progress()
        extent = cloud_extent(self.source.path)
        result = TiledZonesResult(tile_count=len(self.tiles))
        links = {}
        for sign, (total, count) in self._spacing(extent, progress.sub(0.0, 0.35)).items():
            links[sign] = self.options.factor * total / count if count > 1 else np.nan
            result.n_significant[sign] = int(count)
            result.link_distance[sign] = float(links[sign])
        reach = 2.0 if self.options.method == "dbscan" else 1.0
        halo_m = max([reach * v for v in links.values() if v > 0] or [0.0])
        clusters = self._clusters(links, halo_m, progress.sub(0.35, 0.7))
        describe = progress.sub(0.7, 1.0)
        for part, sign in enumerate(SIGNS):
            tables = [c[sign][0] for c in clusters]
            pairs = self._shared_pairs(sign, tables, [c[sign][1] for c in clusters])
            zone, dropped = merge_clusters(
                tables, pairs, not links[sign] > 0, self.options.min_zone_points
            )
            result.dropped_small[sign] = dropped
            self.tables.append((sign, tables))
            self.zone_of_node[sign] = self._describe(
                sign, tables, zone, result, keep_members, describe.sub(part / 2, (part + 1) / 2)
            )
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

    # -- passes

    @property
    def execution(self):
        """Where the tasks run (:class:`..execution.ExecutionSettings`)."""
        return self.settings.execution

    @contextlib.contextmanager
    def _reading(self, grow: float, progress: Progress):
        """A reader shared by the tasks (a path for cluster workers) and the tiles, their
        halo ``grow`` file units."""
        tiles = [dataclasses.replace(t, halo=t.core.grown(grow)) for t in self.tiles]
        reader = self.source.path
        if len(tiles) > 1 and self.execution.in_process:
            reader = open_region_reader(self.source.path, tiles, True, self.folder, progress)
        try:
            yield reader, tiles
        finally:
            if not isinstance(reader, str):
                reader.close()

    def _clusters(self, links: dict, halo_m: float, progress: Progress) -> list:
        """Pass 2: every tile's clusters, read with a halo of ``halo_m`` metres."""
        grid = _CoreGrid(self.tiles)
        with self._reading(halo_m / self.source.metres_per_unit, progress.sub(0, 0.3)) as (
            reader,
            tiles,
        ):
            work = [
                (reader, tile, self.source, self.options, links, grid, self._file(k))
                for k, tile in enumerate(tiles)
            ]
            return run_tasks(_cluster_task, work, self.execution, progress.sub(0.3, 1.0))

    def _spacing(self, extent, progress: Progress) -> dict:
        """Pass 1: per sign, the sum of the nearest-neighbour distances (m) of the
        significant points, and their number. The points whose nearest neighbour may lie
        beyond their tile's halo are looked up in the cores of every tile near enough."""
        whole = Box(extent.mins[0], extent.mins[1], extent.maxs[0], extent.maxs[1])
        with self._reading(spacing_halo(extent), progress.sub(0.0, 0.3)) as (reader, tiles):
            work = [(reader, tile, self.source, self.options.lod, whole) for tile in tiles]
            parts = run_tasks(_spacing_task, work, self.execution, progress.sub(0.3, 0.8))
            unsure = {
                sign: [np.concatenate([p[sign][k] for p in parts]) for k in range(2, 6)]
                for sign in SIGNS
            }
            near = [tile for tile in tiles if _any_near(tile.core, unsure, self.source)]
            work = [(reader, tile, self.source, self.options.lod, unsure) for tile in near]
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

    def _describe(self, sign, tables, zone, result, keep_members, progress) -> np.ndarray:
        """Describe the zones of ``sign`` one at a time; the zone id of every cluster."""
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
                self.options.hull,
                self.options.concave_ratio,
                first_zone_id=len(result.zones) + 1,
            )
            members = points["position"] if keep_members else np.empty(0, np.int64)
            for item in zones:
                item.member_index = members
                zone_id[nodes] = item.zone_id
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


def _read(reader, region):
    """The points of ``region`` (a tile's halo or a box) and their positions."""
    if isinstance(reader, str):  # a cluster worker opens the file itself
        with open_region_reader(reader) as own:
            return own.read_with_index(region.halo if isinstance(region, Tile) else region)
    return reader.read_with_index(region)


def _distances(cloud, source: DistanceInput) -> dict:
    """The cloud's points in metres and the fields Cluster Zones uses, as the adapter
    passes them to the engine."""
    attributes = cloud.attributes
    if source.field not in attributes:
        raise ValueError(
            f"'{source.path}' has no field '{source.field}': choose the distance field of a "
            "Normal Distance output."
        )
    n = len(cloud.xyz)
    data = {
        "xyz": cloud.xyz * np.asarray(source.factors),
        "value": attributes[source.field].astype(np.float64),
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


def _signed(values: np.ndarray, lod: float, sign: int) -> np.ndarray:
    """Indices of the significant points of ``sign`` (|d| > LoD)."""
    with np.errstate(invalid="ignore"):
        return np.flatnonzero((np.abs(values) > lod) & (sign * values > 0))


def _spacing_task(reader, tile, source, lod, whole, progress=None) -> dict:
    """Pass 1 in a tile, per sign: the exactly rounded sum of the nearest-neighbour
    distances (m) of its core significant points that are certain, their number, and the
    others' positions, coordinates (m), XY (file units) and nearest distance found so far
    (m)."""
    cloud, positions = _read(reader, tile)
    values = _distances(cloud, source)
    core = tile.in_core(cloud.xyz)
    sums = {}
    for sign in SIGNS:
        index = _signed(values["value"], lod, sign)
        query = np.flatnonzero(core[index])
        margin = box_margin_m(cloud.xyz[index[query]], tile.halo, source.metres_per_unit, whole)
        found, certain = nearest_in_box(values["xyz"][index], query, margin)
        unsure = index[query[~certain]]
        sums[sign] = (
            math.fsum(found[certain]),
            int(query.size),
            positions[unsure],
            values["xyz"][unsure],
            cloud.xyz[unsure, :2],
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


def _nearest_task(reader, tile, source, lod, unsure, progress=None) -> dict:
    """Per sign, the distance (m) from each point ``unsure`` to the nearest other
    significant point of its sign in the tile's core (inf: none)."""
    cloud, positions = _read(reader, tile)
    values = _distances(cloud, source)
    core = tile.in_core(cloud.xyz)
    nearest = {}
    for sign, (wanted, xyz_m, _, _) in unsure.items():
        index = _signed(values["value"], lod, sign)
        index = index[core[index]]
        nearest[sign] = np.full(wanted.size, np.inf)
        if index.size and wanted.size:
            distances, found = cKDTree(values["xyz"][index]).query(xyz_m, k=2, workers=1)
            position = np.append(positions[index], -1)[found]  # -1: no such neighbour
            itself = position[:, 0] == wanted
            nearest[sign] = np.where(itself, distances[:, 1], distances[:, 0])
        if progress is not None:
            progress.step((sign + 2) / 3)
    return nearest


def _cluster_task(reader, tile, source, options, links, grid, path, progress=None) -> dict:
    """Pass 2: per sign, the tile's clusters (:class:`LocalClusters`) and the points of its
    halo other tiles own (positions, cluster labels, owner tiles); the core's clustered
    points go to ``path_<sign>.bin`` sorted by cluster label, then by file position."""
    cloud, positions = _read(reader, tile)
    values = _distances(cloud, source)
    core = tile.in_core(cloud.xyz)
    out = {}
    for sign in SIGNS:
        index = _signed(values["value"], options.lod, sign)
        xyz = values["xyz"][index]
        labels = tile_labels(xyz, options.method, links[sign], options.min_neighbours)
        owned = core[index]
        table = local_clusters(labels, xyz, positions[index], owned)
        shared = np.flatnonzero(~owned & (labels >= 0))
        if options.method == "dbscan" and links[sign] > 0:
            shared = shared[core_points(xyz, shared, links[sign], options.min_neighbours)]
        owner = grid.owner(cloud.xyz[index[shared]])
        out[sign] = (table, (positions[index[shared]], labels[shared], owner))
        kept = np.flatnonzero(owned & (labels >= 0))
        kept = kept[np.lexsort((positions[index[kept]], labels[kept]))]
        records = np.empty(kept.size, _RECORD)
        records["position"] = positions[index[kept]]
        for name in ("xyz", "value", "components", "roughness", "density"):
            records[name] = values[name][index[kept]]
        records.tofile(f"{path}_{sign:+d}.bin")
        if progress is not None:
            progress.step((sign + 2) / 3)
    return out


def tiled_level_of_detection(
    source: DistanceInput,
    polygons: list,
    method: str,
    tiles: list[Tile],
    settings: TiledSettings | None = None,
    user_value: float | None = None,
    correct_bias: bool = False,
    owners: list[int] | None = None,
    temp_folder: str | None = None,
    progress: Progress | None = None,
):
    """Level of Detection (thesis 4.2) and statistics per polygon (as
    :func:`..engine.stable_areas.lod_from_stable_values` and ``stable_statistics``) of the
    distances of the points inside ``polygons`` (each ``[exterior, holes...]`` in the
    cloud's file units; ``owners``: the polygon number of each, default its own), read
    tile by tile; also the number of stable points."""
    settings = settings or TiledSettings()
    progress = progress or Progress()
    cores = [dataclasses.replace(t, halo=t.core) for t in tiles]
    reader = source.path
    if len(cores) > 1 and settings.execution.in_process:
        reader = open_region_reader(source.path, cores, True, temp_folder, progress.sub(0, 0.3))
    try:
        arguments = [(reader, tile, source, polygons) for tile in cores]
        parts = run_tasks(_stable_task, arguments, settings.execution, progress.sub(0.3, 1.0))
    finally:
        if not isinstance(reader, str):
            reader.close()
    count = sum(len(p[0]) for p in parts)
    if count * STABLE_POINT_BYTES > settings.memory_limit_gb * 1e9:
        raise ValueError(
            f"The stable areas hold {count:,} points, more than the memory limit of "
            f"{settings.memory_limit_gb:g} GB can keep for the Level of Detection. Draw "
            "smaller stable areas, or raise the memory limit."
        )
    positions = np.concatenate([p[0] for p in parts] or [np.empty(0, np.int64)])
    order = np.argsort(positions, kind="stable")
    values = np.concatenate([p[1] for p in parts] or [np.empty(0)])[order]
    polygon = np.concatenate([p[2] for p in parts] or [np.empty(0, np.int32)])[order]
    owners = np.arange(len(polygons)) if owners is None else np.asarray(owners)
    polygon = owners[polygon].astype(np.int32)
    lod = lod_from_stable_values(values, method, user_value, correct_bias)
    count_polygons = int(owners.max(initial=-1)) + 1
    return lod, stable_statistics(values, polygon, count_polygons), count


def _stable_task(reader, tile, source, polygons, progress=None):
    """The positions, distances and polygon of the tile's core points in a polygon."""
    cloud, positions = _read(reader, tile)
    if source.field not in cloud.attributes:
        raise ValueError(
            f"'{source.path}' has no field '{source.field}': choose the distance field of a "
            "Normal Distance output."
        )
    core = np.flatnonzero(tile.in_core(cloud.xyz))
    polygon = points_in_polygons(cloud.xyz[core, :2], polygons, progress)
    inside = polygon >= 0
    values = cloud.attributes[source.field][core[inside]].astype(np.float64)
    return positions[core[inside]], values, polygon[inside]

"""Clean Cloud (thesis 2, 5.1.2) of a survey of any size, tile by tile, with the result of
the in-memory run (issue 10): the same points kept, the same points removed with the same
reason.

The tiles are the columns of the outputs' octree grid (:class:`.tiled.ColumnGrid`). The
filters of one point at a time (classes, returns, exclusion areas) need no halo; the two
others need two passes:

1. outliers (when statistical outlier removal is on): each tile reads its column grown by
   :data:`OUTLIER_HALO_SPACINGS` mean point spacings, applies the filters of one point at
   a time and finds the k nearest remaining neighbours of every point of its box (the
   engine's kernel). A core point's mean distance is certain when its k-th neighbour is
   no farther than its XY distance to the box's border (nothing outside can be nearer);
   the few others (a sparse area, a border of the survey) are looked up again in the core
   of every tile within their k-th distance found so far (an upper bound), and their k
   nearest merged. So the halo adapts to the data and the means are the in-memory means,
   bit for bit. Each tile saves its core points' (position, mean) in a scratch file and
   returns the moments of its means, combined into the limit mean + n·σ
   (:func:`..engine.cleaning.combined_limit`: the in-memory limit to ≈1e-15 relative);
2. write: each tile reads its column grown by the radius of isolated points, gives every
   point of its box its reason (the filters of one point at a time, its mean from the
   scratch files against the limit, then isolated points among those kept: every point
   within the radius of a core point lies in the box), and its core points go to the kept
   cloud or, with their reason, to the removed cloud, as the tiles finish.

Memory: one task's box with every dimension plus k distances per point, and the points
not certain at the first read (56 + 8·k bytes each, usually a small share); the scratch
files hold 16 bytes per point kept by the filters of one point at a time.
"""

from __future__ import annotations

import contextlib
import math
import os
from dataclasses import dataclass

import numpy as np

from ..engine.cleaning import (
    CleaningResult,
    Reason,
    check_outlier_count,
    check_settings,
    combined_limit,
    isolated_points,
    mean_distances,
    moments,
    point_reasons,
)
from ..engine.neighbours import nearest_neighbours, neighbour_grid, typical_spacing
from ..engine.progress import Progress
from ..engine.stable_areas import points_in_polygons
from ..engine.tiled_clustering import box_margin_m
from ..engine.tiles import Box
from ..execution import run_tasks
from ..io.atomic import temporary_folder
from ..io.regions import cloud_extent, empty_cloud
from ..io.tiled_output import open_tiled_writer
from .cleaning import check_dimensions, engine_settings, log_counts
from .guard import engine_refusals
from .lod import StableAreas, outside_the_cloud
from .log import Log
from .settings import CleaningSettings
from .tiled import (
    ColumnGrid,
    TiledSettings,
    TiledSummary,
    TileInput,
    _read,
    budget_refusal,
    grid_depth,
    input_tiles,
    run_tiled,
    subset,
    task_reader,
)
from .tiled_zones import spacing_halo

#: what a task holds per point of its box (every dimension, coordinates in metres, the
#: neighbour grid), plus 16 bytes per neighbour searched (distances and indices)
CLEANING_BYTES_PER_POINT = 400.0
#: the outlier pass reads this many mean XY point spacings around each tile, plus the
#: radius of a disc holding k points (most points are then certain at the first read)
OUTLIER_HALO_SPACINGS = 4.0


def cleaning_bytes_per_point(settings: CleaningSettings) -> float:
    """Bytes a task (or an in-memory run) holds per point with ``settings``."""
    k = max(settings.sor_neighbours or 0, settings.min_neighbours or 0)
    return CLEANING_BYTES_PER_POINT + 16.0 * k


@dataclass(frozen=True)
class PointFilters:
    """The filters of one point at a time: the engine's ``settings`` and the exclusion
    polygons' ``parts`` (rings in file units; empty: none)."""

    settings: object
    parts: tuple = ()

    #: the attributes the filters read (those the cloud has)
    dimensions = ("classification", "return_number", "number_of_returns")

    def reasons(self, cloud) -> tuple[np.ndarray, np.ndarray]:
        """Each point's reason after these filters (0: kept so far) and whether it lies in
        an exclusion polygon."""
        attributes = cloud.attributes
        classification = attributes.get("classification")
        returns = None
        if self.settings.returns != "all":
            returns = (attributes["return_number"], attributes["number_of_returns"])
        inside = np.zeros(cloud.n, dtype=bool)
        if self.parts:
            inside = points_in_polygons(cloud.xyz[:, :2], list(self.parts)) >= 0
        exclude = inside if self.parts else None
        return point_reasons(cloud.n, self.settings, classification, returns, exclude), inside


@dataclass
class TiledCleaned:
    """What :func:`clean_tiled` found: the engine's result (``counts`` and
    ``outlier_limit``; ``keep`` and ``reason`` are empty, the points are in the outputs)
    and the tiles of the run."""

    result: CleaningResult
    summary: TiledSummary


def clean_tiled(
    survey,
    settings: CleaningSettings,
    exclude_areas: StableAreas | None,
    kept_path: str,
    removed_path: str | None,
    tiled: TiledSettings,
    metadata: dict,
    log: Log,
    progress: Progress | None = None,
) -> TiledCleaned:
    """Clean the survey's file (``survey``: its headers, see
    :func:`..io.regions.empty_cloud`) tile by tile into the kept cloud ``kept_path`` and,
    when given, the removed cloud ``removed_path`` with its ``reason`` (in any output
    format), with the checks and log of :func:`.cleaning.clean_survey`."""
    progress = progress or Progress()
    engine = engine_settings(settings)
    with engine_refusals():
        check_settings(engine)
    check_dimensions(survey.cloud, settings)
    source, factors = survey.cloud.source, tuple(survey.factors)
    extent = cloud_extent(source)
    metres_per_unit = float(factors[0])
    outlier_halo = 0.0
    if engine.outlier_neighbours is not None:
        spacing = spacing_halo(extent) / 8.0  # the mean XY spacing (file units)
        reach = math.sqrt(engine.outlier_neighbours / math.pi) + OUTLIER_HALO_SPACINGS
        outlier_halo = spacing * reach
    isolated_halo = 0.0
    if engine.isolated_neighbours is not None:
        isolated_halo = engine.isolated_radius / metres_per_unit
    halo = max(outlier_halo, isolated_halo)
    bytes_per_point = cleaning_bytes_per_point(settings)
    with budget_refusal(tiled, halo):
        depth = grid_depth(extent, halo, tiled.task_budget_bytes(), bytes_per_point)
    filters = PointFilters(engine, tuple(exclude_areas.parts) if exclude_areas else ())
    bounds = (np.asarray(extent.mins), np.asarray(extent.maxs))
    template = empty_cloud(source)
    write = {"metadata": metadata, "crs_wkt": survey.crs_wkt, "tile_depth": depth}
    with contextlib.ExitStack() as stack:
        kept_writer = stack.enter_context(
            open_tiled_writer(kept_path, template, {}, bounds, **write)
        )
        removed_writer = None
        if removed_path:
            dtypes = {"reason": np.dtype(np.uint8)}
            removed_writer = stack.enter_context(
                open_tiled_writer(removed_path, template, dtypes, bounds, **write)
            )
        grid = ColumnGrid.of(kept_writer)
        folder = stack.enter_context(temporary_folder(kept_path))
        # both passes read the same boxes: a LAS/LAZ/text survey is cut into tiles once
        item = TileInput(source, factors, halo * metres_per_unit)
        tiles = input_tiles(grid.tiles(0.0), item)
        reader = stack.enter_context(
            task_reader(source, tiles, True, folder, tiled, progress.sub(0.0, 0.1))
        )
        limit = float("nan")
        if engine.outlier_neighbours is not None:
            run = _OutlierPass(reader, factors, filters, grid, tiled, folder)
            with engine_refusals():
                limit = run.limit(tiles, extent, progress.sub(0.1, 0.5))
        step = CleanStep(filters, limit, folder, tuple(t.core for t in tiles))
        encoder = SplitEncoder(
            kept_writer.encoder(), removed_writer.encoder() if removed_writer else None
        )
        writing = progress.sub(0.5, 0.97)
        results = run_tiled(step, [item], tiles, folder, encoder, tiled, writing, grid, [reader])
        counts = {why: 0 for why in Reason}
        inside = 0
        for result in results:
            for why in Reason:
                counts[why] += result.counts.get(why.name, 0)
            inside += result.counts.get("inside", 0)
        if exclude_areas is not None and inside == 0:
            raise outside_the_cloud(exclude_areas, survey, extent.mins, extent.maxs)
        log_counts(counts, source, log)
        for number, result in enumerate(results):
            kept, removed = result.encoded or (None, None)
            kept_writer.add_encoded(kept)
            if removed_writer is not None:
                removed_writer.add_encoded(removed)
            progress.sub(0.97, 1.0).step((number + 1) / len(results))
    tiles = sum(1 for result in results if result.points)
    side_m = grid.side / (1 << grid.depth) * metres_per_unit
    empty = np.empty(0, dtype=bool)
    result = CleaningResult(empty, np.empty(0, np.uint8), counts, limit)
    return TiledCleaned(result, TiledSummary(sum(counts.values()), {}, tiles, {}, side_m))


@dataclass(frozen=True)
class SplitEncoder:
    """Encodes a tile's core points into a tile of the kept cloud (``kept``, a tiled
    writer's encoder) and one of the removed cloud with their reason (``removed``; None:
    not written)."""

    kept: object
    removed: object | None

    def encode(self, points, attributes: dict, path: str):
        """The encoded (kept, removed) tiles of ``points`` by their ``reason``."""
        reason = attributes["reason"]
        kept = reason == Reason.KEPT
        encoded = self.kept.encode(subset(points, kept), {}, f"{path}_kept")
        if self.removed is None:
            return encoded, None
        removed = {"reason": reason[~kept]}
        return encoded, self.removed.encode(subset(points, ~kept), removed, f"{path}_removed")


@dataclass(frozen=True)
class CleanStep:
    """Every point's reason in a tile's box: the ``filters`` of one point at a time,
    statistical outliers (mean distance beyond ``limit``; NaN: off) from the means the
    outlier pass saved in ``folder`` for the tiles of ``cores``, then isolated points."""

    filters: PointFilters
    limit: float
    folder: str
    cores: tuple
    uses_positions: bool = True

    def counts(self, attributes: dict) -> dict:
        """Points per reason (by name) and points in an exclusion polygon (``inside``)."""
        tally = np.bincount(attributes["reason"], minlength=len(Reason))
        return {
            **{why.name: int(tally[why]) for why in Reason},
            "inside": int(attributes["inside"].sum()),
        }

    def __call__(self, clouds, xyz_m, progress, positions):
        cloud, settings = clouds[0], self.filters.settings
        reason, inside = self.filters.reasons(cloud)
        if not math.isnan(self.limit):
            alive = np.flatnonzero(reason == Reason.KEPT)
            means = saved_means(self.folder, self.cores, cloud.xyz[alive], positions[alive])
            reason[alive[means > self.limit]] = Reason.STATISTICAL_OUTLIER
        if settings.isolated_neighbours is not None:
            alive = np.flatnonzero(reason == Reason.KEPT)
            if alive.size:
                isolated = isolated_points(
                    xyz_m[0][alive],
                    int(settings.isolated_neighbours),
                    float(settings.isolated_radius),
                    progress,
                )
                reason[alive[isolated]] = Reason.ISOLATED
        return {"reason": reason, "inside": inside}


def _means_file(folder: str, number: int | str) -> str:
    return os.path.join(folder, f"means_{number}.npy")


def saved_means(folder: str, cores: tuple, xyz: np.ndarray, positions: np.ndarray) -> np.ndarray:
    """The mean distances the outlier pass saved for the points at ``positions`` in the
    file (``xyz`` in file units tell which tiles' files to look in)."""
    means = np.full(len(positions), np.nan)
    if not len(positions):
        return means
    box = Box(*xyz[:, :2].min(axis=0), *xyz[:, :2].max(axis=0))
    # the tiles holding most of the box first; each later file is searched only for the
    # points not found yet (a point's mean is in one file)
    near = [(n, core) for n, core in enumerate(cores) if core.overlaps(box)]
    near.sort(key=lambda item: -_overlap_area(item[1], box))
    missing = np.arange(len(positions))
    for path in [*(_means_file(folder, n) for n, _ in near), _means_file(folder, "farther")]:
        if not missing.size:
            break
        if not os.path.exists(path):
            continue
        saved = np.load(path)
        known, values = saved["position"], saved["mean"]
        if not known.size:
            continue
        wanted = positions[missing]
        found = np.minimum(np.searchsorted(known, wanted), known.size - 1)
        hit = known[found] == wanted
        means[missing[hit]] = values[found[hit]]
        missing = missing[~hit]
    if np.isnan(means).any():
        raise RuntimeError("A point's mean neighbour distance is missing from the outlier pass.")
    return means


def _overlap_area(core: Box, box: Box) -> float:
    """The area (file units²) the two boxes share."""
    width = min(core.xmax, box.xmax) - max(core.xmin, box.xmin)
    height = min(core.ymax, box.ymax) - max(core.ymin, box.ymin)
    return max(width, 0.0) * max(height, 0.0)


_SAVED = np.dtype([("position", "<i8"), ("mean", "<f8")])


def _save_means(path: str, positions: np.ndarray, means: np.ndarray) -> None:
    """Save (position, mean) records sorted by position."""
    order = np.argsort(positions, kind="stable")
    records = np.empty(len(order), _SAVED)
    records["position"], records["mean"] = positions[order], means[order]
    np.save(path, records)


class _OutlierPass:
    """Pass 1: every remaining point's mean distance to its k nearest remaining
    neighbours, saved per tile, and the limit of statistical outlier removal."""

    def __init__(self, reader, factors, filters, grid, tiled, folder):
        self.reader, self.factors, self.filters = reader, factors, filters
        self.grid, self.tiled, self.folder = grid, tiled, folder

    def limit(self, tiles, extent, progress: Progress) -> float:
        """The limit mean + n·σ (m) over all remaining points (their means saved)."""
        settings = self.filters.settings
        k = int(settings.outlier_neighbours)
        whole = Box(extent.mins[0], extent.mins[1], extent.maxs[0], extent.maxs[1])
        common = (self.reader, self.factors, self.filters, self.grid, k)
        work = [(tile, *common, whole, _means_file(self.folder, n)) for n, tile in enumerate(tiles)]
        parts = run_tasks(_outlier_task, work, self.tiled.execution, progress.sub(0.0, 0.8))
        unsure = [np.concatenate([p[1][field] for p in parts]) for field in range(4)]
        positions, xyz_m, xy, reach = unsure
        near = [tile for tile in tiles if _near(tile.core, xy, reach / self.factors[0]).any()]
        work = [(tile, *common, positions, xyz_m, xy, reach) for tile in near]
        farther = run_tasks(_farther_task, work, self.tiled.execution, progress.sub(0.8, 1.0))
        best = np.full((len(positions), k), np.inf)
        for rows, distances in farther:
            merged = np.sort(np.concatenate([best[rows], distances], axis=1), axis=1)
            best[rows] = merged[:, :k]
        means = best.mean(axis=1)
        _save_means(_means_file(self.folder, "farther"), positions, means)
        stats = [p[0] for p in parts] + [moments(means)]
        check_outlier_count(sum(part[0] for part in stats), k)
        return combined_limit(stats, float(settings.outlier_std_ratio))


def _near(core: Box, xy: np.ndarray, reach: np.ndarray) -> np.ndarray:
    """Whether the core box lies within ``reach`` (file units, XY) of each point ``xy``."""
    dx = np.maximum(np.maximum(core.xmin - xy[:, 0], xy[:, 0] - core.xmax), 0.0)
    dy = np.maximum(np.maximum(core.ymin - xy[:, 1], xy[:, 1] - core.ymax), 0.0)
    return np.hypot(dx, dy) <= reach


def _remaining_core(reader, tile, factors, filters, grid):
    """The tile's box read: its cloud, the positions in the file, the indices of the
    points the filters of one point at a time keep, which of those the tile owns, and
    their coordinates in metres."""
    cloud, positions = _read(reader, tile, True, filters.dimensions)
    alive = np.flatnonzero(filters.reasons(cloud)[0] == Reason.KEPT)
    owned = grid.holds(tile, cloud.xyz[alive])
    return cloud, positions, alive, owned, cloud.xyz[alive] * np.asarray(factors)


def _outlier_task(tile, reader, factors, filters, grid, k, whole, path, progress=None):
    """Pass 1 in a tile: the moments of its core points' certain means (saved in
    ``path``) and its core points not certain there (positions, coordinates in m, XY in
    file units, k-th distance found in the box, m)."""
    cloud, positions, alive, owned, xyz_m = _remaining_core(reader, tile, factors, filters, grid)
    means, kth = mean_distances(xyz_m, k, progress)
    mine = np.flatnonzero(owned)
    margin = box_margin_m(cloud.xyz[alive[mine], :2], tile.halo, factors[0], whole)
    certain = kth[mine] <= margin
    sure, other = mine[certain], mine[~certain]
    _save_means(path, positions[alive[sure]], means[sure])
    unsure = (positions[alive[other]], xyz_m[other], cloud.xyz[alive[other], :2], kth[other])
    return moments(means[sure]), unsure


def _farther_task(
    tile, reader, factors, filters, grid, k, positions, xyz_m, xy, reach, progress=None
):
    """The distances (m, ascending, inf: none) from the points ``positions`` within
    ``reach`` (m) of the tile's core to their ``k`` nearest remaining points of that core,
    the points themselves left out; and which of the points these are (rows)."""
    _, own, alive, owned, box_m = _remaining_core(reader, tile, factors, filters, grid)
    rows = np.flatnonzero(_near(tile.core, xy, reach / factors[0]))
    distances = np.full((rows.size, k), np.inf)
    core = np.flatnonzero(owned)
    if not (rows.size and core.size):
        return rows, distances
    # no farther than the k-th distance found (an upper bound), nor than the whole core
    low, high = box_m[core].min(axis=0), box_m[core].max(axis=0)
    span = np.maximum(np.abs(xyz_m[rows] - low), np.abs(xyz_m[rows] - high))
    farthest = min(float(reach[rows].max()), float(np.linalg.norm(span, axis=1).max()))
    limit = farthest * (1 + 1e-9) + 1e-9
    spacing = typical_spacing(box_m[core])
    core = core[_within_reach(box_m[core, :2], xyz_m[rows, :2], limit)]
    if not core.size:
        return rows, distances
    search = neighbour_grid(box_m[core], k + 1, spacing=spacing)
    found, index = nearest_neighbours(search, xyz_m[rows], k + 1, limit, progress)
    position = np.append(own[alive[core]][search.order], -1)[index]
    found[position == positions[rows, None]] = np.inf  # the point itself
    return rows, np.sort(found, axis=1)[:, :k]


def _within_reach(points: np.ndarray, queries: np.ndarray, reach: float) -> np.ndarray:
    """Which ``points`` (XY, m) may lie within ``reach`` (m) of one of the ``queries`` (XY,
    m): those in the 3 × 3 cells of side ``reach`` around a query's cell (every point
    within reach is among them), so a search keeps its answer on far fewer points."""
    low = queries.min(axis=0)
    cells = np.floor((queries - low) / reach).astype(np.int64)
    span = int(cells[:, 1].max()) + 3  # cell rows of the queries and the ones around them
    offsets = np.array([(dx, dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)])
    around = (cells[:, None, :] + offsets + 1).reshape(-1, 2)
    keys = np.unique(around[:, 0] * span + around[:, 1])
    cell = np.floor((points - low) / reach) + 1
    inside = (cell[:, 1] >= 0) & (cell[:, 1] < span) & (cell[:, 0] >= 0)
    cell = np.where(inside[:, None], cell, -1.0).astype(np.int64)  # outside: no key matches
    return inside & np.isin(cell[:, 0] * span + cell[:, 1], keys)

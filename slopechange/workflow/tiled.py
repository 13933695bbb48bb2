"""A step of the method run tile by tile, in bounded memory, as tasks of a Dask graph.

The reference cloud's XY extent (read from its header) is cut into square tiles sized so
that one task's points fit the memory budget. Each task reads, for every input, the points
of its tile grown by that input's halo — wide enough that every core point's result is
exactly the in-memory result (R for Morphometry; the prism's reach, R and Ra for Normal
Distance) — computes the step on them, and writes the results of its core points (every
point belongs to exactly one core) as a COPC tile. No cloud is ever whole in memory: the
tiles are then assembled into the output the user asked for.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import os
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..engine.progress import Progress
from ..engine.tiles import Box, MemoryBudgetError, Tile, plan_tiles, round_up_gb
from ..errors import ParameterError
from ..execution import ExecutionSettings, run_tasks
from ..i18n import tr
from ..io import PointCloud, output_format, read_point_cloud, write_point_cloud
from ..io.atomic import temporary_folder
from ..io.regions import (
    Dimensions,
    RegionReader,
    cloud_extent,
    empty_cloud,
    open_region_reader,
    open_shared_reader,
)
from ..io.tiled_output import column_index, open_tiled_writer
from .log import Log
from .survey import Survey

#: ``step(clouds, xyz_in_metres, progress) -> attributes`` of every point of ``clouds[0]``;
#: a step whose ``uses_positions`` is true also gets ``positions=``, the position in the
#: file of every point of ``clouds[0]``
Step = Callable[[list, list, Progress], dict]


@dataclass(frozen=True)
class TileInput:
    """One cloud a step reads: its file, metres per file unit (x, y, z) and how far
    around a tile (m) its points are needed."""

    path: str
    factors: tuple[float, float, float]
    halo_m: float


@dataclass(frozen=True)
class TiledSettings:
    """The memory budget of a whole run (GB, shared by the tasks that run at once) and
    where the tasks run."""

    memory_limit_gb: float = 2.0
    execution: ExecutionSettings = field(default_factory=ExecutionSettings)

    @property
    def budget_bytes(self) -> float:
        """The whole run's memory budget in bytes (MEMORY_LIMIT)."""
        return self.memory_limit_gb * 1e9

    def holds(self, points: float, bytes_per_point: float) -> bool:
        """True when ``points`` points of ``bytes_per_point`` bytes each fit the budget."""
        return points * bytes_per_point <= self.budget_bytes

    def task_budget_bytes(self) -> float:
        """Bytes one task may use: the budget shared by the tasks running at once (in this
        process; a cluster worker gets the whole budget per task)."""
        if not self.execution.in_process:
            return self.budget_bytes
        threads = self.execution.threads or os.cpu_count() or 1
        return self.budget_bytes / threads


@dataclass(frozen=True)
class TileResult:
    """What one task wrote: its encoded tile (what the encoder returned; None when its
    core holds no point), the number of core points, no-data counts per attribute and a
    regular sample of the attributes."""

    encoded: object
    points: int
    counts: dict
    sample: dict = field(default_factory=dict)


def plan_run(inputs: list[TileInput], settings: TiledSettings, bytes_per_point: float):
    """The tiles of a run over ``inputs[0]``'s extent, sized for the widest halo."""
    extent = cloud_extent(inputs[0].path)
    halo = max(item.halo_m / item.factors[0] for item in inputs)
    return extent, plan_tiles(extent, halo, settings.task_budget_bytes(), bytes_per_point)


def run_tiled(
    step: Step,
    inputs: list[TileInput],
    tiles: list[Tile],
    folder: str,
    encoder,
    settings: TiledSettings,
    progress: Progress | None = None,
    grid: ColumnGrid | None = None,
    readers: list | None = None,
) -> list[TileResult]:
    """Run ``step`` on every tile; each tile's core points with their results are encoded
    into a scratch file in ``folder`` by ``encoder`` (a tiled writer's
    :class:`..io.tiled_output.TileEncoder`, or anything with its ``encode``). With a
    ``grid``, a tile's core points are those of its column of the grid. ``readers``: the
    inputs' readers (or paths) to use, opened for the tiles by the caller, who closes
    them (default: opened and closed here)."""
    progress = progress or Progress()
    own = readers is None
    readers = [] if own else readers
    try:
        for k, item in enumerate(inputs if own else ()):
            readers.append(
                open_region_reader(
                    item.path,
                    input_tiles(tiles, item),
                    _uses_positions(step) and k == 0,
                    temp_folder=folder,
                    progress=progress.sub(0.0, 0.1).sub(k / len(inputs), (k + 1) / len(inputs)),
                )
            )
        given = readers_for_tasks(readers, settings)
        arguments = [
            (step, inputs, given, tile, _tile_path(folder, tile), encoder, grid) for tile in tiles
        ]
        return run_tasks(run_tile, arguments, settings.execution, progress.sub(0.1, 1.0))
    finally:
        for reader in readers if own else ():
            reader.close()


def readers_for_tasks(readers: list, settings: TiledSettings) -> list:
    """What the tasks read the inputs from: the open ``readers`` in this process; on a
    cluster, what each reader gives its workers (:meth:`..io.regions.RegionReader.for_workers`:
    the path of an indexed file, or the temporary tiles of a LAS/LAZ/text beside the
    output, so the file is streamed once, here)."""
    if settings.execution.in_process:
        return readers
    return [
        reader.for_workers() if isinstance(reader, RegionReader) else reader for reader in readers
    ]


@contextlib.contextmanager
def task_reader(path, tiles, keep_index, folder, settings, progress=None, partial=False):
    """A reader of the cloud ``path`` for the tasks of a pass over ``tiles``, as they get
    it (:func:`readers_for_tasks`; arguments of :func:`..io.regions.open_region_reader`):
    a LAS/LAZ/text is copied into the tiles once, here, for this process's threads and for
    cluster workers alike; closed (its temporary tiles removed) at the end of the block."""
    with open_region_reader(path, tiles, keep_index, folder, progress, partial) as reader:
        yield readers_for_tasks([reader], settings)[0]


def run_tile(step, inputs, readers, tile, path, encoder, grid, progress=None) -> TileResult:
    """One task: read every input around ``tile``, run ``step``, encode the core points."""
    progress = progress or Progress()
    read = [
        _read(
            reader,
            dataclasses.replace(tile, halo=tile.core.grown(item.halo_m / item.factors[0])),
            _uses_positions(step) and k == 0,
        )
        for k, (item, reader) in enumerate(zip(inputs, readers))
    ]
    clouds = [cloud for cloud, _ in read]
    core = tile.in_core(clouds[0].xyz) if grid is None else grid.holds(tile, clouds[0].xyz)
    if not core.any():
        return TileResult(None, 0, {})
    xyz_m = [cloud.xyz * np.asarray(item.factors) for cloud, item in zip(clouds, inputs)]
    if _uses_positions(step):
        attributes = step(clouds, xyz_m, progress, positions=read[0][1])
    else:
        attributes = step(clouds, xyz_m, progress)
    kept = {name: values[core] for name, values in attributes.items()}
    points = subset(clouds[0], core)
    del read, clouds, xyz_m, attributes  # the halo's points and results: freed before encoding
    encoded = encoder.encode(points, kept, path)
    every = max(1, int(core.sum()) // REPORT_SAMPLE_PER_TILE)
    sample = {name: values[::every].copy() for name, values in kept.items()}  # not views
    return TileResult(encoded, int(core.sum()), step.counts(kept), sample)


def subset(cloud: PointCloud, keep: np.ndarray) -> PointCloud:
    """The points ``keep`` (a mask) of ``cloud``, with every dimension, CRS and header."""
    return dataclasses.replace(
        cloud,
        xyz=np.ascontiguousarray(cloud.xyz[keep]),
        attributes={name: values[keep] for name, values in cloud.attributes.items()},
    )


def _read(
    reader, tile: Tile, positions: bool = False, dimensions: Dimensions = None
) -> tuple[PointCloud, np.ndarray | None]:
    """The points of ``tile``'s halo (with every attribute, or those of ``dimensions``),
    and their positions in the file when asked."""
    if not isinstance(reader, RegionReader):  # a cluster worker opens the file or tiles
        with open_shared_reader(reader) as own:
            return _read(own, tile, positions, dimensions)
    if positions:
        return reader.read_with_index(tile, dimensions)
    return reader.read(tile, dimensions), None


def _uses_positions(step) -> bool:
    return getattr(step, "uses_positions", False)


def input_tiles(tiles: list[Tile], item: TileInput) -> list[Tile]:
    """The plan's tiles with this input's halo (the boxes its tile store keeps)."""
    grow = item.halo_m / item.factors[0]
    return [dataclasses.replace(tile, halo=tile.core.grown(grow)) for tile in tiles]


def _tile_path(folder: str, tile: Tile) -> str:
    return os.path.join(folder, f"tile_{tile.column}_{tile.row}")


@dataclass(frozen=True)
class ColumnGrid:
    """The tiles of a tiled output (see io/tiled_output.py): the columns of its octree's
    nodes at ``depth``, in a root cube of ``corner`` and ``side`` (file units), over
    coordinates rounded as the output stores them (``scales``, ``offsets``)."""

    corner: tuple
    side: float
    depth: int
    scales: tuple
    offsets: tuple

    @classmethod
    def of(cls, writer) -> ColumnGrid:
        """The grid of a tiled writer."""
        layout = writer.layout
        return cls(
            tuple(writer.corner),
            writer.side,
            writer.depth,
            tuple(layout.scales),
            tuple(layout.offsets),
        )

    def holds(self, tile: Tile, xyz: np.ndarray) -> np.ndarray:
        """Mask of the points ``xyz`` in ``tile``'s column, as the writer assigns them."""
        scales, offsets = np.asarray(self.scales), np.asarray(self.offsets)
        stored = np.round((xyz - offsets) / scales) * scales + offsets
        column = column_index(stored, self.corner, self.side, self.depth)
        return column == tile.column * (1 << self.depth) + tile.row

    def tiles(self, halo: float) -> list[Tile]:
        """Every column as a tile, its core box the column's (one rounding step wider, the
        exact test is :meth:`holds`) and its halo the core grown by ``halo`` (file units)."""
        count, step = 1 << self.depth, self.side / (1 << self.depth)
        slack = float(np.max(self.scales))
        tiles = []
        for column in range(count):
            for row in range(count):
                x, y = self.corner[0] + column * step, self.corner[1] + row * step
                core = Box(x - slack, y - slack, x + step + slack, y + step + slack)
                tiles.append(Tile(column, row, core, core.grown(halo), True, True))
        return tiles


def grid_depth(extent, halo: float, budget_bytes: float, bytes_per_point: float) -> int:
    """The depth of the output's column grid whose columns (side = the root cube's side /
    2^depth) are no larger than the tiles :func:`plan_tiles` sizes for the budget."""
    tiles = plan_tiles(extent, halo, budget_bytes, bytes_per_point)
    if len(tiles) == 1:
        return 0
    side = max(extent.maxs[axis] - extent.mins[axis] for axis in range(3))
    tile_side = tiles[0].core.xmax - tiles[0].core.xmin
    return max(0, math.ceil(math.log2(side / tile_side)))


def run_to_output(
    step: Step,
    inputs: list[TileInput],
    output_path: str,
    new_dtypes: dict,
    write_settings: dict,
    settings: TiledSettings,
    bytes_per_point: float,
    progress: Progress | None = None,
) -> TiledSummary:
    """Run ``step`` tile by tile and write the output ``path`` (any output format)
    as the tiles finish, never holding more than the tasks' tiles in memory.

    The tasks encode their core points for the output (for a ``.copc.laz``: the octree
    nodes of their columns, compressed; for a ``.vpc``: their COPC tile) into scratch files
    in a hidden folder beside the output; the tiles are then added to the output one by one
    and removed. ``new_dtypes``: the attributes the step adds, by name."""
    progress = progress or Progress()
    extent = cloud_extent(inputs[0].path)
    halo = max(item.halo_m / item.factors[0] for item in inputs)
    with budget_refusal(settings, halo):
        depth = grid_depth(extent, halo, settings.task_budget_bytes(), bytes_per_point)
    bounds = (np.asarray(extent.mins), np.asarray(extent.maxs))
    template = empty_cloud(inputs[0].path)
    with open_tiled_writer(
        output_path, template, new_dtypes, bounds, tile_depth=depth, **write_settings
    ) as writer:
        grid = ColumnGrid.of(writer)
        tiles = grid.tiles(halo)
        with temporary_folder(output_path) as folder:
            encoder = writer.encoder()
            results = run_tiled(
                step, inputs, tiles, folder, encoder, settings, progress.sub(0, 0.95), grid
            )
            for number, result in enumerate(results):
                writer.add_encoded(result.encoded)
                progress.sub(0.95, 1.0).step((number + 1) / len(results))
    return summarise(results, grid.side / (1 << grid.depth) * inputs[0].factors[0])


@contextlib.contextmanager
def budget_refusal(settings: TiledSettings, halo: float):
    """Inside this block, a plan's :class:`MemoryBudgetError` (tiles with halos of ``halo``
    file units) becomes a :class:`ParameterError` naming the smallest MEMORY_LIMIT."""
    try:
        yield
    except MemoryBudgetError as error:
        share = settings.budget_bytes / settings.task_budget_bytes()
        raise ParameterError(
            tr(
                "The memory limit of {limit:g} GB is too small for neighbourhoods reaching "
                "{halo:g} units: one tile with its halo needs {tile:.2g} GB, and {share:g} tiles "
                "are computed at a time. Set the memory limit (MEMORY_LIMIT) to at least "
                "{needed:g} GB."
            ).format(
                limit=settings.memory_limit_gb,
                halo=halo,
                tile=error.needed_gb,
                share=share,
                needed=round_up_gb(error.needed_gb * share),
            )
        ) from None


#: points of each tile kept for the report's histograms
REPORT_SAMPLE_PER_TILE = 20_000


def needs_tiles(point_count: int, bytes_per_point: float, settings: TiledSettings) -> bool:
    """True when a run cannot be held whole within the budget, or must go to a cluster."""
    return not (settings.execution.in_process and settings.holds(point_count, bytes_per_point))


@dataclass
class TiledSummary:
    """What a tiled run reports: points written, the step's counts summed over the tiles,
    tiles with points, a regular sample of every attribute (at most
    :data:`REPORT_SAMPLE_PER_TILE` a tile) and the side of a tile (m)."""

    points: int
    counts: dict
    tiles: int
    sample: dict
    tile_side_m: float = 0.0


def summarise(results: list[TileResult], tile_side_m: float = 0.0) -> TiledSummary:
    """The run's summary from its tiles' results (tiles of ``tile_side_m`` metres)."""
    written = [result for result in results if result.points]
    counts = {}
    for result in written:
        for name, value in result.counts.items():
            counts[name] = counts.get(name, 0) + value
    names = written[0].sample if written else {}
    sample = {name: np.concatenate([result.sample[name] for result in written]) for name in names}
    points = sum(result.points for result in written)
    return TiledSummary(points, counts, len(written), sample, tile_side_m)


def run_step(
    step: Step,
    surveys: list[Survey],
    halos_m: list[float],
    output_path: str | None,
    new_dtypes: dict,
    metadata: dict,
    settings: TiledSettings,
    bytes_per_point: float,
    log: Log,
    progress: Progress | None = None,
    check: Callable[[TiledSummary], None] | None = None,
    announced: bool = False,
) -> TiledSummary:
    """Run ``step`` on ``surveys`` (the first gives the output's points; ``halos_m``: how
    far around a tile each one's points are needed) and write ``output_path`` (any
    format; None: nothing written), as the memory budget plans it:

    * the largest cloud fits the budget (and the output is no .vpc): ONE tile, the whole
      clouds (read here unless already read) — no halo, no scratch file, no extra pass;
      the summary's ``sample`` holds every point's attributes;
    * otherwise many tiles with halos (:func:`run_to_output`), on threads or on a Dask
      cluster.

    ``check(summary)`` refuses a result: before the output is written for one tile,
    after it for many (the run's output transaction then removes it). ``announced``: the
    plan was already logged (by an earlier pass of the same run)."""
    progress = Progress.optional(progress)
    points = max(survey_points(survey) for survey in surveys)
    if fits_one_tile(points, bytes_per_point, settings, output_path):
        share = 0.1 / len(surveys)
        loaded = [
            load_survey(survey, log, progress.sub(k * share, (k + 1) * share))
            for k, survey in enumerate(surveys)
        ]
        attributes = step(
            [survey.cloud for survey in loaded],
            [survey.xyz_metres for survey in loaded],
            progress.sub(0.1, 0.85),
        )
        summary = TiledSummary(loaded[0].cloud.n, step.counts(attributes), 1, attributes)
        if check is not None:
            check(summary)
        if output_path:
            log.info(tr("Writing {path}").format(path=output_path))
            write_point_cloud(
                output_path,
                loaded[0].cloud,
                attributes,
                metadata=metadata,
                crs_wkt=surveys[0].crs_wkt,
                progress=progress.sub(0.85, 0.98),
            )
        return summary
    if not output_path:
        raise ParameterError(
            tr(
                "{count:,} points do not fit the memory limit of {limit:g} GB: give an output "
                "file for the results, or raise MEMORY_LIMIT."
            ).format(count=points, limit=settings.memory_limit_gb)
        )
    if not announced:
        log_plan(points, settings, log)
    inputs = [
        TileInput(survey.cloud.source, survey.factors, halo)
        for survey, halo in zip(surveys, halos_m)
    ]
    write_settings = {"metadata": metadata, "crs_wkt": surveys[0].crs_wkt}
    summary = run_to_output(
        step, inputs, output_path, new_dtypes, write_settings, settings, bytes_per_point, progress
    )
    log_tiles(summary, log)
    if check is not None:
        check(summary)
    return summary


def fits_one_tile(points: int, bytes_per_point, settings, output_path) -> bool:
    """True when a run whose largest cloud has ``points`` points (:func:`survey_points`)
    is one tile: it fits the memory budget in this process and the output (None: none) is
    no .vpc, whose tiles are files of their own."""
    vpc = bool(output_path) and output_format(output_path) == "vpc"
    return not (vpc or needs_tiles(points, bytes_per_point, settings))


def log_plan(points: int, settings: TiledSettings, log: Log) -> None:
    """Say that a run whose largest cloud has ``points`` points is processed tile by
    tile, where, and under which budget."""
    where = settings.execution.scheduler_address or tr("this computer")
    log.info(
        tr(
            "{count:,} points: processed tile by tile on {where} (memory limit {limit:g} GB)"
        ).format(count=points, where=where, limit=settings.memory_limit_gb)
    )


@contextlib.contextmanager
def scratch_folder(near: list[str | None]):
    """A hidden folder for a run's temporary tiles beside the first file of ``near``
    (output paths; the system's temporary folder when none is given), removed at the end,
    on error and on cancel (a cluster's workers read it: beside the outputs, it is on the
    storage they share)."""
    files = [path for path in near if path]
    if files:
        with temporary_folder(files[0]) as folder:
            yield folder
    else:
        import tempfile

        with tempfile.TemporaryDirectory(prefix="slope_change-") as folder:
            yield folder


def _header_only(survey: Survey) -> bool:
    """True when only the header of the survey's file was read (a cloud of no point)."""
    return not survey.cloud.n and bool(survey.cloud.source)


def survey_points(survey: Survey) -> int:
    """The number of points of ``survey``: its cloud's, or its file's when only the
    header was read (a text file is read through once for it)."""
    if not _header_only(survey):
        return survey.cloud.n
    return cloud_extent(survey.cloud.source).point_count


def load_survey(survey: Survey, log: Log, progress: Progress | None = None) -> Survey:
    """``survey`` with its points: read from its file when only its header was read."""
    if not _header_only(survey):
        return survey
    log.info(tr("Reading {path}").format(path=survey.cloud.source))
    cloud = read_point_cloud(survey.cloud.source, progress)
    log.info(tr("{count:,} points in the {label} cloud").format(count=cloud.n, label=survey.label))
    return dataclasses.replace(survey, cloud=cloud, _metres=None)


def log_tiles(summary: TiledSummary, log: Log) -> None:
    """The tile count and size and this process's peak memory, after a tiled run."""
    import resource

    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    log.info(
        tr(
            "{tiles} tiles with points, {side:.1f} m a side; peak memory of this process "
            "{peak:.2f} GB"
        ).format(tiles=summary.tiles, side=summary.tile_side_m, peak=peak)
    )

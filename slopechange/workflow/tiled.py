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

from ..engine.morphometry import morphometry
from ..engine.normal_distance import normal_distance
from ..engine.progress import Progress
from ..engine.tiles import Box, MemoryBudgetError, Tile, plan_tiles, round_up_gb
from ..errors import ParameterError
from ..execution import ExecutionSettings, run_tasks
from ..i18n import tr
from ..io import PointCloud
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
from .change import plane_counts
from .settings import NormalSettings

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

    def task_budget_bytes(self) -> float:
        """Bytes one task may use: the budget shared by the tasks running at once (in this
        process; a cluster worker gets the whole budget per task)."""
        if not self.execution.in_process:
            return self.memory_limit_gb * 1e9
        threads = self.execution.threads or os.cpu_count() or 1
        return self.memory_limit_gb * 1e9 / threads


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
        share = settings.memory_limit_gb * 1e9 / settings.task_budget_bytes()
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


def prism_reach_m(base_half_side: float, full_length: float) -> float:
    """The farthest a point of a square prism (half-base r, full length Za, any axis) can
    be from its centre: √(2r² + (Za/2)²) m."""
    return math.sqrt(2.0 * base_half_side**2 + (0.5 * full_length) ** 2)


@dataclass(frozen=True)
class MorphometryStep:
    """Morphometry (thesis 4.1.2.1) of a tile's reference points: cube half-side R (m),
    N_min, orientation ("up" or "sensor") and the sensor position (m) when oriented so."""

    cube_half_side: float
    min_points: int
    orientation: str = "up"
    sensor_position_m: tuple | None = None

    @classmethod
    def of(cls, settings: NormalSettings, survey) -> MorphometryStep:
        """The step for ``settings`` on ``survey`` (the sensor position converted to metres
        like the survey's coordinates)."""
        sensor = survey.position_in_metres(settings.sensor_position)
        sensor = None if sensor is None else tuple(sensor)
        return cls(settings.cube_half_side, settings.min_points, settings.orientation, sensor)

    @property
    def halo_m(self) -> float:
        return self.cube_half_side

    def counts(self, attributes: dict) -> dict:
        """Points without a plane and with too few neighbours (summed over the tiles)."""
        return plane_counts(attributes, NormalSettings(self.cube_half_side, self.min_points))

    def __call__(self, clouds, xyz_m, progress):
        return morphometry(
            xyz_m[0],
            self.cube_half_side,
            self.min_points,
            self.orientation,
            self.sensor_position_m,
            progress,
        )


@dataclass(frozen=True)
class NormalDistanceStep:
    """Normal Distance (thesis 4.1.2.2) of a tile's reference points to the compared
    cloud: normals from ``normals`` (None: vertical), prism half-base r (m) and full length
    Za (m), averaging cube half-side Ra (m, 0: none), registration error (m)."""

    normals: MorphometryStep | None
    base_half_side: float
    full_length: float
    average_half_side: float
    registration_error: float = 0.0

    def counts(self, attributes: dict) -> dict:
        """Points without distance, beyond lod95 and beyond lod95_m3c2 (summed over tiles)."""
        return {
            "no_data": int((~np.isfinite(attributes["distance"])).sum()),
            "significant": int(attributes["significant"].sum()),
            "significant_m3c2": int(attributes["significant_m3c2"].sum()),
        }

    def halos_m(self) -> tuple[float, float]:
        """How far around a tile the reference and the compared points are needed: the
        averaged distances of points up to Ra away need their own prisms (and planes)."""
        reach = prism_reach_m(self.base_half_side, self.full_length)
        planes = self.normals.cube_half_side if self.normals is not None else 0.0
        return self.average_half_side + max(reach, planes), self.average_half_side + reach

    def __call__(self, clouds, xyz_m, progress):
        reference, compared = xyz_m
        if self.normals is None:
            attributes = {}
            normals = np.zeros((len(reference), 3))
            normals[:, 2] = 1.0
        else:
            attributes = self.normals(clouds[:1], xyz_m[:1], progress.sub(0.0, 0.4))
            normals = np.column_stack([attributes[f"normal_{axis}"] for axis in "xyz"])
        attributes.update(
            normal_distance(
                reference,
                compared,
                normals.astype(float),
                self.base_half_side,
                self.full_length,
                self.average_half_side,
                self.registration_error,
                progress.sub(0.4, 1.0),
            )
        )
        return attributes


#: what one task holds per point of its halo box, measured with bench/bench_tiled.py (the
#: whole process stays under the budget plus a fixed overhead for these figures)
MORPHOMETRY_BYTES_PER_POINT = 400.0
DISTANCE_BYTES_PER_POINT = 700.0  # per reference point, with the compared points around it
#: points of each tile kept for the report's histograms
REPORT_SAMPLE_PER_TILE = 20_000


def needs_tiles(point_count: int, bytes_per_point: float, settings: TiledSettings) -> bool:
    """True when a run cannot be held whole within the budget, or must go to a cluster."""
    budget = settings.memory_limit_gb * 1e9
    return not settings.execution.in_process or point_count * bytes_per_point > budget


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


def morphometry_tiled(survey, output_path, settings, tiled, metadata, progress=None):
    """Morphometry (thesis 4.1.2.1) of the survey's file tile by tile into ``output_path``
    (any output format); ``survey`` gives the file, its CRS and units (its cloud may be
    empty: only the headers are read here)."""
    step = MorphometryStep.of(settings, survey)
    inputs = [TileInput(survey.cloud.source, survey.factors, step.halo_m)]
    return run_to_output(
        step,
        inputs,
        output_path,
        MORPHOMETRY_DTYPES,
        {"metadata": metadata, "crs_wkt": survey.crs_wkt},
        tiled,
        MORPHOMETRY_BYTES_PER_POINT,
        progress,
    )


def normal_distance_tiled(
    reference, compared, output_path, settings, tiled, metadata, progress=None
):
    """Normal Distance (thesis 4.1.2.2) from the reference's file to the compared one's,
    tile by tile into ``output_path`` (any output format)."""
    normals = None
    dtypes = dict(DISTANCE_DTYPES)
    if settings.normal_mode != "vertical":
        normals = MorphometryStep.of(settings.normal, reference)
        dtypes.update(MORPHOMETRY_DTYPES)
    step = NormalDistanceStep(
        normals,
        settings.base_half_side,
        settings.prism_full_length,
        settings.average_half_side,
        settings.registration_error,
    )
    reference_halo, compared_halo = step.halos_m()
    inputs = [
        TileInput(reference.cloud.source, reference.factors, reference_halo),
        TileInput(compared.cloud.source, compared.factors, compared_halo),
    ]
    return run_to_output(
        step,
        inputs,
        output_path,
        dtypes,
        {"metadata": metadata, "crs_wkt": reference.crs_wkt},
        tiled,
        DISTANCE_BYTES_PER_POINT,
        progress,
    )


#: the attributes the steps add, with their types in the output (as write_point_cloud stores
#: them after the engine: float32 angles and lengths, int32 counts, uint8 flags)
MORPHOMETRY_DTYPES = {
    **{f"normal_{axis}": np.dtype(np.float32) for axis in "xyz"},
    "azimuth": np.dtype(np.float32),
    "slope": np.dtype(np.float32),
    "roughness": np.dtype(np.float32),
    "density": np.dtype(np.float32),
    "neighbours": np.dtype(np.int32),
}
DISTANCE_DTYPES = {
    **{
        name: np.dtype(np.float32)
        for name in ("distance", "distance_x", "distance_y", "distance_z")
    },
    "avg_distance": np.dtype(np.float32),
    "compared_points": np.dtype(np.int32),
    "reference_points": np.dtype(np.int32),
    "spread_reference": np.dtype(np.float32),
    "spread_compared": np.dtype(np.float32),
    "lod95": np.dtype(np.float32),
    "lod95_m3c2": np.dtype(np.float32),
    "significant": np.dtype(np.uint8),
    "significant_m3c2": np.dtype(np.uint8),
}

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

import dataclasses
import math
import os
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..engine.morphometry import morphometry
from ..engine.normal_distance import normal_distance
from ..engine.progress import Progress
from ..engine.tiles import Tile, plan_tiles
from ..execution import ExecutionSettings, run_tasks
from ..io.regions import cloud_extent, open_region_reader
from ..pointcloud_io import PointCloud, write_point_cloud

#: ``step(clouds, xyz_in_metres, progress) -> attributes`` of every point of ``clouds[0]``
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
    """What one task wrote: its COPC tile (None when its core holds no point) and the
    number of core points."""

    path: str | None
    points: int
    counts: dict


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
    write_settings: dict,
    settings: TiledSettings,
    progress: Progress | None = None,
) -> list[TileResult]:
    """Run ``step`` on every tile; the results of each tile's core points are written to
    a COPC tile in ``folder`` (``write_settings``: ``metadata`` and ``crs_wkt``)."""
    progress = progress or Progress()
    if len(tiles) > 1 and settings.execution.in_process:
        readers = [
            open_region_reader(
                item.path,
                _input_tiles(tiles, item),
                temp_folder=folder,
                progress=progress.sub(0.0, 0.1).sub(k / len(inputs), (k + 1) / len(inputs)),
            )
            for k, item in enumerate(inputs)
        ]
    else:
        readers = [item.path for item in inputs]
    try:
        arguments = [
            (step, inputs, readers, tile, _tile_path(folder, tile), write_settings)
            for tile in tiles
        ]
        return run_tasks(run_tile, arguments, settings.execution, progress.sub(0.1, 1.0))
    finally:
        for reader in readers:
            if not isinstance(reader, str):
                reader.close()


def run_tile(step, inputs, readers, tile, path, write_settings, progress=None) -> TileResult:
    """One task: read every input around ``tile``, run ``step``, write the core points."""
    progress = progress or Progress()
    clouds = [
        _read(
            reader, dataclasses.replace(tile, halo=tile.core.grown(item.halo_m / item.factors[0]))
        )
        for item, reader in zip(inputs, readers)
    ]
    core = tile.in_core(clouds[0].xyz)
    if not core.any():
        return TileResult(None, 0, {})
    xyz_m = [cloud.xyz * np.asarray(item.factors) for cloud, item in zip(clouds, inputs)]
    attributes = step(clouds, xyz_m, progress)
    kept = {name: values[core] for name, values in attributes.items()}
    write_point_cloud(path, subset(clouds[0], core), kept, **write_settings)
    return TileResult(path, int(core.sum()), step_counts(kept))


def step_counts(attributes: dict) -> dict:
    """Counts a caller sums over tiles: no-data values per attribute."""
    return {
        name: int(np.isnan(values).sum())
        for name, values in attributes.items()
        if np.issubdtype(values.dtype, np.floating)
    }


def subset(cloud: PointCloud, keep: np.ndarray) -> PointCloud:
    """The points ``keep`` (a mask) of ``cloud``, with every dimension, CRS and header."""
    return dataclasses.replace(
        cloud,
        xyz=np.ascontiguousarray(cloud.xyz[keep]),
        attributes={name: values[keep] for name, values in cloud.attributes.items()},
    )


def _read(reader, tile: Tile) -> PointCloud:
    if isinstance(reader, str):  # a cluster worker opens the file itself
        with open_region_reader(reader) as own:
            return own.read(tile.halo)
    return reader.read(tile)


def _input_tiles(tiles: list[Tile], item: TileInput) -> list[Tile]:
    """The plan's tiles with this input's halo (the boxes its tile store keeps)."""
    grow = item.halo_m / item.factors[0]
    return [dataclasses.replace(tile, halo=tile.core.grown(grow)) for tile in tiles]


def _tile_path(folder: str, tile: Tile) -> str:
    return os.path.join(folder, f"tile_{tile.column}_{tile.row}.copc.laz")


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

    @property
    def halo_m(self) -> float:
        return self.cube_half_side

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

"""Co-registration (thesis 2, 5.1.2) of surveys larger than the memory limit, tile by tile,
with the fit of the in-memory run (:func:`.registration.coregister`; issue 10).

1. The *driving* points (the compared points inside the stable polygons; every compared
   point without stable areas) are gathered tile by tile in file order. When they would
   take more than half the budget, every k-th is kept (said in the log).
2. The reference points that can pair with them or be their paired point's plane
   neighbours (within the *reach* 2 d_max plus a margin for the motion of the driving
   points from their start, after INITIAL_TRANSFORM) are gathered tile by tile with their
   normals: Morphometry of the points around them inside the tile's R halo, or the
   reference's own Morphometry attributes (as :func:`.registration.reference_normals`
   reuses them). When the reference could exceed the budget, it is first only counted,
   tile by tile, so that what is gathered always fits:

   * the driving points and the reference around them fit: all of them drive the fit;
   * the reference fits with at least :data:`MIN_DRIVING_POINTS`: every k-th driving
     point drives it (said in the log);
   * the reference alone exceeds the budget (large stable areas, or none: every compared
     point drives the fit, and the reference around them is the whole overlap): the
     driving points are thinned in space instead. A grid of square patches
     (:data:`PATCH_REACHES` reaches a side) covers them, and the driving points of an
     evenly spread subset of its rows and columns drive the fit, so the reference gathered
     shrinks in proportion: ⌈n / s⌉ of its n columns and of its rows, spaced evenly from
     the first to the last (:func:`spread_lines`), for the smallest stride s ≥ 2 whose
     patches fit the budget with the reference counted around them (the points within
     the reach of driving points that a patch's square grown by the reach holds), said in
     the log; only the reference around those patches is ever gathered. Refused when even
     one patch with the reference around it does not fit, naming the smallest budget that
     does.
3. The engine's ICP runs on the gathered points. A driving point paired farther from its
   start than the margin (``RegistrationResult.largest_motion``) makes the reference
   gathered again with twice that margin, so that the fit is the in-memory fit.
4. The moved compared cloud is written column by column of the output's octree: a moved
   point may fall in another column than where it was read, so each column reads the
   compared points of its box moved back (a little wider) and keeps those whose moved,
   rounded position it holds (:meth:`.tiled.ColumnGrid.holds`). The output keeps a LAS
   survey's grid; a text survey's is set on its moved points' own bounds (read once more),
   as in memory (:func:`.registration.on_file_grid`).
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from contextlib import contextmanager

import numpy as np

from ..engine.progress import Progress
from ..engine.registration import apply_transform
from ..engine.stable_areas import points_in_polygons
from ..engine.tiles import Box, Extent, Tile, plan_tiles, round_up_gb
from ..errors import ParameterError
from ..execution import run_tasks
from ..i18n import tr
from ..io.atomic import temporary_folder
from ..io.regions import cloud_extent, empty_cloud
from ..io.tiled_output import open_tiled_writer
from .change import MORPHOMETRY_BYTES_PER_POINT, MorphometryStep, reference_morphometry
from .lod import StableAreas, StablePoints, outside_the_cloud
from .log import Log
from .registration import (
    Coregistration,
    check_boxes_overlap,
    engine_settings,
    fit_motion,
    initial_metres,
    log_fit,
    residual_statistics,
    survey_box,
    to_file_units,
)
from .settings import CoregistrationSettings
from .survey import Survey, check_same_crs
from .tiled import (
    ColumnGrid,
    TiledSettings,
    TileResult,
    _read,
    _tile_path,
    budget_refusal,
    grid_depth,
    subset,
    summarise,
    task_reader,
)

#: what the ICP holds per gathered point (driving or reference: coordinates, normals, the
#: search grids, the plane neighbours and the pairs of an iteration)
REGISTRATION_BYTES_PER_POINT = 400.0
#: what the run in memory holds per point of the larger survey (both surveys loaded, the
#: reference's planes, the ICP): 1.57 GB measured for 3 M + 3 M points
#: (bench/bench_tiled_registration.py), so a larger pair is registered tile by tile
IN_MEMORY_BYTES_PER_POINT = 550.0
#: what a gathering or writing task holds per point of the tile it reads
TILE_BYTES_PER_POINT = MORPHOMETRY_BYTES_PER_POINT
#: gatherings of the reference before the margin is taken as failing
GATHERINGS = 4
#: the fewest driving points kept when they are thinned to fit the budget (ten times the
#: engine's minimum for a rigid motion)
MIN_DRIVING_POINTS = 600
#: the side of the patches the driving points are thinned in, in reaches (2 d_max plus the
#: margin, m): the reference gathered around a patch of side P spans P + 2 reaches, so for
#: a patch inside the survey (1 + 2/8)² ≈ 1.56 times the patch's area and about two thirds
#: of it under the patch itself; the taken patches lie at least one patch apart, more than
#: 2 reaches, so no reference point is gathered for two of them (and the count of those
#: around each, an upper bound, adds up to the points gathered around the patches taken)
PATCH_REACHES = 8.0


@dataclasses.dataclass
class Gathered:
    """Points gathered for the ICP, in file order: their positions in the file,
    coordinates (m), and the driving points' stable polygons or the reference's normals."""

    positions: np.ndarray
    xyz: np.ndarray
    extra: np.ndarray | None

    @classmethod
    def joined(cls, parts: list[tuple]) -> Gathered:
        """The tiles' parts as one set in file order."""
        positions = np.concatenate([part[0] for part in parts] or [np.empty(0, np.int64)])
        order = np.argsort(positions, kind="stable")
        xyz = np.concatenate([part[1] for part in parts] or [np.empty((0, 3))])[order]
        extras = [part[2] for part in parts if part[2] is not None]
        extra = np.concatenate(extras)[order] if extras else None
        return cls(positions[order], np.ascontiguousarray(xyz), extra)

    def subset(self, keep) -> Gathered:
        """The points ``keep`` (a mask, indices or a slice) selects."""
        extra = None if self.extra is None else self.extra[keep]
        return Gathered(self.positions[keep], self.xyz[keep], extra)


@dataclasses.dataclass(frozen=True)
class PatchGrid:
    """Square patches of ``side`` (m), ``columns`` × ``rows`` of them from the corner
    ``origin`` (x, y; m); a patch's index is row · columns + column."""

    side: float
    origin: tuple
    columns: int
    rows: int

    @classmethod
    def over(cls, xy: np.ndarray, side: float) -> PatchGrid:
        """The patches of ``side`` (m) covering the points ``xy`` (n, 2; m), centred, with
        room to spare on every side."""
        lo, hi = xy.min(axis=0), xy.max(axis=0)
        counts = np.floor((hi - lo) / side).astype(np.int64) + 1
        origin = lo - (counts * side - (hi - lo)) / 2.0
        return cls(side, tuple(map(float, origin)), int(counts[0]), int(counts[1]))

    def of(self, xy: np.ndarray) -> np.ndarray:
        """The patch of each point ``xy`` (n, 2; m) inside the grid."""
        cell = np.floor((xy - np.asarray(self.origin)) / self.side).astype(np.int64)
        cell = np.clip(cell, 0, (self.columns - 1, self.rows - 1))
        return cell[:, 1] * self.columns + cell[:, 0]

    def around(self, xy: np.ndarray, reach: float) -> np.ndarray:
        """The patches whose square grown by ``reach`` (m; less than half a side) holds a
        point of ``xy`` (n, 2; m), once per point and patch: one to four per point."""
        low = np.floor((xy - reach - np.asarray(self.origin)) / self.side).astype(np.int64)
        high = np.floor((xy + reach - np.asarray(self.origin)) / self.side).astype(np.int64)
        found = []
        for column, row, twice in (
            (low[:, 0], low[:, 1], None),
            (high[:, 0], low[:, 1], high[:, 0] != low[:, 0]),
            (low[:, 0], high[:, 1], high[:, 1] != low[:, 1]),
            (high[:, 0], high[:, 1], (high != low).all(axis=1)),
        ):
            inside = (column >= 0) & (column < self.columns) & (row >= 0) & (row < self.rows)
            if twice is not None:
                inside &= twice
            found.append(row[inside] * self.columns + column[inside])
        return np.concatenate(found)

    def taken(self, patches: np.ndarray, stride: int) -> np.ndarray:
        """Which of ``patches`` (indices) a ``stride`` takes: those in the rows and columns
        :func:`spread_lines` keeps."""
        columns = spread_lines(self.columns, stride)
        rows = spread_lines(self.rows, stride)
        return columns[patches % self.columns] & rows[patches // self.columns]


def spread_lines(count: int, stride: int) -> np.ndarray:
    """Which of ``count`` rows (or columns) of patches a ``stride`` (≥ 2) keeps: ⌈count /
    stride⌉ of them spaced evenly from the first to the last (the middle one when only one),
    never two side by side."""
    kept = math.ceil(count / stride)
    lines = np.zeros(count, dtype=bool)
    if kept == 1:
        lines[(count - 1) // 2] = True
    else:
        lines[np.floor(np.arange(kept) * (count - 1) / (kept - 1) + 0.5).astype(np.int64)] = True
    return lines


def coregister_tiled(
    reference: Survey,
    compared: Survey,
    areas: StableAreas | None,
    settings: CoregistrationSettings,
    tiled: TiledSettings,
    temp_folder: str,
    log: Log,
    progress,
    margin_m: float | None = None,
) -> Coregistration:
    """The fit of :func:`.registration.coregister` from the surveys' files, tile by tile
    (``reference`` and ``compared`` may hold no point: only their files are read; its
    ``moved`` is ``compared`` unchanged, written by :func:`write_moved_tiled`).
    ``margin_m``: the first margin for the driving points' motion (default: the largest
    correspondence distance)."""
    check_same_crs(reference, compared)
    initial = initial_metres(settings, compared)
    extents = cloud_extent(reference.cloud.source), cloud_extent(compared.cloud.source)
    _check_overlap(extents, (reference, compared), initial, settings.max_distance)
    budget_points = tiled.memory_limit_gb * 1e9 / REGISTRATION_BYTES_PER_POINT
    driving, total = _gather_driving(
        compared, extents[1], areas, tiled, temp_folder, budget_points / 2, progress
    )
    if areas is not None and not len(driving.xyz):
        raise outside_the_cloud(areas, compared, extents[1].mins, extents[1].maxs)
    normals = _normal_source(reference, settings, log)
    engine = engine_settings(settings, initial)
    margin = settings.max_distance if margin_m is None else margin_m
    for _ in range(GATHERINGS):
        starts = driving.xyz if initial is None else apply_transform(initial, driving.xyz)
        reach = 2.0 * settings.max_distance + margin
        with _reference_pass(
            reference, extents[0], reach, normals, tiled, temp_folder, progress
        ) as around:
            patches = _in_patches(starts, around, budget_points, total, tiled, log)
            gathered = around.gather(starts if patches is None else starts[patches])
        if patches is not None:
            used = driving.subset(patches)
        else:
            used = _thinned(driving, len(gathered.xyz), budget_points)
            if len(used.xyz) < total:
                log.warning(
                    tr(
                        "The stable points do not fit the memory limit of {limit:g} GB with "
                        "the reference around them: the fit is driven by {kept:,} of them, "
                        "taken regularly, of {total:,}. Raise MEMORY_LIMIT to fit on all of "
                        "them."
                    ).format(limit=tiled.memory_limit_gb, kept=len(used.xyz), total=total)
                )
        stable = StablePoints(used.extra, list(areas.names) if areas is not None else [])
        box = survey_box(extents[1], compared)
        fit = fit_motion(
            gathered.xyz, gathered.extra, used.xyz, engine, stable, log, progress.sub(0.5, 0.9), box
        )
        if fit.largest_motion <= margin:
            break
        margin = 2.0 * fit.largest_motion
        log.info(
            tr(
                "The fit moved stable points by up to {motion:.3f} m, farther than the margin "
                "the reference was gathered with: gathering it again with a margin of "
                "{margin:.3f} m"
            ).format(motion=fit.largest_motion, margin=margin)
        )
    else:
        raise ParameterError(
            tr(
                "The fit kept moving the stable points farther than the reference gathered "
                "around them ({motion:.3f} m). Give a coarse INITIAL_TRANSFORM or a smaller "
                "largest correspondence distance."
            ).format(motion=fit.largest_motion)
        )
    matrix_file = to_file_units(fit.matrix, compared)
    names, before, after = residual_statistics(fit, stable, len(used.xyz))
    log_fit(fit, log)
    return Coregistration(fit, matrix_file, compared, names, before, after)


def _check_overlap(extents, surveys, initial, margin) -> None:
    """:func:`.registration.check_overlap` on the clouds' header boxes (the compared's
    moved by ``initial``)."""
    boxes, xy = [], []
    for extent, survey in zip(extents, surveys):
        corners = _corners(extent.mins, extent.maxs) * np.asarray(survey.factors)
        boxes.append(corners)
        xy.append((extent.mins[0], extent.maxs[0], extent.mins[1], extent.maxs[1]))
    if initial is not None:
        boxes[1] = apply_transform(initial, boxes[1])
    check_boxes_overlap(*[(box.min(axis=0), box.max(axis=0)) for box in boxes], margin, *xy)


def _corners(lo, hi) -> np.ndarray:
    """The 8 corners (8, 3) of the box ``lo``-``hi``."""
    return np.array(list(itertools.product(*zip(lo, hi))), dtype=float)


def _plan(extent: Extent, halo: float, tiled: TiledSettings) -> list[Tile]:
    with budget_refusal(tiled, halo):
        return plan_tiles(extent, halo, tiled.task_budget_bytes(), TILE_BYTES_PER_POINT)


def _gather_driving(compared, extent, areas, tiled, folder, cap, progress):
    """The driving points of ``compared`` (every k-th when more than ``cap``) and how
    many there are."""
    tiles = _plan(extent, 0.0, tiled)
    factors = np.asarray(compared.factors)
    with task_reader(compared.cloud.source, tiles, True, folder, tiled, progress.sub(0, 0.05)) as r:
        stride, firsts, total = 1, [0] * len(tiles), None
        if extent.point_count > cap:
            counts = run_tasks(
                driving_tile,
                [(r, tile, areas, factors, 0, None) for tile in tiles],
                tiled.execution,
                progress.sub(0.05, 0.1),
            )
            total = int(sum(counts))
            stride = max(1, math.ceil(total / cap))
            firsts = list(np.cumsum([0, *counts[:-1]]))
        parts = run_tasks(
            driving_tile,
            [(r, tile, areas, factors, int(first), stride) for tile, first in zip(tiles, firsts)],
            tiled.execution,
            progress.sub(0.1, 0.2),
        )
    gathered = Gathered.joined(parts)
    return gathered, len(gathered.xyz) if total is None else total


def _thinned(driving: Gathered, reference: int, budget_points: float) -> Gathered:
    """``driving``, every k-th kept when it does not fit the budget with the ``reference``
    points gathered around it (which leave room for :data:`MIN_DRIVING_POINTS` of them:
    :func:`_in_patches`)."""
    room = budget_points - reference
    if len(driving.xyz) <= room:
        return driving
    return driving.subset(slice(None, None, math.ceil(len(driving.xyz) / room)))


def _in_patches(starts, around, budget_points, total, tiled, log) -> np.ndarray | None:
    """Which driving points (their starts ``starts``, m; ``total`` of them before any
    thinning) drive the fit when the reference around all of them exceeds the budget
    (``budget_points`` points): a mask of those in the most spread-out patches
    (:class:`PatchGrid`, the smallest stride) that fit it with the reference around them
    (counted by ``around``, a :class:`_ReferencePass`), said in the ``log``; None when the
    reference fits (every k-th then, :func:`_thinned`). Refused when not even one patch
    fits, naming the smallest budget that does."""
    if around.points + len(starts) <= budget_points or not len(starts):
        return None
    grid = PatchGrid.over(starts[:, :2], PATCH_REACHES * around.reach)
    near, counted, counts = around.count(starts, grid)
    if near <= budget_points - min(MIN_DRIVING_POINTS, len(starts)):
        return None
    index = grid.of(starts[:, :2])
    patches, driving_counts = np.unique(index, return_counts=True)
    reference_counts = np.zeros(len(patches), dtype=np.int64)
    counted_here = np.isin(counted, patches)  # patches reached that hold no driving point
    reference_counts[np.searchsorted(patches, counted[counted_here])] = counts[counted_here]
    smallest = near + MIN_DRIVING_POINTS  # every k-th: points the budget must hold
    for stride in range(2, max(grid.columns, grid.rows) + 1):
        taken = grid.taken(patches, stride)
        kept = int(driving_counts[taken].sum())
        around_taken = int(reference_counts[taken].sum())
        if kept >= MIN_DRIVING_POINTS and kept + around_taken <= budget_points:
            log.warning(
                tr(
                    "The reference points around all {total:,} points that drive the fit (the "
                    "stable points, or every compared point without stable areas) do not fit "
                    "the memory limit of {limit:g} GB: the fit is driven by the {kept:,} of "
                    "them ({percent:.2g} %) inside {taken:,} of {patches:,} square patches of "
                    "{side:.3g} m spread evenly over the survey. Raise MEMORY_LIMIT to fit on "
                    "all of them."
                ).format(
                    total=total,
                    limit=tiled.memory_limit_gb,
                    kept=kept,
                    percent=100.0 * kept / total,
                    taken=int(taken.sum()),
                    patches=len(patches),
                    side=grid.side,
                )
            )
            return np.isin(index, patches[taken])
        smallest = min(smallest, _patches_need(kept * total / len(starts), around_taken, total))
    raise ParameterError(
        tr(
            "The reference points around the {total:,} points that drive the fit do not fit "
            "the memory limit of {limit:g} GB, even around a few square patches of {side:.3g} "
            "m of them. Set the memory limit (MEMORY_LIMIT) to at least {needed:g} GB."
        ).format(
            total=total,
            limit=tiled.memory_limit_gb,
            side=grid.side,
            needed=round_up_gb(smallest * REGISTRATION_BYTES_PER_POINT / 1e9),
        )
    )


def _patches_need(driving: float, reference: int, total: int) -> float:
    """The points a budget must hold for patches with ``driving`` points (of ``total``,
    before the thinning in file order: a budget B keeps B/2 of them) and the ``reference``
    points around them to drive the fit: all of it, and enough that its thinning in file
    order leaves them :data:`MIN_DRIVING_POINTS`."""
    if driving < MIN_DRIVING_POINTS:
        return math.inf
    return max(reference + driving, 2.0 * MIN_DRIVING_POINTS * total / driving)


def driving_tile(reader, tile, areas, factors, first, stride, progress=None):
    """One task: the driving points of ``tile``'s core in file order (their positions,
    coordinates in m and stable polygon; -1 without stable ``areas``), every ``stride``-th
    counting from ``first`` (the driving points of the tiles before); with ``stride`` None
    only their count."""
    cloud, positions = _read(reader, tile, True, ())
    core = tile.in_core(cloud.xyz)
    xyz, positions = cloud.xyz[core], positions[core]
    del cloud
    polygon = np.full(len(xyz), -1, dtype=np.int32)
    if areas is not None:
        part = points_in_polygons(xyz[:, :2], areas.parts, progress)
        inside = part >= 0
        owner = np.asarray(areas.part_owner, dtype=np.int32)
        xyz, positions, polygon = xyz[inside], positions[inside], owner[part[inside]]
    if stride is None:
        return len(xyz)
    order = np.argsort(positions, kind="stable")
    order = order[(first + np.arange(len(order))) % stride == 0]
    return positions[order], xyz[order] * factors, polygon[order]


def _normal_source(reference, settings, log):
    """How the reference's normals are had: None (point-to-point), "reuse" (its own
    Morphometry attributes) or the :class:`MorphometryStep` that fits them."""
    if settings.method != "point_to_plane":
        return None
    if reference_morphometry(reference, settings.normal, log) is not None:
        return "reuse"
    log.info(
        tr("Fitting the reference's local planes (R = {size} m)").format(
            size=settings.normal.cube_half_side
        )
    )
    return MorphometryStep.of(settings.normal, reference)


@contextmanager
def _reference_pass(reference, extent, reach, normals, tiled, folder, progress):
    """A :class:`_ReferencePass` over ``reference`` (its LAS/LAZ/text copied into tiles
    once, removed at the end of the block)."""
    factors = np.asarray(reference.factors)
    cube = normals.cube_half_side if isinstance(normals, MorphometryStep) else 0.0
    tiles = _plan(extent, cube / factors[0], tiled)
    support = reach + math.sqrt(3.0) * cube  # the cube of a kept point reaches that far
    with task_reader(
        reference.cloud.source, tiles, True, folder, tiled, progress.sub(0.2, 0.25)
    ) as reader:
        yield _ReferencePass(
            reader, tiles, factors, extent.point_count, reach, support, normals, tiled, progress
        )


@dataclasses.dataclass
class _ReferencePass:
    """The reference read tile by tile around driving points for one gathering: its
    ``points``, the ``reach`` (m) gathered around a driving point's start, how far from it
    the cubes of the gathered points reach (``support``, m), the normals' source
    (:func:`_normal_source`)."""

    reader: object
    tiles: list
    factors: np.ndarray
    points: int
    reach: float
    support: float
    normals: object
    tiled: TiledSettings
    progress: object

    def _near(self, tile: Tile, starts: np.ndarray) -> np.ndarray:
        """Which ``starts`` (m) lie within :attr:`support` of ``tile``'s halo."""
        box = tile.halo.grown(self.support / self.factors[0])
        f = self.factors
        return Box(box.xmin * f[0], box.ymin * f[1], box.xmax * f[0], box.ymax * f[1]).contains(
            starts
        )

    def count(self, starts, grid: PatchGrid):
        """How many reference points lie within the reach of ``starts`` (m), and per patch
        of ``grid`` (:func:`reference_count_tile`): the patches reached (sorted) and their
        counts; nothing held but one tile per task."""
        arguments = [(tile, starts[self._near(tile, starts)]) for tile in self.tiles]
        parts = run_tasks(
            reference_count_tile,
            [(self.reader, *argument, grid, self.reach, self.factors) for argument in arguments],
            self.tiled.execution,
            self.progress.sub(0.25, 0.3),
        )
        reached = np.concatenate([part[1] for part in parts])
        patches, inverse = np.unique(reached, return_inverse=True)
        counts = np.bincount(inverse, np.concatenate([part[2] for part in parts]))
        return sum(part[0] for part in parts), patches, counts.astype(np.int64)

    def gather(self, starts) -> Gathered:
        """The reference points within the reach of ``starts`` (m), with their normals."""
        arguments = [
            (tile, starts[self._near(tile, starts)], self.reach, self.support)
            for tile in self.tiles
        ]
        parts = run_tasks(
            reference_tile,
            [(self.reader, *argument, self.normals, self.factors) for argument in arguments],
            self.tiled.execution,
            self.progress.sub(0.3, 0.5),
        )
        return Gathered.joined(parts)


def reference_count_tile(reader, tile, starts, grid, reach, factors, progress=None):
    """One task: how many reference points of ``tile``'s core lie within ``reach`` (m) of
    a point of ``starts`` (m) (as :func:`reference_tile` finds them), and per patch of
    ``grid`` how many of those its square grown by ``reach`` holds (at least those within
    reach of its own driving points): the patches reached and their counts."""
    from scipy.spatial import cKDTree

    if not len(starts):
        return 0, np.empty(0, np.int64), np.empty(0, np.int64)
    cloud = _read(reader, tile, dimensions=())[0]
    xyz = cloud.xyz[tile.in_core(cloud.xyz)] * factors
    del cloud
    distance = cKDTree(starts).query(xyz, distance_upper_bound=reach * (1 + 1e-9) + 1e-9)[0]
    near = xyz[distance <= reach, :2]
    patches, counts = np.unique(grid.around(near, reach), return_counts=True)
    return len(near), patches, counts


def reference_tile(reader, tile, starts, reach, support, normals, factors, progress=None):
    """One task: the reference points of ``tile``'s core within ``reach`` (m) of a point
    of ``starts`` (m): positions, coordinates (m) and unit normals (None point to point),
    fitted on the points within ``support`` (m) of ``starts`` (the cubes of the kept
    points) or read from the reference's attributes."""
    from scipy.spatial import cKDTree

    empty = (np.empty(0, np.int64), np.empty((0, 3)), None if normals is None else np.empty((0, 3)))
    if not len(starts):
        return empty
    reused = tuple(f"normal_{axis}" for axis in "xyz") if normals == "reuse" else ()
    cloud, positions = _read(reader, tile, True, reused)
    xyz = cloud.xyz * factors
    distance = cKDTree(starts).query(xyz, distance_upper_bound=support)[0]
    near = tile.in_core(cloud.xyz) & (distance <= reach)
    if not near.any():
        return empty
    unit = None
    if normals == "reuse":
        unit = np.column_stack([cloud.attributes[name][near] for name in reused])
    elif normals is not None:
        around = distance <= support
        attributes = normals([cloud], [xyz[around]], progress)
        unit = np.column_stack([attributes[f"normal_{axis}"] for axis in "xyz"])[near[around]]
    return positions[near], xyz[near], None if unit is None else unit.astype(float)


def write_moved_tiled(compared: Survey, matrix_file, output_path, metadata, tiled, progress):
    """Write the compared cloud moved by ``matrix_file`` (file units) into ``output_path``
    (any output format) column by column of its octree (see the module's docstring); the
    :class:`.tiled.TiledSummary` of the run."""
    path = compared.cloud.source
    extent = cloud_extent(path)
    template = empty_cloud(path)
    lo, hi = _moved_bounds(template, extent, matrix_file, output_path, tiled, progress)
    moved_extent = Extent(extent.point_count, tuple(lo), tuple(hi))
    with budget_refusal(tiled, 0.0):
        depth = grid_depth(moved_extent, 0.0, tiled.task_budget_bytes(), TILE_BYTES_PER_POINT)
    with open_tiled_writer(
        output_path,
        template,
        {},
        (lo, hi),
        crs_wkt=compared.crs_wkt,
        metadata=metadata,
        tile_depth=depth,
    ) as writer:
        grid = ColumnGrid.of(writer)
        inverse = np.linalg.inv(matrix_file)
        slack = 2.0 * max(grid.scales) + 1e-9 * float(np.max(np.abs(np.vstack([lo, hi]))))
        tiles = _moved_back(grid.tiles(0.0), inverse, lo[2], hi[2], slack)
        with temporary_folder(output_path) as folder:
            encoder = writer.encoder()
            with task_reader(path, tiles, False, folder, tiled, progress.sub(0.05, 0.1)) as reader:
                results = run_tasks(
                    moved_tile,
                    [
                        (reader, tile, matrix_file, grid, encoder, _tile_path(folder, tile))
                        for tile in tiles
                    ],
                    tiled.execution,
                    progress.sub(0.1, 0.95),
                )
            for number, result in enumerate(results):
                writer.add_encoded(result.encoded)
                progress.sub(0.95, 1.0).step((number + 1) / len(results))
    return summarise(results, grid.side / (1 << grid.depth) * compared.factors[0])


def _moved_bounds(template, extent, matrix_file, output_path, tiled, progress):
    """The (min, max) corners (file units) of the compared cloud moved by ``matrix_file``
    that its output's header is laid out on: the moved box of its header's for a LAS grid
    (the output keeps that grid); the moved points' own bounds for a text cloud (read once
    more, tile by tile), as the run in memory sets its output's grid on them (the offsets
    the floor of their minimum), so that both store the same coordinates."""
    if template._header is not None:
        moved = apply_transform(matrix_file, _corners(extent.mins, extent.maxs))
        return moved.min(axis=0), moved.max(axis=0)
    tiles = _plan(extent, 0.0, tiled)
    with temporary_folder(output_path) as folder:
        with task_reader(template.source, tiles, False, folder, tiled, progress.sub(0, 0.02)) as r:
            parts = run_tasks(
                moved_bounds_tile,
                [(r, tile, matrix_file) for tile in tiles],
                tiled.execution,
                progress.sub(0.02, 0.05),
            )
    parts = [part for part in parts if part is not None]
    return np.min([lo for lo, _ in parts], axis=0), np.max([hi for _, hi in parts], axis=0)


def moved_bounds_tile(reader, tile, matrix_file, progress=None):
    """One task: the (min, max) corners of ``tile``'s core points moved by
    ``matrix_file`` (None when it holds none)."""
    cloud = _read(reader, tile, dimensions=())[0]
    moved = apply_transform(matrix_file, cloud.xyz[tile.in_core(cloud.xyz)])
    return (moved.min(axis=0), moved.max(axis=0)) if len(moved) else None


def _moved_back(tiles: list[Tile], inverse, z_low, z_high, slack) -> list[Tile]:
    """The columns ``tiles`` of the output reading the compared points of their prisms
    moved back by ``inverse``: boxes ``slack`` file units wider than the prisms' XY boxes,
    made a grid again (a column's x range and a row's y range the widest of its boxes),
    as the readers' tile stores take them."""
    boxes = {}
    for tile in tiles:
        lo, hi = (tile.core.xmin, tile.core.ymin, z_low), (tile.core.xmax, tile.core.ymax, z_high)
        back = apply_transform(inverse, _corners(lo, hi))[:, :2]
        boxes[tile.index] = (*(back.min(axis=0) - slack), *(back.max(axis=0) + slack))
    x = {
        c: (
            min(b[0] for (k, _), b in boxes.items() if k == c),
            max(b[2] for (k, _), b in boxes.items() if k == c),
        )
        for c, _ in boxes
    }
    y = {
        r: (
            min(b[1] for (_, k), b in boxes.items() if k == r),
            max(b[3] for (_, k), b in boxes.items() if k == r),
        )
        for _, r in boxes
    }
    moved = []
    for tile in tiles:
        box = Box(x[tile.column][0], y[tile.row][0], x[tile.column][1], y[tile.row][1])
        moved.append(Tile(tile.column, tile.row, box, box, True, True))
    return moved


def moved_tile(reader, tile, matrix_file, grid, encoder, path, progress=None) -> TileResult:
    """One task: the compared points read around ``tile``, moved by ``matrix_file``, those
    whose moved, rounded position lies in the tile's column encoded for the output."""
    cloud = _read(reader, tile)[0]
    moved = apply_transform(matrix_file, cloud.xyz)
    keep = grid.holds(tile, moved)
    if not keep.any():
        return TileResult(None, 0, {})
    points = dataclasses.replace(subset(cloud, keep), xyz=np.ascontiguousarray(moved[keep]))
    del cloud, moved
    Progress.optional(progress).step(0.5)  # a cancel stops the task before it writes
    return TileResult(encoder.encode(points, {}, path), points.n, {})

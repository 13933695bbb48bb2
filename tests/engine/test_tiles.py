"""Tile plans: cores partition the points, halos are the cores grown, sizes fit the budget."""

import re

import numpy as np
import pytest

from slopechange.engine.tiles import (
    DENSITY_SAFETY,
    Box,
    Extent,
    MemoryBudgetError,
    halo_points,
    mean_density,
    plan_tiles,
)

BYTES = 200.0  # bytes per point


def uniform(n, width=300.0, height=170.0, seed=0):
    rng = np.random.default_rng(seed)
    xyz = np.column_stack(
        [rng.uniform(0, width, n) + 1000.0, rng.uniform(0, height, n) + 2000.0, rng.normal(size=n)]
    )
    return xyz, Extent(n, tuple(xyz.min(0)), tuple(xyz.max(0)))


def test_one_tile_when_the_cloud_fits():
    xyz, extent = uniform(10_000)
    (tile,) = plan_tiles(extent, halo=5.0, memory_limit_bytes=10_000 * BYTES, bytes_per_point=BYTES)
    assert tile.index == (0, 0) and tile.in_core(xyz).all()
    assert (tile.core.xmin, tile.core.ymin) == extent.mins[:2]
    assert (tile.core.xmax, tile.core.ymax) == extent.maxs[:2]
    assert tile.halo == tile.core.grown(5.0)


def test_cores_partition_the_points_and_halos_fit_the_budget():
    xyz, extent = uniform(200_000)
    halo, budget = 4.0, 30_000 * BYTES
    tiles = plan_tiles(extent, halo, budget, BYTES)
    assert len(tiles) > 12
    owners = np.sum([tile.in_core(xyz) for tile in tiles], axis=0)
    assert (owners == 1).all()  # every point in exactly one core
    sides = {round(t.core.xmax - t.core.xmin, 9) for t in tiles if not t.closed_x}
    assert len(sides) == 1  # square tiles of one side (the last column may be narrower)
    side = sides.pop()
    assert {round(t.core.ymax - t.core.ymin, 9) for t in tiles if not t.closed_y} == {side}
    assert halo_points(side, halo, mean_density(extent)) * BYTES <= budget
    columns = max(t.column for t in tiles) + 1
    assert side * (columns - 1) < extent.maxs[0] - extent.mins[0] <= side * columns + 1e-9
    for tile in tiles:
        assert tile.halo == tile.core.grown(halo)
        in_halo = tile.in_halo(xyz).sum()  # a uniform cloud: well within the safety factor
        assert in_halo * BYTES <= budget / DENSITY_SAFETY * 1.2


def test_points_on_tile_edges_belong_to_one_core():
    _, extent = uniform(200_000)
    tiles = plan_tiles(extent, 1.0, 30_000 * BYTES, BYTES)
    edges = np.array(
        [[t.core.xmin, t.core.ymin] for t in tiles] + [[t.core.xmax, t.core.ymax] for t in tiles]
    )
    owners = np.sum([tile.in_core(edges) for tile in tiles], axis=0)
    assert (owners == 1).all()
    corner = np.array([extent.maxs[:2]])
    last = [t for t in tiles if t.in_core(corner)[0]]
    assert len(last) == 1 and last[0].closed_x and last[0].closed_y


def test_too_small_budget_names_the_minimum():
    _, extent = uniform(200_000)
    halo = 3.0
    needed = halo_points(2 * halo, halo, mean_density(extent)) * BYTES / 1e9
    with pytest.raises(MemoryBudgetError) as refusal:
        plan_tiles(extent, halo, needed * 1e9 * 0.99, BYTES)
    minimum = float(re.search(r"at least ([\d.]+) GB", str(refusal.value)).group(1))
    assert needed <= minimum <= max(1.1 * needed, 0.001)  # rounded up, 2 significant digits
    tiles = plan_tiles(extent, halo, minimum * 1e9, BYTES)  # the named minimum is enough
    assert len(tiles) > 1


@pytest.mark.parametrize("halo", [0.05, 0.3, 3.0, 30.0])
def test_the_named_minimum_is_never_zero(halo):
    """Tiny tiles need a few MB: the message names that, not "0.00 GB"."""
    _, extent = uniform(200_000)
    needed = halo_points(2 * halo, halo, mean_density(extent)) * BYTES / 1e9
    with pytest.raises(MemoryBudgetError) as refusal:
        plan_tiles(extent, halo, needed * 1e9 * 0.5, BYTES)
    minimum = float(re.search(r"at least ([\d.]+) GB", str(refusal.value)).group(1))
    assert minimum >= max(needed, 0.001) and minimum <= max(1.1 * needed, 0.001)
    tiles = plan_tiles(extent, halo, minimum * 1e9, BYTES)
    assert tiles


def test_box_overlaps_and_contains():
    box = Box(0.0, 0.0, 2.0, 1.0)
    assert box.overlaps(Box(2.0, 1.0, 3.0, 3.0)) and not box.overlaps(Box(2.1, 0.0, 3.0, 1.0))
    xy = np.array([[2.0, 0.5], [0.0, 1.0], [-1e-12, 0.5]])
    assert box.contains(xy).tolist() == [True, True, False]
    assert box.contains(xy, closed_x=False).tolist() == [False, True, False]

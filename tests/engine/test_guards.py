"""A cube typed far too large is refused at once, not searched for hours."""

import time

import numpy as np
import pytest

from slopechange.engine.grid import (
    MAX_CUBE_PAIRS,
    bounds,
    build_grid,
    check_cube_size,
    check_prism_size,
    prism_scratch_rows,
    prism_search_work,
)
from slopechange.engine.morphometry import morphometry
from slopechange.engine.normal_distance import cube_average, normal_distance


@pytest.fixture(scope="module")
def dense_cloud():
    """400,000 points in a 10 m box: a cube of 10 m holds them all."""
    return np.random.default_rng(3).uniform(0, 10, (400_000, 3))


def test_a_huge_cube_is_refused_quickly(dense_cloud):
    start = time.perf_counter()
    with pytest.raises(ValueError, match="smaller neighbourhood cube half-side R"):
        morphometry(dense_cloud, 100.0)
    with pytest.raises(ValueError, match="averaging cube half-side Ra"):
        cube_average(dense_cloud, np.zeros(len(dense_cloud)), 100.0)
    with pytest.raises(ValueError, match="prism size"):
        normals = np.tile([0.0, 0.0, 1.0], (len(dense_cloud), 1))
        normal_distance(dense_cloud, dense_cloud, normals, 100.0, 5.0, 0.0)
    assert time.perf_counter() - start < 10


def test_the_estimate_lets_usual_cubes_through(dense_cloud):
    # about 400,000 × 0.5³/1000 = 50 neighbours per point: 2e7 pairs
    check_cube_size(dense_cloud, 0.25, "R")
    # a cube holding a fifth of the box in each axis: 400,000 × 0.4³ ≈ 25,600 neighbours per
    # point, 1e10 pairs, still under the limit
    assert 400_000 * 400_000 * 0.4**3 < MAX_CUBE_PAIRS
    check_cube_size(dense_cloud, 2.0, "R")


@pytest.fixture(scope="module")
def tls_plane():
    """A horizontal plane at 600 points/m² (TLS density) over 20 m × 20 m, its two grids on
    cells of r = 0.5 m, and vertical normals."""
    rng = np.random.default_rng(5)
    count = 600 * 20 * 20
    clouds = [
        np.column_stack([rng.uniform(0, 20, (count, 2)), rng.normal(0, 0.005, count)])
        for _ in range(2)
    ]
    corners = bounds(*clouds)
    grids = tuple(build_grid(cloud, 0.5, corners) for cloud in clouds)
    return clouds[0], grids, np.tile([0.0, 0.0, 1.0], (count, 1))


def test_prism_work_is_what_the_search_visits(tls_plane):
    """A vertical prism of r = 0.5 m on 0.5 m cells spans 3 × 3 columns (2.25 m²: 1,350
    points at 600 points/m²) in each cloud, whatever Za, and scans at most the columns of
    the worst-oriented prism's bounding block."""
    points, grids, normals = tls_plane
    for length in (1.0, 10.0):
        columns = prism_scratch_rows(0.5, length / 2, 0.5)
        work = prism_search_work(grids, points, normals, 0.5, length / 2)
        assert work == pytest.approx(2 * columns + 2 * 600 * 2.25, rel=0.03)


def test_a_long_thin_prism_on_a_dense_cloud_runs(tls_plane):
    """The case refused before (10 M TLS points, r = 0.5 m, Za = 10 m: the old guard counted
    a 10 m cube, about 60,000 neighbours, 6e11 pairs): about 4e10 visits, accepted."""
    points, grids, normals = tls_plane
    check_prism_size(grids, points, normals, 0.5, 5.0, queries=10_000_000)
    # absurd sizes are still refused: r = 5 m (135,000 points per prism) and r = 1 mm
    # (10⁸ cell columns per prism), each on 10 M points
    with pytest.raises(ValueError, match="prism size of r = 5 m and Za = 50 m"):
        check_prism_size(grids, points, normals, 5.0, 25.0, queries=10_000_000)
    fine = tuple(build_grid(grid.xyz, 0.001, bounds(grids[0].xyz, grids[1].xyz)) for grid in grids)
    start = time.perf_counter()
    with pytest.raises(ValueError, match="smaller prism base half-side r or length Za"):
        check_prism_size(fine, points, normals, 0.001, 5.0, queries=10_000_000)
    assert time.perf_counter() - start < 2

"""A cube typed far too large is refused at once, not searched for hours."""

import time

import numpy as np
import pytest

from slope_change_provider.engine.grid import MAX_CUBE_PAIRS, check_cube_size
from slope_change_provider.engine.morphometry import morphometry
from slope_change_provider.engine.normal_distance import cube_average, normal_distance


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

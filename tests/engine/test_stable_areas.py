"""Points in stable-area polygons, their distance statistics and the Level of Detection."""

import numpy as np
import pytest
from matplotlib.path import Path

from slopechange.engine.progress import Canceled, Progress
from slopechange.engine.stable_areas import (
    lod_from_stable_values,
    points_in_polygons,
    stable_statistics,
)


def star(center, radius, n, rng, jitter=0.4):
    """A star-shaped (non-convex) ring of n vertices around center."""
    angles = np.sort(rng.uniform(0, 2 * np.pi, n))
    radii = radius * (1 - jitter * rng.uniform(0, 1, n))
    return np.asarray(center) + np.c_[np.cos(angles), np.sin(angles)] * radii[:, None]


def expected_first_polygon(xy, polygons):
    """Reference: matplotlib's containment, even-odd over exterior and holes, first wins."""
    result = np.full(len(xy), -1)
    for i, polygon in enumerate(polygons):
        inside = Path(polygon[0]).contains_points(xy)
        for hole in polygon[1:]:
            inside &= ~Path(hole).contains_points(xy)
        result[(result < 0) & inside] = i
    return result


def test_points_in_polygons_matches_matplotlib_with_holes_and_overlaps():
    rng = np.random.default_rng(3)
    polygons = [
        [star((0, 0), 10, 40, rng), star((1, 1), 3, 12, rng, 0.2)],  # with a hole
        [star((6, 2), 8, 25, rng)],  # overlaps the first: its shared points stay 0
        [
            star((30, 30), 5, 3000, rng, 0.05),
            star((30, 30), 2, 50, rng, 0.1),
            star((33.5, 30), 0.8, 9, rng, 0.1),
        ],  # many vertices, two holes
        [star((-30, 20), 4, 6, rng)],
    ]
    xy = rng.uniform(-40, 40, (200000, 2))
    found = points_in_polygons(xy, polygons)
    assert found.dtype == np.int32
    expected = expected_first_polygon(xy, polygons)
    assert (expected >= 0).sum() > 5000 and set(np.unique(expected)) == {-1, 0, 1, 2, 3}
    np.testing.assert_array_equal(found, expected)


def test_closed_and_open_rings_agree():
    rng = np.random.default_rng(4)
    ring = star((0, 0), 5, 30, rng)
    xy = rng.uniform(-6, 6, (20000, 2))
    open_ring = points_in_polygons(xy, [[ring]])
    closed_ring = points_in_polygons(xy, [[np.vstack([ring, ring[:1]])]])
    np.testing.assert_array_equal(open_ring, closed_ring)
    np.testing.assert_array_equal(open_ring, expected_first_polygon(xy, [[ring]]))


def test_bounding_box_edges_and_empty_cases():
    triangle = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]])
    xy = np.array(
        [
            [10.0, 10.0],  # bbox corner, outside the triangle
            [10.0, 5.0],  # on the bbox edge, outside
            [5.0, 10.0],  # on the bbox edge, outside
            [0.5, 0.5],  # inside
            [4.9, 4.9],  # inside, next to the hypotenuse
            [5.1, 5.1],  # outside, next to the hypotenuse
            [-1e-9, 5.0],  # just left of the bbox
            [100.0, 100.0],  # far away
        ]
    )
    np.testing.assert_array_equal(
        points_in_polygons(xy, [[triangle]]), [-1, -1, -1, 0, 0, -1, -1, -1]
    )
    assert (points_in_polygons(xy, []) == -1).all()
    assert points_in_polygons(np.zeros((0, 2)), [[triangle]]).shape == (0,)
    degenerate = [np.array([[0.0, 0.0], [10.0, 10.0]])]
    np.testing.assert_array_equal(
        points_in_polygons(xy, [degenerate, [triangle]]), [-1, -1, -1, 1, 1, -1, -1, -1]
    )


def test_points_in_polygons_can_be_canceled():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    progress = Progress(is_canceled=lambda: True)
    with pytest.raises(Canceled):
        points_in_polygons(np.random.default_rng(0).uniform(0, 1, (100, 2)), [[square]], progress)


def numpy_statistics(values):
    valid = values[~np.isnan(values)]
    return {
        "points": values.size,
        "valid": valid.size,
        "no_data": values.size - valid.size,
        "mean": valid.mean(),
        "std": valid.std(ddof=1),
        "rmse": np.sqrt((valid**2).mean()),
        "p95_abs": np.percentile(np.abs(valid), 95),
        "median": np.median(valid),
        "min": valid.min(),
        "max": valid.max(),
    }


def test_stable_statistics_overall_and_per_polygon():
    rng = np.random.default_rng(5)
    values = rng.normal(0.05, 0.2, 5000)
    values[rng.uniform(size=values.size) < 0.1] = np.nan
    polygon_index = rng.integers(-1, 3, values.size).astype(np.int32)  # polygon 3 is empty
    stats = stable_statistics(values, polygon_index, 4)
    expected = numpy_statistics(values[polygon_index >= 0])
    for key, value in expected.items():
        assert stats["overall"][key] == pytest.approx(value, rel=1e-12), key
    assert len(stats["polygons"]) == 4
    for i in range(3):
        expected = numpy_statistics(values[polygon_index == i])
        for key, value in expected.items():
            assert stats["polygons"][i][key] == pytest.approx(value, rel=1e-12), (i, key)
    empty = stats["polygons"][3]
    assert empty["points"] == 0 and empty["valid"] == 0 and np.isnan(empty["mean"])


@pytest.mark.parametrize("correct_bias", [False, True])
def test_each_lod_method_against_numpy(correct_bias):
    rng = np.random.default_rng(6)
    values = rng.normal(0.04, 0.1, 3000)
    values[::17] = np.nan
    valid = values[~np.isnan(values)]
    std = valid.std(ddof=1)
    shifted = valid - valid.mean() if correct_bias else valid
    expected = {
        "std": std,
        "1.96std": 1.96 * std,
        "p95abs": np.percentile(np.abs(shifted), 95),
        "user": 0.25,
    }
    for method, lod in expected.items():
        result = lod_from_stable_values(values, method, user_value=0.25, correct_bias=correct_bias)
        assert result["lod"] == pytest.approx(lod, rel=1e-12), method
        assert result["mean"] == pytest.approx(valid.mean(), rel=1e-12)
        assert result["std"] == pytest.approx(std, rel=1e-12)
        assert result["rmse"] == pytest.approx(np.sqrt((valid**2).mean()), rel=1e-12)
        assert result["stable_points"] == valid.size
        assert result["bias_corrected"] is correct_bias
    biased = lod_from_stable_values(values, "p95abs", correct_bias=False)["lod"]
    unbiased = lod_from_stable_values(values, "p95abs", correct_bias=True)["lod"]
    assert unbiased < biased  # the 0.04 m offset no longer inflates the threshold


def test_lod_sigma_recovers_the_noise_of_stable_areas():
    rng = np.random.default_rng(7)
    noise = 0.13  # the San Leo LoD
    stable = rng.normal(0.0, noise, 4000)
    assert abs(lod_from_stable_values(stable, "std")["lod"] - noise) < 0.1 * noise
    assert abs(lod_from_stable_values(stable, "1.96std")["lod"] - 1.96 * noise) < 0.1 * 1.96 * noise


def test_lod_errors_are_clear():
    with pytest.raises(ValueError, match="No valid distance"):
        lod_from_stable_values(np.array([np.nan, np.nan]), "std")
    with pytest.raises(ValueError, match="No valid distance"):
        lod_from_stable_values(np.array([]), "p95abs")
    with pytest.raises(ValueError, match="positive value"):
        lod_from_stable_values(np.array([0.1, 0.2]), "user")
    with pytest.raises(ValueError, match="positive value"):
        lod_from_stable_values(np.array([0.1, 0.2]), "user", user_value=-0.1)
    with pytest.raises(ValueError, match="Unknown Level of Detection method"):
        lod_from_stable_values(np.array([0.1, 0.2]), "mad")
    with pytest.raises(ValueError, match="at least 2"):
        lod_from_stable_values(np.array([0.1, np.nan]), "std")
    assert lod_from_stable_values(None, "user", user_value=0.2)["lod"] == 0.2

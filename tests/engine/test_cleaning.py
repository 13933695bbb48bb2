"""Cleaning engine: classes, returns, exclusion areas, statistical outliers, isolated points."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from slopechange.engine.cleaning import (
    CleaningSettings,
    Reason,
    clean,
    combined_limit,
    isolated_points,
    mean_distances,
    moments,
    statistical_outliers,
)
from slopechange.engine.progress import Canceled, Progress

from .planes import ORIGIN


def rough_ground(count, seed=0, side=30.0, noise=0.01):
    """Random points on an undulating slope ``side`` m wide, with Gaussian ``noise`` (m)."""
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0.0, side, (2, count))
    z = 0.3 * x + 0.5 * np.sin(y / 3.0) + rng.normal(0.0, noise, count)
    return np.c_[x, y, z] + ORIGIN


def planted():
    """A ground cloud with disjoint planted sets: vegetation and noise classes, first of two
    returns, points in an exclusion area, far outliers (5 m above) and isolated points."""
    rng = np.random.default_rng(7)
    xyz = rough_ground(20_000)
    count = xyz.shape[0]
    order = rng.permutation(count)
    sets = dict(
        zip(
            ("vegetation", "noise", "first_of_two", "excluded", "outliers"),
            np.split(order[:1065], np.cumsum([500, 40, 300, 200])),
        )
    )
    classification = np.full(count, 2, dtype=np.uint8)
    classification[sets["vegetation"]] = 5
    classification[sets["noise"]] = 7
    return_number = np.ones(count, dtype=np.uint8)
    number_of_returns = np.ones(count, dtype=np.uint8)
    number_of_returns[sets["first_of_two"]] = 2
    exclude = np.zeros(count, dtype=bool)
    exclude[sets["excluded"]] = True
    xyz[sets["outliers"], 2] += 5.0
    return xyz, classification, (return_number, number_of_returns), exclude, sets


def test_planted_classes_returns_areas_and_outliers_are_counted_exactly():
    xyz, classification, returns, exclude, sets = planted()
    settings = CleaningSettings(
        classes=(2,), returns="last", outlier_neighbours=8, outlier_std_ratio=3.0
    )
    result = clean(xyz, settings, classification, returns, exclude)
    expected = {
        Reason.CLASSIFICATION: 540,
        Reason.RETURN: 300,
        Reason.EXCLUDED_AREA: 200,
        Reason.STATISTICAL_OUTLIER: 25,
        Reason.ISOLATED: 0,
    }
    assert result.counts == {Reason.KEPT: 20_000 - 1065, **expected}
    assert np.all(result.reason[sets["vegetation"]] == Reason.CLASSIFICATION)
    assert np.all(result.reason[sets["outliers"]] == Reason.STATISTICAL_OUTLIER)
    assert np.array_equal(result.keep, result.reason == 0)
    assert result.reason.dtype == np.uint8
    # Single returns keep the same points here; "first" keeps the first of two.
    first = clean(xyz, CleaningSettings(returns="first"), classification, returns)
    assert first.counts[Reason.RETURN] == 0
    single = clean(xyz, CleaningSettings(returns="single"), classification, returns)
    assert single.counts[Reason.RETURN] == 300


def test_a_point_carries_the_first_reason_that_removed_it():
    xyz, classification, returns, exclude, sets = planted()
    classification[sets["outliers"]] = 5  # outliers that are also vegetation
    exclude[sets["vegetation"]] = True
    settings = CleaningSettings(classes=(2,), outlier_neighbours=8, outlier_std_ratio=3.0)
    result = clean(xyz, settings, classification, returns, exclude)
    assert result.counts[Reason.CLASSIFICATION] == 565
    assert result.counts[Reason.EXCLUDED_AREA] == 200
    assert np.all(result.reason[sets["outliers"]] == Reason.CLASSIFICATION)
    # Outlier removal judges only the points the earlier filters left.
    left = np.flatnonzero(np.isin(result.reason, (Reason.KEPT, Reason.STATISTICAL_OUTLIER)))
    outliers = statistical_outliers(xyz[left], 8, 3.0)[0]
    assert np.array_equal(result.reason[left] == Reason.STATISTICAL_OUTLIER, outliers)


def test_return_modes():
    return_number = np.array([1, 1, 2, 1, 2, 3])
    number_of_returns = np.array([1, 2, 2, 3, 3, 3])
    xyz = rough_ground(6)
    kept = {
        "all": [1, 1, 1, 1, 1, 1],
        "first": [1, 1, 0, 1, 0, 0],
        "last": [1, 0, 1, 0, 0, 1],
        "single": [1, 0, 0, 0, 0, 0],
    }
    for mode, expected in kept.items():
        result = clean(
            xyz, CleaningSettings(returns=mode), None, (return_number, number_of_returns)
        )
        assert result.keep.tolist() == [bool(e) for e in expected], mode


@pytest.mark.parametrize("k, ratio", [(1, 1.0), (6, 2.0), (20, 0.5)])
def test_statistical_outliers_match_a_brute_force_reference(k, ratio):
    xyz = rough_ground(15_000, seed=k, noise=0.05)
    xyz[:30, 2] += np.linspace(0.2, 3.0, 30)
    outliers, mean, limit = statistical_outliers(xyz, k, ratio)
    distances, _ = cKDTree(xyz).query(xyz, k + 1)
    reference = distances[:, 1:].mean(axis=1)
    assert np.allclose(mean, reference, rtol=1e-12, atol=0)
    assert limit == pytest.approx(reference.mean() + ratio * reference.std(ddof=1), rel=1e-12)
    assert np.array_equal(outliers, reference > limit)
    assert 30 <= np.count_nonzero(outliers) < 0.4 * xyz.shape[0]


@pytest.mark.parametrize("n, radius", [(1, 0.1), (4, 0.3), (12, 0.5)])
def test_isolated_points_match_a_brute_force_reference(n, radius):
    xyz = rough_ground(15_000, seed=n)
    xyz[:20, 2] += 2.0  # floating points, alone
    isolated = isolated_points(xyz, n, radius)
    others = cKDTree(xyz).query_ball_point(xyz, radius, return_length=True) - 1
    assert np.array_equal(isolated, others < n)
    assert np.all(isolated[:20])


def test_planted_isolated_points_counted_exactly():
    xyz = rough_ground(20_000)
    lonely = ORIGIN + np.c_[np.arange(10) * 3.0, np.full(10, 15.0), np.full(10, 30.0)]
    pair = ORIGIN + np.array([[5.0, 5.0, 30.0], [5.0, 5.2, 30.0]])  # each has one neighbour
    xyz = np.vstack([xyz, lonely, pair])
    result = clean(xyz, CleaningSettings(isolated_neighbours=2, isolated_radius=0.5))
    assert result.counts[Reason.ISOLATED] == 12
    assert np.all(~result.keep[-12:])
    one = clean(xyz, CleaningSettings(isolated_neighbours=1, isolated_radius=0.5))
    assert one.counts[Reason.ISOLATED] == 10


@pytest.mark.parametrize(
    "settings, message",
    [
        (CleaningSettings(outlier_neighbours=0), "k of outlier removal must be a positive"),
        (CleaningSettings(outlier_neighbours=-3), "positive whole number"),
        (CleaningSettings(outlier_neighbours=2.5), "positive whole number"),
        (CleaningSettings(isolated_neighbours=0), "N of isolated points must be a positive"),
        (CleaningSettings(isolated_neighbours=3, isolated_radius=0.0), "radius"),
        (CleaningSettings(outlier_neighbours=4, outlier_std_ratio=-1.0), "multiplier"),
        (CleaningSettings(returns="second"), "Unknown returns"),
        (CleaningSettings(classes=(2,)), "needs the classification"),
        (CleaningSettings(returns="last"), "needs the return numbers"),
        (CleaningSettings(outlier_neighbours=100), "needs more than 100 points"),
    ],
)
def test_bad_settings_are_refused(settings, message):
    with pytest.raises(ValueError, match=message):
        clean(rough_ground(50), settings)


def test_masks_of_another_length_are_refused():
    with pytest.raises(ValueError, match="one classification"):
        clean(rough_ground(50), CleaningSettings(), exclude_mask=np.zeros(49, dtype=bool))


def test_no_filter_keeps_everything_and_cancel_stops():
    xyz = rough_ground(1000)
    result = clean(xyz, CleaningSettings())
    assert result.keep.all() and result.counts[Reason.KEPT] == 1000
    with pytest.raises(Canceled):
        clean(
            xyz, CleaningSettings(outlier_neighbours=4), progress=Progress(is_canceled=lambda: True)
        )


@pytest.mark.parametrize("parts", [1, 7, 300])
def test_the_limit_combined_over_parts_is_the_whole_arrays_limit(parts):
    # the tiled Clean Cloud adds its tiles' moments: the in-memory limit to ~1e-15
    rng = np.random.default_rng(parts)
    means = np.concatenate([rng.gamma(4.0, 0.05, 20_000), rng.uniform(2, 9, 40)])
    _, whole, limit = statistical_outliers(rough_ground(3000), 8, 2.5)
    pieces = np.array_split(rng.permutation(whole), parts)
    assert combined_limit([moments(p) for p in pieces], 2.5) == pytest.approx(limit, rel=1e-13)
    pieces = np.array_split(means, parts)
    expected = means.mean() + 3.0 * means.std(ddof=1)
    assert combined_limit([moments(p) for p in pieces] + [moments(means[:0])], 3.0) == (
        pytest.approx(expected, rel=1e-13)
    )
    assert combined_limit([moments(means[:1])], 3.0) == np.inf


def test_mean_distances_and_the_kth_against_a_brute_force_reference():
    xyz = rough_ground(2000, seed=4)
    mean, kth = mean_distances(xyz, 6)
    distances, _ = cKDTree(xyz).query(xyz, k=7)
    np.testing.assert_allclose(mean, distances[:, 1:].mean(axis=1), rtol=1e-12)
    np.testing.assert_allclose(kth, distances[:, 6], rtol=1e-12)
    assert mean_distances(xyz[:0], 6)[0].shape == (0,)

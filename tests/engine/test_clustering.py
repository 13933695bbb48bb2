"""Single linkage and DBSCAN on significant points against brute-force references."""

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial.distance import cdist

from slopechange.engine.clustering import (
    dbscan,
    mean_nearest_neighbour_distance,
    single_linkage,
)
from slopechange.engine.progress import Canceled, Progress


def blobs(rng, centers, n, spread):
    return np.vstack([rng.normal(c, spread, (n, 3)) for c in centers])


def partition(labels):
    """The zones as a set of frozensets of point indices (noise, -1, left out)."""
    return {frozenset(np.flatnonzero(labels == k)) for k in np.unique(labels) if k >= 0}


def brute_force_components(xyz, distance):
    close = cdist(xyz, xyz) <= distance
    rows, cols = np.nonzero(close)
    graph = coo_matrix((np.ones(rows.size), (rows, cols)), shape=(len(xyz),) * 2)
    return connected_components(graph, directed=False)[1]


def brute_force_dbscan(xyz, eps, min_neighbours):
    within = cdist(xyz, xyz) <= eps
    core = within.sum(axis=1) - 1 >= min_neighbours
    labels = np.full(len(xyz), -1)
    core_index = np.flatnonzero(core)
    labels[core_index] = brute_force_components(xyz[core_index], eps)
    to_core = cdist(xyz, xyz[core_index])
    for p in np.flatnonzero(~core):
        if (to_core[p] <= eps).any():
            labels[p] = labels[core_index[np.argmin(to_core[p])]]
    return labels


def test_mean_nearest_neighbour_distance_is_the_thesis_mean_min_dist():
    xyz = np.random.default_rng(0).uniform(0, 10, (500, 3))
    distances = cdist(xyz, xyz)
    np.fill_diagonal(distances, np.inf)
    assert mean_nearest_neighbour_distance(xyz) == pytest.approx(distances.min(axis=1).mean())
    assert np.isnan(mean_nearest_neighbour_distance(xyz[:1]))


@pytest.mark.parametrize("seed, link", [(1, 0.3), (2, 0.7), (3, 1.5), (4, 0.05)])
def test_single_linkage_equals_connected_components_of_the_link_graph(seed, link):
    rng = np.random.default_rng(seed)
    xyz = np.vstack(
        [blobs(rng, rng.uniform(0, 12, (6, 3)), 150, 0.5), rng.uniform(0, 12, (300, 3))]
    )
    labels = single_linkage(xyz, link)
    assert labels.dtype == np.int32
    assert partition(labels) == partition(brute_force_components(xyz, link))
    assert set(np.unique(labels)) == set(range(labels.max() + 1))
    sizes = np.bincount(labels)
    assert (np.diff(sizes) <= 0).all()  # zone 0 is the largest


def test_chain_gaps_just_below_and_above_the_link_distance():
    # points on a skew line: gaps of 0.99 link join, one gap of 1.01 link splits
    direction = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    gaps = np.r_[np.full(20, 0.99), 1.01, np.full(20, 0.99)]
    xyz = 3.7 + np.cumsum(np.r_[0.0, gaps])[:, None] * direction
    labels = single_linkage(xyz, 1.0)
    assert partition(labels) == {frozenset(range(21)), frozenset(range(21, 42))}


def test_two_blobs_merge_when_closer_than_the_link_distance_and_split_otherwise():
    rng = np.random.default_rng(5)
    grid = np.stack(np.meshgrid(np.arange(-1, 1, 0.05), np.arange(-1, 1, 0.05)), -1)
    disc = grid.reshape(-1, 2) + rng.uniform(-0.01, 0.01, (grid.size // 2, 2))
    disc = disc[np.hypot(*disc.T) < 1]
    left = np.c_[disc, rng.normal(0, 0.01, len(disc))]
    link = 3 * mean_nearest_neighbour_distance(left)
    for gap, zones in ((0.5 * link, 1), (2.0 * link, 2)):
        right = left + [left[:, 0].max() - left[:, 0].min(), 0.0, 0.0]
        right[:, 0] += gap - cdist(left, right).min()  # shift until the nearest pair is gap apart
        labels = single_linkage(np.vstack([left, right]), link)
        assert labels.max() + 1 == zones, gap
        assert len(set(labels[: len(left)])) == 1


def test_labels_do_not_depend_on_point_order():
    rng = np.random.default_rng(6)
    xyz = np.vstack([blobs(rng, rng.uniform(0, 8, (5, 3)), 200, 0.4), rng.uniform(0, 8, (200, 3))])
    for cluster in (lambda p: single_linkage(p, 0.35), lambda p: dbscan(p, 0.5, 4)):
        labels = cluster(xyz)
        permutation = rng.permutation(len(xyz))
        shuffled = cluster(xyz[permutation])
        np.testing.assert_array_equal(shuffled, labels[permutation])


@pytest.mark.parametrize("seed, eps, min_neighbours", [(7, 0.4, 5), (8, 0.8, 10), (9, 0.3, 1)])
def test_dbscan_equals_brute_force(seed, eps, min_neighbours):
    rng = np.random.default_rng(seed)
    xyz = np.vstack(
        [blobs(rng, rng.uniform(0, 10, (5, 3)), 200, 0.5), rng.uniform(0, 10, (300, 3))]
    )
    labels = dbscan(xyz, eps, min_neighbours)
    expected = brute_force_dbscan(xyz, eps, min_neighbours)
    np.testing.assert_array_equal(labels < 0, expected < 0)
    assert partition(labels) == partition(expected)


def test_dbscan_leaves_isolated_points_out():
    rng = np.random.default_rng(10)
    blob = blobs(rng, [[0, 0, 0]], 500, 0.3)
    isolated = np.array([[5.0, 5.0, 5.0], [-5.0, 4.0, 0.0], [5.0, -5.0, 1.0]])
    labels = dbscan(np.vstack([blob, isolated]), 0.3, 5)
    assert (labels[-3:] == -1).all()
    assert (labels[:-3] >= 0).mean() > 0.95
    linked = single_linkage(np.vstack([blob, isolated]), 0.3)
    assert len(set(linked[-3:])) == 3  # linkage keeps them, each a zone of its own


def test_bad_distances_and_cancel():
    xyz = np.random.default_rng(11).uniform(0, 1, (50, 3))
    with pytest.raises(ValueError, match="link distance must be a positive"):
        single_linkage(xyz, 0.0)
    with pytest.raises(ValueError, match="eps"):
        dbscan(xyz, -1.0, 5)
    with pytest.raises(ValueError, match="NaN"):
        single_linkage(np.r_[xyz, [[np.nan, 0, 0]]], 0.1)
    assert single_linkage(np.zeros((0, 3)), 1.0).shape == (0,)
    with pytest.raises(Canceled):
        single_linkage(xyz, 0.2, Progress(is_canceled=lambda: True))


def test_whole_zone_factor_keeps_random_discs_whole():
    """Randomly sampled discs of 1,000 points: F = WHOLE_ZONE_FACTOR (4.3) leaves 95 % of them
    one cluster, F = 2 (the percolation regime) breaks every one into fragments."""
    from slopechange.engine.zones import WHOLE_ZONE_FACTOR

    rng = np.random.default_rng(13)
    whole = {2.0: 0, WHOLE_ZONE_FACTOR: 0}
    trials = 60
    for _ in range(trials):
        radius, angle = np.sqrt(rng.uniform(0, 1, 1000)), rng.uniform(0, 2 * np.pi, 1000)
        x, y = radius * np.cos(angle), radius * np.sin(angle)
        xyz = np.column_stack([x, y, 0.8 * x])  # a plane dipping 39°
        spacing = mean_nearest_neighbour_distance(xyz)
        for factor in whole:
            whole[factor] += single_linkage(xyz, factor * spacing).max() == 0
    assert whole[WHOLE_ZONE_FACTOR] >= 0.95 * trials
    assert whole[2.0] == 0

"""The farther lookup of tiled Clean Cloud searches only the points that may lie within
reach of its queries: every point within reach is kept (brute force), far points go."""

import numpy as np

from slopechange.workflow.tiled_cleaning import _within_reach


def test_points_within_reach_of_a_query_are_all_kept_and_far_ones_dropped():
    rng = np.random.default_rng(3)
    points = rng.uniform(-50, 150, (20_000, 2))
    queries = rng.uniform(0, 100, (40, 2))
    reach = 2.5
    kept = _within_reach(points, queries, reach)
    nearest = np.min(np.linalg.norm(points[:, None, :] - queries[None], axis=2), axis=1)
    assert kept[nearest <= reach].all()
    # kept points lie in the 3 x 3 cells around a query: no farther than 2 √2 cells
    assert (nearest[kept] <= 2 * np.sqrt(2) * reach + 1e-9).all()
    assert kept.sum() < 0.1 * len(points)

"""Measure the factor F at which Cluster Zones' single linkage keeps a zone whole.

Uniformly (randomly) sampled discs of N points on a plane: for each disc, the smallest
link distance that joins all points into one cluster is the longest edge of their
Euclidean minimum spanning tree; divided by the mean nearest-neighbour distance (the
engine's own, ``mean_nearest_neighbour_distance``) it is the smallest F giving one cluster.
Printed per N: the F at which the disc is one cluster with probability ≥ 95 % (the 95th
percentile over the trials), and the F at which 99 % of its points are in one cluster with
probability ≥ 95 %. One disc per N is checked with the engine's ``single_linkage`` itself
(one cluster just above the F found, several just below). The figures are those of the
help and the README.

    PYTHONPATH=. .venv/bin/python scripts/measure_linkage_threshold.py
"""

import os
import sys

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import minimum_spanning_tree
from scipy.spatial import Delaunay

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from slopechange.engine.clustering import (  # noqa: E402
    mean_nearest_neighbour_distance,
    single_linkage,
)

TRIALS = 200


def disc(n, rng):
    """``n`` points uniform in a unit disc, on a plane dipping 40° (z from x)."""
    radius = np.sqrt(rng.uniform(0, 1, n))
    angle = rng.uniform(0, 2 * np.pi, n)
    x, y = radius * np.cos(angle), radius * np.sin(angle)
    return np.column_stack([x, y, np.tan(np.radians(40)) * x])


def spanning_tree_edges(xyz):
    """Lengths of the Euclidean minimum spanning tree's edges (on the plane) and their
    end points."""
    flat = np.column_stack([xyz[:, 0] / np.cos(np.radians(40)), xyz[:, 1]])
    simplices = Delaunay(flat).simplices
    a = np.concatenate([simplices[:, 0], simplices[:, 1], simplices[:, 2]])
    b = np.concatenate([simplices[:, 1], simplices[:, 2], simplices[:, 0]])
    length = np.linalg.norm(xyz[a] - xyz[b], axis=1)
    tree = minimum_spanning_tree(coo_matrix((length, (a, b)), shape=(len(xyz),) * 2)).tocoo()
    order = np.argsort(tree.data)
    return tree.data[order], tree.row[order], tree.col[order]


def largest_share_link(lengths, rows, cols, n, share):
    """Smallest link distance at which one cluster holds ``share`` of the n points."""
    parent = np.arange(n)
    size = np.ones(n, dtype=np.int64)

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for length, a, b in zip(lengths, rows, cols):
        a, b = find(a), find(b)
        if size[a] < size[b]:
            a, b = b, a
        parent[b] = a
        size[a] += size[b]
        if size[a] >= share * n:
            return length
    return lengths[-1]


def main():
    rng = np.random.default_rng(20261216)
    for n in (200, 1000, 5000, 20000):
        whole, most = [], []
        for trial in range(TRIALS if n <= 5000 else TRIALS // 4):
            xyz = disc(n, rng)
            spacing = mean_nearest_neighbour_distance(xyz)
            lengths, rows, cols = spanning_tree_edges(xyz)
            whole.append(lengths[-1] / spacing)
            most.append(largest_share_link(lengths, rows, cols, n, 0.99) / spacing)
            if trial == 0:
                above = single_linkage(xyz, lengths[-1] * (1 + 1e-9))
                below = single_linkage(xyz, lengths[-1] * (1 - 1e-9))
                assert above.max() == 0 and below.max() >= 1, "engine disagrees"
        print(
            f"N = {n:>6,}: one cluster with P ≥ 95 % at F = {np.percentile(whole, 95):.2f} "
            f"(median {np.median(whole):.2f}); 99 % of the points in one cluster with "
            f"P ≥ 95 % at F = {np.percentile(most, 95):.2f} (median {np.median(most):.2f})"
        )


if __name__ == "__main__":
    main()

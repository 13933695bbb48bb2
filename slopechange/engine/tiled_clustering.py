"""Cluster analysis (thesis 4.3.1) tile by tile, free of I/O: the pieces a tiled Cluster
Zones run combines into exactly the zones of :func:`.zones.cluster_zones`.

- Mean nearest-neighbour distance: each tile finds the nearest other point of each of its
  core points among the points of its halo box; the result is certain when it is no farther
  than the box's border (:func:`nearest_in_box`), otherwise the tile looks farther.
- Clusters: each tile clusters the points of its halo box. Single linkage needs a halo of
  one link distance: every link has an end in some tile's core and its other end in that
  tile's halo, so the union of the tiles' clusters over the points two tiles share is the
  whole-cloud clustering. DBSCAN needs a halo of 2·eps: a point's neighbour count is then
  complete within eps of the core (every core–core link with an end in the core is seen,
  with both ends' status right, and every core point's border points find their nearest
  core); clusters are joined only through points that are core points in both tiles (a
  count is never too high, so a tile's core point is a true core point), never through
  border points, which join the zone their owner tile finds for them.
- Zones are numbered as :func:`.clustering._canonical_labels` numbers them: by descending
  size, ties by the smallest point in (x, y, z, position in the file) order.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from .clustering import dbscan, single_linkage
from .tiles import Box

#: relative widening of a radius for a first, exact-enough count by the k-d tree
_RADIUS_SLACK = 1e-7


def nearest_in_box(xyz_m, query, box_margin_m) -> tuple[np.ndarray, np.ndarray]:
    """Distance (m) from each point ``query`` (indices into ``xyz_m``) to its nearest other
    point of ``xyz_m`` (inf when it has none), and whether it is certain: no point outside
    the box, farther than ``box_margin_m`` (m, per query point) in XY, can be nearer."""
    query = np.asarray(query, dtype=np.int64)
    if xyz_m.shape[0] < 2 or query.size == 0:
        distances = np.full(query.size, np.inf)
    else:
        distances = cKDTree(xyz_m).query(xyz_m[query], k=2, workers=1)[0][:, 1]
    return distances, distances <= box_margin_m


def box_margin_m(xy, box: Box, metres_per_unit: float, whole: Box) -> np.ndarray:
    """XY distance (m) from each point to the border of ``box`` (file units); infinite
    when the box holds the cloud's whole extent ``whole``."""
    if box.xmin <= whole.xmin and box.ymin <= whole.ymin and box.xmax >= whole.xmax:
        if box.ymax >= whole.ymax:
            return np.full(len(xy), np.inf)
    sides = np.minimum(
        np.minimum(xy[:, 0] - box.xmin, box.xmax - xy[:, 0]),
        np.minimum(xy[:, 1] - box.ymin, box.ymax - xy[:, 1]),
    )
    return sides * metres_per_unit


def tile_labels(xyz_m, method: str, link_m: float, min_neighbours: int) -> np.ndarray:
    """Cluster label of each point of a tile's halo box (-1: DBSCAN noise), as
    :func:`.zones.cluster_zones` clusters one sign's points; one cluster when the link
    distance is not positive (one point, or all points at one place)."""
    if not link_m > 0:
        return np.zeros(len(xyz_m), dtype=np.int32)
    if method == "linkage":
        return single_linkage(xyz_m, link_m)
    return dbscan(xyz_m, link_m, min_neighbours)


def core_points(xyz_m, candidates, eps_m: float, min_neighbours: int) -> np.ndarray:
    """Whether each point ``candidates`` (indices) has at least ``min_neighbours`` other
    points of ``xyz_m`` within ``eps_m`` (m), with the squared-distance test of
    :func:`.clustering.dbscan` (dx² + dy² + dz² ≤ eps²)."""
    candidates = np.asarray(candidates, dtype=np.int64)
    if candidates.size == 0:
        return np.zeros(0, dtype=bool)
    tree = cKDTree(xyz_m)
    query = xyz_m[candidates]
    low = tree.query_ball_point(query, eps_m * (1 - _RADIUS_SLACK), return_length=True) - 1
    high = tree.query_ball_point(query, eps_m * (1 + _RADIUS_SLACK), return_length=True) - 1
    core = low >= min_neighbours
    for k in np.flatnonzero(~core & (high >= min_neighbours)):  # rare: a count on the edge
        near = np.asarray(tree.query_ball_point(query[k], eps_m * (1 + _RADIUS_SLACK)))
        d = xyz_m[near] - query[k]
        within = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1] + d[:, 2] * d[:, 2] <= eps_m * eps_m
        core[k] = int(within.sum()) - 1 >= min_neighbours
    return core


@dataclass
class LocalClusters:
    """The clusters of one sign in one tile: points of its core per label, and per label
    the smallest core point as (x, y, z) in metres and its position in the file (rows of
    labels without core point are NaN / -1)."""

    counts: np.ndarray
    first_xyz: np.ndarray
    first_position: np.ndarray


def local_clusters(labels, xyz_m, positions, owned) -> LocalClusters:
    """Summary of a tile's labels (-1 ignored) over its ``owned`` (core) points."""
    n = int(labels.max(initial=-1)) + 1
    keep = owned & (labels >= 0)
    counts = np.bincount(labels[keep], minlength=n).astype(np.int64)
    first_xyz = np.full((n, 3), np.nan)
    first_position = np.full(n, -1, dtype=np.int64)
    member = np.flatnonzero(keep)
    if member.size:
        p = xyz_m[member]
        order = np.lexsort((positions[member], p[:, 2], p[:, 1], p[:, 0], labels[member]))
        first = order[np.r_[True, np.diff(labels[member][order]) != 0]]
        first_xyz[labels[member][first]] = p[first]
        first_position[labels[member][first]] = positions[member][first]
    return LocalClusters(counts, first_xyz, first_position)


def merge_clusters(tables: list[LocalClusters], links, joined: bool, min_zone_points: int):
    """Zone rank of every cluster of every tile (one sign), from the tiles' ``tables`` and
    ``links`` (pairs of cluster numbers, counting the clusters tile after tile, that share a
    point): -1 for clusters below ``min_zone_points``; ranks 0..k-1 in the order of
    :func:`.clustering._canonical_labels`. With ``joined`` every cluster is one (a link
    distance that is not positive). Also returns the number of clusters dropped."""
    counts = np.concatenate([t.counts for t in tables] or [np.zeros(0, np.int64)])
    n = counts.size
    if n == 0:
        return np.zeros(0, dtype=np.int64), 0
    if joined:
        component = np.zeros(n, dtype=np.int64)
    else:
        pairs = np.asarray(links, dtype=np.int64).reshape(-1, 2)
        graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
        component = connected_components(graph, directed=False)[1].astype(np.int64)
    first_xyz = np.concatenate([t.first_xyz for t in tables])
    first_position = np.concatenate([t.first_position for t in tables])
    m = int(component.max()) + 1
    sizes = np.bincount(component, weights=counts, minlength=m).astype(np.int64)
    owned = np.flatnonzero(counts > 0)
    order = np.lexsort(
        (
            first_position[owned],
            first_xyz[owned, 2],
            first_xyz[owned, 1],
            first_xyz[owned, 0],
            component[owned],
        )
    )
    smallest = owned[order[np.r_[True, np.diff(component[owned][order]) != 0]]]
    comps = component[smallest]  # every component, once, with its smallest point
    rank = np.lexsort(
        (
            first_position[smallest],
            first_xyz[smallest, 2],
            first_xyz[smallest, 1],
            first_xyz[smallest, 0],
            -sizes[comps],
        )
    )
    kept = sizes[comps[rank]] >= min_zone_points
    zone_of_component = np.full(m, -1, dtype=np.int64)
    zone_of_component[comps[rank[kept]]] = np.arange(int(kept.sum()))
    return zone_of_component[component], int((~kept).sum())

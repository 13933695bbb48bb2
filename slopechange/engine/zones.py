"""Change zones: plane, hull, area and attributes of each cluster (thesis 4.3.2).

Each zone's points are shifted to their centroid and rotated into their own best-fit
plane (SVD, eqs 14–17), so x', y' lie in the plane; the hull of the zone is taken in that
plane (convex, eq 18, or concave) and its area is the sum of the Heron areas (eq 19) of the
triangles covering it. The area is therefore the true surface area on a cliff, not its map
projection. The hull ring is mapped back to map coordinates on the zone plane.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import ConvexHull, Delaunay, QhullError

from ..i18n import tr, translatable
from .clustering import dbscan, mean_nearest_neighbour_distance, single_linkage
from .orientation import azimuth_slope, face_towards
from .progress import Progress

HULLS = ("convex", "concave")
CLUSTER_METHODS = ("linkage", "dbscan")
SIGNS = (-1, 1)
#: F below which single linkage breaks a randomly sampled zone into fragments: a disc of
#: 200–20,000 uniformly sampled points is one cluster with probability ≥ 95 % from
#: F = 4.0–4.3 (scripts/measure_linkage_threshold.py; the percolation threshold of an
#: unbounded sample, ~2.4, is not enough). The thesis used F = 12.8–13.
WHOLE_ZONE_FACTOR = 4.3
#: share of each sign's progress: spacing, clustering, zones
_SIGN_STAGES = ((0.0, 0.3), (0.3, 0.8), (0.8, 1.0))
_COLLINEAR = translatable("collinear or coincident points")  # translated where shown


@dataclass
class Zone:
    """One change zone; lengths in m, areas in m², volume in m³, angles in degrees."""

    zone_id: int
    sign: int
    n_points: int
    ring: np.ndarray
    area_m2: float
    map_area_m2: float
    centroid: np.ndarray
    normal: np.ndarray
    azimuth: float
    slope: float
    mean_dist: float
    min_dist: float
    max_dist: float
    mean_dx: float
    mean_dy: float
    mean_dz: float
    volume_m3: float
    mean_roughness: float
    mean_density: float
    member_index: np.ndarray


@dataclass
class ClusterResult:
    """Outcome of :func:`cluster_zones`; per-sign figures are dicts keyed by sign, -1 and 1."""

    point_zone_id: np.ndarray
    zones: list[Zone] = field(default_factory=list)
    dropped_small: dict = field(default_factory=dict)
    degenerate: list[dict] = field(default_factory=list)
    link_distance: dict = field(default_factory=dict)
    n_significant: dict = field(default_factory=dict)


def plane_frame(points):
    """Best-fit plane of points (thesis eqs 14–17): centroid, upward unit normal (smallest
    singular vector of the centred points), and in-plane axes u (strike, horizontal) and
    v = normal × u (up-dip), i.e. the frame of the rotations about z and about x'."""
    points = np.asarray(points, dtype=np.float64)
    centroid = points.mean(axis=0)
    _, _, vt = np.linalg.svd(points - centroid, full_matrices=False)
    normal = vt[-1] / np.linalg.norm(vt[-1])
    nx, ny, nz = normal
    if nz < 0 or (nz == 0 and (ny < 0 or (ny == 0 and nx < 0))):
        normal = -normal
    axis_u = np.array([-normal[1], normal[0], 0.0])
    if np.linalg.norm(axis_u) < 1e-9:  # horizontal plane: strike is free, take east
        axis_u = np.array([1.0, 0.0, 0.0]) - normal[0] * normal
    axis_u /= np.linalg.norm(axis_u)
    axis_v = np.cross(normal, axis_u)
    return centroid, normal, axis_u, axis_v


def convex_hull_2d(points2d) -> np.ndarray:
    """Indices of the convex hull vertices (eq 18), counter-clockwise, ring not closed
    (scipy / Qhull, O(n log n)); empty for fewer than 3 points or collinear points."""
    points2d = np.asarray(points2d, dtype=np.float64)
    if points2d.shape[0] < 3:
        return np.zeros(0, dtype=np.int64)
    try:
        return ConvexHull(points2d).vertices.astype(np.int64)
    except QhullError:
        return np.zeros(0, dtype=np.int64)


def triangulated_area(points2d, triangles) -> float:
    """Sum (m²) of the Heron areas (thesis eq 19) of the triangles (t, 3) of point indices,
    in the numerically stable ordering of the side lengths a ≥ b ≥ c."""
    points2d = np.asarray(points2d, dtype=np.float64)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    corners = points2d[triangles]
    sides = np.stack(
        [
            np.linalg.norm(corners[:, 1] - corners[:, 2], axis=1),
            np.linalg.norm(corners[:, 2] - corners[:, 0], axis=1),
            np.linalg.norm(corners[:, 0] - corners[:, 1], axis=1),
        ],
        axis=1,
    )
    sides.sort(axis=1)
    c, b, a = sides[:, 0], sides[:, 1], sides[:, 2]
    product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c))
    return float(0.25 * np.sqrt(np.maximum(product, 0.0)).sum())


def concave_hull_2d(points2d, ratio):
    """Concave hull of 2D points by edge-length ratio (as GEOS/JTS ConcaveHull): the
    Delaunay triangulation is peeled from its border, longest edges first, removing a border
    triangle while its longest edge exceeds min_edge + ratio × (max_edge − min_edge) and the
    polygon stays a single simple one. Returns (ring indices counter-clockwise, not closed;
    the kept Delaunay triangles (t, 3)) — the area is their Heron sum. Ratio 1 → convex."""
    points2d = np.asarray(points2d, dtype=np.float64)
    tri = Delaunay(points2d)
    simplices = tri.simplices.copy()
    neighbours = tri.neighbors.copy()
    corners = points2d[simplices]
    turn = (corners[:, 1, 0] - corners[:, 0, 0]) * (corners[:, 2, 1] - corners[:, 0, 1]) - (
        corners[:, 1, 1] - corners[:, 0, 1]
    ) * (corners[:, 2, 0] - corners[:, 0, 0])
    clockwise = turn < 0
    simplices[clockwise] = simplices[clockwise][:, [0, 2, 1]]
    neighbours[clockwise] = neighbours[clockwise][:, [0, 2, 1]]
    # edge i of a triangle is opposite its vertex i, from vertex i+1 to vertex i+2
    tail = simplices[:, [1, 2, 0]]
    head = simplices[:, [2, 0, 1]]
    lengths = np.linalg.norm(points2d[tail] - points2d[head], axis=2)
    longest = lengths.max(axis=1)
    if ratio >= 1.0:
        threshold = np.inf
    else:
        threshold = lengths.min() + max(ratio, 0.0) * (lengths.max() - lengths.min())
    alive = np.ones(len(simplices), dtype=bool)
    on_border = np.zeros(len(points2d), dtype=bool)
    outer = neighbours < 0
    on_border[tail[outer]] = True
    heap = [(-longest[t], t) for t in np.flatnonzero(outer.any(axis=1))]
    heapq.heapify(heap)
    while heap:
        _, t = heapq.heappop(heap)
        if longest[t] <= threshold:
            break
        adjacent = neighbours[t]
        inner = (adjacent >= 0) & alive[np.maximum(adjacent, 0)]
        if not alive[t] or inner.sum() != 2:
            continue  # interior, or removing it would drop a vertex
        opposite = simplices[t, np.flatnonzero(~inner)[0]]
        if on_border[opposite]:
            continue  # removing it would pinch the polygon into two
        alive[t] = False
        on_border[opposite] = True
        for a in adjacent[inner]:
            heapq.heappush(heap, (-longest[a], a))
    kept = np.flatnonzero(alive)
    adjacent = neighbours[kept]
    border = (adjacent < 0) | ~alive[np.maximum(adjacent, 0)]
    following = np.full(len(points2d), -1, dtype=np.int64)
    following[tail[kept][border]] = head[kept][border]
    start = int(tail[kept][border].min())
    ring = [start]
    while following[ring[-1]] != start and len(ring) <= len(points2d):
        ring.append(int(following[ring[-1]]))
    return np.asarray(ring, dtype=np.int64), simplices[kept]


def _shoelace(ring: np.ndarray) -> float:
    """Area (m²) of a closed 2D ring by the shoelace formula."""
    x, y = ring[:, 0], ring[:, 1]
    return float(0.5 * abs(np.dot(x[:-1], y[1:]) - np.dot(x[1:], y[:-1])))


def _mean_or_nan(values) -> float:
    if values is None:
        return float("nan")
    values = np.asarray(values, dtype=np.float64)
    values = values[np.isfinite(values)]
    return float(values.mean()) if values.size else float("nan")


def _facing(components, distance, members):
    """Mean oriented (sensor-side) normal of the zone's points, from the distance components
    d·n (x, y, z) and d; None without components."""
    if components is None:
        return None
    parts = np.asarray(components, dtype=np.float64)[members] * np.sign(distance)[:, None]
    parts = parts[np.isfinite(parts).all(axis=1)]
    return parts.mean(axis=0) if parts.size else None


def _subset(values, index):
    return None if values is None else np.asarray(values)[index]


def _degenerate(sign, label, members, points, reason) -> dict:
    return {
        "sign": int(sign),
        "label": int(label),
        "n_points": int(members.size),
        "centroid": points.mean(axis=0) if members.size else np.full(3, np.nan),
        "reason": reason,
        "member_index": members,
    }


def _zone_hull(local: np.ndarray, hull: str, concave_ratio: float):
    """Hull ring (indices) and covering triangles of a zone in its plane, or a reason."""
    convex = convex_hull_2d(local)
    if convex.size < 3:
        return None, None, _COLLINEAR
    if hull == "concave":
        try:
            return (*concave_hull_2d(local, concave_ratio), None)
        except QhullError:
            return None, None, _COLLINEAR
    fan = np.stack([np.full(convex.size - 2, convex[0]), convex[1:-1], convex[2:]], axis=1)
    return convex, fan, None


def describe_zones(
    xyz,
    labels,
    sign,
    distance,
    components=None,
    roughness=None,
    density=None,
    hull="convex",
    concave_ratio=0.3,
    first_zone_id=1,
    progress=None,
):
    """Zones (thesis 4.3.2) of the points with label ≥ 0, numbered from ``first_zone_id``
    in label order, and the degenerate clusters (< 3 points, collinear, zero area) as dicts
    (sign, label, n_points, centroid, reason, member_index) instead of broken geometry.

    ``distance`` (m) along the normal, ``components`` (n, 3) its x, y, z parts, roughness (m)
    and density (points/m³) are averaged per zone; member_index refers to ``xyz``.
    """
    if hull not in HULLS:
        raise ValueError(f"Unknown hull {hull!r}; use one of {', '.join(HULLS)}.")
    progress = Progress.optional(progress)
    xyz = np.asarray(xyz, dtype=np.float64)
    labels = np.asarray(labels)
    distance = np.asarray(distance, dtype=np.float64)
    members_all = np.flatnonzero(labels >= 0)
    groups = members_all[np.argsort(labels[members_all], kind="stable")]
    counts = np.bincount(labels[members_all]) if members_all.size else np.zeros(0, np.int64)
    zones, degenerate = [], []
    for label, members in enumerate(np.split(groups, np.cumsum(counts)[:-1])):
        progress.step(label / max(len(counts), 1))
        if members.size == 0:
            continue
        points = xyz[members]
        if members.size < 3:
            degenerate.append(_degenerate(sign, label, members, points, "fewer than 3 points"))
            continue
        centroid, normal, axis_u, axis_v = plane_frame(points)
        local = (points - centroid) @ np.stack([axis_u, axis_v], axis=1)
        ring, triangles, reason = _zone_hull(local, hull, concave_ratio)
        if reason is None:
            closed = local[np.r_[ring, ring[:1]]]
            extent = float(np.ptp(local, axis=0).max())
            # Heron is blind below ~1e-8 × extent² on slivers: decide flatness by shoelace
            if _shoelace(closed) <= 1e-9 * extent * extent:
                reason = _COLLINEAR
        if reason:
            degenerate.append(_degenerate(sign, label, members, points, reason))
            continue
        area = triangulated_area(local, triangles)
        offsets = np.outer(closed[:, 0], axis_u) + np.outer(closed[:, 1], axis_v)
        d = distance[members]
        mean_dist = _mean_or_nan(d)
        dxyz = np.full(3, np.nan)
        if components is not None:
            dxyz = np.array([_mean_or_nan(np.asarray(components)[members, i]) for i in range(3)])
        azimuth, slope = azimuth_slope(face_towards(normal, _facing(components, d, members))[None])
        zones.append(
            Zone(
                zone_id=first_zone_id + len(zones),
                sign=int(sign),
                n_points=int(members.size),
                ring=centroid + offsets,
                area_m2=area,
                map_area_m2=_shoelace(offsets),
                centroid=centroid,
                normal=normal,
                azimuth=float(azimuth[0]),
                slope=float(slope[0]),
                mean_dist=mean_dist,
                min_dist=float(np.nanmin(d)),
                max_dist=float(np.nanmax(d)),
                mean_dx=float(dxyz[0]),
                mean_dy=float(dxyz[1]),
                mean_dz=float(dxyz[2]),
                volume_m3=area * mean_dist,
                mean_roughness=_mean_or_nan(_subset(roughness, members)),
                mean_density=_mean_or_nan(_subset(density, members)),
                member_index=members,
            )
        )
    return zones, degenerate


def check_zone_settings(lod, factor, method, hull) -> None:
    """Raise ValueError for a LoD (m) or factor that is not positive, an unknown method
    or hull (the refusals of :func:`cluster_zones`, also of its tiled run)."""
    if not np.isfinite(lod) or lod <= 0:
        raise ValueError(
            tr("The Level of Detection must be a positive distance in metres (got {lod}).").format(
                lod=lod
            )
        )
    if not np.isfinite(factor) or factor <= 0:
        raise ValueError(
            tr(
                "The multiplication factor F of the mean point spacing must be positive (got "
                "{factor})."
            ).format(factor=factor)
        )
    if method not in CLUSTER_METHODS:
        raise ValueError(
            f"Unknown clustering method {method!r}; use one of {', '.join(CLUSTER_METHODS)}."
        )
    if hull not in HULLS:
        raise ValueError(f"Unknown hull {hull!r}; use one of {', '.join(HULLS)}.")


def cluster_zones(
    xyz,
    values,
    lod,
    method="linkage",
    factor=10.0,
    min_neighbours=5,
    min_zone_points=10,
    hull="convex",
    concave_ratio=0.3,
    components=None,
    roughness=None,
    density=None,
    progress=None,
) -> ClusterResult:
    """Routine 2 of the thesis (4.3): significant points |d| > LoD (m), negative and
    positive sets clustered apart with link distance (or DBSCAN eps) = ``factor`` × their
    mean nearest-neighbour distance, clusters below ``min_zone_points`` dropped, the others
    described as zones numbered 1..k, negative zones first. ``point_zone_id`` is 0 outside
    every zone. Raises ValueError for a LoD or factor that is not positive; a LoD above
    every |d| gives no zone."""
    check_zone_settings(lod, factor, method, hull)
    progress = Progress.optional(progress)
    xyz = np.asarray(xyz, dtype=np.float64)
    values = np.asarray(values, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        significant = np.abs(values) > lod
    result = ClusterResult(point_zone_id=np.zeros(values.shape[0], dtype=np.int32))
    for part, sign in enumerate(SIGNS):
        index = np.flatnonzero(significant & (sign * values > 0))
        points = xyz[index]
        spacing_progress, cluster_progress, zone_progress = (
            progress.sub((part + a) / 2, (part + b) / 2) for a, b in _SIGN_STAGES
        )
        link = (
            factor * mean_nearest_neighbour_distance(points, spacing_progress)
            if index.size > 1
            else np.nan
        )
        result.n_significant[sign] = int(index.size)
        result.link_distance[sign] = float(link)
        if not link > 0:  # one point, or all points coincident: a single cluster
            labels = np.zeros(index.size, dtype=np.int32)
        elif method == "linkage":
            labels = single_linkage(points, link, cluster_progress)
        else:
            labels = dbscan(points, link, min_neighbours, cluster_progress)
        sizes = np.bincount(labels[labels >= 0], minlength=1)
        small = sizes < min_zone_points
        result.dropped_small[sign] = int(np.count_nonzero(small[sizes > 0]))
        kept_id = np.where(small, -1, np.cumsum(~small) - 1)
        labels = np.where(labels >= 0, kept_id[np.maximum(labels, 0)], -1)
        zones, degenerate = describe_zones(
            points,
            labels,
            sign,
            values[index],
            _subset(components, index),
            _subset(roughness, index),
            _subset(density, index),
            hull,
            concave_ratio,
            first_zone_id=len(result.zones) + 1,
            progress=zone_progress,
        )
        for zone in zones:
            zone.member_index = index[zone.member_index]
            result.point_zone_id[zone.member_index] = zone.zone_id
        for info in degenerate:
            info["member_index"] = index[info["member_index"]]
        result.zones.extend(zones)
        result.degenerate.extend(degenerate)
    progress.step(1.0)
    return result

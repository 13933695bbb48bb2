"""Zone plane, hulls, Heron areas in tilted planes, zone attributes and Routine 2 end to end."""

import numpy as np
import pytest
from scipy.spatial import Delaunay, cKDTree

from slopechange.engine.progress import Canceled, Progress
from slopechange.engine.zones import (
    cluster_zones,
    concave_hull_2d,
    convex_hull_2d,
    describe_zones,
    plane_frame,
    triangulated_area,
)

ORIENTATIONS = [(0.0, 0.0), (30.0, 120.0), (55.0, 250.0), (80.0, 10.0), (89.0, 300.0)]


def tilted(points2d, dip, dip_direction, origin=(651234.5, 4871234.5, 512.0)):
    """Embed 2D points in a plane of the given dip and dip direction (degrees)."""
    dip, azimuth = np.radians(dip), np.radians(dip_direction)
    strike = np.array([-np.cos(azimuth), np.sin(azimuth), 0.0])
    down_dip = np.array(
        [np.sin(azimuth) * np.cos(dip), np.cos(azimuth) * np.cos(dip), -np.sin(dip)]
    )
    points2d = np.asarray(points2d, dtype=float)
    return (
        np.asarray(origin) + np.outer(points2d[:, 0], strike) + np.outer(points2d[:, 1], down_dip)
    )


def one_zone(xyz, distance=None, **kwargs):
    distance = np.full(len(xyz), -0.4) if distance is None else distance
    zones, degenerate = describe_zones(xyz, np.zeros(len(xyz), dtype=int), -1, distance, **kwargs)
    assert len(zones) == 1 and not degenerate
    return zones[0]


def test_heron_on_known_shapes():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    assert triangulated_area(square, [[0, 1, 2], [0, 2, 3]]) == pytest.approx(1.0, rel=1e-12)
    triangle = np.array([[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]])
    assert triangulated_area(triangle, [[0, 1, 2]]) == pytest.approx(6.0, rel=1e-12)
    needle = np.array([[0.0, 0.0], [1e4, 0.0], [5e3, 1.0]])
    assert triangulated_area(needle, [[0, 1, 2]]) == pytest.approx(5000.0, rel=1e-6)


@pytest.mark.parametrize("dip, dip_direction", ORIENTATIONS)
def test_zone_areas_in_tilted_planes(dip, dip_direction):
    rng = np.random.default_rng(int(dip + dip_direction))
    cos_dip = np.cos(np.radians(dip))
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.3, 0.6], [0.5, 0.5]])
    zone = one_zone(tilted(square, dip, dip_direction))
    assert zone.area_m2 == pytest.approx(1.0, rel=1e-9)
    assert zone.map_area_m2 == pytest.approx(cos_dip, rel=1e-6, abs=1e-9)
    zone = one_zone(tilted([[0, 0], [4, 0], [0, 3], [1, 1]], dip, dip_direction))
    assert zone.area_m2 == pytest.approx(6.0, rel=1e-9)
    radius = 2.5
    angles = rng.uniform(0, 2 * np.pi, 600)
    inside = np.sqrt(rng.uniform(0, 1, 2000)) * radius
    disc = np.r_[
        np.c_[np.cos(angles), np.sin(angles)] * radius,
        np.c_[np.cos(angles[:400]), np.sin(angles[:400])] * inside[:400, None],
    ]
    zone = one_zone(tilted(disc, dip, dip_direction) + rng.normal(0, 0.002, (len(disc), 3)))
    assert zone.area_m2 == pytest.approx(np.pi * radius**2, rel=0.015)
    assert zone.map_area_m2 == pytest.approx(np.pi * radius**2 * cos_dip, rel=0.02, abs=0.1)
    assert zone.slope == pytest.approx(dip, abs=0.5)
    if dip > 1:
        assert (zone.azimuth - dip_direction + 180) % 360 - 180 == pytest.approx(0, abs=0.5)
    # the ring drapes on the zone plane and is closed
    assert np.allclose(zone.ring[0], zone.ring[-1])
    assert np.abs((zone.ring - zone.centroid) @ zone.normal).max() < 1e-9


def test_convex_area_equals_delaunay_heron_sum_on_the_same_points():
    rng = np.random.default_rng(1)
    xyz = tilted(rng.normal(0, 2, (3000, 2)), 63, 200) + rng.normal(0, 0.01, (3000, 3))
    zone = one_zone(xyz)
    centroid, _, axis_u, axis_v = plane_frame(xyz)
    local = (xyz - centroid) @ np.c_[axis_u, axis_v]
    assert zone.area_m2 == pytest.approx(
        triangulated_area(local, Delaunay(local).simplices), rel=1e-9
    )


def test_vertical_face_has_true_area_and_almost_no_map_area():
    rng = np.random.default_rng(2)
    yz = rng.uniform(0, 5, (2000, 2))
    xyz = np.c_[np.full(2000, 100.0) + rng.normal(0, 0.001, 2000), yz]
    distance = np.full(2000, -0.3)
    for facing, azimuth in (((1.0, 0.0, 0.0), 90.0), ((-1.0, 0.0, 0.0), 270.0)):
        # Normal Distance's components d·n carry the sensor-side normal: the face's direction
        zone = one_zone(xyz, distance, components=distance[:, None] * facing)
        assert zone.area_m2 == pytest.approx(25.0, rel=0.02)
        assert zone.map_area_m2 < 0.01 * zone.area_m2
        assert zone.slope == pytest.approx(90.0, abs=0.5)
        assert zone.azimuth == pytest.approx(azimuth, abs=0.5)


def test_plane_frame_is_orthonormal_and_upward():
    rng = np.random.default_rng(3)
    for dip, dip_direction in ORIENTATIONS:
        centroid, normal, u, v = plane_frame(
            tilted(rng.uniform(-3, 3, (200, 2)), dip, dip_direction)
        )
        frame = np.stack([u, v, normal])
        np.testing.assert_allclose(frame @ frame.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(frame) == pytest.approx(1.0)
        assert normal[2] >= 0
        assert abs(u[2]) < 1e-12  # strike is horizontal
        assert np.degrees(np.arccos(normal[2])) == pytest.approx(dip, abs=1e-6)


def test_convex_hull_is_counter_clockwise_and_drops_collinear_points():
    points = np.array([[0, 0], [2, 0], [1, 0], [2, 2], [0, 2], [1, 1], [0, 1]], dtype=float)
    ring = convex_hull_2d(points)
    assert sorted(ring) == [0, 1, 3, 4]
    x, y = points[ring].T
    assert np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y) > 0
    assert len(convex_hull_2d(np.c_[np.arange(5.0), 2 * np.arange(5.0)])) < 3


def l_shape(rng, spacing=0.1):
    """Points filling the L {x ≤ 1 or y ≤ 1} of [0, 3]² (area 5, convex hull 7), jittered
    inside, exactly on its outline."""
    grid = np.stack(np.meshgrid(np.arange(31) * spacing, np.arange(31) * spacing), -1)
    points = grid.reshape(-1, 2)
    points = points[(points[:, 0] <= 1 + 1e-9) | (points[:, 1] <= 1 + 1e-9)]
    on_outline = (
        (points.min(axis=1) < 1e-9)
        | (points.max(axis=1) > 3 - 1e-9)
        | (np.abs(points - 1).min(axis=1) < 1e-9)
    )
    return points + ~on_outline[:, None] * rng.uniform(-0.3, 0.3, points.shape) * spacing


def test_concave_hull_follows_an_l_shape():
    rng = np.random.default_rng(4)
    points = l_shape(rng)
    ring, triangles = concave_hull_2d(points, 0.1)
    area = triangulated_area(points, triangles)
    x, y = points[ring].T
    ring_area = 0.5 * (np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
    assert ring_area == pytest.approx(area, rel=1e-9)  # one simple counter-clockwise ring
    assert len(set(ring)) == len(ring)
    assert area == pytest.approx(5.0, rel=0.03)
    convex = convex_hull_2d(points)
    convex_area = triangulated_area(
        points, np.c_[np.full(len(convex) - 2, convex[0]), convex[1:-1], convex[2:]]
    )
    assert convex_area == pytest.approx(7.0, rel=1e-9)
    _, all_triangles = concave_hull_2d(points, 1.0)
    assert triangulated_area(points, all_triangles) == pytest.approx(convex_area, rel=1e-9)
    zone = one_zone(tilted(points, 40, 75), hull="concave", concave_ratio=0.1)
    assert zone.area_m2 == pytest.approx(area, rel=1e-6)


def test_zone_attributes_and_degenerate_zones():
    rng = np.random.default_rng(5)
    blob = tilted(rng.uniform(0, 2, (300, 2)), 45, 90)
    line = np.outer(np.linspace(0, 3, 20), [1.0, 0.5, 0.2]) + [10.0, 0, 0]
    pair = np.array([[20.0, 0, 0], [20.1, 0, 0]])
    xyz = np.vstack([blob, line, pair])
    labels = np.r_[np.zeros(300, int), np.ones(20, int), np.full(2, 2)]
    distance = rng.uniform(-0.9, -0.2, len(xyz))
    components = rng.normal(0, 0.3, (len(xyz), 3))
    roughness = rng.uniform(0, 0.05, len(xyz))
    zones, degenerate = describe_zones(
        xyz, labels, -1, distance, components, roughness, first_zone_id=7
    )
    assert [z.zone_id for z in zones] == [7]
    zone = zones[0]
    np.testing.assert_array_equal(zone.member_index, np.arange(300))
    assert zone.n_points == 300 and zone.sign == -1
    assert zone.mean_dist == pytest.approx(distance[:300].mean())
    assert zone.min_dist == distance[:300].min() and zone.max_dist == distance[:300].max()
    np.testing.assert_allclose(
        [zone.mean_dx, zone.mean_dy, zone.mean_dz], components[:300].mean(axis=0)
    )
    assert zone.mean_roughness == pytest.approx(roughness[:300].mean())
    assert np.isnan(zone.mean_density)
    assert zone.volume_m3 == pytest.approx(zone.area_m2 * zone.mean_dist)
    assert zone.volume_m3 < 0
    assert zone.azimuth == pytest.approx(90.0, abs=1e-6) and zone.slope == pytest.approx(45.0)
    reasons = {d["label"]: d["reason"] for d in degenerate}
    assert reasons == {1: "collinear or coincident points", 2: "fewer than 3 points"}
    assert {d["n_points"] for d in degenerate} == {20, 2}


def change_scene(rng, spacing=0.1, noise=0.02):
    """A cliff (70° to the north-west) with a flat-bottomed scar (radius 2 m, 0.5 m deep) and a
    bulge (0.6 m high to radius 2.5 m, then tapering to 0 at 2.8 m)."""
    grid = np.stack(np.meshgrid(np.arange(0, 30, spacing), np.arange(0, 12, spacing)), -1)
    uv = grid.reshape(-1, 2) + rng.uniform(-0.25, 0.25, (grid.size // 2, 2)) * spacing
    scar = np.hypot(uv[:, 0] - 6, uv[:, 1] - 6) < 2.0
    bulge = 0.6 * np.clip((2.8 - np.hypot(uv[:, 0] - 22, uv[:, 1] - 6)) / 0.3, 0, 1)
    distance = np.where(scar, -0.5, 0.0) + bulge + rng.normal(0, noise, len(uv))
    return tilted(uv, 70, 315), distance


def test_one_scar_and_one_bulge():
    rng = np.random.default_rng(6)
    xyz, distance = change_scene(rng)
    lod = 0.13
    result = cluster_zones(xyz, distance, lod, factor=5.0, min_zone_points=10)
    assert [z.sign for z in result.zones] == [-1, 1]
    assert [z.zone_id for z in result.zones] == [1, 2]
    scar, bulge = result.zones
    assert scar.area_m2 == pytest.approx(np.pi * 2.0**2, rel=0.1)
    bulge_radius = 2.8 - 0.3 * lod / 0.6  # where the bulge crosses the LoD
    assert bulge.area_m2 == pytest.approx(np.pi * bulge_radius**2, rel=0.1)
    assert scar.map_area_m2 == pytest.approx(scar.area_m2 * np.cos(np.radians(70)), rel=0.05)
    assert scar.slope == pytest.approx(70, abs=1) and scar.azimuth == pytest.approx(315, abs=1)
    assert scar.mean_dist == pytest.approx(-0.5, abs=0.01)
    for sign in (-1, 1):
        significant = np.flatnonzero((np.abs(distance) > lod) & (sign * distance > 0))
        assert result.n_significant[sign] == significant.size
        nearest, _ = cKDTree(xyz[significant]).query(xyz[significant], k=2)
        assert result.link_distance[sign] == pytest.approx(5.0 * nearest[:, 1].mean())
    zone_of = result.point_zone_id
    assert zone_of.dtype == np.int32
    for zone in result.zones:
        assert (zone_of[zone.member_index] == zone.zone_id).all()
    assert (zone_of > 0).sum() == sum(z.n_points for z in result.zones)


def test_shuffled_input_gives_the_same_zones():
    rng = np.random.default_rng(7)
    xyz, distance = change_scene(rng, spacing=0.15, noise=0.05)
    permutation = rng.permutation(len(xyz))
    for method in ("linkage", "dbscan"):
        first = cluster_zones(xyz, distance, 0.1, method=method, factor=4.0)
        second = cluster_zones(
            xyz[permutation], distance[permutation], 0.1, method=method, factor=4.0
        )
        assert len(first.zones) == len(second.zones) >= 2
        np.testing.assert_array_equal(second.point_zone_id, first.point_zone_id[permutation])
        for a, b in zip(first.zones, second.zones):
            assert set(a.member_index) == set(permutation[b.member_index])
            for name in ("area_m2", "map_area_m2", "mean_dist", "volume_m3", "azimuth", "slope"):
                assert getattr(a, name) == pytest.approx(getattr(b, name), rel=1e-9), name
        assert first.dropped_small == second.dropped_small


def test_small_clusters_and_isolated_points_are_dropped_and_counted():
    rng = np.random.default_rng(8)
    xyz, distance = change_scene(rng)
    far = np.array([[0.5, 11.5], [29.5, 0.5], [15.0, 11.5]])
    tiny = tilted(np.array([[15.0, 3.0], [15.05, 3.0], [15.0, 3.05], [15.05, 3.05]]), 70, 315)
    xyz = np.vstack([xyz, tilted(far, 70, 315), tiny])
    distance = np.r_[distance, -0.8, -0.8, 0.9, -0.7, -0.7, -0.7, -0.7]
    linkage = cluster_zones(xyz, distance, 0.13, factor=5.0, min_zone_points=10)
    assert len(linkage.zones) == 2
    assert linkage.dropped_small == {-1: 3, 1: 1}  # two isolated + the tiny scar; one isolated
    assert (linkage.point_zone_id[-7:] == 0).all()
    kept = cluster_zones(xyz, distance, 0.13, factor=5.0, min_zone_points=1)
    assert len(kept.zones) == 2 + 1 and kept.dropped_small == {-1: 0, 1: 0}
    assert [z.n_points for z in kept.zones if z.sign < 0][1] == 4  # the tiny scar
    assert len(kept.degenerate) == 3  # single points cannot be drawn
    density = cluster_zones(
        xyz, distance, 0.13, method="dbscan", factor=5.0, min_neighbours=5, min_zone_points=1
    )
    assert len(density.zones) == 2 and not density.degenerate
    assert (density.point_zone_id[-7:] == 0).all()


def test_no_zone_above_every_value_and_clear_errors():
    rng = np.random.default_rng(9)
    xyz, distance = change_scene(rng, spacing=0.3)
    distance[::50] = np.nan
    result = cluster_zones(xyz, distance, 10.0)
    assert result.zones == [] and (result.point_zone_id == 0).all()
    assert result.n_significant == {-1: 0, 1: 0}
    with pytest.raises(ValueError, match="Level of Detection must be a positive"):
        cluster_zones(xyz, distance, 0.0)
    with pytest.raises(ValueError, match="Level of Detection must be a positive"):
        cluster_zones(xyz, distance, float("nan"))
    with pytest.raises(ValueError, match="factor F .* must be positive"):
        cluster_zones(xyz, distance, 0.1, factor=-2)
    with pytest.raises(ValueError, match="Unknown clustering method"):
        cluster_zones(xyz, distance, 0.1, method="kmeans")
    with pytest.raises(Canceled):
        cluster_zones(xyz, distance, 0.1, progress=Progress(is_canceled=lambda: True))

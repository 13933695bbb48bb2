"""Level of Detection and Cluster Zones tile by tile give the in-memory numbers (issue 10):
a Normal Distance output cut into many small tiles (LAS through the tile store, COPC
through its octree) against the engine run on the whole cloud, as the adapters call it.
No QGIS needed."""

from __future__ import annotations

import numpy as np
import pytest
from clouds import write_las

from slopechange.engine.stable_areas import LOD_METHODS
from slopechange.engine.tiles import plan_tiles
from slopechange.engine.zones import cluster_zones
from slopechange.errors import InputError
from slopechange.execution import ExecutionSettings
from slopechange.io import read_point_cloud, write_point_cloud
from slopechange.io.regions import cloud_extent
from slopechange.workflow import (
    SilentLog,
    StableAreas,
    StablePoints,
    compute_lod,
    stable_points,
)
from slopechange.workflow.settings import LodSettings, ZoneSettings
from slopechange.workflow.survey import Survey
from slopechange.workflow.tiled import TiledSettings
from slopechange.workflow.tiled_zones import (
    SPACING_HALO,
    DistanceInput,
    TiledZones,
    stable_values_in_tiles,
)

SETTINGS = TiledSettings(execution=ExecutionSettings(threads=2))
ORIGIN = np.array([500_000.0, 4_600_000.0, 300.0])


def _distance_cloud(path, count, side, zones, seed=0, noise=0.01, keep=None, lone=()):
    """A gently sloping surface of ``count`` random points on ``side`` m, with distances
    of noise plus discs ``(x, y, radius, depth)`` (m), and the fields Normal Distance
    writes; ``keep(x, y)`` removes the other points (holes); the point nearest each
    ``lone`` (x, y, depth) gets that distance."""
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0, side, (2, count))
    if keep is not None:
        inside = keep(x, y)
        x, y = x[inside], y[inside]
    z = 0.2 * x + 0.5 * np.sin(y / 7.0) + rng.normal(0, 0.005, x.size)
    distance = rng.normal(0, noise, x.size)
    for cx, cy, radius, depth in zones:
        distance[np.hypot(x - cx, y - cy) < radius] += depth
    for cx, cy, depth in lone:
        distance[np.argmin(np.hypot(x - cx, y - cy))] = depth
    normal = np.array([-0.2, 0.0, 1.0]) / np.hypot(0.2, 1.0)
    extra = {
        "distance": distance.astype(np.float32),
        **{f"distance_{a}": (distance * normal[i]).astype(np.float32) for i, a in enumerate("xyz")},
        "roughness": rng.uniform(0.001, 0.01, x.size).astype(np.float32),
        "density": rng.uniform(50, 80, x.size).astype(np.float32),
    }
    return write_las(path, ORIGIN + np.column_stack([x, y, z]), extra=extra)


def _as_copc(tmp_path, source):
    path = str(tmp_path / "distances.copc.laz")
    write_point_cloud(path, read_point_cloud(source), {})
    return path


def _in_memory(path, settings: ZoneSettings, lod: float):
    """The engine on the whole cloud, with the arguments the Cluster Zones adapter gives."""
    cloud = read_point_cloud(path)
    attributes = cloud.attributes
    return cluster_zones(
        cloud.xyz,
        attributes["distance"].astype(np.float64),
        lod,
        **settings.metadata(),
        components=np.column_stack([attributes[f"distance_{a}"] for a in "xyz"]).astype(float),
        roughness=attributes["roughness"].astype(float),
        density=attributes["density"].astype(float),
    )


def _tiles(path, target):
    """At most ``target`` tiles over the cloud (a budget of 2.1/target of its points)."""
    extent = cloud_extent(path)
    return plan_tiles(extent, 0.0, 2.1 * extent.point_count / target, 1.0)


def _tiled(path, settings, lod, tiles, tmp_path):
    """The tiled zones and the zone id of every point (from each tile's core)."""
    source = DistanceInput(path, "distance")
    with TiledZones(source, settings, lod, tiles, SETTINGS, str(tmp_path)) as run:
        result = run.run(keep_members=True)
        point_zone_id = np.zeros(cloud_extent(path).point_count, dtype=np.int32)
        for number in range(len(tiles)):
            positions, ids = run.zone_ids_of_tile(number)
            assert not point_zone_id[positions].any(), "a point is in two tiles' cores"
            point_zone_id[positions] = ids
    return result, point_zone_id


def _assert_same_zones(tiled, point_zone_id, expected, path):
    assert [z.zone_id for z in tiled.zones] == [z.zone_id for z in expected.zones]
    np.testing.assert_array_equal(point_zone_id, expected.point_zone_id)
    values = read_point_cloud(path).attributes["distance"].astype(np.float64)
    for got, want in zip(tiled.zones, expected.zones):
        got_values = tiled.zone_values[got.member_index]
        np.testing.assert_array_equal(got_values, values[want.member_index])
        assert (got.sign, got.n_points) == (want.sign, want.n_points)
        assert got.area_m2 == pytest.approx(want.area_m2, rel=1e-3)
        assert got.volume_m3 == pytest.approx(want.volume_m3, rel=1e-3)
        np.testing.assert_allclose(got.centroid, want.centroid, rtol=0, atol=1e-9)
        for name in ("mean_dist", "mean_dx", "mean_roughness", "mean_density", "azimuth"):
            assert getattr(got, name) == pytest.approx(getattr(want, name), rel=1e-12)
    assert tiled.n_significant == expected.n_significant
    assert tiled.dropped_small == expected.dropped_small
    for sign, link in expected.link_distance.items():
        assert tiled.link_distance[sign] == pytest.approx(link, rel=1e-12, nan_ok=True)
    assert [(d["sign"], d["label"], d["n_points"]) for d in tiled.degenerate] == [
        (d["sign"], d["label"], d["n_points"]) for d in expected.degenerate
    ]


def test_a_zone_straddling_four_tiles_is_one_zone(tmp_path):
    path = _distance_cloud(tmp_path / "d.las", 20_000, 40.0, [(20.0, 20.0, 6.0, -0.3)])
    tiles = _tiles(path, 4)
    assert len(tiles) == 4 and tiles[0].core.xmax == pytest.approx(ORIGIN[0] + 20.0, abs=0.05)
    settings = ZoneSettings(factor=5.0)
    expected = _in_memory(path, settings, 0.05)
    tiled, point_zone_id = _tiled(path, settings, 0.05, tiles, tmp_path)
    negative = [z for z in tiled.zones if z.sign < 0 and z.n_points > 100]
    assert len(negative) == 1 and negative[0].zone_id == 1
    disc = np.pi * 6.0**2 * np.hypot(0.2, 1.0)  # the disc on the sloping surface, roughly
    assert negative[0].area_m2 == pytest.approx(disc, rel=0.1)
    owners = {
        k
        for k, t in enumerate(tiles)
        if t.in_core(read_point_cloud(path).xyz[point_zone_id == 1]).any()
    }
    assert owners == {0, 1, 2, 3}
    _assert_same_zones(tiled, point_zone_id, expected, path)


def _scattered_zones(seed, side, count):
    rng = np.random.default_rng(seed)
    return [
        (*rng.uniform(0, side, 2), rng.uniform(0.8, 4.0), rng.choice([-1, 1]) * 0.2)
        for _ in range(count)
    ]


@pytest.mark.parametrize(
    "extension, method, hull",
    [
        (".las", "linkage", "convex"),
        (".copc.laz", "linkage", "concave"),
        (".las", "dbscan", "convex"),
    ],
)
def test_many_small_tiles_give_the_zones_of_the_whole_cloud(tmp_path, extension, method, hull):
    side = 60.0
    path = _distance_cloud(tmp_path / "d.las", 40_000, side, _scattered_zones(3, side, 40), 1)
    if extension != ".las":
        path = _as_copc(tmp_path, path)
    tiles = _tiles(path, 36)
    assert len(tiles) >= 25
    factor = 4.5 if method == "linkage" else 2.2  # DBSCAN: many border and noise points
    settings = ZoneSettings(method, factor, min_neighbours=8, min_zone_points=8, hull=hull)
    expected = _in_memory(path, settings, 0.03)
    assert len(expected.zones) >= 20
    if method == "linkage":
        assert expected.dropped_small[-1] > 0  # noise clusters to drop
    else:
        assert sum(expected.n_significant.values()) > (expected.point_zone_id > 0).sum() + 200
    tiled, point_zone_id = _tiled(path, settings, 0.03, tiles, tmp_path)
    assert tiled.tiles == len(tiles)
    _assert_same_zones(tiled, point_zone_id, expected, path)
    assert not list(tmp_path.glob(".sc-*")), "temporary tiles are removed"


def test_empty_tiles_and_far_apart_points(tmp_path):
    """Two patches with empty tiles between them, and isolated significant points whose
    nearest neighbour of their sign is many tiles away."""
    side = 60.0
    patches = [(12.0, 12.0, 3.0, -0.3), (48.0, 50.0, 3.0, 0.3)]
    path = _distance_cloud(
        tmp_path / "d.las",
        30_000,
        side,
        patches,
        2,
        noise=0.001,
        keep=lambda x, y: (x < 22) | (y > 40) | (np.hypot(x - 50, y - 10) < 2),
        lone=[(50.0, 10.0, -0.3), (5.0, 55.0, 0.3)],
    )
    tiles = _tiles(path, 36)
    settings = ZoneSettings(factor=5.0, min_zone_points=1)
    expected = _in_memory(path, settings, 0.05)
    assert [z.sign for z in expected.zones] == [-1, 1]
    assert [(d["sign"], d["n_points"]) for d in expected.degenerate] == [(-1, 1), (1, 1)]
    tiled, point_zone_id = _tiled(path, settings, 0.05, tiles, tmp_path)
    _assert_same_zones(tiled, point_zone_id, expected, path)


def test_all_points_insignificant(tmp_path):
    path = _distance_cloud(tmp_path / "d.las", 5_000, 20.0, [], 4)
    expected = _in_memory(path, ZoneSettings(), 1.0)
    tiled, point_zone_id = _tiled(path, ZoneSettings(), 1.0, _tiles(path, 9), tmp_path)
    assert tiled.zones == [] and not point_zone_id.any()
    assert tiled.n_significant == {-1: 0, 1: 0}
    _assert_same_zones(tiled, point_zone_id, expected, path)


def test_bad_settings_are_refused_as_in_memory(tmp_path):
    path = _distance_cloud(tmp_path / "d.las", 1_000, 10.0, [], 5)
    with pytest.raises(ValueError, match="Level of Detection must be a positive"):
        TiledZones(DistanceInput(path, "distance"), ZoneSettings(), 0.0, [], SETTINGS)
    with pytest.raises(ValueError, match="Unknown hull 'round'"):
        TiledZones(DistanceInput(path, "distance"), ZoneSettings(hull="round"), 0.1, [])
    source = DistanceInput(path, "nothing")
    with TiledZones(source, ZoneSettings(), 0.1, _tiles(path, 4)) as run:
        with pytest.raises(InputError, match="no field 'nothing'"):
            run.run()


@pytest.mark.parametrize("extension", [".las", ".copc.laz"])
@pytest.mark.parametrize("method", LOD_METHODS)
def test_level_of_detection_in_tiles_equals_the_whole_cloud(tmp_path, extension, method):
    path = _distance_cloud(tmp_path / "d.las", 20_000, 40.0, [(30.0, 30.0, 5.0, 0.4)], 6, 0.02)
    if extension != ".las":
        path = _as_copc(tmp_path, path)
    x0, y0 = ORIGIN[:2]
    square = np.array([[2, 2], [18, 2], [18, 18], [2, 18]], float) + [x0, y0]
    hole = np.array([[8, 8], [12, 8], [12, 12], [8, 12]], float) + [x0, y0]
    strip = np.array([[25, 1], [39, 1], [39, 6], [25, 6]], float) + [x0, y0]
    two_parts = np.array([[25, 20], [30, 20], [30, 24], [25, 24]], float) + [x0, y0]
    areas = StableAreas([[square, hole], [strip], [two_parts]], [0, 1, 1], ["a", "b"])
    cloud = read_point_cloud(path)
    survey = Survey(cloud, None)
    values = cloud.attributes["distance"].astype(np.float64)
    user = 0.05 if method == "user" else None
    tiles = _tiles(path, 25)
    got_values, polygon = stable_values_in_tiles(
        DistanceInput(path, "distance"), areas, tiles, SETTINGS, str(tmp_path)
    )
    for correct_bias in (False, True):
        settings = LodSettings("distance", method, user, correct_bias)
        stable = stable_points(survey, areas, settings, None)
        want = compute_lod(values, stable, settings, SilentLog())
        got = compute_lod(got_values, StablePoints(polygon, areas.names), settings, SilentLog())
        assert got == want  # the same values in the same order: bit for bit
        assert got.stable_points > 1000
        np.testing.assert_array_equal(got_values, values[stable.inside])
    assert not list(tmp_path.glob(".sc-*"))


def test_each_zone_is_given_out_as_soon_as_it_is_described(tmp_path, monkeypatch):
    import slopechange.workflow.tiled_zones as tiled_zones

    side = 60.0
    path = _distance_cloud(tmp_path / "d.las", 40_000, side, _scattered_zones(3, side, 40), 1)
    tiles = _tiles(path, 36)
    settings = ZoneSettings(factor=4.5, min_zone_points=8)
    source = DistanceInput(path, "distance")
    with TiledZones(source, settings, 0.03, tiles, SETTINGS, str(tmp_path)) as run:
        kept = run.run(keep_members=True)
    described = []  # the zones described so far, each time one is described
    describe = tiled_zones.describe_zones

    def counting(*arguments, **options):
        found = describe(*arguments, **options)
        described.append(len(described) + 1)
        return found

    monkeypatch.setattr(tiled_zones, "describe_zones", counting)
    given = []
    with TiledZones(source, settings, 0.03, tiles, SETTINGS, str(tmp_path)) as run:

        def on_zone(zone):
            given.append((zone.zone_id, zone.ring.copy(), run.result is None, len(described)))

        result = run.run(on_zone=on_zone)
    assert len(kept.zones) >= 20 and len(described) >= len(kept.zones)
    assert (
        [g[0] for g in given] == [z.zone_id for z in kept.zones] == list(range(1, len(given) + 1))
    )
    assert all(g[2] for g in given), "every zone is given before the run ends"
    assert given[0][3] == 1 and given[-2][3] < len(described), "given before the next is described"
    for (_, ring, _, _), want in zip(given, kept.zones):
        np.testing.assert_array_equal(ring, want.ring)
    assert all(z.ring is None for z in result.zones)  # the outlines are not kept
    assert [(z.n_points, z.area_m2) for z in result.zones] == [
        (z.n_points, z.area_m2) for z in kept.zones
    ]


def test_a_link_distance_wider_than_the_spacing_halo_reads_the_tiles_again(tmp_path):
    path = _distance_cloud(tmp_path / "d.las", 20_000, 40.0, [(20.0, 20.0, 6.0, -0.3)])
    tiles = _tiles(path, 9)
    settings = ZoneSettings(factor=40.0)  # link ≈ 40 × 0.5 spacing, wider than 8 spacings
    expected = _in_memory(path, settings, 0.05)
    spacing = SPACING_HALO * np.sqrt(40.0**2 / 20_000)
    assert expected.link_distance[-1] > spacing
    tiled, point_zone_id = _tiled(path, settings, 0.05, tiles, tmp_path)
    _assert_same_zones(tiled, point_zone_id, expected, path)

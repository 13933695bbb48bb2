"""Reading by region: every format against a brute-force XY filter of the whole cloud,
tile plans through the region readers, and the temporary tile store leaving nothing behind."""

import datetime
import itertools
import json
import os
import subprocess
import sys

import laspy
import numpy as np
import pytest

from slopechange.engine.progress import Canceled, Progress
from slopechange.engine.tiles import Box, Tile, plan_tiles
from slopechange.io import (
    PointCloud,
    PointCloudError,
    copc,
    read_point_cloud,
    regions,
    write_point_cloud,
)
from slopechange.io.regions import STORE_PREFIX, cloud_extent, open_region_reader

WKT = 'PROJCS["WGS 84 / UTM zone 33N",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],UNIT["metre",1]]'  # noqa: E501
N = 20_000
ORIGIN = np.array([600000.0, 5100000.0, 0.0])
BOXES = [
    Box(600010.0, 5100005.0, 600042.5, 5100031.0),  # inside
    Box(599000.0, 5099000.0, 600020.0, 5100010.0),  # across the minimum corner
    Box(600090.0, 5100045.0, 601000.0, 5101000.0),  # across the maximum corner
    Box(600200.0, 5100000.0, 600300.0, 5100050.0),  # outside: no point
]


def surface_las(path, n=N, seed=0):
    """LAS 1.4 (format 7, an extra float dimension, a CRS and metadata) of a rough surface
    over 100 m x 50 m."""
    rng = np.random.default_rng(seed)
    header = laspy.LasHeader(version="1.4", point_format=7)
    header.scales, header.offsets = np.full(3, 0.001), ORIGIN
    header.creation_date = datetime.date(2022, 5, 4)
    header.add_extra_dims([laspy.ExtraBytesParams("roughness", np.float32)])
    header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(WKT))
    data = laspy.LasData(header)
    x, y = rng.uniform(0, 100, n), rng.uniform(0, 50, n)
    data.x, data.y = x + ORIGIN[0], y + ORIGIN[1]
    data.z = 800 + 0.3 * x + np.sin(y / 5) + rng.normal(0, 0.05, n)
    data.intensity = rng.integers(0, 65535, n)
    data.classification = rng.integers(0, 20, n)
    data.return_number, data.number_of_returns = rng.integers(1, 3, n), np.full(n, 2)
    data.gps_time = rng.uniform(0, 1000, n)
    data.red, data.green, data.blue = rng.integers(0, 65535, (3, n))
    data.roughness = rng.uniform(0, 1, n).astype(np.float32)
    data.write(path)
    return path


def split(cloud, parts):
    """Parts of ``cloud`` (indices) as clouds without a header."""
    return [
        PointCloud(cloud.xyz[p], {k: v[p] for k, v in cloud.attributes.items()}, None, {}, "")
        for p in parts
    ]


def entwine(folder, cloud):
    """A real EPT: a root node ``0-0-0-0`` with every 10th point, the rest in the eight
    depth-1 cubes of the root cube."""
    lo = cloud.xyz.min(0)
    side = float((cloud.xyz.max(0) - lo).max()) + 1.0
    os.makedirs(folder / "ept-data")
    root = np.arange(0, cloud.n, 10)
    rest = np.setdiff1d(np.arange(cloud.n), root)
    cube = np.floor((cloud.xyz[rest] - lo) / (side / 2)).astype(int)
    keys = {"0-0-0-0": root}
    for x, y, z in np.unique(cube, axis=0):
        keys[f"1-{x}-{y}-{z}"] = rest[(cube == (x, y, z)).all(axis=1)]
    for key, tile in zip(keys, split(cloud, keys.values())):
        write_point_cloud(str(folder / "ept-data" / f"{key}.laz"), tile, {}, crs_wkt=None)
    bounds = [*lo, *(lo + side)]
    description = {"dataType": "laszip", "bounds": bounds, "points": cloud.n}
    description["srs"] = {"wkt": WKT}
    (folder / "ept.json").write_text(json.dumps(description), encoding="utf-8")
    return str(folder / "ept.json")


def virtual(folder, cloud):
    """A VPC of four assets by quadrant: COPC, LAZ, LAZ without proj:bbox, LAS."""
    os.makedirs(folder)
    mid = cloud.xyz.min(0) + (cloud.xyz.max(0) - cloud.xyz.min(0)) / 2
    quadrant = (cloud.xyz[:, 0] > mid[0]) * 2 + (cloud.xyz[:, 1] > mid[1])
    features = []
    parts = [np.flatnonzero(quadrant == q) for q in range(4)]
    for number, (tile, suffix) in enumerate(
        zip(split(cloud, parts), (".copc.laz", ".laz", ".laz", ".las"))
    ):
        name = f"part{number}{suffix}"
        write_point_cloud(str(folder / name), tile, {}, crs_wkt=None)
        properties = {"pc:count": tile.n, "proj:wkt2": WKT}
        if number != 2:
            properties["proj:bbox"] = [*tile.xyz.min(0), *tile.xyz.max(0)]
        features.append({"assets": {"data": {"href": name}}, "properties": properties})
    (folder / "cloud.vpc").write_text(
        json.dumps({"type": "FeatureCollection", "features": features}), encoding="utf-8"
    )
    return str(folder / "cloud.vpc")


@pytest.fixture(scope="module")
def clouds(tmp_path_factory):
    """The same points as LAS, LAZ, COPC (many octree nodes), EPT, VPC and text."""
    folder = tmp_path_factory.mktemp("regions")
    las = surface_las(str(folder / "survey.las"))
    source = read_point_cloud(las)
    paths = {"las": las}
    for kind, name in (("laz", "survey.laz"), ("text", "survey.txt")):
        paths[kind] = str(folder / name)
        write_point_cloud(paths[kind], source, {})
    paths["copc"] = write_copc(str(folder / "survey.copc.laz"), source, 8000)
    paths["ept"] = entwine(folder / "ept", source)
    paths["vpc"] = virtual(folder / "vpc", source)
    return paths


def write_copc(path, cloud, leaf_points):
    """``cloud`` as COPC whose octree nodes hold at most about ``leaf_points`` points (8000:
    the root and its eight children)."""
    leaf = copc.LEAF_POINTS
    copc.LEAF_POINTS = leaf_points
    try:
        write_point_cloud(path, cloud, {})
    finally:
        copc.LEAF_POINTS = leaf
    return path


KINDS = ["las", "laz", "copc", "ept", "vpc", "text"]


def assert_same(cloud, whole, index):
    """``cloud`` holds the points ``index`` of ``whole``, every dimension equal."""
    assert np.array_equal(cloud.xyz, whole.xyz[index])
    assert cloud.attributes.keys() == whole.attributes.keys()
    for name, values in whole.attributes.items():
        assert cloud.attributes[name].dtype == values.dtype, name
        assert np.array_equal(cloud.attributes[name], values[index], equal_nan=True), name
    assert (cloud.crs_wkt, cloud.metadata) == (whole.crs_wkt, whole.metadata)


@pytest.mark.parametrize("kind", KINDS)
def test_region_equals_brute_force_filter(clouds, kind, tmp_path):
    whole = read_point_cloud(clouds[kind])
    with open_region_reader(clouds[kind]) as reader:
        for box in BOXES:
            cloud, index = reader.read_with_index(box)
            expected = np.flatnonzero(box.contains(whole.xyz))
            assert np.array_equal(index, expected)
            assert_same(cloud, whole, expected)
            assert_same(reader.read(box), whole, expected)
        assert len(expected) == 0 and len(np.flatnonzero(BOXES[0].contains(whole.xyz))) > 1000
        region = reader.read(BOXES[0])
    output = str(tmp_path / "region.laz")  # written back like a whole cloud
    write_point_cloud(output, region, {"change": np.ones(region.n, np.float32)})
    again = read_point_cloud(output)
    assert again.n == region.n and np.allclose(again.xyz, region.xyz, atol=1e-3)
    assert again.attributes.keys() - {"change"} == region.attributes.keys()
    assert again.crs_wkt == whole.crs_wkt


SMALL = Box(600010.0, 5100010.0, 600020.0, 5100020.0)


def decompressed_points(path, monkeypatch):
    """Points decompressed to read the region SMALL of the COPC ``path``."""
    decompressed = []
    fetch = laspy.CopcReader._fetch_and_decompress_points_of_nodes

    def counting(self, nodes):
        decompressed.append(sum(node.point_count for node in nodes))
        return fetch(self, nodes)

    monkeypatch.setattr(laspy.CopcReader, "_fetch_and_decompress_points_of_nodes", counting)
    whole = read_point_cloud(path)
    with open_region_reader(path) as reader:
        for box in [SMALL, *BOXES]:
            cloud, index = reader.read_with_index(box)
            expected = np.flatnonzero(box.contains(whole.xyz))
            assert np.array_equal(index, expected)
            assert_same(cloud, whole, expected)
    assert len(np.flatnonzero(SMALL.contains(whole.xyz))) > 100
    return decompressed[0]


def test_deep_copc_octree_is_read_by_region(tmp_path, monkeypatch):
    path = str(tmp_path / "deep.copc.laz")
    write_copc(path, read_point_cloud(surface_las(str(tmp_path / "deep.las"))), 500)
    assert decompressed_points(path, monkeypatch) < 0.75 * N


def test_copc_and_ept_read_only_the_overlapping_parts(clouds, monkeypatch):
    assert decompressed_points(clouds["copc"], monkeypatch) < 0.75 * N
    small = SMALL
    read = []
    whole_file = regions.read_las
    monkeypatch.setattr(
        regions, "read_las", lambda path, p: read.append(path) or whole_file(path, p)
    )
    with open_region_reader(clouds["ept"]) as reader:
        reader.read(small)
    assert sorted(os.path.basename(p) for p in read) == ["0-0-0-0.laz", "1-0-0-0.laz"]


@pytest.mark.parametrize("kind", KINDS)
def test_extent_from_headers(clouds, kind):
    whole = read_point_cloud(clouds[kind])
    extent = cloud_extent(clouds[kind])
    assert extent.point_count == N and extent.crs_wkt == whole.crs_wkt
    exact = kind in ("las", "laz", "copc", "text", "vpc")  # EPT: boundsConforming absent
    lo, hi = whole.xyz.min(0), whole.xyz.max(0)
    assert np.allclose(extent.mins, lo, atol=1e-6) or not exact
    assert np.allclose(extent.maxs, hi, atol=1e-6) or not exact
    assert (np.array(extent.mins) <= lo + 1e-6).all() and (np.array(extent.maxs) >= hi - 1e-6).all()


def many_tiles(path, halo=2.0):
    """A plan of about 15 tiles of ``path`` with a halo of ``halo`` m."""
    tiles = plan_tiles(cloud_extent(path), halo, 2500 * 100.0, 100.0)
    assert len(tiles) >= 12
    return tiles


@pytest.mark.parametrize("kind", KINDS)
def test_tiles_cover_every_point_once_and_halos_are_exact(clouds, kind, tmp_path):
    whole = read_point_cloud(clouds[kind])
    tiles = many_tiles(clouds[kind])
    owned = np.zeros(whole.n, dtype=int)
    with open_region_reader(clouds[kind], tiles, True, str(tmp_path)) as reader:
        for tile in tiles:
            cloud, index = reader.read_with_index(tile)
            expected = np.flatnonzero(tile.in_halo(whole.xyz))
            assert np.array_equal(index, expected)
            assert_same(cloud, whole, expected)
            np.add.at(owned, index[tile.in_core(cloud.xyz)], 1)
    assert (owned == 1).all()
    assert not os.listdir(tmp_path)


@pytest.mark.parametrize("kind", KINDS)
def test_a_worker_reads_the_tiles_the_client_stored_without_streaming_the_file(
    clouds, kind, tmp_path, monkeypatch
):
    """What a cluster worker gets (pickled, as Dask sends it) reads every tile as the
    client's reader does; for LAS/LAZ/text from the client's temporary tiles, never by
    streaming the file again (one pass per tile per worker, before)."""
    import pickle

    from slopechange.io import regions

    whole = read_point_cloud(clouds[kind])
    tiles = many_tiles(clouds[kind])
    with open_region_reader(clouds[kind], tiles, True, str(tmp_path)) as reader:
        shared = pickle.loads(pickle.dumps(reader.for_workers()))
        stored = kind in ("las", "laz", "text")
        assert isinstance(shared, regions.SharedTiles) == stored
        if stored:
            for source in (regions._LasSource, regions._TextSource):
                monkeypatch.setattr(source, "chunks", None)  # any streaming pass fails
        with regions.open_shared_reader(shared) as worker:
            for tile in tiles:
                cloud, index = worker.read_with_index(tile)
                expected = np.flatnonzero(tile.in_halo(whole.xyz))
                assert np.array_equal(index, expected)
                assert_same(cloud, whole, expected)
        assert bool(stores(tmp_path)) == stored  # the worker leaves the client's tiles
    assert not os.listdir(tmp_path)


@pytest.mark.parametrize("kind", KINDS)
def test_a_read_keeps_only_the_dimensions_asked(clouds, kind, tmp_path):
    """Tiles (from the store for LAS/LAZ/text) and boxes read with a choice of dimensions
    give the same points and the asked attributes equal to a full read; a name the cloud
    lacks is left out."""
    whole = read_point_cloud(clouds[kind])
    wanted = (sorted(whole.attributes)[0], sorted(whole.attributes)[-1])
    assert len(whole.attributes) > 2
    tiles = many_tiles(clouds[kind])
    kept = {name: whole.attributes[name] for name in wanted}
    with open_region_reader(clouds[kind], tiles, True, str(tmp_path)) as reader:
        for region in [tiles[0], tiles[7], BOXES[0]]:
            expected = np.flatnonzero(_box(region).contains(whole.xyz))
            for read in (
                reader.read_with_index(region, (*wanted, "no_such_field")),
                (reader.read(region, wanted), expected),
            ):
                cloud, index = read
                assert np.array_equal(index, expected)
                assert np.array_equal(cloud.xyz, whole.xyz[expected])
                assert cloud.attributes.keys() == kept.keys()
                for name, values in kept.items():
                    assert cloud.attributes[name].dtype == values.dtype, name
                    assert np.array_equal(cloud.attributes[name], values[expected]), name


def _box(region):
    return getattr(region, "halo", region)


def test_reading_every_tile_of_a_plan_decompresses_each_copc_node_once(tmp_path, monkeypatch):
    """The nodes a tile shares with other tiles stay decompressed for them, those only it
    reads do not (the part of its core farther than its halo's width from the border):
    with a cache large enough, the plan decompresses the file's points exactly once."""
    path = str(tmp_path / "deep.copc.laz")
    write_copc(path, read_point_cloud(surface_las(str(tmp_path / "deep.las"))), 100)
    decompressed = []
    fetch = laspy.CopcReader._fetch_and_decompress_points_of_nodes

    def counting(self, nodes):
        decompressed.extend(nodes)
        return fetch(self, nodes)

    monkeypatch.setattr(laspy.CopcReader, "_fetch_and_decompress_points_of_nodes", counting)
    monkeypatch.setattr(regions, "NODE_CACHE_BYTES", 2**30)
    xs, ys = [0.0, 100 / 3, 200 / 3, 100.0], [0.0, 30.0, 50.0]  # off the octree's grid
    tiles = [
        Tile(i, j, core, core.grown(1.0), i == 2, j == 1)
        for i, j in itertools.product(range(3), range(2))
        for core in [Box(*(ORIGIN[:2] + [xs[i], ys[j]]), *(ORIGIN[:2] + [xs[i + 1], ys[j + 1]]))]
    ]
    whole = read_point_cloud(path)
    with open_region_reader(path) as reader:
        for tile in tiles:
            cloud, index = reader.read_with_index(tile)
            assert_same(cloud, whole, np.flatnonzero(tile.in_halo(whole.xyz)))
        cached = set(reader.cache)
    assert sum(node.point_count for node in decompressed) == N
    alone = [
        n for n in decompressed if any(regions._inside(n.bounds, regions._alone(t)) for t in tiles)
    ]
    assert alone and not cached & {
        node.offset for node in alone
    }  # not kept: nobody else reads them


def stores(folder):
    return [name for name in os.listdir(folder) if name.startswith(STORE_PREFIX)]


def test_store_holds_halo_points_in_several_tiles_without_index(clouds, tmp_path):
    tiles = many_tiles(clouds["laz"], halo=3.0)
    whole = read_point_cloud(clouds["laz"])
    with open_region_reader(clouds["laz"], tiles, temp_folder=str(tmp_path)) as reader:
        (folder,) = stores(tmp_path)
        assert len(os.listdir(tmp_path / folder)) == len(tiles)  # .bin only
        stored = sum(reader.read(tile).n for tile in tiles)
        assert_same(reader.read(tiles[5]), whole, np.flatnonzero(tiles[5].in_halo(whole.xyz)))
        with pytest.raises(ValueError, match="keep_index"):
            reader.read_with_index(tiles[5])
    assert stored > whole.n * 1.2  # halo points are duplicated into neighbouring tiles
    assert not stores(tmp_path)


def test_store_is_removed_after_an_error_and_a_cancel(clouds, tmp_path, monkeypatch):
    tiles = many_tiles(clouds["las"])
    with pytest.raises(ZeroDivisionError):
        with open_region_reader(clouds["las"], tiles, temp_folder=str(tmp_path)) as reader:
            assert stores(tmp_path)
            reader.read(tiles[0])
            print(1 / 0)
    assert not stores(tmp_path)
    monkeypatch.setattr(regions, "CHUNK_POINTS", 1000)
    monkeypatch.setattr(regions, "BUFFER_BYTES", 1000)
    steps = []

    def canceled():  # cancel once a few chunks are on disk
        steps.append(stores(tmp_path) and os.listdir(tmp_path / stores(tmp_path)[0]))
        return len(steps) > 5

    for kind in ("las", "text"):
        steps.clear()
        with pytest.raises(Canceled):
            open_region_reader(clouds[kind], tiles, False, str(tmp_path), Progress(None, canceled))
        assert steps[-1] and not stores(tmp_path)


def test_stale_stores_of_dead_processes_are_removed(clouds, tmp_path):
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True
    )
    host = regions._host()
    stale = tmp_path / f"{STORE_PREFIX}{host}-{int(dead.stdout)}-abc123"
    alive = tmp_path / f"{STORE_PREFIX}{host}-{os.getppid()}-abc123"  # our parent runs
    other_host = tmp_path / f"{STORE_PREFIX}000000-{int(dead.stdout)}-abc123"
    for folder in (stale, alive, other_host):
        os.makedirs(folder)
        (folder / "0.bin").write_bytes(b"x")
    with open_region_reader(clouds["las"], many_tiles(clouds["las"]), temp_folder=str(tmp_path)):
        assert not stale.exists() and alive.exists() and other_host.exists()
    assert sorted(stores(tmp_path)) == sorted([alive.name, other_host.name])


def test_store_folder_must_exist_and_missing_input_is_named(clouds, tmp_path):
    with pytest.raises(PointCloudError, match="does not exist"):
        open_region_reader(
            clouds["las"], many_tiles(clouds["las"]), temp_folder=str(tmp_path / "no")
        )
    with pytest.raises(PointCloudError, match="does not exist"):
        cloud_extent(str(tmp_path / "missing.laz"))


def test_points_exactly_on_core_and_halo_edges(tmp_path):
    rng = np.random.default_rng(3)
    corners = np.array([[0.0, 0.0, 0.0], [100.0, 50.0, 1.0]])
    extent_points = np.vstack([corners, rng.uniform((0, 0, 0), (100, 50, 1), (N, 3))])
    path = tmp_path / "edges.txt"
    np.savetxt(path, extent_points, fmt="%r")
    tiles = many_tiles(str(path))
    edges = sorted({v for t in tiles for b in (t.core, t.halo) for v in (b.xmin, b.xmax)})
    rows = sorted({v for t in tiles for b in (t.core, t.halo) for v in (b.ymin, b.ymax)})
    on_edges = [(x, y, 0.5) for x in edges for y in rows if 0 <= x <= 100 and 0 <= y <= 50]
    np.savetxt(path, np.vstack([extent_points, on_edges]), fmt="%r")
    whole = read_point_cloud(str(path))
    assert cloud_extent(str(path)).maxs[:2] == (100.0, 50.0)
    owned = np.zeros(whole.n, dtype=int)
    with open_region_reader(str(path), tiles, True, str(tmp_path)) as reader:
        for tile in tiles:
            cloud, index = reader.read_with_index(tile)
            assert np.array_equal(index, np.flatnonzero(tile.in_halo(whole.xyz)))
            np.add.at(owned, index[tile.in_core(cloud.xyz)], 1)
    assert (owned == 1).all() and len(on_edges) > 100


@pytest.mark.parametrize("kind", ["copc", "vpc", "laz"])
def test_threads_share_a_reader(clouds, kind, tmp_path):
    from concurrent.futures import ThreadPoolExecutor

    tiles = many_tiles(clouds[kind])
    with open_region_reader(clouds[kind], tiles, True, str(tmp_path)) as reader:
        alone = [reader.read_with_index(tile)[1] for tile in tiles]
        with ThreadPoolExecutor(4) as pool:
            together = list(pool.map(lambda tile: reader.read_with_index(tile)[1], tiles * 3))
    assert all(np.array_equal(a, b) for a, b in zip(alone * 3, together))

"""Outputs written tile by tile (slopechange/io/tiled_output.py).

A ``.copc.laz`` streamed from 16 tiles passes the same independent checks as the in-memory
writer's (copclib, laspy's CopcReader box queries, header counts and ranges:
test_copc_independent runs its checks on a streamed file too) and holds the same points with
the same attributes; a ``.vpc`` opens in QGIS 3.40 as one layer and reads back equal; a
``.las``, ``.laz`` or text file streamed from tiles holds what the in-memory writer writes.
"""

from __future__ import annotations

import json
import os

import laspy
import numpy as np
import pytest
from brute_force import octree_nodes
from io_checks import (
    UTM42,
    bounds,
    computed_results,
    grid_tiles,
    stored,
    subset,
    textured_slope,
    wkt2,
    write_tiled,
)

from slopechange.engine.progress import Canceled
from slopechange.io import PointCloudError, read_point_cloud, write_point_cloud
from slopechange.io.atomic import OutputTransaction
from slopechange.io.tiled_output import (
    _node_code,
    assign_nodes,
    open_tiled_writer,
    vpc_tile_folder,
)


@pytest.fixture(scope="module")
def big_copc(tmp_path_factory):
    """The 1.2 M-point cloud of test_copc_independent as a COPC streamed from 16 tiles."""
    cloud = textured_slope(1_200_000)
    new = computed_results(cloud.n)
    path = str(tmp_path_factory.mktemp("tiled") / "slope.copc.laz")
    write_tiled(path, cloud, new, crs_wkt=wkt2(UTM42), metadata={"run": "tiled"})
    return path, cloud, new


def sorted_points(path):
    """Every dimension of the file ``path``, its points sorted by X, Y, Z, gps_time."""
    data = laspy.read(path)
    order = np.lexsort([data.gps_time, data.Z, data.Y, data.X])
    return {name: np.asarray(data[name])[order] for name in data.point_format.dimension_names}


def test_tiled_copc_holds_the_points_and_vlrs_of_the_in_memory_copc(big_copc, tmp_path):
    path, cloud, new = big_copc
    in_memory = str(tmp_path / "in_memory.copc.laz")
    write_point_cloud(in_memory, cloud, new, crs_wkt=wkt2(UTM42), metadata={"run": "tiled"})
    tiled, expected = sorted_points(path), sorted_points(in_memory)
    assert list(tiled) == list(expected)
    for name in expected:
        np.testing.assert_array_equal(tiled[name], expected[name], err_msg=name)
    with laspy.open(path) as reader, laspy.open(in_memory) as other:
        names = [(v.user_id, v.record_id, v.record_data_bytes()) for v in reader.header.vlrs[1:]]
        assert names == [
            (v.user_id, v.record_id, v.record_data_bytes()) for v in other.header.vlrs[1:]
        ]
    assert read_point_cloud(path).metadata == {"run": "tiled"}


def test_tiled_copc_nodes_of_the_tiles_are_below_the_coarse_nodes(big_copc):
    """The level-of-detail nodes (depth 0 and 1) hold a thinned sample; each tile's nodes
    start at depth 2, one column of the 4 × 4 grid per tile."""
    path, cloud, _ = big_copc
    with laspy.CopcReader.open(path) as reader:
        entries = reader.root_page.entries
    by_depth = np.bincount(
        [key.level for key in entries], weights=[e.point_count for e in entries.values()]
    )
    assert 0 < by_depth[0] + by_depth[1] < 0.2 * cloud.n
    assert {(key.x, key.y) for key in entries if key.level == 2} == {
        (x, y) for x in range(4) for y in range(4)
    }


def test_text_input_streams_to_copc_with_its_own_scales(tmp_path):
    cloud = textured_slope(50_000, seed=3, las_header=False)
    new = {"distance": np.linspace(-1.0, 1.0, cloud.n)}
    path = str(tmp_path / "text.copc.laz")
    write_tiled(path, cloud, new, tile_depth=1)
    back = read_point_cloud(path)
    order, expected = np.lexsort(back.xyz.T), np.lexsort(cloud.xyz.T)
    np.testing.assert_allclose(back.xyz[order], cloud.xyz[expected], atol=1e-4)
    np.testing.assert_array_equal(back.attributes["distance"][order], new["distance"][expected])
    np.testing.assert_array_equal(
        back.attributes["reflectance"][order], cloud.attributes["reflectance"][expected]
    )


def test_points_of_one_tile_in_two_calls_are_refused(tmp_path):
    cloud = textured_slope(20_000, seed=4)
    path = str(tmp_path / "out.copc.laz")
    with pytest.raises(ValueError, match="earlier tile"):
        with open_tiled_writer(path, cloud, {}, bounds(cloud)) as writer:
            half = np.arange(cloud.n) % 2 == 0
            writer.add_tile(subset(cloud, np.flatnonzero(half)), {})
            writer.add_tile(subset(cloud, np.flatnonzero(~half)), {})
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("extension", ["las", "laz"])
def test_streamed_las_and_laz_equal_the_in_memory_file(tmp_path, extension):
    """Nine tiles of a 3 × 3 grid streamed into a .las or .laz: the in-memory writer's
    points (in another order), header (bounds, counts by return, point format, VLRs with the
    CRS and the metadata) and extra-bytes ranges."""
    cloud = textured_slope(120_000, seed=9)
    new = computed_results(cloud.n, seed=10)
    in_memory, streamed = (str(tmp_path / f"{name}.{extension}") for name in ("whole", "tiled"))
    options = {"crs_wkt": wkt2(UTM42), "metadata": {"run": "streamed"}}
    write_point_cloud(in_memory, cloud, new, **options)
    write_tiled(streamed, cloud, new, grid_tiles(cloud.xyz, 3), **options)
    tiled, expected = sorted_points(streamed), sorted_points(in_memory)
    assert list(tiled) == list(expected)
    for name in expected:
        np.testing.assert_array_equal(tiled[name], expected[name], err_msg=name)
    with laspy.open(streamed) as reader, laspy.open(in_memory) as other:
        header, whole = reader.header, other.header
        assert header.are_points_compressed == (extension == "laz")
        assert (header.point_format.id, header.version) == (whole.point_format.id, whole.version)
        assert header.point_count == whole.point_count == cloud.n
        np.testing.assert_array_equal(header.mins, whole.mins)
        np.testing.assert_array_equal(header.maxs, whole.maxs)
        np.testing.assert_array_equal(
            header.number_of_points_by_return, whole.number_of_points_by_return
        )
        assert [(v.user_id, v.record_id, v.record_data_bytes()) for v in header.vlrs] == [
            (v.user_id, v.record_id, v.record_data_bytes()) for v in whole.vlrs
        ]
    back = read_point_cloud(streamed)
    assert back.metadata == {"run": "streamed"} and back.crs_wkt == UTM42


@pytest.mark.parametrize("extension", ["txt", "csv", "xyz"])
def test_streamed_text_holds_the_lines_of_the_in_memory_file(tmp_path, extension):
    cloud = textured_slope(30_000, seed=11)
    new = computed_results(cloud.n, seed=12)
    in_memory, streamed = (str(tmp_path / f"{name}.{extension}") for name in ("whole", "tiled"))
    write_point_cloud(in_memory, cloud, new)
    write_tiled(streamed, cloud, new, grid_tiles(cloud.xyz, 2))
    with open(in_memory, encoding="utf-8") as a, open(streamed, encoding="utf-8") as b:
        whole, tiled = a.read().splitlines(), b.read().splitlines()
    assert tiled[0] == whole[0] and len(tiled) == cloud.n + 1
    assert tiled[1:] != whole[1:] and sorted(tiled) == sorted(whole)  # tile after tile


def test_streamed_text_takes_a_name_longer_than_las_allows(tmp_path):
    cloud = textured_slope(5_000, seed=14, las_header=False)
    new = {"distance_to_the_nearest_reference_point_m": np.linspace(0.0, 1.0, cloud.n)}
    in_memory, streamed = (str(tmp_path / f"{name}.txt") for name in ("whole", "tiled"))
    write_point_cloud(in_memory, cloud, new)
    write_tiled(streamed, cloud, new, grid_tiles(cloud.xyz, 2))
    with open(in_memory, encoding="utf-8") as a, open(streamed, encoding="utf-8") as b:
        assert sorted(a.read().splitlines()) == sorted(b.read().splitlines())


def test_a_streamed_output_of_no_point_is_refused(tmp_path):
    cloud = textured_slope(1_000, seed=13)
    path = str(tmp_path / "out.laz")
    with pytest.raises(PointCloudError, match="nothing to write"):
        with open_tiled_writer(path, cloud, {}, bounds(cloud)):
            pass
    assert os.listdir(tmp_path) == []


@pytest.fixture(scope="module")
def slope_vpc(tmp_path_factory):
    """A 200 000-point cloud as a VPC of 9 COPC tiles (a 3 × 3 grid)."""
    cloud = textured_slope(200_000, seed=5)
    new = computed_results(cloud.n, seed=6)
    path = str(tmp_path_factory.mktemp("vpc") / "slope.vpc")
    write_tiled(path, cloud, new, grid_tiles(cloud.xyz, 3), crs_wkt=wkt2(UTM42))
    return path, cloud, new


def test_vpc_is_a_stac_collection_of_copc_tiles_in_the_folder_beside_it(slope_vpc):
    path, cloud, _ = slope_vpc
    with open(path, encoding="utf-8") as stream:
        collection = json.load(stream)
    assert collection["type"] == "FeatureCollection" and len(collection["features"]) == 9
    folder = os.path.dirname(path)
    assert sorted(os.listdir(folder)) == ["slope", "slope.vpc"]
    assert vpc_tile_folder(path) == os.path.join(folder, "slope")
    total = 0
    for item in collection["features"]:
        properties = item["properties"]
        href = item["assets"]["data"]["href"]
        assert href.startswith("./slope/") and href.endswith(".copc.laz")
        with laspy.open(os.path.join(folder, href)) as reader:
            header = reader.header
        assert properties["pc:count"] == header.point_count > 0
        np.testing.assert_allclose(properties["proj:bbox"], [*header.mins, *header.maxs])
        assert properties["proj:wkt2"].startswith('PROJCS["WGS 84 / UTM zone 42N"')
        lon0, lat0, _, lon1, lat1, _ = item["bbox"]  # UTM 42N near 69° E, 47° N
        assert 68.0 < lon0 < lon1 < 69.0 and 47.0 < lat0 < lat1 < 47.1
        total += header.point_count
    assert total == cloud.n


def test_vpc_loads_in_qgis_as_one_layer_with_the_attributes(qgis_app, slope_vpc):
    from qgis.core import QgsCoordinateReferenceSystem, QgsPointCloudLayer

    path, cloud, new = slope_vpc
    layer = QgsPointCloudLayer(path, "slope", "vpc")
    assert layer.isValid(), layer.error().summary()
    assert layer.dataProvider().name() == "vpc"
    assert layer.pointCount() == cloud.n
    assert layer.crs() == QgsCoordinateReferenceSystem.fromWkt(UTM42)
    names = {attribute.name() for attribute in layer.attributes().attributes()}
    assert set(new) | {"Classification", "Intensity", "GpsTime"} <= names
    extent, (lo, hi) = layer.extent(), bounds(cloud)
    assert extent.xMinimum() == pytest.approx(lo[0], abs=0.01)
    assert extent.yMaximum() == pytest.approx(hi[1], abs=0.01)


def test_vpc_reads_back_equal(slope_vpc):
    path, cloud, new = slope_vpc
    back = read_point_cloud(path)
    assert back.n == cloud.n and back.crs_wkt == UTM42
    order, expected = np.lexsort(back.xyz.T), np.lexsort(cloud.xyz.T)
    np.testing.assert_array_equal(back.xyz[order], stored(cloud, cloud._header)[expected])
    for name, values in {**cloud.attributes, **new}.items():
        np.testing.assert_array_equal(back.attributes[name][order], values[expected], err_msg=name)


@pytest.mark.parametrize("extension", ["vpc", "copc.laz", "las", "laz", "txt"])
@pytest.mark.parametrize("failure", [Canceled, RuntimeError])
def test_error_or_cancel_after_some_tiles_leaves_nothing(tmp_path, extension, failure):
    cloud = textured_slope(20_000, seed=7)
    path = str(tmp_path / f"out.{extension}")
    with pytest.raises(failure):
        with open_tiled_writer(path, cloud, {}, bounds(cloud), tile_depth=1) as writer:
            writer.add_tile(subset(cloud, np.flatnonzero(grid_tiles(cloud.xyz, 2) == 0)), {})
            raise failure()
    assert os.listdir(tmp_path) == []


def test_outputs_appear_together_when_the_run_commits(tmp_path):
    cloud = textured_slope(20_000, seed=8)
    tiles = grid_tiles(cloud.xyz, 2)
    with OutputTransaction() as transaction:
        write_tiled(str(tmp_path / "change.vpc"), cloud, {}, tiles)
        write_tiled(str(tmp_path / "change.copc.laz"), cloud, {})
        assert not {"change", "change.vpc", "change.copc.laz"} & set(os.listdir(tmp_path))
        transaction.commit()
    assert sorted(os.listdir(tmp_path)) == ["change", "change.copc.laz", "change.vpc"]
    assert read_point_cloud(str(tmp_path / "change.vpc")).n == cloud.n
    assert len(os.listdir(tmp_path / "change")) == 4


def test_a_second_vpc_replaces_the_first_and_its_tiles(tmp_path):
    path = str(tmp_path / "out.vpc")
    first = textured_slope(20_000, seed=9)
    write_tiled(path, first, {}, grid_tiles(first.xyz, 3))
    second = textured_slope(5_000, seed=10)
    write_tiled(path, second, {}, grid_tiles(second.xyz, 2))
    assert sorted(os.listdir(tmp_path)) == ["out", "out.vpc"]
    assert len(os.listdir(tmp_path / "out")) == 4
    assert read_point_cloud(path).n == second.n


def test_a_vpc_inside_a_transaction_replaces_the_first_and_rollback_leaves_nothing(tmp_path):
    cloud = textured_slope(5_000, seed=11)
    write_tiled(str(tmp_path / "out.vpc"), cloud, {}, grid_tiles(cloud.xyz, 2))
    with OutputTransaction() as transaction:
        write_tiled(str(tmp_path / "out.vpc"), cloud, {}, grid_tiles(cloud.xyz, 3))
        transaction.commit()
    assert len(os.listdir(tmp_path / "out")) == 9
    with OutputTransaction():
        write_tiled(str(tmp_path / "new.vpc"), cloud, {}, grid_tiles(cloud.xyz, 2))
    assert sorted(os.listdir(tmp_path)) == ["out", "out.vpc"]


@pytest.mark.parametrize("origin", [0.0, 500_000.123])
def test_node_assignment_equals_the_level_by_level_reference(origin):
    """The compiled node assignment of the streamed COPC gives every point the node and voxel
    of the plain-numpy reference, on points of a smooth surface (denser than a leaf node, so
    that several depths fill) and on a lattice lying on node edges, the root's top included;
    its chunk order holds each node's points together, by voxel."""
    rng = np.random.default_rng(3)
    side = 64.0
    x, y = rng.uniform(0, side / 4, (2, 300_000))  # 300,000 points in one depth-2 column
    surface = np.column_stack([x, y, 10 + 0.3 * x + np.sin(y / 5.0)])
    lattice = np.stack(np.meshgrid(*[np.arange(0, side + 0.5, 0.5)] * 2), -1).reshape(-1, 2)
    edges = np.column_stack([lattice, np.full(len(lattice), 16.0)])
    xyz = np.round(np.vstack([surface, edges]), 3) + origin
    corner = np.full(3, origin)
    depth, keys, voxel, sequence = assign_nodes(xyz, corner, side, 2)
    want_depth, want_keys, want_voxel = octree_nodes(xyz, corner, side, 2)
    np.testing.assert_array_equal(depth, want_depth)
    np.testing.assert_array_equal(keys, want_keys)
    np.testing.assert_array_equal(voxel, want_voxel)
    assert depth.max() >= 3, "several depths below the tile depth are filled"
    assert np.array_equal(np.sort(sequence), np.arange(len(xyz)))
    nodes = np.column_stack([depth, keys, voxel.astype(np.int64)])[sequence]
    code = _node_code(nodes[:, 0], nodes[:, 1:4])
    assert (code[1:] >= code[:-1]).all()
    same_node = code[1:] == code[:-1]
    assert (nodes[1:, 4][same_node] >= nodes[:-1, 4][same_node]).all()

"""Outputs checked by readers nobody here wrote: copclib, laspy's CopcReader and laspy itself.

Our own reader reads what our writer wrote, so it cannot see a node whose points lie outside
its cube, an extra-bytes range that was never filled or a header count that is wrong; these
tests compare each file with a brute-force computation on the points it holds.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import laspy
import numpy as np
import pytest
from io_checks import stored, wkt2, write_tiled
from locations import REPO

from slopechange.io import PointCloud, copc, write_point_cloud


@pytest.fixture(scope="module", params=["written whole", "streamed in tiles"])
def big_copc(request, tmp_path_factory, textured_slope, computed_results, utm42):
    """A 1.2 M-point COPC output whose octree is at least three levels deep, written in
    memory or streamed from 16 tiles of its octree (see io/tiled_output.py)."""
    cloud = textured_slope(1_200_000)
    new = computed_results(cloud.n)
    path = str(tmp_path_factory.mktemp("copc") / "slope.copc.laz")
    if request.param == "written whole":
        write_point_cloud(path, cloud, new, crs_wkt=wkt2(utm42))
    else:
        write_tiled(path, cloud, new, crs_wkt=wkt2(utm42))
    return path, cloud, new


def assert_header_and_ranges_equal_the_data(path, cloud, new):
    """Header counts, points by return, bounds and extra-bytes ranges equal the data."""
    with laspy.open(path) as reader:
        header = reader.header
        data = reader.read()
    assert header.point_count == cloud.n == len(data.points)
    returns = np.asarray(data.return_number)
    assert returns.min() >= 1 and np.asarray(data.number_of_returns).min() >= 1
    by_return = np.bincount(returns, minlength=16)[1:16]
    np.testing.assert_array_equal(header.number_of_points_by_return[:15], by_return)
    xyz = stored(cloud, header)
    np.testing.assert_allclose(header.mins, xyz.min(axis=0), rtol=0, atol=1e-9)
    np.testing.assert_allclose(header.maxs, xyz.max(axis=0), rtol=0, atol=1e-9)
    np.testing.assert_allclose(header.mins, [data.x.min(), data.y.min(), data.z.min()], atol=1e-9)
    structs = {
        s.name.decode().rstrip("\0"): s
        for s in header.vlrs.get("ExtraBytesVlr")[0].extra_bytes_structs
    }
    assert set(new) <= set(structs)
    for name, values in new.items():
        struct = structs[name]
        assert struct.min_is_relevant() and struct.max_is_relevant(), name
        assert struct.min[0] == np.nanmin(values), name
        assert struct.max[0] == np.nanmax(values), name
        assert np.nanmin(np.asarray(data[name])) == np.nanmin(values), name


def test_copclib_reads_every_node_and_validates_spatial_bounds(big_copc):
    copclib = pytest.importorskip("copclib")
    path, cloud, _ = big_copc
    reader = copclib.FileReader(path)
    nodes = reader.GetAllNodes()
    assert max(node.key.d for node in nodes) >= 2  # at least three levels
    assert sum(node.point_count for node in nodes) == cloud.n
    assert sum(len(reader.GetPoints(node)) for node in nodes) == cloud.n
    assert reader.ValidateSpatialBounds()


def test_every_point_lies_in_its_node_cube(big_copc):
    """The same check as copclib's, with laspy's own node bounds and integer coordinates."""
    path, _, _ = big_copc
    with laspy.CopcReader.open(path) as reader:
        root = laspy.copc.Bounds(
            reader.copc_info.center - reader.copc_info.halfsize,
            reader.copc_info.center + reader.copc_info.halfsize,
        )
        outside = 0
        for key, entry in reader.root_page.entries.items():
            points = reader._fetch_and_decompress_points_of_nodes([_node(key, entry)])
            bounds = key.bounds(root)
            xyz = np.column_stack([points.x, points.y, points.z])
            outside += int(((xyz < bounds.mins) | (xyz > bounds.maxs)).any(axis=1).sum())
    assert outside == 0


def _node(key, entry):
    node = laspy.copc.OctreeNode()
    node.key, node.offset, node.byte_size = key, entry.offset, entry.byte_size
    node.point_count = entry.point_count
    return node


@pytest.mark.parametrize(
    "box",
    [
        ((431050.0002, 5210020.0002), (431120.0002, 5210090.0002)),  # 2D: all heights
        ((431000.0002, 5210000.0002, 1230.0002), (431200.0002, 5210140.0002, 1300.0002)),
        ((431149.9998, 5210149.9998, 1200.0002), (431150.5002, 5210150.5002, 1400.0002)),
        ((431290.0002, 5210010.0002), (431300.0002, 5210299.0002)),
    ],
)
def test_copc_box_queries_equal_a_brute_force_filter(big_copc, box):
    """laspy keeps the points whose stored integers lie within the box's rounded integers."""
    path, cloud, _ = big_copc
    mins, maxs = (np.array(b) for b in box)
    with laspy.CopcReader.open(path) as reader:
        points = reader.query(bounds=laspy.copc.Bounds(mins, maxs))
        header = reader.header
    axes = slice(0, len(mins))
    offsets, scales = header.offsets[axes], header.scales[axes]
    integers = np.round((cloud.xyz[:, axes] - offsets) / scales)
    low, high = np.round((mins - offsets) / scales), np.round((maxs - offsets) / scales)
    expected = ((integers >= low) & (integers <= high)).all(axis=1)
    assert expected.sum() > 0
    assert len(points) == expected.sum()
    got = np.column_stack([points.X, points.Y, points.Z])[:, axes]
    np.testing.assert_array_equal(
        got[np.lexsort(got.T)], integers[expected][np.lexsort(integers[expected].T)]
    )


def test_copc_header_and_extra_bytes_ranges_equal_the_data(big_copc):
    assert_header_and_ranges_equal_the_data(*big_copc)


@pytest.mark.parametrize("extension", ["las", "laz", "copc.laz"])
def test_las_and_laz_header_and_extra_bytes_ranges_equal_the_data(
    tmp_path, chunk_points, textured_slope, computed_results, extension
):
    chunk_points(7_000)  # several chunks
    cloud = textured_slope(30_000, seed=4)
    new = computed_results(cloud.n, seed=5)
    path = str(tmp_path / f"out.{extension}")
    write_point_cloud(path, cloud, new)
    assert_header_and_ranges_equal_the_data(path, cloud, new)


@pytest.mark.parametrize("extension", ["las", "laz", "copc.laz"])
def test_all_nan_result_declares_no_range(tmp_path, textured_slope, extension):
    cloud = textured_slope(2000, seed=6)
    path = str(tmp_path / f"out.{extension}")
    write_point_cloud(path, cloud, {"distance": np.full(cloud.n, np.nan, np.float32)})
    (struct,) = laspy.open(path).header.vlrs.get("ExtraBytesVlr")[0].extra_bytes_structs
    assert not struct.min_is_relevant() and not struct.max_is_relevant()


@pytest.mark.parametrize("extension", ["las", "laz", "copc.laz"])
def test_wkt1_input_keeps_its_wkt_byte_for_byte(tmp_path, textured_slope, utm42, extension):
    cloud = textured_slope(1000, seed=2)
    path = str(tmp_path / f"out.{extension}")
    write_point_cloud(path, cloud, {}, crs_wkt=wkt2(utm42))  # as the algorithms pass it
    (vlr,) = laspy.open(path).header.vlrs.get("WktCoordinateSystemVlr")
    assert vlr.string.rstrip("\0") == utm42
    write_point_cloud(path, cloud, {})
    assert laspy.open(path).header.vlrs.get("WktCoordinateSystemVlr")[0].string == utm42


@pytest.mark.parametrize("extension", ["las", "copc.laz"])
def test_crs_given_by_code_is_written_as_wkt1(tmp_path, textured_slope, extension):
    from osgeo import osr

    cloud = textured_slope(1000, seed=3, las_header=False)
    given = osr.SpatialReference()
    given.ImportFromEPSG(32633)
    path = str(tmp_path / f"out.{extension}")
    write_point_cloud(path, cloud, {}, crs_wkt=given.ExportToWkt(["FORMAT=WKT2_2019"]))
    written = laspy.open(path).header.vlrs.get("WktCoordinateSystemVlr")[0].string.rstrip("\0")
    assert written.startswith('PROJCS["WGS 84 / UTM zone 33N"')
    back = osr.SpatialReference()
    back.ImportFromWkt(written)
    assert back.IsSame(given)


@pytest.mark.parametrize("extension", ["las", "laz", "copc.laz"])
def test_text_input_gets_first_of_one_return(tmp_path, textured_slope, extension):
    cloud = textured_slope(5000, seed=7, las_header=False)
    path = str(tmp_path / f"out.{extension}")
    write_point_cloud(path, cloud, {"distance": np.zeros(cloud.n, np.float32)})
    data = laspy.read(path)
    assert (data.return_number == 1).all() and (data.number_of_returns == 1).all()
    assert data.header.number_of_points_by_return[0] == cloud.n
    assert data.header.number_of_points_by_return[1:].sum() == 0


def test_text_input_copc_points_lie_in_their_nodes_after_rounding(
    tmp_path, monkeypatch, slope_origin
):
    """Text coordinates finer than the 0.1 mm LAS grid: the octree must use the stored values.

    The cloud spans 10.0003 m in x, so the depth-2 cubes meet at x = 2.500075 m; points at
    2.50006 m lie below that edge but are stored at 2.5001 m, above it.
    """
    monkeypatch.setattr(copc, "LEAF_POINTS", 2_000)
    rng = np.random.default_rng(8)
    x, y = rng.uniform(0.0, 10.0003, (2, 60_000))
    x[:2], x[2:5000] = (0.0, 10.0003), 2.50006
    z = 0.3 * x + rng.normal(0.0, 0.01, x.size)
    cloud = PointCloud(np.column_stack([x, y, z]) + slope_origin, {}, None, {}, "points.txt")
    path = str(tmp_path / "out.copc.laz")
    write_point_cloud(path, cloud, {})
    copclib = pytest.importorskip("copclib")
    reader = copclib.FileReader(path)
    assert max(node.key.d for node in reader.GetAllNodes()) >= 2
    assert reader.ValidateSpatialBounds()


FULL_DISK = textwrap.dedent(
    """
    import resource, signal, sys
    import numpy as np
    from slopechange.io import PointCloud, write_point_cloud
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (200_000, 200_000))
    rng = np.random.default_rng(0)
    cloud = PointCloud(rng.uniform(0, 100, (300_000, 3)), {}, None, {}, "in.txt")
    try:
        write_point_cloud(sys.argv[1], cloud, {"distance": rng.normal(size=cloud.n)})
    except OSError as error:  # a PointCloudError that derived from OSError would land here
        print(type(error).__name__, "|", error)
    except Exception as error:
        print(type(error).__name__, "|", error)
    """
)


@pytest.mark.parametrize("extension", ["las", "laz", "copc.laz", "txt"])
def test_full_disk_while_writing_gives_a_plain_message_and_leaves_nothing(tmp_path, extension):
    path = tmp_path / f"result.{extension}"
    completed = subprocess.run(
        [sys.executable, "-c", FULL_DISK, str(path)],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": REPO},
        timeout=300,
    )
    assert "Traceback" not in completed.stderr, completed.stderr
    kind, _, message = completed.stdout.partition(" | ")
    assert kind == "PointCloudError", completed.stdout
    assert "result." in message and "disk" in message and "\n" not in message.strip()
    assert os.listdir(tmp_path) == []


def _file_size_limit(limit_bytes):
    """For a child process: files may not grow beyond ``limit_bytes`` (EFBIG, as a full disk)."""
    import resource
    import signal

    def apply():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))

    return apply


def test_full_disk_in_qgis_process_is_one_plain_message(qgis_process_env, tmp_path):
    from clouds import plane_points, write_las

    source = write_las(tmp_path / "plane.las", plane_points(30.0, 90.0, n=80_000, noise=0.01))
    output = tmp_path / "out" / "morphometry.copc.laz"
    output.parent.mkdir()
    completed = subprocess.run(
        ["qgis_process", "--json", "run", "slopechange:morphometry", "--"]
        + [f"INPUT={source}", "CUBE_HALF_SIDE=1.0", f"OUTPUT={output}"],
        env=qgis_process_env,
        capture_output=True,
        text=True,
        timeout=600,
        preexec_fn=_file_size_limit(1_000_000),
    )
    assert completed.returncode == 1, completed.stdout + completed.stderr
    assert "Traceback" not in completed.stderr and "disk" in completed.stderr
    assert "morphometry.copc.laz" in completed.stderr
    assert os.listdir(output.parent) == []

"""Point cloud reading and writing: LAS/LAZ/COPC/text round trips, errors, atomicity."""

from __future__ import annotations

import datetime
import json
import os
import struct

import laspy
import numpy as np
import pytest
from locations import SHARED_DATA, needs_shared_data

from slopechange.engine.progress import Canceled, Progress
from slopechange.io import (
    PointCloud,
    PointCloudError,
    copc,
    file_survey_date,
    is_geographic,
    output_format,
    read_point_cloud,
    survey_date,
    vertical_unit_factor,
    write_point_cloud,
)

DATA = SHARED_DATA
HEXBIN = os.path.join(DATA, "pdal_hexbin_crop_mountain_als", "hexbin-crop.las")
AUTZEN = os.path.join(DATA, "pdal_autzen_bmx_2010_2023", "autzen-bmx-2010.las")
OUTCROP = os.path.join(DATA, "cloudcompare_qcompass_rock_outcrop", "example_data.laz")
UTM42 = 'PROJCS["WGS 84 / UTM zone 42N",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],PARAMETER["central_meridian",69],PARAMETER["scale_factor",0.9996],PARAMETER["false_easting",500000],UNIT["metre",1],AUTHORITY["EPSG","32642"]]'  # noqa: E501


def synthetic_las(path, n, point_format=1, version="1.2", seed=0):
    """A LAS file of ``n`` random points with classification, intensity and gps_time."""
    rng = np.random.default_rng(seed)
    header = laspy.LasHeader(version=version, point_format=point_format)
    header.scales, header.offsets = np.full(3, 0.001), np.array([600000.0, 5100000.0, 0.0])
    header.creation_date = datetime.date(2021, 6, 30)
    data = laspy.LasData(header)
    data.x = np.round(rng.uniform(600000, 600100, n), 3)
    data.y = np.round(rng.uniform(5100000, 5100050, n), 3)
    data.z = np.round(rng.uniform(800, 830, n), 3)
    data.intensity = rng.integers(0, 65535, n)
    data.classification = rng.integers(0, 20, n)
    data.return_number = rng.integers(1, 4, n)
    data.number_of_returns = np.full(n, 3)
    data.gps_time = rng.uniform(0, 1000, n)
    if point_format < 6:
        data.scan_angle_rank = rng.integers(-30, 30, n)
    else:
        data.scan_angle = rng.integers(-5000, 5000, n)
    data.write(path)
    return path


def extra_bytes_no_data(path):
    """No-data values by extra-bytes name, from the raw VLR (laspy does not read them)."""
    with open(path, "rb") as f:
        head = f.read(375)
        (size,) = struct.unpack_from("<H", head, 94)
        (count,) = struct.unpack_from("<I", head, 100)
        f.seek(size)
        for _ in range(count):
            _, user, record, length, _ = struct.unpack("<H16sHH32s", f.read(54))
            data = f.read(length)
            if user.rstrip(b"\0") == b"LASF_Spec" and record == 4:
                vlr = laspy.vlrs.known.ExtraBytesVlr()
                vlr.parse_record_data(data)
                return {s.format_name(): s.no_data for s in vlr.extra_bytes_structs}
    return {}


def assert_same_points(written, original, tolerance=0.0):
    """Same points and input dimensions, whatever the order the file stores them in."""
    assert written.n == original.n
    shared = [k for k in original.attributes if k in written.attributes]

    def order(cloud):  # by x, y, z, then the other dimensions (duplicate points)
        columns = [np.round(cloud.xyz[:, i] / max(tolerance, 1e-6)) for i in range(3)]
        return np.lexsort([cloud.attributes[k] for k in shared[::-1]] + columns[::-1])

    order_w, order_o = order(written), order(original)
    np.testing.assert_allclose(written.xyz[order_w], original.xyz[order_o], atol=tolerance, rtol=0)
    for name, values in original.attributes.items():
        if name == "scan_angle_rank" and name not in written.attributes:
            np.testing.assert_allclose(
                written.attributes["scan_angle"][order_w] * 0.006, values[order_o], atol=0.003
            )
        else:
            np.testing.assert_array_equal(written.attributes[name][order_w], values[order_o])
    return order_w, order_o


@pytest.mark.parametrize("extension", ["las", "laz", "copc.laz"])
@pytest.mark.parametrize("point_format,version", [(1, "1.2"), (3, "1.2"), (6, "1.4"), (7, "1.4")])
def test_las_round_trip_keeps_points_dims_and_adds_results(
    tmp_path, computed_results, extension, point_format, version
):
    source = read_point_cloud(synthetic_las(str(tmp_path / "in.las"), 3000, point_format, version))
    new = computed_results(source.n)
    path = str(tmp_path / f"out.{extension}")
    write_point_cloud(path, source, new, metadata={"run": "test", "cube": 1.5}, crs_wkt=UTM42)
    written = read_point_cloud(path)

    order_w, order_o = assert_same_points(written, source)
    for name, values in new.items():
        assert written.attributes[name].dtype == values.dtype
        np.testing.assert_array_equal(written.attributes[name][order_w], values[order_o])
    assert written.metadata == {"run": "test", "cube": 1.5}
    assert written.crs_wkt == UTM42
    assert survey_date(written) == datetime.date(2021, 6, 30)
    assert file_survey_date(path) == datetime.date(2021, 6, 30)
    header = laspy.open(path).header
    expected_format = (
        point_format if extension != "copc.laz" else {1: 6, 3: 7}.get(point_format, point_format)
    )
    assert header.point_format.id == expected_format
    assert header.scales.tolist() == [0.001] * 3
    if str(header.version) == "1.4":
        assert header.global_encoding.wkt
    no_data = extra_bytes_no_data(path)
    assert np.isnan(no_data["distance"][0]) and np.isnan(no_data["lod95"][0])
    assert no_data["neighbours"] is None and no_data["significant"] is None


def test_existing_output_is_replaced_and_links_to_the_input_refused(tmp_path):
    cloud = PointCloud(np.ones((2, 3)), {}, None, {}, "computed in memory")
    out = tmp_path / "out.txt"
    out.write_text("old")
    write_point_cloud(str(out), cloud, {"d": np.zeros(2)})
    assert out.read_text().splitlines()[0] == "x y z d"
    source = synthetic_las(str(tmp_path / "in.las"), 10)
    os.symlink(source, tmp_path / "link.las")
    with pytest.raises(PointCloudError, match="is the input point cloud"):
        write_point_cloud(str(tmp_path / "link.las"), read_point_cloud(source), {})


def test_new_attribute_replaces_existing_one_of_same_name(tmp_path):
    source = read_point_cloud(synthetic_las(str(tmp_path / "in.las"), 100))
    first = str(tmp_path / "first.laz")
    write_point_cloud(first, source, {"distance": np.zeros(100, np.float32)})
    again = read_point_cloud(first)
    second = str(tmp_path / "second.laz")
    write_point_cloud(second, again, {"distance": np.ones(100), "classification": np.full(100, 7)})
    written = read_point_cloud(second)
    assert [d.name for d in laspy.open(second).header.point_format.extra_dimensions] == ["distance"]
    assert written.attributes["distance"].dtype == np.float64
    assert (written.attributes["distance"] == 1).all()
    assert (written.attributes["classification"] == 7).all()


def test_metadata_and_crs_default_to_the_input(tmp_path):
    source = read_point_cloud(synthetic_las(str(tmp_path / "in.las"), 50))
    first = str(tmp_path / "a.copc.laz")
    write_point_cloud(first, source, {}, metadata={"step": "morphometry"}, crs_wkt=UTM42)
    second = str(tmp_path / "b.las")
    write_point_cloud(second, read_point_cloud(first), {})
    written = read_point_cloud(second)
    assert written.metadata == {"step": "morphometry"}
    assert written.crs_wkt == UTM42


@needs_shared_data
@pytest.mark.parametrize("path", [HEXBIN, AUTZEN, OUTCROP])
def test_real_files_round_trip_through_copc(tmp_path, path):
    source = read_point_cloud(path)
    out = str(tmp_path / "out.copc.laz")
    write_point_cloud(out, source, {"distance": np.linspace(0, 1, source.n, dtype=np.float32)})
    written = read_point_cloud(out)
    assert_same_points(written, source)
    assert written.crs_wkt == source.crs_wkt
    with laspy.CopcReader.open(out) as reader:
        points = reader.query()
    np.testing.assert_array_equal(np.sort(points.X), np.sort(laspy.read(path).X))


@needs_shared_data
def test_real_file_crs_units_and_dates():
    hexbin, autzen = read_point_cloud(HEXBIN), read_point_cloud(AUTZEN)
    assert 'AUTHORITY["EPSG","32642"]' in hexbin.crs_wkt
    assert vertical_unit_factor(hexbin.crs_wkt) == (1.0, 1.0)
    assert vertical_unit_factor(autzen.crs_wkt) == (1.0, 1200.0 / 3937.0)
    assert survey_date(hexbin) == datetime.date(2014, 12, 15)
    assert hexbin.attributes["classification"].shape == (hexbin.n,)


@needs_shared_data
def test_crs_from_geotiff_keys_only(tmp_path):
    pytest.importorskip("pyproj")
    data = laspy.read(HEXBIN)
    data.header.vlrs = [v for v in data.header.vlrs if v.record_id != 2112]
    data.write(str(tmp_path / "keys.las"))
    cloud = read_point_cloud(str(tmp_path / "keys.las"))
    assert "UTM zone 42N" in cloud.crs_wkt
    out = str(tmp_path / "out.copc.laz")
    write_point_cloud(out, cloud, {})
    header = laspy.open(out).header
    assert [v.user_id for v in header.vlrs].count("LASF_Projection") == 1  # WKT only
    assert read_point_cloud(out).crs_wkt == cloud.crs_wkt


@pytest.mark.parametrize("n", [1, 10, 100_000])
def test_copc_matches_copc_reader(tmp_path, n):
    rng = np.random.default_rng(n)
    header = laspy.LasHeader(version="1.4", point_format=6)
    header.scales, header.offsets = np.full(3, 0.001), np.zeros(3)
    xyz = rng.integers(-200_000, 200_000, (n, 3)) * 0.001  # as laspy scales X, Y, Z
    cloud = PointCloud(xyz, {"gps_time": rng.uniform(0, 9, n)}, None, {}, "memory", header)
    path = str(tmp_path / "out.copc.laz")
    write_point_cloud(path, cloud, {"distance": xyz[:, 2].astype(np.float32)})
    with laspy.CopcReader.open(path) as reader:
        points = reader.query()
        info = reader.copc_info
        nodes = reader.root_page.entries
    got = np.column_stack([points.x, points.y, points.z])
    np.testing.assert_array_equal(got[np.lexsort(got.T)], xyz[np.lexsort(xyz.T)])
    np.testing.assert_array_equal(points["distance"], np.asarray(points.z).astype(np.float32))
    assert sum(e.point_count for e in nodes.values()) == n
    assert info.gps_min == cloud.attributes["gps_time"].min()
    assert (n > copc.LEAF_POINTS) == (len(nodes) > 1)


def test_octree_nodes_nest_and_sample_coarse_to_fine():
    xyz = np.random.default_rng(3).uniform(0, 100, (300_000, 3))
    tree = copc.build_octree(xyz)
    keys = {tuple(k) for k in tree.keys.tolist()}
    assert len(keys) > 8 and tree.counts.sum() == len(xyz)
    for depth, x, y, z in keys:
        assert depth == 0 or (depth - 1, x // 2, y // 2, z // 2) in keys
    assert sorted(tree.order.tolist()) == list(range(len(xyz)))
    assert tree.counts[0] <= copc.GRID**3


def test_octree_points_lie_in_their_node_cubes_at_every_depth():
    rng = np.random.default_rng(4)
    x, y = rng.uniform(0, 100, (2, 600_000))
    xyz = np.column_stack([x, y, 0.3 * x + np.sin(y)])
    tree = copc.build_octree(xyz)
    assert tree.keys[:, 0].max() >= 2
    key = tree.keys[np.repeat(np.arange(len(tree.counts)), tree.counts)]
    side = 2.0 * tree.halfsize / 2.0 ** key[:, :1]
    low = tree.center - tree.halfsize + key[:, 1:] * side
    points = xyz[tree.order]
    assert ((points >= low - 1e-9) & (points <= low + side + 1e-9)).all()


@pytest.mark.parametrize(
    "text,names",
    [
        ("x y z\n1 2 3\n4 5 6.5\n", []),
        ("1 2 3 0.5 7\n4 5 6.5 0.25 8\n", ["column_4", "column_5"]),
        ("X,Y,Z,distance\n1,2,3,nan\n4,5,6.5,0.25\n", ["distance"]),
        ("//X,Y,Z,R,G,B\n1,2,3,10,20,30\n4,5,6.5,11,21,31\n", ["R", "G", "B"]),
        ('"X";"Y";"Z";"M3C2 distance"\n1;2;3;0.5\n4;5;6.5;0.25\n', ["M3C2 distance"]),
        ("x\ty\tz\tI\n1\t2\t3\t4\n\n4\t5\t6.5\t9\n", ["I"]),
        ("# X Y Z\n  1 2 3\n4   5 6.5\n", []),
    ],
)
def test_text_variants(tmp_path, text, names):
    path = tmp_path / "points.txt"
    path.write_text(text)
    cloud = read_point_cloud(str(path))
    np.testing.assert_array_equal(cloud.xyz, [[1, 2, 3], [4, 5, 6.5]])
    assert list(cloud.attributes) == names
    assert cloud.crs_wkt is None and cloud.metadata == {} and survey_date(cloud) is None


def test_text_columns_in_any_order(tmp_path):
    path = tmp_path / "points.csv"
    path.write_text("id,z,y,x\n1,3,2,1\n2,6,5,4\n")
    cloud = read_point_cloud(str(path))
    np.testing.assert_array_equal(cloud.xyz, [[1, 2, 3], [4, 5, 6]])
    assert list(cloud.attributes) == ["id"]


def test_text_to_las_and_back_to_text(tmp_path, computed_results):
    rng = np.random.default_rng(5)
    xyz = np.round(rng.uniform(0, 1000, (500, 3)) + [431000, 5210000, 1200], 4)
    table = np.column_stack([xyz, rng.normal(size=500)])
    source_path = tmp_path / "scan.txt"
    np.savetxt(source_path, table, fmt="%.4f %.4f %.4f %.6f", header="X Y Z Rf", comments="")
    source = read_point_cloud(str(source_path))
    las = str(tmp_path / "scan.copc.laz")
    write_point_cloud(las, source, computed_results(500))
    header = laspy.open(las).header
    from_las = read_point_cloud(las)
    assert header.point_format.id == 6 and header.point_count == 500
    np.testing.assert_array_equal(header.mins, from_las.xyz.min(axis=0))
    np.testing.assert_array_equal(header.maxs, from_las.xyz.max(axis=0))
    assert_same_points(from_las, source, tolerance=5e-5)
    text = str(tmp_path / "out.txt")
    write_point_cloud(text, from_las, {"extra": np.full(500, np.nan, np.float32)})
    first_line = open(text).readline().split()
    assert first_line[:3] == ["x", "y", "z"] and first_line[-1] == "extra" and "Rf" in first_line
    back = read_point_cloud(text)
    np.testing.assert_allclose(back.xyz, from_las.xyz, atol=5e-5, rtol=0)
    np.testing.assert_allclose(back.attributes["lod95"], from_las.attributes["lod95"], rtol=1e-9)
    assert np.isnan(back.attributes["extra"]).all()
    assert "nan" in open(text).read().split("\n")[1]


def expect_error(path, *words):
    with pytest.raises(PointCloudError) as error:
        read_point_cloud(str(path))
    for word in words:
        assert word in str(error.value)


def test_read_errors(tmp_path, monkeypatch):
    expect_error(tmp_path / "missing.las", "does not exist")
    (tmp_path / "junk.las").write_bytes(b"not a point cloud at all" * 20)
    expect_error(tmp_path / "junk.las", "not a readable LAS/LAZ file", "damaged")
    truncated = synthetic_las(str(tmp_path / "t.laz"), 50_000)
    with open(truncated, "r+b") as f:
        f.truncate(os.path.getsize(truncated) // 2)
    expect_error(truncated, "truncated")
    empty = laspy.LasData(laspy.LasHeader(version="1.4", point_format=6))
    empty.write(str(tmp_path / "empty.las"))
    expect_error(tmp_path / "empty.las", "contains no points")
    (tmp_path / "words.txt").write_text("a b c\nd e f\n")
    expect_error(tmp_path / "words.txt", "not numeric x y z")
    (tmp_path / "two.txt").write_text("1 2\n3 4\n")
    expect_error(tmp_path / "two.txt", "three numeric columns")
    (tmp_path / "only_header.txt").write_text("x y z\n")
    expect_error(tmp_path / "only_header.txt", "contains no points")
    (tmp_path / "cloud.e57").write_bytes(b"x")
    expect_error(tmp_path / "cloud.e57", "unknown point cloud extension")
    synthetic_las(str(tmp_path / "ok.laz"), 10)
    monkeypatch.setattr(laspy.LazBackend, "detect_available", staticmethod(lambda: ()))
    expect_error(tmp_path / "ok.laz", "pip install lazrs")


def test_write_errors(tmp_path):
    path = synthetic_las(str(tmp_path / "in.las"), 10)
    cloud = read_point_cloud(path)
    with pytest.raises(PointCloudError, match="is the input point cloud"):
        write_point_cloud(path, cloud, {})
    with pytest.raises(ValueError, match="does not exist"):
        write_point_cloud(str(tmp_path / "no" / "out.las"), cloud, {})
    with pytest.raises(PointCloudError, match="has .* values for 10 points"):
        write_point_cloud(str(tmp_path / "out.las"), cloud, {"distance": np.zeros(3)})
    with pytest.raises(PointCloudError, match="cannot be stored"):
        write_point_cloud(str(tmp_path / "out.las"), cloud, {"label": np.full(10, "a")})
    assert os.listdir(tmp_path) == ["in.las"]


@pytest.mark.parametrize("extension", ["las", "laz", "copc.laz", "txt"])
def test_cancel_mid_write_leaves_no_file(
    tmp_path, monkeypatch, chunk_points, computed_results, extension
):
    chunk_points(1000)
    monkeypatch.setattr(copc, "LEAF_POINTS", 1000)
    cloud = read_point_cloud(synthetic_las(str(tmp_path / "in.las"), 20_000))
    steps = []
    progress = Progress(report=steps.append, is_canceled=lambda: len(steps) >= 3)
    out = tmp_path / f"out.{extension}"
    with pytest.raises(Canceled):
        write_point_cloud(str(out), cloud, computed_results(cloud.n), progress=progress)
    assert os.listdir(tmp_path) == ["in.las"]
    out.write_text("old result")
    with pytest.raises(Canceled):
        write_point_cloud(str(out), cloud, {}, progress=Progress(is_canceled=lambda: True))
    assert out.read_text() == "old result" and sorted(os.listdir(tmp_path)) == [
        "in.las",
        out.name,
    ]


def test_read_reports_progress_and_cancels(tmp_path, chunk_points):
    chunk_points(1000)
    path = synthetic_las(str(tmp_path / "in.laz"), 5000)
    steps = []
    read_point_cloud(path, Progress(report=steps.append))
    assert steps == [20.0, 40.0, 60.0, 80.0, 100.0]
    with pytest.raises(Canceled):
        read_point_cloud(path, Progress(is_canceled=lambda: True))
    text = tmp_path / "in.txt"
    text.write_text("x y z\n" + "1.5 2.5 3.5\n" * 2500)
    steps.clear()
    read_point_cloud(str(text), Progress(report=steps.append))
    assert len(steps) == 3 and steps[-1] == pytest.approx(100.0, abs=0.1)


def test_output_format():
    assert output_format("/a/b.COPC.LAZ") == "copc"
    assert [output_format(f"x.{e}") for e in ("las", "laz", "txt", "csv", "xyz", "asc")] == [
        "las",
        "laz",
        "text",
        "text",
        "text",
        "text",
    ]
    with pytest.raises(PointCloudError, match="unknown point cloud extension"):
        output_format("x.ply")


COMPOUND_WKT2 = (
    'COMPOUNDCRS["ETRS89 / UTM 32N + DHHN2016",PROJCRS["ETRS89 / UTM zone 32N",BASEGEOGCRS['
    '"ETRS89",DATUM["ETRS89",ELLIPSOID["GRS 1980",6378137,298.257222101,LENGTHUNIT["metre",1]]],'
    'ANGLEUNIT["degree",0.0174532925199433]],CONVERSION["UTM zone 32N",METHOD["Transverse '
    'Mercator"]],CS[Cartesian,2],AXIS["easting",east,LENGTHUNIT["metre",1]],AXIS["northing",'
    'north,LENGTHUNIT["metre",1]]],VERTCRS["DHHN2016 height (ft)",VDATUM["DHHN2016"],'
    'CS[vertical,1],AXIS["gravity-related height (H)",up,LENGTHUNIT["foot",0.3048]]],'
    'ID["EPSG",1234]]'
)


@pytest.mark.parametrize(
    "wkt,factors,geographic",
    [
        (None, (1.0, 1.0), False),
        ("garbage [", (1.0, 1.0), False),
        (UTM42, (1.0, 1.0), False),
        (
            UTM42.replace('UNIT["metre",1]', 'UNIT["US survey foot",0.3048006096]'),
            (1200 / 3937, 1200 / 3937),
            False,
        ),
        (COMPOUND_WKT2, (1.0, 0.3048), False),
        (
            'GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.25]],'
            'UNIT["degree",0.0174532925199433]]',
            (0.0174532925199433, 1.0),
            True,
        ),
        (
            'GEOGCRS["WGS 84",DATUM["World Geodetic System 1984",ELLIPSOID["WGS 84",6378137,'
            '298.257223563]],CS[ellipsoidal,2],AXIS["latitude",north,ANGLEUNIT["degree",'
            '0.0174532925199433]],AXIS["longitude",east,ANGLEUNIT["degree",0.0174532925199433]]]',
            (0.0174532925199433, 1.0),
            True,
        ),
    ],
)
def test_vertical_unit_factor(wkt, factors, geographic):
    assert vertical_unit_factor(wkt) == pytest.approx(factors)
    assert is_geographic(wkt) == geographic


def test_metadata_vlr_is_plain_json(tmp_path):
    cloud = read_point_cloud(synthetic_las(str(tmp_path / "in.las"), 10))
    out = str(tmp_path / "out.laz")
    write_point_cloud(out, cloud, {}, metadata={"cube_size_m": 2.0})
    vlrs = [v for v in laspy.open(out).header.vlrs if v.user_id == "SlopeChange"]
    assert len(vlrs) == 1 and vlrs[0].record_id == 1
    assert json.loads(vlrs[0].record_data) == {"cube_size_m": 2.0}


def _write_tiles(folder, cloud, count):
    """``cloud`` split into ``count`` LAZ files in ``folder``; returns their names."""
    os.makedirs(folder, exist_ok=True)
    names = []
    for number, part in enumerate(np.array_split(np.arange(cloud.n), count)):
        tile = PointCloud(
            cloud.xyz[part], {k: v[part] for k, v in cloud.attributes.items()}, None, {}, ""
        )
        names.append(f"{number}-0-0-0.laz")
        write_point_cloud(os.path.join(folder, names[-1]), tile, {}, crs_wkt=None)
    return names


def test_entwine_point_tiles_and_virtual_point_clouds_are_read_whole(tmp_path):
    import json

    source = read_point_cloud(synthetic_las(str(tmp_path / "in.las"), 5000))
    wkt = 'PROJCS["WGS 84 / UTM zone 33N"]'
    _write_tiles(tmp_path / "ept" / "ept-data", source, 3)
    (tmp_path / "ept" / "ept.json").write_text(
        json.dumps({"dataType": "laszip", "srs": {"wkt": wkt}}), encoding="utf-8"
    )
    names = _write_tiles(tmp_path / "vpc", source, 2)
    features = [
        {"assets": {"data": {"href": name}}, "properties": {"proj:wkt2": wkt}} for name in names
    ]
    (tmp_path / "vpc" / "cloud.vpc").write_text(
        json.dumps({"type": "FeatureCollection", "features": features}), encoding="utf-8"
    )
    for path in (tmp_path / "ept" / "ept.json", tmp_path / "vpc" / "cloud.vpc"):
        cloud = read_point_cloud(str(path))
        assert cloud.n == source.n and cloud.crs_wkt == wkt
        assert np.allclose(np.sort(cloud.xyz[:, 0]), np.sort(source.xyz[:, 0]), atol=1e-3)
        assert "intensity" in cloud.attributes
        output = str(path) + ".copc.laz"
        write_point_cloud(output, cloud, {"distance": np.zeros(cloud.n, np.float32)})
        assert read_point_cloud(output).n == source.n
    (tmp_path / "ept" / "ept.json").write_text('{"dataType": "binary"}', encoding="utf-8")
    with pytest.raises(PointCloudError, match="only LAZ data"):
        read_point_cloud(str(tmp_path / "ept" / "ept.json"))


def test_text_points_without_numbers_are_named(tmp_path):
    path = tmp_path / "holes.txt"
    path.write_text("x y z\n1 2 3\n4 nan 6\n7 8 9\n", encoding="utf-8")
    with pytest.raises(PointCloudError, match="1 points whose x, y or z is not a number.*line 3"):
        read_point_cloud(str(path))


def test_csv_output_is_comma_separated_and_keeps_the_input_precision(tmp_path):
    cloud = read_point_cloud(synthetic_las(str(tmp_path / "in.las"), 100))
    path = str(tmp_path / "out.csv")
    write_point_cloud(path, cloud, {"distance": np.zeros(cloud.n, np.float32)})
    with open(path, encoding="utf-8") as text:
        header = text.readline().strip().split(",")
    assert header[:3] == ["x", "y", "z"] and "distance" in header
    again = read_point_cloud(path)
    scale = float(np.min(cloud._header.scales))
    assert np.allclose(np.sort(again.xyz[:, 0]), np.sort(cloud.xyz[:, 0]), atol=scale)


def test_structures_read_from_files_are_checked(tmp_path):
    source = read_point_cloud(synthetic_las(str(tmp_path / "in.las"), 100))
    data = laspy.read(str(tmp_path / "in.las"))
    for payload in (b"[1, 2]", b"not json {"):
        data.header.vlrs = [laspy.VLR("SlopeChange", 1, "Slope Change metadata", payload)]
        data.write(str(tmp_path / "listed.las"))
        cloud = read_point_cloud(str(tmp_path / "listed.las"))  # the points are fine
        assert cloud.metadata == {} and cloud.n == 100
        assert "listed.las" in cloud.metadata.warning and "is ignored" in cloud.metadata.warning
    names = _write_tiles(tmp_path / "ept" / "ept-data", source, 1)
    cases = {
        "ept/ept.json": ('[{"dataType": "laszip"}]', "ept.json' holds a JSON list"),
        "ept/ept2.json": ('{"srs": {"wkt": ""}}', "has no 'dataType'"),
        "ept/ept3.json": ('{"dataType": "laszip", "srs": "EPSG:2056"}', "'srs' that is not"),
        "ept/cloud.vpc": ('{"type": "Feature", "features": {}}', "FeatureCollection"),
        "ept/cloud2.vpc": (
            json.dumps({"type": "FeatureCollection", "features": [{"assets": {"data": {}}}]}),
            "Feature 1 of .* assets each have an 'href'",
        ),
        "ept/cloud3.vpc": (
            json.dumps({"type": "FeatureCollection", "features": ["0-0-0-0.laz"]}),
            "Feature 1 of .*STAC item",
        ),
    }
    for name, (text, message) in cases.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
        with pytest.raises(PointCloudError, match=message):
            read_point_cloud(str(tmp_path / name))
    good = {"type": "FeatureCollection", "features": [{"assets": {"d": {"href": names[0]}}}]}
    (tmp_path / "ept" / "ept-data" / "good.vpc").write_text(json.dumps(good), encoding="utf-8")
    assert read_point_cloud(str(tmp_path / "ept" / "ept-data" / "good.vpc")).n == 100

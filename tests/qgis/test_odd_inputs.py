"""Odd inputs get a plain message or a warning, through processing.run (issue 24, items 8, 9,
11, 12, 15, 16 and 17): an ept.json that holds a JSON list or broken counts, a Slope Change metadata
record that is a JSON list (the cloud is read, with a warning), and the rule for a VPC's
hrefs: relative to the VPC's folder, inside it; a URL, an absolute path or ``../`` refused;
Clean Cloud's exclusion areas (an empty layer excludes nothing, lines are named as exclusion
areas) and a SOR k above the point count; self-intersecting polygons repaired, with a
warning."""

import json
import os

import laspy
import numpy as np
import pytest
from clouds import ORIGIN, plane_points, write_las


def _run(algorithm, parameters, feedback=None):
    import processing

    return processing.run(f"slopechange:{algorithm}", parameters, feedback=feedback)


def _refusal(parameters):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException) as refused:
        _run("morphometry", {"CUBE_HALF_SIDE": 1, "OUTPUT": "TEMPORARY_OUTPUT", **parameters})
    message = str(refused.value)
    assert "Unexpected" not in message and "Traceback" not in message, message
    return message


@pytest.mark.parametrize("memory_limit", [2, 0.002])
def test_an_ept_json_that_holds_a_list_is_named_so(qgis_app, tmp_path, memory_limit):
    ept = tmp_path / "ept.json"
    ept.write_text(json.dumps([{"dataType": "laszip"}]))
    message = _refusal(
        {"INPUT": str(ept), "OUTPUT": str(tmp_path / "m.copc.laz"), "MEMORY_LIMIT": memory_limit}
    )
    assert "holds a JSON list, not the JSON object of an EPT" in message
    assert os.listdir(tmp_path) == ["ept.json"]


def _vpc(folder, name, hrefs, **properties):
    items = [
        {"type": "Feature", "assets": {"data": {"href": href}}, "properties": properties}
        for href in hrefs
    ]
    path = folder / name
    path.write_text(json.dumps({"type": "FeatureCollection", "features": items}))
    return str(path)


def test_a_vpc_with_counts_that_are_not_numbers_is_read_from_its_files(qgis_app, tmp_path):
    write_las(tmp_path / "a.las", plane_points(20, 120, n=2000, noise=0.01))
    vpc = _vpc(tmp_path, "s.vpc", ["./a.las"], **{"pc:count": [2000], "proj:bbox": ["a"] * 6})
    result = _run(
        "morphometry",
        {"INPUT": vpc, "CUBE_HALF_SIDE": 1, "MEMORY_LIMIT": 0.002, "OUTPUT": "TEMPORARY_OUTPUT"},
    )
    assert result["POINTS"] == 2000


def test_a_list_shaped_metadata_record_is_ignored_with_a_warning(
    qgis_app, tmp_path, feedback_recorder
):
    from slopechange.io import read_point_cloud

    path = write_las(tmp_path / "a.las", plane_points(20, 120, n=2000, noise=0.01))
    las = laspy.read(path)
    las.vlrs.append(laspy.VLR("SlopeChange", 1, "Slope Change metadata", b'["not", "a dict"]'))
    las.write(path)
    for memory_limit in (2, 0.002):
        feedback = feedback_recorder()
        output = str(tmp_path / f"m{memory_limit}.copc.laz")
        result = _run(
            "morphometry",
            {"INPUT": path, "CUBE_HALF_SIDE": 1, "OUTPUT": output, "MEMORY_LIMIT": memory_limit},
            feedback,
        )
        assert result["POINTS"] == 2000
        assert any("metadata record" in text and "ignored" in text for text in feedback.warnings)
        assert read_point_cloud(output).metadata["cube_half_side"] == 1


@pytest.mark.parametrize("href", ["http://example.org/x.copc.laz", "s3://bucket/x.laz"])
def test_a_vpc_with_a_remote_asset_says_remote_assets_are_not_read(qgis_app, tmp_path, href):
    vpc = _vpc(tmp_path, "s.vpc", [href])
    for memory_limit in (2, 0.002):
        message = _refusal({"INPUT": vpc, "MEMORY_LIMIT": memory_limit})
        assert f"lists the remote asset {href}" in message and "nothing is downloaded" in message
        assert str(tmp_path) + "/http" not in message


def test_vpc_hrefs_outside_the_vpcs_folder_are_refused(qgis_app, tmp_path):
    outside = write_las(tmp_path / "outside.las", plane_points(20, 120, n=2000, noise=0.01))
    folder = tmp_path / "vpc"
    (folder / "tiles").mkdir(parents=True)
    write_las(folder / "tiles" / "a.las", plane_points(20, 120, n=2000, noise=0.01))
    for href in ("../outside.las", outside, "./tiles/../../outside.las"):
        vpc = _vpc(folder, "s.vpc", ["./tiles/a.las", href])
        message = _refusal({"INPUT": vpc})
        assert f"lists the file {href}, outside the VPC's folder" in message
    inside = _vpc(folder, "ok.vpc", ["./tiles/a.las", "tiles/../tiles/a.las"])
    assert (
        _run("morphometry", {"INPUT": inside, "CUBE_HALF_SIDE": 1, "OUTPUT": "TEMPORARY_OUTPUT"})[
            "POINTS"
        ]
        == 4000
    )


# ---------------------------------------------------------------- Clean Cloud (items 11, 12)


def _layer(kind, rings=()):
    """A memory layer of ``kind`` ("Polygon", "LineString") in EPSG:32633 with one feature
    per ring of (x, y) in m from ORIGIN."""
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer

    layer = QgsVectorLayer(f"{kind}?crs=EPSG:32633", "areas", "memory")
    features = []
    for ring in rings:
        points = [QgsPointXY(ORIGIN[0] + x, ORIGIN[1] + y) for x, y in ring]
        feature = QgsFeature()
        if kind == "Polygon":
            feature.setGeometry(QgsGeometry.fromPolygonXY([points]))
        else:
            feature.setGeometry(QgsGeometry.fromPolylineXY(points))
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    return layer


@pytest.fixture
def plane(tmp_path):
    return write_las(tmp_path / "plane.las", plane_points(20, 120, n=4000, noise=0.01, seed=3))


def test_an_empty_exclusion_layer_excludes_nothing(qgis_app, plane, tmp_path):
    result = _run(
        "cleancloud",
        {"INPUT": plane, "EXCLUDE_AREAS": _layer("Polygon"), "OUTPUT": str(tmp_path / "c.las")},
    )
    assert result["KEPT_POINTS"] == 4000 and result["EXCLUDED_AREA_POINTS"] == 0


def test_exclusion_lines_name_the_exclusion_areas(qgis_app, plane, tmp_path):
    from qgis.core import QgsProcessingException

    lines = _layer("LineString", [[(0, 0), (5, 5)]])
    with pytest.raises(QgsProcessingException) as refused:
        _run(
            "cleancloud",
            {"INPUT": plane, "EXCLUDE_AREAS": lines, "OUTPUT": str(tmp_path / "c.las")},
        )
    assert "The exclusion areas must be polygons" in str(refused.value)
    assert "stable" not in str(refused.value)


@pytest.mark.parametrize("memory_limit", [2, 0.002])
def test_a_sor_k_beyond_the_point_count_says_so(qgis_app, plane, tmp_path, memory_limit):
    from qgis.core import QgsProcessingException

    parameters = {
        "INPUT": plane,
        "SOR_NEIGHBOURS": 1000000,
        "MEMORY_LIMIT": memory_limit,
        "OUTPUT": str(tmp_path / "c.copc.laz"),
    }
    with pytest.raises(QgsProcessingException) as refused:
        _run("cleancloud", parameters)
    message = str(refused.value)
    assert "k (1,000,000) is not less than the number of points of the survey (4,000)" in message
    assert "GB" not in message
    assert sorted(os.listdir(tmp_path)) == ["plane.las"]


# ---------------------------------------------------------------- self-intersecting (item 17)

#: a bow tie: two triangles meeting at ORIGIN, the ring crossing itself there
BOW_TIE = [(-6, -6), (6, 6), (6, -6), (-6, 6), (-6, -6)]


def _in_bow_tie(xyz):
    """Brute force: inside one of the bow tie's triangles (left: -6 < x < 0, |y| < -x;
    right: 0 < x < 6, |y| < x), in m from ORIGIN."""
    x, y = xyz[:, 0] - ORIGIN[0], xyz[:, 1] - ORIGIN[1]
    return (np.abs(x) < 6) & (np.abs(y) < np.abs(x))


def _with_a_bow_tie(feedback_recorder, algorithm, parameters, layer_parameter):
    """Run ``algorithm`` with the bow tie as ``layer_parameter``; (results, warnings)."""
    feedback = feedback_recorder()
    parameters = {**parameters, layer_parameter: _layer("Polygon", [BOW_TIE])}
    return _run(algorithm, parameters, feedback), feedback.warnings


def test_a_self_intersecting_exclusion_polygon_is_repaired_with_a_warning(
    qgis_app, plane, tmp_path, feedback_recorder
):
    from slopechange.io import read_point_cloud

    result, warnings = _with_a_bow_tie(
        feedback_recorder,
        "cleancloud",
        {"INPUT": plane, "OUTPUT": str(tmp_path / "c.las")},
        "EXCLUDE_AREAS",
    )
    assert any("crosses itself" in text and "repaired" in text for text in warnings)
    expected = int(_in_bow_tie(read_point_cloud(plane).xyz).sum())
    assert expected > 500
    assert abs(result["EXCLUDED_AREA_POINTS"] - expected) <= 2  # points on the edges


def test_a_self_intersecting_stable_polygon_is_repaired_with_a_warning(
    qgis_app, tmp_path, feedback_recorder
):
    from slopechange.io import read_point_cloud

    reference = write_las(tmp_path / "a.las", plane_points(20, 120, n=4000, noise=0.01, seed=1))
    compared = write_las(tmp_path / "b.las", plane_points(20, 120, n=4000, noise=0.01, seed=2))
    distances = str(tmp_path / "nd.copc.laz")
    _run(
        "normaldistance",
        {"REFERENCE": reference, "COMPARED": compared, "CUBE_HALF_SIDE": 1, "OUTPUT": distances},
    )
    result, warnings = _with_a_bow_tie(
        feedback_recorder,
        "levelofdetection",
        {"INPUT": distances, "OUTPUT": str(tmp_path / "lod.copc.laz")},
        "STABLE_AREAS",
    )
    assert any("crosses itself" in text for text in warnings)
    cloud = read_point_cloud(distances)
    measured = np.isfinite(cloud.attributes["distance"])
    expected = int((_in_bow_tie(cloud.xyz) & measured).sum())
    assert expected > 500
    assert abs(result["STABLE_POINTS"] - expected) <= 2  # points on the edges

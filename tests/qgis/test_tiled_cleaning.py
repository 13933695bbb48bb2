"""Clean Cloud on a cloud larger than the memory limit, in the real QGIS (issue 10): forced
into many tiles (a tiny MEMORY_LIMIT) with every filter on, it keeps and removes the points
of the in-memory run with the same reasons, counts and outlier limit; outliers and
isolated points on tile borders; a sparse area whose k nearest neighbours lie far beyond
the first halo; nothing left behind after success, error and cancel; the same run on a
dask.distributed cluster on the loopback and through qgis_process."""

import os

import numpy as np
import pytest
from clouds import ORIGIN, read_las, write_las
from point_checks import by_position
from test_clean_cloud import box_layer
from test_tiled_lod_zones import _hidden, _Log, _run, _tile_line, plugin_cluster

SIDE = 40.0  # m; the outputs' tile borders are at multiples of 40 / 2^depth from ORIGIN
#: a few MB: 40,000 points need many tiles
SMALL = 0.003
SPARSE = (30.0, 0.0, 40.0, 10.0)  # an area sampled every 1.6 m (m from ORIGIN)
EXCLUDED = (8.0, 18.0, 12.0, 26.0)  # an exclusion area across the border x = 10 m
COMMON = {
    "CLASSES": "2",
    "RETURNS": 2,  # last
    "SOR_NEIGHBOURS": 8,
    "SOR_STD_RATIO": 30.0,  # the sparse area's points stay; the clouds above go
    "MIN_NEIGHBOURS": 3,
    "RADIUS": 1.0,
}


def _in(xy, box):
    return (xy[:, 0] >= box[0]) & (xy[:, 0] <= box[2]) & (xy[:, 1] >= box[1]) & (xy[:, 1] <= box[3])


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    """A gently sloping ground (25 points/m²), a sparse area, scattered points high above
    the centre (where four tiles meet: statistical outliers), pairs of points above the
    border x = 10 m (isolated points), vegetation (class 5) and second returns."""
    rng = np.random.default_rng(5)
    xy = rng.uniform(0, SIDE, (40_000, 2))
    xy = xy[~_in(xy, SPARSE)]
    gx, gy = np.meshgrid(np.arange(30.4, 40, 1.6), np.arange(0.4, 10, 1.6))
    sparse = np.column_stack([gx.ravel(), gy.ravel()]) + rng.uniform(-0.2, 0.2, (gx.size, 2))
    corners = np.array([[0.0, 0.0], [SIDE, SIDE]])
    xy = np.vstack([xy, sparse, corners])
    ground = np.column_stack([xy, 0.1 * xy[:, 0] + rng.normal(0, 0.01, len(xy))])
    high = np.column_stack(
        [20.0 + rng.uniform(-6, 6, (12, 2)), 12.0 + rng.uniform(-4, 4, 12)]
    )  # far from everything: beyond any halo of the first read too
    pairs = np.array([[10.0, y, 6.0] for y in (5.0, 15.0, 32.5)])
    pairs = np.vstack([pairs, pairs + [0.3, 0.2, 0.1]])
    xyz = np.vstack([ground, high, pairs]) + ORIGIN
    n = len(xyz)
    path = str(tmp_path_factory.mktemp("tiled_clean") / "survey.las")
    write_las(path, xyz, extra={"tag": np.arange(n, dtype=np.int32)})
    data = read_las(path)
    classification = np.full(n, 2, dtype=np.uint8)
    classification[rng.choice(len(ground) - 2, 400, replace=False)] = 5
    number_of_returns = np.ones(n, dtype=np.uint8)
    number_of_returns[rng.choice(len(ground) - 2, 300, replace=False)] = 2
    data.classification = classification
    data.return_number = np.ones(n, dtype=np.uint8)
    data.number_of_returns = number_of_returns
    data.write(path)
    return path


def _parameters(survey, folder, name, **more):
    return {
        "INPUT": survey,
        **COMMON,
        "EXCLUDE_AREAS": box_layer(EXCLUDED),
        "OUTPUT": str(folder / f"{name}.copc.laz"),
        "REMOVED": str(folder / f"{name}_removed.copc.laz"),
        **more,
    }


@pytest.fixture(scope="module")
def in_memory(qgis_app, survey, tmp_path_factory):
    folder = tmp_path_factory.mktemp("clean_in_memory")
    parameters = _parameters(survey, folder, "whole")
    return parameters, _run("cleancloud", parameters)


NAMES = ["KEPT", "CLASSIFICATION", "RETURN", "EXCLUDED_AREA", "STATISTICAL_OUTLIER", "ISOLATED"]


def _assert_same_run(result, expected, tiled_parameters, whole_parameters):
    """The same counts, limit, kept points and removed points with their reasons."""
    for name in NAMES:
        assert result[f"{name}_POINTS"] == expected[f"{name}_POINTS"], name
        assert expected[f"{name}_POINTS"] > 0, name  # every filter removed some points
    assert result["OUTLIER_LIMIT"] == pytest.approx(expected["OUTLIER_LIMIT"], rel=1e-12)
    for key, fields in (("OUTPUT", ["tag", "classification"]), ("REMOVED", ["tag", "reason"])):
        (xyz_a, a), (xyz_b, b) = (
            by_position(parameters[key], fields)
            for parameters in (tiled_parameters, whole_parameters)
        )
        np.testing.assert_array_equal(xyz_a, xyz_b)
        for name in fields:
            np.testing.assert_array_equal(a[name], b[name], err_msg=f"{key} {name}")


def test_clean_cloud_in_tiles_equals_the_run_in_memory(qgis_app, survey, in_memory, tmp_path):
    whole, expected = in_memory
    parameters = _parameters(
        survey, tmp_path, "tiled", MEMORY_LIMIT=SMALL, REPORT=str(tmp_path / "t.html")
    )
    feedback = _Log()
    result = _run("cleancloud", parameters, feedback)
    _assert_same_run(result, expected, parameters, whole)
    count, side = _tile_line(feedback)
    assert count >= 16 and side <= 10.0
    assert any("tile by tile" in line for line in feedback.lines)
    # the sparse area's points keep their 8 neighbours 2–4 m away, beyond the first halo
    # (about 1 m): the limit above is theirs only if the halo grew for them
    assert expected["ISOLATED_POINTS"] >= 30
    report = (tmp_path / "t.html").read_text()
    assert f"{expected['STATISTICAL_OUTLIER_POINTS']}" in report
    assert _hidden(tmp_path) == []


def test_a_vpc_output_and_no_removed_cloud(qgis_app, survey, in_memory, tmp_path):
    whole, expected = in_memory
    parameters = _parameters(survey, tmp_path, "tiled", MEMORY_LIMIT=SMALL)
    parameters["OUTPUT"] = str(tmp_path / "kept.vpc")
    del parameters["REMOVED"]
    result = _run("cleancloud", parameters)
    for name in NAMES:
        assert result[f"{name}_POINTS"] == expected[f"{name}_POINTS"], name
    from slopechange.io import read_point_cloud

    kept = read_point_cloud(parameters["OUTPUT"])
    whole_kept = read_point_cloud(whole["OUTPUT"])
    assert sorted(kept.attributes["tag"]) == sorted(whole_kept.attributes["tag"])
    assert sorted(os.listdir(tmp_path)) == ["kept", "kept.vpc"]


def test_a_failed_or_cancelled_tiled_run_leaves_nothing(qgis_app, survey, tmp_path):
    from qgis.core import QgsProcessingException

    parameters = _parameters(survey, tmp_path, "tiled", MEMORY_LIMIT=SMALL)
    for cancel_at in (20, 70):  # in the outlier pass, then in the writing pass
        with pytest.raises(QgsProcessingException, match="[Cc]ancel"):
            _run("cleancloud", parameters, _Log(cancel_at=cancel_at))
        assert os.listdir(tmp_path) == []
    with pytest.raises(QgsProcessingException, match="needs more than 8 points; 0 are left"):
        _run("cleancloud", {**parameters, "CLASSES": "7"})
    assert os.listdir(tmp_path) == []
    with pytest.raises(QgsProcessingException, match="[Cc]ancel"):  # a .las streamed
        removed = {"REMOVED": str(tmp_path / "removed.las")}
        _run("cleancloud", {**parameters, **removed}, _Log(cancel_at=70))
    assert os.listdir(tmp_path) == []


def test_on_a_dask_cluster_on_the_loopback(qgis_app, survey, in_memory, tmp_path, monkeypatch):
    whole, expected = in_memory
    with plugin_cluster(monkeypatch) as (address, _):
        parameters = _parameters(
            survey, tmp_path, "tiled", MEMORY_LIMIT=SMALL, DASK_SCHEDULER=address
        )
        result = _run("cleancloud", parameters)
    _assert_same_run(result, expected, parameters, whole)
    assert _hidden(tmp_path) == []


def test_through_qgis_process(qgis_process, survey, in_memory, tmp_path):
    whole, expected = in_memory
    outputs = {
        "OUTPUT": str(tmp_path / "tiled.copc.laz"),
        "REMOVED": str(tmp_path / "tiled_removed.copc.laz"),
    }
    box = EXCLUDED
    geojson = tmp_path.parent / f"{tmp_path.name}_exclusion.geojson"
    ring = [
        [ORIGIN[0] + x, ORIGIN[1] + y]
        for x, y in [
            (box[0], box[1]),
            (box[2], box[1]),
            (box[2], box[3]),
            (box[0], box[3]),
            (box[0], box[1]),
        ]
    ]
    geojson.write_text(
        '{"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": '
        '"urn:ogc:def:crs:EPSG::32633"}}, "features": [{"type": "Feature", "properties": {}, '
        f'"geometry": {{"type": "Polygon", "coordinates": [{ring}]}}}}]}}'
    )
    code, result, stderr = qgis_process(
        "slopechange:cleancloud",
        INPUT=survey,
        EXCLUDE_AREAS=str(geojson),
        MEMORY_LIMIT=SMALL,
        **COMMON,
        **outputs,
    )
    assert code == 0, stderr
    results = result["results"]
    _assert_same_run(results, expected, outputs, whole)
    assert _hidden(tmp_path) == []

"""Level of Detection and Cluster Zones on a cloud larger than the memory limit, in the real
QGIS: forced into many tiles (a tiny MEMORY_LIMIT), they give the numbers, the flagged
cloud, the zones and every point's zone_id of the in-memory run; a zone straddling four
tiles is one zone; temporary tiles are removed after success, error and cancel; the same
run on a dask.distributed cluster on the loopback gives the same result."""

import os
from pathlib import Path

import numpy as np
import pytest
from clouds import write_las
from point_checks import assert_same_points, by_position

from slopechange.io import read_point_cloud

ORIGIN = np.array([500_000.0, 4_600_000.0, 300.0])
SIDE = 40.0  # m
#: a few MB: 40,000 points need many tiles (200 bytes per point, see workflow.tiled_zones)
SMALL = 0.002
#: (x, y, radius, change) in m: a scar at the centre, across the four middle tiles
CHANGES = [(20.0, 20.0, 5.0, -0.3), (7.0, 31.0, 2.5, 0.25), (33.0, 8.0, 3.0, -0.2)]
STABLE = [(2.0, 2.0, 12.0, 12.0), (26.0, 26.0, 38.0, 38.0)]  # boxes (m from the origin)


@pytest.fixture(scope="module")
def distances(tmp_path_factory):
    """A Normal Distance output: a sloping surface, 1 cm noise plus the discs of CHANGES,
    with the fields Normal Distance writes."""
    folder = tmp_path_factory.mktemp("tiled_lod_zones")
    rng = np.random.default_rng(11)
    x, y = rng.uniform(0, SIDE, (2, 40_000))
    z = 0.2 * x + 0.5 * np.sin(y / 7.0) + rng.normal(0, 0.005, x.size)
    value = rng.normal(0.01, 0.01, x.size)  # a 1 cm offset: CORRECT_BIAS has work to do
    for cx, cy, radius, change in CHANGES:
        value[np.hypot(x - cx, y - cy) < radius] += change
    normal = np.array([-0.2, 0.0, 1.0]) / np.hypot(0.2, 1.0)
    extra = {
        "avg_distance": value.astype(np.float32),
        "distance": value.astype(np.float32),
        **{f"distance_{a}": (value * normal[i]).astype(np.float32) for i, a in enumerate("xyz")},
        "roughness": rng.uniform(0.001, 0.01, x.size).astype(np.float32),
        "density": rng.uniform(50, 80, x.size).astype(np.float32),
    }
    return write_las(folder / "distances.las", ORIGIN + np.column_stack([x, y, z]), extra=extra)


def _stable_layer():
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer

    layer = QgsVectorLayer("Polygon?crs=EPSG:32633", "stable", "memory")
    features = []
    for x0, y0, x1, y1 in STABLE:
        ring = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        feature = QgsFeature()
        points = [QgsPointXY(ORIGIN[0] + a, ORIGIN[1] + b) for a, b in ring]
        feature.setGeometry(QgsGeometry.fromPolygonXY([points]))
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    return layer


class _Log:
    """A Processing feedback that keeps the run's messages and warnings (``lines``), and
    cancels past ``cancel_at`` %."""

    def __new__(cls, cancel_at=None):
        from qgis.core import QgsProcessingFeedback

        class Feedback(QgsProcessingFeedback):
            def __init__(self):
                super().__init__()
                self.lines = []

            def pushInfo(self, text):
                self.lines.append(text)
                super().pushInfo(text)

            def pushWarning(self, text):
                self.lines.append(text)
                super().pushWarning(text)

        feedback = Feedback()
        if cancel_at is not None:
            feedback.progressChanged.connect(
                lambda progress: feedback.cancel() if progress > cancel_at else None
            )
        return feedback


def _run(algorithm, parameters, feedback=None):
    import processing

    return processing.run(f"slopechange:{algorithm}", parameters, feedback=feedback or _Log())


def _hidden(folder):
    return [name for name in os.listdir(folder) if name.startswith(".")]


def _tile_line(feedback):
    """The log's line naming the tiles; their count and side (m)."""
    line = next(text for text in feedback.lines if "tiles with points" in text)
    count, side = line.split(" tiles with points, ")
    return int(count), float(side.split(" m a side")[0])


@pytest.mark.parametrize("method, correct_bias", [(0, True), (2, False)])
def test_level_of_detection_in_tiles_equals_the_run_in_memory(
    qgis_app, distances, tmp_path, method, correct_bias
):
    common = {
        "INPUT": distances,
        "STABLE_AREAS": _stable_layer(),
        "FIELD": "avg_distance",
        "METHOD": method,
        "CORRECT_BIAS": correct_bias,
    }
    whole, tiled = str(tmp_path / "whole.copc.laz"), str(tmp_path / "tiled.copc.laz")
    expected = _run("levelofdetection", {**common, "OUTPUT": whole})
    feedback = _Log()
    result = _run(
        "levelofdetection",
        {**common, "OUTPUT": tiled, "MEMORY_LIMIT": SMALL, "REPORT": str(tmp_path / "t.html")},
        feedback,
    )
    assert any("tile by tile" in text for text in feedback.lines)
    count, side = _tile_line(feedback)
    assert count >= 9 and 0 < side < SIDE / 2
    for key in ("LOD", "MEAN", "STD", "RMSE", "STABLE_POINTS"):
        assert result[key] == expected[key], key
    assert result["STABLE_POINTS"] > 5000
    assert_same_points(tiled, whole, ["avg_distance", "stable", "significant", "distance"])
    flags = read_point_cloud(tiled).attributes
    assert flags["stable"].sum() == result["STABLE_POINTS"]
    assert read_point_cloud(tiled).metadata["level_of_detection"] == result["LOD"]
    assert "Level of Detection" in (tmp_path / "t.html").read_text(encoding="utf-8")
    assert _hidden(tmp_path) == []


ZONE_PARAMETERS = {"FIELD": "distance", "LOD": 0.1, "FACTOR": 5.0, "MIN_ZONE_POINTS": 20}


def _zones(path):
    """The zones layer's features as {zone_id: (attributes, geometry)}."""
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(path, "zones", "ogr")
    assert layer.isValid()
    return {f["zone_id"]: (f.attributes(), f.geometry()) for f in layer.getFeatures()}


def _assert_same_zones(tiled, whole, tiled_result, expected):
    for key, value in expected.items():
        if key.endswith(("_ZONES", "ZONE_COUNT")):
            assert tiled_result[key] == value, key
        elif key.endswith(("_AREA", "_VOLUME")):
            assert tiled_result[key] == pytest.approx(value, rel=1e-3), key
    got, want = _zones(tiled), _zones(whole)
    assert sorted(got) == sorted(want) and len(want) >= 3
    for zone_id, (attributes, geometry) in want.items():
        tiled_attributes, tiled_geometry = got[zone_id]
        for a, b in zip(tiled_attributes, attributes):
            if isinstance(b, float):
                assert a == pytest.approx(b, rel=1e-3, abs=1e-9)
            else:
                assert a == b
        assert tiled_geometry.area() == pytest.approx(geometry.area(), rel=1e-3)


def test_cluster_zones_in_tiles_equals_the_run_in_memory(qgis_app, distances, tmp_path):
    common = {"INPUT": distances, **ZONE_PARAMETERS}
    whole = {
        "ZONES": str(tmp_path / "whole.gpkg"),
        "OUTPUT": str(tmp_path / "whole.copc.laz"),
        "REPORT": str(tmp_path / "whole.html"),
    }
    tiled = {
        "ZONES": str(tmp_path / "tiled.gpkg"),
        "OUTPUT": str(tmp_path / "tiled.vpc"),
        "REPORT": str(tmp_path / "tiled.html"),
    }
    expected = _run("clusterzones", {**common, **whole})
    feedback = _Log()
    result = _run("clusterzones", {**common, **tiled, "MEMORY_LIMIT": SMALL}, feedback)
    count, side = _tile_line(feedback)
    assert count >= 9 and 0 < side < 10.0  # tile borders cross the scar (10 m wide) both ways
    _assert_same_zones(tiled["ZONES"], whole["ZONES"], result, expected)
    assert_same_points(tiled["OUTPUT"], whole["OUTPUT"], ["zone_id", "distance"])
    # the scar at the centre lies across the four middle tiles: one zone, numbered 1
    xyz, attributes = by_position(tiled["OUTPUT"], ["zone_id"])
    scar = np.hypot(*(xyz[:, :2] - ORIGIN[:2] - 20.0).T) < 4.5
    assert set(attributes["zone_id"][scar]) == {1}
    quadrants = {(bool(x), bool(y)) for x, y in (xyz[scar, :2] - ORIGIN[:2] > 20.0)}
    assert len(quadrants) == 4
    tables = [
        Path(path).read_text(encoding="utf-8").split("Change in each zone")[1].split("<footer")[0]
        for path in (tiled["REPORT"], whole["REPORT"])  # the footers' times may differ
    ]
    assert tables[0] == tables[1]  # each zone's distribution from the same values
    # without a report the outlines are not kept: each zone went to the layer when described
    alone = {"ZONES": str(tmp_path / "alone.gpkg"), "MEMORY_LIMIT": SMALL}
    result = _run("clusterzones", {**common, **alone})
    _assert_same_zones(alone["ZONES"], whole["ZONES"], result, expected)
    assert list(_zones(alone["ZONES"])) == list(_zones(whole["ZONES"]))  # in the same order
    assert _hidden(tmp_path) == []


def test_a_failed_or_cancelled_tiled_run_leaves_nothing(qgis_app, distances, tmp_path):
    from qgis.core import QgsProcessingException

    outputs = {"ZONES": str(tmp_path / "z.gpkg"), "OUTPUT": str(tmp_path / "z.copc.laz")}
    common = {"INPUT": distances, **ZONE_PARAMETERS, **outputs, "MEMORY_LIMIT": SMALL}
    with pytest.raises(QgsProcessingException, match="[Cc]ancel"):
        _run("clusterzones", common, _Log(cancel_at=40))
    assert os.listdir(tmp_path) == []
    with pytest.raises(QgsProcessingException, match="no field 'nothing'|no attribute"):
        _run("clusterzones", {**common, "FIELD": "nothing"})
    assert os.listdir(tmp_path) == []
    lod = {"INPUT": distances, "STABLE_AREAS": _stable_layer(), "MEMORY_LIMIT": SMALL}
    with pytest.raises(QgsProcessingException, match="[Cc]ancel"):
        _run("levelofdetection", {**lod, "OUTPUT": str(tmp_path / "f.copc.laz")}, _Log(80))
    assert os.listdir(tmp_path) == []
    with pytest.raises(QgsProcessingException, match="[Cc]ancel"):  # a .las streamed
        _run("levelofdetection", {**lod, "OUTPUT": str(tmp_path / "f.las")}, _Log(80))
    assert os.listdir(tmp_path) == []


def plugin_cluster(monkeypatch, workers=2):
    """A dask scheduler and ``workers`` workers on 127.0.0.1 whose workers import the plugin
    as QGIS does, as the package slope_change (README): yields (address, worker processes)."""
    import test_execution

    plugins = os.path.join(test_execution.REPO, "build")
    monkeypatch.setattr(test_execution, "REPO", plugins + os.pathsep + test_execution.REPO)
    return test_execution._cluster(workers)


def test_on_a_dask_cluster_on_the_loopback(qgis_app, distances, tmp_path, monkeypatch):
    common = {"INPUT": distances, **ZONE_PARAMETERS}
    whole = {"ZONES": str(tmp_path / "whole.gpkg"), "OUTPUT": str(tmp_path / "whole.copc.laz")}
    expected = _run("clusterzones", {**common, **whole})
    lod_common = {"INPUT": distances, "STABLE_AREAS": _stable_layer(), "METHOD": 2}
    expected_lod = _run("levelofdetection", lod_common)
    tiled = {"ZONES": str(tmp_path / "tiled.gpkg"), "OUTPUT": str(tmp_path / "tiled.copc.laz")}
    with plugin_cluster(monkeypatch) as (address, _):
        cluster = {"DASK_SCHEDULER": address, "MEMORY_LIMIT": SMALL}
        result = _run("clusterzones", {**common, **tiled, **cluster})
        lod = _run("levelofdetection", {**lod_common, **cluster})
    _assert_same_zones(tiled["ZONES"], whole["ZONES"], result, expected)
    assert_same_points(tiled["OUTPUT"], whole["OUTPUT"], ["zone_id"])
    for key in ("LOD", "MEAN", "STD", "RMSE", "STABLE_POINTS"):
        assert lod[key] == expected_lod[key], key
    assert _hidden(tmp_path) == []


def test_a_user_value_without_stable_areas_in_tiles(qgis_app, distances, tmp_path):
    common = {"INPUT": distances, "METHOD": 3, "LOD_VALUE": 0.15, "FIELD": "distance"}
    whole, tiled = str(tmp_path / "whole.copc.laz"), str(tmp_path / "tiled.copc.laz")
    expected = _run("levelofdetection", {**common, "OUTPUT": whole})
    result = _run("levelofdetection", {**common, "OUTPUT": tiled, "MEMORY_LIMIT": SMALL})
    assert result["LOD"] == expected["LOD"] == 0.15
    assert result["STABLE_POINTS"] == expected["STABLE_POINTS"] == 0
    assert_same_points(tiled, whole, ["distance", "stable", "significant"])
    assert read_point_cloud(tiled).attributes["significant"].sum() > 1000

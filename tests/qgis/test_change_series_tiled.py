"""Change Series on surveys larger than the memory limit, in the real QGIS: forced into many
tiles (a tiny MEMORY_LIMIT), it gives the evolution table, the zones and every point of
the period clouds of the in-memory run; temporary tiles are removed after success, error
and cancel; with REGISTER, the surveys registered tile by tile give the in-memory series."""

import csv
import os

import pytest
from point_checks import assert_same_points
from test_change_series import EPOCH_2021, EPOCH_2022, EPOCH_2023, SAMPLE_PARAMETERS
from test_tiled_lod_zones import _Log, plugin_cluster

#: a few MB: the sample's 35,000-point surveys need many tiles (see workflow.tiled)
SMALL = 0.004
#: the stable points of the sample and the reference around them fit this, so that the
#: tiled registration is the in-memory one
REGISTER_LIMIT = 0.012
#: a statistical LoD with the bias corrected: the stable distances and the bias matter
PARAMETERS = {**SAMPLE_PARAMETERS, "LOD_METHOD": 1, "CORRECT_BIAS": True}
#: the period clouds' attributes compared point for point
NAMES = ["distance", "avg_distance", "lod95", "significant", "normal_z"]


def _series(folder, feedback=None, **parameters):
    import processing

    arguments = {**PARAMETERS, **parameters}
    arguments.update(
        REFERENCE=EPOCH_2021,
        EPOCHS=[EPOCH_2022, EPOCH_2023],
        OUTPUT_FOLDER=str(folder),
        ZONES=str(folder / "zones.gpkg"),
        EVOLUTION=str(folder / "evolution.csv"),
        REPORT=str(folder / "series.html"),
    )
    return processing.run("slopechange:changeseries", arguments, feedback=feedback or _Log())


def _rows(folder):
    with open(folder / "evolution.csv", encoding="utf-8") as table:
        return list(csv.DictReader(table))


def _assert_same_rows(tiled, whole):
    """The evolution tables of the two folders: the same rows (ids, tracks, alerts, LoD),
    areas, volumes and displacements within 0.1 %; the tiled rows."""
    rows, expected_rows = _rows(tiled), _rows(whole)
    assert len(rows) == len(expected_rows) > 0
    for row, other in zip(rows, expected_rows):
        for name in ("track_id", "period", "zone_id", "sign", "n_points", "alert", "lod_m"):
            assert row[name] == other[name], name
        for name in ("area_m2", "volume_m3", "mean_dist_m", "cumulative_dist_m"):
            assert float(row[name]) == pytest.approx(float(other[name]), rel=1e-3), name
    return rows


@pytest.mark.parametrize("mode, scope", [(0, 0), (1, 1)])
def test_change_series_in_tiles_equals_the_run_in_memory(qgis_app, tmp_path, mode, scope):
    whole, tiled = tmp_path / "whole", tmp_path / "tiled"
    expected = _series(whole, MODE=mode, LOD_SCOPE=scope)
    feedback = _Log()
    result = _series(tiled, feedback, MODE=mode, LOD_SCOPE=scope, MEMORY_LIMIT=SMALL)
    _assert_same_series(tiled, whole, result, expected, feedback, scope)


def test_change_series_on_a_dask_cluster_on_the_loopback(qgis_app, tmp_path, monkeypatch):
    """The same series with its tiles computed by two workers of a real dask.distributed
    cluster on 127.0.0.1: every output equals the in-memory run's."""
    whole, tiled = tmp_path / "whole", tmp_path / "tiled"
    expected = _series(whole, MODE=1, LOD_SCOPE=0)
    feedback = _Log()
    with plugin_cluster(monkeypatch) as (address, _):
        result = _series(
            tiled, feedback, MODE=1, LOD_SCOPE=0, MEMORY_LIMIT=SMALL, DASK_SCHEDULER=address
        )
    assert any(address in text for text in feedback.lines), feedback.lines
    _assert_same_series(tiled, whole, result, expected, feedback, 0)


def _assert_same_series(tiled, whole, result, expected, feedback, scope):
    """The tiled series ``tiled`` (its results and log) equals the in-memory one ``whole``:
    evolution rows, LoDs, period clouds point for point, zones, files."""
    from qgis.core import QgsVectorLayer

    assert any("tile by tile" in text for text in feedback.lines)
    line = next(text for text in feedback.lines if "tiles with points" in text)
    assert int(line.split(" tiles with points")[0]) >= 4
    assert result["PERIODS"] == expected["PERIODS"] == 2
    assert result["TRACKS"] == expected["TRACKS"] > 0
    rows = _assert_same_rows(tiled, whole)
    lods = {row["lod_m"] for row in rows}
    assert len(lods) == (1 if scope else 2)  # one LoD per period, or one for the series
    for label in ("A", "B"):
        name = f"distances_{label}.copc.laz"
        assert_same_points(str(tiled / name), str(whole / name), NAMES)
    zones = QgsVectorLayer(str(tiled / "zones.gpkg"), "zones", "ogr")
    assert zones.isValid() and zones.featureCount() == len(rows)
    assert zones.crs().authid() == "EPSG:32642"
    assert [name for name in os.listdir(tiled) if name.startswith(".")] == []
    assert sorted(os.listdir(tiled)) == sorted(os.listdir(whole))


def test_a_failed_or_cancelled_tiled_series_leaves_nothing(qgis_app, tmp_path):
    from qgis.core import QgsProcessingException

    folder = tmp_path / "series"
    for cancel_at in (30, 75):  # while measuring, while finding the zones
        with pytest.raises(QgsProcessingException, match="[Cc]ancel"):
            _series(folder, _Log(cancel_at), MEMORY_LIMIT=SMALL)
        assert os.listdir(tmp_path) == []
    with pytest.raises(QgsProcessingException, match="no attribute 'nothing'"):
        _series(folder, FIELD="nothing", MEMORY_LIMIT=SMALL)
    assert os.listdir(tmp_path) == []


def test_a_tiled_series_with_register_equals_the_run_in_memory(qgis_app, tmp_path):
    """REGISTER: each later survey registered tile by tile into a temporary cloud (removed
    at the end) before its tiled Normal Distance: the in-memory series' rows, zones and
    registration errors."""
    import json

    import laspy

    register = {"REGISTER": True, "MOTION": 1, "MAX_DISTANCE": 0.5, "MODE": 1}
    whole, tiled = tmp_path / "whole", tmp_path / "tiled"
    expected = _series(whole, **register)
    feedback = _Log()
    result = _series(tiled, feedback, **register, MEMORY_LIMIT=REGISTER_LIMIT)
    assert (
        sum("Registering" in text and "onto the reference" in text for text in feedback.lines) == 2
    )
    assert not any("taken regularly" in text for text in feedback.lines)
    assert result["TRACKS"] == expected["TRACKS"] > 0
    _assert_same_rows(tiled, whole)
    for label in ("A", "B"):
        name = f"distances_{label}.copc.laz"
        errors = []
        for folder in (tiled, whole):
            header = laspy.read(str(folder / name)).header
            vlr = next(v for v in header.vlrs if v.user_id == "SlopeChange")
            errors.append(json.loads(vlr.record_data)["registration_error"])
        assert errors[0] == pytest.approx(errors[1], rel=1e-9) and errors[0] > 0
    assert [name for name in os.listdir(tiled) if name.startswith(".")] == []
    assert sorted(os.listdir(tiled)) == sorted(os.listdir(whole))

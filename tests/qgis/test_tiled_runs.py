"""Surveys larger than the memory limit, in the real QGIS: Morphometry and Normal Distance
forced into many tiles (MEMORY_LIMIT) give every point the value of the in-memory run, as
one .copc.laz or .vpc that QGIS loads, or one .las, .laz or text file written as the tiles
finish (the same points, attributes and header as the in-memory run's); a silent Dask
scheduler and a too small budget are refused with a sentence and no file."""

import os
import re
import time

import laspy
import numpy as np
import pytest
from clouds import write_las
from point_checks import assert_same_points

DENSITY = 62.5  # points per m²: about 250 points in a cube of half-side 1 m


def _slope(path, count, seed, scar=False):
    rng = np.random.default_rng(seed)
    side = np.sqrt(count / DENSITY)
    x, y = rng.uniform(0, side, (2, count))
    z = 0.45 * x + 1.5 * np.sin(x / 9.0) * np.cos(y / 7.0) + rng.normal(0, 0.01, count)
    if scar:
        z -= 0.5 * np.exp(-(((x - 0.5 * side) ** 2 + (y - 0.5 * side) ** 2) / 9.0))
    return write_las(path, np.column_stack([x + 500_000.0, y + 4_600_000.0, z + 300.0]))


def _run(algorithm, parameters):
    import processing

    return processing.run(f"slopechange:{algorithm}", parameters)


def _run_with(algorithm, parameters, feedback):
    import processing

    return processing.run(f"slopechange:{algorithm}", parameters, feedback=feedback)


@pytest.mark.parametrize("extension", [".copc.laz", ".vpc"])
def test_morphometry_in_tiles_equals_the_run_in_memory(qgis_app, tmp_path, extension):
    from qgis.core import QgsPointCloudLayer

    source = _slope(tmp_path / "slope.las", 40_000, 1)
    whole = str(tmp_path / "whole.copc.laz")
    tiled = str(tmp_path / f"tiled{extension}")
    _run("morphometry", {"INPUT": source, "OUTPUT": whole})
    result = _run("morphometry", {"INPUT": source, "OUTPUT": tiled, "MEMORY_LIMIT": 0.01})
    assert result["POINTS"] == 40_000
    names = ["normal_x", "azimuth", "slope", "roughness", "neighbours"]
    assert_same_points(tiled, whole, names)
    layer = QgsPointCloudLayer(tiled, "tiled", "vpc" if extension == ".vpc" else "copc")
    assert layer.isValid() and layer.pointCount() == 40_000
    assert layer.crs().authid() == "EPSG:32633"
    assert "slope" in [attribute.name() for attribute in layer.attributes().attributes()]
    assert not [name for name in os.listdir(tmp_path) if name.startswith(".")]


def test_normal_distance_in_tiles_equals_the_run_in_memory(qgis_app, tmp_path):
    reference = _slope(tmp_path / "a.las", 30_000, 2)
    compared = _slope(tmp_path / "b.las", 30_000, 3, scar=True)
    common = {"REFERENCE": reference, "COMPARED": compared, "MAX_LENGTH": 3.0}
    whole = str(tmp_path / "whole.copc.laz")
    tiled = str(tmp_path / "tiled.copc.laz")
    expected = _run("normaldistance", {**common, "OUTPUT": whole})
    result = _run("normaldistance", {**common, "OUTPUT": tiled, "MEMORY_LIMIT": 0.04})
    names = ["distance", "avg_distance", "lod95", "significant", "normal_z"]
    assert_same_points(tiled, whole, names)
    for key in ("POINTS", "NO_DATA_POINTS", "SIGNIFICANT_POINTS"):
        assert result[key] == expected[key]
    assert result["MEDIAN_DISTANCE"] == pytest.approx(expected["MEDIAN_DISTANCE"], abs=0.01)


def _refusal(algorithm, parameters):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException) as error:
        _run(algorithm, parameters)
    message = str(error.value)
    assert "Traceback" not in message
    return message


def test_a_silent_dask_scheduler_is_refused_within_15_s_and_writes_nothing(qgis_app, tmp_path):
    source = _slope(tmp_path / "slope.las", 5_000, 4)
    start = time.monotonic()
    message = _refusal(
        "morphometry",
        {
            "INPUT": source,
            "OUTPUT": str(tmp_path / "out.copc.laz"),
            "DASK_SCHEDULER": "tcp://127.0.0.1:9",
        },
    )
    assert time.monotonic() - start < 15.0
    assert message.startswith("The Dask scheduler at tcp://127.0.0.1:9 does not answer")
    assert "dask scheduler" in message
    assert sorted(os.listdir(tmp_path)) == ["slope.las"]


def test_a_budget_too_small_for_one_tile_names_the_minimum(qgis_app, tmp_path):
    source = _slope(tmp_path / "slope.las", 40_000, 5)
    parameters = {"INPUT": source, "OUTPUT": str(tmp_path / "out.copc.laz"), "MEMORY_LIMIT": 0.001}
    message = _refusal("morphometry", {**parameters, "CUBE_HALF_SIDE": 3.0})
    assert "too small" in message and "MEMORY_LIMIT) to at least" in message
    # a tile of a few MB is named as such, never "0.00 GB"
    tile, minimum = (
        float(value)
        for value in re.search(r"needs ([\d.e-]+) GB.*at least ([\d.]+) GB", message).groups()
    )
    assert 0 < tile < minimum, message
    assert sorted(os.listdir(tmp_path)) == ["slope.las"]


def _las_file(path):
    """Every point of the LAS/LAZ file ``path`` sorted by position (X, Y, Z as stored), as
    {dimension: values}, and its header."""
    data = laspy.read(path)
    order = np.lexsort([data.Z, data.Y, data.X])
    return {name: np.asarray(data[name])[order] for name in data.point_format.dimension_names}, (
        data.header
    )


def _vlrs(header):
    """The CRS (WKT) and Slope Change metadata VLRs of ``header``, by (user id, record)."""
    return {
        (vlr.user_id, vlr.record_id): vlr.record_data_bytes()
        for vlr in header.vlrs
        if vlr.user_id in ("LASF_Projection", "SlopeChange")
    }


def _assert_same_las(streamed, expected, names):
    """``streamed`` holds the points of ``expected`` (LAS/LAZ/COPC) with the same values of
    the dimensions ``names``, and the header's bounds, counts, CRS and metadata record."""
    (points, header), (points_expected, header_expected) = _las_file(streamed), _las_file(expected)
    for name in names:
        np.testing.assert_array_equal(points[name], points_expected[name], err_msg=name)
    assert header.point_count == header_expected.point_count
    np.testing.assert_array_equal(header.mins, header_expected.mins)
    np.testing.assert_array_equal(header.maxs, header_expected.maxs)
    np.testing.assert_array_equal(
        header.number_of_points_by_return, header_expected.number_of_points_by_return
    )
    assert header.parse_crs() == header_expected.parse_crs()
    assert header.parse_crs().to_epsg() == 32633
    return _vlrs(header), _vlrs(header_expected)


MORPHOMETRY_NAMES = ["X", "Y", "Z", "classification", "normal_x", "normal_z", "azimuth"]
MORPHOMETRY_NAMES += ["slope", "roughness", "neighbours", "density"]


@pytest.mark.parametrize("extension", [".laz", ".las"])
def test_morphometry_in_tiles_streams_las_and_laz_equal_to_copc_and_in_memory(
    qgis_app, tmp_path, extension
):
    """A tiled run's .laz (or .las) holds the points and attributes of the same tiled run's
    .copc.laz and of the in-memory run's .laz, with the in-memory header: bounds, point
    counts, CRS and the metadata record."""
    from test_tiled_lod_zones import _Log

    source = _slope(tmp_path / "slope.las", 40_000, 1)
    outputs = {
        name: str(tmp_path / f"{name}{ending}")
        for name, ending in (("whole", extension), ("tiled", extension), ("copc", ".copc.laz"))
    }
    tiles = {"MEMORY_LIMIT": 0.01, "CUBE_HALF_SIDE": 1.0}
    _run("morphometry", {"INPUT": source, "OUTPUT": outputs["whole"], "CUBE_HALF_SIDE": 1.0})
    feedback = _Log()
    result = _run_with(
        "morphometry", {"INPUT": source, "OUTPUT": outputs["tiled"], **tiles}, feedback
    )
    assert any("tile by tile" in line for line in feedback.lines)
    assert int(re.search(r"(\d+) tiles with points", " ".join(feedback.lines)).group(1)) > 4
    _run("morphometry", {"INPUT": source, "OUTPUT": outputs["copc"], **tiles})
    assert result["POINTS"] == 40_000
    streamed, whole = _assert_same_las(outputs["tiled"], outputs["whole"], MORPHOMETRY_NAMES)
    assert streamed == whole and ("SlopeChange", 1) in streamed  # the CRS and metadata
    streamed_copc = _assert_same_las(outputs["tiled"], outputs["copc"], MORPHOMETRY_NAMES)
    assert streamed_copc[0] == streamed_copc[1]  # the same run's settings: the same record
    with laspy.open(outputs["tiled"]) as reader:
        assert reader.header.are_points_compressed == (extension == ".laz")
        assert reader.header.point_format.id == 6 and str(reader.header.version) == "1.4"
    assert not [name for name in os.listdir(tmp_path) if name.startswith(".")]


def test_normal_distance_in_tiles_streams_laz_and_text_equal_to_copc_and_in_memory(
    qgis_app, tmp_path
):
    reference = _slope(tmp_path / "a.las", 30_000, 2)
    compared = _slope(tmp_path / "b.las", 30_000, 3, scar=True)
    common = {"REFERENCE": reference, "COMPARED": compared, "MAX_LENGTH": 3.0}
    tiles = {**common, "MEMORY_LIMIT": 0.04}
    expected = _run("normaldistance", {**common, "OUTPUT": str(tmp_path / "whole.laz")})
    _run("normaldistance", {**common, "OUTPUT": str(tmp_path / "whole.txt")})
    for name in ("tiled.laz", "tiled.copc.laz", "tiled.txt", "tiled.csv"):
        result = _run("normaldistance", {**tiles, "OUTPUT": str(tmp_path / name)})
        assert result["SIGNIFICANT_POINTS"] == expected["SIGNIFICANT_POINTS"], name
    names = ["X", "Y", "Z", "distance", "avg_distance", "lod95", "significant", "normal_z"]
    streamed, whole = _assert_same_las(
        str(tmp_path / "tiled.laz"), str(tmp_path / "whole.laz"), names
    )
    assert streamed == whole and ("SlopeChange", 1) in streamed
    _assert_same_las(str(tmp_path / "tiled.laz"), str(tmp_path / "tiled.copc.laz"), names)
    whole, tiled, csv = (
        (tmp_path / name).read_text(encoding="utf-8").splitlines()
        for name in ("whole.txt", "tiled.txt", "tiled.csv")
    )
    assert tiled[0] == whole[0] and whole[0].startswith("x y z ") and "distance" in whole[0]
    assert len(tiled) == 30_001 and sorted(tiled) == sorted(whole)  # the same lines
    assert sorted(csv) == sorted(line.replace(" ", ",") for line in whole)


def test_qgis_process_runs_in_tiles_and_says_so(qgis_process, tmp_path):
    source = _slope(tmp_path / "slope.las", 40_000, 7)
    code, result, stderr = qgis_process(
        "slopechange:morphometry",
        INPUT=source,
        OUTPUT=str(tmp_path / "out.vpc"),
        MEMORY_LIMIT=0.01,
    )
    assert code == 0, stderr
    assert result["results"]["POINTS"] == 40_000
    log = result["log"]["info"] if isinstance(result.get("log"), dict) else str(result)
    assert "tile by tile" in str(log) and "tiles with points" in str(log)


def test_normal_distance_on_a_cluster_that_loses_a_worker_gives_the_in_memory_result(
    qgis_app, tmp_path, monkeypatch
):
    """A real scheduler and two workers on 127.0.0.1; one worker is killed (SIGKILL, by its
    PID) once a quarter of the tiles are done: Dask computes its tiles again on the other,
    and every point's value is the in-memory run's."""
    import signal

    import processing
    from test_tiled_lod_zones import _Log, plugin_cluster

    reference = _slope(tmp_path / "a.las", 30_000, 2)
    compared = _slope(tmp_path / "b.las", 30_000, 3, scar=True)
    common = {"REFERENCE": reference, "COMPARED": compared, "MAX_LENGTH": 3.0}
    whole = str(tmp_path / "whole.copc.laz")
    tiled = str(tmp_path / "tiled.copc.laz")
    _run("normaldistance", {**common, "OUTPUT": whole})
    killed = []
    with plugin_cluster(monkeypatch) as (address, workers):
        feedback = _Log()

        def kill_one_worker(percent):
            if percent > 25 and not killed:
                os.kill(workers[0].pid, signal.SIGKILL)
                killed.append(percent)

        feedback.progressChanged.connect(kill_one_worker)
        parameters = {**common, "OUTPUT": tiled, "MEMORY_LIMIT": 0.04, "DASK_SCHEDULER": address}
        result = processing.run("slopechange:normaldistance", parameters, feedback=feedback)
    assert killed, "the worker was not killed mid-run"
    assert workers[0].poll() is not None  # it is dead
    assert result["POINTS"] == 30_000
    assert any(address in line for line in feedback.lines)
    names = ["distance", "distance_x", "avg_distance", "lod95", "significant", "normal_z"]
    assert_same_points(tiled, whole, names)
    assert not [name for name in os.listdir(tmp_path) if name.startswith(".")]


def test_a_cancel_stops_a_tiled_run_within_two_seconds_and_leaves_nothing(qgis_app, tmp_path):
    """Cancelled once its tiles are being computed (in this process, on threads), a tiled
    Morphometry stops within 2 s of the cancel and leaves no file and no hidden folder."""
    from qgis.core import QgsProcessingException
    from test_tiled_lod_zones import _Log

    source = _slope(tmp_path / "slope.las", 400_000, 6)
    feedback = _Log()
    cancelled = []

    def cancel_while_computing(percent):
        if percent > 20 and not cancelled:
            cancelled.append(time.monotonic())
            feedback.cancel()

    feedback.progressChanged.connect(cancel_while_computing)
    output = str(tmp_path / "out.copc.laz")
    with pytest.raises(QgsProcessingException):
        _run_with(
            "morphometry", {"INPUT": source, "OUTPUT": output, "MEMORY_LIMIT": 0.05}, feedback
        )
    stopped = time.monotonic() - cancelled[0]
    assert any("tile by tile" in line for line in feedback.lines)
    assert stopped < 2.0, f"the run stopped {stopped:.2f} s after the cancel"
    assert sorted(os.listdir(tmp_path)) == ["slope.las"]

"""Co-registration tile by tile through Processing (issue 10): a run forced into many small
tiles gives the in-memory fit and moved cloud; beyond the budget the stable points are
thinned regularly (said in the log); a dask.distributed cluster on the loopback and
qgis_process give the same; failed and cancelled runs leave nothing."""

import os
import re

import numpy as np
import pytest
from clouds import write_las
from point_checks import by_position
from test_registration import CORNER, SIDE, known_motion, moved_by, polygon_layer
from test_tiled_lod_zones import _hidden, _Log, _tile_line, plugin_cluster

COUNT = 60_000
#: two strips clear of the scar and the bulge: about 18 000 stable points
STRIPS = [(0.0, 0.0, SIDE, 0.15 * SIDE), (0.0, 0.85 * SIDE, SIDE, SIDE)]
SMALL = 0.02  # GB: the gathered points fit, the tiles are many
BASE = {"CUBE_HALF_SIDE": 1.0, "MAX_DISTANCE": 0.5, "CONVERGENCE": 1e-5}


@pytest.fixture(scope="module")
def surveys(tmp_path_factory):
    from synthetic import rough_slope

    folder = tmp_path_factory.mktemp("tiled_registration")
    reference = rough_slope(COUNT, seed=0)
    truth = rough_slope(COUNT, seed=1, changed=True)
    tag = np.arange(COUNT, dtype=np.int32)
    return {
        "reference": write_las(folder / "reference.las", reference),
        "compared": write_las(
            folder / "compared.las",
            moved_by(known_motion(reference.mean(axis=0)), truth),
            extra={"tag": tag},
        ),
    }


def _run(parameters, feedback=None):
    import processing

    return processing.run(
        "slopechange:registration", {**BASE, **parameters}, feedback=feedback or _Log()
    )


def _matrix(path):
    with open(path, encoding="utf-8") as handle:
        return np.array([[float(v) for v in line.split()] for line in handle if line.strip()])


def _common(surveys):
    return {
        "REFERENCE": surveys["reference"],
        "COMPARED": surveys["compared"],
        "STABLE_AREAS": polygon_layer(STRIPS),
    }


def _outputs(folder, name):
    return {
        "OUTPUT": str(folder / f"{name}.copc.laz"),
        "TRANSFORM": str(folder / f"{name}.txt"),
        "REPORT": str(folder / f"{name}.html"),
    }


@pytest.fixture(scope="module")
def in_memory(qgis_app, surveys, tmp_path_factory):
    folder = tmp_path_factory.mktemp("registration_in_memory")
    outputs = _outputs(folder, "whole")
    return _run({**_common(surveys), **outputs}), outputs


def _assert_same_run(result, outputs, expected, expected_outputs):
    np.testing.assert_allclose(
        _matrix(outputs["TRANSFORM"]), _matrix(expected_outputs["TRANSFORM"]), rtol=0, atol=1e-9
    )
    for key in ("ITERATIONS", "FITTED_POINTS"):
        assert result[key] == expected[key], key
    for key in ("RMS_BEFORE", "RMS_AFTER", "REGISTRATION_ERROR"):
        assert result[key] == pytest.approx(expected[key], rel=1e-9), key
    (xyz_a, a), (xyz_b, b) = (
        by_position(outputs["OUTPUT"], ["tag", "classification"]),
        by_position(expected_outputs["OUTPUT"], ["tag", "classification"]),
    )
    np.testing.assert_array_equal(xyz_a, xyz_b)
    for name in a:
        np.testing.assert_array_equal(a[name], b[name])


def test_registration_in_tiles_equals_the_run_in_memory(qgis_app, surveys, in_memory, tmp_path):
    expected, expected_outputs = in_memory
    outputs = _outputs(tmp_path, "tiled")
    feedback = _Log()
    result = _run({**_common(surveys), **outputs, "MEMORY_LIMIT": SMALL}, feedback)
    _assert_same_run(result, outputs, expected, expected_outputs)
    assert result["REGISTERED_PATH"] == outputs["OUTPUT"]
    assert any("tile by tile" in line for line in feedback.lines)
    assert _tile_line(feedback)[0] >= 8
    with open(outputs["REPORT"], encoding="utf-8") as handle:
        report = handle.read()
    assert "strip 1" in report and "strip 2" in report
    assert _hidden(tmp_path) == []


def test_beyond_the_budget_the_stable_points_are_thinned_regularly(
    qgis_app, surveys, in_memory, tmp_path
):
    expected, _ = in_memory
    feedback = _Log()
    result = _run(
        {**_common(surveys), **_outputs(tmp_path, "thin"), "MEMORY_LIMIT": 0.014}, feedback
    )
    line = next(text for text in feedback.lines if "taken regularly" in text)
    kept, total = (
        int(v.replace(",", "")) for v in re.search(r"by ([\d,]+) of .* of ([\d,]+)", line).groups()
    )
    # every stable point counted, about one in two kept, and the fit driven by those
    assert total >= expected["FITTED_POINTS"] and total / 3 < kept < total
    assert expected["FITTED_POINTS"] / 3 < result["FITTED_POINTS"] <= kept
    # the motion is still recovered: the slope's corners moved within 5 mm of
    # where the fit on every stable point moves them
    corners = CORNER + np.array([[0.0, 0.0, 0.0], [SIDE, SIDE, 0.0], [SIDE, 0.0, 10.0]])
    thin = moved_by(_matrix(_outputs(tmp_path, "thin")["TRANSFORM"]), corners)
    whole = moved_by(_matrix(in_memory[1]["TRANSFORM"]), corners)
    assert np.abs(thin - whole).max() < 0.005
    assert _hidden(tmp_path) == []


def test_a_budget_too_small_for_the_reference_and_a_cancel_leave_nothing(
    qgis_app, surveys, tmp_path
):
    from qgis.core import QgsProcessingException

    common = {**_common(surveys), **_outputs(tmp_path, "none")}
    with pytest.raises(QgsProcessingException, match="MEMORY_LIMIT.*at least"):
        _run({**common, "MEMORY_LIMIT": 0.008})
    assert os.listdir(tmp_path) == []
    for cancel_at in (30, 80):  # while gathering; while the moved cloud's tiles are written
        with pytest.raises(QgsProcessingException, match="[Cc]ancel"):
            _run({**common, "MEMORY_LIMIT": SMALL}, _Log(cancel_at=cancel_at))
        assert os.listdir(tmp_path) == []
    with pytest.raises(QgsProcessingException, match="[Cc]ancel"):  # a .laz streamed
        _run({**common, "MEMORY_LIMIT": SMALL, "OUTPUT": str(tmp_path / "moved.laz")}, _Log(80))
    assert os.listdir(tmp_path) == []


#: the motion is at most ~3 cm (3, −2, 4 cm and 0.05° at 22 m): 15 cm finds it and keeps
#: the reach (2 d_max + margin = 0.45 m) small against the 31 m slope: patches of 3.6 m
NEAR = {"MAX_DISTANCE": 0.15}
PATCHED = 0.012  # GB: the reference around every compared point (60 000) does not fit


@pytest.fixture(scope="module")
def still(tmp_path_factory):
    """The slope surveyed twice without change, the second survey moved by the known
    motion about the reference's centre; no stable areas."""
    from synthetic import rough_slope

    folder = tmp_path_factory.mktemp("tiled_registration_still")
    reference = rough_slope(COUNT, seed=0)
    truth = known_motion(reference.mean(axis=0))
    compared = write_las(folder / "compared.las", moved_by(truth, rough_slope(COUNT, seed=1)))
    return {
        "REFERENCE": write_las(folder / "reference.las", reference),
        "COMPARED": compared,
    }, truth


def test_without_stable_areas_beyond_the_budget_the_fit_is_driven_by_patches(
    qgis_app, still, tmp_path
):
    from qgis.core import QgsPointCloudLayer

    from slopechange.workflow.tiled_registration import (
        MIN_DRIVING_POINTS,
        REGISTRATION_BYTES_PER_POINT,
    )

    inputs, truth = still
    # every compared point drives the fit: the reference around them, all of it, leaves
    # no room in the budget for the fewest driving points every k-th thinning would keep
    assert COUNT > PATCHED * 1e9 / REGISTRATION_BYTES_PER_POINT - MIN_DRIVING_POINTS
    outputs = _outputs(tmp_path, "patched")
    feedback = _Log()
    result = _run({**inputs, **outputs, **NEAR, "MEMORY_LIMIT": PATCHED}, feedback)
    line = next(text for text in feedback.lines if "square patches" in text)
    kept, taken, patches = (
        int(v.replace(",", ""))
        for v in re.search(
            r"by the ([\d,]+) of .* inside ([\d,]+) of ([\d,]+) square", line
        ).groups()
    )
    assert 1 < taken < patches and MIN_DRIVING_POINTS <= result["FITTED_POINTS"] <= kept
    assert kept < COUNT / 4
    # the motion undone: the slope's corners moved and registered back land within 1 cm of
    # where they were: the surveys' noise, half the motion's smallest component (2 cm), so
    # a fit that missed the motion fails (on these ~4 000 points it lands within 4 mm)
    corners = CORNER + np.array([[0.0, 0.0, 0.0], [SIDE, SIDE, 0.0], [SIDE, 0.0, 10.0]])
    back = moved_by(_matrix(outputs["TRANSFORM"]), moved_by(truth, corners))
    assert np.abs(back - corners).max() < 0.01
    layer = QgsPointCloudLayer(outputs["OUTPUT"], "moved", "copc")
    assert layer.isValid() and layer.crs().authid() == "EPSG:32633"
    assert layer.pointCount() == COUNT
    assert _hidden(tmp_path) == []


def test_without_stable_areas_a_budget_too_small_for_one_patch_names_the_minimum(
    qgis_app, still, tmp_path
):
    from qgis.core import QgsProcessingException

    inputs, _ = still
    outputs = _outputs(tmp_path, "tiny")
    with pytest.raises(QgsProcessingException, match="patches") as refused:
        _run({**inputs, **outputs, **NEAR, "MEMORY_LIMIT": 0.002})
    assert os.listdir(tmp_path) == []
    needed = float(re.search(r"at least ([\d.]+) GB", str(refused.value)).group(1))
    assert 0.002 < needed < PATCHED
    feedback = _Log()
    _run({**inputs, **outputs, **NEAR, "MEMORY_LIMIT": needed}, feedback)
    assert any("square patches" in text for text in feedback.lines)


def test_on_a_dask_cluster_on_the_loopback(qgis_app, surveys, in_memory, tmp_path, monkeypatch):
    expected, expected_outputs = in_memory
    outputs = _outputs(tmp_path, "cluster")
    with plugin_cluster(monkeypatch) as (address, _):
        result = _run(
            {**_common(surveys), **outputs, "DASK_SCHEDULER": address, "MEMORY_LIMIT": SMALL}
        )
    _assert_same_run(result, outputs, expected, expected_outputs)
    assert _hidden(tmp_path) == []


def test_qgis_process_registers_in_tiles(qgis_process, surveys, tmp_path):
    output = str(tmp_path / "moved.vpc")
    code, result, stderr = qgis_process(
        "slopechange:registration",
        REFERENCE=surveys["reference"],
        COMPARED=surveys["compared"],
        OUTPUT=output,
        TRANSFORM=str(tmp_path / "t.txt"),
        MEMORY_LIMIT=0.06,  # the whole overlap fits; a .vpc output is written tile by tile
        MOTION=1,
        **BASE,
    )
    assert code == 0, stderr
    assert result["results"]["FITTED_POINTS"] > 0.8 * COUNT
    from slopechange.io.regions import cloud_extent

    assert cloud_extent(output).point_count == COUNT
    assert "tile by tile" in str(result)

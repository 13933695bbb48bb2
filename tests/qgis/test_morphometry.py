"""Morphometry in the real QGIS: processing.run, qgis_process, the dialog, a model, bad input."""

import os
import re
from pathlib import Path

import numpy as np
import pytest
from clouds import plane_points, read_las, write_las
from layer_styles import style_xml
from models import build_model

ALGORITHM = "slopechange:morphometry"
ATTRIBUTES = [
    "normal_x",
    "normal_y",
    "normal_z",
    "azimuth",
    "slope",
    "roughness",
    "density",
    "neighbours",
]


@pytest.fixture(scope="module")
def north_east_plane(tmp_path_factory):
    """A plane dipping 40° towards the north-east (azimuth 45) with 2 cm noise."""
    folder = tmp_path_factory.mktemp("morphometry")
    xyz = plane_points(40.0, 45.0, n=6000, size=20.0, noise=0.02, seed=1)
    return write_las(folder / "plane.las", xyz, epsg=32633)


def _run(parameters):
    import processing

    return processing.run(ALGORITHM, parameters)


def test_processing_run_writes_a_loadable_copc_with_the_right_values(
    qgis_app, north_east_plane, tmp_path
):
    from qgis.core import QgsPointCloudLayer

    output = str(tmp_path / "morphometry.copc.laz")
    report = str(tmp_path / "morphometry.html")
    result = _run(
        {"INPUT": north_east_plane, "CUBE_HALF_SIDE": 1.0, "OUTPUT": output, "REPORT": report}
    )
    assert result["OUTPUT"] == output
    assert result["POINTS"] == 6000

    layer = QgsPointCloudLayer(output, "morphometry", "copc")
    assert layer.isValid()
    assert layer.pointCount() == 6000
    assert layer.crs().authid() == "EPSG:32633"
    names = [attribute.name() for attribute in layer.attributes().attributes()]
    for name in ATTRIBUTES:
        assert name in names

    data = read_las(output)
    interior = np.abs(data.x - np.median(data.x)) < 5  # away from the patch's edges
    assert np.nanmedian(data["slope"][interior]) == pytest.approx(40.0, abs=0.5)
    assert np.nanmedian(data["azimuth"][interior]) == pytest.approx(45.0, abs=0.5)
    assert np.nanmedian(data["roughness"][interior]) == pytest.approx(0.02, rel=0.15)
    assert np.all(data["normal_z"] > 0)

    html = Path(report).read_text(encoding="utf-8")
    assert html.count("<svg") >= 4
    for name in ("azimuth", "slope", "roughness", "density"):
        assert name in html
    # the dip direction as a rose with its circular mean (the plane faces 45°), no histogram
    assert "Rose diagram of azimuth" in html and "Histogram of azimuth" not in html
    petals = re.findall(r'class="petal" data-count="(\d+)"', html)
    assert sum(map(int, petals)) == np.isfinite(data["azimuth"]).sum()
    mean = re.search(r"mean direction \(°\)</td><td>([0-9.]+)</td>", html)
    assert float(mean.group(1)) == pytest.approx(45.0, abs=1.0)


def test_qgis_process_json_run(qgis_process, north_east_plane, tmp_path):
    output = str(tmp_path / "out.las")
    code, result, stderr = qgis_process(
        ALGORITHM, INPUT=north_east_plane, CUBE_HALF_SIDE=1.5, OUTPUT=output
    )
    assert code == 0, stderr
    assert result["results"]["OUTPUT"] == output
    assert result["results"]["POINTS"] == 6000
    data = read_las(output)
    assert np.nanmedian(data["slope"]) == pytest.approx(40.0, abs=1.0)
    assert data.header.parse_crs().to_epsg() == 32633


def test_text_output_for_cloudcompare(qgis_app, north_east_plane, tmp_path):
    output = str(tmp_path / "morphometry.txt")
    _run({"INPUT": north_east_plane, "OUTPUT": output})
    header = Path(output).read_text(encoding="utf-8").splitlines()[0].split()
    assert header[:3] == ["x", "y", "z"]
    assert set(ATTRIBUTES) <= set(header)


def test_sensor_orientation_turns_the_normals(qgis_app, north_east_plane, tmp_path):
    output = str(tmp_path / "sensor.las")
    # a sensor below the plane: normals must point down towards it
    _run(
        {
            "INPUT": north_east_plane,
            "OUTPUT": output,
            "NORMAL_ORIENTATION": 1,
            "SENSOR_POSITION": "500000, 4600000, 200",
        }
    )
    data = read_las(output)
    assert np.nanmax(data["normal_z"]) < 0
    # the dip direction of the plane does not depend on which way the normal looks
    assert np.nanmedian(data["azimuth"]) == pytest.approx(45.0, abs=1.0)


def test_dialog_builds_and_algorithm_goes_into_a_model(qgis_app, north_east_plane, tmp_path):
    from processing.gui.AlgorithmDialog import AlgorithmDialog
    from qgis.core import QgsApplication, QgsProcessingContext, QgsProcessingFeedback

    algorithm = QgsApplication.processingRegistry().createAlgorithmById(ALGORITHM)
    dialog = AlgorithmDialog(algorithm)
    wrappers = dialog.mainWidget().wrappers
    assert {"INPUT", "CUBE_HALF_SIDE", "MIN_POINTS", "OUTPUT", "REPORT"} <= set(wrappers)

    model = build_model(
        ["cloud"],
        [
            (
                "morphometry",
                ALGORITHM,
                {"INPUT": ("input", "cloud"), "CUBE_HALF_SIDE": 1.0},
                "cloud_out",
            )
        ],
    )

    destination = str(tmp_path / "model.copc.laz")
    context, feedback = QgsProcessingContext(), QgsProcessingFeedback()
    results, ok = model.run(
        {"cloud": north_east_plane, "morphometry:cloud_out": destination}, context, feedback
    )
    assert ok
    assert os.path.exists(destination)


def test_runs_in_a_background_task_like_the_gui(qgis_app, north_east_plane, tmp_path):
    from qgis.core import (
        QgsApplication,
        QgsProcessingAlgRunnerTask,
        QgsProcessingContext,
        QgsProcessingFeedback,
    )
    from qgis.PyQt.QtCore import QEventLoop

    algorithm = QgsApplication.processingRegistry().createAlgorithmById(ALGORITHM)
    output = str(tmp_path / "task.las")
    context, feedback = QgsProcessingContext(), QgsProcessingFeedback()
    task = QgsProcessingAlgRunnerTask(
        algorithm, {"INPUT": north_east_plane, "OUTPUT": output}, context, feedback
    )
    outcome = {}
    loop = QEventLoop()

    def finished(successful, results):
        outcome["ok"] = successful
        loop.quit()

    task.executed.connect(finished)
    QgsApplication.taskManager().addTask(task)
    loop.exec()
    assert outcome["ok"]
    assert os.path.exists(output)


def _bad_inputs(folder):
    """name -> (parameters, words the message must contain)."""
    empty = folder / "empty.las"
    write_las(empty, np.zeros((0, 3)) + 1.0)
    no_numbers = folder / "words.txt"
    no_numbers.write_text("this is not\na point cloud\n", encoding="utf-8")
    geographic = write_las(
        folder / "degrees.las",
        plane_points(10, 0, n=500, size=0.01) * [0, 0, 1] + [12, 45, 0],
        4326,
    )
    sparse = write_las(folder / "sparse.las", np.arange(300.0).reshape(100, 3) * 100.0)
    one_spot = write_las(folder / "one_spot.las", np.tile(plane_points(0, 0, n=1), (50, 1)))
    plane = write_las(folder / "plane.las", plane_points(10, 0, n=500))
    return {
        "missing file": ({"INPUT": str(folder / "nowhere.las")}, "does not exist"),
        "empty cloud": ({"INPUT": str(empty)}, "no point"),
        "text without numbers": ({"INPUT": str(no_numbers)}, "number"),
        "geographic CRS": ({"INPUT": geographic}, "geographic"),
        "R zero": ({"INPUT": plane, "CUBE_HALF_SIDE": 0}, "greater than 0"),
        "isolated points": ({"INPUT": sparse}, "too sparse"),
        "all points at one spot": ({"INPUT": one_spot}, "one spot"),
        "R not a number": ({"INPUT": plane, "CUBE_HALF_SIDE": "abc"}, "not a number"),
        "a folder": ({"INPUT": str(folder)}, "is a folder"),
    }


@pytest.fixture(scope="module")
def bad_inputs(tmp_path_factory):
    return _bad_inputs(tmp_path_factory.mktemp("bad"))


@pytest.mark.parametrize(
    "case",
    [
        "missing file",
        "empty cloud",
        "text without numbers",
        "geographic CRS",
        "R zero",
        "isolated points",
        "all points at one spot",
        "R not a number",
        "a folder",
    ],
)
def test_bad_input_gives_a_clear_message_and_no_output(qgis_app, bad_inputs, case, tmp_path):
    from qgis.core import QgsProcessingException

    parameters, words = bad_inputs[case]
    output = tmp_path / "out.copc.laz"
    with pytest.raises(QgsProcessingException) as error:
        _run({**parameters, "OUTPUT": str(output)})
    assert words in str(error.value).lower()
    assert "traceback" not in str(error.value).lower()
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("case", ["missing file", "geographic CRS", "isolated points"])
def test_bad_input_through_qgis_process_exits_1(qgis_process, bad_inputs, case, tmp_path):
    parameters, words = bad_inputs[case]
    output = tmp_path / "out.copc.laz"
    code, _result, stderr = qgis_process(ALGORITHM, **parameters, OUTPUT=str(output))
    assert code == 1
    assert words in stderr.lower()
    assert "Traceback" not in stderr
    assert os.listdir(tmp_path) == []


def test_outputs_load_styled_when_the_toolbox_loads_them(qgis_app, north_east_plane, tmp_path):
    import processing
    from qgis.core import QgsProcessingOutputLayerDefinition, QgsProject

    # as the dialog passes an output with "Open output file after running" ticked
    output = QgsProcessingOutputLayerDefinition(
        str(tmp_path / "styled.copc.laz"), QgsProject.instance()
    )
    result = processing.runAndLoadResults(ALGORITHM, {"INPUT": north_east_plane, "OUTPUT": output})
    assert result["OUTPUT"].endswith("styled.copc.laz")
    layer = QgsProject.instance().mapLayersByName("Morphometry")[0]
    assert layer is not None and layer.isValid()
    assert layer.renderer().type() == "ramp"
    assert layer.renderer().attribute() == "slope"
    # a 3D map view shows it at once, with the 2D style's ramp
    style = style_xml(layer)
    symbol = style.find("renderer-3d/symbol")
    assert symbol.get("type") == "color-ramp" and symbol.get("rendering-parameter") == "slope"
    assert (symbol.get("color-ramp-shader-min"), symbol.get("color-ramp-shader-max")) == ("0", "90")

    def stops(shader):
        return [(item.get("value"), item.get("color")) for item in shader.iter("item")]

    assert stops(symbol.find("colorrampshader")) == stops(style.find("renderer/colorrampshader"))
    assert len(stops(symbol.find("colorrampshader"))) >= 3
    QgsProject.instance().removeMapLayer(layer)


@pytest.mark.parametrize(
    "name, words", [("out.shp", "unknown point cloud extension"), ("no/out.las", "does not exist")]
)
def test_a_wrong_output_is_refused_before_the_work(
    qgis_app, north_east_plane, tmp_path, name, words
):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException, match=words):
        _run({"INPUT": north_east_plane, "OUTPUT": str(tmp_path / name)})
    assert os.listdir(tmp_path) == []


def test_each_report_is_named_after_its_algorithm_and_dated_in_the_results_viewer(qgis_app):
    import datetime

    from qgis.core import QgsApplication, QgsProcessingOutputHtml

    today = datetime.date.today().isoformat()
    registry = QgsApplication.processingRegistry()
    provider = registry.providerById("slopechange")
    named = {}
    for listed in provider.algorithms():
        # a new instance, as the toolbox makes for each dialog it opens
        algorithm = registry.createAlgorithmById(listed.id())
        report = algorithm.outputDefinition("REPORT")
        if report is not None:  # the Results Viewer lists an HTML output by its description
            assert isinstance(report, QgsProcessingOutputHtml)
            named[algorithm.displayName()] = report.description()
            # the dialog's label stays the plain name
            assert algorithm.parameterDefinition("REPORT").description() == (
                f"{algorithm.displayName()} report"
            )
    assert named["Cluster Zones"] == f"Cluster Zones report, {today}"
    assert all(text == f"{name} report, {today}" for name, text in named.items()), named
    assert len(named) >= 5


def test_the_results_viewer_entry_of_a_run_from_the_dialog(qgis_app, north_east_plane, tmp_path):
    """A run from the dialog, as a user starts it (Run): when it ends the report goes into
    the Results Viewer's list under the algorithm's name and the date, and the dock adds the
    time of day."""
    import datetime
    import time

    from processing.core.ProcessingResults import resultsList
    from processing.gui.AlgorithmDialog import AlgorithmDialog
    from processing.gui.ResultsDock import TreeResultItem
    from qgis.core import QgsApplication, QgsProcessingContext

    algorithm = QgsApplication.processingRegistry().createAlgorithmById(ALGORITHM)
    dialog = AlgorithmDialog(algorithm)
    report = str(tmp_path / "morphometry.html")
    context = QgsProcessingContext()
    wrappers = dialog.mainWidget().wrappers
    values = {"INPUT": north_east_plane, "OUTPUT": str(tmp_path / "m.copc.laz"), "REPORT": report}
    for name, value in values.items():
        wrappers[name].setParameterValue(value, context)
    finished = []
    dialog.algorithmFinished.connect(lambda ok, results: finished.append(ok))
    before = len(resultsList.getResults())
    dialog.runAlgorithm()
    deadline = time.monotonic() + 120
    while not finished and time.monotonic() < deadline:
        QgsApplication.processEvents()
        time.sleep(0.05)
    assert finished == [True]
    entries = resultsList.getResults()[before:]
    assert [(entry.name, entry.filename) for entry in entries] == [
        (f"Morphometry report, {datetime.date.today().isoformat()}", report)
    ]
    assert os.path.isfile(report)
    shown = TreeResultItem(entries[0]).text(0)
    assert shown == f"{entries[0].name} [{time.strftime('%I:%M:%S%p', entries[0].timestamp)}]"


def test_the_workflow_model_dates_its_reports_in_the_results_viewer(qgis_app):
    """Each report output of a new instance of the workflow model (one per dialog) is named
    after its step and the date, as the algorithms' reports are; the dialog's labels keep
    the plain names."""
    import datetime

    from qgis.core import QgsApplication, QgsProcessingOutputHtml

    today = datetime.date.today().isoformat()
    model = QgsApplication.processingRegistry().createAlgorithmById("slopechange:workflow")
    reports = {
        output.name(): output.description()
        for output in model.outputDefinitions()
        if isinstance(output, QgsProcessingOutputHtml)
    }
    assert len(reports) >= 5, reports
    for name, description in reports.items():
        plain = model.parameterDefinition(name).description()
        assert plain.endswith("report"), plain
        assert description == f"{plain}, {today}"

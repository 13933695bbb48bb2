"""Inputs as a user gives them: layers, text files, CRS overrides, feet, selections, and a
QGIS whose Python lacks the plugin's packages."""

import os
import subprocess

import numpy as np
import pytest
from clouds import ORIGIN, plane_points, read_las, write_las
from locations import SAMPLE

AUTZEN_2010 = os.path.join(SAMPLE, "autzen-bmx-2010.las")
AUTZEN_2023 = os.path.join(SAMPLE, "autzen-bmx-2023.las")
US_FOOT = 1200 / 3937


def _run(algorithm, parameters, feedback=None):
    import processing

    return processing.run(f"slopechange:{algorithm}", parameters, feedback=feedback)


def test_a_loaded_copc_layer_is_an_input(qgis_app, tmp_path):
    from qgis.core import QgsPointCloudLayer

    source = write_las(tmp_path / "plane.las", plane_points(25, 300, n=3000, noise=0.01))
    copc = str(tmp_path / "plane.copc.laz")
    _run("morphometry", {"INPUT": source, "OUTPUT": copc})
    layer = QgsPointCloudLayer(copc, "plane", "copc")
    assert layer.isValid()
    output = str(tmp_path / "again.las")
    result = _run("morphometry", {"INPUT": layer, "OUTPUT": output})
    assert result["POINTS"] == 3000
    assert np.nanmedian(read_las(output)["azimuth"]) == pytest.approx(300, abs=1)


def test_a_cloudcompare_text_file_without_crs_is_an_input(qgis_app, tmp_path):
    xyz = plane_points(35, 200, n=3000, noise=0.01)
    text = tmp_path / "cloud.txt"
    np.savetxt(text, np.column_stack([xyz, np.arange(3000)]), fmt="%.4f", header="X Y Z id")
    output = str(tmp_path / "out.txt")
    result = _run("morphometry", {"INPUT": str(text), "OUTPUT": output, "CRS": "EPSG:32633"})
    assert result["POINTS"] == 3000
    table = np.genfromtxt(output, names=True)
    assert np.nanmedian(table["slope"]) == pytest.approx(35, abs=1)
    assert np.nanmedian(table["azimuth"]) == pytest.approx(200, abs=1)


def test_the_crs_parameter_overrides_the_file(qgis_app, tmp_path):
    from qgis.core import QgsPointCloudLayer

    source = write_las(tmp_path / "nocrs.las", plane_points(10, 10, n=2000), epsg=None)
    output = str(tmp_path / "out.copc.laz")
    _run("morphometry", {"INPUT": source, "OUTPUT": output, "CRS": "EPSG:25832"})
    assert QgsPointCloudLayer(output, "out", "copc").crs().authid() == "EPSG:25832"


def test_heights_in_us_feet_are_converted_to_metres(qgis_app, tmp_path):
    """Autzen: x, y in metres, z in US survey feet. The same cloud with z in metres must give
    the same slopes, and distances in metres."""
    import laspy

    output_feet = str(tmp_path / "feet.las")
    _run("morphometry", {"INPUT": AUTZEN_2010, "CUBE_HALF_SIDE": 3, "OUTPUT": output_feet})
    data = laspy.read(AUTZEN_2010)
    metric = np.column_stack([data.x, data.y, np.asarray(data.z) * US_FOOT])
    metric_path = write_las(tmp_path / "metres.las", metric, epsg=2991)
    output_metres = str(tmp_path / "metres_out.las")
    _run("morphometry", {"INPUT": metric_path, "CUBE_HALF_SIDE": 3, "OUTPUT": output_metres})
    feet, metres = read_las(output_feet), read_las(output_metres)
    assert np.nanmedian(feet["slope"]) == pytest.approx(np.nanmedian(metres["slope"]), abs=0.05)
    # the output keeps the input's records: z still in feet
    assert np.allclose(feet.z, data.z)

    distances = str(tmp_path / "nd.las")
    result = _run(
        "normaldistance",
        {
            "REFERENCE": AUTZEN_2010,
            "COMPARED": AUTZEN_2023,
            "CUBE_HALF_SIDE": 3,
            "BASE_HALF_SIDE": 2,
            "MAX_LENGTH": 6,
            "NORMAL_MODE": 1,
            "AVERAGE_HALF_SIDE": 0,
            "OUTPUT": distances,
        },
    )
    # vertical change of the reshaped jumps, in metres: within the height range in metres
    d = read_las(distances)["distance"]
    z_range_m = (data.z.max() - data.z.min()) * US_FOOT
    assert np.nanmax(np.abs(d)) < z_range_m
    assert abs(result["MEDIAN_DISTANCE"]) < 2.0


def _stable_layer(rings):
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsProject, QgsVectorLayer

    layer = QgsVectorLayer("Polygon?crs=EPSG:32633", "stable", "memory")
    for ring in rings:
        feature = QgsFeature()
        feature.setGeometry(QgsGeometry.fromPolygonXY([[QgsPointXY(x, y) for x, y in ring]]))
        layer.dataProvider().addFeature(feature)
    QgsProject.instance().addMapLayer(layer)
    return layer


def _square(x, y, half):
    x, y = ORIGIN[0] + x, ORIGIN[1] + y
    return [(x - half, y - half), (x + half, y - half), (x + half, y + half), (x - half, y + half)]


@pytest.fixture(scope="module")
def noisy_distances(tmp_path_factory):
    """A flat cloud whose avg_distance is noise, with a 0.5 m offset east of x = 0."""
    rng = np.random.default_rng(11)
    gx, gy = np.meshgrid(np.arange(-20, 20, 0.5), np.arange(-20, 20, 0.5))
    xyz = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)]) + ORIGIN
    values = rng.normal(0, 0.03, gx.size) + np.where(gx.ravel() > 0, 0.5, 0.0)
    folder = tmp_path_factory.mktemp("selection")
    return write_las(folder / "nd.las", xyz, extra={"avg_distance": values.astype(np.float32)})


def test_selected_features_only(qgis_app, noisy_distances):
    from qgis.core import QgsProcessingFeatureSourceDefinition

    layer = _stable_layer([_square(-10, 0, 5), _square(10, 0, 5)])
    everything = _run("levelofdetection", {"INPUT": noisy_distances, "STABLE_AREAS": layer})
    layer.selectByIds([1])  # the western square only: truly stable
    selected = _run(
        "levelofdetection",
        {
            "INPUT": noisy_distances,
            "STABLE_AREAS": QgsProcessingFeatureSourceDefinition(layer.id(), True),
        },
    )
    assert selected["STABLE_POINTS"] < everything["STABLE_POINTS"]
    assert selected["LOD"] == pytest.approx(0.03, rel=0.15)
    assert everything["LOD"] > 0.2


def test_few_stable_points_give_a_warning(qgis_app, noisy_distances):
    from qgis.core import QgsProcessingFeedback

    class Recorder(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.warnings = []

        def pushWarning(self, text):
            self.warnings.append(text)

    recorder = Recorder()
    tiny = _stable_layer([_square(-10, 0, 1.2)])
    result = _run("levelofdetection", {"INPUT": noisy_distances, "STABLE_AREAS": tiny}, recorder)
    assert 0 < result["STABLE_POINTS"] < 30
    assert any("unreliable" in warning for warning in recorder.warnings)


def test_missing_packages_give_the_install_command_not_a_crash(qgis_process_env, tmp_path):
    """QGIS's own Python without laspy/numba: the plugin still loads, the algorithm says what
    to install."""
    env = dict(qgis_process_env)
    env.pop("PYTHONPATH")
    listing = subprocess.run(["qgis_process", "list"], env=env, capture_output=True, text=True)
    assert "slopechange:morphometry" in listing.stdout
    output = tmp_path / "out.copc.laz"
    completed = subprocess.run(
        [
            "qgis_process",
            "run",
            "slopechange:morphometry",
            "--",
            f"INPUT={os.path.join(SAMPLE, 'mountain_2021.laz')}",
            f"OUTPUT={output}",
        ],
        env=env,
        capture_output=True,
        text=True,
    )
    assert completed.returncode == 1
    assert "laspy" in completed.stderr and "pip install" in completed.stderr
    assert "Traceback" not in completed.stderr
    assert not output.exists()


def test_no_output_may_write_over_an_input(qgis_app, tmp_path):
    import shutil

    from qgis.core import QgsProcessingException

    reference = str(shutil.copy(os.path.join(SAMPLE, "mountain_2021.laz"), tmp_path / "ref.laz"))
    compared = str(shutil.copy(os.path.join(SAMPLE, "mountain_2022.laz"), tmp_path / "cmp.laz"))
    before = {path: os.path.getsize(path) for path in (reference, compared)}
    cases = [
        (
            "morphometry",
            {"INPUT": reference, "OUTPUT": str(tmp_path / "m.las"), "REPORT": reference},
        ),
        ("normaldistance", {"REFERENCE": reference, "COMPARED": compared, "OUTPUT": compared}),
        (
            "morphometry",
            {
                "INPUT": reference,
                "OUTPUT": str(tmp_path / "m.las"),
                "REPORT": str(tmp_path / "m.las"),
            },
        ),
    ]
    for algorithm, parameters in cases:
        with pytest.raises(
            QgsProcessingException, match="write over the input|same file name|must be an .html"
        ):
            _run(algorithm, parameters)
    assert {path: os.path.getsize(path) for path in (reference, compared)} == before
    assert sorted(os.listdir(tmp_path)) == ["cmp.laz", "ref.laz"]


def test_a_report_in_a_missing_folder_stops_before_any_output(qgis_app, tmp_path):
    from qgis.core import QgsProcessingException

    source = write_las(tmp_path / "plane.las", plane_points(25, 300, n=2000))
    output = tmp_path / "out.las"
    with pytest.raises(QgsProcessingException, match="does not exist"):
        _run(
            "morphometry",
            {"INPUT": source, "OUTPUT": str(output), "REPORT": str(tmp_path / "nope" / "r.html")},
        )
    with pytest.raises(QgsProcessingException, match="must be an .html"):
        _run(
            "morphometry",
            {"INPUT": source, "OUTPUT": str(output), "REPORT": str(tmp_path / "r.txt")},
        )
    assert not output.exists()


def test_a_series_that_fails_in_a_later_period_leaves_nothing(qgis_app, tmp_path):
    from qgis.core import QgsProcessingException

    far = plane_points(0, 0, n=500) + [9000.0, 0.0, 0.0]
    far_path = write_las(tmp_path / "far.las", far, epsg=32642)
    folder = tmp_path / "series"
    with pytest.raises(QgsProcessingException, match="do not overlap"):
        _run(
            "changeseries",
            {
                "REFERENCE": os.path.join(SAMPLE, "mountain_2021.laz"),
                "EPOCHS": [os.path.join(SAMPLE, "mountain_2022.laz"), far_path],
                "DATES": "2021-06-01,2022-06-01,2023-06-01",
                "CUBE_HALF_SIDE": 3,
                "BASE_HALF_SIDE": 2,
                "MAX_LENGTH": 8,
                "LOD_METHOD": 3,
                "LOD_VALUE": 0.3,
                "OUTPUT_FOLDER": str(folder),
                "ZONES": str(tmp_path / "z.gpkg"),
                "EVOLUTION": str(tmp_path / "e.csv"),
            },
        )
    assert not folder.exists()
    assert sorted(os.listdir(tmp_path)) == ["far.las"]


def test_a_script_may_drop_the_plugin_object(tmp_path):
    """``classFactory(None).initProcessing()`` without keeping the plugin, as scripts do."""
    import sys

    from locations import BUILD

    script = tmp_path / "script.py"
    script.write_text(
        "import gc, os, sys\n"
        f"sys.path.insert(0, {BUILD!r}); sys.path.append('/usr/share/qgis/python/plugins')\n"
        "from qgis.testing import start_app\n"
        "app = start_app()\n"
        "from processing.core.Processing import Processing\n"
        "Processing.initialize()\n"
        "import processing, slope_change\n"
        "slope_change.classFactory(None).initProcessing()\n"
        "gc.collect()\n"
        f"result = processing.run('slopechange:morphometry', {{'INPUT': {AUTZEN_2010!r}, "
        f"'CUBE_HALF_SIDE': 3, 'OUTPUT': {str(tmp_path / 'out.las')!r}}})\n"
        "print('POINTS', result['POINTS'])\n",
        encoding="utf-8",
    )
    completed = subprocess.run(
        [sys.executable, str(script)], capture_output=True, text=True, timeout=300
    )
    assert "POINTS 829" in completed.stdout, completed.stderr[-2000:]

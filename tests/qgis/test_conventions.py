"""QGIS conventions: point-cloud layer parameters that still take LAS/LAZ files without
PDAL, attributes bound to their input, advanced parameters, readable help in qgis_process
and plain numbers in the CSV tables."""

import csv
import os
import subprocess

import pytest
from locations import SAMPLE

EPOCH_2021 = os.path.join(SAMPLE, "mountain_2021.laz")
EPOCH_2022 = os.path.join(SAMPLE, "mountain_2022.laz")
EPOCH_2023 = os.path.join(SAMPLE, "mountain_2023.laz")
SERIES = {
    "CUBE_HALF_SIDE": 3,
    "BASE_HALF_SIDE": 2,
    "MAX_LENGTH": 8,
    "LOD_METHOD": 3,
    "LOD_VALUE": 0.3,
    "DATES": "2021-06-01,2022-06-01,2023-06-01",
}


def _algorithm(name):
    from qgis.core import QgsApplication

    return QgsApplication.processingRegistry().algorithmById(f"slopechange:{name}")


@pytest.fixture(scope="module")
def copc_2023(qgis_app, tmp_path_factory):
    """The 2023 sample as a COPC file, which this QGIS opens as a point cloud layer."""
    from slopechange.io import read_point_cloud, write_point_cloud

    path = str(tmp_path_factory.mktemp("copc") / "mountain_2023.copc.laz")
    cloud = read_point_cloud(EPOCH_2023)
    write_point_cloud(path, cloud, {})
    return path


def test_later_surveys_take_a_project_layer_and_a_las_file_together(qgis_app, copc_2023, tmp_path):
    """EPOCHS is a multiple point-cloud layer parameter: a layer of the project (by id) and a
    plain LAZ (no layer without PDAL) in one run; the period of the layer equals the period
    of the same survey given as a file."""
    import processing
    from qgis.core import QgsPointCloudLayer, QgsProject

    layer = QgsPointCloudLayer(copc_2023, "survey 2023", "copc")
    assert layer.isValid()
    QgsProject.instance().addMapLayer(layer)
    try:
        results = {}
        for label, epochs in (
            ("layer", [EPOCH_2022, layer.id()]),
            ("file", [EPOCH_2022, copc_2023]),
        ):
            folder = tmp_path / label
            result = processing.run(
                "slopechange:changeseries",
                {
                    **SERIES,
                    "REFERENCE": EPOCH_2021,
                    "EPOCHS": epochs,
                    "OUTPUT_FOLDER": str(folder),
                    "ZONES": str(tmp_path / f"{label}.gpkg"),
                    "EVOLUTION": str(tmp_path / f"{label}.csv"),
                },
            )
            assert result["PERIODS"] == 2
            with open(tmp_path / f"{label}.csv", encoding="utf-8") as table:
                results[label] = list(csv.DictReader(table))
        assert results["layer"] == results["file"] and len(results["layer"]) >= 2
    finally:
        QgsProject.instance().removeMapLayer(layer.id())


def test_a_later_survey_that_is_neither_file_nor_layer_is_named(qgis_app, tmp_path):
    from qgis.core import QgsProcessingContext

    algorithm = _algorithm("changeseries")
    missing = str(tmp_path / "gone.laz")
    for value, words in ((missing, "does not exist"), ("no such layer", "neither")):
        ok, message = algorithm.checkParameterValues(
            {"REFERENCE": EPOCH_2021, "EPOCHS": [EPOCH_2022, value]}, QgsProcessingContext()
        )
        assert not ok and words in message and value in message


def test_field_is_an_attribute_of_its_input_and_a_typed_name_still_works(qgis_app, tmp_path):
    """FIELD lists the attributes of INPUT; with a LAS file input (not a layer) a typed name
    is taken: the zones differ between the two distance attributes."""
    import processing
    from qgis.core import QgsProcessingParameterPointCloudAttribute

    for name in ("levelofdetection", "clusterzones"):
        field = _algorithm(name).parameterDefinition("FIELD")
        assert isinstance(field, QgsProcessingParameterPointCloudAttribute)
        assert field.parentLayerParameterName() == "INPUT"
    distances = str(tmp_path / "d.laz")
    processing.run(
        "slopechange:normaldistance",
        {
            **{k: SERIES[k] for k in ("CUBE_HALF_SIDE", "BASE_HALF_SIDE", "MAX_LENGTH")},
            "REFERENCE": EPOCH_2021,
            "COMPARED": EPOCH_2022,
            "OUTPUT": distances,
        },
    )
    zones = {}
    for field in ("distance", "avg_distance"):
        result = processing.run(
            "slopechange:clusterzones",
            {
                "INPUT": distances,
                "FIELD": field,
                "LOD": 0.3,
                "FACTOR": 2,
                "ZONES": str(tmp_path / f"z_{field}.gpkg"),
            },
        )
        zones[field] = result
    counts = {field: result["ZONE_COUNT"] for field, result in zones.items()}
    assert min(counts.values()) >= 1 and counts["distance"] != counts["avg_distance"]


def test_rarely_changed_parameters_are_advanced_and_spin_boxes_have_decimals(qgis_app):
    from qgis.core import QgsProcessingParameterDefinition

    algorithm = _algorithm("changeseries")

    def advanced(name):
        flags = algorithm.parameterDefinition(name).flags()
        return bool(flags & QgsProcessingParameterDefinition.FlagAdvanced)

    for name in ("MIN_POINTS", "REGISTRATION_ERROR", "CORRECT_BIAS", "HULL", "CRS", "FIELD"):
        assert advanced(name), name
    for name in ("REFERENCE", "EPOCHS", "CUBE_HALF_SIDE", "FACTOR", "ZONES", "EVOLUTION"):
        assert not advanced(name), name
    decimals = {
        name: algorithm.parameterDefinition(name).metadata()["widget_wrapper"]["decimals"]
        for name in ("CUBE_HALF_SIDE", "FACTOR", "CONCAVE_RATIO", "ALARM_RATE", "LOD_VALUE")
    }
    assert decimals == {
        "CUBE_HALF_SIDE": 3,
        "FACTOR": 1,
        "CONCAVE_RATIO": 2,
        "ALARM_RATE": 2,
        "LOD_VALUE": 3,
    }


def test_qgis_process_help_is_plain_text(qgis_process_env):
    completed = subprocess.run(
        ["qgis_process", "help", "slopechange:morphometry"],
        env=qgis_process_env,
        capture_output=True,
        text=True,
        check=True,
    )
    description = completed.stdout.split("Arguments")[0]
    assert "<p>" not in description and "<b>" not in description and "&gt;" not in description
    assert "\n- " in description  # the list items, one a line
    assert "Morphometry" in description and len(description.splitlines()) > 8


def test_plain_text_keeps_a_lone_less_than_sign(qgis_app):
    from slope_change.slope_change_provider.help import plain_text

    text = plain_text("<p>d &lt; 0 when <b>lost</b>, and a < b > c</p><ul><li>one</li></ul>")
    assert text == "d < 0 when lost, and a < b > c\n\n- one"


def test_whole_numbers_in_the_evolution_table_are_not_quoted(qgis_process, tmp_path):
    code, _, stderr = qgis_process(
        "slopechange:changeseries",
        **SERIES,
        REFERENCE=EPOCH_2021,
        EPOCHS=[EPOCH_2022, EPOCH_2023],
        OUTPUT_FOLDER=str(tmp_path / "f"),
        ZONES=str(tmp_path / "z.gpkg"),
        EVOLUTION=str(tmp_path / "e.csv"),
    )
    assert code == 0, stderr
    lines = (tmp_path / "e.csv").read_text(encoding="utf-8").splitlines()
    assert lines[0].startswith("track_id,period,start_date,end_date,days,zone_id,sign")
    first = next(csv.DictReader(lines))
    assert first["days"] == "365" and int(first["n_points"]) > 0
    assert '"' not in "".join(lines)


def test_the_dialog_with_a_las_file_input_takes_the_default_distance_attribute(qgis_app, tmp_path):
    """In the dialog, FIELD lists the input layer's attributes; a LAS file is no layer here,
    so the list is empty and the value left empty: the run takes avg_distance, the default."""
    import processing
    from processing.gui.AlgorithmDialog import AlgorithmDialog

    distances = str(tmp_path / "d.laz")
    processing.run(
        "slopechange:normaldistance",
        {
            "CUBE_HALF_SIDE": 3,
            "BASE_HALF_SIDE": 2,
            "MAX_LENGTH": 8,
            "REFERENCE": EPOCH_2021,
            "COMPARED": EPOCH_2022,
            "OUTPUT": distances,
        },
    )
    from qgis.core import QgsApplication

    # a new instance, as the toolbox opens: the registry's own goes with the provider
    algorithm = QgsApplication.processingRegistry().createAlgorithmById("slopechange:clusterzones")
    dialog = AlgorithmDialog(algorithm)
    left_empty = dialog.mainWidget().wrappers["FIELD"].parameterValue()
    assert not left_empty
    zones = {}
    for field in (left_empty, "avg_distance"):
        result = processing.run(
            "slopechange:clusterzones",
            {
                "INPUT": distances,
                "FIELD": field,
                "LOD": 0.3,
                "FACTOR": 2,
                "ZONES": str(tmp_path / f"z_{bool(field)}.gpkg"),
            },
        )
        zones[bool(field)] = result["ZONE_COUNT"]
    assert zones[False] == zones[True] > 0


def test_the_toolbox_groups_the_algorithms_by_what_they_do(qgis_app):
    """Preparation (Clean Cloud, Co-registration, the vegetation filters), Change (the
    thesis' four steps), Time series (Change Series); the model stands apart, as models do."""
    from qgis.core import QgsApplication

    provider = QgsApplication.processingRegistry().providerById("slopechange")
    groups = {}
    for algorithm in provider.algorithms():
        groups.setdefault(algorithm.groupId(), set()).add(algorithm.name())
    assert groups == {
        "preparation": {"cleancloud", "registration", "classifyvegetation", "groundfilter"},
        "change": {"morphometry", "normaldistance", "levelofdetection", "clusterzones"},
        "timeseries": {"changeseries"},
        "": {"workflow"},
    }
    names = {_algorithm(name).group() for name in ("cleancloud", "morphometry", "changeseries")}
    assert names == {"Preparation", "Change", "Time series"}

"""Change Series and the workflow model through qgis_process, on the bundled sample."""

import csv
import os
import re
from pathlib import Path

import laspy
import pytest
from locations import SAMPLE

EPOCH_2021 = os.path.join(SAMPLE, "mountain_2021.laz")
EPOCH_2022 = os.path.join(SAMPLE, "mountain_2022.laz")
EPOCH_2023 = os.path.join(SAMPLE, "mountain_2023.laz")
STABLE = os.path.join(SAMPLE, "stable_areas.geojson")
SAMPLE_PARAMETERS = {
    "CUBE_HALF_SIDE": 3,
    "BASE_HALF_SIDE": 2,
    "MAX_LENGTH": 8,
    "AVERAGE_HALF_SIDE": 3,
    "FACTOR": 2,
    "MIN_ZONE_POINTS": 50,
    "STABLE_AREAS": STABLE,
    "LOD_METHOD": 3,
    "LOD_VALUE": 0.3,
}


def _series(qgis_process, folder, epochs, **parameters):
    arguments = {**SAMPLE_PARAMETERS, **parameters}
    arguments.update(
        OUTPUT_FOLDER=folder,
        ZONES=os.path.join(folder, "zones.gpkg"),
        EVOLUTION=os.path.join(folder, "evolution.csv"),
        REPORT=os.path.join(folder, "series.html"),
    )
    return qgis_process(
        "slopechange:changeseries", REFERENCE=EPOCH_2021, EPOCHS=list(epochs), **arguments
    )


@pytest.fixture(scope="module")
def series_against_reference(qgis_process, tmp_path_factory):
    """2021 against 2023 and 2022 (given out of date order), with alert thresholds."""
    folder = str(tmp_path_factory.mktemp("series"))
    code, result, stderr = _series(
        qgis_process, folder, [EPOCH_2023, EPOCH_2022], PRE_ALARM_RATE=0.01, ALARM_RATE=0.05
    )
    assert code == 0, stderr
    with open(os.path.join(folder, "evolution.csv"), encoding="utf-8") as table:
        rows = list(csv.DictReader(table))
    return folder, result, rows


def test_periods_are_in_date_order_and_rates_are_distance_over_days(
    qgis_app, series_against_reference
):
    from qgis.core import QgsPointCloudLayer, QgsVectorLayer

    folder, result, rows = series_against_reference
    assert result["results"]["PERIODS"] == 2
    assert [row["end_date"] for row in rows] == sorted(row["end_date"] for row in rows)
    assert {(row["period"], row["end_date"], int(row["days"])) for row in rows} == {
        ("A", "2022-06-01", 365),
        ("B", "2023-06-01", 730),
    }
    for row in rows:
        rate = float(row["mean_dist_m"]) / int(row["days"])
        assert float(row["rate_m_per_day"]) == pytest.approx(rate)
        assert float(row["rate_mm_per_h"]) == pytest.approx(rate * 1000 / 24)
    for name in ("distances_A.copc.laz", "distances_B.copc.laz", "zones.gpkg", "series.html"):
        assert os.path.exists(os.path.join(folder, name))
    cloud = QgsPointCloudLayer(os.path.join(folder, "distances_B.copc.laz"), "B", "copc")
    assert cloud.isValid() and cloud.crs().authid() == "EPSG:32642"
    zones = QgsVectorLayer(os.path.join(folder, "zones.gpkg"), "zones", "ogr")
    assert zones.isValid() and zones.crs().authid() == "EPSG:32642"
    assert {"period", "track_id", "area_m2"} <= set(zones.fields().names())
    assert zones.featureCount() == len(rows)
    assert "<svg" in Path(folder, "series.html").read_text(encoding="utf-8")


#: evolution.csv's header: every measure names its unit (m, m2, m3, days, per day, per hour)
EVOLUTION_HEADER = [
    "track_id",
    "period",
    "start_date",
    "end_date",
    "days",
    "zone_id",
    "sign",
    "n_points",
    "area_m2",
    "mean_dist_m",
    "volume_m3",
    "rate_m_per_day",
    "rate_mm_per_h",
    "cumulative_dist_m",
    "interval_days",
    "interval_change_m",
    "interval_rate_mm_per_h",
    "alert",
    "lod_m",
]


def test_the_evolution_table_names_its_units_and_reads_back_in_qgis(
    qgis_app, series_against_reference
):
    """The header row names the units, in names QGIS's delimited-text provider takes as they
    are (no quoting, no renaming); its values read back equal and agree with each other."""
    from qgis.core import QgsVectorLayer

    folder, _, rows = series_against_reference
    path = os.path.join(folder, "evolution.csv")
    with open(path, encoding="utf-8", newline="") as table:
        assert next(csv.reader(table)) == EVOLUTION_HEADER
    uri = f"file://{path}?type=csv&delimiter=,&detectTypes=yes&geomType=none"
    layer = QgsVectorLayer(uri, "evolution", "delimitedtext")
    assert layer.isValid() and layer.fields().names() == EVOLUTION_HEADER
    for name in ("days", "zone_id", "n_points", "interval_days"):
        assert layer.fields().field(name).typeName().lower().startswith("integer"), name
    for name in ("area_m2", "mean_dist_m", "volume_m3", "cumulative_dist_m", "lod_m"):
        assert layer.fields().field(name).isNumeric(), name
    features = list(layer.getFeatures())
    assert len(features) == len(rows) > 0
    for feature, row in zip(features, rows):
        for name in ("area_m2", "mean_dist_m", "interval_change_m", "lod_m"):
            assert feature[name] == pytest.approx(float(row[name]), rel=1e-12), name
        assert feature["lod_m"] == pytest.approx(0.3)  # LOD_VALUE, in metres
        # against the reference the cumulative displacement is the period's mean distance;
        # the volume is area × mean distance (m² × m = m³)
        assert feature["cumulative_dist_m"] == pytest.approx(feature["mean_dist_m"])
        assert feature["volume_m3"] == pytest.approx(feature["area_m2"] * feature["mean_dist_m"])
        rate = feature["interval_change_m"] / feature["interval_days"] * 1000 / 24
        assert feature["interval_rate_mm_per_h"] == pytest.approx(rate)
    # the report's evolution table has the same header
    page = Path(folder, "series.html").read_text(encoding="utf-8")
    assert "".join(f'<th class="text">{name}</th>' for name in EVOLUTION_HEADER) in page


def test_the_scar_and_the_bulge_are_followed_and_grow(series_against_reference):
    _, _, rows = series_against_reference
    by_track = {}
    for row in rows:
        by_track.setdefault(row["track_id"], {})[row["period"]] = row
    followed = [periods for periods in by_track.values() if set(periods) == {"A", "B"}]
    scar = min(followed, key=lambda periods: float(periods["A"]["mean_dist_m"]))
    bulge = max(followed, key=lambda periods: float(periods["A"]["mean_dist_m"]))
    assert int(scar["A"]["sign"]) == -1 and int(bulge["A"]["sign"]) == 1
    # truth (resources/sample/README.md): the scar deepens from 2 to 3 m, the bulge 1.5 to 2 m
    assert float(scar["B"]["mean_dist_m"]) < float(scar["A"]["mean_dist_m"]) < 0
    assert float(bulge["B"]["mean_dist_m"]) > float(bulge["A"]["mean_dist_m"]) > 0
    assert float(scar["B"]["area_m2"]) > float(scar["A"]["area_m2"])
    # alert levels follow the latest speed: the change since the previous epoch ÷ its days
    scar_b = scar["B"]
    assert int(scar_b["interval_days"]) == 365
    step = float(scar_b["mean_dist_m"]) - float(scar["A"]["mean_dist_m"])
    assert float(scar_b["interval_change_m"]) == pytest.approx(step)
    assert float(scar_b["interval_rate_mm_per_h"]) == pytest.approx(step / 365 * 1000 / 24)
    for periods in followed:
        for row in periods.values():
            speed = abs(float(row["interval_rate_mm_per_h"]))
            expected = "alarm" if speed > 0.05 else "pre-alarm" if speed > 0.01 else "ordinary"
            assert row["alert"] == expected


def test_the_report_opens_with_the_latest_alert_level_of_each_zone(series_against_reference):
    folder, _, rows = series_against_reference
    html = Path(folder, "series.html").read_text(encoding="utf-8")
    headings = re.findall(r"<h2[^>]*>([^<]*)</h2>", html)
    assert headings[0] == "Latest alert levels"
    first_page = html[html.index("Latest alert levels") : html.index("<h2", html.index("Latest"))]
    summary = re.findall(r"<tr><td>(\d+)</td>.*?<td class=\"text\">([a-z-]+)</td></tr>", first_page)
    latest = {}
    for row in rows:  # the evolution table is in period order
        latest[row["track_id"]] = row["alert"]
    assert dict(summary) == latest and set(latest.values()) <= {"ordinary", "pre-alarm", "alarm"}
    # one chart per followed zone
    assert html.count('class="series"') >= len(latest)
    assert len(re.findall(r"Cumulative displacement of zone \d+", html)) >= len(latest)


def test_each_against_the_previous_sums_the_displacements(qgis_process, tmp_path):
    code, _, stderr = _series(qgis_process, str(tmp_path), [EPOCH_2022, EPOCH_2023], MODE=1)
    assert code == 0, stderr
    with open(tmp_path / "evolution.csv", encoding="utf-8") as table:
        rows = list(csv.DictReader(table))
    assert {row["start_date"] for row in rows if row["period"] == "B"} == {"2022-06-01"}
    by_track = {}
    for row in rows:
        by_track.setdefault(row["track_id"], []).append(row)
    for track_rows in by_track.values():
        total = 0.0
        for row in track_rows:
            total += float(row["mean_dist_m"])
            assert float(row["cumulative_dist_m"]) == pytest.approx(total)


def test_a_survey_older_than_the_reference_is_refused(qgis_process, tmp_path):
    code, _, stderr = _series(
        qgis_process, str(tmp_path), [EPOCH_2022], DATES="2022-06-01,2020-01-01"
    )
    assert code == 1
    assert "older than the reference" in stderr and "Traceback" not in stderr


def test_an_epoch_that_does_not_overlap_is_named(qgis_process, tmp_path):
    far = laspy.read(EPOCH_2022)
    moved = far.x + 5000.0
    far.change_scaling(offsets=far.header.offsets + [5000.0, 0.0, 0.0])
    far.x = moved
    far_path = str(tmp_path / "far_away_2022.laz")
    far.write(far_path)
    folder = tmp_path / "out"
    folder.mkdir()
    code, _, stderr = _series(qgis_process, str(folder), [far_path])
    assert code == 1
    assert "far_away_2022.laz" in stderr and "do not overlap" in stderr


def test_alarm_thresholds_must_be_in_order(qgis_process, tmp_path):
    code, _, stderr = _series(
        qgis_process, str(tmp_path), [EPOCH_2022], PRE_ALARM_RATE=2, ALARM_RATE=1
    )
    assert code == 1 and "must be below the alarm rate" in stderr


def test_dates_must_match_the_surveys(qgis_process, tmp_path):
    code, _, stderr = _series(qgis_process, str(tmp_path), [EPOCH_2022], DATES="2021-06-01")
    assert code == 1 and "one date" in stderr


def test_workflow_model_runs_from_the_toolbox_id(qgis_process, tmp_path):
    from osgeo import ogr

    zones = str(tmp_path / "zones.gpkg")
    code, result, stderr = qgis_process(
        "slopechange:workflow",
        reference=EPOCH_2021,
        compared=EPOCH_2022,
        stable_areas=STABLE,
        cube_half_side=3,
        base_half_side=2,
        max_length=8,
        average_half_side=3,
        factor=2,
        lod_method=3,
        lod_value=0.3,
        min_zone_points=50,
        zones=zones,
        normal_distances_cloud=str(tmp_path / "nd.copc.laz"),
        cluster_zones_report=str(tmp_path / "zones.html"),
    )
    assert code == 0, stderr
    source = ogr.Open(zones)  # the layer lives only as long as its data source
    features = list(source.GetLayer(0))
    signs = sorted(feature.GetField("sign") for feature in features)
    assert signs == [-1, 1]
    # the steps' numbers are results of the model: the LoD given, the zones written
    numbers = result["results"]
    assert numbers["LOD"] == pytest.approx(0.3)
    assert (numbers["ZONE_COUNT"], numbers["NEGATIVE_ZONES"], numbers["POSITIVE_ZONES"]) == (
        2,
        1,
        1,
    )
    for sign, name in ((-1, "NEGATIVE_AREA"), (1, "POSITIVE_AREA")):
        area = sum(f.GetField("area_m2") for f in features if f.GetField("sign") == sign)
        assert numbers[name] == pytest.approx(area, rel=1e-3)
    assert os.path.exists(tmp_path / "nd.copc.laz") and os.path.exists(tmp_path / "zones.html")


def test_workflow_model_file_opens_in_the_model_designer(qgis_app):
    from processing.modeler.ModelerDialog import ModelerDialog
    from qgis.core import (
        QgsApplication,
        QgsProcessingModelAlgorithm,
        QgsProcessingParameterPointCloudLayer,
    )

    registered = QgsApplication.processingRegistry().algorithmById("slopechange:workflow")
    assert registered is not None
    for name in ("reference", "compared"):  # pickable from the project's point cloud layers
        definition = registered.parameterDefinition(name)
        assert isinstance(definition, QgsProcessingParameterPointCloudLayer)
    assert {"zones", "normal_distances_cloud", "cluster_zones_report"} <= {
        output.name() for output in registered.outputDefinitions()
    }
    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(registered.sourceFilePath())
    assert model.validate()[0]
    dialog = ModelerDialog.create(model)
    assert dialog.model().childAlgorithms().keys() == model.childAlgorithms().keys()


def test_stable_areas_that_miss_the_surveys_stop_the_series_at_once(qgis_process, tmp_path):
    import json

    far = tmp_path / "far.geojson"
    ring = [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]]
    far.write_text(
        json.dumps(
            {
                "type": "FeatureCollection",
                "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32642"}},
                "features": [
                    {
                        "type": "Feature",
                        "properties": {},
                        "geometry": {"type": "Polygon", "coordinates": [ring]},
                    }
                ],
            }
        ),
        encoding="utf-8",
    )
    folder = tmp_path / "series"
    code, _, stderr = _series(
        qgis_process, str(folder), [EPOCH_2022], STABLE_AREAS=str(far), LOD_METHOD=0
    )
    assert code == 1 and "None of the 1 stable-area polygons" in stderr
    assert not folder.exists()


@pytest.fixture(scope="module")
def offset_surveys(qgis_app, tmp_path_factory):
    """A flat slope surveyed twice: the second survey sits 0.08 m higher everywhere (a
    registration offset) and 0.5 m lower on a 6 m × 6 m scar; two named stable areas."""
    import numpy as np
    from clouds import ORIGIN, write_las
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer
    from slope_change.slope_change_provider.layer_outputs import new_field

    folder = tmp_path_factory.mktemp("offset")
    rng = np.random.default_rng(5)
    paths = []
    for number, offset in enumerate((0.0, 0.08)):
        xy = rng.uniform(0, 30, (20000, 2))
        z = offset + rng.normal(0, 0.01, len(xy))
        if offset:
            z -= 0.5 * ((xy[:, 0] > 18) & (xy[:, 0] < 24) & (xy[:, 1] > 18) & (xy[:, 1] < 24))
        xyz = np.column_stack([xy, z]) + ORIGIN
        paths.append(write_las(folder / f"survey{number}.las", xyz))
    stable = QgsVectorLayer("Polygon?crs=EPSG:32633", "stable", "memory")
    stable.dataProvider().addAttributes([new_field("name", "string")])
    stable.updateFields()
    for name, (x0, y0) in (("west scree", (2, 2)), ("east bench", (2, 14))):
        feature = QgsFeature(stable.fields())
        ring = [(x0, y0), (x0 + 8, y0), (x0 + 8, y0 + 8), (x0, y0 + 8)]
        points = [QgsPointXY(ORIGIN[0] + x, ORIGIN[1] + y) for x, y in ring]
        feature.setGeometry(QgsGeometry.fromPolygonXY([points]))
        feature.setAttributes([name])
        stable.dataProvider().addFeature(feature)
    return folder, paths, stable


OFFSET_PARAMETERS = {
    "CUBE_HALF_SIDE": 1,
    "BASE_HALF_SIDE": 0.5,
    "MAX_LENGTH": 2,
    "AVERAGE_HALF_SIDE": 1,
}
#: with the 95th percentile of |d| as LoD, the noise beyond it (5 % of the points) forms
#: only small clusters; the scar (every point significant) is one zone
OFFSET_ZONES = {"FACTOR": 3, "MIN_ZONE_POINTS": 300}


def _zones(path):
    """(sign, n_points, min_dist) of every zone of a zones layer, sorted."""
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(path, "zones", "ogr")
    assert layer.isValid(), path
    return sorted((f["sign"], f["n_points"], f["min_dist"]) for f in layer.getFeatures())


@pytest.mark.parametrize("correct_bias", [False, True])
def test_change_series_applies_correct_bias_as_the_steps_by_hand(
    offset_surveys, tmp_path, correct_bias, feedback_recorder
):
    import processing

    folder, (first, second), stable = offset_surveys
    feedback = feedback_recorder()
    series = processing.run(
        "slopechange:changeseries",
        {
            **OFFSET_PARAMETERS,
            **OFFSET_ZONES,
            "REFERENCE": first,
            "EPOCHS": [second],
            "DATES": "2024-01-01,2024-02-01",
            "STABLE_AREAS": stable,
            "LOD_METHOD": 2,
            "CORRECT_BIAS": correct_bias,
            "OUTPUT_FOLDER": str(tmp_path / "series"),
            "ZONES": str(tmp_path / "series_zones.gpkg"),
            "EVOLUTION": str(tmp_path / "evolution.csv"),
        },
        feedback=feedback,
    )
    # the zones step is Cluster Zones' own: its warning of a small F comes with it
    assert any("F = 3 is below" in warning for warning in feedback.warnings)
    nd = str(tmp_path / "nd.las")
    processing.run(
        "slopechange:normaldistance",
        {**OFFSET_PARAMETERS, "REFERENCE": first, "COMPARED": second, "OUTPUT": nd},
    )
    lod = processing.run(
        "slopechange:levelofdetection",
        {
            "INPUT": nd,
            "STABLE_AREAS": stable,
            "METHOD": 2,
            "CORRECT_BIAS": correct_bias,
            "OUTPUT": str(tmp_path / "lod.las"),
        },
    )
    processing.run(
        "slopechange:clusterzones",
        {
            **OFFSET_ZONES,
            "INPUT": str(tmp_path / "lod.las"),
            "LOD": lod["LOD"],
            "ZONES": str(tmp_path / "zones.gpkg"),
        },
    )
    with open(series["EVOLUTION"], encoding="utf-8") as table:
        rows = list(csv.DictReader(table))
    assert float(rows[0]["lod_m"]) == pytest.approx(lod["LOD"], rel=1e-6)
    by_series, by_hand = _zones(series["ZONES"]), _zones(str(tmp_path / "zones.gpkg"))
    assert len(by_series) == len(by_hand) == 1  # the scar, and only the scar
    (sign, n_points, deepest), (_, n_hand, deepest_hand) = by_series[0], by_hand[0]
    assert sign == -1 and 600 < n_points < 1700  # 36 m² at 22 points/m², and its rim
    assert n_points == pytest.approx(n_hand, abs=2)
    assert deepest == pytest.approx(deepest_hand, abs=1e-4)
    # the scar dropped 0.5 m; without the correction, the 0.08 m offset hides 0.08 of it
    assert deepest == pytest.approx(-0.5 if correct_bias else -0.42, abs=0.02)
    assert lod["LOD"] < 0.01 if correct_bias else lod["LOD"] > 0.08


def test_lod_names_the_stable_areas_and_warns_only_without_correct_bias(
    offset_surveys, tmp_path, feedback_recorder
):
    import processing

    folder, (first, second), stable = offset_surveys
    nd = str(tmp_path / "nd.las")
    processing.run(
        "slopechange:normaldistance",
        {**OFFSET_PARAMETERS, "REFERENCE": first, "COMPARED": second, "OUTPUT": nd},
    )
    for correct_bias in (False, True):
        recorder = feedback_recorder()
        report = tmp_path / f"lod_{correct_bias}.html"
        processing.run(
            "slopechange:levelofdetection",
            {
                "INPUT": nd,
                "STABLE_AREAS": stable,
                "CORRECT_BIAS": correct_bias,
                "REPORT": str(report),
            },
            feedback=recorder,
        )
        warned = any("Consider CORRECT_BIAS" in warning for warning in recorder.warnings)
        assert warned is not correct_bias
        text = report.read_text(encoding="utf-8")
        assert "west scree (1)" in text and "east bench (2)" in text
        assert "polygon 1" not in text


def test_registration_step_removes_the_offset_before_measuring(offset_surveys, tmp_path):
    """REGISTER: the later survey is moved down by the 0.08 m offset on the stable areas
    first; its registration error goes on to Normal Distance; the scar keeps its 0.5 m."""
    import json

    import numpy as np
    import processing
    from clouds import ORIGIN

    folder, (first, second), stable = offset_surveys
    output = tmp_path / "periods"
    processing.run(
        "slopechange:changeseries",
        {
            **OFFSET_PARAMETERS,
            **OFFSET_ZONES,
            "REFERENCE": first,
            "EPOCHS": [second],
            "DATES": "2024-01-01,2024-02-01",
            "STABLE_AREAS": stable,
            "LOD_METHOD": 2,
            "REGISTER": True,
            "MOTION": 1,
            "MAX_DISTANCE": 0.5,
            "OUTPUT_FOLDER": str(output),
            "ZONES": str(tmp_path / "zones.gpkg"),
            "EVOLUTION": str(tmp_path / "evolution.csv"),
            "REPORT": str(tmp_path / "series.html"),
        },
    )
    period = laspy.read(str(output / "distances_A.copc.laz"))
    x, y = period.x - ORIGIN[0], period.y - ORIGIN[1]
    distance = np.asarray(period["avg_distance"])
    stable_ground = (x > 2) & (x < 10) & (y > 2) & (y < 22)
    assert abs(np.nanmean(distance[stable_ground])) < 0.005  # 0.08 m without REGISTER
    scar = (x > 19) & (x < 23) & (y > 19) & (y < 23)
    assert np.nanmedian(distance[scar]) == pytest.approx(-0.5, abs=0.02)
    vlr = next(v for v in period.header.vlrs if v.user_id == "SlopeChange")
    metadata = json.loads(vlr.record_data)
    assert 0 < metadata["registration_error"] < 0.002
    with open(tmp_path / "series.html", encoding="utf-8") as report:
        assert "registration error (m)" in report.read()

"""The workflow's steps composed without QGIS, on synthetic surveys with a known scar."""

import datetime

import numpy as np
import pyproj
import pytest

from slopechange.engine.progress import Progress
from slopechange.errors import InputError, ParameterError
from slopechange.io import PointCloud
from slopechange.workflow import (
    Crs,
    DistanceSettings,
    LodSettings,
    NormalSettings,
    SeriesIO,
    SeriesSettings,
    SilentLog,
    ZoneSettings,
    compute_lod,
    compute_morphometry,
    find_zones,
    level_of_detection,
    make_survey,
    measure_change,
    run_series,
    stable_points,
    survey_dates,
)

DISTANCE = DistanceSettings(
    normal=NormalSettings(cube_half_side=1.5, min_points=10),
    base_half_side=1.0,
    prism_full_length=4.0,
    average_half_side=1.5,
)
ZONES = ZoneSettings(factor=10.0, min_zone_points=20)
DATES = [datetime.date(2024, 1, 1), datetime.date(2024, 2, 1)]


def _survey(cloud, label="input", log=None):
    return make_survey(cloud, None, label, log or SilentLog())


def _crs(text):
    wkt = pyproj.CRS(text).to_wkt()
    return Crs(wkt=wkt, name=text, geographic=pyproj.CRS(text).is_geographic, source_wkt=wkt)


def test_a_survey_converts_its_coordinates_to_metres_once():
    xyz = np.array([[1000.0, 2000.0, 100.0], [1010.0, 2000.0, 110.0]])
    log = SilentLog()
    survey = make_survey(PointCloud(xyz, {}, None, {}, "feet"), _crs("EPSG:32610+6360"), "a", log)
    foot = 1200.0 / 3937.0
    assert survey.factors == (1.0, 1.0, pytest.approx(foot))
    metres = survey.xyz_metres
    assert survey.xyz_metres is metres  # converted once, then kept
    assert metres[:, 2] == pytest.approx(xyz[:, 2] * foot)
    assert survey.to_file_units(metres) == pytest.approx(xyz)
    assert any("converted to metres" in text for text in log.infos)


def test_a_survey_without_crs_is_in_metres_and_a_geographic_one_is_refused():
    cloud = PointCloud(np.zeros((3, 3)), {}, None, {}, "c")
    log = SilentLog()
    survey = make_survey(cloud, None, "reference", log)
    assert survey.is_metric and survey.xyz_metres is cloud.xyz
    assert "no coordinate reference system" in log.warnings[0]
    with pytest.raises(InputError, match="geographic CRS"):
        make_survey(cloud, _crs("EPSG:4326"), "reference", log)


def test_morphometry_then_distance_then_lod_then_zones_find_the_scar(scar_surveys):
    reference, later, areas = scar_surveys
    log = SilentLog()
    planes = compute_morphometry(_survey(reference), DISTANCE.normal, log, Progress())
    assert np.nanmedian(planes["slope"]) == pytest.approx(np.degrees(np.arctan(0.1)), abs=0.3)
    first, second = _survey(reference), _survey(later)
    attributes = measure_change(first, second, DISTANCE, log, Progress())
    distances = PointCloud(reference.xyz, attributes, None, {}, "distances")
    lod_settings = LodSettings(method="user", user_value=0.2, correct_bias=True)
    survey = _survey(distances)
    values, stable, lod = level_of_detection(survey, areas, lod_settings, log, Progress())
    assert lod.names == ["east", "west"] and lod.stable_points > 100
    assert lod.bias == pytest.approx(0.08 * np.cos(np.arctan(0.1)), abs=0.01)
    result = find_zones(
        survey, lod.corrected(values), lod.lod, "avg_distance", ZONES, log, Progress()
    )
    assert [zone.sign for zone in result.zones] == [-1]
    assert result.zones[0].area_m2 == pytest.approx(36.0, rel=0.25)
    assert result.zones[0].min_dist == pytest.approx(-0.5 * np.cos(np.arctan(0.1)), abs=0.05)


def test_a_factor_below_the_whole_zone_threshold_is_warned_by_the_zones_step(scar_surveys):
    reference, later, _ = scar_surveys
    attributes = measure_change(
        _survey(reference), _survey(later), DISTANCE, SilentLog(), Progress()
    )
    survey = _survey(PointCloud(reference.xyz, attributes, None, {}, "d"))
    log = SilentLog()
    find_zones(
        survey,
        attributes["avg_distance"],
        0.2,
        "avg_distance",
        ZoneSettings(factor=2.0),
        log,
        Progress(),
    )
    assert any("F = 2 is below" in text for text in log.warnings)


def _series_io(clouds, areas, log):
    """Callbacks that keep the period clouds in memory."""
    written = {}

    def load(path, label, progress):
        return make_survey(clouds[path], None, label, log)

    def write_period(period, survey, attributes, metadata, progress):
        cloud = survey.cloud
        written[period.label] = PointCloud(cloud.xyz, attributes, None, metadata, period.label)
        return period.label

    def read_period(handle, progress):
        return make_survey(written[handle], None, "period", log)

    return SeriesIO(load, write_period, read_period, lambda survey: areas)


@pytest.mark.parametrize("correct_bias", [False, True])
def test_the_series_is_the_steps_by_hand(scar_surveys, correct_bias):
    reference, later, areas = scar_surveys
    lod_settings = LodSettings(method="p95abs", correct_bias=correct_bias)
    settings = SeriesSettings(distance=DISTANCE, lod=lod_settings, zones=ZONES)
    log = SilentLog()
    clouds = {"a.las": reference, "b.las": later}
    series = run_series(
        ["a.las", "b.las"], DATES, settings, _series_io(clouds, areas, log), log, Progress()
    )

    first, second = _survey(reference), _survey(later)
    attributes = measure_change(first, second, DISTANCE, SilentLog(), Progress())
    values = attributes["avg_distance"].astype(float)
    stable = stable_points(first, areas, lod_settings, None)
    lod = compute_lod(values, stable, lod_settings, SilentLog())
    by_hand = find_zones(
        first, lod.corrected(values), lod.lod, "avg_distance", ZONES, SilentLog(), Progress()
    )

    assert series.lods == [lod.lod]
    assert [(z.sign, z.n_points, z.mean_dist) for z in series.zones[0]] == [
        (z.sign, z.n_points, z.mean_dist) for z in by_hand.zones
    ]
    assert any(z.sign == -1 and z.n_points > 200 for z in by_hand.zones)  # the scar
    assert (lod.bias != 0.0) is correct_bias
    assert len(series.rows) == len(by_hand.zones) and series.rows[0]["days"] == 31


def test_the_series_warns_of_a_small_factor_and_an_offset(scar_surveys):
    reference, later, areas = scar_surveys
    settings = SeriesSettings(
        distance=DISTANCE,
        lod=LodSettings(method="p95abs"),
        zones=ZoneSettings(factor=2.0, min_zone_points=20),
    )
    log = SilentLog()
    clouds = {"a.las": reference, "b.las": later}
    run_series(["a.las", "b.las"], DATES, settings, _series_io(clouds, areas, log), log, Progress())
    assert any("F = 2 is below" in text for text in log.warnings)
    assert any("Consider CORRECT_BIAS" in text for text in log.warnings)


def test_dates_are_read_from_the_text_and_checked():
    assert survey_dates("2021-06-01, 2022-06-01", ["a", "b"]) == [
        datetime.date(2021, 6, 1),
        datetime.date(2022, 6, 1),
    ]
    with pytest.raises(ParameterError, match="DATES has 1 dates"):
        survey_dates("2021-06-01", ["a", "b"])
    with pytest.raises(ParameterError, match="YYYY-MM-DD"):
        survey_dates("2021-06-01,June", ["a", "b"])


def test_settings_refuse_what_the_method_cannot_use():
    with pytest.raises(ParameterError, match="LOD_VALUE"):
        LodSettings(method="user")
    with pytest.raises(ParameterError, match="greater than 0"):
        ZoneSettings(factor=0.0)
    with pytest.raises(ParameterError, match="pre-alarm"):
        SeriesSettings(pre_alarm=1.0, alarm=0.5)
    assert DISTANCE.metadata()["max_length"] == 4.0  # the name stored in outputs


def test_two_surveys_in_different_crss_are_refused(scar_surveys):
    reference, later, _ = scar_surveys
    log = SilentLog()
    first = make_survey(reference, _crs("EPSG:32633"), "reference", log)
    same = make_survey(later, _crs("EPSG:32633"), "compared", log)
    other = make_survey(later, _crs("EPSG:32634"), "compared", log)
    assert measure_change(first, same, DISTANCE, log, Progress())["distance"].size
    with pytest.raises(InputError, match="EPSG:32633 but the compared cloud is in EPSG:32634"):
        measure_change(first, other, DISTANCE, log, Progress())

"""The public API (slopechange/api.py) on the sample data, without QGIS: stable areas given
as shapely-like objects, GeoJSON or a GeoPackage give the same level of detection; results
chain as in QGIS (a Level of Detection's corrected values feed Cluster Zones); bad input is
refused with a sentence. The README example's numbers are checked against the QGIS
algorithms in tests/qgis/test_library.py."""

import json
import os

import numpy as np
import pytest
from locations import SAMPLE

import slopechange as sc
from slopechange.errors import InputError, ParameterError

STABLE = os.path.join(SAMPLE, "stable_areas.geojson")
JOB = {"base_half_side": 2.0, "max_length": 8.0, "average_half_side": 3.0, "cube_half_side": 3.0}


@pytest.fixture(scope="module")
def change():
    first = sc.read_survey(os.path.join(SAMPLE, "mountain_2021.laz"))
    later = sc.read_survey(os.path.join(SAMPLE, "mountain_2022.laz"))
    return sc.normal_distance(first, later, **JOB)


def test_the_survey_gives_its_crs_and_the_crs_argument_replaces_it():
    survey = sc.read_survey(os.path.join(SAMPLE, "mountain_2021.laz"))
    assert survey.cloud.n == 35_318 and survey.crs.name == "WGS 84 / UTM zone 42N"
    assert survey.is_metric and survey.cloud.xyz.shape == (35_318, 3)
    feet = sc.read_survey(os.path.join(SAMPLE, "autzen-bmx-2010.las"))
    assert feet.factors[2] == pytest.approx(1200 / 3937)  # US survey feet up, metres across
    other = (
        'PROJCS["Custom grid",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,'
        '298.257223563]],PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]],'
        'PROJECTION["Transverse_Mercator"],UNIT["metre",1]]'
    )
    assert sc.read_survey(os.path.join(SAMPLE, "mountain_2021.laz"), crs=other).crs.name == (
        "Custom grid"
    )


def test_stable_areas_as_shapes_geojson_or_geopackage_give_one_level_of_detection(change, tmp_path):
    from osgeo import gdal

    gpkg = str(tmp_path / "stable.gpkg")
    gdal.VectorTranslate(gpkg, STABLE, format="GPKG")
    with open(STABLE, encoding="utf-8") as stream:
        features = json.load(stream)["features"]

    class Shape:  # a shapely geometry's protocol
        def __init__(self, geometry):
            self.__geo_interface__ = geometry

    shapes = [Shape(feature["geometry"]) for feature in features]
    results = [sc.level_of_detection(change, areas) for areas in (STABLE, gpkg, shapes)]
    assert len({(r.lod, r.stable_points, r.mean) for r in results}) == 1
    lod = results[0]
    inside = lod.stable
    values = change.avg_distance[inside].astype(np.float64)
    assert lod.stable_points == np.isfinite(values).sum() > 1000
    assert lod.lod == pytest.approx(np.nanstd(values, ddof=1), rel=1e-6)  # method "std": σ
    assert lod.significant.tolist() == (np.abs(np.nan_to_num(lod.values)) > lod.lod).tolist()


def test_a_bias_corrected_level_of_detection_feeds_cluster_zones(change):
    lod = sc.level_of_detection(change, STABLE, method="1.96std", correct_bias=True)
    assert lod.bias == pytest.approx(lod.mean) and lod.bias != 0.0
    np.testing.assert_array_equal(lod.values, change.avg_distance.astype(np.float64) - lod.bias)
    zones = sc.cluster_zones(lod, factor=5.0, min_zone_points=50)
    assert zones.lod == lod.lod and len(zones.zones) > 0
    counted = np.bincount(zones.zone_id, minlength=len(zones.zones) + 1)[1:]
    assert counted.tolist() == [zone.n_points for zone in zones.zones]
    assert [row["zone_id"] for row in zones.table()] == list(range(1, len(zones.zones) + 1))


def test_bad_input_is_refused_with_a_sentence(change):
    with pytest.raises(ParameterError, match="Draw the stable areas as polygons"):
        sc.level_of_detection(change)
    with pytest.raises(ParameterError, match="needs the level of detection"):
        sc.cluster_zones(change)
    with pytest.raises(InputError, match="has no attribute 'nothing'"):
        sc.level_of_detection(change, STABLE, field="nothing")
    with pytest.raises(ParameterError, match="multiplication factor F must be greater than 0"):
        sc.cluster_zones(change, lod=0.3, factor=0.0)
    with pytest.raises(InputError, match="does not exist"):
        sc.read_survey(os.path.join(SAMPLE, "missing.laz"))


def test_a_change_series_of_three_surveys_with_dates_given():
    paths = [os.path.join(SAMPLE, f"mountain_{year}.laz") for year in (2021, 2022, 2023)]
    series = sc.change_series(
        paths,
        dates=["2021-06-01", "2022-06-01", "2023-06-01"],
        stable_areas=STABLE,
        distance=JOB,
        lod={"method": "user", "value": 0.3},
        zones={"factor": 5.0, "min_zone_points": 50},
    )
    assert series.periods == ["A", "B"] and series.lods == [0.3, 0.3]
    assert series.tracks > 0 and all(series.zones)
    assert {row["period"] for row in series.rows} == {"A", "B"}


def test_a_result_written_with_write_survey_reads_back_with_its_attributes(tmp_path):
    survey = sc.read_survey(os.path.join(SAMPLE, "mountain_2021.laz"))
    planes = sc.morphometry(survey, cube_half_side=3.0)
    path = tmp_path / "planes.laz"
    sc.write_survey(path, planes.survey)
    back = sc.read_survey(path)
    assert back.crs.name == survey.crs.name and back.cloud.n == survey.cloud.n
    np.testing.assert_array_equal(back.cloud.attributes["slope"], planes.slope)
    assert back.cloud.metadata["algorithm"] == "morphometry"
    again = sc.normal_distance(back, survey, cube_half_side=3.0, **{"max_length": 8.0})
    assert again.no_data == int(np.isnan(planes.slope).sum())  # only where no plane fits
    assert again.median == 0.0  # a survey against itself

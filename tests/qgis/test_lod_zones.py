"""Level of Detection and Cluster Zones in the real QGIS, on a cloud of known change."""

import math
import os
from pathlib import Path

import numpy as np
import pytest
from clouds import ORIGIN, read_las, write_las
from layer_styles import renderer_3d

NOISE = 0.05  # m, σ of avg_distance on stable ground
SCAR = {"centre": (-25.0, 0.0), "radius": 6.0, "change": -0.6}
BULGE = {"centre": (25.0, 0.0), "radius": 4.0, "change": 0.5}


def _change_field(xy, rng):
    """Noise everywhere plus a flat-bottomed scar and bulge of known radius."""
    values = rng.normal(0.0, NOISE, len(xy))
    for blob in (SCAR, BULGE):
        inside = np.hypot(*(xy - blob["centre"]).T) <= blob["radius"]
        values[inside] += blob["change"]
    return values


@pytest.fixture(scope="module")
def changed_cloud(tmp_path_factory):
    """A horizontal 100 m × 60 m grid (0.5 m spacing) carrying a Normal Distance-like field."""
    folder = tmp_path_factory.mktemp("lod_zones")
    rng = np.random.default_rng(7)
    gx, gy = np.meshgrid(np.arange(-50, 50, 0.5), np.arange(-30, 30, 0.5))
    xy = np.column_stack([gx.ravel(), gy.ravel()]) + rng.uniform(-0.05, 0.05, (gx.size, 2))
    values = _change_field(xy, rng).astype(np.float32)
    xyz = np.column_stack([xy, np.zeros(len(xy))]) + ORIGIN
    extra = {
        "avg_distance": values,
        "distance": values,
        "distance_x": np.zeros_like(values),
        "distance_y": np.zeros_like(values),
        "distance_z": values,
        "flag": np.ones(len(values), dtype=np.uint8),
    }
    return write_las(folder / "nd.las", xyz, epsg=32633, extra=extra)


def _polygon_layer(rings, crs="EPSG:32633"):
    """A memory polygon layer with one feature per ring of map coordinates."""
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer

    layer = QgsVectorLayer(f"Polygon?crs={crs}", "stable", "memory")
    features = []
    for ring in rings:
        feature = QgsFeature()
        feature.setGeometry(QgsGeometry.fromPolygonXY([[QgsPointXY(x, y) for x, y in ring]]))
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    return layer


def _box(x0, y0, x1, y1):
    return [(ORIGIN[0] + x, ORIGIN[1] + y) for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1))]


STABLE = [_box(-10, -25, 10, -10), _box(-10, 10, 10, 25)]
OVER_SCAR = _box(-35, -10, -15, 10)


def _lod(parameters):
    import processing

    return processing.run("slopechange:levelofdetection", parameters)


def test_lod_from_stable_polygons_matches_the_noise(qgis_app, changed_cloud, tmp_path):
    report = str(tmp_path / "lod.html")
    output = str(tmp_path / "flags.las")
    result = _lod(
        {
            "INPUT": changed_cloud,
            "STABLE_AREAS": _polygon_layer(STABLE),
            "REPORT": report,
            "OUTPUT": output,
        }
    )
    assert result["LOD"] == pytest.approx(NOISE, rel=0.1)
    assert result["STD"] == pytest.approx(result["LOD"])
    assert abs(result["MEAN"]) < 0.01
    assert result["STABLE_POINTS"] > 2000
    data = read_las(output)
    assert data["stable"].sum() == result["STABLE_POINTS"]
    in_scar = np.hypot(data.x - ORIGIN[0] + 25, data.y - ORIGIN[1]) < 5
    assert data["significant"][in_scar].all()
    assert "polygon" in Path(report).read_text(encoding="utf-8")


def test_a_polygon_over_the_scar_inflates_the_lod_and_the_report_shows_which(
    qgis_app, changed_cloud, tmp_path
):
    report = str(tmp_path / "lod.html")
    result = _lod(
        {
            "INPUT": changed_cloud,
            "STABLE_AREAS": _polygon_layer(STABLE + [OVER_SCAR]),
            "METHOD": 1,
            "REPORT": report,
        }
    )
    assert result["LOD"] > 2 * 1.96 * NOISE
    from html.parser import HTMLParser

    class Rows(HTMLParser):
        def __init__(self):
            super().__init__()
            self.rows, self.cells, self.inside = [], None, False

        def handle_starttag(self, tag, attrs):
            if tag == "tr":
                self.cells = []
            self.inside = tag in ("td", "th")

        def handle_data(self, data):
            if self.inside and self.cells is not None and data.strip():
                self.cells.append(data.strip())

        def handle_endtag(self, tag):
            if tag == "tr" and self.cells:
                self.rows.append(self.cells)
            self.inside = False

    parser = Rows()
    parser.feed(Path(report).read_text(encoding="utf-8"))
    header = next(row for row in parser.rows if "std" in row)
    std_column = header.index("std")
    per_polygon = [row for row in parser.rows if row[0].startswith("polygon")]
    stds = [float(row[std_column]) for row in per_polygon]
    assert len(stds) == 3
    assert stds[2] > 3 * max(stds[:2])  # the third polygon is the one that moved


def test_polygons_in_another_crs_give_the_same_lod(qgis_app, changed_cloud):
    from qgis.core import (
        QgsCoordinateReferenceSystem,
        QgsCoordinateTransform,
        QgsPointXY,
        QgsProject,
    )

    transform = QgsCoordinateTransform(
        QgsCoordinateReferenceSystem("EPSG:32633"),
        QgsCoordinateReferenceSystem("EPSG:4326"),
        QgsProject.instance(),
    )
    in_degrees = [
        [(p.x(), p.y()) for p in (transform.transform(QgsPointXY(x, y)) for x, y in ring)]
        for ring in STABLE
    ]
    metric = _lod({"INPUT": changed_cloud, "STABLE_AREAS": _polygon_layer(STABLE)})
    degrees = _lod(
        {"INPUT": changed_cloud, "STABLE_AREAS": _polygon_layer(in_degrees, "EPSG:4326")}
    )
    assert degrees["LOD"] == pytest.approx(metric["LOD"], rel=1e-3)
    assert abs(degrees["STABLE_POINTS"] - metric["STABLE_POINTS"]) <= 2


def test_user_value(qgis_app, changed_cloud):
    result = _lod({"INPUT": changed_cloud, "METHOD": 3, "LOD_VALUE": 0.2})
    assert result["LOD"] == pytest.approx(0.2)


@pytest.mark.parametrize(
    "parameters, words",
    [
        ({"STABLE_AREAS": "far"}, "extent"),
        ({"STABLE_AREAS": "lines"}, "must be polygons"),
        ({"STABLE_AREAS": "empty"}, "no feature"),
        ({"FIELD": "nothing_like_this"}, "no attribute"),
        ({"METHOD": 3}, "lod_value"),
    ],
)
def test_lod_bad_input(qgis_app, changed_cloud, parameters, words):
    from qgis.core import (
        QgsFeature,
        QgsGeometry,
        QgsPointXY,
        QgsProcessingException,
        QgsVectorLayer,
    )

    layers = {
        "far": _polygon_layer([_box(1000, 1000, 1010, 1010)]),
        "stable": _polygon_layer(STABLE),
    }
    lines = QgsVectorLayer("LineString?crs=EPSG:32633", "lines", "memory")
    line = QgsFeature()
    line.setGeometry(
        QgsGeometry.fromPolylineXY([QgsPointXY(*ORIGIN[:2]), QgsPointXY(*ORIGIN[:2] + 5)])
    )
    lines.dataProvider().addFeature(line)
    layers["lines"] = lines
    layers["empty"] = QgsVectorLayer("Polygon?crs=EPSG:32633", "empty", "memory")
    given = {"INPUT": changed_cloud, "STABLE_AREAS": layers["stable"]}
    given.update({k: layers.get(v, v) if k == "STABLE_AREAS" else v for k, v in parameters.items()})
    with pytest.raises(QgsProcessingException) as error:
        _lod(given)
    assert words in str(error.value).lower()


def test_lod_in_qgis_process_json(qgis_process, changed_cloud, tmp_path):
    from qgis.core import QgsVectorFileWriter

    layer = _polygon_layer(STABLE)
    path = str(tmp_path / "stable.gpkg")
    options = QgsVectorFileWriter.SaveVectorOptions()
    options.driverName = "GPKG"
    from qgis.core import QgsProject

    QgsVectorFileWriter.writeAsVectorFormatV3(
        layer, path, QgsProject.instance().transformContext(), options
    )
    code, result, stderr = qgis_process(
        "slopechange:levelofdetection", INPUT=changed_cloud, STABLE_AREAS=path
    )
    assert code == 0, stderr
    assert result["results"]["LOD"] == pytest.approx(NOISE, rel=0.1)


def _zones(parameters):
    import processing

    return processing.run("slopechange:clusterzones", parameters)


ZONE_FIELDS = {
    "zone_id",
    "sign",
    "kind",
    "n_points",
    "area_m2",
    "map_area_m2",
    "mean_dist",
    "volume_m3",
    "azimuth",
    "slope",
    "centroid_x",
    "lod",
    "factor",
}


def test_one_scar_one_bulge_become_two_styled_zones(qgis_app, changed_cloud, tmp_path):
    from qgis.core import QgsVectorLayer, QgsWkbTypes

    zones_path = str(tmp_path / "zones.gpkg")
    report = str(tmp_path / "zones.html")
    result = _zones(
        {
            "INPUT": changed_cloud,
            "LOD": 0.25,
            "ZONES": zones_path,
            "REPORT": report,
            "OUTPUT": str(tmp_path / "zone_id.las"),
        }
    )
    assert result["NEGATIVE_ZONES"] == 1 and result["POSITIVE_ZONES"] == 1
    assert result["NEGATIVE_AREA"] == pytest.approx(math.pi * SCAR["radius"] ** 2, rel=0.1)
    assert result["POSITIVE_AREA"] == pytest.approx(math.pi * BULGE["radius"] ** 2, rel=0.1)

    layer = QgsVectorLayer(zones_path, "zones", "ogr")
    assert layer.isValid()
    assert layer.crs().authid() == "EPSG:32633"
    assert QgsWkbTypes.hasZ(layer.wkbType())
    assert ZONE_FIELDS <= set(layer.fields().names())
    features = sorted(layer.getFeatures(), key=lambda f: f["sign"])
    assert [f["sign"] for f in features] == [-1, 1]
    assert features[0]["kind"].startswith("detachment")
    assert features[0]["mean_dist"] == pytest.approx(SCAR["change"], abs=0.05)
    assert features[1]["volume_m3"] == pytest.approx(
        features[1]["area_m2"] * features[1]["mean_dist"]
    )
    for feature in features:
        assert feature.geometry().isGeosValid()
    assert layer.renderer().type() == "RuleRenderer"  # the shipped style, stored as default

    zone_id = read_las(str(tmp_path / "zone_id.las"))["zone_id"]
    assert sorted(set(zone_id)) == [0, 1, 2]
    assert "<table" in Path(report).read_text(encoding="utf-8")


def test_lod_above_every_distance_gives_an_empty_layer(qgis_app, changed_cloud, tmp_path):
    from qgis.core import QgsVectorLayer

    path = str(tmp_path / "none.gpkg")
    result = _zones({"INPUT": changed_cloud, "LOD": 50.0, "ZONES": path})
    assert result["ZONE_COUNT"] == 0
    layer = QgsVectorLayer(path, "zones", "ogr")
    assert layer.isValid() and layer.featureCount() == 0


@pytest.mark.parametrize(
    "parameters, words",
    [
        ({"LOD": 0}, "greater than 0"),
        ({"FACTOR": 0}, "greater than 0"),
        ({"FIELD": "x1"}, "no attribute"),
    ],
)
def test_zones_bad_input(qgis_app, changed_cloud, parameters, words, tmp_path):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException) as error:
        _zones(
            {"INPUT": changed_cloud, "LOD": 0.25, "ZONES": str(tmp_path / "z.gpkg"), **parameters}
        )
    assert words in str(error.value).lower()
    assert not os.path.exists(tmp_path / "z.gpkg")


def test_zones_through_qgis_process_json(qgis_process, changed_cloud, tmp_path):
    path = str(tmp_path / "zones.gpkg")
    code, result, stderr = qgis_process(
        "slopechange:clusterzones", INPUT=changed_cloud, LOD=0.25, ZONES=path, METHOD=1
    )
    assert code == 0, stderr
    assert result["results"]["ZONE_COUNT"] == 2
    assert os.path.exists(path)


def test_a_factor_below_the_whole_zone_threshold_is_warned(qgis_app, tmp_path, feedback_recorder):
    """A scar of radius 10 m (314 m²) on randomly sampled ground (2 points/m²): F = 2 breaks
    it into fragments that lose area, and the log says why; F = 5 finds it whole."""
    import processing
    from qgis.core import QgsVectorLayer

    rng = np.random.default_rng(17)
    xy = rng.uniform(-30, 30, (7200, 2))
    values = np.where(np.hypot(xy[:, 0], xy[:, 1]) < 10.0, -1.0, 0.0).astype(np.float32)
    xyz = np.column_stack([xy, np.zeros(len(xy))]) + ORIGIN
    cloud = write_las(tmp_path / "random.las", xyz, epsg=32633, extra={"avg_distance": values})
    areas = {}
    for factor in (2.0, 5.0):
        feedback = feedback_recorder()
        zones_path = str(tmp_path / f"zones_{factor:g}.gpkg")
        processing.run(
            "slopechange:clusterzones",
            {"INPUT": cloud, "LOD": 0.5, "FACTOR": factor, "ZONES": zones_path},
            feedback=feedback,
        )
        layer = QgsVectorLayer(zones_path, "zones", "ogr")
        areas[factor] = [feature["area_m2"] for feature in layer.getFeatures()]
        warned = any("below 4.3" in text for text in feedback.warnings)
        assert warned == (factor < 4.3), feedback.warnings
    assert len(areas[2.0]) > 1 and sum(areas[2.0]) < 0.9 * np.pi * 100
    assert len(areas[5.0]) == 1 and areas[5.0][0] == pytest.approx(np.pi * 100, rel=0.08)


def _report_tags(path):
    """(tag, attributes) of every element of the HTML report at ``path``, and its text."""
    from html.parser import HTMLParser

    class Tags(HTMLParser):
        def __init__(self):
            super().__init__()
            self.tags, self.text = [], []

        def handle_starttag(self, tag, attrs):
            self.tags.append((tag, dict(attrs)))

        def handle_data(self, data):
            self.text.append(data)

    parser = Tags()
    parser.feed(Path(path).read_text(encoding="utf-8"))
    return parser.tags, " ".join(parser.text)


def test_zones_report_maps_each_zone_and_gives_volume_uncertainty(
    qgis_app, changed_cloud, tmp_path
):
    from qgis.core import QgsVectorLayer

    lod = 0.25
    zones_path, report = str(tmp_path / "zones.gpkg"), str(tmp_path / "zones.html")
    _zones({"INPUT": changed_cloud, "LOD": lod, "ZONES": zones_path, "REPORT": report})
    features = list(QgsVectorLayer(zones_path, "zones", "ogr").getFeatures())
    assert len(features) == 2
    for feature in features:  # GCD's error volume: LoD × area
        assert feature["volume_error_m3"] == pytest.approx(lod * feature["area_m2"])

    tags, text = _report_tags(report)
    polygons = [a for tag, a in tags if tag == "polygon" and a.get("class") == "zone"]
    assert sorted(a["data-zone"] for a in polygons) == sorted(str(f["zone_id"]) for f in features)
    assert "EPSG:32633" in text or "WGS 84 / UTM zone 33N" in text
    assert any(a.get("class") == "scale-bar" for _, a in tags)
    for feature in features:  # the uncertainty column shows LoD × area (4 digits)
        assert report_number(lod * feature["area_m2"]) in text
    total = sum(lod * f["area_m2"] for f in features if f["sign"] < 0)
    assert report_number(total) in text
    assert "Distribution of 'avg_distance' over the points of each zone" in text


def report_number(value):
    """``value`` as the reports write it."""
    from slopechange.report import format_number

    return format_number(value)


def test_styled_zones_carry_a_3d_polygon_symbol_at_their_altitude(
    qgis_app, changed_cloud, tmp_path
):
    from qgis._3d import Qgs3D
    from qgis.core import QgsVectorLayer

    Qgs3D.initialize()  # as the desktop: the 3D renderers' registry, to read 3D styles
    zones_path = str(tmp_path / "zones.gpkg")
    _zones({"INPUT": changed_cloud, "LOD": 0.25, "ZONES": zones_path})
    layer = QgsVectorLayer(zones_path, "zones", "ogr")  # with the style stored in the file
    renderer = renderer_3d(layer)
    assert renderer is not None and renderer.get("type") == "rulebased"
    rules = {rule.get("filter"): rule for rule in renderer.iter("rule")}
    assert set(rules) == {'"sign" = -1', '"sign" = 1'}
    for rule in rules.values():
        symbol = rule.find("symbol")
        assert symbol.get("type") == "polygon"
        assert symbol.find("data").get("alt-clamping") == "absolute"  # PolygonZ on its plane
    blue, red = (rules[f'"sign" = {s}'].find("symbol/material").get("diffuse") for s in (-1, 1))
    assert blue.startswith("33,102,172") and red.startswith("202,0,32")


def test_the_lod_output_is_styled_with_a_grey_lod_band_and_a_3d_ramp(
    qgis_app, changed_cloud, tmp_path
):
    from qgis.core import (
        QgsApplication,
        QgsPointCloudLayer,
        QgsProcessingContext,
        QgsProcessingFeedback,
        QgsProcessingOutputLayerDefinition,
        QgsProject,
    )
    from slope_change.slope_change_provider.styles import NEUTRAL_GREY

    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    output = str(tmp_path / "flags.copc.laz")
    algorithm = QgsApplication.processingRegistry().createAlgorithmById(
        "slopechange:levelofdetection"
    )
    parameters = {
        "INPUT": changed_cloud,
        "STABLE_AREAS": _polygon_layer(STABLE),
        "OUTPUT": QgsProcessingOutputLayerDefinition(output, QgsProject.instance()),
    }
    result, ok = algorithm.run(parameters, context, QgsProcessingFeedback())
    assert ok
    layer = QgsPointCloudLayer(output, "flags", "copc")
    assert layer.isValid()
    details = context.layerToLoadOnCompletionDetails(output)
    details.postProcessor().postProcessLayer(layer, context, QgsProcessingFeedback())
    lod = result["LOD"]
    grey = (NEUTRAL_GREY.red(), NEUTRAL_GREY.green(), NEUTRAL_GREY.blue())
    shader = layer.renderer().colorRampShader()
    assert shader.minimumValue() == pytest.approx(-shader.maximumValue())  # centred on 0
    for value in (-0.99 * lod, 0.0, 0.99 * lod):
        ok, *rgba = shader.shade(value)
        assert ok and tuple(rgba[:3]) == grey, value
    for value in (-3 * lod, 3 * lod):
        ok, *rgba = shader.shade(value)
        assert ok and tuple(rgba[:3]) != grey, value
    renderer = renderer_3d(layer)
    assert renderer is not None and renderer.get("type") == "pointcloud"
    symbol = renderer.find("symbol")
    assert symbol.get("type") == "color-ramp"
    assert symbol.get("rendering-parameter") == layer.renderer().attribute() == "avg_distance"

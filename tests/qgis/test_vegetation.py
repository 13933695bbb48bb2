"""Ground Filter and Classify Vegetation in the real QGIS: processing.run and qgis_process
on a synthetic vegetated slope whose classes are known, a saved classifier reused, bad
input refused with a clear message."""

import json
from pathlib import Path

import numpy as np
import pytest
from clouds import read_las, vegetated_slope, write_las

GROUND = "slopechange:groundfilter"
CLASSIFY = "slopechange:classifyvegetation"


@pytest.fixture(scope="module")
def slope(tmp_path_factory):
    """A 30° slope with trees and bushes (classes known), its west half (the training
    cloud, classified) and the whole cloud with its classes."""
    folder = tmp_path_factory.mktemp("vegetation")
    xyz, classes = vegetated_slope(seed=3)
    whole = write_las(folder / "slope.las", xyz, classes=classes)
    west = xyz[:, 0] < np.median(xyz[:, 0])
    training = write_las(folder / "west.las", xyz[west], classes=classes[west])
    return {"whole": whole, "training": training, "classes": classes, "folder": folder}


def _run(algorithm, parameters):
    import processing

    return processing.run(algorithm, parameters)


def _refusal(algorithm, parameters):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException) as error:
        _run(algorithm, parameters)
    return str(error.value)


def test_ground_filter_finds_the_ground_under_trees_on_a_steep_slope(qgis_app, slope, tmp_path):
    from qgis.core import QgsPointCloudLayer

    output = str(tmp_path / "ground.copc.laz")
    report = str(tmp_path / "ground.html")
    result = _run(GROUND, {"INPUT": slope["whole"], "OUTPUT": output, "REPORT": report})
    layer = QgsPointCloudLayer(output, "ground", "copc")
    assert layer.isValid() and layer.pointCount() == len(slope["classes"])
    data = read_las(output)
    order = np.lexsort((data.z, data.y, data.x))
    source = read_las(slope["whole"])
    source_order = np.lexsort((source.z, source.y, source.x))
    truth = np.asarray(source.classification)[source_order] == 2
    found = np.asarray(data.classification)[order]
    assert set(np.unique(found)) <= {1, 2}
    assert np.mean(found[truth] == 2) > 0.95  # ground recall
    assert np.mean(found[~truth] == 1) > 0.95  # trees and bushes left out
    assert result["GROUND_POINTS"] == int((found == 2).sum())
    assert "Height above the ground surface" in Path(report).read_text(encoding="utf-8")


def test_classifier_trained_on_the_west_half_classifies_the_east_and_is_reused(
    qgis_app, slope, tmp_path
):
    output = str(tmp_path / "classified.las")
    saved = str(tmp_path / "classifier.json")
    report = str(tmp_path / "classified.html")
    result = _run(
        CLASSIFY,
        {
            "INPUT": slope["whole"],
            "TRAINING_CLOUD": slope["training"],
            "OUTPUT": output,
            "CLASSIFIER_OUTPUT": saved,
            "REPORT": report,
        },
    )
    data = read_las(output)
    source = read_las(slope["whole"])
    east = np.asarray(source.x) >= np.median(source.x)
    truth_vegetation = np.asarray(source.classification) != 2
    found = np.asarray(data.classification)
    assert set(np.unique(found)) <= {2, 3, 4, 5}
    assert np.mean((found != 2)[east] == truth_vegetation[east]) > 0.97
    confidence = np.asarray(data["confidence"])
    assert np.all((confidence >= 0.5) & (confidence <= 1.0))
    assert 0.95 < result["ACCURACY"] <= 1.0
    html = Path(report).read_text(encoding="utf-8")
    assert "stroke-dasharray" in html and "cross-validated accuracy" in html  # plane, boundary
    # the saved classifier gives the same classes on the same cloud
    again = str(tmp_path / "again.las")
    _run(CLASSIFY, {"INPUT": slope["whole"], "CLASSIFIER": saved, "OUTPUT": again})
    assert np.array_equal(np.asarray(read_las(again).classification), found)


def _box_layer(name, boxes):
    """A memory polygon layer of squares ((x, y, half side, class) each) with a ``kind``
    field holding their class."""
    from qgis.core import QgsFeature, QgsGeometry, QgsRectangle, QgsVectorLayer

    layer = QgsVectorLayer("Polygon?crs=EPSG:32633&field=kind:integer", name, "memory")
    features = []
    for x, y, half, code in boxes:
        feature = QgsFeature(layer.fields())
        rectangle = QgsRectangle(x - half, y - half, x + half, y + half)
        feature.setGeometry(QgsGeometry.fromRect(rectangle))
        feature["kind"] = code
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    return layer


def test_training_areas_with_a_class_field(qgis_app, slope, tmp_path):
    source = read_las(slope["whole"])
    x, y, classes = np.asarray(source.x), np.asarray(source.y), np.asarray(source.classification)
    vegetation = classes != 2
    boxes = []
    for k in np.flatnonzero(classes == 5)[::3000][:4]:  # around a few trees
        boxes.append((x[k], y[k], 1.0, 5))
    for k in np.flatnonzero(classes == 3)[::700][:3]:  # and bushes
        boxes.append((x[k], y[k], 0.5, 5))
    clear = np.flatnonzero(~vegetation)
    for k in clear[::1500]:  # bare ground: no vegetation within 4 m
        if np.min(np.hypot(x[vegetation] - x[k], y[vegetation] - y[k])) > 4.0:
            boxes.append((x[k], y[k], 1.5, 2))
    layer = _box_layer("areas", boxes)
    output = str(tmp_path / "areas.las")
    result = _run(
        CLASSIFY,
        {"INPUT": slope["whole"], "TRAINING_AREAS": layer, "CLASS_FIELD": "kind", "OUTPUT": output},
    )
    found = np.asarray(read_las(output).classification)
    assert np.mean((found != 2) == vegetation) > 0.9
    assert result["VEGETATION_POINTS"] == int((found != 2).sum())
    missing = _refusal(
        CLASSIFY,
        {"INPUT": slope["whole"], "TRAINING_AREAS": layer, "CLASS_FIELD": "nope", "OUTPUT": output},
    )
    assert "no class field 'nope'" in missing
    far = _box_layer("far", [(0.0, 0.0, 5.0, 2)])
    outside = _refusal(
        CLASSIFY,
        {"INPUT": slope["whole"], "TRAINING_AREAS": far, "CLASS_FIELD": "kind", "OUTPUT": output},
    )
    assert "No point of the cloud lies in the training areas" in outside


def test_bad_examples_classifier_files_and_scales_are_refused(qgis_app, slope, tmp_path):
    output = str(tmp_path / "out.las")
    xyz, classes = vegetated_slope(size=20.0, seed=5)
    one_class = write_las(tmp_path / "ground_only.las", xyz, classes=np.full(len(xyz), 2, np.uint8))
    text = _refusal(
        CLASSIFY, {"INPUT": slope["whole"], "TRAINING_CLOUD": one_class, "OUTPUT": output}
    )
    assert "each class needs at least 50 examples" in text
    damaged = tmp_path / "damaged.json"
    damaged.write_text("{not json", encoding="utf-8")
    text = _refusal(
        CLASSIFY, {"INPUT": slope["whole"], "CLASSIFIER": str(damaged), "OUTPUT": output}
    )
    assert "damaged" in text
    saved = str(tmp_path / "classifier.json")
    _run(
        CLASSIFY,
        {
            "INPUT": slope["training"],
            "TRAINING_CLOUD": slope["training"],
            "OUTPUT": output,
            "CLASSIFIER_OUTPUT": saved,
        },
    )
    content = json.loads(Path(saved).read_text(encoding="utf-8"))
    content["version"] = 99
    other = tmp_path / "other_version.json"
    other.write_text(json.dumps(content), encoding="utf-8")
    text = _refusal(CLASSIFY, {"INPUT": slope["whole"], "CLASSIFIER": str(other), "OUTPUT": output})
    assert "another version" in text
    for scales in ("0.5, -1", "0", "a, b"):
        text = _refusal(
            CLASSIFY,
            {
                "INPUT": slope["whole"],
                "TRAINING_CLOUD": slope["training"],
                "SCALES": scales,
                "OUTPUT": output,
            },
        )
        assert "scales" in text.lower()
    assert not Path(output).exists() or Path(output).stat().st_size > 0
    text = _refusal(CLASSIFY, {"INPUT": slope["whole"], "OUTPUT": output})
    assert "exactly one source" in text


def test_qgis_process_ground_filter_tiled(qgis_process, slope, tmp_path):
    whole = str(tmp_path / "whole.copc.laz")
    tiled = str(tmp_path / "tiled.vpc")  # a virtual point cloud: always tile by tile
    small = {"CELL_SIZE": 1.0, "MAX_WINDOW": 4.0}  # a halo of 8 m: tiles of the 40 m slope
    code, result, stderr = qgis_process(GROUND, INPUT=slope["whole"], OUTPUT=whole, **small)
    assert code == 0, stderr
    code, result, stderr = qgis_process(
        GROUND, INPUT=slope["whole"], OUTPUT=tiled, MEMORY_LIMIT=0.03, **small
    )
    assert code == 0, stderr
    assert "processed tile by tile" in json.dumps(result)
    from slopechange.io import read_point_cloud

    a, b = read_point_cloud(whole), read_point_cloud(tiled)
    assert a.n == b.n
    key_a = np.lexsort(a.xyz.T[::-1])
    key_b = np.lexsort(b.xyz.T[::-1])
    same = a.attributes["classification"][key_a] == b.attributes["classification"][key_b]
    assert same.mean() > 0.99
    assert result["results"]["GROUND_POINTS"] > 0

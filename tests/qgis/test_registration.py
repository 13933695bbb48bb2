"""Co-registration on stable areas in the real QGIS (issue 11): a known motion recovered with
a scar and a bulge left outside the stable polygons, translation only, the TRANSFORM file as
CloudCompare reads it, and the refusals."""

import os
import sys

import numpy as np
import pytest
from clouds import read_las, write_las
from locations import REPO

sys.path.insert(0, os.path.join(REPO, "bench"))
from synthetic import DENSITY, rough_slope  # noqa: E402

COUNT = 60_000
SIDE = np.sqrt(COUNT / DENSITY)  # m
CORNER = np.array([500000.0, 5000000.0, 300.0])
SHIFT = np.array([0.03, -0.02, 0.04])  # m
ANGLE_Z = np.radians(0.05)
# the scar and the bulge (bench/synthetic.py) lie at 0.3 and 0.7 side along x, mid-height:
# the stable polygons are the bottom and top strips, clear of both
STRIPS = [(0.0, 0.0, SIDE, 0.3 * SIDE), (0.0, 0.7 * SIDE, SIDE, SIDE)]


def known_motion(centre, angle=ANGLE_Z, shift=SHIFT):
    """4×4: rotation of ``angle`` (rad) about the vertical through ``centre``, then ``shift``."""
    c, s = np.cos(angle), np.sin(angle)
    matrix = np.eye(4)
    matrix[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    matrix[:3, 3] = centre + shift - matrix[:3, :3] @ centre
    return matrix


def moved_by(matrix, xyz):
    return xyz @ matrix[:3, :3].T + matrix[:3, 3]


@pytest.fixture(scope="module")
def slope(tmp_path_factory):
    """Reference, the compared survey as surveyed (with change) and two moved copies of it
    (the rigid known motion; a translation only), with an extra dimension to keep."""
    folder = tmp_path_factory.mktemp("registration")
    reference = rough_slope(COUNT, seed=0)
    truth = rough_slope(COUNT, seed=1, changed=True)
    tag = np.arange(COUNT, dtype=np.int32)
    rigid = moved_by(known_motion(reference.mean(axis=0)), truth)
    translated = truth + SHIFT
    return {
        "truth": truth,
        "tag": tag,
        "reference": write_las(folder / "reference.las", reference),
        "rigid": write_las(folder / "rigid.las", rigid, extra={"tag": tag}),
        "translated": write_las(folder / "translated.las", translated, extra={"tag": tag}),
        "far": write_las(folder / "far.las", truth + (1000.0, 0.0, 0.0)),
        "folder": folder,
    }


def polygon_layer(boxes, crs="EPSG:32633"):
    """A memory polygon layer of (x0, y0, x1, y1) boxes in metres from CORNER, named."""
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer

    layer = QgsVectorLayer(f"Polygon?crs={crs}&field=name:string", "stable", "memory")
    features = []
    for number, (x0, y0, x1, y1) in enumerate(boxes):
        ring = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        feature = QgsFeature(layer.fields())
        feature.setGeometry(
            QgsGeometry.fromPolygonXY([[QgsPointXY(CORNER[0] + x, CORNER[1] + y) for x, y in ring]])
        )
        feature.setAttributes([f"strip {number + 1}"])
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    return layer


def register(parameters):
    import processing

    base = {"CUBE_HALF_SIDE": 1.0, "MAX_DISTANCE": 0.5, "CONVERGENCE": 1e-5}
    return processing.run("slopechange:registration", {**base, **parameters})


def test_known_motion_recovered_with_the_change_outside_the_stable_areas(qgis_app, slope, tmp_path):
    from qgis.core import QgsPointCloudLayer

    output = str(tmp_path / "registered.copc.laz")
    transform = str(tmp_path / "transform.txt")
    report = str(tmp_path / "registration.html")
    result = register(
        {
            "REFERENCE": slope["reference"],
            "COMPARED": slope["rigid"],
            "STABLE_AREAS": polygon_layer(STRIPS),
            "OUTPUT": output,
            "TRANSFORM": transform,
            "REPORT": report,
        }
    )
    data = read_las(output)
    xyz = np.column_stack([data.x, data.y, data.z])
    order = np.argsort(np.asarray(data["tag"]))
    # Every point of the slope, scar and bulge included, within 5 mm of where it should be
    # (the LAS scale is 0.1 mm; 60,000 points with 1 cm of noise: 3.7 mm, 0.9 mm on 1 M,
    # bench/bench_registration.py), and within the 95 % REGISTRATION_ERROR.
    worst = np.max(np.linalg.norm(xyz[order] - slope["truth"], axis=1))
    assert worst < 0.005
    assert worst < result["REGISTRATION_ERROR"] < 0.015
    assert np.array_equal(np.asarray(data["tag"])[order], slope["tag"])
    assert data.header.point_count == COUNT
    assert result["RMS_BEFORE"] > 2 * result["RMS_AFTER"]
    assert result["RMS_AFTER"] < 0.02  # 1 cm of noise per survey
    layer = QgsPointCloudLayer(output, "registered", "copc")
    assert layer.isValid() and layer.crs().authid() == "EPSG:32633"
    assert layer.pointCount() == COUNT
    # TRANSFORM: 4 lines of 4 numbers separated by spaces, as CloudCompare's -APPLY_TRANS
    # reads it; applied to the compared file's coordinates it gives the output.
    with open(transform, encoding="utf-8") as handle:
        lines = handle.read().splitlines()
    assert len(lines) == 4 and all(len(line.split(" ")) == 4 for line in lines)
    matrix = np.array([[float(v) for v in line.split(" ")] for line in lines])
    assert np.array_equal(matrix[3], [0.0, 0.0, 0.0, 1.0])
    compared = read_las(slope["rigid"])
    compared_xyz = np.column_stack([compared.x, compared.y, compared.z])
    by_tag = np.empty_like(xyz)
    by_tag[np.asarray(data["tag"])] = xyz
    assert np.abs(moved_by(matrix, compared_xyz) - by_tag).max() < 2e-4
    truth = known_motion(rough_slope(COUNT, seed=0).mean(axis=0))
    # the rotation undoes the known one (its translation column is the lever arm of the
    # angle about the CRS origin: the 2 mm bound above checks it on the slope)
    assert np.allclose(matrix[:3, :3], np.linalg.inv(truth)[:3, :3], atol=1e-4)
    with open(report, encoding="utf-8") as handle:
        html = handle.read()
    assert "strip 1" in html and "strip 2" in html and "Convergence" in html


def test_translation_only_through_qgis_process(qgis_process, slope, tmp_path):
    output = str(tmp_path / "translated.las")
    transform = str(tmp_path / "shift.txt")
    geojson = tmp_path / "strips.geojson"
    polygon_file(geojson, STRIPS)
    code, result, stderr = qgis_process(
        "slopechange:registration",
        REFERENCE=slope["reference"],
        COMPARED=slope["translated"],
        STABLE_AREAS=str(geojson),
        MOTION=1,
        MAX_DISTANCE=0.5,
        CONVERGENCE=1e-5,
        OUTPUT=output,
        TRANSFORM=transform,
    )
    assert code == 0, stderr
    assert result["results"]["RMS_AFTER"] < result["results"]["RMS_BEFORE"]
    matrix = np.loadtxt(transform)
    assert matrix.shape == (4, 4)
    assert np.array_equal(matrix[:3, :3], np.eye(3))
    assert np.allclose(matrix[:3, 3], -SHIFT, atol=2e-3)  # the 2 mm
    data = read_las(output)
    assert "tag" in data.point_format.extra_dimension_names
    assert data.header.parse_crs().to_epsg() == 32633


def polygon_file(path, boxes):
    """The boxes as a GeoJSON file in EPSG:32633 (for qgis_process)."""
    import json

    features = [
        {
            "type": "Feature",
            "properties": {"name": f"strip {number + 1}"},
            "geometry": {
                "type": "Polygon",
                "coordinates": [
                    [
                        [CORNER[0] + x, CORNER[1] + y]
                        for x, y in ((x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0))
                    ]
                ],
            },
        }
        for number, (x0, y0, x1, y1) in enumerate(boxes)
    ]
    path.write_text(
        json.dumps(
            {
                "type": "FeatureCollection",
                "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32633"}},
                "features": features,
            }
        )
    )


def refused(parameters, tmp_path):
    """The message of a refused run, after checking that it wrote no file."""
    from qgis.core import QgsProcessingException

    output = str(tmp_path / "out.las")
    with pytest.raises(QgsProcessingException) as error:
        register(
            {
                "OUTPUT": output,
                "TRANSFORM": str(tmp_path / "t.txt"),
                "REPORT": str(tmp_path / "r.html"),
                **parameters,
            }
        )
    written = (".sc", "out", "t.", "r.")  # the outputs and their temporary files
    assert not [name for name in os.listdir(tmp_path) if name.startswith(written)]
    return str(error.value)


def test_surveys_that_do_not_overlap_are_refused(qgis_app, slope, tmp_path):
    message = refused({"REFERENCE": slope["reference"], "COMPARED": slope["far"]}, tmp_path)
    assert "do not overlap" in message


def test_stable_polygons_with_too_few_points_say_how_many(qgis_app, slope, tmp_path):
    tiny = polygon_layer([(1.0, 1.0, 1.5, 1.5)])  # 0.25 m² ≈ 16 points, 60 needed
    message = refused(
        {"REFERENCE": slope["reference"], "COMPARED": slope["rigid"], "STABLE_AREAS": tiny},
        tmp_path,
    )
    found = int(message.split("Only ")[1].split(" ")[0])
    assert 0 < found < 60 and "at least 60" in message
    assert f"strip 1 (1) {found}" in message


def test_a_fit_that_does_not_converge_gives_its_last_rms_and_writes_nothing(
    qgis_app, slope, tmp_path
):
    message = refused(
        {
            "REFERENCE": slope["reference"],
            "COMPARED": slope["rigid"],
            "STABLE_AREAS": polygon_layer(STRIPS),
            "MAX_ITERATIONS": 1,
        },
        tmp_path,
    )
    assert "did not converge in 1 iterations" in message and "RMS of" in message


@pytest.mark.parametrize(
    "text", ["1 0 0 0\n0 1 0 0\n0 0 1 0\n", "1 0 0\n0 1 0\n0 0 1\n0 0 0\n", "a b c d\n" * 4]
)
def test_a_matrix_file_that_is_not_4_by_4_numbers_is_refused(qgis_app, slope, tmp_path, text):
    folder = tmp_path / "matrix"
    folder.mkdir()
    path = folder / "initial.txt"
    path.write_text(text)
    message = refused(
        {
            "REFERENCE": slope["reference"],
            "COMPARED": slope["rigid"],
            "INITIAL_TRANSFORM": str(path),
        },
        tmp_path,
    )
    assert "is not a 4×4 matrix of numbers" in message


def test_an_initial_transform_from_a_coarse_alignment_is_part_of_the_result(
    qgis_app, slope, tmp_path
):
    """The translated survey shifted a further 0.3 m east (beyond the 0.5 m search at the
    far edge once combined) and an initial matrix undoing that shift: the result holds both."""
    initial = np.eye(4)
    initial[0, 3] = -0.3
    path = tmp_path / "coarse.txt"
    path.write_text("".join(" ".join(f"{v:.6f}" for v in row) + "\n" for row in initial))
    data = read_las(slope["translated"])
    shifted = write_las(
        tmp_path / "shifted.las",
        np.column_stack([data.x + 0.3, data.y, data.z]),
    )
    transform = str(tmp_path / "result.txt")
    register(
        {
            "REFERENCE": slope["reference"],
            "COMPARED": shifted,
            "STABLE_AREAS": polygon_layer(STRIPS),
            "INITIAL_TRANSFORM": str(path),
            "MOTION": 1,
            "OUTPUT": str(tmp_path / "out.las"),
            "TRANSFORM": transform,
        }
    )
    matrix = np.loadtxt(transform)
    assert np.allclose(matrix[:3, 3], -SHIFT - (0.3, 0.0, 0.0), atol=2e-3)

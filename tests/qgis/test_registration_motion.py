"""Co-registration that never invents motion (issue 22) and INITIAL_TRANSFORM's checks (issue
24 items 6, 10, 14), through processing.run: a survey registered onto itself keeps its
place, aligned surveys stay within their noise, one stable plane leaves its in-plane motion
unmoved (or is refused on request), a sparse cloud's missing normals name the cube."""

import os
import sys

import numpy as np
import pytest
from clouds import plane_normal, plane_points, read_las, write_las
from locations import REPO, SAMPLE

sys.path.insert(0, os.path.join(REPO, "bench"))
from synthetic import DENSITY, rough_slope  # noqa: E402

MOUNTAIN_2021 = os.path.join(SAMPLE, "mountain_2021.laz")
MOUNTAIN_2022 = os.path.join(SAMPLE, "mountain_2022.laz")
STABLE = os.path.join(SAMPLE, "stable_areas.geojson")
ALIGNED_COUNT = 200_000
CORNER = np.array([500000.0, 5000000.0, 300.0])


def xyz_of(path):
    data = read_las(path)
    return np.column_stack([data.x, data.y, data.z])


def register(parameters, tmp_path, feedback=None):
    """processing.run of the registration; its results and the largest motion (m) of a
    survey point (the output against COMPARED, in the same order)."""
    import processing

    output = str(tmp_path / "registered.las")
    report = str(tmp_path / "registration.html")
    result = processing.run(
        "slopechange:registration",
        {"OUTPUT": output, "REPORT": report, **parameters},
        feedback=feedback,
    )
    motion = np.linalg.norm(xyz_of(output) - xyz_of(parameters["COMPARED"]), axis=1).max()
    return result, motion


def box_polygon(x0, y0, x1, y1):
    """A memory layer of one stable polygon (m from CORNER, EPSG:32633)."""
    from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsVectorLayer

    layer = QgsVectorLayer("Polygon?crs=EPSG:32633&field=name:string", "stable", "memory")
    feature = QgsFeature(layer.fields())
    ring = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    feature.setGeometry(
        QgsGeometry.fromPolygonXY([[QgsPointXY(CORNER[0] + x, CORNER[1] + y) for x, y in ring]])
    )
    feature.setAttributes(["stable"])
    layer.dataProvider().addFeatures([feature])
    return layer


@pytest.mark.parametrize("stable_areas", [STABLE, None], ids=["3 polygons", "whole overlap"])
def test_the_mountain_sample_registered_onto_itself_is_not_moved(qgis_app, tmp_path, stable_areas):
    result, motion = register(
        {
            "REFERENCE": MOUNTAIN_2021,
            "COMPARED": MOUNTAIN_2021,
            "STABLE_AREAS": stable_areas,
            "CUBE_HALF_SIDE": 3.0,
        },
        tmp_path,
    )
    assert motion <= 0.0005  # was 29.9 mm with the 3 polygons
    assert result["RMS_BEFORE"] == result["RMS_AFTER"] == 0.0
    with open(tmp_path / "registration.html", encoding="utf-8") as handle:
        assert "does not improve the fit significantly" in handle.read()


def test_the_mountain_sample_2021_to_2022_never_misaligned_stays_within_its_noise(
    qgis_app, tmp_path, feedback_recorder
):
    feedback = feedback_recorder()
    result, motion = register(
        {
            "REFERENCE": MOUNTAIN_2021,
            "COMPARED": MOUNTAIN_2022,
            "STABLE_AREAS": STABLE,
            "CUBE_HALF_SIDE": 3.0,
        },
        tmp_path,
        feedback,
    )
    assert motion <= 0.005  # was 63.0 mm
    # the uncertainty of a motion fitted on 2,200 stable points with 6 cm residuals, at the
    # survey's far corners (290 m × 200 m): several centimetres, above the motion it allows
    assert 0.02 < result["REGISTRATION_ERROR"] < 0.3
    assert any("does not improve the fit significantly" in text for text in feedback.warnings)


def test_the_default_cube_on_sparse_airborne_lidar_names_the_cube(qgis_app, tmp_path):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException) as error:
        register(
            {"REFERENCE": MOUNTAIN_2021, "COMPARED": MOUNTAIN_2022, "STABLE_AREAS": STABLE},
            tmp_path,
        )
    message = str(error.value)
    assert "Give a larger cube half-side R (about 3 m here)" in message
    assert "paired with reference points that have no normal" in message


@pytest.fixture(scope="module")
def aligned(tmp_path_factory):
    """The synthetic slope sampled twice (never misaligned) and one stable square of 12 m
    that is nearly one plane."""
    folder = tmp_path_factory.mktemp("aligned")
    return {
        "reference": write_las(folder / "reference.las", rough_slope(ALIGNED_COUNT, seed=0)),
        "compared": write_las(folder / "compared.las", rough_slope(ALIGNED_COUNT, seed=1)),
    }


@pytest.mark.parametrize("compared", ["reference", "compared"], ids=["itself", "aligned pair"])
def test_the_synthetic_surveys_onto_themselves_or_aligned_are_not_moved(
    qgis_app, tmp_path, aligned, compared
):
    side = np.sqrt(ALIGNED_COUNT / DENSITY)
    result, motion = register(
        {
            "REFERENCE": aligned["reference"],
            "COMPARED": aligned[compared],
            "STABLE_AREAS": box_polygon(0.4 * side, 0.4 * side, 0.4 * side + 12, 0.4 * side + 12),
            "CUBE_HALF_SIDE": 1.0,
            "MAX_DISTANCE": 0.5,
        },
        tmp_path,
    )
    # onto itself: 0.56 mm before; aligned: 17 mm before (on 1 M + 1 M points)
    assert motion <= (0.0005 if compared == "reference" else 0.002)


def planes(count, planes_dips, seed):
    """``count`` points (5 mm of noise) on each 20 m square plane (dip, dip direction in
    degrees) through tests/clouds.py's ORIGIN."""
    return np.vstack(
        [
            plane_points(dip, direction, count, noise=0.005, seed=seed + number)
            for number, (dip, direction) in enumerate(planes_dips)
        ]
    )


ROAD = [(17.0, 0.0)]  # one stable plane (a road, a quarry floor) dipping 17° north
CORNER_PLANES = [(0.0, 0.0), (90.0, 90.0), (90.0, 0.0)]  # three orthogonal planes
SHIFT = np.array([0.03, -0.02, 0.01])


@pytest.mark.parametrize("normals_of_planes", [ROAD, CORNER_PLANES], ids=["one", "three"])
def test_one_stable_plane_leaves_its_in_plane_motion_unmoved_three_fix_it(
    qgis_app, tmp_path, feedback_recorder, normals_of_planes
):
    from qgis.core import QgsProcessingException

    reference = write_las(tmp_path / "reference.las", planes(15_000, normals_of_planes, 0))
    surveyed = planes(15_000, normals_of_planes, 10)
    compared = write_las(tmp_path / "compared.las", surveyed + SHIFT)
    feedback = feedback_recorder()
    parameters = {"REFERENCE": reference, "COMPARED": compared, "MAX_DISTANCE": 0.5}
    result, _ = register(parameters, tmp_path, feedback)
    moved = xyz_of(str(tmp_path / "registered.las"))
    undetermined = [text for text in feedback.warnings if "do not determine" in text]
    if normals_of_planes is ROAD:
        normal = plane_normal(*ROAD[0])
        displacement = moved - (surveyed + SHIFT)
        # moved along the plane's normal only, by the shift's part along it
        assert np.abs(displacement - np.outer(displacement @ normal, normal)).max() < 5e-4
        assert np.abs(displacement @ normal + SHIFT @ normal).max() < 1e-3
        assert len(undetermined) == 1
        assert "shift within a plane dipping 17° towards azimuth 0°" in undetermined[0]
        assert "rotation about an axis plunging 73° towards azimuth 180°" in undetermined[0]
        with open(tmp_path / "registration.html", encoding="utf-8") as handle:
            assert "shift within a plane dipping 17°" in handle.read()
        (tmp_path / "refused").mkdir()
        with pytest.raises(QgsProcessingException, match="Add stable areas that face other"):
            register({**parameters, "UNDETERMINED": 1}, tmp_path / "refused")
        assert not os.listdir(tmp_path / "refused")
    else:
        assert np.abs(moved - surveyed).max() < 1e-3
        assert not undetermined
        register({**parameters, "UNDETERMINED": 1}, tmp_path)  # nothing to refuse


IDENTITY_TEXT = "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"


def test_sixteen_numbers_typed_in_initial_transform_are_the_matrix(qgis_app, tmp_path):
    """CloudCompare users paste the 16 numbers: the same result as the file of them."""
    shift = "1 0 0 -0.3  0 1 0 0  0 0 1 0  0 0 0 1"
    path = tmp_path / "shift.txt"
    path.write_text(shift.replace("  ", "\n") + "\n")
    shifted = write_las(tmp_path / "shifted.las", planes(5_000, CORNER_PLANES, 10) + (0.3, 0, 0))
    reference = write_las(tmp_path / "reference.las", planes(5_000, CORNER_PLANES, 0))
    results = []
    for value in (shift, str(path)):
        folder = tmp_path / str(len(results))
        folder.mkdir()
        parameters = {"REFERENCE": reference, "COMPARED": shifted, "INITIAL_TRANSFORM": value}
        register({**parameters, "TRANSFORM": str(folder / "t.txt")}, folder)
        results.append(np.loadtxt(folder / "t.txt"))
    assert np.array_equal(results[0], results[1])
    assert abs(results[0][0, 3] + 0.3) < 2e-3


@pytest.mark.parametrize(
    "value, message",
    [
        ("1 0 0 0 0 1 0 0", "is neither a file nor 16 numbers"),
        # 1 % scale: a similarity, not a rigid motion
        ("1.01 0 0 0 0 1.01 0 0 0 0 1.01 0 0 0 0 1", "are not a rotation"),
        # a shear of 0.01
        ("1 0.01 0 0 0 1 0 0 0 0 1 0 0 0 0 1", "tolerance 0.0001"),
        # a mirror
        ("-1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1", "or it mirrors"),
        ("/dev/zero", "holds more than 4,096 bytes"),
    ],
)
def test_an_initial_transform_that_is_not_a_rigid_4_by_4_matrix_is_refused(
    qgis_app, tmp_path, value, message
):
    from qgis.core import QgsProcessingException

    reference = write_las(tmp_path / "reference.las", planes(2_000, CORNER_PLANES, 0))
    with pytest.raises(QgsProcessingException, match=message):
        register(
            {"REFERENCE": reference, "COMPARED": reference, "INITIAL_TRANSFORM": value},
            tmp_path,
        )
    assert not os.path.exists(tmp_path / "registered.las")


def test_a_large_initial_transform_file_is_refused_without_reading_it(qgis_app, tmp_path):
    path = tmp_path / "big.txt"
    path.write_text((IDENTITY_TEXT + "\n") * 1000)  # 32 KB of numbers
    test_an_initial_transform_that_is_not_a_rigid_4_by_4_matrix_is_refused(
        qgis_app, tmp_path, str(path), "holds more than 4,096 bytes"
    )

"""The workflow model's optional co-registration (issue 11), in the real QGIS: on a slope whose
compared survey was moved by a known rigid motion (and has a scar and a bulge outside the
stable strips), the model with registration measures the registered survey and passes its
REGISTRATION_ERROR on to Normal Distance; without it, the model gives what its steps run by
hand give (the model before the option)."""

import numpy as np
import pytest
from clouds import read_las
from test_registration import (
    CORNER,
    COUNT,
    STRIPS,
    known_motion,
    moved_by,
    polygon_file,
    rough_slope,
)

#: the model's lengths for the synthetic slope (1 cm noise, 62.5 points/m²)
LENGTHS = {"cube_half_side": 1.0, "base_half_side": 0.5, "max_length": 2.0}
AVERAGE = {"average_half_side": 1.0}


@pytest.fixture(scope="module")
def moved_pair(tmp_path_factory):
    """Reference, the compared survey (with change) moved by the known rigid motion, and the
    stable strips as a GeoJSON file."""
    from clouds import write_las

    folder = tmp_path_factory.mktemp("model_registration")
    reference = rough_slope(COUNT, seed=0)
    truth = rough_slope(COUNT, seed=1, changed=True)
    motion = known_motion(reference.mean(axis=0))
    polygon_file(folder / "strips.geojson", STRIPS)
    return {
        "reference": write_las(folder / "reference.las", reference),
        "compared": write_las(folder / "moved.las", moved_by(motion, truth)),
        "stable_areas": str(folder / "strips.geojson"),
        "motion": motion,
    }


def model_parameters(pair, folder, register):
    return {
        "reference": pair["reference"],
        "compared": pair["compared"],
        "stable_areas": pair["stable_areas"],
        **LENGTHS,
        **AVERAGE,
        "factor": 5.0,
        "lod_method": 0,
        "min_zone_points": 20,
        "register": register,
        "registration_max_distance": 0.5,
        "normal_distances_cloud": str(folder / "distances.copc.laz"),
        "zones": str(folder / "zones.gpkg"),
        "coregistration_report": str(folder / "registration.html"),
        "coregistration_transformation": str(folder / "transform.txt"),
    }


@pytest.fixture(scope="module")
def model_runs(qgis_app, moved_pair, tmp_path_factory):
    """The model run through Processing with the registration off and on: {register: (folder,
    results)}."""
    import processing

    runs = {}
    for register in (False, True):
        folder = tmp_path_factory.mktemp(f"model_register_{register}")
        results = processing.run(
            "slopechange:workflow", model_parameters(moved_pair, folder, register)
        )
        runs[register] = folder, results
    return runs


def stable(data):
    """Mask of the points of ``data`` inside the stable strips."""
    x, y = np.asarray(data.x) - CORNER[0], np.asarray(data.y) - CORNER[1]
    inside = np.zeros(len(x), dtype=bool)
    for x0, y0, x1, y1 in STRIPS:
        inside |= (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
    return inside


def metadata(path):
    from slopechange.io import read_point_cloud

    return read_point_cloud(path).metadata


def test_with_registration_the_stable_areas_do_not_move_and_the_error_is_used(model_runs):
    folder, results = model_runs[True]
    _, unregistered = model_runs[False]
    error = results["REGISTRATION_ERROR"]
    assert 0 < error < 0.015  # m: the 95 % bound over the survey (60,000 points)
    assert results["CHILD_INPUTS"]["normal_distance"]["REGISTRATION_ERROR"] == error
    data = read_las(folder / "distances.copc.laz")
    on_stable = stable(data)
    assert on_stable.sum() > 0.5 * COUNT
    averaged = np.asarray(data["avg_distance"])[on_stable]
    # the misalignment (about 2.4 cm on the stable strips before) is gone
    assert abs(np.nanmean(averaged)) < 0.0005
    assert np.nanstd(averaged) < 0.003
    assert results["LOD"] == pytest.approx(np.nanstd(averaged), rel=0.01)
    assert results["LOD"] < 0.5 * unregistered["LOD"]
    # Normal Distance used the registration error (a 95 % bound): lod95 = 1.96 √(σ₁² + σ₂²/n₂)
    # + error
    assert metadata(folder / "distances.copc.laz")["registration_error"] == pytest.approx(error)
    spread = np.hypot(
        np.asarray(data["spread_reference"], dtype=float),
        np.asarray(data["spread_compared"], dtype=float)
        / np.sqrt(np.asarray(data["compared_points"], dtype=float)),
    )
    lod95 = np.asarray(data["lod95"], dtype=float)
    valid = np.isfinite(lod95)
    assert valid.sum() > 0.9 * COUNT
    assert np.allclose(lod95[valid], 1.96 * spread[valid] + error, rtol=1e-5, atol=1e-7)
    assert not np.allclose(lod95[valid], 1.96 * spread[valid], rtol=1e-5, atol=1e-7)


def test_with_registration_the_transformation_undoes_the_known_motion(model_runs, moved_pair):
    folder, _ = model_runs[True]
    matrix = np.loadtxt(folder / "transform.txt")
    assert matrix.shape == (4, 4)
    assert np.allclose(matrix[:3, :3], np.linalg.inv(moved_pair["motion"])[:3, :3], atol=1e-4)
    report = (folder / "registration.html").read_text(encoding="utf-8")
    assert "strip 1" in report and "strip 2" in report


def test_without_registration_the_model_gives_its_steps_by_hand(model_runs, moved_pair, tmp_path):
    """Off, the model is Morphometry → Normal Distance (of the compared survey as it is, no
    registration error) → Level of Detection → Cluster Zones, run here step by step."""
    import processing

    folder, results = model_runs[False]
    assert "registration" not in results["CHILD_RESULTS"]
    assert results["REGISTRATION_ERROR"] == 0.0
    assert not (folder / "registration.html").exists()
    assert not (folder / "transform.txt").exists()
    lengths = {name.upper(): value for name, value in {**LENGTHS, **AVERAGE}.items()}
    planes = processing.run(
        "slopechange:morphometry",
        {
            "INPUT": moved_pair["reference"],
            "CUBE_HALF_SIDE": LENGTHS["cube_half_side"],
            "OUTPUT": str(tmp_path / "planes.copc.laz"),
        },
    )
    distances = str(tmp_path / "distances.copc.laz")
    processing.run(
        "slopechange:normaldistance",
        {
            "REFERENCE": planes["OUTPUT"],
            "COMPARED": moved_pair["compared"],
            **lengths,
            "OUTPUT": distances,
        },
    )
    lod = processing.run(
        "slopechange:levelofdetection",
        {"INPUT": distances, "STABLE_AREAS": moved_pair["stable_areas"], "METHOD": 0},
    )
    zones = processing.run(
        "slopechange:clusterzones",
        {
            "INPUT": distances,
            "LOD": lod["LOD"],
            "FACTOR": 5.0,
            "MIN_ZONE_POINTS": 20,
            "ZONES": str(tmp_path / "zones.gpkg"),
        },
    )
    model_cloud, by_hand = read_las(folder / "distances.copc.laz"), read_las(distances)
    for name in ("distance", "avg_distance", "lod95", "significant"):
        assert np.array_equal(
            np.asarray(model_cloud[name]), np.asarray(by_hand[name]), equal_nan=True
        ), name
    assert metadata(folder / "distances.copc.laz")["registration_error"] == 0.0
    assert results["LOD"] == lod["LOD"]
    for name in ("ZONE_COUNT", "NEGATIVE_AREA", "POSITIVE_AREA"):
        assert results[name] == zones[name], name


def test_registration_through_qgis_process(qgis_process, moved_pair, model_runs, tmp_path):
    """qgis_process gives the box as text: register=true runs the registration, false not."""
    for register in ("true", "false"):
        folder = tmp_path / register
        folder.mkdir()
        parameters = model_parameters(moved_pair, folder, register)
        code, result, stderr = qgis_process("slopechange:workflow", **parameters)
        assert code == 0, stderr
        numbers = result["results"]
        _, in_process = model_runs[register == "true"]
        assert numbers["LOD"] == pytest.approx(in_process["LOD"], rel=1e-6)
        assert numbers["REGISTRATION_ERROR"] == pytest.approx(
            in_process["REGISTRATION_ERROR"], rel=1e-6
        )
        assert (folder / "transform.txt").exists() == (register == "true")


def test_the_registration_hangs_on_a_conditional_branch_of_the_box(qgis_app):
    from qgis.core import QgsApplication

    model = QgsApplication.processingRegistry().algorithmById("slopechange:workflow")
    children = model.childAlgorithms()
    assert children["register_first"].algorithmId() == "native:condition"
    assert [(d.childId, d.conditionalBranch) for d in children["registration"].dependencies()] == [
        ("register_first", "register")
    ]
    # Normal Distance is not pruned with the skipped step: it only reads it in expressions
    assert "normal_distance" not in model.dependentChildAlgorithms("registration", "register")
    assert "registration" in model.dependsOnChildAlgorithms("normal_distance")
    assert not model.parameterDefinition("register").defaultValue()
    assert "Co-register the compared survey" in model.shortHelpString()


def test_the_model_file_runs_as_the_model_designer_runs_it(qgis_app, moved_pair, tmp_path):
    """The .model3 loaded as a plain model (the Model Designer's Run), registration on; its
    surveys as COPC, which a QGIS without PDAL opens as layers (a plain model refuses LAS)."""
    import processing
    from qgis.core import QgsApplication, QgsProcessingModelAlgorithm

    from slopechange.io import read_point_cloud, write_point_cloud

    model = QgsProcessingModelAlgorithm()
    registered = QgsApplication.processingRegistry().algorithmById("slopechange:workflow")
    assert model.fromFile(registered.sourceFilePath())
    parameters = model_parameters(moved_pair, tmp_path, True)
    for name in ("reference", "compared"):
        parameters[name] = str(tmp_path / f"{name}.copc.laz")
        write_point_cloud(parameters[name], read_point_cloud(moved_pair[name]), {})
    results = processing.run(model, parameters)
    error = results["CHILD_RESULTS"]["registration"]["REGISTRATION_ERROR"]
    assert 0 < error < 0.015  # m: the 95 % bound over the survey (60,000 points)
    assert results["CHILD_INPUTS"]["normal_distance"]["REGISTRATION_ERROR"] == error
    registered_path = results["CHILD_RESULTS"]["registration"]["OUTPUT"]
    assert results["CHILD_INPUTS"]["normal_distance"]["COMPARED"] == registered_path
    assert (tmp_path / "transform.txt").exists()


def test_the_model_under_a_small_memory_limit_runs_every_step_in_tiles_with_the_same_result(
    model_runs, moved_pair, tmp_path
):
    """The model's memory limit reaches every step: at 20 MB each of the four works tile by
    tile on the 60,000 points (their logs say so), and the model gives the in-memory model's
    distances point for point, its LoD and its zones."""
    import processing
    from point_checks import assert_same_points
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    whole_folder, whole = model_runs[False]
    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushInfo(self, info):
            messages.append(info)

    parameters = {**model_parameters(moved_pair, tmp_path, False), "memory_limit": 0.02}
    tiled = processing.run(
        "slopechange:workflow", parameters, context=QgsProcessingContext(), feedback=Recorder()
    )
    steps = ("morphometry", "normal_distance", "level_of_detection", "cluster_zones")
    for step in steps:
        assert tiled["CHILD_INPUTS"][step]["MEMORY_LIMIT"] == 0.02, step
    assert sum("tiles with points" in message for message in messages) == 4, messages
    names = ["distance", "avg_distance", "lod95", "significant", "normal_x", "slope"]
    assert_same_points(tmp_path / "distances.copc.laz", whole_folder / "distances.copc.laz", names)
    assert tiled["LOD"] == whole["LOD"]
    assert tiled["ZONE_COUNT"] == whole["ZONE_COUNT"] > 0
    for name in ("NEGATIVE_AREA", "POSITIVE_AREA"):
        assert tiled[name] == pytest.approx(whole[name], rel=1e-3), name


def test_the_model_with_registration_under_a_small_memory_limit_registers_in_tiles(
    model_runs, moved_pair, tmp_path
):
    """The memory limit also reaches Co-registration: at 20 MB the five steps work tile by
    tile; the stable points and the reference around them exceed it, so the fit is driven
    by a regular subset (the log says so) and recovers the in-memory model's motion."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    _, whole = model_runs[True]
    messages = []

    class Recorder(QgsProcessingFeedback):
        def pushInfo(self, info):
            messages.append(info)

        def pushWarning(self, warning):
            messages.append(warning)

    parameters = {**model_parameters(moved_pair, tmp_path, True), "memory_limit": 0.02}
    tiled = processing.run(
        "slopechange:workflow", parameters, context=QgsProcessingContext(), feedback=Recorder()
    )
    assert tiled["CHILD_INPUTS"]["registration"]["MEMORY_LIMIT"] == 0.02
    assert sum("tiles with points" in message for message in messages) == 5, messages
    assert any("taken regularly" in message for message in messages)
    error = tiled["CHILD_RESULTS"]["registration"]["REGISTRATION_ERROR"]
    assert whole["REGISTRATION_ERROR"] < error < 0.03  # m: the subset's fit is less certain
    assert tiled["LOD"] == pytest.approx(whole["LOD"], abs=5e-4)  # m: the fit on a subset
    assert tiled["ZONE_COUNT"] > 0  # the zones at a 2 mm LoD follow the subset's fit

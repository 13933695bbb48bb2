"""Faults and bad input, as a user meets them: a full disk at each write of each algorithm,
a report path that is a folder, a rerun that fails, a killed or terminated run, and values
that used to be accepted silently. Each time: one plain message, nothing left, nothing lost."""

import contextlib
import hashlib
import os
import resource
import signal
import subprocess
import time

import numpy as np
import pytest
from clouds import ORIGIN, plane_points, write_las
from locations import SAMPLE

EPOCH_2021 = os.path.join(SAMPLE, "mountain_2021.laz")
EPOCH_2022 = os.path.join(SAMPLE, "mountain_2022.laz")
STABLE = os.path.join(SAMPLE, "stable_areas.geojson")
DISTANCES = {"CUBE_HALF_SIDE": 3, "BASE_HALF_SIDE": 2, "MAX_LENGTH": 8, "AVERAGE_HALF_SIDE": 3}
SERIES = {
    **DISTANCES,
    "REFERENCE": EPOCH_2021,
    "EPOCHS": [EPOCH_2022],
    "DATES": "2021-06-01,2022-06-01",
    "FACTOR": 2,
    "MIN_ZONE_POINTS": 50,
    "LOD_METHOD": 3,
    "LOD_VALUE": 0.3,
}


#: the workflow model's inputs on the mountain sample, without its outputs
WORKFLOW = {
    "reference": EPOCH_2021,
    "compared": EPOCH_2022,
    "stable_areas": STABLE,
    "cube_half_side": 3,
    "base_half_side": 2,
    "max_length": 8,
    "average_half_side": 3,
    "factor": 2,
    "lod_method": 3,
    "lod_value": 0.3,
    "min_zone_points": 50,
}


def _run(algorithm, parameters):
    import processing

    return processing.run(f"slopechange:{algorithm}", parameters)


def _refusal(algorithm, parameters):
    """The message of a refused run through processing.run."""
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException) as refused:
        _run(algorithm, parameters)
    return str(refused.value)


def _assert_plain(message):
    """One plain sentence or two: no traceback, no 'unexpected', no SQL."""
    assert "Traceback" not in message and "Unexpected" not in message, message
    assert "INSERT" not in message and len(message) < 600, message


def _snapshot(*folders):
    """Every file below ``folders`` with its SHA-256: what a run must leave as it was."""
    files = {}
    for folder in folders:
        for root, _, names in os.walk(folder):
            for name in names:
                path = os.path.join(root, name)
                with open(path, "rb") as handle:
                    files[path] = hashlib.sha256(handle.read()).hexdigest()
    return files


@pytest.fixture(scope="module")
def distances(qgis_app, tmp_path_factory):
    """A Normal Distance output of the mountain sample (2021 → 2022)."""
    path = str(tmp_path_factory.mktemp("distances") / "nd.copc.laz")
    _run(
        "normaldistance",
        {**DISTANCES, "REFERENCE": EPOCH_2021, "COMPARED": EPOCH_2022, "OUTPUT": path},
    )
    return path


@contextlib.contextmanager
def _full_disk(folder):
    """A file system at ``folder`` that is full (a small tmpfs filled up); its files
    ``old.*`` existed before and must stay. Skips where mounting is not allowed."""
    os.makedirs(folder)
    mounted = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(folder)], capture_output=True
    )
    if mounted.returncode != 0:
        pytest.skip("a small tmpfs cannot be mounted here (needs root)")
    try:
        for name in ("old.html", "old.las", "old.gpkg", "old.csv", "old.copc.laz"):
            with open(os.path.join(folder, name), "w", encoding="utf-8") as handle:
                handle.write(f"the previous run's {name}\n")
        with contextlib.suppress(OSError), open(os.path.join(folder, "filler"), "wb") as handle:
            while True:
                handle.write(b"\0" * 4096)
                handle.flush()
        yield
    finally:
        subprocess.run(["umount", "--lazy", str(folder)], check=True)


#: (algorithm, parameters, the output written to the full disk, other file outputs)
FULL_DISK_CASES = {
    "morphometry cloud (COPC)": (
        "morphometry",
        {"INPUT": EPOCH_2021, "CUBE_HALF_SIDE": 3},
        ("OUTPUT", "old.copc.laz"),
        {"REPORT": "m.html"},
    ),
    "morphometry cloud (LAS)": (
        "morphometry",
        {"INPUT": EPOCH_2021, "CUBE_HALF_SIDE": 3},
        ("OUTPUT", "old.las"),
        {"REPORT": "m.html"},
    ),
    "morphometry report": (
        "morphometry",
        {"INPUT": EPOCH_2021, "CUBE_HALF_SIDE": 3},
        ("REPORT", "old.html"),
        {"OUTPUT": "m.copc.laz"},
    ),
    "normal distance report": (
        "normaldistance",
        {**DISTANCES, "REFERENCE": EPOCH_2021, "COMPARED": EPOCH_2022},
        ("REPORT", "old.html"),
        {"OUTPUT": "nd.las"},
    ),
    "level of detection report": (
        "levelofdetection",
        {"STABLE_AREAS": STABLE},
        ("REPORT", "old.html"),
        {"OUTPUT": "lod.las"},
    ),
    "cluster zones gpkg": (
        "clusterzones",
        {"LOD": 0.3, "FACTOR": 2, "MIN_ZONE_POINTS": 50},
        ("ZONES", "old.gpkg"),
        {"OUTPUT": "cz.las", "REPORT": "cz.html"},
    ),
    "cluster zones report": (
        "clusterzones",
        {"LOD": 0.3, "FACTOR": 2, "MIN_ZONE_POINTS": 50},
        ("REPORT", "old.html"),
        {"ZONES": "z.gpkg", "OUTPUT": "cz.las"},
    ),
    "change series csv": (
        "changeseries",
        SERIES,
        ("EVOLUTION", "old.csv"),
        {"ZONES": "z.gpkg", "REPORT": "s.html"},
    ),
    "change series zones gpkg": (
        "changeseries",
        SERIES,
        ("ZONES", "old.gpkg"),
        {"EVOLUTION": "e.csv", "REPORT": "s.html"},
    ),
    "change series report": (
        "changeseries",
        SERIES,
        ("REPORT", "old.html"),
        {"ZONES": "z.gpkg", "EVOLUTION": "e.csv"},
    ),
}


@pytest.mark.parametrize("case", sorted(FULL_DISK_CASES))
def test_a_full_disk_at_each_write_leaves_nothing_and_loses_nothing(
    qgis_app, distances, tmp_path, case
):
    algorithm, parameters, (full_name, full_file), others = FULL_DISK_CASES[case]
    full, free = tmp_path / "full", tmp_path / "free"
    free.mkdir()
    parameters = {**parameters, **{k: str(free / v) for k, v in others.items()}}
    if algorithm in ("levelofdetection", "clusterzones"):
        parameters["INPUT"] = distances
    if algorithm == "changeseries":
        parameters["OUTPUT_FOLDER"] = str(free / "clouds")
    with _full_disk(full):
        before = _snapshot(full)
        parameters[full_name] = str(full / full_file)
        message = _refusal(algorithm, parameters)
        _assert_plain(message)
        assert "Could not write" in message and full_file in message
        assert _snapshot(full) == before  # the previous files intact, no temporary left
    assert _snapshot(free) == {}  # no other output was committed without this one


def _limited(limit):
    """For a child process: files may grow to ``limit`` bytes; beyond, writes fail (EFBIG)."""

    def set_limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    return set_limit


def _qgis_process(env, algorithm, parameters, limit=None):
    arguments = [f"{key}={value}" for key, value in parameters.items()]
    return subprocess.run(
        ["qgis_process", "run", f"slopechange:{algorithm}", "--", *arguments],
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
        preexec_fn=_limited(limit) if limit else None,
    )


def test_a_file_size_limit_in_qgis_process_gives_one_plain_message(qgis_process_env, tmp_path):
    """``ulimit -f``: the report (small) fits, the cloud (2 MB) does not."""
    old = tmp_path / "m.las"
    old.write_text("the previous run's cloud\n")
    completed = _qgis_process(
        qgis_process_env,
        "morphometry",
        {
            "INPUT": EPOCH_2021,
            "CUBE_HALF_SIDE": 3,
            "OUTPUT": str(old),
            "REPORT": str(tmp_path / "m.html"),
        },
        limit=200_000,
    )
    assert completed.returncode != 0
    output = completed.stdout + completed.stderr
    assert "Traceback" not in output and "Unexpected" not in output, output[-3000:]
    assert "Could not write" in completed.stderr and str(old) in completed.stderr
    assert sorted(os.listdir(tmp_path)) == ["m.las"]
    assert old.read_text() == "the previous run's cloud\n"


@pytest.mark.parametrize("algorithm", ["morphometry", "clusterzones", "changeseries"])
def test_a_report_path_that_is_a_folder_is_refused_before_any_work(
    qgis_app, distances, tmp_path, algorithm
):
    report = tmp_path / "report.html"
    report.mkdir()
    parameters = {
        "morphometry": {"INPUT": EPOCH_2021, "OUTPUT": str(tmp_path / "m.las")},
        "clusterzones": {"INPUT": distances, "LOD": 0.3, "ZONES": str(tmp_path / "z.gpkg")},
        "changeseries": {
            **SERIES,
            "OUTPUT_FOLDER": str(tmp_path / "clouds"),
            "ZONES": str(tmp_path / "z.gpkg"),
            "EVOLUTION": str(tmp_path / "e.csv"),
        },
    }[algorithm]
    message = _refusal(algorithm, {**parameters, "REPORT": str(report)})
    _assert_plain(message)
    assert "is a folder" in message
    assert os.listdir(tmp_path) == ["report.html"] and os.listdir(report) == []


def test_a_change_series_rerun_that_fails_keeps_the_previous_run(qgis_app, tmp_path):
    folder = tmp_path / "series"
    outputs = {
        "OUTPUT_FOLDER": str(folder),
        "ZONES": str(folder / "zones.gpkg"),
        "EVOLUTION": str(folder / "evolution.csv"),
        "REPORT": str(folder / "series.html"),
    }
    _run("changeseries", {**SERIES, **outputs})
    before = _snapshot(folder)
    assert len(before) == 4
    far = write_las(tmp_path / "far.las", plane_points(0, 0, n=500) + [9000.0, 0, 0], 32642)
    message = _refusal(
        "changeseries",
        {
            **SERIES,
            **outputs,
            "EPOCHS": [EPOCH_2022, far],
            "DATES": "2021-06-01,2022-06-01,2023-06-01",
        },
    )
    _assert_plain(message)
    assert "do not overlap" in message
    assert _snapshot(folder) == before  # distances_A, zones, table and report untouched


def test_a_series_folder_below_a_file_is_refused(qgis_app, tmp_path):
    blocker = tmp_path / "notes.txt"
    blocker.write_text("a file\n")
    message = _refusal(
        "changeseries",
        {
            **SERIES,
            "OUTPUT_FOLDER": str(blocker / "clouds"),
            "ZONES": str(tmp_path / "z.gpkg"),
            "EVOLUTION": str(tmp_path / "e.csv"),
        },
    )
    _assert_plain(message)
    assert str(blocker) in message and "is a file" in message
    assert sorted(os.listdir(tmp_path)) == ["notes.txt"]


def test_the_workflow_checks_every_destination_before_step_1(qgis_app, tmp_path):
    parameters = {
        **WORKFLOW,
        "morphometry_cloud": str(tmp_path / "m.copc.laz"),
        "normal_distances_cloud": str(tmp_path / "nd.copc.laz"),
        "zones": str(tmp_path / "missing" / "zones.gpkg"),
    }
    message = _refusal("workflow", parameters)
    _assert_plain(message)
    assert "missing" in message and "does not exist" in message
    assert os.listdir(tmp_path) == []


def _big_cloud(folder, n=600_000):
    return write_las(folder / "big.las", plane_points(20, 120, n=n, size=200.0, noise=0.01))


def _start_and_wait_for_a_temporary(env, source, folder):
    """Start Morphometry in qgis_process; return it once its temporary output appears."""
    process = subprocess.Popen(
        [
            "qgis_process",
            "run",
            "slopechange:morphometry",
            "--",
            f"INPUT={source}",
            "CUBE_HALF_SIDE=1",
            f"OUTPUT={folder / 'out.copc.laz'}",
        ],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and process.poll() is None:
        if any(name.startswith(".sc") for name in os.listdir(folder)):
            return process
        time.sleep(0.005)
    process.kill()
    pytest.fail("the run never wrote a temporary file")


def test_sigterm_cancels_and_a_killed_run_is_cleaned_by_the_next(qgis_process_env, tmp_path):
    source = _big_cloud(tmp_path)
    folder = tmp_path / "out"
    folder.mkdir()
    process = _start_and_wait_for_a_temporary(qgis_process_env, source, folder)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode != 0
    assert "Cancelled" in stderr and "Traceback" not in stderr, stderr[-2000:]
    assert os.listdir(folder) == []

    process = _start_and_wait_for_a_temporary(qgis_process_env, source, folder)
    process.kill()  # kill -9: no handler runs, the temporary stays behind
    process.communicate(timeout=60)
    stale = [name for name in os.listdir(folder) if name.startswith(".sc")]
    assert stale and all(len(name) < 40 for name in stale)
    small = write_las(tmp_path / "small.las", plane_points(20, 120, n=2000, noise=0.01))
    completed = _qgis_process(
        qgis_process_env, "morphometry", {"INPUT": small, "OUTPUT": folder / "small.las"}
    )
    assert completed.returncode == 0, completed.stderr[-2000:]
    assert os.listdir(folder) == ["small.las"]


def test_a_249_byte_output_name_is_written(qgis_app, tmp_path):
    name = "m" * (249 - len(".copc.laz")) + ".copc.laz"
    source = write_las(tmp_path / "plane.las", plane_points(20, 120, n=2000, noise=0.01))
    result = _run("morphometry", {"INPUT": source, "OUTPUT": str(tmp_path / name)})
    assert result["POINTS"] == 2000
    assert sorted(os.listdir(tmp_path)) == sorted([name, "plane.las"])


@pytest.mark.parametrize(
    ("parameters", "words"),
    [
        ({"MIN_POINTS": "nan"}, "not a finite number"),
        ({"MIN_POINTS": 1e12}, "at most 1000000"),
        ({"MIN_POINTS": 12.5}, "whole number"),
        ({"CUBE_HALF_SIDE": "inf"}, "greater than 0 and at most 10000"),
        ({"CUBE_HALF_SIDE": -1}, "greater than 0"),
        ({"CRS": "EPSG:999999"}, "not a coordinate reference system"),
        ({"NORMAL_ORIENTATION": 1, "SENSOR_POSITION": "nan, 0, 0"}, "finite numbers"),
    ],
)
def test_morphometry_refuses_values_it_used_to_accept(qgis_app, tmp_path, parameters, words):
    source = write_las(tmp_path / "plane.las", plane_points(20, 120, n=500))
    message = _refusal(
        "morphometry", {"INPUT": source, "OUTPUT": str(tmp_path / "m.las"), **parameters}
    )
    _assert_plain(message)
    assert words in message
    assert os.listdir(tmp_path) == ["plane.las"]


@pytest.mark.parametrize(
    ("parameters", "words"),
    [
        ({"REGISTRATION_ERROR": "nan"}, "not a finite number"),
        ({"REGISTRATION_ERROR": -0.1}, "at least 0"),
        ({"MAX_LENGTH": 1e12}, "at most 10000"),
        ({"BASE_HALF_SIDE": 0.001, "MAX_LENGTH": 9000}, "too long for its base"),
    ],
)
def test_normal_distance_refuses_values_it_used_to_accept(qgis_app, tmp_path, parameters, words):
    message = _refusal(
        "normaldistance",
        {
            **DISTANCES,
            "REFERENCE": EPOCH_2021,
            "COMPARED": EPOCH_2022,
            "OUTPUT": str(tmp_path / "nd.las"),
            **parameters,
        },
    )
    _assert_plain(message)
    assert words in message
    assert os.listdir(tmp_path) == []


def test_a_huge_length_through_qgis_process_is_refused_with_the_bounds(qgis_process_env, tmp_path):
    completed = _qgis_process(
        qgis_process_env,
        "normaldistance",
        {
            "REFERENCE": EPOCH_2021,
            "COMPARED": EPOCH_2022,
            "MAX_LENGTH": "1e12",
            "OUTPUT": tmp_path / "nd.las",
        },
    )
    assert completed.returncode != 0
    assert "Traceback" not in completed.stdout + completed.stderr
    assert "at most 10000" in completed.stderr
    assert os.listdir(tmp_path) == []


def test_a_three_number_attribute_is_not_a_distance(qgis_app, tmp_path):
    xyz = plane_points(0, 0, n=400) + [0, 0, 0]
    triple = np.zeros((len(xyz), 3), dtype=np.float32)
    source = _las_with_triple(tmp_path / "triple.las", xyz, triple)
    message = _refusal(
        "levelofdetection",
        {"INPUT": source, "FIELD": "triple", "METHOD": 3, "LOD_VALUE": 0.1},
    )
    _assert_plain(message)
    assert "holds 3 numbers per point" in message


def _las_with_triple(path, xyz, triple):
    """A LAS file with a 3-element extra dimension ``triple``."""
    import laspy

    header = laspy.LasHeader(point_format=6, version="1.4")
    header.offsets, header.scales = np.floor(ORIGIN), [0.001] * 3
    header.add_extra_dim(laspy.ExtraBytesParams(name="triple", type="3f4"))
    data = laspy.LasData(header)
    data.x, data.y, data.z = xyz.T
    data.triple = triple
    data.write(str(path))
    return str(path)


def test_outputs_load_in_qgis_under_their_final_names(qgis_app, distances, tmp_path):
    """As the toolbox runs it: the zones are loaded from the final file, styled."""
    from qgis.core import (
        QgsApplication,
        QgsProcessingContext,
        QgsProcessingFeedback,
        QgsProcessingOutputLayerDefinition,
        QgsProcessingUtils,
        QgsProject,
    )

    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    zones = str(tmp_path / "zones.gpkg")
    algorithm = QgsApplication.processingRegistry().createAlgorithmById("slopechange:clusterzones")
    parameters = {
        "INPUT": distances,
        "LOD": 0.3,
        "FACTOR": 2,
        "MIN_ZONE_POINTS": 50,
        "ZONES": QgsProcessingOutputLayerDefinition(zones, QgsProject.instance()),
    }
    results, ok = algorithm.run(parameters, context, QgsProcessingFeedback())
    assert ok and results["ZONES"] == zones
    assert list(context.layersToLoadOnCompletion()) == [zones]
    layer = QgsProcessingUtils.mapLayerFromString(zones, context)
    assert layer.isValid() and layer.featureCount() == results["ZONE_COUNT"] > 0
    details = context.layerToLoadOnCompletionDetails(zones)
    details.postProcessor().postProcessLayer(layer, context, QgsProcessingFeedback())
    assert layer.renderer().type() == "RuleRenderer"  # resources/styles/zones.qml
    assert os.listdir(tmp_path) == ["zones.gpkg"]


def test_an_unexpected_error_is_one_message_and_its_traceback_goes_to_the_log(
    qgis_app, tmp_path, monkeypatch, feedback_recorder
):
    from qgis.core import QgsProcessingException

    from slopechange.workflow import change as morphometry

    def broken(*args, **kwargs):
        raise RuntimeError("a fault of the engine\nwith a second line")

    import processing

    monkeypatch.setattr(morphometry, "morphometry", broken)
    recorder = feedback_recorder()
    source = write_las(tmp_path / "plane.las", plane_points(20, 120, n=500))
    with pytest.raises(QgsProcessingException) as refused:
        processing.run(
            "slopechange:morphometry",
            {
                "INPUT": source,
                "OUTPUT": str(tmp_path / "m.las"),
                "REPORT": str(tmp_path / "r.html"),
            },
            feedback=recorder,
        )
    message = str(refused.value)
    assert "Unexpected error in Morphometry (RuntimeError: a fault of the engine)" in message
    assert "second line" not in message and "Traceback" not in message
    assert "not of your data" not in message
    assert recorder.debug == []  # not verbose: the traceback is in the QGIS log only
    assert os.listdir(tmp_path) == ["plane.las"]

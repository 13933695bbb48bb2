"""The core as a Python library (issue 23): ``pip install`` of the repository into a plain
venv without QGIS gives the package ``slopechange`` and its dependencies; the README's
Python example runs there and prints the numbers the QGIS algorithms give on the same
sample; a ``dask worker`` of that venv runs the tiles of a Morphometry started in QGIS."""

import contextlib
import importlib.util
import os
import re
import subprocess
import sys

import pytest
import tomllib
from library_venv import DASK, VENV, library_python, plain_env, readme_example
from locations import REPO, SAMPLE
from point_checks import assert_same_points


@pytest.fixture(scope="module")
def python():
    """The venv's python, this checkout installed (the venv is built once, then reused)."""
    return library_python()


def _run_in_venv(python, *arguments, **options):
    return subprocess.run(
        [python, "-I", *arguments],  # -I: no current folder, no PYTHON* variables
        capture_output=True,
        text=True,
        env=plain_env(),
        timeout=600,
        **options,
    )


def _requirement_ranges(lines):
    """{name: range} of requirement lines ("laspy[lazrs]>=2.6,<3" -> laspy: >=2.6,<3)."""
    found = {}
    for line in lines:
        line = line.split("#")[0].strip()
        if line:
            name, spec = re.match(r"([A-Za-z0-9_.-]+)(?:\[[^\]]*\])?(.*)", line).groups()
            found[name.lower()] = spec.replace(" ", "")
    return found


def test_pyproject_packages_the_core_with_the_plugin_requirements():
    with open(os.path.join(REPO, "pyproject.toml"), "rb") as stream:
        project = tomllib.load(stream)
    with open(os.path.join(REPO, "requirements.txt"), encoding="utf-8") as stream:
        required = _requirement_ranges(stream)
    core = _requirement_ranges(project["project"]["dependencies"])
    extra = _requirement_ranges(project["project"]["optional-dependencies"]["distributed"])
    assert core == {name: required[name] for name in ("numpy", "scipy", "laspy", "lazrs", "numba")}
    assert extra == {name: required[name] for name in ("dask", "distributed")}
    assert "laspy[lazrs]" in "".join(project["project"]["dependencies"])
    tool = project["tool"]["setuptools"]
    assert tool["dynamic"]["version"] == {"attr": "slopechange.__version__"}
    assert tool["packages"]["find"]["include"] == ["slopechange", "slopechange.*"]
    import slopechange

    with open(os.path.join(REPO, "metadata.txt"), encoding="utf-8") as stream:
        version = re.search(r"^version=(.+)$", stream.read(), re.M).group(1).strip()
    assert slopechange.__version__ == version


def test_pip_installs_the_core_alone_into_a_venv_without_qgis(python):
    with open(os.path.join(VENV, "pyvenv.cfg"), encoding="utf-8") as stream:
        assert "include-system-site-packages = false" in stream.read()
    probe = _run_in_venv(
        python,
        "-c",
        "import sys, slopechange; print(slopechange.__file__, slopechange.__version__); "
        "print(sorted({'numba', 'laspy', 'scipy'} & set(sys.modules)))",
        cwd=REPO,
    )
    assert probe.returncode == 0, probe.stderr
    location, version = probe.stdout.splitlines()[0].split()
    assert location.startswith(os.path.join(VENV, "lib")) and "site-packages" in location
    assert probe.stdout.splitlines()[1] == "[]"  # importing it stays light
    for absent in ("qgis", "osgeo", "algorithms", "slope_change_provider", "shapely"):
        assert _run_in_venv(python, "-c", f"import {absent}", cwd=REPO).returncode != 0, absent
    modules = _run_in_venv(
        python, "-c", "import numba, laspy, lazrs, scipy, dask, distributed; print('ok')"
    )
    assert modules.stdout.strip() == "ok", modules.stderr


def _printed(pattern, text):
    match = re.search(pattern, text)
    assert match, f"'{pattern}' not in the example's output:\n{text}"
    return match.groups()


def test_the_readme_example_runs_in_the_venv_and_prints_what_qgis_computes(
    qgis_app, python, tmp_path
):
    """The README's example, extracted from the README, run by the venv's python from the
    repository folder; its numbers are those of the QGIS algorithms on the same job."""
    import processing
    from qgis.core import QgsVectorLayer

    example = _run_in_venv(python, "-c", readme_example(), cwd=REPO)
    assert example.returncode == 0, example.stderr
    out = example.stdout
    median, significant = _printed(r"median distance (\S+) m, (\d+) points beyond lod95", out)
    lod, stable = _printed(r"level of detection (\S+) m from (\d+) stable points", out)
    rows = re.findall(
        r"^(\d+) (detachment / depletion|deformation / accumulation) (\S+) m² (\S+) m³$", out, re.M
    )
    assert rows, out
    periods, tracks = _printed(r"^(\[.*\]) (\d+) zones followed$", out.strip().splitlines()[-1])
    assert periods == "['A', 'B']" and int(tracks) > 0

    job = {"CUBE_HALF_SIDE": 3, "BASE_HALF_SIDE": 2, "MAX_LENGTH": 8, "AVERAGE_HALF_SIDE": 3}
    distances = str(tmp_path / "distances.copc.laz")
    change = processing.run(
        "slopechange:normaldistance",
        {
            "REFERENCE": os.path.join(SAMPLE, "mountain_2021.laz"),
            "COMPARED": os.path.join(SAMPLE, "mountain_2022.laz"),
            "OUTPUT": distances,
            **job,
        },
    )
    assert f"{change['MEDIAN_DISTANCE']:.3f}" == median
    assert change["SIGNIFICANT_POINTS"] == int(significant)
    stable_areas = os.path.join(SAMPLE, "stable_areas.geojson")
    level = processing.run(
        "slopechange:levelofdetection",
        {"INPUT": distances, "STABLE_AREAS": stable_areas, "OUTPUT": str(tmp_path / "f.laz")},
    )
    assert f"{level['LOD']:.3f}" == lod
    zones_path = str(tmp_path / "zones.gpkg")
    zones = processing.run(
        "slopechange:clusterzones",
        {"INPUT": distances, "LOD": 0.3, "FACTOR": 5, "MIN_ZONE_POINTS": 50, "ZONES": zones_path},
    )
    layer = QgsVectorLayer(zones_path, "zones", "ogr")
    features = sorted(layer.getFeatures(), key=lambda feature: feature["zone_id"])
    assert zones["ZONE_COUNT"] == len(features) >= len(rows)
    for (zone_id, kind, area, volume), feature in zip(rows, features):
        assert int(zone_id) == feature["zone_id"] and kind == feature["kind"]
        assert (area, volume) == (f"{feature['area_m2']:.0f}", f"{feature['volume_m3']:.0f}")


@contextlib.contextmanager
def _venv_cluster(folder):
    """A dask scheduler and one single-threaded worker, both of the venv, on 127.0.0.1
    (started in ``folder``, with nothing of the repository on their path)."""
    from test_execution import _free_port

    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    options = {"cwd": folder, "env": plain_env(), **quiet}
    common = ["--no-dashboard", "--host", "127.0.0.1"]
    processes = [subprocess.Popen([DASK, "scheduler", "--port", str(port), *common], **options)]
    try:
        worker = [DASK, "worker", address, "--nthreads", "1", *common]
        processes.append(subprocess.Popen(worker, **options))
        yield address
    finally:
        for process in processes:
            process.kill()
            process.wait(timeout=30)


def test_a_dask_worker_of_the_venv_runs_the_tiles_of_a_morphometry_started_in_qgis(
    qgis_app, python, tmp_path
):
    """Tasks name their functions ``slopechange.…``: the worker, which has only the
    pip-installed package, resolves them and computes every tile (it is the cluster's only
    worker); the output is the in-memory run's, point by point."""
    import processing
    from distributed import Client
    from test_tiled_lod_zones import _Log

    source = os.path.join(SAMPLE, "mountain_2021.laz")
    whole, tiled = str(tmp_path / "whole.copc.laz"), str(tmp_path / "tiled.laz")
    common = {"INPUT": source, "CUBE_HALF_SIDE": 3.0}
    processing.run("slopechange:morphometry", {**common, "OUTPUT": whole})
    folder = tmp_path / "cluster"
    folder.mkdir()
    with _venv_cluster(str(folder)) as address:
        with Client(address, timeout=60) as client:
            client.wait_for_workers(1, timeout=120)
            specs = client.run(importlib.util.find_spec, "slopechange")
            assert len(specs) == 1
            origin = next(iter(specs.values())).origin
            assert origin.startswith(VENV) and "site-packages" in origin, origin
            assert not origin.startswith(os.path.join(REPO, "slopechange"))
        feedback = _Log()
        parameters = {**common, "OUTPUT": tiled, "MEMORY_LIMIT": 0.005, "DASK_SCHEDULER": address}
        result = processing.run("slopechange:morphometry", parameters, feedback=feedback)
    assert result["POINTS"] == 35_318
    log = " ".join(feedback.lines)
    assert f"processed tile by tile on {address}" in log
    assert int(re.search(r"(\d+) tiles with points", log).group(1)) > 1
    names = ["normal_x", "normal_z", "azimuth", "slope", "roughness", "density", "neighbours"]
    assert_same_points(tiled, whole, names)
    assert sys.modules["slopechange"].__file__.startswith(REPO)  # the client's own copy

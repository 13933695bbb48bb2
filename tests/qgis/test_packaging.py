"""The release zip: its contents, and the plugin installed from it in a fresh QGIS profile."""

import configparser
import json
import os
import subprocess
import sys
import sysconfig
import zipfile

import pytest
from paths import REPO

SAMPLE = os.path.join(REPO, "resources", "sample", "mountain_2021.laz")
REQUIRED = [
    "metadata.txt",
    "LICENSE",
    "__init__.py",
    "resources/icon.svg",
    "resources/styles/zones.qml",
]
FORBIDDEN_FOLDERS = ("tests", "bench", "resources/sample", ".git")


@pytest.fixture(scope="module")
def plugin_zip(tmp_path_factory):
    """The zip built by scripts/build_zip.py into a temporary folder."""
    folder = tmp_path_factory.mktemp("dist")
    completed = subprocess.run(
        [sys.executable, os.path.join(REPO, "scripts", "build_zip.py"), str(folder)],
        capture_output=True,
        text=True,
        check=True,
    )
    path = completed.stdout.strip().splitlines()[-1]
    assert os.path.dirname(path) == str(folder)
    return path


def _names(path):
    with zipfile.ZipFile(path) as archive:
        return archive.namelist()


def test_zip_has_one_top_folder_and_the_plugin_files(plugin_zip):
    names = _names(plugin_zip)
    assert {name.split("/")[0] for name in names} == {"slope_change"}
    for required in REQUIRED:
        assert f"slope_change/{required}" in names
    assert "slope_change/slope_change_provider/plugin.py" in names
    assert "slope_change/algorithms/__init__.py" in names


def test_zip_leaves_out_tests_benchmarks_sample_data_and_caches(plugin_zip):
    for name in _names(plugin_zip):
        relative = name.split("/", 1)[1]
        assert not relative.startswith(FORBIDDEN_FOLDERS), name
        assert "__pycache__" not in name.split("/"), name
        assert not name.endswith((".pyc", ".pyo")), name


def test_zip_metadata_declares_a_processing_provider(plugin_zip):
    with zipfile.ZipFile(plugin_zip) as archive:
        text = archive.read("slope_change/metadata.txt").decode("utf-8")
    metadata = configparser.ConfigParser()
    metadata.read_string(text)
    general = metadata["general"]
    assert general["name"] == "Slope Change"
    assert os.path.basename(plugin_zip) == f"slope_change-{general['version']}.zip"
    assert tuple(int(part) for part in general["qgisMinimumVersion"].split(".")) <= (3, 40)
    assert general["hasProcessingProvider"] == "yes"
    assert general["supportsQt6"] == "True"


@pytest.fixture(scope="module")
def installed_env(plugin_zip, tmp_path_factory):
    """Environment of a fresh QGIS profile with the zip unpacked into its plugin folder."""
    config = tmp_path_factory.mktemp("fresh_profile")
    plugins = config / "profiles" / "default" / "python" / "plugins"
    plugins.mkdir(parents=True)
    with zipfile.ZipFile(plugin_zip) as archive:
        archive.extractall(plugins)
    env = {key: value for key, value in os.environ.items() if key != "QGIS_PLUGINPATH"}
    env["QT_QPA_PLATFORM"] = "offscreen"
    env["QGIS_CUSTOM_CONFIG_PATH"] = str(config)
    # qgis_process embeds the system Python: only this venv's packages (laspy, numba...)
    # are added, never the repository, so the unpacked copy is the one that runs.
    env["PYTHONPATH"] = sysconfig.get_paths()["purelib"]
    return env


def _qgis_process(env, cwd, *arguments):
    return subprocess.run(
        ["qgis_process", *arguments],
        env=env,
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=600,
    )


def test_installed_zip_is_enabled_listed_and_runs(installed_env, tmp_path):
    enabled = _qgis_process(installed_env, tmp_path, "plugins", "enable", "slope_change")
    assert enabled.returncode == 0, enabled.stderr
    plugins = json.loads(_qgis_process(installed_env, tmp_path, "--json", "plugins").stdout)
    assert plugins["plugins"]["slope_change"]["loaded"]

    listed = _qgis_process(installed_env, tmp_path, "list")
    assert listed.returncode == 0, listed.stderr
    for algorithm in ("morphometry", "normaldistance", "levelofdetection", "clusterzones"):
        assert f"slopechange:{algorithm}" in listed.stdout

    output = tmp_path / "m.copc.laz"
    run = _qgis_process(
        installed_env,
        tmp_path,
        "--json",
        "run",
        "slopechange:morphometry",
        "--",
        f"INPUT={SAMPLE}",
        "CUBE_HALF_SIDE=3",
        f"OUTPUT={output}",
    )
    assert run.returncode == 0, run.stderr
    result = json.loads(run.stdout)
    assert result["provider_details"]["name"] == "Slope change"
    assert result["results"]["OUTPUT"] == str(output)
    assert result["results"]["POINTS"] == 35318
    assert result["results"]["NO_DATA_POINTS"] < 100
    assert output.stat().st_size > 100_000

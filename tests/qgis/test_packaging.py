"""The release zip: its contents, and the plugin installed from it in a fresh QGIS profile."""

import configparser
import json
import os
import platform
import shlex
import subprocess
import sys
import sysconfig
import zipfile

import pytest
from locations import REPO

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
    assert "slope_change/slopechange/workflow/__init__.py" in names
    assert "slope_change/slopechange/engine/grid.py" in names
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


def _fresh_profile(plugin_zip, config):
    """Environment of a QGIS profile in ``config`` with the zip unpacked into its plugins."""
    plugins = config / "profiles" / "default" / "python" / "plugins"
    plugins.mkdir(parents=True)
    with zipfile.ZipFile(plugin_zip) as archive:
        archive.extractall(plugins)
    env = {key: value for key, value in os.environ.items() if key != "QGIS_PLUGINPATH"}
    env["QT_QPA_PLATFORM"] = "offscreen"
    env["QGIS_CUSTOM_CONFIG_PATH"] = str(config)
    return env


@pytest.fixture(scope="module")
def installed_env(plugin_zip, tmp_path_factory):
    """Environment of a fresh QGIS profile with the zip unpacked into its plugin folder."""
    env = _fresh_profile(plugin_zip, tmp_path_factory.mktemp("fresh_profile"))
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


def _debian_with_pip():
    """True on Debian/Ubuntu whose system Python (QGIS's) has pip."""
    from slope_change_provider.dependencies import _is_debian_like

    if platform.system() != "Linux" or not _is_debian_like():
        return False
    python = f"/usr/bin/python{sys.version_info.major}.{sys.version_info.minor}"
    pip = subprocess.run([python, "-m", "pip", "--version"], capture_output=True)
    return pip.returncode == 0


@pytest.mark.skipif(not _debian_with_pip(), reason="needs Debian/Ubuntu and python3-pip")
def test_the_printed_install_command_works_for_qgis_python_on_debian(
    plugin_zip, tmp_path_factory, tmp_path
):
    """QGIS's own Python without laspy, lazrs and numba (the system Python, externally managed
    under PEP 668): the error gives one command; run as printed, it installs them from the
    package index into the profile, and the algorithm then runs. Takes about 10 s when the
    index is near (the download is cached for the session)."""
    config = tmp_path_factory.mktemp("profile_without_packages")
    env = _fresh_profile(plugin_zip, config)
    env.pop("PYTHONPATH", None)  # QGIS's Python alone
    assert _qgis_process(env, tmp_path, "plugins", "enable", "slope_change").returncode == 0
    arguments = ("run", "slopechange:morphometry", "--", f"INPUT={SAMPLE}", "CUBE_HALF_SIDE=3")
    output = tmp_path / "m.copc.laz"
    refused = _qgis_process(env, tmp_path, *arguments, f"OUTPUT={output}")
    assert refused.returncode == 1
    assert refused.stderr.count("Slope Change needs") == 1, refused.stderr  # printed once
    assert "Traceback" not in refused.stderr and not output.exists()
    python = f"/usr/bin/python{sys.version_info.major}.{sys.version_info.minor}"
    commands = [line for line in refused.stderr.splitlines() if line.startswith(python)]
    assert len(commands) == 1, refused.stderr
    words = shlex.split(commands[0])
    folder = config / "profiles" / "default" / "python" / "slope_change_packages"
    assert words[:6] == [python, "-m", "pip", "install", "--target", str(folder)]
    numpy = subprocess.run(
        [python, "-c", "import numpy; print(numpy.__version__)"], capture_output=True, text=True
    ).stdout.strip()
    assert f"numpy=={numpy}" in words and "numba==0.61.2" in words

    pip_env = {**env, "PIP_CACHE_DIR": str(tmp_path_factory.mktemp("pip_cache"))}
    installed = subprocess.run(words, env=pip_env, capture_output=True, text=True, timeout=600)
    assert installed.returncode == 0, installed.stdout + installed.stderr
    assert (folder / "numba").is_dir() and (folder / "laspy").is_dir()

    run = _qgis_process(env, tmp_path, "--json", *arguments, f"OUTPUT={output}")
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["results"]["POINTS"] == 35318
    assert output.stat().st_size > 100_000
    # pip kept QGIS's numpy: the one QGIS imports is still the system's
    check = subprocess.run(
        [python, "-c", "import numpy; print(numpy.__version__, numpy.__file__)"],
        capture_output=True,
        text=True,
    )
    assert check.stdout.split()[0] == numpy and str(folder) not in check.stdout


@pytest.fixture
def dependencies(monkeypatch):
    """The dependencies module with numpy 1.26.4 installed and the profile folder given."""
    from slope_change_provider import dependencies

    monkeypatch.setattr(dependencies, "numpy_version", lambda: "1.26.4")
    monkeypatch.setattr(dependencies, "packages_folder", lambda: "/profile/python/packages")
    return dependencies


def test_windows_command_is_for_the_osgeo4w_shell(dependencies, monkeypatch):
    monkeypatch.setattr(platform, "system", lambda: "Windows")
    monkeypatch.setattr(dependencies, "packages_folder", lambda: r"C:\Users\A B\QGIS\packages")
    hint = dependencies.install_hint(["laspy==2.6.1", "numba==0.61.2"])
    assert "OSGeo4W Shell" in hint
    assert (
        'python -m pip install --target "C:\\Users\\A B\\QGIS\\packages" numpy==1.26.4 '
        "laspy==2.6.1 numba==0.61.2"
    ) in hint


def test_macos_command_runs_the_python_inside_the_qgis_app(dependencies, monkeypatch):
    monkeypatch.setattr(platform, "system", lambda: "Darwin")
    monkeypatch.setattr(sys, "executable", "/Applications/QGIS-LTR.app/Contents/MacOS/QGIS")
    command = dependencies.install_command(["lazrs==0.7.0"])
    assert command.startswith("/Applications/QGIS-LTR.app/Contents/MacOS/bin/python3 -m pip ")
    assert command.endswith("--target /profile/python/packages numpy==1.26.4 lazrs==0.7.0")


def test_linux_command_runs_the_python_of_qgis_version(dependencies, monkeypatch):
    monkeypatch.setattr(platform, "system", lambda: "Linux")
    command = shlex.split(dependencies.install_command(["numba==0.61.2"]))
    assert os.path.basename(command[0]) == f"python{sys.version_info[0]}.{sys.version_info[1]}"
    assert "--user" not in command and "--break-system-packages" not in command


def test_numpy_is_pinned_and_numba_follows_it(dependencies):
    requirements = dependencies.install_requirements
    assert requirements(["numba==0.61.2"], "1.24.2") == ["numpy==1.24.2", "numba==0.61.2"]
    assert requirements(["numba==0.61.2"], "2.2.6") == ["numpy==2.2.6", "numba==0.61.2"]
    # a numpy outside numba 0.61.2's range: pip finds the numba that suits it, numpy stays
    assert requirements(["numba==0.61.2"], "1.21.5") == ["numpy==1.21.5", "numba"]
    assert requirements(["numba==0.61.2"], "2.3.0") == ["numpy==2.3.0", "numba"]
    assert requirements(["numpy", "laspy==2.6.1"], None) == ["numpy>=1.24,<2.3", "laspy==2.6.1"]


#: run by QGIS's own Python in a fresh profile: the desktop start-up with a real message bar
#: (no main window: ``iface`` gives only the bar), the notice's Install button clicked, the
#: install task awaited, then an algorithm run in the same session
NOTICE_SCRIPT = """
import json, os, sys, time
from qgis.core import QgsApplication, QgsTask
app = QgsApplication([], True)
QgsApplication.initQgis()
sys.path.append("/usr/share/qgis/python/plugins")
from processing.core.Processing import Processing
Processing.initialize()
import processing
from qgis.gui import QgsMessageBar
from qgis.PyQt.QtWidgets import QPushButton

class Iface:
    bar = QgsMessageBar()
    def messageBar(self):
        return self.bar

sys.path.insert(0, sys.argv[1])
import slope_change
iface = Iface()
plugin = slope_change.classFactory(iface)
plugin.initGui()
report = {"profile": QgsApplication.qgisSettingsDirPath()}
report["notices"] = [item.text() for item in iface.bar.items()]
buttons = [b for item in iface.bar.items() for b in item.findChildren(QPushButton) if b.text()]
report["buttons"] = [button.text() for button in buttons]
buttons[0].click()
done = (QgsTask.Complete, QgsTask.Terminated)
def shown():
    return [item.text() for item in iface.bar.items()]
while plugin.task.status() not in done or shown() in ([], report["notices"]):
    app.processEvents()
    time.sleep(0.05)
report["after"] = shown()
result = processing.run("slopechange:morphometry", {
    "INPUT": sys.argv[2], "CUBE_HALF_SIDE": 3, "OUTPUT": sys.argv[3]})
report["points"] = result["POINTS"]
print("REPORT" + json.dumps(report))
"""


#: packages that come with QGIS (Debian: python3-numpy, python3-scipy), not from PyPI
QGIS_HAS = ("numpy", "scipy")


@pytest.fixture(scope="module")
def local_wheels(tmp_path_factory):
    """The wheels the installer needs, downloaded once into a folder of this session."""
    from slope_change_provider import dependencies

    folder = tmp_path_factory.mktemp("wheels")
    python = f"/usr/bin/python{sys.version_info.major}.{sys.version_info.minor}"
    numpy = subprocess.run(
        [python, "-c", "import numpy; print(numpy.__version__)"], capture_output=True, text=True
    ).stdout.strip()
    from_pypi = [req for name, req in dependencies.REQUIRED.items() if name not in QGIS_HAS]
    wanted = dependencies.install_requirements(from_pypi, numpy)
    downloaded = subprocess.run(
        [python, "-m", "pip", "download", "-q", "--dest", str(folder), *wanted],
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert downloaded.returncode == 0, downloaded.stderr
    return folder


@pytest.mark.skipif(not _debian_with_pip(), reason="needs Debian/Ubuntu and python3-pip")
def test_fresh_profile_gets_the_notice_and_its_install_button_makes_the_algorithms_run(
    plugin_zip, local_wheels, tmp_path_factory, tmp_path
):
    """QGIS's own Python without laspy, lazrs and numba: the start-up notice names them; its
    Install button installs them from a local wheel folder (no index) in a background task,
    and Morphometry then runs in the same session, without restarting QGIS."""
    config = tmp_path_factory.mktemp("profile_for_the_notice")
    env = _fresh_profile(plugin_zip, config)
    env.pop("PYTHONPATH", None)  # QGIS's Python alone
    env.update(PIP_NO_INDEX="1", PIP_FIND_LINKS=str(local_wheels))
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    plugins = config / "profiles" / "default" / "python" / "plugins"
    script = tmp_path / "notice.py"
    script.write_text(NOTICE_SCRIPT, encoding="utf-8")
    python = f"/usr/bin/python{sys.version_info.major}.{sys.version_info.minor}"
    output = tmp_path / "m.copc.laz"
    completed = subprocess.run(
        [python, str(script), str(plugins), SAMPLE, str(output)],
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    lines = [line for line in completed.stdout.splitlines() if line.startswith("REPORT")]
    assert completed.returncode == 0 and lines, completed.stdout[-3000:] + completed.stderr[-3000:]
    report = json.loads(lines[0][len("REPORT") :])
    assert report["profile"].startswith(str(config))
    assert len(report["notices"]) == 1
    assert all(name in report["notices"][0] for name in ("laspy", "lazrs", "numba"))
    assert report["buttons"] == ["Install"]
    assert report["after"] == ["The packages are installed: the algorithms run now."]
    assert report["points"] == 35318 and output.stat().st_size > 100_000
    folder = config / "profiles" / "default" / "python" / "slope_change_packages"
    assert (folder / "numba").is_dir() and (folder / "laspy").is_dir()

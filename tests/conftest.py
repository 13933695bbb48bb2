"""Test set-up: the plugin as an installed QGIS plugin, a real QGIS 3.40 and qgis_process.

The repository root is the plugin folder; ``build/slope_change`` links to it so that the
plugin is imported under its installed name (``slope_change``) by both ``processing.run`` and
``qgis_process``. Engine tests import ``slope_change_provider`` directly and need no QGIS.
"""

import json
import os
import subprocess
import sys
import sysconfig

import pytest
from locations import BUILD, PLUGIN_NAME, REPO

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")


def _link_plugin():
    os.makedirs(BUILD, exist_ok=True)
    link = os.path.join(BUILD, PLUGIN_NAME)
    if not os.path.islink(link):
        os.symlink(os.path.relpath(REPO, BUILD), link)


_link_plugin()
for path in (REPO, BUILD, "/usr/share/qgis/python/plugins"):
    if path not in sys.path:
        sys.path.insert(0 if path != "/usr/share/qgis/python/plugins" else len(sys.path), path)


@pytest.fixture(scope="session")
def qgis_app():
    """A headless QGIS application with Processing and the Slope Change provider."""
    from qgis.testing import start_app

    app = start_app()
    from processing.core.Processing import Processing

    Processing.initialize()
    import slope_change

    plugin = slope_change.classFactory(None)
    plugin.initProcessing()
    yield app
    plugin.unload()


@pytest.fixture(scope="session")
def qgis_process_env(tmp_path_factory):
    """Environment for ``qgis_process`` with the plugin enabled in a throw-away profile."""
    env = dict(os.environ)
    env["QT_QPA_PLATFORM"] = "offscreen"
    env["QGIS_PLUGINPATH"] = BUILD
    env["QGIS_CUSTOM_CONFIG_PATH"] = str(tmp_path_factory.mktemp("qgis_profile"))
    # qgis_process embeds the system Python: give it this venv's packages (laspy, numba...).
    site_packages = sysconfig.get_paths()["purelib"]
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [site_packages, env.get("PYTHONPATH")]))
    subprocess.run(
        ["qgis_process", "plugins", "enable", PLUGIN_NAME],
        env=env,
        check=True,
        capture_output=True,
    )
    return env


@pytest.fixture(scope="session")
def qgis_process(qgis_process_env):
    """Run ``qgis_process --json run ALG -- KEY=VALUE...``; returns (exit code, json, stderr).
    A list value repeats its key (``EPOCHS=a EPOCHS=b``), as qgis_process builds lists."""

    def run(algorithm, **parameters):
        arguments = []
        for key, value in parameters.items():
            values = value if isinstance(value, (list, tuple)) else [value]
            arguments += [f"{key}={item}" for item in values]
        completed = subprocess.run(
            ["qgis_process", "--json", "run", algorithm, "--", *arguments],
            env=qgis_process_env,
            capture_output=True,
            text=True,
            timeout=900,
        )
        try:
            result = json.loads(completed.stdout)
        except json.JSONDecodeError:
            result = None
        return completed.returncode, result, completed.stderr

    return run


@pytest.fixture
def feedback_recorder(qgis_app):
    """A factory of Processing feedbacks that keep the run's warnings and debug messages."""
    from qgis.core import QgsProcessingFeedback

    class Recorder(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.warnings = []
            self.debug = []

        def pushWarning(self, text):
            self.warnings.append(text)
            super().pushWarning(text)

        def pushDebugInfo(self, text):
            self.debug.append(text)

    return Recorder


@pytest.fixture(scope="session")
def scar_surveys():
    """Two clouds in metres without CRS (no QGIS): a tilted plane (z rising 0.1 m per m
    eastwards, 1 cm noise) and a later survey 0.08 m higher everywhere (a registration
    offset) and 0.5 m lower on a 6 m × 6 m scar centred 10 m from the corner on each axis;
    and two 5 m stable squares away from the scar, named "east" and "west"."""
    import numpy as np

    from slopechange.io import PointCloud
    from slopechange.workflow import StableAreas

    corner = np.array([500000.0, 4600000.0, 300.0])

    def ground(seed, n=5000, size=24.0):
        rng = np.random.default_rng(seed)
        x, y = rng.uniform(0.0, size, (2, n))
        return np.column_stack([x, y, 0.1 * x + rng.normal(0.0, 0.01, n)])

    def square(x0, y0, side=5.0):
        ring = np.array([(x0, y0), (x0 + side, y0), (x0 + side, y0 + side), (x0, y0 + side)])
        return [ring + corner[:2]]

    reference, later = ground(1), ground(2)
    later[np.all(np.abs(later[:, :2] - 10.0) < 3.0, axis=1), 2] -= 0.5
    later[:, 2] += 0.08
    areas = StableAreas([square(17.0, 1.0), square(1.0, 17.0)], [0, 1], ["east", "west"])
    return (
        PointCloud(reference + corner, {}, None, {}, "reference"),
        PointCloud(later + corner, {}, None, {}, "later"),
        areas,
    )

"""The QGIS desktop under Xvfb: scripts/desktop_screenshots.sh runs the sample job and takes
screenshots of the toolbox, every algorithm dialog and the styled result on the map."""

import os
import shutil
import subprocess

import numpy as np
import pytest
from paths import REPO

SCRIPT = os.path.join(REPO, "scripts", "desktop_screenshots.sh")
ALGORITHMS = ("morphometry", "normaldistance", "levelofdetection", "clusterzones")

pytestmark = pytest.mark.skipif(
    not (shutil.which("xvfb-run") and shutil.which("qgis")),
    reason="needs xvfb-run and the QGIS desktop",
)


@pytest.fixture(scope="module")
def screenshots(tmp_path_factory):
    """Run the screenshot script into temporary folders; returns (screenshots, output)."""
    shots = tmp_path_factory.mktemp("screenshots")
    output = tmp_path_factory.mktemp("desktop_output")
    completed = subprocess.run(
        ["bash", SCRIPT, str(shots), str(output)],
        capture_output=True,
        text=True,
        timeout=400,
    )
    assert completed.returncode == 0, completed.stdout + completed.stderr
    return shots, output


def _pixels(path):
    """The PNG at ``path`` as an (height, width) array of 0xRRGGBB values."""
    from qgis.PyQt.QtGui import QImage

    image = QImage(str(path))
    assert not image.isNull(), path
    image = image.convertToFormat(QImage.Format.Format_RGB32)
    bits = image.constBits()
    bits.setsize(image.sizeInBytes())
    rows = np.frombuffer(bits, dtype=np.uint32).reshape(image.height(), -1)
    return rows[:, : image.width()] & 0xFFFFFF


def _check(path, size=None):
    """A readable PNG of ``size`` with real content (many colours); returns its pixels."""
    pixels = _pixels(path)
    if size:
        assert pixels.shape == (size[1], size[0]), path
    assert len(np.unique(pixels)) > 200, f"{path} is almost a single colour"
    return pixels


def test_the_log_ends_without_error_and_the_sample_job_ran(screenshots):
    _, output = screenshots
    log = (output / "desktop_screenshots.log").read_text(encoding="utf-8")
    assert "ERROR" not in log, log
    assert log.splitlines()[-1] == "done"
    for name in ("distance_2021_2022.copc.laz", "zones_2021_2022.gpkg"):
        assert (output / name).stat().st_size > 10_000


def test_main_window_and_every_dialog_are_captured(screenshots, qgis_app):
    shots, _ = screenshots
    _check(shots / "toolbox.png", (1600, 1000))
    _check(shots / "map_window.png", (1600, 1000))
    dialogs = sorted(shots.glob("dialog_*.png"))
    assert {f"dialog_{name}.png" for name in ALGORITHMS} <= {path.name for path in dialogs}
    for path in dialogs:
        _check(path, (1100, 800))
        assert path.stat().st_size < 400_000, path


def test_the_map_shows_the_scar_in_blue_and_the_bulge_in_red(screenshots, qgis_app):
    shots, _ = screenshots
    pixels = _check(shots / "map.png")
    assert 500 <= pixels.shape[1] <= 1000
    red, green, blue = (pixels >> 16) & 0xFF, (pixels >> 8) & 0xFF, pixels & 0xFF
    scar = (blue > 120) & (red < 80) & (green < 100)
    bulge = (red > 120) & (green < 60) & (blue < 60)
    stable = (green > 120) & (red < 100) & (blue < 100)
    # the scar zone (about 1180 m²) and the bulge zone (about 710 m²) at ~1.2 m per pixel
    assert scar.sum() > 2000
    assert bulge.sum() > 1000
    assert stable.sum() > 10 * scar.sum()
    assert (shots / "map.png").stat().st_size < 400_000

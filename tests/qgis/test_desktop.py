"""The QGIS desktop under Xvfb: scripts/desktop_screenshots.sh runs the sample job and takes
screenshots of the toolbox, every algorithm dialog and the styled result on the map; then it
runs every algorithm twice from its dialog in the same session, outputs loaded on completion
(the second run of a session once failed: QGIS had deleted the styler the first run used)."""

import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest
from locations import REPO

SCRIPT = os.path.join(REPO, "scripts", "desktop_screenshots.sh")
ALGORITHMS = ("morphometry", "normaldistance", "levelofdetection", "clusterzones")
#: the styles (renderer type, ramp attribute) of resources/styles that each algorithm's
#: loaded outputs must carry; a table has no renderer
STYLES = {
    "slopechange:morphometry": [("ramp", "slope")],
    "slopechange:normaldistance": [("ramp", "avg_distance")],
    "slopechange:levelofdetection": [("ramp", "avg_distance")],
    "slopechange:clusterzones": [("RuleRenderer", None)],
    "slopechange:changeseries": [("RuleRenderer", None), (None, None)],
    "slopechange:workflow": [("RuleRenderer", None), ("ramp", "avg_distance"), ("ramp", "slope")],
}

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
    # 3: every step passed, then QGIS crashed while exiting (test_qgis_exits_cleanly)
    assert completed.returncode in (0, 3), completed.stdout + completed.stderr
    (output / "exit_status").write_text(str(completed.returncode))
    return shots, output


@pytest.mark.xfail(
    reason="QGIS 3.40 at times dies (SIGSEGV in a pooled thread's QThread::finished) while "
    "exiting after algorithms ran in background tasks; every check has passed by then",
    strict=False,
)
def test_qgis_exits_cleanly(screenshots):
    _, output = screenshots
    assert (output / "exit_status").read_text() == "0", (output / "qgis.out").read_text()[-500:]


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


@pytest.fixture(scope="module")
def second_runs(screenshots):
    """The runs of every algorithm, twice each in one session (second_runs/runs.json)."""
    _, output = screenshots
    return output / "second_runs", json.loads((output / "second_runs" / "runs.json").read_text())


def test_every_algorithm_runs_twice_from_its_dialog_in_one_session(second_runs):
    folder, runs = second_runs
    assert [(run["algorithm"], run["run"]) for run in runs] == [
        (algorithm, number) for algorithm in STYLES for number in (1, 2)
    ]
    for run in runs:
        name = f"{run['algorithm']} run {run['run']}"
        log = open(run["log"], encoding="utf-8").read()
        assert run["ok"], f"{name} failed: {run['refused']}\n{log}"
        assert "Execution completed" in log and "Unexpected error" not in log, log
        assert len(run["reports"]) == (4 if run["algorithm"] == "slopechange:workflow" else 1)
        for path in run["reports"]:
            with open(path, encoding="utf-8") as report:
                assert "</html>" in report.read().lower(), f"{name}: no report {path}"


def test_every_loaded_output_carries_its_style_in_both_runs(second_runs):
    _, runs = second_runs
    for run in runs:
        styles = [(layer["renderer"], layer.get("attribute")) for layer in run["layers"]]
        expected = STYLES[run["algorithm"]]
        assert sorted(styles, key=str) == expected, f"{run['algorithm']} run {run['run']}"
        # each run loads its own files, not the first run's again
        for layer in run["layers"]:
            assert f"_{run['run']}" in os.path.basename(layer["source"].split("|")[0]), layer


#: what the map of each second run must show, in pixels of each hue (at least): the scar
#: (blue) and the bulge (red) in the change styles on unchanged ground (green; grey within
#: the LoD, once Level of Detection knows it); steep slopes in red and gentle ones in green
#: for Morphometry
SECOND_RUN_MAPS = {
    "morphometry": {"red": 5000, "green": 2000},
    "normaldistance": {"blue": 1000, "red": 500, "green": 50_000},
    "levelofdetection": {"blue": 1000, "red": 500, "grey": 50_000, "green": 0},
    "clusterzones": {"blue": 3000, "red": 2000},
    "changeseries": {"blue": 3000, "red": 3000},
    "workflow": {"blue": 1000, "red": 500, "green": 50_000},
}


def test_the_map_of_each_second_run_shows_the_styled_result(second_runs, qgis_app):
    folder, _ = second_runs
    for name, least in SECOND_RUN_MAPS.items():
        pixels = _check(folder / f"{name}.png").astype(int)
        red, green, blue = (pixels >> 16) & 0xFF, (pixels >> 8) & 0xFF, pixels & 0xFF
        hues = {
            "blue": (blue > red + 40) & (blue > green),
            "red": (red > blue + 40) & (red > green + 40),
            "green": (green > red + 40) & (green > blue + 40),
            "grey": (abs(red - green) < 12) & (abs(green - blue) < 12) & (red > 150) & (red < 230),
        }
        counts = {hue: int(hues[hue].sum()) for hue in least}
        assert all(counts[hue] >= least[hue] for hue in least), (name, counts)
        if "grey" in least:  # no green left: the whole LoD band is grey
            assert counts["green"] < 0.01 * counts["grey"], (name, counts)


def test_the_3d_view_of_the_sample_outputs_is_not_empty(screenshots, qgis_app):
    from qgis.PyQt.QtGui import QImage

    shots, output = screenshots
    log = (output / "desktop_screenshots.log").read_text(encoding="utf-8")
    drawn, total = map(int, re.search(r"3d view: (\d+) of (\d+) pixels drawn", log).groups())
    assert drawn > 0.05 * total, log  # the clouds and zones, not the bare background
    image = QImage(str(shots / "map_3d.png"))
    assert not image.isNull() and image.width() > 300


@pytest.mark.skipif(
    not shutil.which("chromium") and not os.environ.get("CI"),
    reason="needs headless Chromium (installed by install.sh --test)",
)
def test_a_report_prints_on_a4_pages(screenshots, qgis_app):
    from qgis.PyQt.QtGui import QImage

    shots, output = screenshots
    info = subprocess.run(
        ["pdfinfo", str(output / "report.pdf")], capture_output=True, text=True, check=True
    ).stdout
    # A4 is 595 × 842 pt
    width, height = map(float, re.search(r"Page size:\s+([\d.]+) x ([\d.]+) pts", info).groups())
    assert (round(width), round(height)) == (595, 842)
    for page in (1, 2):
        image = QImage(str(shots / f"report_a4_page{page}.png"))
        assert image.width() == round(595 / 72 * 60) and image.height() == round(842 / 72 * 60)

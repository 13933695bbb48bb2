"""Tests of the HTML report writer (no QGIS needed)."""

from __future__ import annotations

import datetime
import math
import os
import re
import shutil
import subprocess
from html.parser import HTMLParser

import numpy as np
import pytest

from slopechange import report
from slopechange.io import atomic
from slopechange.report import Report

_VOID = {"meta", "br", "hr", "img", "input", "link"}
_SVG_LEAVES = {"line", "rect", "circle", "polyline", "path"}


class _Checker(HTMLParser):
    """Records tags, checks that every opened element is closed in order."""

    def __init__(self) -> None:
        super().__init__()
        self.stack: list[str] = []
        self.errors: list[str] = []
        self.tags: list[tuple[str, dict]] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))
        if tag not in _VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_endtag(self, tag):
        if tag in _VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"unexpected </{tag}>, open: {self.stack[-3:]}")
        else:
            self.stack.pop()

    def handle_data(self, data):
        self.text.append(data)


def _parse(text: str) -> _Checker:
    checker = _Checker()
    checker.feed(text)
    checker.close()
    assert not checker.errors, checker.errors
    assert not checker.stack, checker.stack
    return checker


def _bars(checker: _Checker) -> list[int]:
    return [int(a["data-count"]) for t, a in checker.tags if t == "rect" and "data-count" in a]


def _full_report() -> Report:
    rng = np.random.default_rng(1)
    dist = rng.normal(0.0, 0.13, 5000)
    dist[:7] = np.nan
    rep = Report("Normal Distance", "2021 → 2022")
    rep.add_heading("Parameters")
    rep.add_parameters({"R (m)": 3.0, "r (m)": 2.0, "reference": "mountain_2021.laz"})
    rep.add_summary_table({"avg_distance": dist, "slope": rng.uniform(0, 90, 5000)}, {"slope": "°"})
    rep.add_histogram("avg_distance", dist, "m", lines={"mean": 0.0, "+σ": 0.13, "−σ": -0.13})
    rep.add_table(["zone", "area (m²)"], [[1, 1234.5], [2, 12.25]], caption="Zones")
    rep.add_bar_chart(["zone 1", "zone 2"], [1234.5, 12.25], "m²", colors=["#08519c", "#cb181d"])
    dates = [datetime.date(2021, 6, 1), datetime.date(2022, 6, 1), datetime.date(2023, 6, 1)]
    rep.add_line_chart({"scar": (dates, [0, 1500.0, 1800.0])}, "survey", "area (m²)")
    return rep


def test_write_produces_valid_html(tmp_path):
    path = tmp_path / "report.html"
    _full_report().write(str(path))
    text = path.read_text(encoding="utf-8")
    assert text.startswith("<!DOCTYPE html>")
    checker = _parse(text)
    names = [t for t, _ in checker.tags]
    assert names.count("svg") == 3
    tables = [a for t, a in checker.tags if t == "table"]
    assert len([a for a in tables if a.get("class") != "print-part"]) == 3
    assert "polyline" in names and "circle" in names
    assert os.listdir(tmp_path) == ["report.html"]


def test_histogram_counts_match_numpy():
    values = np.random.default_rng(7).normal(2.0, 3.0, 1234)
    values[::100] = np.nan
    rep = Report("h")
    rep.add_histogram("x", values, "m", bins=17, diverging=True)
    checker = _parse(rep.html())
    expected, _ = np.histogram(values[np.isfinite(values)], bins=17)
    assert _bars(checker) == expected.tolist()
    text = "".join(checker.text)
    assert "13 no-data values ignored" in text
    fills = {a["fill"] for t, a in checker.tags if t == "rect" and "data-count" in a}
    assert len(fills) > 5  # a colour ramp, not one colour


def test_histogram_marker_lines_are_labelled():
    rep = Report("h")
    rep.add_histogram("d", np.linspace(-1, 1, 101), "m", lines={"mean": 0.0, "LoD": 1.5})
    checker = _parse(rep.html())
    markers = [a for t, a in checker.tags if t == "line" and a.get("class") == "marker"]
    assert len(markers) == 2
    text = "".join(checker.text)
    assert "mean = 0" in text and "LoD = 1.5\u00a0m" in text
    # the line outside the data stays inside the plot area
    assert all(float(m["x1"]) <= 680 for m in markers)


@pytest.mark.parametrize("values", [np.array([]), np.full(10, np.nan)])
def test_empty_or_all_nan_gives_a_sentence(values):
    rep = Report("h")
    rep.add_histogram("d", values)
    rep.add_summary_table({"d": values})
    rep.add_bar_chart([], [])
    rep.add_line_chart({"s": ([], [])}, "x", "y")
    checker = _parse(rep.html())
    assert "svg" not in [t for t, _ in checker.tags]
    assert "No values of d to plot" in "".join(checker.text)


def test_constant_values_and_numbers():
    rep = Report("h")
    rep.add_histogram("c", np.full(5, 3.0), bins=4)
    assert _bars(_parse(rep.html())) == np.histogram(np.full(5, 3.0), bins=4)[0].tolist()
    fmt = report.format_number
    assert fmt(0.123456, "m") == "0.1235\u00a0m"
    assert fmt(-0.5) == "−0.5"
    assert fmt(3689160.4) == "3\u2009689\u2009160"
    assert fmt(12345) == "12\u2009345"
    assert fmt(float("nan")) == "—"
    assert fmt(2e-5) == "2.000e−05"


def test_text_is_escaped():
    evil = '<script>alert("x")</script> & co'
    rep = Report(evil, evil)
    rep.add_heading(evil)
    rep.add_paragraph(evil)
    rep.add_parameters({evil: evil})
    rep.add_table([evil], [[evil]], caption=evil)
    rep.add_histogram(evil, np.arange(10.0), unit=evil, lines={evil: 3.0})
    rep.add_bar_chart([evil], [1.0], unit=evil, colors=['red"/><script>'], caption=evil)
    rep.add_line_chart({evil: ([1, 2], [3, 4])}, evil, evil, caption=evil)
    text = rep.html()
    assert "<script>" not in text
    assert "&lt;script&gt;" in text
    _parse(text)


def test_line_chart_with_dates_labels_the_dates():
    rep = Report("t")
    dates = [datetime.date(2022, 6, 1), datetime.date(2023, 6, 1)]
    rep.add_line_chart({"a": (dates, [1.0, np.nan]), "b": (dates, [2.0, 3.0])}, "date", "m²")
    text = "".join(_parse(rep.html()).text)
    assert "2022-06-01" in text and "2023-06-01" in text


def test_nice_ticks():
    assert report.nice_ticks(0, 10, 6) == [0, 2, 4, 6, 8, 10]
    ticks = report.nice_ticks(-0.37, 0.41)
    assert ticks[0] >= -0.37 and ticks[-1] <= 0.41 and 0.0 in ticks


def test_atomic_write_leaves_no_temp_on_error(tmp_path, monkeypatch):
    path = tmp_path / "r.html"
    path.write_text("old")

    def broken(self):
        raise RuntimeError("boom")

    monkeypatch.setattr(Report, "html", broken)
    with pytest.raises(RuntimeError):
        Report("x").write(str(path))
    assert os.listdir(tmp_path) == ["r.html"]
    assert path.read_text() == "old"


def test_atomic_write_replace_failure(tmp_path, monkeypatch):
    def fail(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(atomic.os, "replace", fail)
    with pytest.raises(OSError):
        Report("x").write(str(tmp_path / "r.html"))
    assert os.listdir(tmp_path) == []


def test_svg_coordinates_are_numbers():
    text = _full_report().html()
    for value in re.findall(r' (?:x|y|width|height)="([^"]*)"', text):
        assert float(value) == float(value)  # no nan


def test_no_data_cells_show_a_dash():
    report = Report("t")
    report.add_summary_table({"a": np.full(4, np.nan, dtype=np.float32)}, {"a": "m"})
    report.add_table(["x"], [[None]])
    text = report.html()
    assert "None" not in text and text.count("<td>—</td>") >= 10


def _tables(checker: _Checker) -> list[dict]:
    return [a for t, a in checker.tags if t == "table"]


@pytest.mark.parametrize(
    ("directions", "mean", "length"),
    [
        ([350.0, 10.0], 0.0, math.cos(math.radians(10.0))),
        ([80.0, 100.0, 90.0], 90.0, (1 + 2 * math.cos(math.radians(10.0))) / 3),
        ([170.0, 190.0], 180.0, math.cos(math.radians(10.0))),
        ([260.0, 280.0], 270.0, math.cos(math.radians(10.0))),
    ],
)
def test_circular_statistics_known_answers(directions, mean, length):
    stats = report.circular_statistics(np.array(directions + [np.nan]))
    assert (
        min(abs(stats["mean_direction"] - mean), 360 - abs(stats["mean_direction"] - mean)) < 1e-9
    )
    assert stats["resultant_length"] == pytest.approx(length, abs=1e-12)
    expected_std = math.degrees(math.sqrt(-2 * math.log(length)))
    assert stats["circular_std"] == pytest.approx(expected_std, abs=1e-9)


def test_circular_statistics_of_von_mises_sample():
    rng = np.random.default_rng(3)
    sample = np.degrees(rng.vonmises(math.radians(300.0), 4.0, 200_000)) % 360
    stats = report.circular_statistics(sample)
    assert abs(stats["mean_direction"] - 300.0) < 0.5
    # R̄ of a von Mises with κ = 4 is I1(4)/I0(4) = 0.8635
    assert stats["resultant_length"] == pytest.approx(0.8635, abs=0.003)


def test_circular_statistics_of_opposite_directions_has_no_mean():
    stats = report.circular_statistics(np.array([0.0, 180.0]))
    assert math.isnan(stats["mean_direction"]) and stats["resultant_length"] == 0.0


def test_rose_petals_count_every_direction_and_point_the_mean():
    rng = np.random.default_rng(5)
    values = np.concatenate([rng.normal(355, 8, 900) % 360, [np.nan] * 7])
    rep = Report("r")
    rep.add_rose("azimuth", values, bins=36)
    checker = _parse(rep.html())
    petals = [a for t, a in checker.tags if t == "path" and a.get("class") == "petal"]
    expected, _ = np.histogram(values[np.isfinite(values)] % 360, bins=36, range=(0, 360))
    assert sum(int(a["data-count"]) for a in petals) == 900 == expected.sum()
    (arrow,) = [a for t, a in checker.tags if t == "line" and a.get("class") == "mean-direction"]
    # the mean (≈ 355°, just west of north) points up and a little left of the centre
    assert float(arrow["y2"]) < 210 - 100 and 190 < float(arrow["x2"]) < 210
    text = "".join(checker.text)
    assert "7 no-data values ignored" in text and "mean resultant length" in text


def test_log_histogram_shows_the_tails():
    rng = np.random.default_rng(9)
    values = np.concatenate([rng.normal(0, 0.02, 100_000), np.full(3, 0.5)])
    rep = Report("h")
    rep.add_histogram("distance", values, "m", bins=50, log_counts=True)
    checker = _parse(rep.html())
    bars = [a for t, a in checker.tags if t == "rect" and "data-count" in a]
    tail = [a for a in bars if a["data-count"] == "3"]
    peak = max(bars, key=lambda a: int(a["data-count"]))
    # on a log axis 3 points are a visible fraction of the peak's height (linear: 0.01 %)
    assert float(tail[0]["height"]) > 0.05 * float(peak["height"])
    assert "Frequency (log scale)" in "".join(checker.text)


def test_zone_map_draws_each_zone_with_scale_bar_and_crs():
    square = np.array([[0, 0], [10, 0], [10, 10], [0, 10]], dtype=float) + 500_000
    zones = [
        {"ring": square, "sign": -1, "area_m2": 100.0, "zone_id": 1},
        {"ring": square + [40, 0], "sign": 1, "area_m2": 25.0, "zone_id": 2},
    ]
    rep = Report("z")
    rep.add_zone_map(zones, crs_name="EPSG:32632")
    checker = _parse(rep.html())
    polygons = [a for t, a in checker.tags if t == "polygon"]
    assert [a["data-zone"] for a in polygons] == ["1", "2"]
    assert polygons[0]["fill"] != polygons[1]["fill"]
    (bar,) = [a for t, a in checker.tags if t == "rect" and a.get("class") == "scale-bar"]
    # 50 m across 600 px: 12 px per metre, the bar is a round length (10 m)
    assert float(bar["data-length"]) == 10.0
    assert float(bar["width"]) == pytest.approx(120.0)
    xs = [float(p.split(",")[0]) for p in polygons[1]["points"].split()]
    assert min(xs) == pytest.approx(40 + 40 * 12) and max(xs) == pytest.approx(640)
    assert "EPSG:32632" in "".join(checker.text)


def test_wide_tables_print_in_parts_that_keep_every_column():
    headers = ["zone"] + [f"c{i}" for i in range(20)]
    rows = [[f"z{r}"] + list(range(20)) for r in range(3)]
    rep = Report("t")
    rep.add_table(headers, rows, caption="zones")
    checker = _parse(rep.html())
    classes = [a.get("class") for a in _tables(checker)]
    assert classes[0] == "wide" and set(classes[1:]) == {"print-part"}
    assert all(len(h) <= report.PRINT_COLUMNS for h in _header_rows(rep.html())[1:])
    printed = {h for header in _header_rows(rep.html())[1:] for h in header}
    assert printed == set(headers)
    assert "@media print" in rep.html() and "size:A4" in rep.html()


@pytest.mark.skipif(
    not (shutil.which("chromium") and shutil.which("pdftotext")) and not os.environ.get("CI"),
    reason="needs headless Chromium and poppler's pdftotext (installed by install.sh --test)",
)
def test_a_printed_wide_table_shows_every_column_on_a4(tmp_path):
    headers = ["zone"] + [f"column{i:02d}" for i in range(20)]
    rep = Report("t")
    rep.add_table(headers, [[f"z{r}"] + list(range(20)) for r in range(3)], caption="zones")
    rep.write(str(tmp_path / "wide.html"))
    pdf = tmp_path / "wide.pdf"
    subprocess.run(
        [
            "chromium",
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-pdf-header-footer",
            f"--print-to-pdf={pdf}",
            (tmp_path / "wide.html").as_uri(),
        ],
        capture_output=True,
        timeout=120,
        check=True,
    )
    text = subprocess.run(
        ["pdftotext", "-layout", str(pdf), "-"], capture_output=True, text=True, check=True
    ).stdout
    for header in headers:  # the parts are printed, the whole (too wide) table is not
        assert header in text
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True).stdout
    assert "(A4)" in info
    assert max(len(line) for line in text.splitlines()) < 160  # nothing cut off the page


def test_sections_after_the_first_start_a_new_printed_page():
    rep = Report("t")
    rep.add_heading("one")
    rep.add_heading("two")
    html_text = rep.html()
    assert '<h2 class="first">one</h2>' in html_text and "<h2>two</h2>" in html_text


def _header_rows(html_text: str) -> list[list[str]]:
    return [
        re.findall(r"<th[^>]*>(.*?)</th>", head)
        for head in re.findall(r"<thead>(.*?)</thead>", html_text)
    ]

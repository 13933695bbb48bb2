"""Tests of the HTML report writer (no QGIS needed)."""

from __future__ import annotations

import datetime
import os
import re
from html.parser import HTMLParser

import numpy as np
import pytest

from slope_change_provider import atomic, report
from slope_change_provider.report import Report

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
    assert names.count("table") == 3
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

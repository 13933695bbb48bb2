"""Self-contained HTML reports with hand-written inline SVG charts (no QGIS, no matplotlib).

A :class:`Report` collects headings, paragraphs, tables and charts and writes one HTML file
that any browser opens without network access: the styles are inline and every chart is an
``<svg>`` element. All text is escaped; numbers are shown with 4 significant digits.
"""

from __future__ import annotations

import datetime
import html
import math
from typing import Iterable, Sequence

import numpy as np

from .i18n import language, tr
from .io.atomic import atomic_destination

_BLUE = (33, 102, 172)
_GREEN = (26, 152, 80)
_RED = (202, 0, 32)
_PLAIN = "#4a7ab5"
_PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"]
_MARKER_COLOURS = ["#c00000", "#202020", "#7030a0", "#e07000", "#008080"]

_CSS = """
body{font-family:Helvetica,Arial,sans-serif;margin:2em auto;max-width:60em;color:#222;
line-height:1.4;padding:0 1em}
h1{margin-bottom:0.1em}p.subtitle{color:#555;margin-top:0}
h2{border-bottom:1px solid #ccc;padding-bottom:0.2em;margin-top:1.6em}
table{border-collapse:collapse;margin:0.8em 0;font-size:0.9em;display:block;overflow-x:auto}
th,td{border:1px solid #ccc;padding:0.25em 0.6em;text-align:right;white-space:nowrap}
th{background:#f0f0f0}td.text,th.text{text-align:left}
figure{margin:1em 0}figcaption,caption{color:#555;font-size:0.9em;caption-side:bottom;
text-align:left;padding-top:0.3em}
svg text{font-family:Helvetica,Arial,sans-serif;font-size:11px;fill:#222}
footer{margin-top:3em;color:#888;font-size:0.8em}
svg{max-width:100%;height:auto}
table.print-part{display:none}
@media print{@page{size:A4;margin:14mm 12mm}
body{margin:0;max-width:none;padding:0;font-size:10pt}
h2{page-break-before:always;break-before:page}h2.first{page-break-before:avoid;break-before:auto}
table{display:table;width:100%;table-layout:auto;font-size:8pt;overflow:visible}
th,td{white-space:normal;overflow-wrap:anywhere;padding:0.15em 0.3em}
figure,tr{page-break-inside:avoid;break-inside:avoid}thead{display:table-header-group}
table.print-part{display:table}table.wide{display:none}
h2{page-break-after:avoid;break-after:avoid}}
"""

#: tables wider than this many columns are printed in parts of this many columns (the first,
#: naming the row, repeated in each part), so that every part fits across an A4 page
PRINT_COLUMNS = 9


def _esc(text: object) -> str:
    """``text`` as a string, escaped for HTML text and attribute values."""
    return html.escape(str(text), quote=True)


def format_number(value: object, unit: str = "") -> str:
    """A number as text: integers in full, floats with 4 significant digits, then ``unit``.

    NaN and None become an em dash. Large floats (≥ 10⁴) are rounded to whole units and
    tiny ones (< 10⁻³) use scientific notation.
    """
    if value is None:
        return "—"
    if isinstance(value, (bool, np.bool_)):
        return tr("yes") if value else tr("no")
    if isinstance(value, (int, np.integer)):
        text = f"{int(value):,}".replace(",", "\u2009")
    elif isinstance(value, (float, np.floating)):
        v = float(value)
        if not math.isfinite(v):
            return "—" if math.isnan(v) else ("∞" if v > 0 else "−∞")
        if v == 0:
            text = "0"
        elif abs(v) >= 1e4:
            text = f"{v:,.0f}".replace(",", "\u2009")
        elif abs(v) < 1e-3:
            text = f"{v:.3e}"
        else:
            text = f"{v:.4g}"
        text = text.replace("-", "−")
    else:
        return str(value) + (f" {unit}" if unit else "")
    return f"{text}\u00a0{unit}" if unit else text


def _cell(value: object) -> str:
    """One ``<td>``: numbers right-aligned and formatted, anything else escaped on the left."""
    if value is None or (
        isinstance(value, (int, float, np.integer, np.floating))
        and not isinstance(value, (bool, np.bool_))
    ):
        return f"<td>{_esc(format_number(value))}</td>"
    return f'<td class="text">{_esc(value)}</td>'


def nice_ticks(lo: float, hi: float, count: int = 6) -> list[float]:
    """About ``count`` round tick values (1, 2 or 5 × 10ᵏ apart) covering ``[lo, hi]``."""
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return []
    if hi <= lo:
        return [lo]
    raw = (hi - lo) / max(count - 1, 1)
    power = 10.0 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 2.5, 5, 10) if m * power >= raw)
    first = math.ceil(lo / step - 1e-9) * step
    ticks = []
    value = first
    while value <= hi + step * 1e-9:
        ticks.append(0.0 if abs(value) < step * 1e-9 else value)
        value = first + len(ticks) * step
    return ticks


def _mix(a: tuple, b: tuple, t: float) -> tuple:
    return tuple(round(x + (y - x) * t) for x, y in zip(a, b))


def diverging_colour(value: float, limit: float) -> str:
    """Blue below zero, green at zero, red above, saturating at ±``limit``."""
    t = 0.0 if limit <= 0 else max(-1.0, min(1.0, value / limit))
    rgb = _mix(_GREEN, _BLUE, -t) if t < 0 else _mix(_GREEN, _RED, t)
    return "#{:02x}{:02x}{:02x}".format(*rgb)


class _Axes:
    """Linear mapping from data coordinates to an SVG plot area."""

    def __init__(self, width, height, left, right, top, bottom, x_range, y_range):
        self.width, self.height = width, height
        self.x0, self.x1 = left, width - right
        self.y0, self.y1 = height - bottom, top
        self.xr, self.yr = x_range, y_range

    def x(self, value: float) -> float:
        lo, hi = self.xr
        return self.x0 + (value - lo) / (hi - lo) * (self.x1 - self.x0)

    def y(self, value: float) -> float:
        lo, hi = self.yr
        return self.y0 + (value - lo) / (hi - lo) * (self.y1 - self.y0)

    def frame(self, x_ticks, y_ticks, x_text, y_text, x_label, y_label) -> list[str]:
        """Axis lines, ticks with labels, and axis titles."""
        out = [
            f'<line x1="{self.x0:.1f}" y1="{self.y0:.1f}" x2="{self.x1:.1f}" y2="{self.y0:.1f}" '
            'stroke="#444"/>',
            f'<line x1="{self.x0:.1f}" y1="{self.y0:.1f}" x2="{self.x0:.1f}" y2="{self.y1:.1f}" '
            'stroke="#444"/>',
        ]
        for t in x_ticks:
            px = self.x(t)
            out.append(
                f'<line x1="{px:.1f}" y1="{self.y0:.1f}" x2="{px:.1f}" y2="{self.y0 + 4:.1f}" '
                f'stroke="#444"/><text x="{px:.1f}" y="{self.y0 + 16:.1f}" '
                f'text-anchor="middle">{_esc(x_text(t))}</text>'
            )
        for t in y_ticks:
            py = self.y(t)
            out.append(
                f'<line x1="{self.x0 - 4:.1f}" y1="{py:.1f}" x2="{self.x1:.1f}" y2="{py:.1f}" '
                f'stroke="#e4e4e4"/><text x="{self.x0 - 7:.1f}" y="{py + 4:.1f}" '
                f'text-anchor="end">{_esc(y_text(t))}</text>'
            )
        mid_x = (self.x0 + self.x1) / 2
        mid_y = (self.y0 + self.y1) / 2
        out.append(
            f'<text x="{mid_x:.1f}" y="{self.height - 6:.1f}" text-anchor="middle">'
            f"{_esc(x_label)}</text>"
            f'<text x="14" y="{mid_y:.1f}" text-anchor="middle" '
            f'transform="rotate(-90 14 {mid_y:.1f})">{_esc(y_label)}</text>'
        )
        return out


class _Rose:
    """Polar drawing for a rose diagram: azimuths in degrees clockwise from north (up)."""

    def __init__(self, centre: float, radius: float) -> None:
        self.centre, self.radius = centre, radius

    def point(self, azimuth: float, r: float) -> tuple[float, float]:
        angle = math.radians(azimuth)
        return self.centre + r * math.sin(angle), self.centre - r * math.cos(angle)

    def circle(self, r: float) -> str:
        c = self.centre
        return f'<circle cx="{c}" cy="{c}" r="{r:.2f}" fill="none" stroke="#d0d0d0"/>'

    def spoke(self, azimuth: float, r: float, style: str) -> str:
        x, y = self.point(azimuth, r)
        c = self.centre
        return f'<line x1="{c}" y1="{c}" x2="{x:.2f}" y2="{y:.2f}" {style}/>'

    def petal(self, start: float, end: float, r: float, count: int, tip: str) -> str:
        (x0, y0), (x1, y1) = self.point(start, r), self.point(end, r)
        c = self.centre
        return (
            f'<path class="petal" data-count="{int(count)}" d="M{c},{c} L{x0:.2f},{y0:.2f} '
            f'A{r:.2f},{r:.2f} 0 0,1 {x1:.2f},{y1:.2f} Z" fill="{_PLAIN}" fill-opacity="0.8" '
            f'stroke="#fff" stroke-width="0.5"><title>{_esc(tip)}</title></path>'
        )


def circular_statistics(degrees: np.ndarray) -> dict[str, float]:
    """Circular statistics of directions in degrees clockwise from north (Mardia & Jupp
    2000, §2.3): the mean direction θ̄ = atan2(mean sin θ, mean cos θ) in [0, 360)°, the mean
    resultant length R̄ = |mean unit vector| in [0, 1], and the circular standard deviation
    √(−2 ln R̄) in degrees. NaN values are left out; no direction (or R̄ = 0) gives NaN."""
    arr = np.asarray(degrees, dtype=np.float64).ravel()
    radians = np.radians(arr[np.isfinite(arr)])
    if radians.size == 0:
        return {"mean_direction": math.nan, "resultant_length": math.nan, "circular_std": math.nan}
    sine, cosine = float(np.sin(radians).mean()), float(np.cos(radians).mean())
    length = min(math.hypot(sine, cosine), 1.0)
    if length < 1e-12:
        return {"mean_direction": math.nan, "resultant_length": 0.0, "circular_std": math.inf}
    return {
        "mean_direction": math.degrees(math.atan2(sine, cosine)) % 360.0,
        "resultant_length": length,
        "circular_std": math.degrees(math.sqrt(-2.0 * math.log(length))),
    }


def _log_height(count: float) -> float:
    """A frequency on a log axis; a count of 1 still shows as a short bar above the base."""
    return math.log10(count) if count >= 1 else -0.3


def _round_length(length: float) -> float:
    """The largest 1, 2 or 5 × 10ᵏ not above ``length`` (a scale bar's length)."""
    power = 10.0 ** math.floor(math.log10(length))
    return max(m * power for m in (1, 2, 5) if m * power <= length * (1 + 1e-9))


def _table(headers: list[str], rows: list[list], caption: str, css_class: str = "") -> str:
    """A ``<table>`` element with its caption, header row and formatted cells."""
    head = "".join(f'<th class="text">{_esc(h)}</th>' for h in headers)
    body = "".join("<tr>" + "".join(_cell(v) for v in row) + "</tr>" for row in rows)
    cap = f"<caption>{_esc(caption)}</caption>" if caption else ""
    attribute = f' class="{css_class}"' if css_class else ""
    return f"<table{attribute}>{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _ignored(count: int) -> str:
    """The caption's note of ``count`` no-data values left out of a chart."""
    return tr("; {count} no-data values ignored").format(count=format_number(int(count)))


def _svg(width: int, height: int, body: Iterable[str], label: str) -> str:
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" role="img" aria-label="{_esc(label)}">'
        + "".join(body)
        + "</svg>"
    )


def _figure(svg: str, caption: str) -> str:
    cap = f"<figcaption>{_esc(caption)}</figcaption>" if caption else ""
    return f"<figure>{svg}{cap}</figure>"


def _as_number(value: object) -> float:
    """A date as days since 0001-01-01 (datetimes with their time of day), else a float."""
    if isinstance(value, datetime.datetime):
        midnight = datetime.datetime.combine(value.date(), datetime.time(), value.tzinfo)
        return value.toordinal() + (value - midnight).total_seconds() / 86400.0
    if isinstance(value, datetime.date):
        return float(value.toordinal())
    return float(value)


class Report:
    """An HTML report built section by section, then written with :meth:`write`."""

    def __init__(self, title: str, subtitle: str = "") -> None:
        self.title = title
        self.subtitle = subtitle
        self._parts: list[str] = []

    def add_heading(self, text: str) -> None:
        """A section heading; printed, every section after the first starts a new page."""
        first = not any(part.startswith("<h2") for part in self._parts)
        css_class = ' class="first"' if first else ""
        self._parts.append(f"<h2{css_class}>{_esc(text)}</h2>")

    def add_paragraph(self, text: str) -> None:
        """A paragraph of plain text."""
        self._parts.append(f"<p>{_esc(text)}</p>")

    def add_parameters(self, parameters: dict) -> None:
        """A two-column table of the parameters used (name, value)."""
        rows = []
        for name, value in parameters.items():
            if isinstance(value, (list, tuple)):
                value = ", ".join(format_number(v) for v in value)
            elif isinstance(value, (float, np.floating, bool, np.bool_)) or value is None:
                value = format_number(value)
            rows.append([str(name), value])
        self.add_table([tr("Parameter"), tr("Value")], rows, caption=tr("Parameters used"))

    def add_summary_table(
        self, columns: dict[str, np.ndarray], units: dict[str, str] | None = None
    ) -> None:
        """One row per attribute: count, no-data count, mean, std, min, percentiles, max.

        Non-finite values (NaN, the no-data of float attributes) are counted, not used.
        """
        units = units or {}
        headers = [tr("Attribute"), tr("Unit"), tr("Count"), tr("No-data"), tr("Mean")]
        headers += [tr("Std"), tr("Min"), "P5", "P25", tr("Median"), "P75", "P95", tr("Max")]
        rows = []
        for name, values in columns.items():
            arr = np.asarray(values, dtype=np.float64).ravel()
            finite = arr[np.isfinite(arr)]
            row: list = [name, units.get(name, ""), int(finite.size), int(arr.size - finite.size)]
            if finite.size:
                pct = np.percentile(finite, [5, 25, 50, 75, 95])
                row += [float(finite.mean()), float(finite.std()), float(finite.min())]
                row += [float(p) for p in pct] + [float(finite.max())]
            else:
                row += [None] * 9
            rows.append(row)
        self.add_table(headers, rows, caption=tr("Summary statistics (no-data values excluded)"))

    def add_histogram(
        self,
        name: str,
        values: np.ndarray,
        unit: str = "",
        bins: int = 50,
        lines: dict[str, float] | None = None,
        diverging: bool = False,
        log_counts: bool = False,
    ) -> None:
        """Frequency histogram of ``values`` with labelled vertical ``lines`` (e.g. mean, ±σ).

        The bins are ``numpy.histogram(values, bins)`` of the finite values; NaN values are
        left out and counted in the caption. ``diverging`` colours bars blue below zero,
        green around zero and red above, as for signed distances. ``log_counts`` draws the
        frequencies on a logarithmic axis, so that the few points of a scar or a bulge in the
        tails stay visible beside the noise peak.
        """
        arr = np.asarray(values, dtype=np.float64).ravel()
        finite = arr[np.isfinite(arr)]
        missing = arr.size - finite.size
        label = f"{name} ({unit})" if unit else name
        if finite.size == 0:
            text = tr("No values of {name} to plot ({count} points, all no-data).")
            self._parts.append(
                f"<p>{_esc(text.format(name=label, count=format_number(arr.size)))}</p>"
            )
            return
        counts, edges = np.histogram(finite, bins=bins)
        lines = {k: float(v) for k, v in (lines or {}).items() if math.isfinite(float(v))}
        lo = min([float(edges[0])] + list(lines.values()))
        hi = max([float(edges[-1])] + list(lines.values()))
        pad = 0.02 * (hi - lo)
        x_ticks = nice_ticks(lo, hi)
        if log_counts:
            height_of = _log_height
            top_power = math.ceil(math.log10(max(float(counts.max()), 1.0)))
            y_ticks = [float(power) for power in range(0, top_power + 1)]
            y_range = (_log_height(0), max(float(top_power), 0.5) * 1.08)

            def y_text(tick: float) -> str:
                return format_number(10 ** int(round(tick)))

        else:
            height_of = float
            y_ticks = nice_ticks(0, float(counts.max()), 5)
            y_range = (0.0, max(float(counts.max()), y_ticks[-1] if y_ticks else 1.0) * 1.12)

            def y_text(tick: float) -> str:
                return format_number(int(round(tick)))

        ax = _Axes(680, 320, 64, 20, 16 + 14 * len(lines), 44, (lo - pad, hi + pad), y_range)
        # colours saturate at the 99th percentile of |value|, so the tails stand out
        limit = float(np.percentile(np.abs(finite), 99)) or float(np.abs(edges).max())
        body = ax.frame(
            x_ticks,
            y_ticks,
            lambda t: format_number(float(t)),
            y_text,
            label,
            tr("Frequency (log scale)") if log_counts else tr("Frequency"),
        )
        for i, count in enumerate(counts):
            left, right = float(edges[i]), float(edges[i + 1])
            colour = diverging_colour((left + right) / 2, limit) if diverging else _PLAIN
            x0, x1 = ax.x(left), ax.x(right)
            if count == 0 and log_counts:
                continue
            y = ax.y(height_of(count))
            tip = tr("{low} to {high}: {count}").format(
                low=format_number(left), high=format_number(right), count=int(count)
            )
            body.append(
                f'<rect class="bar" data-count="{int(count)}" x="{x0:.2f}" y="{y:.2f}" '
                f'width="{max(x1 - x0 - 0.5, 0.5):.2f}" height="{ax.y0 - y:.2f}" '
                f'fill="{colour}"><title>{_esc(tip)}</title></rect>'
            )
        for k, (text, value) in enumerate(lines.items()):
            px = ax.x(value)
            colour = _MARKER_COLOURS[k % len(_MARKER_COLOURS)]
            ty = 12 + 14 * k
            # labels of lines in the right half end at their line, so none leaves the chart
            right = px > ax.x0 + 0.5 * (ax.x1 - ax.x0)
            anchor, tx = ("end", px - 3) if right else ("start", px + 3)
            body.append(
                f'<line class="marker" x1="{px:.2f}" y1="{ax.y0:.1f}" x2="{px:.2f}" '
                f'y2="{ty + 3:.1f}" stroke="{colour}" stroke-width="1.5" '
                f'stroke-dasharray="5,3"/><text x="{tx:.2f}" y="{ty:.1f}" fill="{colour}" '
                f'text-anchor="{anchor}" style="fill:{colour}">'
                f"{_esc(text)} = {_esc(format_number(value, unit))}</text>"
            )
        caption = tr("Histogram of {name}: {count} values in {bins} bins of {width}").format(
            name=label,
            count=format_number(int(finite.size)),
            bins=len(counts),
            width=format_number(float(edges[1] - edges[0]), unit),
        )
        if missing:
            caption += _ignored(missing)
        if log_counts:
            caption += tr("; frequencies on a logarithmic axis")
        self._parts.append(_figure(_svg(ax.width, ax.height, body, caption), caption + "."))

    def add_rose(self, name: str, degrees: np.ndarray, bins: int = 36) -> None:
        """A rose diagram of directions in degrees clockwise from north (the azimuth, i.e.
        dip direction) and a table of their :func:`circular_statistics`.

        Petal areas are proportional to the counts (radius ∝ √count), so the eye compares
        areas truthfully; the red line points along the mean direction, its length is the
        mean resultant length R̄ (1: every point faces one way, 0: no preferred direction).
        """
        arr = np.asarray(degrees, dtype=np.float64).ravel()
        finite = np.mod(arr[np.isfinite(arr)], 360.0)
        if finite.size == 0:
            text = tr("No values of {name} to plot (all no-data).").format(name=name)
            self._parts.append(f"<p>{_esc(text)}</p>")
            return
        counts, edges = np.histogram(finite, bins=bins, range=(0.0, 360.0))
        stats = circular_statistics(finite)
        size, radius = 420, 170.0
        rose = _Rose(size / 2, radius)
        body = [rose.circle(radius * math.sqrt(share)) for share in (0.25, 0.5, 0.75, 1.0)]
        for azimuth, label in ((0, tr("N")), (90, tr("E")), (180, tr("S")), (270, tr("W"))):
            body.append(rose.spoke(azimuth, radius, 'stroke="#d0d0d0"'))
            x, y = rose.point(azimuth, radius + 16)
            body.append(
                f'<text x="{x:.1f}" y="{y + 4:.1f}" text-anchor="middle" font-weight="bold">'
                f"{_esc(label)}</text>"
            )
        peak = float(counts.max())
        for count, start, end in zip(counts, edges[:-1], edges[1:]):
            if count:
                tip = tr("{low} to {high}: {count}").format(
                    low=f"{format_number(float(start))}°",
                    high=f"{format_number(float(end))}°",
                    count=count,
                )
                body.append(rose.petal(start, end, radius * math.sqrt(count / peak), count, tip))
        if math.isfinite(stats["mean_direction"]):
            length = radius * stats["resultant_length"]
            body.append(
                rose.spoke(
                    stats["mean_direction"],
                    length,
                    'class="mean-direction" stroke="#c00000" stroke-width="2.5"',
                )
            )
        caption = tr(
            "Rose diagram of {name}: {count} directions in {bins} sectors of {width}°, petal "
            "area ∝ count; the red line is the mean direction, its length the mean resultant "
            "length"
        ).format(
            name=name,
            count=format_number(int(finite.size)),
            bins=bins,
            width=format_number(360.0 / bins),
        )
        if arr.size > finite.size:
            caption += _ignored(arr.size - finite.size)
        self._parts.append(_figure(_svg(size, size, body, caption), caption + "."))
        self.add_table(
            [tr("Statistic"), tr("Value")],
            [
                [tr("directions"), int(finite.size)],
                [tr("mean direction (°)"), stats["mean_direction"]],
                [tr("mean resultant length R̄"), stats["resultant_length"]],
                [tr("circular standard deviation (°)"), stats["circular_std"]],
            ],
            caption=tr(
                "Circular statistics of {name} (an arithmetic mean of directions means "
                "nothing: 350° and 10° average to 0°, not 180°)"
            ).format(name=name),
        )

    def add_zone_map(self, zones: Sequence[dict], crs_name: str = "", caption: str = "") -> None:
        """A map of the zones in map view: each zone a polygon coloured by sign (blue
        negative, red positive), darker the larger its area, labelled with its id; with a
        north arrow (grid north), a scale bar and the CRS named.

        Each zone is a dict with ``ring`` ((n, 2+) map coordinates in metres), ``sign``
        (−1 or +1), ``area_m2`` and ``zone_id``.
        """
        caption = caption or tr("Map of the zones")
        rings = [np.asarray(zone["ring"], dtype=float)[:, :2] for zone in zones]
        if not rings:
            self._parts.append(
                f"<p>{_esc(tr('{caption}: no zone to map.').format(caption=caption))}</p>"
            )
            return
        every = np.vstack(rings)
        low, high = every.min(axis=0), every.max(axis=0)
        extent = np.maximum(high - low, max(float((high - low).max()), 1e-9) * 1e-3)
        width, height, margin, legend = 680, 480, 40, 30
        scale = min((width - 2 * margin) / extent[0], (height - 2 * margin - legend) / extent[1])

        def svg_points(ring: np.ndarray) -> list[tuple[float, float]]:
            x = margin + (ring[:, 0] - low[0]) * scale
            y = height - margin - legend - (ring[:, 1] - low[1]) * scale
            return list(zip(x.tolist(), y.tolist()))

        largest = max(float(zone["area_m2"]) for zone in zones) or 1.0
        body = [f'<rect x="0" y="0" width="{width}" height="{height}" fill="#fafafa"/>']
        labels = []
        for zone, ring in zip(zones, rings):
            share = math.sqrt(max(float(zone["area_m2"]), 0.0) / largest)
            tone = _BLUE if int(zone["sign"]) < 0 else _RED
            colour = "#{:02x}{:02x}{:02x}".format(*_mix((235, 235, 235), tone, 0.35 + 0.65 * share))
            points = " ".join(f"{x:.2f},{y:.2f}" for x, y in svg_points(ring))
            tip = tr("zone {zone}: {area}").format(
                zone=zone["zone_id"], area=format_number(float(zone["area_m2"]), "m²")
            )
            body.append(
                f'<polygon class="zone" data-zone="{_esc(zone["zone_id"])}" points="{points}" '
                f'fill="{colour}" stroke="#333" stroke-width="0.8"><title>{_esc(tip)}</title>'
                "</polygon>"
            )
            ((cx, cy),) = svg_points(ring.mean(axis=0, keepdims=True))
            labels.append(
                f'<text x="{cx:.2f}" y="{cy + 4:.2f}" text-anchor="middle" font-weight="bold">'
                f"{_esc(zone['zone_id'])}</text>"
            )
        body += labels
        body.append(
            f'<path class="north-arrow" d="M{width - 30},18 l8,24 l-8,-6 l-8,6 Z" fill="#222"/>'
            f'<text x="{width - 30}" y="56" text-anchor="middle" font-weight="bold">{_esc(tr("N"))}'
            "</text>"
        )
        bar = _round_length((width - 2 * margin) / scale / 4)
        body.append(
            f'<rect class="scale-bar" data-length="{bar:g}" x="{margin}" y="{height - 28}" '
            f'width="{bar * scale:.2f}" height="6" fill="#222"/><text '
            f'x="{margin + bar * scale / 2:.2f}" y="{height - 10}" text-anchor="middle">'
            f"{_esc(format_number(bar, 'm'))}</text>"
        )
        if crs_name:
            body.append(
                f'<text x="{width - 8}" y="{height - 10}" text-anchor="end" fill="#555">'
                f"{_esc(crs_name)}</text>"
            )
        text = tr("{caption}: {count} zones in map view").format(caption=caption, count=len(rings))
        text += f" ({crs_name})" if crs_name else ""
        text += tr("; blue: negative change, red: positive change, darker: larger area")
        self._parts.append(_figure(_svg(width, height, body, text), text + "."))

    def add_table(self, headers: list[str], rows: list[list], caption: str = "") -> None:
        """A table; numeric cells are formatted and right-aligned, text is left-aligned."""
        if len(headers) <= PRINT_COLUMNS:
            self._parts.append(_table(headers, rows, caption))
            return
        # wider than an A4 page: whole on screen (scrolling), in parts of columns in print
        self._parts.append(_table(headers, rows, caption, "wide"))
        step = PRINT_COLUMNS - 1
        for start in range(1, len(headers), step):
            columns = [0, *range(start, min(start + step, len(headers)))]
            part = caption + tr(" (columns {first}–{last} of {count})").format(
                first=start + 1, last=columns[-1] + 1, count=len(headers)
            )
            self._parts.append(
                _table(
                    [headers[c] for c in columns],
                    [[row[c] for c in columns] for row in rows],
                    part.strip(),
                    "print-part",
                )
            )

    def add_bar_chart(
        self,
        labels: list[str],
        values: list[float],
        unit: str = "",
        colors: list[str] | None = None,
        caption: str = "",
    ) -> None:
        """Horizontal bars, one per label, with the value written after each bar."""
        vals = [float(v) for v in values]
        finite = [v for v in vals if math.isfinite(v)]
        if not finite:
            text = tr("{caption}: no values to show.").format(caption=caption or tr("Bar chart"))
            self._parts.append(f"<p>{_esc(text)}</p>")
            return
        lo, hi = min(0.0, min(finite)), max(0.0, max(finite))
        if hi == lo:
            hi = lo + 1.0
        label_width = min(260, 12 + 7 * max(len(str(s)) for s in labels))
        height = 40 + 22 * len(vals)
        ax = _Axes(680, height, label_width, 90, 8, 32, (lo, hi), (0, len(vals)))
        body = ax.frame(nice_ticks(lo, hi), [], format_number, str, unit, "")
        for i, (text, value) in enumerate(zip(labels, vals)):
            top = ax.y1 + 22 * i + 3
            body.append(
                f'<text x="{ax.x0 - 6:.1f}" y="{top + 12:.1f}" text-anchor="end">'
                f"{_esc(text)}</text>"
            )
            if not math.isfinite(value):
                continue
            x0, x1 = sorted((ax.x(0.0), ax.x(value)))
            colour = colors[i] if colors and i < len(colors) else _PLAIN
            body.append(
                f'<rect class="bar" x="{x0:.2f}" y="{top:.1f}" width="{max(x1 - x0, 0.5):.2f}" '
                f'height="16" fill="{_esc(colour)}"/><text x="{max(x1, ax.x(0.0)) + 4:.1f}" '
                f'y="{top + 12:.1f}">{_esc(format_number(value, unit))}</text>'
            )
        self._parts.append(_figure(_svg(ax.width, ax.height, body, caption or unit), caption))

    def add_scatter(
        self,
        groups: dict[str, tuple[np.ndarray, str]],
        x_label: str,
        y_label: str,
        boundary_x: float | None = None,
        caption: str = "",
    ) -> None:
        """Points of each group ({label: ((n, 2) x, y, colour)}), with a vertical line at
        ``boundary_x`` (a decision boundary) and a legend."""
        arrays = [np.asarray(xy, dtype=float).reshape(-1, 2) for xy, _ in groups.values()]
        filled = [a[np.all(np.isfinite(a), axis=1)] for a in arrays]
        if not any(len(a) for a in filled):
            text = tr("{caption}: no values to show.").format(caption=caption or tr("Scatter"))
            self._parts.append(f"<p>{_esc(text)}</p>")
            return
        every = np.vstack([a for a in filled if len(a)])
        lo = np.percentile(every, 0.5, axis=0)
        hi = np.percentile(every, 99.5, axis=0)
        if boundary_x is not None:
            lo[0], hi[0] = min(lo[0], boundary_x), max(hi[0], boundary_x)
        hi = np.where(hi > lo, hi, lo + 1.0)
        ax = _Axes(680, 420, 64, 150, 12, 44, (lo[0], hi[0]), (lo[1], hi[1]))
        body = ax.frame(
            nice_ticks(lo[0], hi[0]),
            nice_ticks(lo[1], hi[1]),
            format_number,
            format_number,
            x_label,
            y_label,
        )
        for number, ((label, (_, colour)), points) in enumerate(zip(groups.items(), filled)):
            inside = np.all((points >= lo) & (points <= hi), axis=1)
            for x, y in points[inside]:
                body.append(
                    f'<circle cx="{ax.x(x):.1f}" cy="{ax.y(y):.1f}" r="1.6" '
                    f'fill="{_esc(colour)}" fill-opacity="0.5"/>'
                )
            top = 24 + 20 * number
            body.append(
                f'<circle cx="{ax.x1 + 16:.1f}" cy="{top:.1f}" r="5" fill="{_esc(colour)}"/>'
                f'<text x="{ax.x1 + 26:.1f}" y="{top + 4:.1f}">{_esc(label)}</text>'
            )
        if boundary_x is not None:
            px = ax.x(boundary_x)
            body.append(
                f'<line x1="{px:.1f}" y1="{ax.y0:.1f}" x2="{px:.1f}" y2="{ax.y1:.1f}" '
                'stroke="#222" stroke-width="2" stroke-dasharray="6 3"/>'
            )
        self._parts.append(_figure(_svg(ax.width, ax.height, body, caption or x_label), caption))

    def add_line_chart(
        self,
        series: dict[str, tuple[Sequence, Sequence]],
        x_label: str,
        y_label: str,
        caption: str = "",
    ) -> None:
        """Lines with point markers; ``x`` values may be numbers or ``datetime.date``.

        Non-finite ``y`` values are skipped and break the line.
        """
        prepared = []
        is_date = False
        for name, (xs, ys) in series.items():
            is_date = is_date or any(isinstance(x, datetime.date) for x in xs)
            pts = [(_as_number(x), float(y)) for x, y in zip(xs, ys)]
            prepared.append((name, pts))
        good = [(x, y) for _, pts in prepared for x, y in pts if math.isfinite(y)]
        if not good:
            text = tr("{caption}: no values to plot.").format(caption=caption or y_label)
            self._parts.append(f"<p>{_esc(text)}</p>")
            return
        xs = [p[0] for p in good]
        ys = [p[1] for p in good]
        x_lo, x_hi = min(xs), max(xs)
        y_lo, y_hi = min(ys), max(ys)
        if x_hi == x_lo:
            x_lo, x_hi = x_lo - 1, x_hi + 1
        if y_hi == y_lo:
            y_lo, y_hi = y_lo - 1, y_hi + 1
        x_pad, y_pad = 0.04 * (x_hi - x_lo), 0.06 * (y_hi - y_lo)
        legend_height = 16 * len(prepared)
        ax = _Axes(
            680,
            320 + legend_height,
            70,
            24,
            12,
            52 + legend_height,
            (x_lo - x_pad, x_hi + x_pad),
            (y_lo - y_pad, y_hi + y_pad),
        )
        unique_x = sorted(set(xs))
        if is_date:
            x_ticks = unique_x if len(unique_x) <= 8 else nice_ticks(x_lo, x_hi)

            def x_text(t: float) -> str:
                return datetime.date.fromordinal(int(round(t))).isoformat()

        else:
            x_ticks = nice_ticks(x_lo, x_hi)
            x_text = format_number
        body = ax.frame(x_ticks, nice_ticks(y_lo, y_hi, 5), x_text, format_number, "", y_label)
        body.append(
            f'<text x="{(ax.x0 + ax.x1) / 2:.1f}" y="{ax.y0 + 34:.1f}" text-anchor="middle">'
            f"{_esc(x_label)}</text>"
        )
        for k, (name, pts) in enumerate(prepared):
            colour = _PALETTE[k % len(_PALETTE)]
            runs, run = [], []
            for x, y in pts:
                if math.isfinite(y):
                    run.append(f"{ax.x(x):.2f},{ax.y(y):.2f}")
                elif run:
                    runs.append(run)
                    run = []
            if run:
                runs.append(run)
            for r in runs:
                body.append(
                    f'<polyline class="series" points="{" ".join(r)}" fill="none" '
                    f'stroke="{colour}" stroke-width="2"/>'
                )
            for x, y in pts:
                if math.isfinite(y):
                    tip = f"{name}: {x_text(x)}, {format_number(y)}"
                    body.append(
                        f'<circle cx="{ax.x(x):.2f}" cy="{ax.y(y):.2f}" r="3.5" '
                        f'fill="{colour}"><title>{_esc(tip)}</title></circle>'
                    )
            ly = ax.y0 + 56 + 16 * k
            body.append(
                f'<rect x="{ax.x0:.1f}" y="{ly - 9:.1f}" width="14" height="4" '
                f'fill="{colour}"/><text x="{ax.x0 + 20:.1f}" y="{ly - 4:.1f}">{_esc(name)}</text>'
            )
        self._parts.append(_figure(_svg(ax.width, ax.height, body, caption or y_label), caption))

    def html(self) -> str:
        """The whole report as one HTML document."""
        subtitle = f'<p class="subtitle">{_esc(self.subtitle)}</p>' if self.subtitle else ""
        stamp = datetime.datetime.now().strftime("%Y-%m-%d %H:%M")
        return (
            f'<!DOCTYPE html>\n<html lang="{_esc(language())}"><head><meta charset="utf-8">'
            f"<title>{_esc(self.title)}</title><style>{_CSS}</style></head><body>"
            f"<h1>{_esc(self.title)}</h1>{subtitle}"
            + "\n".join(self._parts)
            + f"<footer>{_esc(tr('Written by Slope Change on {date}.').format(date=stamp))}"
            "</footer></body></html>\n"
        )

    def write(self, path: str) -> None:
        """Write the report to ``path`` atomically (temporary file, then ``os.replace``)."""
        with atomic_destination(path) as temporary:
            with open(temporary, "w", encoding="utf-8") as handle:
                handle.write(self.html())

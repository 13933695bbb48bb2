"""The HTML report of each step, built from its settings and results (written by the
caller with :meth:`Report.write`, inside its output transaction)."""

from __future__ import annotations

import datetime
import os

from ..engine import ClusterResult
from ..report import Report
from .change import DISTANCE_UNITS, MORPHOMETRY_UNITS
from .cleaning import REASON_NAMES
from .lod import LodResult
from .series import EVOLUTION_FIELDS, SeriesResult
from .settings import DistanceSettings, LodSettings, NormalSettings, SeriesSettings, ZoneSettings
from .zones import KIND, no_zone_reason, zones_of_sign


def attributes_report(title, source, settings, attributes, units, histograms, diverging=()):
    """Parameters, statistics of ``attributes`` (those with ``units``) and their histograms."""
    report = Report(title, subtitle=source)
    report.add_parameters(settings)
    report.add_summary_table({name: attributes[name] for name in units}, units)
    for name in histograms:
        report.add_histogram(
            name, attributes[name], units.get(name, ""), diverging=name in diverging
        )
    return report


def morphometry_report(source: str, settings: NormalSettings, attributes: dict) -> Report:
    """Morphometry: its attributes' statistics and histograms."""
    return attributes_report(
        "Morphometry",
        source,
        settings.metadata(),
        attributes,
        MORPHOMETRY_UNITS,
        histograms=["azimuth", "slope", "roughness", "density"],
    )


def distance_report(source: str, settings: DistanceSettings, attributes: dict) -> Report:
    """Normal Distance: the distances' (and the planes') statistics and histograms."""
    units = dict(DISTANCE_UNITS)
    if settings.normal_mode != "vertical":
        units.update(MORPHOMETRY_UNITS)
    return attributes_report(
        "Normal Distance",
        source,
        settings.metadata(),
        attributes,
        units,
        histograms=["distance", "avg_distance", "lod95", "lod95_m3c2"],
        diverging=("distance", "avg_distance"),
    )


def lod_report(source: str, settings: LodSettings, result: LodResult, stable_values) -> Report:
    """Histogram of the stable distances with mean and ±σ, statistics per polygon."""
    report = Report("Level of Detection", subtitle=source)
    report.add_parameters({**settings.metadata(), "level of detection (m)": result.lod})
    mean, std, lod = result.mean, result.std, result.lod
    report.add_histogram(
        settings.field,
        stable_values,
        "m",
        lines={"mean": mean, "−σ": mean - std, "+σ": mean + std, "−LoD": -lod, "+LoD": lod},
        diverging=True,
    )
    columns = ["points", "valid", "no_data", "mean", "std", "rmse", "p95_abs", "median"]
    statistics = result.statistics
    rows = [
        [name] + [part[c] for c in columns]
        for name, part in zip(result.names, statistics["polygons"])
    ]
    rows.append(["all stable areas"] + [statistics["overall"][c] for c in columns])
    report.add_table(
        ["area"] + columns,
        rows,
        caption=(
            f"Statistics of '{settings.field}' (m) per stable polygon and overall. A polygon "
            "whose σ or mean stands out from the others is probably not stable."
        ),
    )
    return report


def zones_report(
    source: str, settings: ZoneSettings, field: str, lod: float, result: ClusterResult, totals
) -> Report:
    """The thesis' tables 3–4 as one table, zones per sign and a bar chart of areas."""
    report = Report("Cluster Zones", subtitle=source)
    report.add_parameters({**settings.metadata(), "field": field, "lod": lod})
    report.add_table(
        [
            "sign",
            "significant points",
            "link distance (m)",
            "zones",
            "clusters dropped (too small)",
        ],
        [
            [
                KIND[sign],
                result.n_significant[sign],
                result.link_distance[sign],
                zones_of_sign(result, sign),
                result.dropped_small[sign],
            ]
            for sign in (-1, 1)
        ],
        caption=(
            "Clustering: link distance = F × mean nearest-neighbour distance of the "
            "significant points of that sign"
        ),
    )
    report.add_table(
        ["sign", "zones", "area (m²)", "volume (m³)"],
        [
            [
                KIND[sign],
                totals[f"{label}_ZONES"],
                totals[f"{label}_AREA"],
                totals[f"{label}_VOLUME"],
            ]
            for sign, label in ((-1, "NEGATIVE"), (1, "POSITIVE"))
        ],
        caption="Zones per sign",
    )
    _zone_table(report, result)
    if result.zones:
        report.add_bar_chart(
            [str(zone.zone_id) for zone in result.zones],
            [float(zone.area_m2) for zone in result.zones],
            unit="m²",
            colors=["#2166ac" if zone.sign < 0 else "#b2182b" for zone in result.zones],
            caption="Area of each zone (blue: negative, red: positive)",
        )
    else:
        report.add_paragraph(no_zone_reason(result, settings, lod, field))
    if result.degenerate:
        report.add_table(
            ["points", "why it was not drawn"],
            [[zone.get("n_points", ""), zone.get("reason", "")] for zone in result.degenerate],
            caption="Degenerate zones",
        )
    return report


def _zone_table(report: Report, result: ClusterResult) -> None:
    """One row per zone, as the thesis' tables 3–4."""
    headers = [
        "zone",
        "kind",
        "points",
        "area (m²)",
        "map area (m²)",
        "volume (m³)",
        "mean d (m)",
        "min d (m)",
        "max d (m)",
        "azimuth (°)",
        "slope (°)",
    ]
    rows = [
        [
            zone.zone_id,
            KIND[zone.sign],
            zone.n_points,
            zone.area_m2,
            zone.map_area_m2,
            zone.volume_m3,
            zone.mean_dist,
            zone.min_dist,
            zone.max_dist,
            zone.azimuth,
            zone.slope,
        ]
        for zone in result.zones
    ]
    report.add_table(headers, rows, caption="Zones (as the thesis' tables 3–4)")


def series_report(series: SeriesResult, settings: SeriesSettings) -> Report:
    """Periods, the evolution sheet and each zone's cumulative displacement over time."""
    paths, dates = series.paths, series.dates
    report = Report("Change Series", subtitle=", ".join(os.path.basename(p) for p in paths))
    report.add_parameters(settings.metadata())
    report.add_table(
        ["survey", "date"],
        [[os.path.basename(p), d.isoformat()] for p, d in zip(paths, dates)],
        caption="Surveys in date order",
    )
    report.add_table(
        ["period", "from", "to", "days", "LoD (m)"],
        [
            [p.label, p.start.isoformat(), p.end.isoformat(), p.days, lod]
            for p, lod in zip(series.periods, series.lods)
        ],
        caption="Periods",
    )
    if series.registration_errors:
        report.add_table(
            ["survey", "registration error (m)"],
            [[os.path.basename(p), e] for p, e in series.registration_errors.items()],
            caption="Each later survey registered onto the reference on the stable areas first",
        )
    headers = list(EVOLUTION_FIELDS)
    report.add_table(
        headers,
        [[row[name] for name in headers] for row in series.rows],
        caption=(
            "Zone evolution: rate = mean distance ÷ days of the period; cumulative = "
            "displacement since the first survey; -1 = detachment / depletion, 1 = "
            "deformation / accumulation."
        ),
    )
    lines = {}
    for row in series.rows:
        label = f"zone {row['track_id']} ({KIND[row['sign']].split(' ')[0]})"
        x, y = lines.setdefault(label, ([dates[0]], [0.0]))
        x.append(datetime.date.fromisoformat(row["end_date"]))
        y.append(row["cumulative_dist"])
    if lines:
        report.add_line_chart(
            lines,
            "survey date",
            "cumulative mean displacement (m)",
            caption="Cumulative displacement of each zone followed across periods",
        )
    else:
        report.add_paragraph("No zone exceeds the level of detection in any period.")
    return report


def registration_report(source: str, settings, result) -> Report:
    """Co-registration: the matrix, the rotation angles and translation, the residuals'
    histograms before and after, the residuals per stable polygon and the convergence curve
    (``result`` a :class:`~.registration.Coregistration`)."""
    fit = result.fit
    report = Report("Co-registration", subtitle=source)
    report.add_parameters(
        {
            **settings.metadata(),
            "RMS before (m)": fit.rms_before,
            "RMS after (m)": fit.rms_after,
            "registration error (m)": fit.registration_error,
            "iterations": fit.iterations,
            "fitted points": fit.driving_points,
        }
    )
    report.add_table(
        ["row", "1", "2", "3", "4"],
        [[str(i + 1), *map(float, row)] for i, row in enumerate(result.matrix_file)],
        caption="Transformation (TRANSFORM, in the compared cloud's file units): moved point "
        "= matrix × (x, y, z, 1)",
    )
    report.add_table(
        ["", "x", "y", "z"],
        [
            ["rotation about (°)", *map(float, fit.rotation_deg)],
            ["translation of the origin (m)", *map(float, fit.translation)],
            ["motion of the stable points' centroid (m)", *map(float, fit.centroid_shift)],
        ],
        caption="The motion in metres: R = Rz · Ry · Rx",
    )
    for label, values in (("before", fit.residuals_before), ("after", fit.residuals_after)):
        report.add_histogram(f"residual {label}", values, "m", diverging=True)
    columns = ["mean", "std", "rmse"]
    rows = []
    for number, name in enumerate(result.names):
        before, after = result.before["polygons"][number], result.after["polygons"][number]
        rows.append(
            [name, before["valid"]] + [before[c] for c in columns] + [after[c] for c in columns]
        )
    report.add_table(
        [
            "area",
            "points",
            "mean before",
            "σ before",
            "RMSE before",
            "mean after",
            "σ after",
            "RMSE after",
        ],
        rows,
        caption="Residuals (m) per stable polygon, before and after. A polygon whose mean or σ "
        "after the fit stands out from the others has probably moved: leave it out.",
    )
    curve = fit.rms_curve
    report.add_line_chart(
        {"RMS": (list(range(len(curve))), [float(v) for v in curve])},
        "iteration",
        "RMS of the residuals (m)",
        caption="Convergence: RMS of the fitted residuals before each step and after the last",
    )
    return report


def cleaning_report(source: str, settings, result) -> Report:
    """Cleaning: the points removed per reason (``result`` an engine CleaningResult)."""
    from ..engine.cleaning import Reason

    report = Report("Clean Cloud", subtitle=source)
    report.add_parameters({**settings.metadata(), "outlier limit (m)": result.outlier_limit})
    total = max(sum(result.counts.values()), 1)
    report.add_table(
        ["reason", "points", "share"],
        [
            [REASON_NAMES[why], result.counts[why], f"{result.counts[why] / total:.2%}"]
            for why in Reason
        ],
        caption="Points kept and removed per reason (the first filter that removed a point)",
    )
    return report

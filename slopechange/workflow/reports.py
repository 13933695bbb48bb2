"""The HTML report of each step, built from its settings and results (written by the
caller with :meth:`Report.write`, inside its output transaction)."""

from __future__ import annotations

import datetime
import math
import os

import numpy as np

from ..engine import ClusterResult
from ..i18n import tr, translatable
from ..report import Report
from .change import DISTANCE_UNITS, MORPHOMETRY_UNITS
from .cleaning import REASON_NAMES
from .lod import LodResult
from .registration import fit_warnings
from .series import EVOLUTION_FIELDS, SeriesResult
from .settings import DistanceSettings, LodSettings, NormalSettings, SeriesSettings, ZoneSettings
from .survey import Survey
from .zones import KIND, no_zone_reason, volume_error, zones_of_sign

#: the attributes of a Normal Distance output that say whether a point's change is
#: significant: the level of detection each compares |distance| with, and its rule
SIGNIFICANCE_CRITERIA = {
    "significant": ("lod95", translatable("the point's own 95 % level of detection")),
    "significant_m3c2": (
        "lod95_m3c2",
        translatable("M3C2's 95 % level of detection (Lague et al. 2013)"),
    ),
}


def attributes_report(title, source, settings, attributes, units):
    """A report with the parameters and the statistics of ``attributes`` (those with
    ``units``); the caller adds the charts."""
    report = Report(title, subtitle=source)
    report.add_parameters(settings)
    report.add_summary_table({name: attributes[name] for name in units}, units)
    return report


def morphometry_report(source: str, settings: NormalSettings, attributes: dict) -> Report:
    """Morphometry: its attributes' statistics, the azimuth (dip direction) as a rose
    diagram with circular statistics, histograms of the others."""
    report = attributes_report(
        tr("Morphometry"), source, settings.metadata(), attributes, MORPHOMETRY_UNITS
    )
    report.add_heading(tr("Dip direction"))
    report.add_rose("azimuth", attributes["azimuth"])
    report.add_heading(tr("Slope, roughness and density"))
    for name in ("slope", "roughness", "density"):
        report.add_histogram(name, attributes[name], MORPHOMETRY_UNITS[name])
    return report


def distance_report(source: str, settings: DistanceSettings, attributes: dict) -> Report:
    """Normal Distance: the distances' (and the planes') statistics, the share of
    significant points by each criterion, and histograms of the distances (linear and log
    counts, with mean, ±σ and ± the median LoD95 drawn)."""
    units = dict(DISTANCE_UNITS)
    if settings.normal_mode != "vertical":
        units.update(MORPHOMETRY_UNITS)
    report = attributes_report(
        tr("Normal Distance"), source, settings.metadata(), attributes, units
    )
    report.add_table(
        [tr("criterion"), tr("rule"), tr("significant points"), tr("valid points")]
        + [tr("share (%)")],
        significance_rows(attributes),
        caption=tr(
            "Points whose change is significant, by each criterion (no-data points left out)"
        ),
    )
    report.add_heading(tr("Distances"))
    lod95 = np.asarray(attributes["lod95"], dtype=float)
    median_lod = float(np.nanmedian(lod95)) if np.isfinite(lod95).any() else math.nan
    for name in ("distance", "avg_distance"):
        lines = spread_lines(attributes[name])
        if math.isfinite(median_lod):
            lines.update({tr("−LoD95 (median)"): -median_lod, tr("+LoD95 (median)"): median_lod})
        for log_counts in (False, True):
            report.add_histogram(
                name, attributes[name], "m", lines=lines, diverging=True, log_counts=log_counts
            )
    report.add_heading(tr("Levels of detection"))
    for name in ("lod95", "lod95_m3c2"):
        report.add_histogram(name, attributes[name], "m")
    return report


def significance_rows(attributes: dict) -> list[list]:
    """One row per significance attribute present: its rule, how many points are
    significant, how many have both a distance and that LoD (the others cannot be), and
    the share in %."""
    rows = []
    distance = np.asarray(attributes["distance"], dtype=float)
    for name, (lod_name, rule) in SIGNIFICANCE_CRITERIA.items():
        if name not in attributes or lod_name not in attributes:
            continue
        valid = np.isfinite(distance) & np.isfinite(np.asarray(attributes[lod_name], float))
        count = int(np.count_nonzero(np.asarray(attributes[name])[valid]))
        total = int(np.count_nonzero(valid))
        share = 100.0 * count / total if total else None
        rows.append([name, f"|distance| > {lod_name}: {tr(rule)}", count, total, share])
    return rows


def spread_lines(values) -> dict[str, float]:
    """Mean and mean ± σ of the finite ``values``, as histogram lines ({} when none)."""
    arr = np.asarray(values, dtype=float)
    finite = arr[np.isfinite(arr)]
    if finite.size == 0:
        return {}
    mean, std = float(finite.mean()), float(finite.std())
    return {tr("mean"): mean, "−σ": mean - std, "+σ": mean + std}


def lod_report(source: str, settings: LodSettings, result: LodResult, stable_values) -> Report:
    """Histogram of the stable distances with mean and ±σ, statistics per polygon."""
    report = Report(tr("Level of Detection"), subtitle=source)
    report.add_parameters({**settings.metadata(), tr("level of detection (m)"): result.lod})
    mean, std, lod = result.mean, result.std, result.lod
    for log_counts in (False, True):
        report.add_histogram(
            settings.field,
            stable_values,
            "m",
            lines={tr("mean"): mean, "−σ": mean - std, "+σ": mean + std, "−LoD": -lod, "+LoD": lod},
            diverging=True,
            log_counts=log_counts,
        )
    columns = ["points", "valid", "no_data", "mean", "std", "rmse", "p95_abs", "median"]
    statistics = result.statistics
    rows = [
        [name] + [part[c] for c in columns]
        for name, part in zip(result.names, statistics["polygons"])
    ]
    rows.append([tr("all stable areas")] + [statistics["overall"][c] for c in columns])
    report.add_table(
        [tr("area")] + columns,
        rows,
        caption=tr(
            "Statistics of '{field}' (m) per stable polygon and overall. A polygon whose σ or "
            "mean stands out from the others is probably not stable."
        ).format(field=settings.field),
    )
    return report


def zones_report(
    source: str,
    settings: ZoneSettings,
    field: str,
    lod: float,
    result: ClusterResult,
    totals: dict,
    survey: Survey,
    values: np.ndarray,
) -> Report:
    """The thesis' tables 3–4, a map of the zones, their volumes with uncertainty
    (± LoD × area) and totals per sign, and the distribution of ``values`` (m, the
    attribute ``field`` of ``survey``) in each zone."""
    report = Report(tr("Cluster Zones"), subtitle=source)
    report.add_parameters({**settings.metadata(), "field": field, "lod": lod})
    report.add_table(
        [
            tr("sign"),
            tr("significant points"),
            tr("link distance (m)"),
            tr("zones"),
            tr("clusters dropped (too small)"),
        ],
        [
            [
                tr(KIND[sign]),
                result.n_significant[sign],
                result.link_distance[sign],
                zones_of_sign(result, sign),
                result.dropped_small[sign],
            ]
            for sign in (-1, 1)
        ],
        caption=tr(
            "Clustering: link distance = F × mean nearest-neighbour distance of the "
            "significant points of that sign"
        ),
    )
    report.add_table(
        [tr("sign"), tr("zones"), tr("area (m²)"), tr("volume (m³)"), tr("± volume (m³)")],
        [
            [
                tr(KIND[sign]),
                totals[f"{label}_ZONES"],
                totals[f"{label}_AREA"],
                totals[f"{label}_VOLUME"],
                sum(volume_error(zone, lod) for zone in result.zones if zone.sign == sign),
            ]
            for sign, label in ((-1, "NEGATIVE"), (1, "POSITIVE"))
        ],
        caption=tr(
            "Zones per sign; ± volume = LoD × area summed over the zones (the error volume "
            "of a DEM of difference, as GCD reports it)"
        ),
    )
    if not result.zones:
        report.add_paragraph(no_zone_reason(result, settings, lod, field))
    else:
        crs = survey.crs.name if survey.crs else tr("CRS unknown, coordinates taken as metres")
        report.add_heading(tr("Zone map"))
        report.add_zone_map(
            [
                {
                    "ring": zone.ring,
                    "sign": zone.sign,
                    "area_m2": zone.area_m2,
                    "zone_id": zone.zone_id,
                }
                for zone in result.zones
            ],
            crs_name=crs,
            caption=tr("Map of the zones (outline on each zone's plane, seen from above)"),
        )
        report.add_heading(tr("Zones"))
        _zone_table(report, result)
        _volume_table(report, result, survey, lod)
        report.add_heading(tr("Change in each zone"))
        _distribution_table(report, result, values, field)
        report.add_bar_chart(
            [str(zone.zone_id) for zone in result.zones],
            [float(zone.area_m2) for zone in result.zones],
            unit="m²",
            colors=["#2166ac" if zone.sign < 0 else "#b2182b" for zone in result.zones],
            caption=tr("Area of each zone (blue: negative, red: positive)"),
        )
    if result.degenerate:
        report.add_table(
            [tr("points"), tr("why it was not drawn")],
            [[zone.get("n_points", ""), tr(zone.get("reason", ""))] for zone in result.degenerate],
            caption=tr("Degenerate zones"),
        )
    return report


def _zone_table(report: Report, result: ClusterResult) -> None:
    """One row per zone, as the thesis' tables 3–4."""
    headers = [
        tr("zone"),
        tr("kind"),
        tr("points"),
        tr("area (m²)"),
        tr("map area (m²)"),
        tr("volume (m³)"),
        tr("mean d (m)"),
        tr("min d (m)"),
        tr("max d (m)"),
        tr("azimuth (°)"),
        tr("slope (°)"),
    ]
    rows = [
        [
            zone.zone_id,
            tr(KIND[zone.sign]),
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
    report.add_table(headers, rows, caption=tr("Zones (as the thesis' tables 3–4)"))


def _volume_table(report: Report, result: ClusterResult, survey: Survey, lod: float) -> None:
    """Each zone's centroid (file units), true and map areas, volume and its uncertainty."""
    centroids = survey.to_file_units(np.asarray([zone.centroid for zone in result.zones]))
    rows = [
        [
            zone.zone_id,
            float(x),
            float(y),
            float(z),
            zone.area_m2,
            zone.map_area_m2,
            zone.volume_m3,
            volume_error(zone, lod),
        ]
        for zone, (x, y, z) in zip(result.zones, centroids)
    ]
    report.add_table(
        [
            tr("zone"),
            tr("centroid x"),
            tr("centroid y"),
            tr("centroid z"),
            tr("area (m²)"),
            tr("map area (m²)"),
            tr("volume (m³)"),
            tr("± volume (m³)"),
        ],
        rows,
        caption=tr(
            "Centroids (in the cloud's coordinates), true area (on the zone's plane) and map "
            "area (horizontal projection), volume and its uncertainty LoD × area (LoD = {lod:g} m)"
        ).format(lod=lod),
    )


def _distribution_table(report: Report, result: ClusterResult, values, field: str) -> None:
    """Percentiles of ``values`` (m) over the points of each zone."""
    values = np.asarray(values, dtype=float)
    rows = []
    for zone in result.zones:
        inside = values[zone.member_index]
        inside = inside[np.isfinite(inside)]
        percentiles = np.percentile(inside, [5, 25, 50, 75, 95]) if inside.size else [None] * 5
        rows.append(
            [zone.zone_id, tr(KIND[zone.sign]), int(inside.size), *map(_number, percentiles)]
        )
    report.add_table(
        [tr("zone"), tr("kind"), tr("points"), "P5 (m)", "P25 (m)", tr("median (m)")]
        + ["P75 (m)", "P95 (m)"],
        rows,
        caption=tr("Distribution of '{field}' over the points of each zone").format(field=field),
    )


def _number(value):
    return None if value is None else float(value)


def series_report(series: SeriesResult, settings: SeriesSettings) -> Report:
    """A first page with each zone's latest alert level, then the periods, the evolution
    sheet (rates and alert levels) and one chart per zone of its displacement over time."""
    paths, dates = series.paths, series.dates
    report = Report(tr("Change Series"), subtitle=", ".join(os.path.basename(p) for p in paths))
    report.add_heading(tr("Latest alert levels"))
    latest = latest_rows(series.rows)
    if latest:
        report.add_table(
            [tr("zone"), tr("kind"), tr("last period"), tr("to"), tr("rate (mm/h)")]
            + [tr("cumulative (m)"), tr("alert")],
            [
                [
                    row["track_id"],
                    tr(KIND[row["sign"]]),
                    row["period"],
                    row["end_date"],
                    row["interval_rate_mm_per_h"],
                    row["cumulative_dist_m"],
                    tr(row["alert"]) if row["alert"] else tr("no thresholds given"),
                ]
                for row in latest
            ],
            caption=tr(
                "Each zone followed across the periods, at the last period it was found in: "
                "its current rate (interval rate, mm/h) and the alert level of that rate "
                "(pre-alarm above {pre_alarm}, alarm above {alarm})"
            ).format(pre_alarm=_threshold(settings.pre_alarm), alarm=_threshold(settings.alarm)),
        )
    else:
        report.add_paragraph(tr("No zone exceeds the level of detection in any period."))
    report.add_heading(tr("Surveys and periods"))
    report.add_parameters(settings.metadata())
    report.add_table(
        [tr("survey"), tr("date")],
        [[os.path.basename(p), d.isoformat()] for p, d in zip(paths, dates)],
        caption=tr("Surveys in date order"),
    )
    report.add_table(
        [tr("period"), tr("from"), tr("to"), tr("days"), "LoD (m)"],
        [
            [p.label, p.start.isoformat(), p.end.isoformat(), p.days, lod]
            for p, lod in zip(series.periods, series.lods)
        ],
        caption=tr("Periods"),
    )
    if series.registration_errors:
        report.add_table(
            [tr("survey"), tr("registration error (m)")],
            [[os.path.basename(p), e] for p, e in series.registration_errors.items()],
            caption=tr("Each later survey registered onto the reference on the stable areas first"),
        )
    report.add_heading(tr("Zone evolution"))
    headers = list(EVOLUTION_FIELDS)
    report.add_table(
        headers,
        [[row[name] for name in headers] for row in series.rows],
        caption=tr(
            "Zone evolution: rate = mean distance ÷ days of the period; cumulative = "
            "displacement since the first survey; -1 = detachment / depletion, 1 = "
            "deformation / accumulation."
        ),
    )
    for track, rows in tracks(series.rows).items():
        label = tr("zone {zone} ({kind})").format(zone=track, kind=tr(KIND[rows[0]["sign"]]))
        report.add_line_chart(
            {
                label: (
                    [dates[0]] + [datetime.date.fromisoformat(r["end_date"]) for r in rows],
                    [0.0] + [r["cumulative_dist_m"] for r in rows],
                )
            },
            tr("survey date"),
            tr("cumulative mean displacement (m)"),
            caption=tr("Cumulative displacement of {zone} since the first survey").format(
                zone=label
            ),
        )
    return report


def tracks(rows: list[dict]) -> dict[int, list[dict]]:
    """The evolution rows of each followed zone (track id), in period order."""
    grouped: dict[int, list[dict]] = {}
    for row in rows:
        grouped.setdefault(row["track_id"], []).append(row)
    return grouped


def latest_rows(rows: list[dict]) -> list[dict]:
    """The last evolution row of each followed zone, alarms first, then by track id."""
    order = {"alarm": 0, "pre-alarm": 1}
    last = [track_rows[-1] for track_rows in tracks(rows).values()]
    return sorted(last, key=lambda row: (order.get(row["alert"], 2), row["track_id"]))


def _threshold(rate) -> str:
    return tr("— (not given)") if rate is None else f"{rate:g} mm/h"


def registration_report(source: str, settings, result) -> Report:
    """Co-registration: the matrix, the rotation angles and translation, the residuals'
    histograms before and after, the residuals per stable polygon and the convergence curve
    (``result`` a :class:`~.registration.Coregistration`)."""
    fit = result.fit
    report = Report(tr("Co-registration"), subtitle=source)
    report.add_parameters(
        {
            **settings.metadata(),
            tr("RMS before (m)"): fit.rms_before,
            tr("RMS after (m)"): fit.rms_after,
            tr("registration error (m, 95 % bound over the survey)"): fit.registration_error,
            tr("motion applied"): tr("yes") if fit.applied else tr("no"),
            tr("iterations"): fit.iterations,
            tr("fitted points"): fit.driving_points,
        }
    )
    for text in fit_warnings(fit):
        report.add_paragraph(text)
    _add_motion_uncertainty(report, fit.uncertainty)
    report.add_table(
        [tr("row"), "1", "2", "3", "4"],
        [[str(i + 1), *map(float, row)] for i, row in enumerate(result.matrix_file)],
        caption=tr(
            "Transformation (TRANSFORM, in the compared cloud's file units): moved point "
            "= matrix × (x, y, z, 1)"
        ),
    )
    report.add_table(
        ["", "x", "y", "z"],
        [
            [tr("rotation about (°)"), *map(float, fit.rotation_deg)],
            [tr("translation of the origin (m)"), *map(float, fit.translation)],
            [tr("motion of the stable points' centroid (m)"), *map(float, fit.centroid_shift)],
        ],
        caption=tr("The motion in metres: R = Rz · Ry · Rx"),
    )
    for label, values in (
        (tr("residual before"), fit.residuals_before),
        (tr("residual after"), fit.residuals_after),
    ):
        report.add_histogram(label, values, "m", diverging=True)
    columns = ["mean", "std", "rmse"]
    rows = []
    for number, name in enumerate(result.names):
        before, after = result.before["polygons"][number], result.after["polygons"][number]
        rows.append(
            [name, before["valid"]] + [before[c] for c in columns] + [after[c] for c in columns]
        )
    report.add_table(
        [
            tr("area"),
            tr("points"),
            tr("mean before"),
            tr("σ before"),
            tr("RMSE before"),
            tr("mean after"),
            tr("σ after"),
            tr("RMSE after"),
        ],
        rows,
        caption=tr(
            "Residuals (m) per stable polygon, before and after. A polygon whose mean or σ "
            "after the fit stands out from the others has probably moved: leave it out."
        ),
    )
    curve = fit.rms_curve
    report.add_line_chart(
        {"RMS": (list(range(len(curve))), [float(v) for v in curve])},
        tr("iteration"),
        tr("RMS of the residuals (m)"),
        caption=tr("Convergence: RMS of the fitted residuals before each step and after the last"),
    )
    return report


def _add_motion_uncertainty(report: Report, uncertainty) -> None:
    """The standard errors of the motion's rotations and shifts, and its test."""
    if uncertainty is None:
        return
    error = np.sqrt(np.clip(np.diag(uncertainty.covariance), 0.0, None))
    rows = []
    if error.size == 6:
        rows.append([tr("rotation about (°)"), *map(float, np.degrees(error[:3]))])
    rows.append([tr("shift of the fitted points' centroid (m)"), *map(float, error[-3:])])
    report.add_table(
        ["", "x", "y", "z"],
        rows,
        caption=tr(
            "Standard errors of the motion (from the fit's normal equations, residuals "
            "correlated within {effect:.2g} points counted once; 0 for directions the stable "
            "areas do not determine). Test of the motion: {statistic:.3g} against {limit:.3g} "
            "at 95 % — the motion is applied only above it, when it improves the fit "
            "significantly."
        ).format(
            effect=uncertainty.design_effect,
            statistic=uncertainty.statistic,
            limit=uncertainty.limit,
        ),
    )


def cleaning_report(source: str, settings, result) -> Report:
    """Cleaning: the points removed per reason (``result`` an engine CleaningResult)."""
    from ..engine.cleaning import Reason

    report = Report(tr("Clean Cloud"), subtitle=source)
    report.add_parameters({**settings.metadata(), tr("outlier limit (m)"): result.outlier_limit})
    total = max(sum(result.counts.values()), 1)
    report.add_table(
        [tr("reason"), tr("points"), tr("share")],
        [
            [tr(REASON_NAMES[why]), result.counts[why], f"{result.counts[why] / total:.2%}"]
            for why in Reason
        ],
        caption=tr("Points kept and removed per reason (the first filter that removed a point)"),
    )
    return report

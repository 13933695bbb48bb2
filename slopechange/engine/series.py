"""Epoch series: periods, zones followed across periods, rates and alert levels.

San Leo had five scans, each compared with the first (the thesis' periods A–D, 5.1.4); an
early-warning bulletin needs each zone's rate per period and its alert level (the
Calatabiano procedure at the end of the thesis: ordinary, pre-alarm 0.5–1.0 mm/h, alarm
above 1.0 mm/h).
"""

from __future__ import annotations

import datetime
import string
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..i18n import tr, translatable

#: a zone joins a track when at least this fraction of one of them lies on the other
MIN_OVERLAP = 0.2


@dataclass
class Period:
    """One comparison of the series: epoch ``reference`` against epoch ``compared``."""

    label: str
    reference: int
    compared: int
    start: datetime.date
    end: datetime.date

    @property
    def days(self) -> int:
        """Length of the period in days."""
        return (self.end - self.start).days


def epoch_order(dates: list[datetime.date]) -> list[int]:
    """Indices of the epochs sorted by survey date; ValueError when two share a date."""
    order = sorted(range(len(dates)), key=lambda index: dates[index])
    for first, second in zip(order, order[1:]):
        if dates[first] == dates[second]:
            raise ValueError(
                tr(
                    "Two epochs have the same survey date ({date}): a rate needs time between "
                    "them. Check the dates (DATES parameter or file headers)."
                ).format(date=dates[first].isoformat())
            )
    return order


def make_periods(dates: list[datetime.date], mode: str) -> list[Period]:
    """The periods of epochs already in date order: each against the first (``"reference"``,
    the thesis' periods A, B, C…) or each against the one before (``"previous"``)."""
    if mode not in ("reference", "previous"):
        raise ValueError(f"Unknown series mode '{mode}': use 'reference' or 'previous'.")
    periods = []
    for index in range(1, len(dates)):
        reference = 0 if mode == "reference" else index - 1
        periods.append(Period(_label(index - 1), reference, index, dates[reference], dates[index]))
    return periods


def _label(index: int) -> str:
    """A, B, …, Z, AA, AB, …"""
    letters = string.ascii_uppercase
    return letters[index] if index < 26 else _label(index // 26 - 1) + letters[index % 26]


class _Footprint:
    """A zone's points (n, 3, m), their bounding box and, once asked, their k-d tree."""

    def __init__(self, sign: int, points: np.ndarray):
        self.sign, self.points = sign, points
        self.low = points.min(axis=0) if len(points) else np.full(3, np.inf)
        self.high = points.max(axis=0) if len(points) else np.full(3, -np.inf)
        self._tree = None

    @property
    def tree(self) -> cKDTree:
        if self._tree is None:
            self._tree = cKDTree(self.points)
        return self._tree

    def near_share(self, other: _Footprint, tolerance: float) -> float:
        """The fraction of these points lying within ``tolerance`` (m) of ``other``'s."""
        distances = other.tree.query(self.points, distance_upper_bound=tolerance)[0]
        return float(np.isfinite(distances).mean())


def zone_overlap(first: np.ndarray, second: np.ndarray, tolerance: float) -> float:
    """The larger of the fractions of each zone's points (n, 3) lying within ``tolerance``
    (m) of the other zone's points: 1 when one zone covers the other."""
    return _overlap(_Footprint(0, first), _Footprint(0, second), tolerance)


def _overlap(first: _Footprint, second: _Footprint, tolerance: float) -> float:
    """:func:`zone_overlap` of two footprints."""
    if len(first.points) == 0 or len(second.points) == 0:
        return 0.0
    return max(first.near_share(second, tolerance), second.near_share(first, tolerance))


def track_zones(
    zones_per_period: list[list[tuple[int, np.ndarray]]], tolerance: float
) -> list[list[int]]:
    """Follow zones across periods: for each period, the track id (1, 2, …) of each of its
    zones, given as ``(sign, points)``. A zone continues the track of the same sign whose
    latest zone it overlaps most (at least MIN_OVERLAP, see :func:`zone_overlap`); each
    track takes at most one zone per period; the others start new tracks. Only zones whose
    boxes come within ``tolerance`` of each other are compared point by point."""
    tracks: list[_Footprint] = []  # the latest zone of each track
    ids_per_period = []
    for zones in zones_per_period:
        footprints = [_Footprint(sign, points) for sign, points in zones]
        signs = np.array([track.sign for track in tracks], dtype=np.int64)
        lows = np.array([track.low for track in tracks]).reshape(-1, 3)
        highs = np.array([track.high for track in tracks]).reshape(-1, 3)
        candidates = []
        for zone_index, zone in enumerate(footprints):
            near = (
                (signs == zone.sign)
                & (lows <= zone.high + tolerance).all(axis=1)
                & (zone.low <= highs + tolerance).all(axis=1)
            )
            for track_index in np.flatnonzero(near):
                overlap = _overlap(zone, tracks[track_index], tolerance)
                if overlap >= MIN_OVERLAP:
                    candidates.append((-overlap, zone_index, int(track_index)))
        ids = [0] * len(zones)
        taken = set()
        for _, zone_index, track_index in sorted(candidates):
            if ids[zone_index] == 0 and track_index not in taken:
                ids[zone_index] = track_index + 1
                taken.add(track_index)
        for zone_index, zone in enumerate(footprints):
            if ids[zone_index] == 0:
                tracks.append(zone)
                ids[zone_index] = len(tracks)
            else:
                tracks[ids[zone_index] - 1] = zone
        ids_per_period.append(ids)
    return ids_per_period


def alert_level(rate_mm_per_hour: float, pre_alarm: float | None, alarm: float | None) -> str:
    """ "alarm" when |rate| (mm/h) exceeds ``alarm``, "pre-alarm" above ``pre_alarm``, else
    "ordinary"; "" when no threshold is given (Calatabiano levels, thesis annex)."""
    if pre_alarm is None and alarm is None:
        return ""
    speed = abs(rate_mm_per_hour)
    if alarm is not None and speed > alarm:
        return translatable("alarm")
    if pre_alarm is not None and speed > pre_alarm:
        return translatable("pre-alarm")
    return translatable("ordinary")


def evolution_rows(periods, zones_per_period, track_ids, lods, mode, pre_alarm=None, alarm=None):
    """The zone evolution table: one row per zone and period with its area (m²), mean
    distance (m), volume (m³), rate (m/day and mm/h: mean distance ÷ the period's days),
    cumulative displacement since the first epoch (m), the change since the zone's previous
    epoch with its rate (mm/h), the alert level of that latest rate, and the period's LoD (m).

    Against the reference, a period's rate averages everything since the first survey; the
    interval rate is the current speed, which is what an alert must follow."""
    rows = []
    cumulative: dict[int, float] = {}
    last_seen: dict[int, datetime.date] = {}
    for period, zones, ids, lod in zip(periods, zones_per_period, track_ids, lods):
        for zone, track in zip(zones, ids):
            rate_per_day = zone.mean_dist / period.days
            before = cumulative.get(track, 0.0)
            since = last_seen.get(track, period.start)
            if mode == "reference":
                cumulative[track] = zone.mean_dist
                interval_days = (period.end - since).days
            else:
                cumulative[track] = before + zone.mean_dist
                interval_days = period.days
            interval_change = cumulative[track] - before
            interval_rate = interval_change / interval_days * 1000.0 / 24.0
            last_seen[track] = period.end
            rows.append(
                {
                    "track_id": track,
                    "period": period.label,
                    "start_date": period.start.isoformat(),
                    "end_date": period.end.isoformat(),
                    "days": period.days,
                    "zone_id": zone.zone_id,
                    "sign": zone.sign,
                    "n_points": zone.n_points,
                    "area_m2": zone.area_m2,
                    "mean_dist_m": zone.mean_dist,
                    "volume_m3": zone.volume_m3,
                    "rate_m_per_day": rate_per_day,
                    "rate_mm_per_h": rate_per_day * 1000.0 / 24.0,
                    "cumulative_dist_m": cumulative[track],
                    "interval_days": interval_days,
                    "interval_change_m": interval_change,
                    "interval_rate_mm_per_h": interval_rate,
                    "alert": alert_level(interval_rate, pre_alarm, alarm),
                    "lod_m": lod,
                }
            )
    return rows

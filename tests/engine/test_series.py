"""Epoch series engine: date order, periods, zone tracking, rates and alert levels."""

import datetime
from types import SimpleNamespace

import numpy as np
import pytest

from slopechange.engine.series import (
    alert_level,
    epoch_order,
    evolution_rows,
    make_periods,
    track_zones,
    zone_overlap,
)

D = datetime.date


def test_epoch_order_sorts_and_refuses_equal_dates():
    assert epoch_order([D(2020, 1, 1), D(2022, 1, 1), D(2021, 1, 1)]) == [0, 2, 1]
    with pytest.raises(ValueError, match="same survey date"):
        epoch_order([D(2020, 1, 1), D(2020, 1, 1)])


def test_periods_against_the_reference_and_the_previous():
    dates = [D(2014, 3, 7), D(2014, 6, 11), D(2014, 12, 18), D(2015, 6, 3)]
    against_reference = make_periods(dates, "reference")
    assert [p.label for p in against_reference] == ["A", "B", "C"]
    assert [(p.reference, p.compared) for p in against_reference] == [(0, 1), (0, 2), (0, 3)]
    assert against_reference[0].days == 96  # the thesis' Period A: 96 days
    chained = make_periods(dates, "previous")
    assert [(p.reference, p.compared) for p in chained] == [(0, 1), (1, 2), (2, 3)]
    assert sum(p.days for p in chained) == (dates[-1] - dates[0]).days


def _blob(centre, radius=3.0, n=400, seed=0):
    rng = np.random.default_rng(seed)
    angle, r = rng.uniform(0, 2 * np.pi, n), radius * np.sqrt(rng.uniform(0, 1, n))
    return np.column_stack(
        [centre[0] + r * np.cos(angle), centre[1] + r * np.sin(angle), np.zeros(n)]
    )


def test_overlap_is_one_when_a_zone_covers_the_other_and_zero_when_apart():
    big, small = _blob((0, 0), 5.0, seed=1), _blob((0, 0), 2.0, seed=2)
    assert zone_overlap(small, big, 1.0) == pytest.approx(1.0)
    assert zone_overlap(big, _blob((50, 0), seed=3), 0.5) == 0.0


def test_track_zones_follows_by_overlap_and_sign():
    period_a = [(-1, _blob((0, 0), seed=1)), (1, _blob((30, 0), seed=2))]
    # period B lists the zones in another order, the scar has grown, a new zone appears,
    # and a positive zone sits where the scar is (must not join the scar's track)
    period_b = [
        (1, _blob((30, 0), seed=3)),
        (-1, _blob((0, 0), 4.0, seed=4)),
        (1, _blob((0, 0), 1.0, seed=5)),
        (-1, _blob((80, 0), seed=6)),
    ]
    assert track_zones([period_a, period_b], tolerance=1.0) == [[1, 2], [2, 1, 3, 4]]


def _overlap_by_brute_force(first, second, tolerance):
    """Every distance between the two zones' points."""
    apart = np.linalg.norm(first[:, None, :] - second[None, :, :], axis=2) <= tolerance
    return max(apart.any(axis=1).mean(), apart.any(axis=0).mean())


def _tracks_by_brute_force(zones_per_period, tolerance):
    """The tracks of :func:`track_zones` with every pair of zones compared point by point."""
    tracks, ids_per_period = [], []
    for zones in zones_per_period:
        candidates = sorted(
            (-overlap, zone, track)
            for zone, (sign, points) in enumerate(zones)
            for track, (track_sign, latest) in enumerate(tracks)
            if sign == track_sign
            and (overlap := _overlap_by_brute_force(points, latest, tolerance)) >= 0.2
        )
        ids, taken = [0] * len(zones), set()
        for _, zone, track in candidates:
            if not ids[zone] and track not in taken:
                ids[zone], _ = track + 1, taken.add(track)
        for zone, item in enumerate(zones):
            if ids[zone]:
                tracks[ids[zone] - 1] = item
            else:
                tracks.append(item)
                ids[zone] = len(tracks)
        ids_per_period.append(ids)
    return ids_per_period


def test_zones_whose_boxes_are_apart_by_less_than_the_tolerance_still_overlap():
    rng = np.random.default_rng(7)
    strip = np.column_stack([rng.uniform(0, 10, 300), rng.uniform(0, 0.5, 300), np.zeros(300)])
    beside = strip + [0.0, 0.9, 0.0]  # boxes 0.4 m apart
    assert zone_overlap(strip, beside, 1.0) == pytest.approx(
        _overlap_by_brute_force(strip, beside, 1.0)
    )
    assert zone_overlap(strip, beside, 1.0) > 0.2
    assert track_zones([[(1, strip)], [(1, beside)]], 1.0) == [[1], [1]]
    farther = beside + [0.0, 0.7, 0.0]
    assert zone_overlap(strip, farther, 1.0) == 0.0
    assert track_zones([[(1, strip)], [(1, farther)]], 1.0) == [[1], [2]]


def test_track_zones_equals_comparing_every_pair_point_by_point():
    """Many zones of both signs, some touching, over four periods: the same tracks as
    comparing every pair of zones by every point distance."""
    rng = np.random.default_rng(11)
    periods = []
    for period in range(4):
        zones = []
        for k in range(30):
            centre = rng.uniform(0, 40, 2)
            radius = rng.uniform(0.5, 3.0)
            sign = int(rng.choice([-1, 1]))
            zones.append((sign, _blob(centre, radius, int(rng.integers(5, 60)), period * 100 + k)))
        periods.append(zones)
    tracks = track_zones(periods, tolerance=0.8)
    assert tracks == _tracks_by_brute_force(periods, 0.8)
    assert max(max(ids) for ids in tracks) < 4 * 30  # some zones did join a track


@pytest.mark.parametrize(
    "rate, expected", [(0.2, "ordinary"), (-0.7, "pre-alarm"), (1.5, "alarm"), (0.5, "ordinary")]
)
def test_alert_levels_of_calatabiano(rate, expected):
    assert alert_level(rate, pre_alarm=0.5, alarm=1.0) == expected


def test_no_thresholds_no_alert():
    assert alert_level(10.0, None, None) == ""


def test_evolution_rates_are_distance_over_days_and_cumulate_when_chained():
    dates = [D(2020, 1, 1), D(2020, 1, 11), D(2020, 1, 31)]
    zone = SimpleNamespace(zone_id=1, sign=-1, n_points=50, area_m2=10.0, volume_m3=-5.0)
    zones = [
        [SimpleNamespace(**vars(zone), mean_dist=-0.5)],
        [SimpleNamespace(**vars(zone), mean_dist=-0.2)],
    ]
    chained = evolution_rows(
        make_periods(dates, "previous"), zones, [[1], [1]], [0.1, 0.1], "previous"
    )
    assert [row["rate_m_per_day"] for row in chained] == pytest.approx([-0.05, -0.01])
    assert chained[1]["rate_mm_per_h"] == pytest.approx(-0.01 * 1000 / 24)
    assert [row["cumulative_dist_m"] for row in chained] == pytest.approx([-0.5, -0.7])
    from_reference = evolution_rows(
        make_periods(dates, "reference"), zones, [[1], [1]], [0.1, 0.2], "reference"
    )
    assert [row["days"] for row in from_reference] == [10, 30]
    assert [row["cumulative_dist_m"] for row in from_reference] == pytest.approx([-0.5, -0.2])
    assert [row["lod_m"] for row in from_reference] == [0.1, 0.2]
    # the latest speed: −0.5 m in 10 days, then +0.3 m in the next 20 days
    assert [row["interval_change_m"] for row in from_reference] == pytest.approx([-0.5, 0.3])
    assert [row["interval_days"] for row in from_reference] == [10, 20]
    assert from_reference[1]["interval_rate_mm_per_h"] == pytest.approx(0.3 / 20 * 1000 / 24)
    assert [row["interval_change_m"] for row in chained] == pytest.approx([-0.5, -0.2])

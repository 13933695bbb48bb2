"""Time of following zones across the periods of a Change Series
(:func:`slopechange.engine.series.track_zones`) against comparing every pair of
zones of the same sign point by point (:func:`..series.zone_overlap` per pair, as the
tracking did before it compared only zones whose boxes come within the tolerance), and
whether both give the same tracks.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_zone_tracking.py [zones per period]
[points per zone] [periods]`` (default 300 zones of 3,000 points over 2 periods: about the
zones of a 10 M-point survey pair with the bench's 300 discs of change). The zones are
discs (radius 2–6 m) scattered over a 500 m square, each period's discs moved by up to
1 m; the tolerance is 0.5 m.
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from slopechange.engine.series import MIN_OVERLAP, track_zones, zone_overlap  # noqa: E402

TOLERANCE = 0.5


def periods_of_discs(zones: int, points: int, periods: int) -> list:
    """``periods`` lists of ``(sign, points)`` discs, the same discs moving a little."""
    rng = np.random.default_rng(3)
    centres = rng.uniform(0, 500, (zones, 2))
    radii = rng.uniform(2, 6, zones)
    signs = rng.choice([-1, 1], zones)
    out = []
    for _ in range(periods):
        centres = centres + rng.uniform(-1, 1, centres.shape)
        discs = []
        for centre, radius, sign in zip(centres, radii, signs):
            angle, r = (
                rng.uniform(0, 2 * np.pi, points),
                radius * np.sqrt(rng.uniform(0, 1, points)),
            )
            xyz = np.column_stack([centre[0] + r * np.cos(angle), centre[1] + r * np.sin(angle)])
            discs.append((int(sign), np.column_stack([xyz, rng.normal(0, 0.05, points)])))
        out.append(discs)
    return out


def every_pair(zones_per_period: list) -> int:
    """Compare every same-sign pair of a period's zones with the previous period's zones
    point by point; the number of pairs at least MIN_OVERLAP."""
    joined = 0
    for before, after in zip(zones_per_period, zones_per_period[1:]):
        for sign, points in after:
            for other_sign, other in before:
                if sign == other_sign:
                    joined += zone_overlap(points, other, TOLERANCE) >= MIN_OVERLAP
    return joined


def main(zones: int, points: int, periods: int) -> None:
    data = periods_of_discs(zones, points, periods)
    start = time.perf_counter()
    tracks = track_zones(data, TOLERANCE)
    tracking = time.perf_counter() - start
    start = time.perf_counter()
    joined = every_pair(data)
    pairs = time.perf_counter() - start
    continued = sum(len(ids) for ids in tracks) - max(max(ids) for ids in tracks)
    print(
        f"{periods} periods x {zones} zones x {points} points: track_zones {tracking:.2f} s; "
        f"every pair point by point {pairs:.2f} s ({pairs / tracking:.0f} x); "
        f"{continued} zones continue a track, {joined} pairs overlap"
    )


if __name__ == "__main__":
    arguments = [int(value) for value in sys.argv[1:]]
    main(*(arguments + [300, 3000, 2][len(arguments) :]))

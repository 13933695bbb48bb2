"""Benchmark of Cleaning on the synthetic rough slope with planted outliers.

1 % of the points get class 5 (vegetation), 0.1 % are lifted 3 m (outliers) and 0.05 % are
scattered 1–2 m above the slope (isolated). Cleaning keeps class 2, runs statistical outlier
removal (k = 8, n = 2) and removes isolated points (N = 3 within 0.3 m). Prints the time of
each filter, of the whole cleaning, and the counts per reason.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_cleaning.py [millions ...]`` (default 1).
"""

from __future__ import annotations

import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402
from synthetic import rough_slope  # noqa: E402

from slopechange.engine.cleaning import (  # noqa: E402
    CleaningSettings,
    clean,
    isolated_points,
    statistical_outliers,
)

SETTINGS = CleaningSettings(
    classes=(2,),
    outlier_neighbours=8,
    outlier_std_ratio=2.0,
    isolated_neighbours=3,
    isolated_radius=0.3,
)


def planted(count: int, seed: int = 0):
    """The slope, its classification, and the planted outliers and isolated points."""
    rng = np.random.default_rng(seed)
    xyz = rough_slope(count, seed)
    classification = np.full(count, 2, dtype=np.uint8)
    classification[rng.choice(count, count // 100, replace=False)] = 5
    xyz[rng.choice(count, count // 1000, replace=False), 2] += 3.0
    lifted = rng.choice(count, count // 2000, replace=False)
    xyz[lifted, 2] += rng.uniform(1.0, 2.0, lifted.size)
    return xyz, classification


def main(sizes: list[float]) -> None:
    xyz, classification = planted(5000)
    start = time.perf_counter()
    clean(xyz, SETTINGS, classification)
    print(f"compile / cache load + tiny run: {time.perf_counter() - start:.2f} s")
    for millions in sizes:
        xyz, classification = planted(int(millions * 1e6))
        start = time.perf_counter()
        statistical_outliers(xyz, SETTINGS.outlier_neighbours, SETTINGS.outlier_std_ratio)
        outliers = time.perf_counter() - start
        start = time.perf_counter()
        isolated_points(xyz, SETTINGS.isolated_neighbours, SETTINGS.isolated_radius)
        isolated = time.perf_counter() - start
        start = time.perf_counter()
        result = clean(xyz, SETTINGS, classification)
        elapsed = time.perf_counter() - start
        counts = ", ".join(f"{why.name.lower()} {n:,}" for why, n in result.counts.items())
        print(
            f"{millions:g} M points: cleaning {elapsed:.2f} s "
            f"(alone: outliers k = 8 {outliers:.2f} s, isolated N = 3 {isolated:.2f} s); {counts}"
        )


if __name__ == "__main__":
    main([float(a) for a in sys.argv[1:]] or [1.0])

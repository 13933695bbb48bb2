"""Benchmark of Morphometry (all attributes) on the synthetic rough slope.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_morphometry.py [millions ...]``
(default 1 and 10). Prints the compile time, run time and peak memory for each size.
"""

from __future__ import annotations

import os
import resource
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numpy as np  # noqa: E402
from synthetic import rough_slope  # noqa: E402

from slopechange.engine.morphometry import morphometry  # noqa: E402


def peak_gb() -> float:
    """Peak resident memory of this process so far (GB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2


def main(sizes: list[float]) -> None:
    start = time.perf_counter()
    morphometry(rough_slope(2000), 1.0)
    print(f"compile / cache load + tiny run: {time.perf_counter() - start:.2f} s")
    for millions in sizes:
        xyz = rough_slope(int(millions * 1e6))
        start = time.perf_counter()
        result = morphometry(xyz, 1.0)
        elapsed = time.perf_counter() - start
        print(
            f"{millions:g} M points, R = 1 m: {elapsed:.2f} s, "
            f"median neighbours {np.median(result['neighbours']):.0f}, "
            f"median roughness {np.nanmedian(result['roughness']):.4f} m, "
            f"peak RSS {peak_gb():.2f} GB"
        )
        del xyz, result


if __name__ == "__main__":
    main([float(a) for a in sys.argv[1:]] or [1.0, 10.0])

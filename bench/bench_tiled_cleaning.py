"""Whole-process time and peak memory of Clean Cloud through ``qgis_process``, tiled at the
default memory limit (2 GB) against the run in memory, every filter but classes and
returns on (statistical outliers k = 8, n = 3; isolated points N = 3 within 0.5 m).

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_tiled_cleaning.py [millions]`` (default
5). Writes the synthetic rough slope (bench/synthetic.py) with 0.1 % of its points lifted
0.5–3 m (outliers) as LAZ into a temporary folder (``TMPDIR``), runs each case under
``/usr/bin/time -v`` and prints the wall time and the maximum resident memory of the whole
``qgis_process``, the tiled run's log line (tiles, peak memory) and the points each run
kept and removed (read from the outputs' headers: the two runs must agree).
"""

from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import laspy  # noqa: E402
import numpy as np  # noqa: E402
from bench_tiled import environment, timed, write_laz  # noqa: E402
from synthetic import rough_slope  # noqa: E402


def main(millions: float) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        count = int(millions * 1e6)
        xyz = rough_slope(count, 0)
        rng = np.random.default_rng(1)
        lifted = rng.choice(count, count // 1000, replace=False)
        xyz[lifted, 2] += rng.uniform(0.5, 3.0, lifted.size)
        survey = os.path.join(folder, "survey.laz")
        write_laz(survey, xyz)
        del xyz
        env = environment(os.path.join(folder, "profile"))
        filters = ["SOR_NEIGHBOURS=8", "SOR_STD_RATIO=3", "MIN_NEIGHBOURS=3", "RADIUS=0.5"]
        for label, limit in {"tiled, MEMORY_LIMIT=2": "2", "in memory": "1000"}.items():
            kept = os.path.join(folder, f"kept_{limit}.copc.laz")
            removed = os.path.join(folder, f"removed_{limit}.copc.laz")
            arguments = [f"INPUT={survey}", *filters, f"OUTPUT={kept}", f"REMOVED={removed}"]
            wall, peak, code, tiles = timed(
                env, ["slopechange:cleancloud", "--", *arguments, f"MEMORY_LIMIT={limit}"]
            )
            points = [laspy.open(path).header.point_count for path in (kept, removed)]
            print(
                f"cleancloud {millions:g} M points, {label}: {wall:.1f} s, peak RSS "
                f"{peak:.2f} GB, exit {code}, kept {points[0]:,}, removed {points[1]:,} {tiles}"
            )
            for path in (kept, removed):
                os.remove(path)


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)

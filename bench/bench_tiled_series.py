"""Whole-process time and peak memory of Change Series through ``qgis_process``, tiled
against the run in memory, and whether both give the same evolution table.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_tiled_series.py [millions] [memory limit
GB] [rounds]`` (default: 3 M points per survey, the default limit of 2 GB, 1 round; the
rounds run in turn: tiled, in memory, tiled, in memory…, each pair's ratio printed).
Three surveys of the synthetic rough slope (bench/synthetic.py; the later two with the
scar and the bulge) as LAZ, a stable square in a corner, each survey against the
reference; each case runs under ``/usr/bin/time -v`` (see bench_tiled.py) and prints its
wall time, the maximum resident memory of the whole ``qgis_process`` and the tiled run's
log line.
"""

from __future__ import annotations

import csv
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from bench_tiled import environment, timed, write_laz  # noqa: E402
from synthetic import DENSITY, rough_slope  # noqa: E402


def stable_square(path: str, side: float) -> None:
    """A stable polygon over the first tenth of the slope (away from the scar and bulge)."""
    x0, y0, size = 500_000.0, 5_000_000.0, 0.1 * side
    ring = [[x0, y0], [x0 + size, y0], [x0 + size, y0 + size], [x0, y0 + size], [x0, y0]]
    feature = {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon"}}
    feature["geometry"]["coordinates"] = [ring]
    with open(path, "w", encoding="utf-8") as file:
        json.dump({"type": "FeatureCollection", "features": [feature]}, file)


def main(millions: float, limit: float, rounds: int = 1) -> None:
    with tempfile.TemporaryDirectory() as folder:
        count = int(millions * 1e6)
        surveys = [os.path.join(folder, f"s{k}.laz") for k in range(3)]
        for seed, path in enumerate(surveys):
            write_laz(path, rough_slope(count, seed, changed=seed > 0))
        stable = os.path.join(folder, "stable.geojson")
        stable_square(stable, (count / DENSITY) ** 0.5)
        env = environment(os.path.join(folder, "profile"))
        tables, walls = {}, []
        cases = [("tiled", limit), ("in memory", 1000.0)] * rounds
        for turn, (label, memory) in enumerate(cases):
            out = os.path.join(folder, f"{label.replace(' ', '_')}_{turn}")
            wall, peak, code, tiles = timed(
                env,
                [
                    "slopechange:changeseries",
                    "--",
                    f"REFERENCE={surveys[0]}",
                    f"EPOCHS={surveys[1]}",
                    f"EPOCHS={surveys[2]}",
                    "DATES=2021-06-01,2022-06-01,2023-06-01",
                    f"STABLE_AREAS={stable}",
                    "MAX_LENGTH=3",
                    "LOD_METHOD=1",
                    f"OUTPUT_FOLDER={out}",
                    f"ZONES={out}/zones.gpkg",
                    f"EVOLUTION={out}/evolution.csv",
                    f"MEMORY_LIMIT={memory:g}",
                ],
            )
            walls.append(wall)
            print(
                f"changeseries 3 × {millions:g} M points, {label} (MEMORY_LIMIT={memory:g}): "
                f"{wall:.1f} s, peak RSS {peak:.2f} GB, exit {code} {tiles}",
                flush=True,
            )
            if code == 0:
                with open(os.path.join(out, "evolution.csv"), encoding="utf-8") as table:
                    tables[label] = list(csv.DictReader(table))
        ratios = [walls[k] / walls[k + 1] for k in range(0, len(walls), 2)]
        print("tiled / in memory per round: " + ", ".join(f"{r:.2f}" for r in ratios))
        if len(tables) == 2:
            same = [
                (a["track_id"], a["n_points"], a["lod_m"], a["alert"])
                == (b["track_id"], b["n_points"], b["lod_m"], b["alert"])
                for a, b in zip(tables["tiled"], tables["in memory"])
            ]
            rows = len(tables["tiled"]), len(tables["in memory"])
            equal = all(same) and rows[0] == rows[1]
            print(f"evolution rows {rows[0]} / {rows[1]}, equal: {equal}")


if __name__ == "__main__":
    arguments = sys.argv[1:]
    main(
        float(arguments[0]) if arguments else 3.0,
        float(arguments[1]) if len(arguments) > 1 else 2.0,
        int(arguments[2]) if len(arguments) > 2 else 1,
    )

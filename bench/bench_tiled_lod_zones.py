"""Whole-process time and peak memory of Level of Detection and Cluster Zones through
``qgis_process``, tiled against the run in memory, in turn (tiled, in memory, tiled, in
memory), and whether both give the same numbers and zones.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_tiled_lod_zones.py [millions] [memory
limit GB] [rounds] [las|copc]`` (default: 10 M points, the default limit of 2 GB, 2 rounds,
COPC input as Normal Distance writes it). The input is the synthetic Normal Distance output
of bench_tiled_zones.py (distance, distance_x/y/z; 300 discs of change); the stable area is
a square over the first tenth of it. Each case runs under ``/usr/bin/time -v`` (see
bench_tiled.py) and prints its wall time, the maximum resident memory of the whole
``qgis_process`` and the tiled run's log line (tiles, peak memory); then the tiled and
in-memory results are compared (every zone's attributes and geometry).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from bench_tiled import environment, timed  # noqa: E402
from bench_tiled_zones import DENSITY, LOD  # noqa: E402


def stable_square(path: str, side: float) -> None:
    """A stable polygon over the first tenth of the synthetic cloud (its file offsets)."""
    x0, y0, size = 500_000.0, 4_600_000.0, 0.1 * side
    ring = [[x0, y0], [x0 + size, y0], [x0 + size, y0 + size], [x0, y0 + size], [x0, y0]]
    feature = {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon"}}
    feature["geometry"]["coordinates"] = [ring]
    with open(path, "w", encoding="utf-8") as file:
        json.dump({"type": "FeatureCollection", "features": [feature]}, file)


def zone_rows(path: str) -> list:
    """Every zone's attributes (and its geometry's WKT) in the layer's order."""
    from osgeo import ogr

    source = ogr.Open(path)
    layer = source.GetLayer(0)
    rows = []
    for feature in layer:
        items = feature.items()
        items.pop("fid", None)
        rows.append((tuple(sorted(items.items())), feature.GetGeometryRef().ExportToWkt()))
    return rows


def main(millions: float, limit: float, rounds: int, kind: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        count = int(millions * 1e6)
        subprocess.run(
            [
                sys.executable,
                os.path.join(os.path.dirname(os.path.abspath(__file__)), "bench_tiled_zones.py"),
                str(millions),
                "--task",
                "write",
                "--folder",
                folder,
            ],
            check=True,
        )
        cloud = os.path.join(folder, "distances.copc.laz" if kind == "copc" else "distances.las")
        stable = os.path.join(folder, "stable.geojson")
        stable_square(stable, (count / DENSITY) ** 0.5)
        env = environment(os.path.join(folder, "profile"))
        cases = (("tiled", limit), ("in memory", 1000.0))
        jobs = {
            "levelofdetection": [f"INPUT={cloud}", "FIELD=distance", f"STABLE_AREAS={stable}"],
            "clusterzones": [f"INPUT={cloud}", "FIELD=distance", f"LOD={LOD}", "FACTOR=4.5"],
        }
        print(f"{millions:g} M points ({kind}), tiled at MEMORY_LIMIT={limit:g}")
        for algorithm, arguments in jobs.items():
            walls = {label: [] for label, _ in cases}
            outputs = {}
            for turn in range(rounds):
                for label, memory in cases:
                    out = os.path.join(folder, f"{algorithm}_{label[0]}_{turn}")
                    extra = (
                        [f"ZONES={out}.gpkg"]
                        if algorithm == "clusterzones"
                        else [f"REPORT={out}.html"]
                    )
                    wall, peak, code, tiles = timed(
                        env,
                        [f"slopechange:{algorithm}", "--", *arguments, *extra]
                        + [f"MEMORY_LIMIT={memory:g}"],
                    )
                    walls[label].append(wall)
                    outputs[label] = out
                    print(
                        f"{algorithm} {label} (MEMORY_LIMIT={memory:g}) round {turn + 1}: "
                        f"{wall:.1f} s, peak RSS {peak:.2f} GB, exit {code} {tiles}",
                        flush=True,
                    )
            ratios = [t / m for t, m in zip(walls["tiled"], walls["in memory"])]
            print(
                f"{algorithm}: tiled / in memory per round " + ", ".join(f"{r:.2f}" for r in ratios)
            )
            if algorithm == "clusterzones":
                same = zone_rows(outputs["tiled"] + ".gpkg") == zone_rows(
                    outputs["in memory"] + ".gpkg"
                )
                print(f"clusterzones: zone layers identical (attributes, geometry): {same}")


if __name__ == "__main__":
    arguments = sys.argv[1:]
    main(
        float(arguments[0]) if arguments else 10.0,
        float(arguments[1]) if len(arguments) > 1 else 2.0,
        int(arguments[2]) if len(arguments) > 2 else 2,
        arguments[3] if len(arguments) > 3 else "copc",
    )

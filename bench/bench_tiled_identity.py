"""Identity of the tiled runs at scale: Normal Distance of a 3 M + 3 M pair and Cluster
Zones of its output, through ``qgis_process``, in memory and forced into many small tiles
(MEMORY_LIMIT=0.25), compared point for point and zone for zone.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_tiled_identity.py [millions]`` (default
3). The pair is the synthetic rough slope of bench/synthetic.py (the second sampling with a
0.5 m scar and a 0.3 m bulge) as LAZ; Normal Distance with normals (R = 1 m), prism
r = 0.5 m, Za = 3 m, averaging Ra = 1 m; Cluster Zones of ``avg_distance`` beyond 0.1 m.
Prints, per attribute, the largest difference between the runs over all points matched by
position (0 = bitwise), the zone counts, the points whose ``zone_id`` differs, and the
largest relative area difference of zones with the same id.
"""

from __future__ import annotations

import os
import sqlite3
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import laspy  # noqa: E402
import numpy as np  # noqa: E402
from bench_tiled import environment, timed, write_pair  # noqa: E402

DISTANCE = ["CUBE_HALF_SIDE=1", "BASE_HALF_SIDE=0.5", "MAX_LENGTH=3", "AVERAGE_HALF_SIDE=1"]
SMALL = "0.25"  # GB: many tiles at 3 M points
BIG = "1000"  # GB: in memory


def by_position(path: str) -> dict:
    """Every dimension of ``path``, its points sorted by their stored X, Y, Z."""
    cloud = laspy.read(path)
    order = np.lexsort((cloud.Z, cloud.Y, cloud.X))
    return {name: np.asarray(cloud[name])[order] for name in cloud.point_format.dimension_names}


def largest_difference(a: np.ndarray, b: np.ndarray) -> float:
    """The largest |a - b| (NaN where one only is NaN counts as infinite)."""
    a, b = a.astype(float), b.astype(float)
    both = np.isnan(a) & np.isnan(b)
    difference = np.where(both, 0.0, np.abs(a - b))
    return float(np.nan_to_num(difference, nan=np.inf).max(initial=0.0))


def zones(path: str) -> dict:
    """zone_id -> (sign, n_points, area_m2) of a zones GeoPackage."""
    with sqlite3.connect(path) as database:
        (table,) = database.execute(
            "SELECT table_name FROM gpkg_contents WHERE data_type = 'features'"
        ).fetchone()
        rows = database.execute(f'SELECT zone_id, sign, n_points, area_m2 FROM "{table}"')
        return {row[0]: row[1:] for row in rows}


def main(millions: float) -> None:
    with tempfile.TemporaryDirectory() as folder:
        reference, compared = write_pair(folder, int(millions * 1e6))
        env = environment(os.path.join(folder, "profile"))
        clouds, layers = {}, {}
        for label, limit in (("in memory", BIG), ("tiled", SMALL)):
            distances = os.path.join(folder, f"distances_{limit}.copc.laz")
            wall, peak, code, tiles = timed(
                env,
                [
                    "slopechange:normaldistance",
                    "--",
                    f"REFERENCE={reference}",
                    f"COMPARED={compared}",
                    *DISTANCE,
                    f"OUTPUT={distances}",
                    f"MEMORY_LIMIT={limit}",
                ],
            )
            print(f"Normal Distance {label}: {wall:.1f} s, {peak:.2f} GB, exit {code} {tiles}")
            layers[label] = os.path.join(folder, f"zones_{limit}.gpkg")
            clouds[label] = os.path.join(folder, f"zones_{limit}.copc.laz")
            wall, peak, code, tiles = timed(
                env,
                [
                    "slopechange:clusterzones",
                    "--",
                    f"INPUT={distances}",
                    "LOD=0.1",
                    f"ZONES={layers[label]}",
                    f"OUTPUT={clouds[label]}",
                    f"MEMORY_LIMIT={limit}",
                ],
            )
            print(f"Cluster Zones {label}: {wall:.1f} s, {peak:.2f} GB, exit {code} {tiles}")
        whole, tiled = by_position(clouds["in memory"]), by_position(clouds["tiled"])
        print(f"points: {len(whole['X']):,} in memory, {len(tiled['X']):,} tiled")
        for name in whole:
            if name != "zone_id":
                print(
                    f"  {name}: largest difference {largest_difference(whole[name], tiled[name]):g}"
                )
        print(f"  zone_id: {int((whole['zone_id'] != tiled['zone_id']).sum()):,} points differ")
        expected, got = zones(layers["in memory"]), zones(layers["tiled"])
        same = sorted(set(expected) & set(got))
        areas = [abs(got[i][2] - expected[i][2]) / expected[i][2] for i in same]
        signs = sum(got[i][:2] != expected[i][:2] for i in same)
        print(
            f"zones: {len(expected)} in memory, {len(got)} tiled; {signs} with another sign or "
            f"point count; largest relative area difference {max(areas, default=0.0):.2e}"
        )


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 3.0)

"""Whole-process time and peak memory of Co-registration through ``qgis_process``, tiled
against the run in memory, and whether both give the same fit and moved cloud.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_tiled_registration.py [millions] [memory
limit GB] [strips|none]`` (default: 3 M + 3 M points, 1 GB: the surveys exceed it and run
tile by tile, their stable points and the reference around them fit it; ``none``: no stable
areas, so every compared point drives the fit and, tile by tile, the points of patches spread
over the survey do when the reference around all of them exceeds the limit: the two fits
then differ a little, and both are printed). The synthetic rough slope
(bench/synthetic.py) as LAZ; the compared survey (scar and bulge) moved by 0.05° about the
vertical through the slope's centre and 3, −2, 4 cm; two stable strips (the bottom and top
15 % of the slope) drive the fit. Each case runs under ``/usr/bin/time -v`` (see
bench_tiled.py) and prints its wall time, the maximum resident memory of the whole
``qgis_process`` and the tiled run's log line; then the largest difference of the TRANSFORM
matrices (0 when the fits are the same; a matrix turns about the CRS origin, so rotations
1e-6 rad apart differ by metres in its last column), each fit's rotation and the motion of
the slope's centre, and whether the moved clouds hold the same points (coordinates as
stored, read back sorted).
"""

from __future__ import annotations

import json
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from bench_tiled import environment, timed, write_laz  # noqa: E402
from synthetic import DENSITY, rough_slope  # noqa: E402

CORNER = (500_000.0, 5_000_000.0)


def stable_strips(path: str, side: float) -> None:
    """The bottom and top 15 % of the slope as two polygons (GeoJSON)."""
    features = []
    for y0, y1 in ((0.0, 0.15 * side), (0.85 * side, side)):
        x0, x1 = CORNER[0], CORNER[0] + side
        ring = [[x0, CORNER[1] + y0], [x1, CORNER[1] + y0], [x1, CORNER[1] + y1]]
        ring += [[x0, CORNER[1] + y1], [x0, CORNER[1] + y0]]
        geometry = {"type": "Polygon", "coordinates": [ring]}
        features.append({"type": "Feature", "properties": {}, "geometry": geometry})
    with open(path, "w", encoding="utf-8") as file:
        json.dump({"type": "FeatureCollection", "features": features}, file)


def moved(xyz: np.ndarray, angle_deg: float, shift) -> np.ndarray:
    """``xyz`` turned by ``angle_deg`` about the vertical through its centre, then shifted."""
    centre = xyz.mean(axis=0)
    c, s = np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return (xyz - centre) @ rotation.T + centre + np.asarray(shift)


def _matrix(path: str) -> np.ndarray:
    with open(path, encoding="utf-8") as handle:
        return np.array([[float(v) for v in line.split()] for line in handle if line.strip()])


def _sorted_points(path: str) -> np.ndarray:
    from slopechange.io import read_point_cloud

    xyz = read_point_cloud(path).xyz
    return xyz[np.lexsort(xyz.T[::-1])]


def main(millions: float, limit: float, areas: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        count = int(millions * 1e6)
        reference, compared = (os.path.join(folder, f"{name}.laz") for name in "ab")
        write_laz(reference, rough_slope(count, 0))
        write_laz(compared, moved(rough_slope(count, 1, changed=True), 0.05, (0.03, -0.02, 0.04)))
        stable = os.path.join(folder, "stable.geojson")
        side = (count / DENSITY) ** 0.5
        stable_strips(stable, side)
        env = environment(os.path.join(folder, "profile"))
        runs = {}
        for label, memory in (("tiled", limit), ("in memory", 1000.0)):
            out = os.path.join(folder, label.replace(" ", "_"))
            wall, peak, code, tiles = timed(
                env,
                [
                    "slopechange:registration",
                    "--",
                    f"REFERENCE={reference}",
                    f"COMPARED={compared}",
                    *([f"STABLE_AREAS={stable}"] if areas == "strips" else []),
                    "MAX_DISTANCE=0.5",
                    f"OUTPUT={out}.copc.laz",
                    f"TRANSFORM={out}.txt",
                    f"MEMORY_LIMIT={memory:g}",
                ],
            )
            print(
                f"registration {millions:g} M + {millions:g} M points, {label} "
                f"(MEMORY_LIMIT={memory:g}): {wall:.1f} s, peak RSS {peak:.2f} GB, exit {code} "
                f"{tiles}"
            )
            if code == 0:
                runs[label] = out
        if len(runs) == 2:
            difference = np.abs(
                _matrix(f"{runs['tiled']}.txt") - _matrix(f"{runs['in memory']}.txt")
            )
            print(f"largest difference of the matrices: {difference.max():.3g}")
            centre = np.array([CORNER[0], CORNER[1], 0.0]) + side / 2 * np.array([1, 1, 0])
            for label, out in runs.items():
                matrix = _matrix(f"{out}.txt")
                angle = np.degrees(np.arctan2(matrix[1, 0], matrix[0, 0]))
                shift = matrix[:3, :3] @ centre + matrix[:3, 3] - centre
                print(f"{label}: rotation {angle:.4f}°, the slope's centre moved by {shift} m")
            same = np.array_equal(
                _sorted_points(f"{runs['tiled']}.copc.laz"),
                _sorted_points(f"{runs['in memory']}.copc.laz"),
            )
            print(f"moved clouds hold the same points: {same}")


if __name__ == "__main__":
    arguments = sys.argv[1:]
    main(
        float(arguments[0]) if arguments else 3.0,
        float(arguments[1]) if len(arguments) > 1 else 1.0,
        arguments[2] if len(arguments) > 2 else "strips",
    )

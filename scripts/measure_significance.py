"""Measure the share of unchanged points that Normal Distance flags as significant.

Prints, for ``significant`` (lod95, the uncertainty of this distance) and
``significant_m3c2`` (M3C2's mean-to-mean lod95_m3c2): the share flagged on two
independent white-noise surveys of unchanged planes (three orientations, three
density/noise pairs, as tests/test_engine_lod95.py), and on the mountain sample
(2021 → 2022, R = 3, r = 2, Za = 8 m) outside the scar and the bulge (plan distance more
than 10 m beyond their radii). These are the figures quoted in the README and the help.

    PYTHONPATH=. .venv/bin/python scripts/measure_significance.py
"""

import os
import sys

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, REPO)
sys.path.insert(0, os.path.join(REPO, "tests"))

from test_engine_lod95 import unchanged_pair  # noqa: E402

from slopechange.engine.morphometry import morphometry  # noqa: E402
from slopechange.engine.normal_distance import normal_distance  # noqa: E402
from slopechange.io import read_point_cloud  # noqa: E402

#: the sample's features: plan centre (m, EPSG:32642) and radius (m)
FEATURES = (((393870.0, 3689170.0), 25.0), ((393975.0, 3689120.0), 20.0))


def shares(out, counted):
    """Shares (%) of the counted points flagged by significant and significant_m3c2."""
    counted = counted & np.isfinite(out["lod95"])
    return (
        100 * out["significant"][counted].mean(),
        100 * out["significant_m3c2"][counted].mean(),
        int(counted.sum()),
    )


def white_noise():
    rows = []
    for density, noise in ((30, 0.01), (120, 0.05), (400, 0.002)):
        side = max(20.0, np.sqrt(25_000 / density) + 1.0)
        for normal in ((0, 0, 1), (1, 1, 1.2), (1, 0, 0)):
            (reference, plane), (compared, _), unit = unchanged_pair(
                normal, density, noise, 7, side
            )
            normals = np.tile(unit, (len(reference), 1))
            out = normal_distance(reference, compared, normals, 0.5, 20 * noise + 0.2, 0.0)
            counted = np.all((plane > 0.5) & (plane < side - 0.5), axis=1)
            rows.append((density, noise, normal, *shares(out, counted)))
            print("white noise: {} pts/m², σ {} m, normal {}: significant {:.2f} %, "
                  "significant_m3c2 {:.2f} % of {:,} points".format(*rows[-1]))  # fmt: skip
    flagged = [row[3] for row in rows]
    m3c2 = [row[4] for row in rows]
    print(f"white noise, all cases: significant {min(flagged):.1f}–{max(flagged):.1f} %, "
          f"significant_m3c2 {min(m3c2):.1f}–{max(m3c2):.1f} %")  # fmt: skip


def mountain():
    sample = os.path.join(REPO, "resources", "sample")
    reference = read_point_cloud(os.path.join(sample, "mountain_2021.laz")).xyz
    compared = read_point_cloud(os.path.join(sample, "mountain_2022.laz")).xyz
    fit = morphometry(reference, 3.0)
    normals = np.column_stack([fit["normal_x"], fit["normal_y"], fit["normal_z"]])
    out = normal_distance(reference, compared, normals.astype(float), 2.0, 8.0, 3.0)
    counted = np.ones(len(reference), dtype=bool)
    for centre, radius in FEATURES:
        counted &= np.hypot(*(reference[:, :2] - centre).T) > radius + 10.0
    print("mountain sample, unchanged ground: significant {:.1f} %, "
          "significant_m3c2 {:.1f} % of {:,} points".format(*shares(out, counted)))  # fmt: skip


if __name__ == "__main__":
    white_noise()
    mountain()

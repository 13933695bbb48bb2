"""Morphometry of real clouds against the independent PCA estimates in their READMEs.

The READMEs of ../shared/data give slope statistics from PCA normals in a sphere (outcrop:
r = 0.10 m; mountain ground: r = 3.9 m). A cube of the same half-side holds a little more
(a cube is 1.9 times the sphere's volume), so the figures agree to a degree or two, and the
roughness is slightly larger.
"""

import numpy as np
import pytest

from slopechange.engine.morphometry import morphometry
from slopechange.io import read_point_cloud

CASES = {
    # data set (tests/engine/conftest.py), R (m), README figures: median slope,
    # 90th percentile, share steeper than 30°, median roughness (m)
    "outcrop": (
        "outcrop",
        0.10,
        30.5,
        53.7,
        0.51,
        0.005,
    ),
    "mountain": ("mountain", 3.9, 25.7, 34.7, 0.26, 0.09),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_slopes_agree_with_the_readme_estimates(case, real_data):
    data_set, half_side, median, p90, steep, roughness = CASES[case]
    cloud = read_point_cloud(real_data(data_set))
    xyz = cloud.xyz
    if "classification" in cloud.attributes and case == "mountain":
        xyz = xyz[cloud.attributes["classification"] == 2]  # ground, as the README
    result = morphometry(xyz, half_side)
    slope = result["slope"][np.isfinite(result["slope"])]
    assert np.median(slope) == pytest.approx(median, abs=2.0)
    assert np.percentile(slope, 90) == pytest.approx(p90, abs=3.0)
    assert np.mean(slope > 30) == pytest.approx(steep, abs=0.05)
    assert np.nanmedian(result["roughness"]) == pytest.approx(roughness, rel=0.35)

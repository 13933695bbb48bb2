"""Normal Distance against the M3C2 of PDAL and CloudCompare on the real Autzen epochs.

PDAL's filters.m3c2 test compares autzen-bmx-2010 with -2023 on 103 core points of the 2010
cloud (normal radius 1.390432, cylinder radius 2.890432, half-length 5.5) and stores PDAL's
and CloudCompare's results beside the clouds. Those radii are in the files' mixed units
(x, y in metres, z in US survey feet), so this comparison runs in file units too.

Measured (see the notes): correlation 0.88 (PDAL) / 0.88 (CloudCompare), median difference
+0.00 ft, median |difference| 0.17–0.18 ft on distances of −3.4 to +4.5 ft. They differ
because the neighbourhood is a cube here (a sphere there: at 0.6 points/m² a normal rests
on 4–6 points, so the normals differ), the prism is square (base of the cylinder's area) and
the distance starts at the core point itself, not at the mean of the reference cylinder.
"""

import os

import numpy as np
import pytest
from scipy.spatial import cKDTree

from slopechange.engine.morphometry import morphometry
from slopechange.engine.normal_distance import normal_distance
from slopechange.io import read_point_cloud

NORMAL_RADIUS, CYLINDER_RADIUS, HALF_LENGTH = 1.390432, 2.890432, 5.5


@pytest.fixture(scope="module")
def distances_at_core_points(real_data):
    autzen = real_data("autzen")
    reference = read_point_cloud(os.path.join(autzen, "autzen-bmx-2010.las"))
    compared = read_point_cloud(os.path.join(autzen, "autzen-bmx-2023.las"))
    pdal = np.genfromtxt(os.path.join(autzen, "autzen-bmx-m3c2.txt"), delimiter=",", names=True)
    cloudcompare = np.genfromtxt(
        os.path.join(autzen, "autzen-bmx-cc.txt"), delimiter=",", names=True
    )
    core = np.column_stack([pdal["X"], pdal["Y"], pdal["Z"]])
    gap, core_index = cKDTree(reference.xyz).query(core)
    assert gap.max() < 1e-6  # the core points are 2010 points
    planes = morphometry(reference.xyz, NORMAL_RADIUS, min_points=3)
    normals = np.column_stack([planes[f"normal_{axis}"] for axis in "xyz"]).astype(float)
    square_half_side = CYLINDER_RADIUS * np.sqrt(np.pi) / 2  # same base area as the cylinder
    ours = normal_distance(
        reference.xyz, compared.xyz, normals, square_half_side, 2 * HALF_LENGTH, 0.0
    )["distance"][core_index]
    return ours, {"PDAL": pdal["m3c2_distance"], "CloudCompare": cloudcompare["M3C2_distance"]}


@pytest.mark.parametrize("peer", ["PDAL", "CloudCompare"])
def test_distances_agree_with_m3c2(distances_at_core_points, peer):
    ours, peers = distances_at_core_points
    theirs = peers[peer]
    both = np.isfinite(ours) & np.isfinite(theirs)
    assert both.sum() >= 90
    difference = ours[both] - theirs[both]
    assert np.corrcoef(ours[both], theirs[both])[0, 1] > 0.85
    assert abs(np.median(difference)) < 0.05  # ft: no bias
    assert np.median(np.abs(difference)) < 0.25  # ft, on changes of −3.4 to +4.5 ft
    # the signs agree where the change is clearly above the noise (43 of 44 points: the other
    # sits on a jump's edge, where a 5-point normal tilts 17° from CloudCompare's)
    clear = np.abs(theirs[both]) > 1.0
    assert np.mean(np.sign(ours[both][clear]) == np.sign(theirs[both][clear])) > 0.95

"""Point clouds compared point by point, matched by position (the tiled outputs hold their
points in another order than the in-memory ones)."""

import numpy as np

from slopechange.io import read_point_cloud


def by_position(path, names):
    """The points of ``path`` sorted by position (x, then y, then z), with the attributes
    ``names`` in that order."""
    cloud = read_point_cloud(path)
    order = np.lexsort(cloud.xyz.T[::-1])
    return cloud.xyz[order], {name: cloud.attributes[name][order] for name in names}


def assert_same_points(tiled, whole, names):
    """The clouds ``tiled`` and ``whole`` hold the same points with the same values of the
    attributes ``names``, bit for bit."""
    (xyz_a, a), (xyz_b, b) = by_position(tiled, names), by_position(whole, names)
    np.testing.assert_array_equal(xyz_a, xyz_b)
    for name in names:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)

"""Synthetic surveys with known change for the workflow tests (no QGIS)."""

import numpy as np
import pytest

from slope_change_provider.io import PointCloud
from slope_change_provider.workflow import StableAreas

#: the lower-left corner of the synthetic slope (m, a projected CRS)
CORNER = np.array([500000.0, 4600000.0, 300.0])
#: the scar: a 6 m × 6 m square, 0.5 m deep, centred 10 m from the corner on each axis
SCAR_CENTRE, SCAR_HALF_SIDE, SCAR_DEPTH = 10.0, 3.0, -0.5
#: the registration offset of the later survey (m, vertical)
OFFSET = 0.08


def _ground(seed, n=5000, size=24.0, noise=0.01):
    """``n`` points of a gently tilted plane (z rising 0.1 m per m eastwards) with noise."""
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0.0, size, (2, n))
    z = 0.1 * x + rng.normal(0.0, noise, n)
    return np.column_stack([x, y, z])


def _cloud(local, name):
    return PointCloud(local + CORNER, {}, None, {}, name)


@pytest.fixture(scope="session")
def scar_surveys():
    """Two clouds (in metres, no CRS): a reference and a later survey with the scar and the
    registration offset, and the stable areas (two squares away from the scar)."""
    reference = _ground(1)
    later = _ground(2)
    inside = np.all(np.abs(later[:, :2] - SCAR_CENTRE) < SCAR_HALF_SIDE, axis=1)
    later[inside, 2] += SCAR_DEPTH
    later[:, 2] += OFFSET

    def square(x0, y0, side=5.0):
        ring = np.array([(x0, y0), (x0 + side, y0), (x0 + side, y0 + side), (x0, y0 + side)])
        return [ring + CORNER[:2]]

    areas = StableAreas([square(17.0, 1.0), square(1.0, 17.0)], [0, 1], ["east", "west"])
    return _cloud(reference, "reference"), _cloud(later, "later"), areas

"""The significance check: on unchanged ground under white noise, ``significant`` flags
5 ± 1 % of the points (a 95 % test), whatever the noise, density and orientation."""

import numpy as np
import pytest

from slopechange.engine.normal_distance import (
    Z95,
    normal_distance,
    point_level_of_detection,
)

#: plane side (m) at least; the counted points are those one prism base from the edges
SIDE = 20.0


def unchanged_pair(normal, density, noise, seed, side=SIDE):
    """Two independent surveys (points uniform on the plane through the origin of unit
    ``normal``, ``density`` points/m², isotropic Gaussian noise ``noise`` m per axis) of
    the same plane, its in-plane coordinates (n, 2) for each survey, and the unit normal."""
    normal = np.asarray(normal, dtype=float) / np.linalg.norm(normal)
    strike = np.cross(normal, [0.0, 0.0, 1.0])
    if np.linalg.norm(strike) < 1e-9:
        strike = np.array([1.0, 0.0, 0.0])
    strike /= np.linalg.norm(strike)
    dip = np.cross(normal, strike)
    rng = np.random.default_rng(seed)
    count = int(density * side * side)
    surveys = []
    for _ in range(2):
        st = rng.uniform(0.0, side, (count, 2))
        xyz = np.outer(st[:, 0], strike) + np.outer(st[:, 1], dip)
        surveys.append((xyz + rng.normal(0.0, noise, (count, 3)), st))
    return (*surveys, normal)


def test_formula_by_hand():
    lod = point_level_of_detection(np.array([0.02]), np.array([0.03]), np.array([9]), 0.01)
    # the registration error is a 95 % bound already: added as it is
    assert lod[0] == pytest.approx(Z95 * np.sqrt(0.02**2 + 0.03**2 / 9) + 0.01)


@pytest.mark.parametrize("normal", [(0, 0, 1), (1, 1, 1.2), (1, 0, 0)])
@pytest.mark.parametrize("density,noise", [(30, 0.01), (120, 0.05), (400, 0.002)])
def test_five_percent_of_unchanged_points_are_significant(normal, density, noise):
    """Horizontal, 50°-dipping and vertical planes; 30–400 points per prism; at least
    20,000 counted points (binomial σ ≤ 0.16 %, so the ±1 % band is > 6 σ wide)."""
    side = max(SIDE, np.sqrt(25_000 / density) + 1.0)
    (reference, plane), (compared, _), unit = unchanged_pair(normal, density, noise, 7, side)
    normals = np.tile(unit, (len(reference), 1))
    base = 0.5
    out = normal_distance(reference, compared, normals, base, 20 * noise + 0.2, 0.0)
    counted = np.all((plane > base) & (plane < side - base), axis=1)
    counted &= np.isfinite(out["lod95"])
    assert counted.sum() > 20_000
    share = out["significant"][counted].mean()
    assert abs(share - 0.05) < 0.01, f"{share:.2%} flagged"
    # M3C2's mean-to-mean threshold is not meant for this distance and flags far more.
    assert out["significant_m3c2"][counted].mean() > 0.5


def test_five_percent_with_normals_fitted_on_the_reference():
    """The same with the normals fitted by Morphometry (R = 1 m) instead of the true ones."""
    from slopechange.engine.morphometry import morphometry

    (reference, plane), (compared, _), _ = unchanged_pair((1, 2, 2), 100, 0.02, 11)
    fit = morphometry(reference, 1.0)
    normals = np.column_stack([fit["normal_x"], fit["normal_y"], fit["normal_z"]])
    out = normal_distance(reference, compared, normals.astype(float), 0.5, 1.0, 0.0)
    counted = np.all((plane > 1.0) & (plane < SIDE - 1.0), axis=1)
    counted &= np.isfinite(out["lod95"])
    assert counted.sum() > 30_000
    assert abs(out["significant"][counted].mean() - 0.05) < 0.01

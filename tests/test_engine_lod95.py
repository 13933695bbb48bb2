"""The per-point level of detection of a distance that starts at the reference point."""

import numpy as np
import pytest

from slope_change_provider.engine.normal_distance import (
    Z95,
    normal_distance,
    point_level_of_detection,
)


def _noisy_plane(n, noise, seed):
    rng = np.random.default_rng(seed)
    xyz = np.column_stack([rng.uniform(0, 30, n), rng.uniform(0, 30, n), np.zeros(n)])
    xyz[:, 2] = rng.normal(0, noise, n)
    return xyz


def test_formula_by_hand():
    lod = point_level_of_detection(np.array([0.02]), np.array([0.03]), np.array([9]), 0.01)
    assert lod[0] == pytest.approx(Z95 * (np.sqrt(0.02**2 + 0.03**2 / 9) + 0.01))


def test_about_five_percent_of_unchanged_points_pass_lod95_point():
    """Two surveys of the same flat ground with 1 cm noise: no change anywhere."""
    reference, compared = _noisy_plane(60_000, 0.01, 1), _noisy_plane(60_000, 0.01, 2)
    normals = np.tile([0.0, 0.0, 1.0], (len(reference), 1))
    result = normal_distance(reference, compared, normals, 0.5, 1.0, 0.0)
    inside = np.isfinite(result["distance"])
    false_alarms = result["significant_point"][inside].mean()
    assert 0.02 < false_alarms < 0.09  # 5 % expected at 95 %
    # M3C2's threshold, meant for a mean-to-mean distance, flags many more
    assert result["significant"][inside].mean() > 3 * false_alarms

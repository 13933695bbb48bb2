"""Synthetic rough slope shared by the benchmarks.

A tilted, undulating surface sampled at 62.5 points per horizontal m², so that a cube of
half-side 1 m holds about 250 points, with 1 cm of Gaussian noise. ``survey_pair`` gives two
independent samplings of it, the second with a scar (material lost) and a bulge.
"""

from __future__ import annotations

import numpy as np

DENSITY = 62.5  # points per horizontal m²
NOISE = 0.01  # m
SCAR_DEPTH = 0.5  # m
BULGE_HEIGHT = 0.3  # m


def _surface(x, y):
    return 0.45 * x + 1.5 * np.sin(x / 9.0) * np.cos(y / 7.0) + 0.2 * np.sin(y / 2.3)


def _changes(x, y, side):
    scar = np.exp(-(((x - 0.3 * side) ** 2 + (y - 0.5 * side) ** 2) / (0.05 * side) ** 2))
    bulge = np.exp(-(((x - 0.7 * side) ** 2 + (y - 0.5 * side) ** 2) / (0.05 * side) ** 2))
    return -SCAR_DEPTH * scar + BULGE_HEIGHT * bulge


def rough_slope(
    count: int, seed: int = 0, changed: bool = False, density: float = DENSITY
) -> np.ndarray:
    """``count`` points (count, 3) float64 of the slope at ``density`` points per horizontal
    m²; ``changed`` adds the scar/bulge."""
    rng = np.random.default_rng(seed)
    side = np.sqrt(count / density)
    xyz = np.empty((count, 3))
    xyz[:, 0] = rng.uniform(0.0, side, count)
    xyz[:, 1] = rng.uniform(0.0, side, count)
    xyz[:, 2] = _surface(xyz[:, 0], xyz[:, 1]) + rng.normal(0.0, NOISE, count)
    if changed:
        xyz[:, 2] += _changes(xyz[:, 0], xyz[:, 1], side)
    xyz += (500000.0, 5000000.0, 300.0)  # projected coordinates, as in real surveys
    return xyz


def survey_pair(
    count: int, seed: int = 0, density: float = DENSITY
) -> tuple[np.ndarray, np.ndarray]:
    """Reference and compared clouds of ``count`` points each (independent samplings)."""
    return rough_slope(count, seed, density=density), rough_slope(
        count, seed + 1, changed=True, density=density
    )

"""Builders of synthetic planes with known normals for the engine tests."""

import numpy as np

#: a map origin (UTM metres) far from 0, where rounding of coordinates shows
ORIGIN = np.array([500000.0, 4600000.0, 300.0])


def plane_normal(slope_deg, azimuth_deg):
    """Upward unit normal of a plane dipping ``slope_deg`` towards ``azimuth_deg``."""
    s, a = np.radians(slope_deg), np.radians(azimuth_deg)
    return np.array([np.sin(s) * np.sin(a), np.sin(s) * np.cos(a), np.cos(s)])


def noisy_plane(normal, side=8.0, spacing=0.125, noise=0.0, seed=0, centre=(0.0, 0.0, 0.0)):
    """Jittered grid of points on the plane of ``normal`` with Gaussian noise along it."""
    rng = np.random.default_rng(seed)
    normal = np.asarray(normal, dtype=np.float64)
    helper = np.array([0.0, 0.0, 1.0]) if abs(normal[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    e1 = np.cross(normal, helper)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal, e1)
    steps = np.arange(-side / 2, side / 2, spacing)
    s, t = (a.ravel() for a in np.meshgrid(steps, steps))
    s = s + rng.uniform(-0.4, 0.4, s.size) * spacing
    t = t + rng.uniform(-0.4, 0.4, t.size) * spacing
    offset = rng.normal(0.0, noise, s.size) if noise else 0.0
    xyz = s[:, None] * e1 + t[:, None] * e2 + np.multiply.outer(offset, normal)
    return xyz + np.asarray(centre)


def interior(xyz, margin):
    """Points at least ``margin`` (m) from the x–y edges of the cloud (full neighbourhoods)."""
    low, high = xyz[:, :2].min(axis=0) + margin, xyz[:, :2].max(axis=0) - margin
    return np.all((xyz[:, :2] >= low) & (xyz[:, :2] <= high), axis=1)

"""Synthetic clouds with known answers, written with laspy directly (independent of the plugin)."""

import laspy
import numpy as np
import pyproj

ORIGIN = np.array([500000.0, 4600000.0, 300.0])


def plane_normal(dip_deg, dip_direction_deg):
    """Upward unit normal of a plane dipping ``dip_deg`` towards ``dip_direction_deg``."""
    dip, direction = np.radians(dip_deg), np.radians(dip_direction_deg)
    return np.array([np.sin(dip) * np.sin(direction), np.sin(dip) * np.cos(direction), np.cos(dip)])


def plane_points(dip_deg, dip_direction_deg, n=4000, size=20.0, noise=0.0, seed=0, offset=0.0):
    """``n`` random points on a ``size`` × ``size`` m patch of the plane through ORIGIN,
    moved by ``offset`` m along its normal, with Gaussian ``noise`` (m) along the normal."""
    rng = np.random.default_rng(seed)
    normal = plane_normal(dip_deg, dip_direction_deg)
    direction = np.radians(dip_direction_deg)
    strike = np.array([np.cos(direction), -np.sin(direction), 0.0])
    down_dip = np.cross(normal, strike)
    a, b = rng.uniform(-size / 2, size / 2, (2, n))
    along_normal = offset + rng.normal(0.0, noise, n) if noise else np.full(n, offset)
    return ORIGIN + np.outer(a, strike) + np.outer(b, down_dip) + np.outer(along_normal, normal)


def write_las(path, xyz, epsg=32633, extra=None, classes=None):
    """Write ``xyz`` as LAS 1.4 (point format 6) with the CRS ``epsg`` (None: no CRS), every
    point of class 2 or of ``classes``."""
    header = laspy.LasHeader(point_format=6, version="1.4")
    header.offsets = np.floor(xyz.min(axis=0)) if len(xyz) else np.zeros(3)
    header.scales = np.array([0.0001, 0.0001, 0.0001])
    if epsg is not None:
        header.add_crs(pyproj.CRS.from_epsg(epsg))
    for name, values in (extra or {}).items():
        header.add_extra_dim(laspy.ExtraBytesParams(name=name, type=values.dtype))
    data = laspy.LasData(header)
    data.x, data.y, data.z = xyz[:, 0], xyz[:, 1], xyz[:, 2]
    data.classification = np.full(len(xyz), 2, dtype=np.uint8) if classes is None else classes
    for name, values in (extra or {}).items():
        data[name] = values
    data.write(str(path))
    return str(path)


def read_las(path):
    """The whole file as a laspy LasData (COPC included)."""
    return laspy.read(str(path))


def vegetated_slope(size=40.0, seed=0, dip_deg=30.0):
    """A ``size`` m square of ground dipping ``dip_deg`` towards the east (10 points/m², 2 cm
    noise) under trees (round crowns of 1.5–3 m radius, 4–9 m above the ground, and their
    trunks) and bushes (balls of 0.6–1 m radius resting on it): the points and their LAS
    classes (2 ground, 3 bushes, 5 trees)."""
    rng = np.random.default_rng(seed)
    slope = np.tan(np.radians(dip_deg))

    def ground_z(x):
        return ORIGIN[2] - slope * x

    n = int(10 * size * size)
    x, y = rng.uniform(0, size, (2, n))
    parts = [np.column_stack([x, y, ground_z(x) + rng.normal(0, 0.02, n)])]
    classes = [np.full(n, 2, np.uint8)]
    for kind, count in ((5, int(size * size / 80)), (3, int(size * size / 60))):
        for _ in range(count):
            cx, cy = rng.uniform(3, size - 3, 2)
            radius = rng.uniform(1.5, 3.0) if kind == 5 else rng.uniform(0.6, 1.0)
            lift = rng.uniform(4.0, 9.0) if kind == 5 else radius
            m = int(120 * radius**2)
            direction = rng.normal(size=(m, 3))
            direction /= np.linalg.norm(direction, axis=1)[:, None]
            crown = direction * radius * rng.uniform(0.6, 1.0, m)[:, None]
            crown += [cx, cy, ground_z(cx) + lift]
            parts.append(crown)
            classes.append(np.full(m, kind, np.uint8))
            if kind == 5:
                height = rng.uniform(0.3, lift - radius, 40)
                trunk = np.column_stack([np.full(40, cx), np.full(40, cy), ground_z(cx) + height])
                parts.append(trunk + rng.normal(0, 0.1, (40, 3)) * [1, 1, 0])
                classes.append(np.full(40, kind, np.uint8))
    xyz = np.vstack(parts) + ORIGIN * [1, 1, 0]
    return xyz, np.concatenate(classes)

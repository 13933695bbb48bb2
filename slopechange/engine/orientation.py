"""Orientation of planes, shared by Morphometry and the change zones (thesis 4.1.2.1–4.1.2.2,
4.3.2): the sign convention of normals and the azimuth (dip direction) and slope of a plane.
"""

from __future__ import annotations

import numpy as np

#: Planes steeper than 90° minus this angle (degrees) count as vertical faces: their azimuth
#: is the facing direction of the oriented normal, not the (unstable) upward dip direction.
VERTICAL_TOLERANCE_DEG = 1.0


def is_vertical(normal_z):
    """True where a plane of unit normal z component(s) ``normal_z`` is a vertical face
    (within :data:`VERTICAL_TOLERANCE_DEG`)."""
    return np.abs(normal_z) < np.sin(np.radians(VERTICAL_TOLERANCE_DEG))


def orient_normals(normals, xyz, orientation="up", sensor_position=None) -> np.ndarray:
    """Flip unit normals (n, 3) into the chosen half-space (thesis 4.1.2.2, sign convention).

    ``"up"``: n_z ≥ 0. ``"sensor"``: n · (sensor_position − p) ≥ 0, i.e. towards the
    scanner at ``sensor_position`` (x, y, z in cloud units). NaN normals stay NaN.
    """
    normals = np.array(normals, dtype=np.float64, copy=True)
    if orientation == "up":
        flip = normals[:, 2] < 0
    elif orientation == "sensor":
        if sensor_position is None:
            raise ValueError("Orientation towards the sensor needs the sensor position.")
        towards = np.asarray(sensor_position, dtype=np.float64).reshape(1, 3) - xyz
        flip = np.einsum("ij,ij->i", normals, towards) < 0
    else:
        raise ValueError(f"Unknown normal orientation {orientation!r}: use 'up' or 'sensor'.")
    normals[flip] *= -1.0
    return normals


def azimuth_slope(normals) -> tuple[np.ndarray, np.ndarray]:
    """Azimuth (dip direction) and slope in degrees of planes of unit normals (n, 3).

    Geological convention, a well-defined form of thesis eqs 14–15: with the normal turned
    upward (n_z ≥ 0), azimuth = atan2(n_x, n_y), clockwise from grid north (+y), in
    [0, 360), i.e. the direction the plane dips towards; slope = acos(|n_z|) in [0, 90].
    Faces within :data:`VERTICAL_TOLERANCE_DEG` of vertical keep the given (oriented)
    normal's horizontal direction, the facing direction (a face looking west: 270). A
    horizontal plane has slope 0 and azimuth 0. NaN normals give NaN.
    """
    normals = np.asarray(normals, dtype=np.float64)
    nx, ny, nz = normals[:, 0], normals[:, 1], normals[:, 2]
    vertical = is_vertical(nz)
    sign = np.where((nz < 0) & ~vertical, -1.0, 1.0)
    ex, ey = sign * nx, sign * ny
    azimuth = np.degrees(np.arctan2(ex, ey)) % 360.0
    azimuth[(azimuth >= 360.0) | ((ex == 0) & (ey == 0))] = 0.0
    slope = np.degrees(np.arccos(np.clip(np.abs(nz), 0.0, 1.0)))
    return azimuth, slope


def face_towards(normal, facing) -> np.ndarray:
    """The unit ``normal`` (3,) of a vertical face turned to the side of ``facing`` (3,, e.g.
    the mean oriented normal of its points, towards the sensor), so that
    :func:`azimuth_slope` gives the direction the face looks at; any other normal, or a
    None ``facing``, is returned unchanged."""
    normal = np.asarray(normal, dtype=np.float64)
    if facing is None or not is_vertical(normal[2]):
        return normal
    return -normal if normal[0] * facing[0] + normal[1] * facing[1] < 0 else normal

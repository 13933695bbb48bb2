"""Builders shared by the I/O tests, as fixtures: a textured slope cloud, results of every
type a run adds, and small read/write chunks (to test progress and cancel on few points)."""

import laspy
import numpy as np
import pytest

from slope_change_provider.io import PointCloud, las, text

UTM42 = 'PROJCS["WGS 84 / UTM zone 42N",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],PARAMETER["central_meridian",69],PARAMETER["scale_factor",0.9996],PARAMETER["false_easting",500000],UNIT["metre",1],AUTHORITY["EPSG","32642"]]'  # noqa: E501
ORIGIN = np.array([431000.0, 5210000.0, 1200.0])


def _textured_slope(n, seed=0, las_header=True):
    """``n`` points on a 300 m × 300 m slope with ridges, on a 1 mm grid; with a LAS 1.4
    header (WKT1 CRS ``UTM42``, returns 1-3) or as a text input would give (no header, no
    CRS)."""
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0.0, 300.0, (2, n))
    z = 0.5 * x + 3.0 * np.sin(y / 7.0) + 2.0 * np.cos(x / 11.0) + rng.normal(0, 0.05, n)
    xyz = np.round(np.column_stack([x, y, z]) + ORIGIN, 3)
    if not las_header:
        return PointCloud(xyz, {"reflectance": rng.normal(size=n)}, None, {}, "slope.txt")
    header = laspy.LasHeader(version="1.4", point_format=6)
    header.scales, header.offsets = np.full(3, 0.001), np.floor(ORIGIN)
    attributes = {
        "intensity": rng.integers(0, 65535, n).astype(np.uint16),
        "return_number": rng.integers(1, 4, n).astype(np.uint8),
        "number_of_returns": np.full(n, 3, np.uint8),
        "classification": rng.integers(1, 7, n).astype(np.uint8),
        "gps_time": rng.uniform(100.0, 3700.0, n),
    }
    return PointCloud(xyz, attributes, UTM42, {}, "slope.las", header)


def _computed_results(n, seed=1):
    """Results of several types; the floats hold NaN (no data) on some points."""
    rng = np.random.default_rng(seed)
    distance = rng.normal(0.0, 0.1, n).astype(np.float32)
    distance[::7] = np.nan
    lod95 = rng.uniform(0.01, 0.5, n)
    lod95[3::11] = np.nan
    return {
        "distance": distance,
        "lod95": lod95,
        "neighbours": rng.integers(2, 48, n).astype(np.int32),
        "significant": (rng.uniform(size=n) > 0.5).astype(np.uint8),
    }


@pytest.fixture(scope="session")
def textured_slope():
    """``textured_slope(n, seed=0, las_header=True)`` -> a :class:`PointCloud` of a slope."""
    return _textured_slope


@pytest.fixture(scope="session")
def computed_results():
    """``computed_results(n, seed=1)`` -> results of every dtype, keyed by name."""
    return _computed_results


@pytest.fixture
def chunk_points(monkeypatch):
    """``chunk_points(n)``: the LAS and text readers and writers work ``n`` points at a time
    (for this test only)."""

    def set_chunk(n):
        for module in (las, text):
            monkeypatch.setattr(module, "CHUNK_POINTS", n)

    return set_chunk


@pytest.fixture(scope="session")
def utm42():
    """The WKT1 of WGS 84 / UTM zone 42N, the CRS of :func:`textured_slope`."""
    return UTM42


@pytest.fixture(scope="session")
def slope_origin():
    """The corner (file units) of the points of :func:`textured_slope`."""
    return ORIGIN.copy()

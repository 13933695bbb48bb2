"""Helpers shared by the I/O test modules: the CRS text QGIS gives, the coordinates as a
file stores them, and clouds written tile by tile."""

from __future__ import annotations

import laspy
import numpy as np

from slopechange.io import PointCloud
from slopechange.io.tiled_output import open_tiled_writer

UTM42 = 'PROJCS["WGS 84 / UTM zone 42N",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],PRIMEM["Greenwich",0],UNIT["degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],PARAMETER["central_meridian",69],PARAMETER["scale_factor",0.9996],PARAMETER["false_easting",500000],UNIT["metre",1],AUTHORITY["EPSG","32642"]]'  # noqa: E501
ORIGIN = np.array([431000.0, 5210000.0, 1200.0])


def textured_slope(n, seed=0, las_header=True):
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


def computed_results(n, seed=1):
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


def wkt2(wkt):
    """The WKT2 a QGIS CRS object gives back for ``wkt`` (what the algorithms pass)."""
    from osgeo import osr

    srs = osr.SpatialReference()
    srs.ImportFromWkt(wkt)
    return srs.ExportToWkt(["FORMAT=WKT2_2019"])


def stored(cloud, header):
    """The coordinates as the file stores them (rounded to the LAS grid), file units."""
    return np.round((cloud.xyz - header.offsets) / header.scales) * header.scales + header.offsets


def subset(cloud: PointCloud, index: np.ndarray) -> PointCloud:
    """The points ``index`` of ``cloud``, with its header, CRS and metadata."""
    attributes = {name: values[index] for name, values in cloud.attributes.items()}
    return PointCloud(
        cloud.xyz[index], attributes, cloud.crs_wkt, cloud.metadata, cloud.source, cloud._header
    )


def bounds(cloud):
    return cloud.xyz.min(axis=0), cloud.xyz.max(axis=0)


def write_tiled(path, cloud, new, tiles=None, **options):
    """Write ``cloud`` with ``new`` to ``path`` tile by tile: by the COPC writer's own tiles,
    or by the tile number ``tiles`` (n,) of each point for a VPC."""
    dtypes = {name: values.dtype for name, values in new.items()}
    with open_tiled_writer(path, cloud, dtypes, bounds(cloud), **options) as writer:
        if tiles is None:
            tiles = writer.tile_index(cloud.xyz)
        for tile in np.unique(tiles):
            index = np.flatnonzero(tiles == tile)
            writer.add_tile(subset(cloud, index), {k: v[index] for k, v in new.items()})


def grid_tiles(xyz, count_per_side):
    """The number of the square of a ``count_per_side``² grid holding each point."""
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    cell = np.minimum((xyz[:, :2] - lo[:2]) / (hi - lo)[:2] * count_per_side, count_per_side - 1)
    cell = cell.astype(int)
    return cell[:, 0] * count_per_side + cell[:, 1]

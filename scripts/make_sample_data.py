"""Build the sample data in resources/sample/ from the real point clouds, deterministically.

* autzen-bmx-2010.las, autzen-bmx-2023.las: byte-identical copies of PDAL's two ALS epochs.
* mountain_2021.laz: the ground points (class 2) of PDAL's hexbin-crop.las, unchanged.
* mountain_2022.laz, mountain_2023.laz: the same terrain with a detachment scar (moved
  inward along the local normal) and a bulge (outward), each a cosine-tapered disk, then
  re-sampled at new positions and given Gaussian noise in z.
* stable_areas.geojson: polygons over unchanged ground, EPSG:32642.

Prints the known answers (areas of change above a level of detection) for the README.
Usage: .venv/bin/python scripts/make_sample_data.py [source data folder]
"""

from __future__ import annotations

import datetime
import hashlib
import json
import math
import os
import shutil
import sys

import laspy
import numpy as np
from scipy.interpolate import CloughTocher2DInterpolator, LinearNDInterpolator
from scipy.spatial import Delaunay, cKDTree

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "resources", "sample")
DATA = sys.argv[1] if len(sys.argv) > 1 else "/work/shared/data"
MOUNTAIN = os.path.join(DATA, "pdal_hexbin_crop_mountain_als", "hexbin-crop.las")
AUTZEN = [
    os.path.join(DATA, "pdal_autzen_bmx_2010_2023", f"autzen-bmx-{y}.las") for y in (2010, 2023)
]

SEED = 20210601
NOISE_Z = 0.05  # m, standard deviation of the added Gaussian noise in z
JITTER_XY = 0.5  # m, standard deviation of the horizontal shift of each re-sampled point
DROP = 0.10  # fraction of points dropped, and the same fraction duplicated (re-jittered)
NORMAL_RADIUS = 5.0  # m, radius of the plane fit giving the local normal of the deformation
CELL = 0.1  # m, grid cell of the fine triangulation used for the true surface areas
LODS = (0.1, 0.2, 0.3, 0.5)  # m, levels of detection for which the areas are printed

# Deformations: centre (m, EPSG:32642), radius a (m) and signed change along the normal (m).
FEATURES = {
    "scar": {"x": 393870.0, "y": 3689170.0, "radius": 25.0, "change": {2022: -2.0, 2023: -3.0}},
    "bulge": {"x": 393975.0, "y": 3689120.0, "radius": 20.0, "change": {2022: 1.5, 2023: 2.0}},
}
# Stable areas (EPSG:32642): away from both deformations and 5 m or more inside the data.
STABLE = {
    "northeast": [(393925, 3689175), (393950, 3689175), (393950, 3689198), (393925, 3689198)],
    "south": [(393895, 3689092), (393935, 3689092), (393935, 3689112), (393895, 3689112)],
    "west": [(393785, 3689130), (393808, 3689130), (393808, 3689165), (393785, 3689165)],
}


def taper(rho: np.ndarray, radius: float) -> np.ndarray:
    """Cosine taper: 1 at the centre, 0 at and beyond ``radius`` (rho, radius in m)."""
    return np.where(rho < radius, 0.5 * (1.0 + np.cos(np.pi * rho / radius)), 0.0)


def radius_above(lod: float, depth: float, radius: float) -> float:
    """Plan radius (m) inside which the tapered change of ``depth`` (m) exceeds ``lod`` (m)."""
    if lod >= abs(depth):
        return 0.0
    return radius / math.pi * math.acos(2.0 * lod / abs(depth) - 1.0)


def local_normals(xyz: np.ndarray, index: np.ndarray) -> np.ndarray:
    """Upward unit normals (n, 3) of planes fitted to points within NORMAL_RADIUS of xyz[index]."""
    tree = cKDTree(xyz)
    normals = np.empty((index.size, 3))
    for k, neighbours in enumerate(tree.query_ball_point(xyz[index], NORMAL_RADIUS)):
        pts = xyz[neighbours] - xyz[neighbours].mean(axis=0)
        normal = np.linalg.svd(pts, full_matrices=False)[2][2]
        normals[k] = normal if normal[2] > 0 else -normal
    return normals


def deform(xyz: np.ndarray, year: int) -> np.ndarray:
    """Points moved along their local normal by every feature's change for ``year``."""
    out = xyz.copy()
    for feature in FEATURES.values():
        rho = np.hypot(xyz[:, 0] - feature["x"], xyz[:, 1] - feature["y"])
        inside = np.flatnonzero(rho < feature["radius"])
        shift = feature["change"][year] * taper(rho[inside], feature["radius"])
        out[inside] += shift[:, None] * local_normals(xyz, inside)
    return out


def resample(xyz: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """New points on the surface through ``xyz`` (Clough-Tocher C1 interpolation of its
    Delaunay triangulation): the source points minus DROP of them, plus DROP duplicates,
    each shifted by JITTER_XY in x and y, with z from the surface plus NOISE_Z noise.

    Returns the points and, for each, the index of the source point it came from.
    """
    n = len(xyz)
    source = np.concatenate([np.flatnonzero(rng.random(n) >= DROP), rng.choice(n, int(DROP * n))])
    xy = xyz[source, :2] + rng.normal(0.0, JITTER_XY, (source.size, 2))
    z = CloughTocher2DInterpolator(Delaunay(xyz[:, :2]), xyz[:, 2])(xy)
    ok = np.isfinite(z)
    z = z[ok] + rng.normal(0.0, NOISE_Z, int(ok.sum()))
    order = np.argsort(source[ok], kind="stable")  # keep the survey's point order
    return np.column_stack([xy[ok], z])[order], source[ok][order]


def write_laz(path: str, src: laspy.LasData, xyz: np.ndarray, source: np.ndarray, year: int):
    """LAS 1.4 point format 6 LAZ with the source's scales, offsets and WKT, dated June 1."""
    header = laspy.LasHeader(point_format=6, version="1.4")
    header.scales = src.header.scales
    header.offsets = src.header.offsets
    wkt = src.header.vlrs.get("WktCoordinateSystemVlr")[0].string.rstrip("\0")
    header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(wkt))
    header.global_encoding.wkt = True
    header.system_identifier = "Slope Change sample"
    header.generating_software = "make_sample_data.py"
    header.creation_date = datetime.date(year, 6, 1)
    las = laspy.LasData(header)
    las.x, las.y, las.z = xyz[:, 0], xyz[:, 1], xyz[:, 2]
    for name in ("intensity", "return_number", "number_of_returns", "point_source_id"):
        setattr(las, name, np.asarray(src[name])[source])
    las.classification = np.full(len(xyz), 2, np.uint8)
    las.gps_time = np.asarray(src.gps_time)[source]
    las.write(path)


def surface_area(xyz: np.ndarray, cx: float, cy: float, radius: float) -> tuple[float, float]:
    """(3-D area of the TIN of ``xyz`` inside the plan disk, area on its best-fit plane), m².

    The TIN is re-sampled on a CELL grid; each cell whose centre lies in the disk adds its
    two triangles. The plane area is the plan area divided by the cosine of the tilt of the
    plane fitted to the points in the disk.
    """
    if radius <= 0:
        return 0.0, 0.0
    tin = LinearNDInterpolator(Delaunay(xyz[:, :2]), xyz[:, 2])
    g = np.arange(-radius - CELL, radius + CELL, CELL)
    gx, gy = np.meshgrid(cx + g, cy + g, indexing="ij")
    gz = tin(gx, gy)
    a, b, c, d = gz[:-1, :-1], gz[1:, :-1], gz[:-1, 1:], gz[1:, 1:]
    # two triangles (a, b, d) and (a, d, c) on a square of side CELL
    t1 = 0.5 * np.sqrt(CELL**4 + CELL**2 * ((b - a) ** 2 + (d - b) ** 2))
    t2 = 0.5 * np.sqrt(CELL**4 + CELL**2 * ((c - a) ** 2 + (d - c) ** 2))
    mx, my = gx[:-1, :-1] + CELL / 2, gy[:-1, :-1] + CELL / 2
    inside = np.hypot(mx - cx, my - cy) < radius
    area = float(np.nansum((t1 + t2)[inside]))
    near = xyz[np.hypot(xyz[:, 0] - cx, xyz[:, 1] - cy) < radius]
    normal = np.linalg.svd(near - near.mean(axis=0), full_matrices=False)[2][2]
    return area, math.pi * radius**2 / abs(normal[2])


def write_stable(path: str) -> None:
    """GeoJSON polygons with a legacy "crs" member naming EPSG:32642."""
    features = [
        {
            "type": "Feature",
            "properties": {"id": i + 1, "name": name},
            "geometry": {"type": "Polygon", "coordinates": [[list(p) for p in ring + ring[:1]]]},
        }
        for i, (name, ring) in enumerate(STABLE.items())
    ]
    doc = {
        "type": "FeatureCollection",
        "name": "stable_areas",
        "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32642"}},
        "features": features,
    }
    with open(path, "w", encoding="utf-8") as handle:
        json.dump(doc, handle, indent=1)
        handle.write("\n")


def check_stable(xyz: np.ndarray) -> None:
    """Fail unless every stable polygon is ≥ 10 m from the deformations and inside the data."""
    tree = cKDTree(xyz[:, :2])
    for name, ring in STABLE.items():
        pts = np.array(ring, float)
        for feature in FEATURES.values():
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            nearest = np.clip([feature["x"], feature["y"]], lo, hi)
            gap = math.dist(nearest, (feature["x"], feature["y"])) - feature["radius"]
            assert gap >= 10.0, (name, gap)
        assert tree.query(pts, distance_upper_bound=5.0)[0].max() < 5.0, name


def main() -> None:
    os.makedirs(OUT, exist_ok=True)
    for path in AUTZEN:
        target = os.path.join(OUT, os.path.basename(path))
        shutil.copyfile(path, target)
        with open(target, "rb") as a, open(path, "rb") as b:
            assert hashlib.sha256(a.read()).digest() == hashlib.sha256(b.read()).digest()

    src = laspy.read(MOUNTAIN)
    src = src[src.classification == 2]
    xyz = np.column_stack([src.x, src.y, src.z])
    check_stable(xyz)
    write_laz(os.path.join(OUT, "mountain_2021.laz"), src, xyz, np.arange(len(xyz)), 2021)
    rng = np.random.default_rng(SEED)
    for year in (2022, 2023):
        points, source = resample(deform(xyz, year), rng)
        write_laz(os.path.join(OUT, f"mountain_{year}.laz"), src, points, source, year)
        print(f"mountain_{year}.laz: {len(points)} points")
    write_stable(os.path.join(OUT, "stable_areas.geojson"))

    print(f"mountain_2021.laz: {len(xyz)} points")
    print("feature year change_m lod_m a_L_m plan_m2 plane_m2 surface_m2")
    for name, feature in FEATURES.items():
        for year, change in feature["change"].items():
            for lod in (0.0,) + LODS:
                a_l = radius_above(lod, change, feature["radius"])
                surface, plane = surface_area(xyz, feature["x"], feature["y"], a_l)
                plan = math.pi * a_l**2
                print(
                    f"{name} {year} {change:+.1f} {lod:.2f} {a_l:.3f} {plan:.1f} {plane:.1f} "
                    f"{surface:.1f}"
                )


if __name__ == "__main__":
    main()

"""Benchmark of writing one output cloud whole (in memory) or tile by tile.

The same synthetic slope (bench/synthetic.py's surface, 62.5 points per m²) of N points is
written (a) whole with write_point_cloud to .copc.laz, (b) streamed in 16 tiles to one
.copc.laz, (c) in 16 tiles to a .vpc of COPC tiles, (d) whole to .laz, (e) in 16 tiles to
one .laz, (f) in 16 tiles to one .las. In the tiled cases each tile is made just before it
is written, so the cloud is never whole in memory. Each case runs in a fresh
process so its peak memory (resource.getrusage) is its own; the time is the writing only.
Usage: .venv/bin/python bench/bench_tiled_output.py [millions of points]   (default: 10)
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ORIGIN = np.array([500000.0, 5000000.0, 300.0])
TILES_PER_SIDE = 4  # 16 tiles: the columns of the COPC octree's depth-2 nodes
DENSITY = 62.5  # points per m², as bench/synthetic.py


def side_m(n: int) -> float:
    """Side (m) of the square slope of ``n`` points, a multiple of the tile count in mm."""
    return round(np.sqrt(n / DENSITY) / TILES_PER_SIDE) * TILES_PER_SIDE


def tile_points(n: int, tile: int):
    """The points of tile ``tile`` (of 16) of the ``n``-point slope: coordinates on the 1 mm
    grid strictly inside the tile's square, and their attributes and result."""
    from synthetic import NOISE, _surface

    rng = np.random.default_rng(tile)
    count = n // TILES_PER_SIDE**2
    step = side_m(n) / TILES_PER_SIDE
    corner = np.array(divmod(tile, TILES_PER_SIDE)) * step
    xy = corner + np.round(rng.uniform(0.0, step - 0.001, (count, 2)), 3)
    z = _surface(xy[:, 0], xy[:, 1]) + rng.normal(0.0, NOISE, count)
    xyz = np.column_stack([xy, np.round(z, 3)]) + ORIGIN
    attributes = {
        "intensity": rng.integers(0, 65535, count).astype(np.uint16),
        "return_number": np.ones(count, np.uint8),
        "number_of_returns": np.ones(count, np.uint8),
        "gps_time": rng.uniform(0.0, 3600.0, count),
    }
    return xyz, attributes, {"distance": rng.normal(0.0, 0.02, count).astype(np.float32)}


def cloud_of(xyz, attributes):
    import laspy

    from slopechange.io import PointCloud

    header = laspy.LasHeader(version="1.4", point_format=6)
    header.scales, header.offsets = np.full(3, 0.001), ORIGIN
    return PointCloud(np.ascontiguousarray(xyz), attributes, None, {}, "synthetic", header)


def total_bounds(n: int):
    """Bounds of the slope known before any point is made (as from an input's header)."""
    side = side_m(n)
    return ORIGIN + (0.0, 0.0, -5.0), ORIGIN + (side, side, 0.5 * side)


def write_whole(n: int, path: str) -> float:
    from slopechange.io import write_point_cloud

    parts = [tile_points(n, tile) for tile in range(TILES_PER_SIDE**2)]
    xyz = np.concatenate([p[0] for p in parts])
    attributes = {k: np.concatenate([p[1][k] for p in parts]) for k in parts[0][1]}
    new = {"distance": np.concatenate([p[2]["distance"] for p in parts])}
    del parts
    cloud = cloud_of(xyz, attributes)
    start = time.perf_counter()
    write_point_cloud(path, cloud, new)
    return time.perf_counter() - start


def write_tiles(n: int, path: str) -> float:
    from slopechange.io.tiled_output import open_tiled_writer

    xyz, attributes, _ = tile_points(n, 0)
    template = cloud_of(xyz[:0], {name: values[:0] for name, values in attributes.items()})
    making = 0.0
    start = time.perf_counter()
    with open_tiled_writer(path, template, {"distance": np.float32}, total_bounds(n)) as writer:
        for tile in range(TILES_PER_SIDE**2):
            begin = time.perf_counter()
            xyz, attributes, new = tile_points(n, tile)
            cloud = cloud_of(xyz, attributes)
            making += time.perf_counter() - begin
            writer.add_tile(cloud, new)
            del xyz, attributes, new, cloud
    return time.perf_counter() - start - making


def size_mb(path: str) -> float:
    """Size of the output ``path`` with the tile folder of a VPC."""
    folder = path[: -len(".vpc")] if path.endswith(".vpc") else None
    files = [path] + ([os.path.join(folder, f) for f in os.listdir(folder)] if folder else [])
    return sum(os.path.getsize(f) for f in files) / 1024**2


#: each case: its label, whether the cloud is written whole, the output's extension
CASES = {
    "whole": ("(a) whole, .copc.laz", True, "copc.laz"),
    "copc": ("(b) 16 tiles, .copc.laz", False, "copc.laz"),
    "vpc": ("(c) 16 tiles, .vpc", False, "vpc"),
    "whole-laz": ("(d) whole, .laz", True, "laz"),
    "laz": ("(e) 16 tiles, .laz", False, "laz"),
    "las": ("(f) 16 tiles, .las", False, "las"),
}


def run_one(case: str, n: int, folder: str) -> None:
    """Run one case in this process and print its line."""
    label, whole, extension = CASES[case]
    path = os.path.join(folder, f"{case}.{extension}")
    seconds = (write_whole if whole else write_tiles)(n, path)
    peak_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    print(
        f"{label:<24} {n / 1e6:>5.1f} M points  "
        f"{seconds:7.1f} s  peak {peak_gb:5.2f} GB  output {size_mb(path):7.1f} MB",
        flush=True,
    )


def main() -> None:
    """Each case in its own process."""
    if len(sys.argv) == 4 and sys.argv[1] == "--one":
        run_one(sys.argv[2], int(sys.argv[3]), os.environ["BENCH_FOLDER"])
        return
    n = int(float(sys.argv[1]) * 1e6) if len(sys.argv) > 1 else 10_000_000
    with tempfile.TemporaryDirectory() as folder:
        environment = {**os.environ, "BENCH_FOLDER": folder}
        environment["PYTHONPATH"] = os.pathsep.join([ROOT, os.path.join(ROOT, "bench")])
        for case in CASES:
            subprocess.run(
                [sys.executable, __file__, "--one", case, str(n)], env=environment, check=True
            )


if __name__ == "__main__":
    main()

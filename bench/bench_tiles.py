"""Benchmark of reading a cloud tile by tile: the one-pass tile store of a LAZ and the
region reads of the same tiles from a COPC, against reading the whole file.

The cloud is the synthetic survey of bench_io (default 10 M points over 500 m x 500 m);
the tiles are planned for a 2 m halo, a 256 MB budget and 200 bytes per point. Each
figure runs in a fresh process so its peak memory (resource.getrusage) is its own.
Usage: .venv/bin/python bench/bench_tiles.py [millions of points]   (default: 10)
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time

from bench_io import ROOT, synthetic_cloud

HALO = 2.0  # file units (m)
BUDGET = 256e6  # bytes for one tile's halo points
BYTES_PER_POINT = 200.0
TASKS = ("read whole laz", "tile store laz", "read whole copc", "tiles from copc")


def run_one(task: str, n: int, folder: str) -> None:
    """Run one measurement in this process and print its line."""
    from slopechange.engine.tiles import plan_tiles
    from slopechange.io import read_point_cloud
    from slopechange.io.regions import cloud_extent, open_region_reader

    path = os.path.join(folder, f"bench_{n}.{'copc.laz' if 'copc' in task else 'laz'}")
    start = time.perf_counter()
    if task.startswith("read whole"):
        points, tiles = read_point_cloud(path).n, []
    else:
        tiles = plan_tiles(cloud_extent(path), HALO, BUDGET, BYTES_PER_POINT)
        with open_region_reader(path, tiles, temp_folder=folder) as reader:
            filled = time.perf_counter() - start
            points = sum(reader.read(tile).n for tile in tiles)
    seconds = time.perf_counter() - start
    peak_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    detail = f"  {len(tiles)} tiles, {points:,} halo points" if tiles else ""
    if task.startswith("tile store"):
        detail += f", store filled in {filled:.1f} s"
    print(f"{task:<16} {n / 1e6:>4g} M  {seconds:7.1f} s  peak {peak_gb:5.2f} GB{detail}")


def write_inputs(n: int, folder: str) -> None:
    """The synthetic cloud as LAZ and COPC."""
    from slopechange.io import write_point_cloud

    cloud = synthetic_cloud(n)
    for extension in ("laz", "copc.laz"):
        write_point_cloud(os.path.join(folder, f"bench_{n}.{extension}"), cloud, {})


def main() -> None:
    """Write the inputs once, then each measurement in its own process."""
    if len(sys.argv) == 4 and sys.argv[1] in ("--one", "--write"):
        if sys.argv[1] == "--write":
            write_inputs(int(sys.argv[3]), os.environ["BENCH_FOLDER"])
        else:
            run_one(sys.argv[2].replace("_", " "), int(sys.argv[3]), os.environ["BENCH_FOLDER"])
        return
    n = int(float(sys.argv[1]) * 1e6) if len(sys.argv) > 1 else 10_000_000
    with tempfile.TemporaryDirectory() as folder:
        environment = {**os.environ, "BENCH_FOLDER": folder, "PYTHONPATH": ROOT}
        for task in ("inputs", *TASKS):
            mode = "--write" if task == "inputs" else "--one"
            command = [sys.executable, __file__, mode, task.replace(" ", "_"), str(n)]
            subprocess.run(command, env=environment, check=True)
        left = [name for name in os.listdir(folder) if not name.startswith("bench_")]
        print(f"left in the folder after the runs: {left or 'nothing'}")


if __name__ == "__main__":
    main()

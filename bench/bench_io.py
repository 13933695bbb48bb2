"""Benchmark of point cloud reading and writing (LAZ and COPC) at 1 M and 20 M points.

Each figure runs in a fresh process so its peak memory (resource.getrusage) is its own.
Usage: .venv/bin/python bench/bench_io.py [millions of points ...]   (default: 1 20)
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def synthetic_cloud(n: int):
    """A rough slope of ``n`` points with intensity, gps_time and one float32 result."""
    import laspy
    import numpy as np

    from slopechange.io import PointCloud

    rng = np.random.default_rng(1)
    xy = rng.uniform(0.0, 500.0, size=(n, 2))
    z = 0.4 * xy[:, 0] + 5.0 * np.sin(xy[:, 1] / 30.0) + rng.normal(0.0, 0.05, n)
    xyz = np.round(np.column_stack([xy + (600000.0, 5100000.0), z + 800.0]), 3)
    header = laspy.LasHeader(version="1.4", point_format=6)
    header.scales, header.offsets = np.full(3, 0.001), np.array([600000.0, 5100000.0, 0.0])
    attributes = {
        "intensity": rng.integers(0, 65535, n).astype(np.uint16),
        "return_number": np.ones(n, np.uint8),
        "number_of_returns": np.ones(n, np.uint8),
        "gps_time": np.sort(rng.uniform(0.0, 3600.0, n)),
    }
    return PointCloud(np.ascontiguousarray(xyz), attributes, None, {}, "synthetic", header)


def run_one(task: str, n: int, folder: str) -> None:
    """Run one measurement in this process and print its line."""
    import numpy as np

    from slopechange.io import read_point_cloud, write_point_cloud

    extension = "copc.laz" if task.endswith("copc") else "laz"
    path = os.path.join(folder, f"bench_{n}.{extension}")
    if task.startswith("write"):
        cloud = synthetic_cloud(n)
        distance = np.random.default_rng(2).normal(0.0, 0.02, n).astype(np.float32)
        start = time.perf_counter()
        write_point_cloud(path, cloud, {"distance": distance})
    else:
        start = time.perf_counter()
        read_point_cloud(path)
    seconds = time.perf_counter() - start
    peak_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    size_mb = os.path.getsize(path) / 1024**2
    print(
        f"{task:<11} {n / 1e6:>5.0f} M points  {seconds:7.1f} s  peak {peak_gb:5.2f} GB"
        f"  file {size_mb:7.1f} MB",
        flush=True,
    )


def main() -> None:
    """Write then read LAZ and COPC for each size, each step in its own process."""
    if len(sys.argv) == 4 and sys.argv[1] == "--one":
        run_one(sys.argv[2], int(sys.argv[3]), os.environ["BENCH_FOLDER"])
        return
    sizes = [int(float(a) * 1e6) for a in sys.argv[1:]] or [1_000_000, 20_000_000]
    with tempfile.TemporaryDirectory() as folder:
        environment = {**os.environ, "BENCH_FOLDER": folder}
        environment["PYTHONPATH"] = ROOT
        for n in sizes:
            for task in ("write laz", "read laz", "write copc", "read copc"):
                subprocess.run(
                    [sys.executable, __file__, "--one", task.replace(" ", "_"), str(n)],
                    env=environment,
                    check=True,
                )


if __name__ == "__main__":
    main()

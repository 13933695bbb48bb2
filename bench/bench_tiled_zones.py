"""Benchmark of Cluster Zones tile by tile against the in-memory run, on a Normal Distance
output of 3 M points (default).

The cloud: a gently sloping surface (random points, ~100 per m²) whose distances are 2 cm
noise plus 300 discs of change (0.5–6 m radius, ±0.1–0.4 m); LoD 0.06 m, single
linkage with F = 4.5 (or DBSCAN), zones of at least 10 points. "memory las" reads the
whole LAS and calls ``cluster_zones`` as the adapter does ("memory copc": the same from
the COPC copy, whose points are in another order); "tiled las" and "tiled copc" run
``TiledZones`` over tiles planned for a small budget (many tiles). Each figure runs in a
fresh process so that its peak resident memory (resource.getrusage) is its own; the zones
are then compared: count, ids of every point, areas.

    .venv/bin/python bench/bench_tiled_zones.py [millions of points] [--method dbscan]
"""

from __future__ import annotations

import argparse
import os
import pathlib
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

DENSITY = 100.0  # points per m²
LOD = 0.06
FACTOR = 4.5
MEMORY_LIMIT_GB = 0.1  # a small budget: many tiles
TASKS = ("memory las", "tiled las", "memory copc", "tiled copc")


def write_cloud(count: int, folder: str) -> str:
    """The synthetic Normal Distance output as LAS (and its COPC copy)."""
    import laspy

    from slopechange.io import read_point_cloud, write_point_cloud

    rng = np.random.default_rng(7)
    side = np.sqrt(count / DENSITY)
    x, y = rng.uniform(0, side, (2, count))
    z = 0.3 * x + 2.0 * np.sin(y / 15.0) + rng.normal(0, 0.005, count)
    distance = rng.normal(0, 0.02, count)
    for _ in range(300):
        cx, cy = rng.uniform(0, side, 2)
        near = np.hypot(x - cx, y - cy) < rng.uniform(0.5, 6.0)
        distance[near] += rng.choice([-1.0, 1.0]) * rng.uniform(0.1, 0.4)
    header = laspy.LasHeader(point_format=6, version="1.4")
    header.offsets, header.scales = [500_000.0, 4_600_000.0, 0.0], [1e-4] * 3
    fields = {
        "distance": distance,
        **{f"distance_{a}": distance * w for a, w in zip("xyz", (-0.29, 0, 0.96))},
    }
    for name in fields:
        header.add_extra_dim(laspy.ExtraBytesParams(name=name, type=np.float32))
    data = laspy.LasData(header)
    data.x, data.y, data.z = x + 500_000.0, y + 4_600_000.0, z + 300.0
    for name, values in fields.items():
        data[name] = values.astype(np.float32)
    path = os.path.join(folder, "distances.las")
    data.write(path)
    write_point_cloud(os.path.join(folder, "distances.copc.laz"), read_point_cloud(path), {})
    return path


def run_one(task: str, folder: str, method: str) -> None:
    """One measurement in this process: prints its line, saves the zones for comparison."""
    from slopechange.engine.zones import cluster_zones
    from slopechange.execution import ExecutionSettings
    from slopechange.io import read_point_cloud
    from slopechange.io.regions import cloud_extent
    from slopechange.workflow.settings import ZoneSettings
    from slopechange.workflow.tiled import TiledSettings
    from slopechange.workflow.tiled_zones import (
        DistanceInput,
        TiledZones,
        plan_zone_tiles,
    )

    path = os.path.join(folder, "distances.copc.laz" if "copc" in task else "distances.las")
    zone_settings = ZoneSettings(method, FACTOR)
    start = time.perf_counter()
    detail = ""
    if task.startswith("memory"):
        cloud = read_point_cloud(path)
        a = cloud.attributes
        result = cluster_zones(
            cloud.xyz,
            a["distance"].astype(np.float64),
            LOD,
            method=method,
            factor=FACTOR,
            components=np.column_stack([a[f"distance_{k}"] for k in "xyz"]).astype(float),
        )
        ids = result.point_zone_id
    else:
        settings = TiledSettings(MEMORY_LIMIT_GB, ExecutionSettings(threads=2))
        source = DistanceInput(path, "distance")
        tiles = plan_zone_tiles(source, settings, bytes_per_point=200.0)
        ids = np.zeros(cloud_extent(path).point_count, dtype=np.int32)
        with TiledZones(source, zone_settings, LOD, tiles, settings, folder) as run:
            result = run.run()
            for number in range(len(tiles)):
                positions, zone_ids = run.zone_ids_of_tile(number)
                ids[positions] = zone_ids
        detail = f"  {len(tiles)} tiles"
    seconds = time.perf_counter() - start
    peak_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    areas = np.array([z.area_m2 for z in result.zones])
    np.savez(os.path.join(folder, f"{task.replace(' ', '_')}.npz"), ids=ids, areas=areas)
    print(
        f"{task:<11} {seconds:7.1f} s  peak {peak_gb:5.2f} GB  {len(result.zones)} zones, "
        f"link {result.link_distance[-1]:.6f} / {result.link_distance[1]:.6f} m{detail}",
        flush=True,
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("millions", nargs="?", type=float, default=3.0)
    parser.add_argument("--method", default="linkage", choices=("linkage", "dbscan"))
    parser.add_argument("--task", help=argparse.SUPPRESS)
    parser.add_argument("--folder", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.task == "write":
        write_cloud(int(args.millions * 1e6), args.folder)
        return
    if args.task:
        run_one(args.task, args.folder, args.method)
        return
    with tempfile.TemporaryDirectory() as folder:
        # in a process of its own: a child's peak memory counts its parent's at the fork
        subprocess.run(
            [sys.executable, __file__, str(args.millions), "--task", "write", "--folder", folder],
            check=True,
        )
        print(f"{args.millions:g} M points, {args.method}, budget {MEMORY_LIMIT_GB} GB (tiled)")
        for task in TASKS:
            subprocess.run(
                [sys.executable, __file__, "--task", task, "--folder", folder]
                + ["--method", args.method],
                check=True,
            )
        for task in ("tiled las", "tiled copc"):  # COPC keeps its points in another order
            reference = np.load(os.path.join(folder, f"memory_{task.split()[1]}.npz"))
            tiled = np.load(os.path.join(folder, f"{task.replace(' ', '_')}.npz"))
            same_ids = np.array_equal(tiled["ids"], reference["ids"])
            worst = (
                float(np.max(np.abs(tiled["areas"] / reference["areas"] - 1.0), initial=0.0))
                if tiled["areas"].shape == reference["areas"].shape
                else float("nan")
            )
            print(
                f"{task}: zones {len(tiled['areas'])} vs {len(reference['areas'])}, zone id "
                f"of every point identical: {same_ids}, largest area difference {worst:.2e}"
            )


if __name__ == "__main__":
    main()

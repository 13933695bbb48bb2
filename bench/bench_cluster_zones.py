"""Benchmark of Routine 2 (cluster analysis and zone areas) on about 1,000,000 significant points.

A 2.5 M-point cliff (a plane dipping 70° to the south-east, 6 cm spacing, jittered) carries
scars and bulges of random radius plus 2 cm noise; with LoD = 0.06 m about 1 M points are
significant. Times one ``cluster_zones`` call (numba kernels compiled beforehand), split into
its stages: mean nearest-neighbour distance, clustering, hulls + areas + attributes.

    .venv/bin/python bench/bench_cluster_zones.py [--method dbscan] [--hull concave] [--factor F]
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from slopechange.engine import zones  # noqa: E402

LOD = 0.06


def synthetic_cliff(n_side=1580, spacing=0.06, seed=1):
    """Points (m) of a jittered grid on a dipping plane, and their distances (m)."""
    rng = np.random.default_rng(seed)
    u, v = np.meshgrid(np.arange(n_side) * spacing, np.arange(n_side) * spacing)
    u = u.ravel() + rng.uniform(-0.3, 0.3, u.size) * spacing
    v = v.ravel() + rng.uniform(-0.3, 0.3, v.size) * spacing
    dip, dip_direction = np.radians(70.0), np.radians(135.0)
    strike = np.array([-np.cos(dip_direction), np.sin(dip_direction), 0.0])
    down_dip = np.array(
        [np.sin(dip_direction) * np.cos(dip), np.cos(dip_direction) * np.cos(dip), -np.sin(dip)]
    )
    xyz = 500000.0 + np.outer(u, strike) + np.outer(v, down_dip)
    xyz[:, 2] += 300.0
    extent = n_side * spacing
    distance = rng.normal(0.0, 0.02, u.size)
    for _ in range(60):
        cu, cv = rng.uniform(0, extent, 2)
        radius = rng.uniform(0.5, 8.0)
        depth = rng.choice([-1.0, 1.0]) * rng.uniform(0.1, 0.5)
        near = np.hypot(u - cu, v - cv) < radius
        distance[near] += depth
    return xyz, distance


STAGES = {
    "mean_nearest_neighbour_distance": "mean nearest-neighbour distance",
    "single_linkage": "clustering (single linkage)",
    "dbscan": "clustering (DBSCAN)",
    "describe_zones": "hulls, areas, attributes",
}


def timed(function, name, seconds):
    """``function`` adding its run time to ``seconds[name]``."""

    def run(*args, **kwargs):
        start = time.perf_counter()
        try:
            return function(*args, **kwargs)
        finally:
            seconds[name] = seconds.get(name, 0.0) + time.perf_counter() - start

    return run


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--method", choices=zones.CLUSTER_METHODS, default="linkage")
    parser.add_argument("--hull", choices=zones.HULLS, default="convex")
    parser.add_argument("--factor", type=float, default=10.0, help="F (thesis: 12.8, 13)")
    args = parser.parse_args()
    args.method_function = "single_linkage" if args.method == "linkage" else "dbscan"

    xyz, distance = synthetic_cliff()
    components = distance[:, None] * np.array([0.6, -0.6, 0.5])
    zones.cluster_zones(
        xyz[:2000],
        distance[:2000],
        LOD,
        method=args.method,
        hull=args.hull,
        components=components[:2000],
    )  # compile (or load) the numba kernels
    significant = np.abs(distance) > LOD
    print(
        f"points {xyz.shape[0]:,}, significant {significant.sum():,} "
        f"(method {args.method}, hull {args.hull}, F {args.factor})"
    )

    stages = {}
    for name in ("mean_nearest_neighbour_distance", args.method_function, "describe_zones"):
        setattr(zones, name, timed(getattr(zones, name), name, stages))
    t = time.perf_counter()
    result = zones.cluster_zones(
        xyz,
        distance,
        LOD,
        method=args.method,
        factor=args.factor,
        hull=args.hull,
        components=components,
    )
    total = time.perf_counter() - t
    for name, label in STAGES.items():
        if name in stages:
            print(f"{label:36s} {stages[name]:7.2f} s")
    print(f"{'significance, size filter, rest':36s} {total - sum(stages.values()):7.2f} s")
    print(f"{'total (cluster_zones)':36s} {total:7.2f} s")
    links = {sign: round(link, 3) for sign, link in result.link_distance.items()}
    print(
        f"{len(result.zones)} zones, dropped small {result.dropped_small}, degenerate "
        f"{len(result.degenerate)}, link distance (m) {links}"
    )


if __name__ == "__main__":
    main()

"""Stage table of Morphometry and Normal Distance: where the time of a run goes.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_stages.py [millions]`` (default 1).
Writes the synthetic survey pair (bench/synthetic.py, ~250 points in a cube of R = 1 m) as
LAZ into a temporary folder, then times each stage as the algorithms run it: start-up
(a fresh Python importing the engine and loading its cached kernels), read (LAZ), grid
(sorting by cells), kernel(s), write (LAS). For each kernel it counts the candidate points
visited against the true neighbours (points inside the cube or prism), and gives the ns
per visit (wall time × threads / visits) next to the floor: the same arithmetic streamed
over contiguous points, with no search. Settings: R = 1 m; r = 0.5 m, Za = 5 m, Ra = 1 m.
"""

from __future__ import annotations

import importlib
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numba  # noqa: E402
import numpy as np  # noqa: E402
from bench_tiled import write_laz  # noqa: E402
from numba import prange  # noqa: E402
from synthetic import survey_pair  # noqa: E402

from slopechange.engine import grid as cells  # noqa: E402
from slopechange.engine.jit import parallel_jit  # noqa: E402
from slopechange.io import read_point_cloud, write_point_cloud  # noqa: E402

morphometry_module = importlib.import_module("slopechange.engine.morphometry")
distance_module = importlib.import_module("slopechange.engine.normal_distance")

R, r, ZA, RA = 1.0, 0.5, 5.0, 1.0


@parallel_jit
def _cube_visits(grid, half_side, rows, first, end):
    """Candidate points the cell-shared cube search visits: each query's shell, plus each
    cell's inner block once."""
    starts = grid.starts
    visits = np.zeros(end - first)
    for item in prange(cells.chunk_count(first, end)):
        shell = np.empty((2 * rows, 2), dtype=np.int64)
        inner = np.empty((rows, 2), dtype=np.int64)
        ranges = np.empty((4, 3), dtype=np.int64)
        start, stop = cells.chunk_queries(first, end, item)
        cell = cells.cell_of_point(starts, start)
        while start < stop:
            nshell, ninner = cells.cell_cube_runs(
                grid, starts[cell], starts[cell + 1], half_side, ranges, shell, inner
            )
            cell_stop = min(starts[cell + 1], stop)
            for i in range(start, cell_stop):
                for s in range(nshell):
                    visits[i - first] += shell[s, 1] - shell[s, 0]
            if start == starts[cell]:  # the inner block is summed once per cell
                for s in range(ninner):
                    visits[start - first] += inner[s, 1] - inner[s, 0]
            start = cell_stop
            cell += 1
    return visits


def floor_ns() -> float:
    """ns per visit of the plane fit's arithmetic (difference, test, nine sums) streamed
    over contiguous points with no search (one run of 200,000 points), one thread."""
    xyz = np.random.default_rng(0).uniform(0, 2, (200_000, 3))
    runs = np.array([[0, xyz.shape[0]]])
    moments = np.empty(10)
    morphometry_module.cube_moments(xyz, runs, 1, 1.0, 1.0, 1.0, R, moments)
    start = time.perf_counter()
    for _ in range(20):
        morphometry_module.cube_moments(xyz, runs, 1, 1.0, 1.0, 1.0, R, moments)
    return (time.perf_counter() - start) * 1e9 / (20 * xyz.shape[0])


def timed(function, *arguments):
    start = time.perf_counter()
    result = function(*arguments)
    return result, time.perf_counter() - start


def start_up() -> float:
    """Seconds for a fresh Python to import the engine and run both steps on a tiny cloud
    (kernels loaded from the cache)."""
    code = (
        "import sys; sys.path.insert(0, 'bench'); from synthetic import survey_pair;"
        "from slopechange.engine import morphometry, normal_distance;"
        "a, b = survey_pair(2000); m = morphometry(a, 1.0);"
        "import numpy as np; n = np.column_stack([m['normal_' + c] for c in 'xyz']);"
        "normal_distance(a, b, n, 0.5, 5.0, 1.0)"
    )
    subprocess.run([sys.executable, "-c", code], check=True)  # compiles on a first run
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True)
    return time.perf_counter() - start


#: False during the warm-up run (kernels loaded from the cache, not timed)
SHOW = [True]


def say(text: str) -> None:
    if SHOW[0]:
        print(text)


def row(stage: str, seconds: float) -> None:
    say(f"| {stage:<34} | {seconds:8.2f} |")


def plane_fit(xyz):
    """Grid and plane-fit kernel as morphometry() runs them; returns (grid, counts)."""
    grid, grid_seconds = timed(cells.build_grid, xyz, cells.CUBE_CELL_FRACTION * R)
    count = xyz.shape[0]
    normal, rough = np.empty((count, 3)), np.empty(count)
    counts = np.empty(count, dtype=np.int32)
    rows = cells.box_scratch_rows(R, grid.cell_size)
    arguments = (grid.cells, R, 10, rows, normal, rough, counts)
    _, kernel_seconds = timed(
        cells.run_blocks, morphometry_module._plane_fit_kernel, count, arguments
    )
    return grid, counts, normal[np.argsort(grid.order)], grid_seconds, kernel_seconds


def visits_row(name, visits, inside, seconds, floor):
    threads = numba.get_num_threads()
    ns = seconds * threads * 1e9 / visits
    say(
        f"| {name} visits: {visits / 1e6:,.1f} M candidates for {inside / 1e6:,.1f} M true "
        f"neighbours ({visits / inside:.2f}×); {ns:.1f} ns per visit per thread, floor "
        f"{floor:.1f} ns (the arithmetic streamed): {visits * floor / threads / 1e9:.2f} s "
        f"on {threads} threads |"
    )


def main(count: int, floor: float) -> None:
    reference, compared = survey_pair(count)
    with tempfile.TemporaryDirectory() as folder:
        paths = [os.path.join(folder, f"{name}.laz") for name in ("reference", "compared")]
        for path, xyz in zip(paths, (reference, compared)):
            write_laz(path, xyz)
        say(f"\n{count:,} points (+ {count:,} compared), {numba.get_num_threads()} threads")
        say("| stage | s |\n|---|---|")
        if SHOW[0]:
            row("start-up (imports, cached kernels)", start_up())
        say("| **Morphometry** (R = 1 m) | |")
        cloud, seconds = timed(read_point_cloud, paths[0])
        row("read (LAZ)", seconds)
        grid, counts, normal, grid_seconds, kernel_seconds = plane_fit(cloud.xyz)
        row("grid", grid_seconds)
        row("kernel (plane fit)", kernel_seconds)
        out = {f"normal_{a}": normal[:, k].astype(np.float32) for k, a in enumerate("xyz")}
        _, seconds = timed(write_point_cloud, os.path.join(folder, "m.las"), cloud, out)
        row("write (LAS, 3 attributes)", seconds)
        rows = cells.box_scratch_rows(R, grid.cell_size)
        visits = _cube_visits(grid.cells, R, rows, 0, count).sum()
        visits_row("plane fit", visits, counts.sum(), kernel_seconds, floor)

        say("| **Normal Distance** (r = 0.5 m, Za = 5 m, Ra = 1 m) | |")
        (first, second), seconds = timed(lambda: [read_point_cloud(p) for p in paths])
        row("read (2 × LAZ)", seconds)
        _, _, normal, grid_seconds, kernel_seconds = plane_fit(first.xyz)
        row("normals: grid + kernel", grid_seconds + kernel_seconds)
        start = time.perf_counter()
        corners = cells.bounds(first.xyz, second.xyz)
        grids = [cells.build_grid(c.xyz, r, corners) for c in (first, second)]
        heights = cells.column_heights(*grids)
        row("grid (2 clouds)", time.perf_counter() - start)
        sorted_normals = np.ascontiguousarray(normal[grids[0].order])
        outputs = [np.empty(count) for _ in range(3)] + [np.empty(count, np.int32) for _ in "ab"]
        distance, spread_c, spread_r, n_c, n_r = outputs
        prism_rows = cells.prism_scratch_rows(r, ZA / 2, r)
        arguments = (grids[0].cells, grids[1].cells, heights, sorted_normals, r, ZA / 2)
        arguments += (prism_rows, distance, n_c, n_r, spread_c, spread_r)
        _, prism_seconds = timed(cells.run_blocks, distance_module._prism_kernel, count, arguments)
        row("kernel (prisms)", prism_seconds)
        _, seconds = timed(distance_module.cube_average, first.xyz, distance, RA)
        row("kernel (averaging cube Ra)", seconds)
        out = {"distance": distance.astype(np.float32)}
        _, seconds = timed(write_point_cloud, os.path.join(folder, "d.las"), first, out)
        row("write (LAS, 1 attribute)", seconds)
        visits = 0.0
        usable = ~np.isnan(sorted_normals[:, 0])
        where = np.ascontiguousarray(grids[0].xyz[usable])
        unit = np.ascontiguousarray(sorted_normals[usable])
        for g in grids:
            visits += cells._prism_candidates(
                g.cells, heights, where, unit, r, ZA / 2, prism_rows
            ).sum()
        visits_row("prism", visits, float(n_c.sum()) + float(n_r.sum()), prism_seconds, floor)


if __name__ == "__main__":
    SHOW[0] = False
    main(3000, 1.0)
    SHOW[0] = True
    main(int(float(sys.argv[1] if len(sys.argv) > 1 else 1.0) * 1e6), floor_ns())

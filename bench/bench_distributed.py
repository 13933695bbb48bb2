"""Normal Distance through ``qgis_process`` in this process and on a ``dask.distributed``
cluster of a scheduler and two workers started on 127.0.0.1, once more with one worker
killed by its PID mid-run: wall times, and whether every point of every output equals the
in-process run's.

Usage: ``PYTHONPATH=. .venv/bin/python bench/bench_distributed.py [millions]`` (default 2:
a 2 M + 2 M pair of the synthetic rough slope, bench/synthetic.py, as LAZ). Every run uses
MEMORY_LIMIT=0.5 so that the in-process run is tiled too. The workers run ``dask worker
ADDRESS --nthreads 1`` with the plugin importable (``PYTHONPATH`` holding ``build/``, as
the README says); the killed worker is the first, once the printed progress reaches 40 %.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import laspy  # noqa: E402
import numpy as np  # noqa: E402
from bench_tiled import REPO, environment, write_pair  # noqa: E402

DASK = os.path.join(os.path.dirname(sys.executable), "dask")


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def start_cluster(env: dict) -> tuple[str, list[subprocess.Popen]]:
    """A scheduler and two single-threaded workers on 127.0.0.1 (scheduler first)."""
    address = f"tcp://127.0.0.1:{free_port()}"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "env": env}
    port = address.rsplit(":", 1)[1]
    processes = [
        subprocess.Popen(
            [DASK, "scheduler", "--host", "127.0.0.1", "--port", port, "--no-dashboard"], **quiet
        )
    ]
    worker = [DASK, "worker", address, "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1"]
    processes += [subprocess.Popen(worker, **quiet) for _ in range(2)]
    time.sleep(5.0)  # the workers register with the scheduler
    return address, processes


def run(env: dict, arguments: list[str], kill: subprocess.Popen | None = None):
    """Wall seconds and exit code of one ``qgis_process run``; with ``kill``, that process
    is killed (SIGKILL) once the printed progress reaches 40 %."""
    start = time.monotonic()
    process = subprocess.Popen(
        ["qgis_process", "run", *arguments],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    seen, killed_at = "", None
    while True:
        character = process.stdout.read(1)
        if not character:
            break
        seen += character
        if kill is not None and killed_at is None and "40..." in seen:
            os.kill(kill.pid, signal.SIGKILL)
            killed_at = time.monotonic() - start
    code = process.wait()
    if code:
        print(seen[-2000:])
    return time.monotonic() - start, code, killed_at


def differences(path: str, expected: str) -> str:
    """ "identical" when ``path`` holds the points of ``expected`` with every dimension
    equal, matched by position (the order of points inside an octree node follows the
    order of the tile reads, which differs between this process and the workers); else the
    dimensions that differ, with their count of points and largest difference."""
    got, want = laspy.read(path), laspy.read(expected)
    if len(got.points) != len(want.points):
        return f"{len(got.points):,} points instead of {len(want.points):,}"
    orders = [np.lexsort((cloud.Z, cloud.Y, cloud.X)) for cloud in (got, want)]
    found = []
    for name in want.point_format.dimension_names:
        a = np.asarray(got[name])[orders[0]].astype(float)
        b = np.asarray(want[name])[orders[1]].astype(float)
        differ = (a != b) & ~(np.isnan(a) & np.isnan(b))
        if differ.any():
            largest = np.nan_to_num(np.abs(a - b)[differ], nan=np.inf).max()
            found.append(f"{name}: {int(differ.sum())} points, largest {largest:.2g}")
    return "; ".join(found) or "identical"


def main(millions: float) -> None:
    with tempfile.TemporaryDirectory() as folder:
        reference, compared = write_pair(folder, int(millions * 1e6))
        env = environment(os.path.join(folder, "profile"))
        worker_env = dict(env, PYTHONPATH=os.pathsep.join([os.path.join(REPO, "build"), REPO]))
        common = ["slopechange:normaldistance", "--", f"REFERENCE={reference}"]
        common += [f"COMPARED={compared}", "MAX_LENGTH=3", "MEMORY_LIMIT=0.5"]
        outputs = {name: os.path.join(folder, f"{name}.copc.laz") for name in ("here", "a", "b")}
        wall, code, _ = run(env, [*common, f"OUTPUT={outputs['here']}"])
        print(f"{millions:g} M + {millions:g} M, in this process: {wall:.1f} s, exit {code}")
        address, processes = start_cluster(worker_env)
        try:
            cluster = [f"DASK_SCHEDULER={address}"]
            wall, code, _ = run(env, [*common, *cluster, f"OUTPUT={outputs['a']}"])
            verdict = differences(outputs["a"], outputs["here"])
            print(
                f"on the cluster (2 workers): {wall:.1f} s, exit {code}, "
                f"against this process: {verdict}"
            )
            wall, code, killed = run(
                env, [*common, *cluster, f"OUTPUT={outputs['b']}"], processes[1]
            )
            verdict = differences(outputs["b"], outputs["here"])
            when = (
                "not killed (the run ended first)"
                if killed is None
                else f"killed at {killed:.1f} s"
            )
            print(
                f"on the cluster, worker {processes[1].pid} {when}: "
                f"{wall:.1f} s, exit {code}, against this process: {verdict}"
            )
        finally:
            for process in processes:
                process.kill()
                process.wait(timeout=30)


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 2.0)

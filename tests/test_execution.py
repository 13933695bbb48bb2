"""Tasks in this process (Dask's threaded scheduler) and on a real ``dask.distributed``
cluster started on the loopback: same results, progress, cancel, a lost worker, and the
message when a scheduler does not answer. No QGIS needed: the tasks are engine kernels."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from slopechange.engine.morphometry import morphometry
from slopechange.engine.progress import Canceled, Progress
from slopechange.execution import ClusterError, ExecutionSettings, run_tasks

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DASK = os.path.join(os.path.dirname(sys.executable), "dask")


def _patches(count, points, seed=0):
    """``count`` patches of a rough plane (dip direction 135°, slope 30°), ``points`` each."""
    rng = np.random.default_rng(seed)
    patches = []
    for number in range(count):
        xy = rng.uniform(0, 20, (points, 2)) + (100.0 * number, 0.0)
        z = -np.tan(np.radians(30)) * (xy[:, 0] - xy[:, 1]) / np.sqrt(2)
        patches.append(np.column_stack([xy, z + rng.normal(0, 0.01, points)]))
    return patches


def _tasks(patches):
    return [(xyz, 1.0, 10, "up", None) for xyz in patches]


def test_in_process_tasks_equal_the_direct_calls_in_order():
    patches = _patches(5, 4000)
    reported = []
    results = run_tasks(morphometry, _tasks(patches), progress=Progress(reported.append))
    for xyz, result in zip(patches, results):
        direct = morphometry(xyz, 1.0, 10, "up", None)
        for name in ("normal_x", "azimuth", "slope", "roughness", "neighbours"):
            np.testing.assert_array_equal(result[name], direct[name])
        assert abs(np.nanmedian(result["azimuth"]) - 135.0) < 1.0
    assert reported == sorted(reported) and reported[-1] == pytest.approx(100.0)


def test_a_cancel_stops_running_tasks_within_two_seconds():
    patches = _patches(4, 400_000)
    stop = threading.Event()
    threading.Timer(1.0, stop.set).start()
    start = time.monotonic()
    with pytest.raises(Canceled):
        run_tasks(morphometry, _tasks(patches), progress=Progress(None, stop.is_set))
    assert time.monotonic() - start < 1.0 + 2.0


def _free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@contextlib.contextmanager
def _cluster(workers=2):
    """A scheduler and ``workers`` single-threaded workers on 127.0.0.1 (engine importable)."""
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "PYTHONPATH": REPO}
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, "env": env}
    processes = [
        subprocess.Popen(
            [DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
            **quiet,
        )
    ]
    try:
        for _ in range(workers):
            processes.append(
                subprocess.Popen(
                    [
                        DASK,
                        "worker",
                        address,
                        "--nthreads",
                        "1",
                        "--no-dashboard",
                        "--host",
                        "127.0.0.1",
                    ],
                    **quiet,
                )
            )
        yield address, processes[1:]
    finally:
        for process in processes:
            process.kill()
            process.wait(timeout=30)


def test_a_cluster_on_loopback_gives_the_in_process_result_even_when_a_worker_dies():
    patches = _patches(8, 60_000, seed=4)
    expected = run_tasks(morphometry, _tasks(patches))
    with _cluster(workers=2) as (address, workers):
        settings = ExecutionSettings(scheduler_address=address)
        killed = []

        def kill_one_worker(percent):
            if percent > 20 and not killed:
                workers[0].send_signal(signal.SIGKILL)
                killed.append(percent)

        results = run_tasks(morphometry, _tasks(patches), settings, Progress(kill_one_worker))
    assert killed, "the worker was not killed mid-run"
    for got, want in zip(results, expected):
        for name in ("normal_x", "normal_y", "normal_z", "azimuth", "slope", "roughness"):
            np.testing.assert_array_equal(got[name], want[name])


def test_a_scheduler_that_does_not_answer_is_a_clear_error_within_15_s():
    address = f"tcp://127.0.0.1:{_free_port()}"
    start = time.monotonic()
    with pytest.raises(ClusterError, match="does not answer.*dask scheduler"):
        run_tasks(morphometry, _tasks(_patches(1, 100)), ExecutionSettings(address))
    assert time.monotonic() - start < 15.0


def test_a_scheduler_without_workers_says_so():
    with _cluster(workers=0) as (address, _):
        time.sleep(2.0)
        with pytest.raises(ClusterError, match="has no worker"):
            run_tasks(morphometry, _tasks(_patches(1, 100)), ExecutionSettings(address))

"""A run on a Dask cluster always ends (issue 24, items 4, 5 and 13), through qgis_process: a
cluster whose workers cannot import the plugin fails within a bounded time saying how to
install it, SIGTERM stops such a run at once, a silent port is refused within seconds every
time, and a malformed address is called malformed. Nothing is left in the output folder."""

import os
import signal
import socket
import subprocess
import sys
import time

import pytest
from clouds import plane_points, write_las
from locations import REPO

DASK = os.path.join(os.path.dirname(sys.executable), "dask")


def _free_port():
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _start_cluster(scheduler_path, worker_path, log):
    """A scheduler and one worker on 127.0.0.1, each importing what its PYTHONPATH holds
    ('' for nothing of Slope Change); returns (address, processes)."""
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    base = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    common = {"stdout": log, "stderr": log, "cwd": "/"}
    scheduler = subprocess.Popen(
        [DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
        env={**base, "PYTHONPATH": scheduler_path},
        **common,
    )
    worker = subprocess.Popen(
        [DASK, "worker", address, "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1"],
        env={**base, "PYTHONPATH": worker_path},
        **common,
    )
    return address, [scheduler, worker]


def _stop(processes):
    for process in processes:
        process.kill()
        process.wait(timeout=30)


def _morphometry(env, source, folder, scheduler, **options):
    """Start Morphometry tile by tile on ``scheduler`` in qgis_process."""
    arguments = {
        "INPUT": source,
        "CUBE_HALF_SIDE": 1,
        "OUTPUT": folder / "m.copc.laz",
        "MEMORY_LIMIT": 0.002,
        "DASK_SCHEDULER": scheduler,
        **options,
    }
    return subprocess.Popen(
        ["qgis_process", "run", "slopechange:morphometry", "--"]
        + [f"{key}={value}" for key, value in arguments.items()],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=folder,
    )


def _finish(run, timeout):
    """Wait at most ``timeout`` s for the run; a run still going then is killed (it hung)
    and its stderr says so."""
    try:
        return run.communicate(timeout=timeout)[1]
    except subprocess.TimeoutExpired:
        run.kill()
        return run.communicate()[1] + f"\n(still running after {timeout} s: killed)"


@pytest.fixture
def source(tmp_path):
    return write_las(tmp_path / "small.las", plane_points(20, 120, n=3000, noise=0.01))


PLUGIN_PATH = os.pathsep.join([REPO, os.path.dirname(REPO), os.path.join(REPO, "build")])


def _run_on_cluster(env, source, tmp_path, scheduler_path, worker_path):
    """Morphometry on a cluster whose scheduler and worker import what their PYTHONPATH
    holds; (the finished run, its stderr, seconds it took, the output folder)."""
    out = tmp_path / "out"
    out.mkdir()
    with open(tmp_path / "cluster.log", "w") as log:
        address, cluster = _start_cluster(scheduler_path, worker_path, log)
        try:
            time.sleep(3.0)
            start = time.monotonic()
            run = _morphometry(env, source, out, address)
            stderr = _finish(run, 120)
            return run, stderr, time.monotonic() - start, out
        finally:
            _stop(cluster)


def test_workers_without_the_plugin_end_the_run_within_a_minute_saying_how_to_install(
    qgis_process_env, source, tmp_path
):
    run, stderr, elapsed, out = _run_on_cluster(qgis_process_env, source, tmp_path, PLUGIN_PATH, "")
    assert run.returncode != 0
    assert elapsed < 90, elapsed
    assert "PYTHONPATH=" in stderr and "pip install" in stderr, stderr[-2000:]
    assert "Traceback" not in stderr and "Unexpected" not in stderr
    assert os.listdir(out) == []


def test_a_scheduler_without_the_plugin_is_a_cluster_error(qgis_process_env, source, tmp_path):
    run, stderr, _, out = _run_on_cluster(qgis_process_env, source, tmp_path, "", "")
    assert run.returncode != 0
    assert "cannot run Slope Change's tasks" in stderr and "PYTHONPATH=" in stderr, stderr[-2000:]
    assert "Unexpected" not in stderr
    assert os.listdir(out) == []


def test_sigterm_stops_a_run_waiting_for_workers_that_cannot_run_it(
    qgis_process_env, source, tmp_path
):
    out = tmp_path / "out"
    out.mkdir()
    with open(tmp_path / "cluster.log", "w") as log:
        address, cluster = _start_cluster(PLUGIN_PATH, "", log)
        try:
            time.sleep(3.0)
            run = _morphometry(qgis_process_env, source, out, address)
            deadline = time.monotonic() + 120
            while not any(name.startswith(".sc") for name in os.listdir(out)):
                assert run.poll() is None and time.monotonic() < deadline
                time.sleep(0.05)
            time.sleep(2.0)  # the tasks are on the cluster, its worker gone
            run.send_signal(signal.SIGTERM)
            stopped = time.monotonic()
            stderr = _finish(run, 60)
            elapsed = time.monotonic() - stopped
        finally:
            _stop(cluster)
    assert run.returncode != 0 and "Cancelled" in stderr, stderr[-2000:]
    assert elapsed < 10.0, elapsed
    assert os.listdir(out) == []


def _silent_port():
    """A port that takes connections and never answers (nothing accepts them)."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(16)
    return server


def test_a_silent_port_is_refused_within_30_s_every_time(qgis_process_env, source, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    with _silent_port() as server:
        address = f"tcp://127.0.0.1:{server.getsockname()[1]}"
        for _ in range(3):
            start = time.monotonic()
            run = _morphometry(qgis_process_env, source, out, address)
            stderr = _finish(run, 60)
            assert time.monotonic() - start < 30.0
            assert run.returncode != 0 and "does not answer" in stderr, stderr[-2000:]
    assert os.listdir(out) == []


def test_a_malformed_scheduler_address_is_called_malformed(qgis_process_env, source, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    run = _morphometry(qgis_process_env, source, out, "tcp://127.0.0.1:1;touch x")
    stderr = _finish(run, 60)
    assert run.returncode != 0
    assert "'tcp://127.0.0.1:1;touch x' is malformed" in stderr, stderr[-2000:]
    assert "invalid literal" not in stderr and "does not answer" not in stderr
    assert os.listdir(out) == []


@pytest.mark.parametrize(
    "address",
    [
        "tcp://127.0.0.1:8786",
        "127.0.0.1:8786",
        "tls://scheduler.example.org:8786",
        "tcp://[::1]:8786",
    ],
)
def test_well_formed_addresses_pass_the_check(address):
    from slopechange.execution import check_address

    check_address(address)


@pytest.mark.parametrize(
    "address", ["tcp://127.0.0.1:1;touch x", "tcp://host:99999", "tcp://host:port", "tcp:/host"]
)
def test_malformed_addresses_are_refused(address):
    from slopechange.execution import ClusterError, check_address

    with pytest.raises(ClusterError, match="malformed"):
        check_address(address)

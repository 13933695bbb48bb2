"""Where the tiles of a run are computed: in this process on threads, or on a Dask cluster.

Every tile of a tiled run is one task of a Dask graph. Without a scheduler address the graph
runs in this process on Dask's threaded scheduler (no server needed; the numba kernels
release the GIL), which is what the toolbox, the modeler and ``qgis_process`` use by default.
With an address (``tcp://host:8786``) the same tasks go to an existing ``dask.distributed``
cluster, whose workers must be able to import this plugin and read the inputs at the same
paths. A worker lost mid-run costs nothing but time: the scheduler computes its tasks again.
"""

from __future__ import annotations

import contextlib
import os
import re
import threading
import time
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from .engine.progress import Canceled, Progress
from .errors import ParameterError
from .i18n import tr

#: how long a scheduler may take to answer, and to have a worker, before the run stops (s)
CONNECT_TIMEOUT_S = 10.0
#: how long a run on a cluster waits while the cluster has no worker before it stops (s):
#: workers that cannot import Slope Change die at their first task
NO_WORKER_TIMEOUT_S = 30.0
#: how often a run on a cluster looks at the cancel, the failed tasks and the workers (s)
POLL_S = 0.25


class ClusterError(ParameterError):
    """The Dask cluster cannot run the tasks; the message says why and what to do."""


@dataclass(frozen=True)
class ExecutionSettings:
    """How tasks run: ``scheduler_address`` empty for this process, ``threads`` tasks at a
    time in this process (0: one per processor core), ``retries`` extra attempts of a task
    that failed on a cluster worker."""

    scheduler_address: str = ""
    threads: int = 0
    retries: int = 2

    @property
    def in_process(self) -> bool:
        return not self.scheduler_address.strip()


def run_tasks(
    function: Callable[..., Any],
    arguments: Sequence[tuple],
    settings: ExecutionSettings | None = None,
    progress: Progress | None = None,
) -> list:
    """``[function(*a, progress=…) for a in arguments]`` as tasks of a Dask graph, results
    in order.

    ``progress`` advances as tasks finish. In this process each task gets a ``progress`` that
    only watches for a cancel (its ``step`` raises :class:`Canceled` once the user stopped),
    so a long task stops within one of its steps; on a cluster tasks get ``progress=None``
    and a cancel stops waiting and cancels the tasks not yet done. ``function`` must be
    importable by its module path (a top-level function) for a cluster to run it.
    """
    settings = settings or ExecutionSettings()
    progress = progress or Progress()
    if not arguments:
        return []
    if settings.in_process:
        return _run_in_process(function, arguments, settings.threads, progress)
    return _run_on_cluster(function, arguments, settings, progress)


def _run_in_process(function, arguments, threads, progress):
    """The tasks on Dask's threaded scheduler; progress and cancel between tasks.

    A cancel or an error ends the run only once the tasks already running have stopped
    (they stop at their next progress step): none of them is left writing into a scratch
    folder its caller then removes."""
    import concurrent.futures

    import dask
    from dask.callbacks import Callback

    finished = []

    def before_task(key, dask_graph, state):
        if progress.canceled():
            raise Canceled()

    def after_task(key, result, dask_graph, state, worker_id):
        finished.append(key)
        progress.step(len(finished) / len(arguments))

    watch = Progress(None, progress.canceled)
    tasks = [
        dask.delayed(function, pure=False)(*task_arguments, progress=watch)
        for task_arguments in arguments
    ]
    workers = threads or os.cpu_count() or 1
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:  # its end waits for them
        with Callback(pretask=before_task, posttask=after_task):
            results = dask.compute(*tasks, scheduler="threads", pool=pool)
    return list(results)


def _run_on_cluster(function, arguments, settings, progress):
    """The tasks on the ``dask.distributed`` cluster at ``settings.scheduler_address``."""
    client = connect(settings.scheduler_address, progress)
    try:
        futures = client.map(
            function,
            *zip(*arguments),
            progress=None,
            retries=settings.retries,
            pure=False,
            key=_task_keys(function, len(arguments)),
        )
        try:
            with client.as_current():
                _wait_for_tasks(client, futures, settings.scheduler_address.strip(), progress)
        except BaseException:
            with contextlib.suppress(Exception):  # a scheduler gone silent: stop anyway
                _within(CONNECT_TIMEOUT_S, Progress(), lambda: client.cancel(futures))
            raise
        return client.gather(futures)
    finally:
        _close(client)


def _wait_for_tasks(client, futures, address, progress):
    """Wait until every future is done, looking every :data:`POLL_S` at the cancel, at the
    tasks that failed and at the workers: a cluster that has had no worker for
    :data:`NO_WORKER_TIMEOUT_S` (workers that cannot import Slope Change die at their first
    task) or a scheduler that stops answering ends the run with a :class:`ClusterError`."""
    from distributed import wait

    pending, without_workers = set(futures), None
    while pending:
        try:
            done, pending = wait(pending, timeout=POLL_S, return_when="FIRST_COMPLETED")
        except TimeoutError:
            done = set()
        for future in done:
            if future.status == "error":
                raise _task_error(future.exception(), address) from None
        progress.step((len(futures) - len(pending)) / len(futures))
        if done:
            without_workers = None
            continue
        try:
            workers = len(client.nthreads(callback_timeout=CONNECT_TIMEOUT_S))
        except (OSError, TimeoutError) as error:
            raise _unreachable(address, error) from None
        now = time.monotonic()
        without_workers = None if workers else without_workers or now
        if without_workers is not None and now - without_workers > NO_WORKER_TIMEOUT_S:
            raise ClusterError(
                tr(
                    "The Dask cluster at {address} lost all its workers and none came back "
                    "within {seconds:g} s. {install}"
                ).format(address=address, seconds=NO_WORKER_TIMEOUT_S, install=_install_hint())
            )


def _task_error(error, address):
    """The error of a task as the run reports it: a worker (or the scheduler) that cannot
    import Slope Change is a :class:`ClusterError` saying how to install it; any other error
    is the task's own (an input or parameter refused by the tile's computation)."""
    text = (str(error).strip().splitlines() or [type(error).__name__])[0][:200]
    if isinstance(error, ImportError) or "deserializ" in text.lower():
        return ClusterError(
            tr(
                "The Dask cluster at {address} cannot run Slope Change's tasks ({error}). {install}"
            ).format(address=address, error=text, install=_install_hint())
        )
    if type(error).__name__ == "KilledWorker":
        return ClusterError(
            tr(
                "The workers of the Dask cluster at {address} died while running a tile ({error}): "
                "they may lack memory (lower MEMORY_LIMIT), or cannot import Slope Change. "
                "{install}"
            ).format(address=address, error=text, install=_install_hint())
        )
    return error


def _install_hint():
    """What a cluster's machines need to run the tasks, with this installation's folders."""
    import slopechange

    plugin_folder = os.path.dirname(os.path.dirname(os.path.abspath(slopechange.__file__)))
    return tr(
        "Every worker and the scheduler must be able to import Slope Change: start them with "
        "PYTHONPATH={path} (the plugin's folder and its parent, at the same paths or a copy of "
        "the same version) in a Python with laspy, lazrs, numba, scipy and dask (pip install "
        "laspy lazrs numba scipy dask distributed), then run again."
    ).format(path=os.pathsep.join([plugin_folder, os.path.dirname(plugin_folder)]))


def _task_keys(function, count):
    """Readable task names for the Dask dashboard: the function and the tile number."""
    import uuid

    run = uuid.uuid4().hex[:8]
    return [f"{function.__name__}-{run}-{number}" for number in range(count)]


def connect(address: str, progress: Progress | None = None):
    """A ``distributed.Client`` of the scheduler at ``address`` with at least one worker,
    or a :class:`ClusterError` within about ``2 × CONNECT_TIMEOUT_S`` seconds, whatever the
    other end does (a silent port included); a cancel of ``progress`` stops the wait."""
    from distributed import Client

    address = address.strip()
    progress = Progress.optional(progress)
    check_address(address)
    try:
        client = _within(
            CONNECT_TIMEOUT_S + 2.0,
            progress,
            lambda: Client(address, timeout=CONNECT_TIMEOUT_S, set_as_default=False),
            _close,
        )
    except (OSError, TimeoutError, ValueError) as error:
        raise _unreachable(address, error) from None
    try:
        _within(
            CONNECT_TIMEOUT_S + 2.0,
            progress,
            lambda: client.wait_for_workers(1, timeout=CONNECT_TIMEOUT_S),
        )
    except (OSError, TimeoutError) as error:
        _close(client)
        raise ClusterError(
            tr(
                "The Dask scheduler at {address} has no worker ({error}). Start one with 'dask "
                "worker {address}' on a machine that can import Slope Change and read the input "
                "files at the same paths."
            ).format(address=address, error=error)
        ) from None
    except BaseException:
        _close(client)
        raise
    return client


#: a scheduler address: a protocol, a host name or IPv4 address (or [IPv6]) and a port
_ADDRESS = re.compile(
    r"^(?:(?:tcp|tls|ws|wss|ucx)://)?"
    r"(?:[A-Za-z0-9](?:[A-Za-z0-9.-]*[A-Za-z0-9])?|\[[0-9A-Fa-f:.]+\])"
    r"(?::(\d{1,5}))?$"
)


def check_address(address: str) -> None:
    """Refuse a scheduler address that is not ``[protocol://]host[:port]`` (a port 1 to
    65535) with a :class:`ClusterError` saying so, before anything connects."""
    match = _ADDRESS.match(address)
    if match is None or (match.group(1) is not None and not 0 < int(match.group(1)) < 65536):
        raise ClusterError(
            tr(
                "The Dask scheduler address '{address}' is malformed: give it as "
                "tcp://host:port (e.g. tcp://192.168.1.20:8786), or leave it empty to compute "
                "in this process."
            ).format(address=address)
        )


def _unreachable(address, error):
    return ClusterError(
        tr(
            "The Dask scheduler at {address} does not answer ({error}). Start it with 'dask "
            "scheduler' and its workers with 'dask worker {address}', check the address and "
            "the firewall, or leave the Dask scheduler empty to compute in this process."
        ).format(address=address, error=error)
    )


def _within(seconds, progress, call, dispose=None):
    """``call()`` in a thread of its own, given at most ``seconds``: a ``TimeoutError`` after
    that (the call is left to end on its own; ``dispose`` then gets what it returns, if it
    ever does), :class:`Canceled` as soon as ``progress`` is cancelled."""
    outcome, lock = {}, threading.Lock()

    def run():
        try:
            value = call()
        except BaseException as error:  # noqa: BLE001 (handed to the caller)
            outcome["error"] = error
            return
        with lock:
            outcome["value"] = value
            abandoned = outcome.get("abandoned", False)
        if abandoned and dispose is not None:
            dispose(value)

    thread = threading.Thread(target=run, name="slope-change-dask-connection", daemon=True)
    thread.start()
    deadline = time.monotonic() + seconds
    while thread.is_alive() and time.monotonic() < deadline and not progress.canceled():
        thread.join(min(POLL_S, max(deadline - time.monotonic(), 0.0)))
    with lock:
        if "value" not in outcome and "error" not in outcome:
            outcome["abandoned"] = True
            if progress.canceled():
                raise Canceled()
            raise TimeoutError(tr("no answer within {seconds:g} s").format(seconds=seconds))
    if "error" in outcome:
        raise outcome["error"]
    return outcome["value"]


def _close(client):
    """Close ``client`` within :data:`CONNECT_TIMEOUT_S`, whatever the scheduler does."""
    with contextlib.suppress(Exception):
        _within(CONNECT_TIMEOUT_S, Progress(), lambda: client.close(timeout=CONNECT_TIMEOUT_S))

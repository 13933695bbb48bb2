"""Where the tiles of a run are computed: in this process on threads, or on a Dask cluster.

Every tile of a tiled run is one task of a Dask graph. Without a scheduler address the graph
runs in this process on Dask's threaded scheduler (no server needed; the numba kernels
release the GIL), which is what the toolbox, the modeler and ``qgis_process`` use by default.
With an address (``tcp://host:8786``) the same tasks go to an existing ``dask.distributed``
cluster, whose workers must be able to import this plugin and read the inputs at the same
paths. A worker lost mid-run costs nothing but time: the scheduler computes its tasks again.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from .engine.progress import Canceled, Progress
from .errors import ParameterError
from .i18n import tr

#: how long a scheduler may take to answer, and to have a worker, before the run stops (s)
CONNECT_TIMEOUT_S = 10.0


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
    from distributed import as_completed

    client = connect(settings.scheduler_address)
    try:
        futures = client.map(
            function,
            *zip(*arguments),
            progress=None,
            retries=settings.retries,
            pure=False,
            key=_task_keys(function, len(arguments)),
        )
        done = 0
        try:
            with client.as_current():
                for _ in as_completed(futures):
                    done += 1
                    progress.step(done / len(futures))
        except Canceled:
            client.cancel(futures)
            raise
        return client.gather(futures)
    finally:
        client.close()


def _task_keys(function, count):
    """Readable task names for the Dask dashboard: the function and the tile number."""
    import uuid

    run = uuid.uuid4().hex[:8]
    return [f"{function.__name__}-{run}-{number}" for number in range(count)]


def connect(address: str):
    """A ``distributed.Client`` of the scheduler at ``address`` with at least one worker,
    or a :class:`ClusterError` within about ``2 × CONNECT_TIMEOUT_S`` seconds."""
    from distributed import Client

    address = address.strip()
    try:
        client = Client(address, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
    except (OSError, TimeoutError, ValueError) as error:
        raise ClusterError(
            tr(
                "The Dask scheduler at {address} does not answer ({error}). Start it with 'dask "
                "scheduler' and its workers with 'dask worker {address}', check the address and "
                "the firewall, or leave the Dask scheduler empty to compute in this process."
            ).format(address=address, error=error)
        ) from None
    try:
        client.wait_for_workers(1, timeout=CONNECT_TIMEOUT_S)
    except (OSError, TimeoutError) as error:
        client.close()
        raise ClusterError(
            tr(
                "The Dask scheduler at {address} has no worker ({error}). Start one with 'dask "
                "worker {address}' on a machine that can import Slope Change and read the input "
                "files at the same paths."
            ).format(address=address, error=error)
        ) from None
    return client

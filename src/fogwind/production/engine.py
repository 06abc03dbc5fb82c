"""Many fast-path coils at once: in-process, on a local dask cluster, or on an existing one.

A study is a list of :class:`CoilTask` (a design, a coil draw, the fast-path settings);
:func:`run_tasks` runs each through :func:`fogwind.production.fast_wind.wind_coil` and
returns the rows in task order, whatever order they finished in:

- ``workers=0``: in this process, one after the other;
- ``workers=N`` (default 2): a ``dask.distributed.LocalCluster`` of N single-threaded
  worker processes, its scheduler and workers on 127.0.0.1 only, no dashboard;
- ``scheduler="tcp://HOST:PORT"``: an existing cluster (``workers`` is not used).

A task's row depends only on the task (its draw comes from the study's seed and its run
number: :func:`fogwind.production.variation.draw`), so the same study gives the same rows
on all three. ``progress(done, total)`` is called in this process as tasks finish.
"""

from __future__ import annotations

import logging
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Callable, Iterator

from fogwind.errors import InputError
from fogwind.production.fast_wind import Design, FastPath, wind_coil
from fogwind.production.variation import CoilDraw

DEFAULT_WORKERS = 2
CONNECT_TIMEOUT_S = 10


@dataclass(frozen=True)
class CoilTask:
    """One coil of a study: its place in the table (``index``), what is wound, its draw, and
    the machine draw it is wound on (0 in a study on the nominal model)."""

    index: int
    design: Design
    draw: CoilDraw
    fast: FastPath
    machine_draw: int = 0


def run_task(task: CoilTask) -> dict:
    """The fast-path row of one task (runs on a worker)."""
    return {"task": task.index, "machine_draw": task.machine_draw, **wind_coil(task.design, task.draw, task.fast)}


@contextmanager
def dask_client(workers: int = DEFAULT_WORKERS, scheduler: str | None = None) -> Iterator[object]:
    """A ``distributed.Client`` on an existing cluster (``scheduler``) or on a new local one of
    ``workers`` processes (closed at the end). A scheduler that cannot be reached is one
    InputError naming ``--scheduler``."""
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError, ValueError) as exc:
            raise InputError(f"--scheduler {scheduler}: cannot connect to a dask scheduler there "
                             f"({exc.__class__.__name__}: {str(exc).splitlines()[0] if str(exc) else 'no answer'})") from None
        try:
            yield client
        finally:
            client.close()
        return
    # the cluster's own logs stay quiet below CRITICAL: a task's error reaches the caller as its
    # exception, and at close a worker's heartbeat to the closing scheduler logs an ERROR with a
    # traceback that is no error of the study (it printed into a finished yield's output)
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None, silence_logs=logging.CRITICAL)
    try:
        client = Client(cluster)
        try:
            yield client
        finally:
            client.close()
    finally:
        cluster.close()


def run_tasks(tasks: list[CoilTask], *, workers: int = DEFAULT_WORKERS, scheduler: str | None = None,
              progress: Callable[[int, int], None] | None = None) -> list[dict]:
    """The rows of ``tasks`` in task order (see the module docstring for where they run)."""
    total = len(tasks)
    if workers < 0:
        raise InputError(f"--workers {workers}: must be 0 (in this process) or more")
    if scheduler is None and workers == 0:
        rows = []
        for k, task in enumerate(tasks, start=1):
            rows.append(run_task(task))
            if progress is not None:
                progress(k, total)
        return rows
    from distributed import as_completed

    with dask_client(workers, scheduler) as client:
        futures = client.map(run_task, tasks, pure=False)
        by_index: dict[int, dict] = {}
        for k, future in enumerate(as_completed(futures), start=1):
            row = future.result()
            by_index[row["task"]] = row
            if progress is not None:
                progress(k, total)
    return [by_index[t.index] for t in tasks]

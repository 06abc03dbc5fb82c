"""Program checks in a process of their own, so that no check can delay the machine.

A check (:func:`fogwind.server.jobs.check_job`: the static check, then the dry run on the
twin) is CPU-bound pure Python: the strategic quadrupole takes tens of seconds. Run in a
thread of the server's process it would hold the interpreter lock against the event loop
(which reads the emergency stop) and the machine thread (which carries it out). Here it runs
in a worker process (started by ``spawn``: nothing of the server's threads or sockets is
inherited), and the calling thread only waits for its answer; the server's process shares no
lock with it.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import threading
from typing import Any

from fogwind.server.jobs import Job, check_job
from fogwind.server.machine_errors import MachineError


def _check_in_worker(job: Job, machine_file: dict | None) -> tuple[dict, Any, Any, str]:
    """The worker's side: check a copy of ``job``; its check, spec record, checked program and state."""
    check = check_job(job, machine_file)
    return check, job.spec, job.checked, job.state


class CheckPool:
    """Worker processes for program checks (``workers`` at most at once, so that a short program's
    check need not wait for a long one's; started on first use, kept for the next check, ended by
    :meth:`close`)."""

    def __init__(self, workers: int = 2):
        self.workers = workers
        self._pool: cf.ProcessPoolExecutor | None = None
        self._lock = threading.Lock()   # guards only the pool's creation; never held during a check

    def _executor(self) -> cf.ProcessPoolExecutor:
        with self._lock:
            if self._pool is None:
                self._pool = cf.ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))
            return self._pool

    def check(self, job: Job, machine_file: dict | None) -> dict:
        """Check ``job`` in a worker (blocks the calling thread until the answer); sets the job's
        check, spec, checked program and state as :func:`~fogwind.server.jobs.check_job` does;
        returns the check."""
        pool = self._executor()
        try:
            check, spec, checked, state = pool.submit(_check_in_worker, job, machine_file).result()
        except cf.process.BrokenProcessPool:
            with self._lock:
                if self._pool is pool:
                    self._pool = None   # the next check starts a new worker
            raise MachineError("refused", f"job {job.id}: the check's worker process died; check it again") from None
        job.check, job.spec, job.checked, job.state = check, spec, checked, state
        return check

    def close(self) -> None:
        """End the workers (a check in progress is abandoned)."""
        with self._lock:
            pool, self._pool = self._pool, None
        if pool is not None:
            pool.shutdown(wait=False, cancel_futures=True)

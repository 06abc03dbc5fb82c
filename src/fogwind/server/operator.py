"""The machine thread's two waits: :class:`Pacer` (machine time held to wall time) and
:class:`ServerOperator` (the interpreter's questions, answered through the API)."""

from __future__ import annotations

import queue
import threading
import time
from typing import Any

LAG_S = 0.25             # a paced twin this far behind real time starts the pacing again from where it is [s]
AHEAD_S = 5.0            # ... and this far ahead (a resumed run restored a later machine time) [s]
_ESTOP = object()


class Pacer:
    """Holds machine time to wall time x ``speed`` (None: as fast as the twin runs).

    :meth:`wait` is called with the machine time at each safe point; it sleeps until the
    wall clock catches up, or until :meth:`wake`. Far behind (or after a pause, or a clock
    jump) it starts again from where it is instead of racing to catch up.
    """

    def __init__(self, speed: float | None):
        self.speed = speed
        self._anchor: tuple[float, float] | None = None
        self._wake = threading.Event()

    def reset(self) -> None:
        """Start pacing afresh from the next machine time."""
        self._anchor = None

    def wake(self) -> None:
        """Stop waiting now (a request came in)."""
        self._wake.set()

    def wait(self, machine_s: float) -> None:
        """Hold the twin's thread until wall time catches up with ``machine_s`` [s] at the pacer's speed
        (None: no pacing)."""
        if self.speed is None:
            return
        now = time.monotonic()
        if self._anchor is None:
            self._anchor = (now, machine_s)
            return
        wall0, t0 = self._anchor
        target = wall0 + (machine_s - t0) / self.speed
        if target < now - LAG_S or target > now + AHEAD_S:
            self._anchor = (now, machine_s)
            return
        if target > now and self._wake.wait(target - now):
            self._wake.clear()
            self._anchor = (time.monotonic(), machine_s)


class ServerOperator:
    """The interpreter's operator (:class:`fogwind.program.interpreter.Operator`) for the API:
    :meth:`ask` publishes the question and waits, in the machine thread, for :meth:`answer`;
    ``service``: the :class:`~fogwind.server.machine.MachineService` it answers for."""

    def __init__(self, service: Any):
        self.service = service
        self._answers: queue.Queue = queue.Queue()
        self.waiting = False

    def ask(self, step, reason: str, default: str) -> str:
        """Wait for the console's answer at ``step`` (see
        :meth:`fogwind.program.interpreter.Operator.ask`)."""
        self.waiting = True
        self.service._asked(step, reason, default)
        try:
            while True:
                if self.service._estop_requested.is_set():
                    self.service._estop_now()   # raises MachineFault: the run ends with it here
                try:
                    item = self._answers.get(timeout=0.05)
                except queue.Empty:
                    continue
                if item is not _ESTOP:
                    return item
        finally:
            self.waiting = False
            self.service._asked(None, "", "")

    def tell(self, text: str) -> None:
        """Send a program message to the console."""
        self.service._note("message", text)

    def answer(self, answer: str) -> None:
        """The console's answer to the question asked."""
        self._answers.put(answer)

    def interrupt_for_estop(self) -> None:
        """Wake a waiting question: the emergency stop was pressed."""
        self._answers.put(_ESTOP)

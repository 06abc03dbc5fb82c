"""The machine service: the one thread that drives the machine, and what it publishes.

Everything that touches the machine runs in one thread (``fogwind-machine``), one task
at a time: a queued job (a program run through :func:`fogwind.program.run.execute`,
exactly as ``fogwind wind`` runs it, writing its run folder under ``runs/``), a manual
command (a one-line program through the same checker, interpreter and machine link, so
the same interlocks refuse it with the same message), clearing faults, the emergency stop.
The server's threads only put tasks and read the published status.

While a job runs, its thread is inside the interpreter; it comes back here

- at every safe point of the machine (the twin's, between its blocks; a controller's link,
  at every notification from the controller): the emergency stop is scheduled on the machine
  there, the status published (at most ``publish_hz``), and the twin paced to real time x
  ``speed`` (:class:`~fogwind.server.operator.Pacer`); a pause or abort request holds a
  running wind there (the session's run control, :func:`fogwind.program.run.execute`; on a
  controller through ``RequestHold``);
- when the interpreter asks the operator (paused, single mode, a ``pause`` command, a
  held wind): :class:`~fogwind.server.operator.ServerOperator` waits for the answer the API gives (resume, step,
  run to a line, abort) or for an emergency stop, which it carries out on the spot.

The machine is injected (:mod:`fogwind.server.served_machine`): the twin, where each job
starts on a freshly loaded machine (the twin in its loaded layout, as for ``fogwind wind``)
and between jobs the machine is the one the last job left, for manual commands; or a
controller over OPC UA, one link for jobs and manual commands, whose lost link is a fault
the service reports while it connects again. The machine clock of the status and history
goes on across jobs (each job's own machine time is ``run.machine_time_s``).
"""

from __future__ import annotations

import concurrent.futures as cf
import logging
import math
import queue
import threading
import time
import traceback
from collections import deque
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Callable

from fogwind.errors import FogwindError
from fogwind.server.check_pool import CheckPool
from fogwind.server.counters import MachineCounters
from fogwind.server.history import History
from fogwind.server.homing import HomingInterlock
from fogwind.server.jobs import ORDER_FIELDS, Job
from fogwind.server.job_control import JobControl
from fogwind.server.machine_commands import MachineCommands
from fogwind.server.machine_errors import MachineError
from fogwind.server.operator import Pacer, ServerOperator
from fogwind.server.served_machine import TwinMachine
from fogwind.server.status_build import build_status

__all__ = ["SPEEDS", "MachineError", "MachineService", "ServerOperator", "twin_block_s"]

log = logging.getLogger("fogwind.serve")

SPEEDS = {"1": 1.0, "10": 10.0, "100": 100.0, "max": None}
TICK_S = 0.25   # how often the idle machine thread looks after its machine [s of wall time]


def twin_block_s(speed: str) -> float | None:
    """The twin's block length for ``speed`` [s]: short blocks when paced (smooth live plots),
    the twin's own (None) when as fast as it goes."""
    return {"1": 0.05, "10": 0.5}.get(speed)


class MachineService(JobControl, MachineCommands):
    """Drives the machine (see module docstring); jobs and run control in
    :class:`~fogwind.server.job_control.JobControl`, the commands outside a job in
    :class:`~fogwind.server.machine_commands.MachineCommands`, the status object in
    :mod:`fogwind.server.status_build`.

    Parameters
    ----------
    state_dir : Path
        The server's folder: ``runs/`` (run folders), ``programs/`` (uploaded programs).
    speed : str
        ``"1"``, ``"10"``, ``"100"`` (machine time per wall time) or ``"max"``: the pacing of a
        machine the service paces (the twin; a controller runs in its own time).
    machine : TwinMachine or ControllerMachine
        The machine driven (:mod:`fogwind.server.served_machine`; None: the twin with seed 0).
    publish_hz : float
        The most often the status is published while nothing but signals change [1/s]
        (an event: a command, a pause, a fault, a task, publishes at once).
    notify : callable
        Called (from the machine thread) after each publish.
    counters : MachineCounters
        The machine's life counters (:mod:`fogwind.server.counters`; None: those of ``state_dir``,
        an InputError when their file is damaged).
    checks : CheckPool
        Where programs are checked (:mod:`fogwind.server.check_pool`; None: worker processes,
        so that no check holds this process's interpreter lock against the emergency stop).
    """

    def __init__(self, state_dir: Path, speed: str = "1", machine: Any = None, publish_hz: float = 25.0,
                 notify: Callable[[], None] | None = None, counters: MachineCounters | None = None,
                 checks: CheckPool | None = None):
        if speed not in SPEEDS:
            raise FogwindError(f"--speed {speed!r}: choose 1, 10, 100 or max")
        self.state_dir = Path(state_dir)
        self.runs_dir = self.state_dir / "runs"
        self.programs_dir = self.state_dir / "programs"
        self.counters = counters if counters is not None else MachineCounters(self.state_dir)
        self.checks = checks if checks is not None else CheckPool()
        self.homing = HomingInterlock()
        self.machine = machine if machine is not None else TwinMachine(block_s=twin_block_s(speed))
        self.speed_name = speed if self.machine.paced_here else "controller"
        self.pacer = Pacer(SPEEDS[speed] if self.machine.paced_here else None)
        self.publish_period_s = 1.0 / publish_hz
        self.notify = notify or (lambda: None)
        self.history = History()
        self.started_utc = datetime.now(timezone.utc).isoformat(timespec="seconds")
        self._lock = threading.RLock()
        self._tasks: queue.Queue = queue.Queue()
        self._thread = threading.Thread(target=self._main, name="fogwind-machine", daemon=True)
        self.jobs: dict[str, Job] = {}
        self.queue: deque[str] = deque()
        self.current: Job | None = None
        self.control = None
        self.operator: ServerOperator | None = None
        self.status: dict = {}
        self.version = 0
        self.event_version = 0   # the versions published for an event (a command, a pause, a fault, a task)
        self.log: deque[dict] = deque(maxlen=200)
        self._last_publish = -math.inf
        self._estop_requested = threading.Event()
        self._estop_injected = False
        self._stopping = False
        self._say_stop: Callable[[str], None] = lambda text: None   # shutdown's narrator
        self._ready = threading.Event()
        self._interp = self._idle_interpreter()
        self._run = self._no_run()
        self._signals_last: dict[str, float] = {}
        self._message = "starting"
        self._fault: dict | None = None
        self.resumable: list[dict] = []
        self.next_order: dict[str, str] = {k: "" for k in ORDER_FIELDS}   # the MES's order for the next job

    # ================================================================ life cycle
    def start(self) -> None:
        """Create the runs and programs folders, open the machine (a controller: an InputError
        when it cannot be reached) and start the machine's thread."""
        self.runs_dir.mkdir(parents=True, exist_ok=True)
        self.programs_dir.mkdir(parents=True, exist_ok=True)
        self.machine_name = self.machine.open(self._idle_sink(), self._signals, self._safe_point)
        self.pacer.reset()
        self._thread.start()
        self._ready.wait(60)

    def shutdown(self, timeout_s: float = 120.0, say: Callable[[str], None] | None = None) -> str:
        """Stop cleanly: abort the running job at its next safe point (its run folder closed
        with summary and report), drop queued jobs, bring the machine to its safe state,
        end the thread. ``say`` is told each step as it happens (the machine stopped, the run
        folder closed). Returns what was done."""
        with self._lock:
            self._stopping = True
            dropped = len(self.queue)
            self.queue.clear()
            job = self.current
            self._say_stop = say or (lambda text: None)
        if dropped:
            self._say_stop(f"{dropped} queued job{'s' if dropped > 1 else ''} will not start")
        if job is not None:
            self._say_stop(f"aborting job {job.id} ({job.name}) at its next safe point")
            self._abort_current()
        self._tasks.put(("stop", None, None))
        self.checks.close()
        self._thread.join(timeout_s)
        if self._thread.is_alive():
            return f"the machine thread did not end within {timeout_s:.0f} s"
        return f"aborted job {job.id} ({job.name}); run folder {job.run} closed" if job else "no job was running"

    def _safe_state_text(self) -> str:
        """The machine's state in words: shaft speed, both units' tension states (machine thread)."""
        st = self.machine.status()
        units = ", ".join(f"unit {n} {u['state']}" for n, u in st["units"].items())
        speed = self._signals_last.get("shaft_dps", st["shaft"]["speed_dps"])
        return f"shaft at {abs(speed):.0f} dps, {units}"

    def _stop_step(self, text: str) -> None:
        """A step of the server's stop, told as it happens (machine thread; nothing when not stopping)."""
        if self._stopping:
            self._say_stop(text)

    def submit(self, kind: str, payload: Any = None) -> cf.Future:
        """Queue a task for the machine thread; its future has the result."""
        fut: cf.Future = cf.Future()
        self._tasks.put((kind, payload, fut))
        return fut

    def _refresh_resumable(self) -> None:
        """The runs a kill cut short (not the one running), for the console's offer to resume."""
        from fogwind.server.runs import killed

        with self._lock:
            running = self.current.run if self.current else None
        try:
            self.resumable = [{k: r[k] for k in ("id", "program", "created_utc", "checkpoint", "t_s", "problem")}
                              for r in killed(self.runs_dir, running)]
        except FogwindError as exc:
            log.warning("runs: %s", exc)

    def _main(self) -> None:
        self._refresh_resumable()
        self._message = "idle: upload a program and start it, or use the manual commands"
        self._publish(force=True)
        self._ready.set()
        while True:
            try:
                kind, payload, fut = self._tasks.get(timeout=TICK_S)
            except queue.Empty:
                self._tick()
                continue
            if kind == "stop":
                self._safe_stop_idle("server stop")
                self._stop_step(f"the machine is in its safe state: {self._safe_state_text()}")
                self.machine.close()
                self.counters.save()
                self._message = "stopped"
                self._publish(force=True)
                if fut:
                    fut.set_result(None)
                return
            try:
                result = getattr(self, f"_task_{kind}")(payload)
                self._publish(force=True)   # the status shows the task's effect before its caller hears back
                if fut is not None:
                    fut.set_result(result)
            except BaseException as exc:  # noqa: BLE001 - the machine thread must live on
                if not isinstance(exc, FogwindError):
                    log.error("machine task %s failed:\n%s", kind, traceback.format_exc())
                self._publish(force=True)
                if fut is not None:
                    fut.set_exception(exc)

    # ================================================================ the machine
    def _idle_sink(self) -> "_RecentEvents":
        """Where the machine's events go between jobs."""
        return _RecentEvents(self)

    def _machine_faulted(self) -> bool:
        """A fault or the emergency stop holds the machine (the queue waits)."""
        st = self.machine
        return st.fault() is not None or st.estop_stopped() or bool(st.status().get("estop"))

    def _tick(self) -> None:
        """Idle (machine thread): the machine's housekeeping (a controller's link, tried again
        when lost); a controller's state, which changes by itself, published."""
        message = self.machine.tick()
        if message:
            self._message = message
            self._note("link", message)
            self._refresh_resumable()
            self._publish(force=True)
        elif not self.machine.paced_here:
            self._publish()

    def clock_s(self) -> float:
        """The server's machine clock: machine time, going on across jobs [s]."""
        return self.machine.clock_offset_s + self.machine.time_s()

    def _safe_point(self) -> bool:
        """The machine's hook while a command runs (machine thread; the twin's between its blocks,
        a controller's link at every notification): e-stop, publish, pacing. A pause or abort
        holds a wind through the job's run control, not here."""
        if self._estop_requested.is_set() and not self._estop_injected:
            self.machine.schedule_estop()
            self._estop_injected = True
            self._estop_requested.clear()
        self._publish()
        self.pacer.wait(self.machine.time_s())
        return False

    def _signals(self, block: dict) -> None:
        """One block of the machine's 500 Hz signals: into the history, the run's turn count, the status."""
        if len(block["t_s"]) == 0:
            return
        sets = self.machine.set_points_g()
        self.history.add_block(block["t_s"] + self.machine.clock_offset_s, {
            "tension_A_g": block["load_cell_A_g"], "tension_B_g": block["load_cell_B_g"],
            "set_A_g": sets["A"], "set_B_g": sets["B"], "dancer_A_mm": block["dancer_A_mm"],
            "dancer_B_mm": block["dancer_B_mm"], "shaft_dps": block["shaft_dps"]})
        self._signals_last = {k: float(block[k][-1]) for k in ("load_cell_A_g", "load_cell_B_g", "dancer_A_mm",
                                                               "dancer_B_mm", "shaft_dps")}
        run = self._run
        if run["layer"] is not None:
            theta = block["theta_rad"]
            start = run["_theta"] if run["_theta"] is not None else float(theta[0])
            run["layer_turns_done"] += abs(float(theta[-1]) - start) / (2 * math.pi)
            run["_theta"] = float(theta[-1])

    # ================================================================ status
    def _note(self, kind: str, text: str) -> None:
        self.log.append({"t_s": round(self.clock_s(), 3), "kind": kind, "text": text,
                         "utc": datetime.now(timezone.utc).isoformat(timespec="seconds")})

    def _publish(self, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self._last_publish < self.publish_period_s:
            return
        self._last_publish = now
        self.counters.advance(self.clock_s())
        status = build_status(self)
        self.homing.observe(status["machine"]["fault"], status["axes"])
        status["machine"]["homing_required"] = self.homing.refusal()
        with self._lock:
            self.status = status
            self.version += 1
            if force:
                self.event_version = self.version
        self.notify()

    def snapshot(self) -> tuple[int, dict]:
        """(version, status) as last published (any thread)."""
        with self._lock:
            return self.version, self.status


class _RecentEvents:
    """The idle machine's event sink: its faults and refusals reach the service's log."""

    def __init__(self, service: MachineService):
        self.service = service

    def emit(self, event: dict) -> None:
        if event["kind"] == "fault":
            self.service.counters.fault()
        if event["kind"] in ("refusal", "fault", "faults_cleared", "watchdog"):
            self.service._note(event["kind"], event.get("reason") or event.get("fault") or event["kind"])

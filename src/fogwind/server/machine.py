"""The machine service: the one thread that drives the machine, and what it publishes.

Everything that touches the machine runs in one thread (``fogwind-machine``), one task
at a time: a queued job (a program run through :func:`fogwind.program.run.execute`,
exactly as ``fogwind wind`` runs it, writing its run folder under ``runs/``), a manual
command (a one-line program through the same checker, interpreter and machine link, so
the same interlocks refuse it with the same message), clearing faults, the emergency stop.
The server's threads only put tasks and read the published status.

While a job runs, its thread is inside the interpreter; it comes back here

- at every safe point of the twin (between its blocks): the emergency stop is scheduled
  on the machine there, the status published (at most ``publish_hz``), and the twin paced
  to real time x ``speed`` (:class:`Pacer`); a pause or abort request holds a running wind
  there (the session's run control, :func:`fogwind.program.run.execute`);
- when the interpreter asks the operator (paused, single mode, a ``pause`` command, a
  held wind): :class:`ServerOperator` waits for the answer the API gives (resume, step,
  run to a line, abort) or for an emergency stop, which it carries out on the spot.

Each job starts on a freshly loaded machine (the twin in its loaded layout, as for
``fogwind wind``); between jobs the machine is the one the last job left, for manual
commands. The machine clock of the status and history goes on across jobs (each job's own
machine time is ``run.machine_time_s``).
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

from fogwind import __version__
from fogwind.errors import FogwindError
from fogwind.server import fault_advice
from fogwind.server.history import History
from fogwind.server.jobs import Job, check_job, new_job_id, store_program

log = logging.getLogger("fogwind.serve")

SPEEDS = {"1": 1.0, "10": 10.0, "100": 100.0, "max": None}
ESTOP_SETTLE_S = 0.5     # machine time after the e-stop's detection latency to let its stop finish [s]
LAG_S = 0.25             # a paced twin this far behind real time starts the pacing again from where it is [s]
AHEAD_S = 5.0            # ... and this far ahead (a resumed run restored a later machine time) [s]
ENGINEER_COMMANDS = ("gains", "fault")   # program commands a manual line needs the engineer role for
_ESTOP = object()


class MachineError(FogwindError):
    """A request the machine service refuses: ``code`` says why (see :mod:`fogwind.server.rpc`)."""

    def __init__(self, code: str, message: str, data: dict | None = None):
        self.code, self.data = code, data or {}
        super().__init__(message)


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
    :meth:`ask` publishes the question and waits, in the machine thread, for :meth:`answer`."""

    def __init__(self, service: "MachineService"):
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


class MachineService:
    """Owns the machine (see module docstring).

    Parameters
    ----------
    state_dir : Path
        The server's folder: ``runs/`` (run folders), ``programs/`` (uploaded programs).
    speed : str
        ``"1"``, ``"10"``, ``"100"`` (machine time per wall time) or ``"max"``.
    seed : int
        The twin's noise seed (as ``fogwind wind``'s: the same program winds the same).
    publish_hz : float
        The most often the status is published while nothing but signals change [1/s]
        (an event: a command, a pause, a fault, a task, publishes at once).
    notify : callable
        Called (from the machine thread) after each publish.
    """

    def __init__(self, state_dir: Path, speed: str = "1", seed: int = 0, publish_hz: float = 25.0,
                 notify: Callable[[], None] | None = None):
        if speed not in SPEEDS:
            raise FogwindError(f"--speed {speed!r}: choose 1, 10, 100 or max")
        self.state_dir = Path(state_dir)
        self.runs_dir = self.state_dir / "runs"
        self.programs_dir = self.state_dir / "programs"
        self.speed_name = speed
        self.pacer = Pacer(SPEEDS[speed])
        # short blocks when paced (smooth live plots), the twin's own when as fast as it goes
        self.block_s = {"1": 0.05, "10": 0.5}.get(speed)
        self.seed = seed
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
        self.link: Any = None
        self.twin: Any = None
        self.clock_offset_s = 0.0
        self.status: dict = {}
        self.version = 0
        self.event_version = 0   # the versions published for an event (a command, a pause, a fault, a task)
        self.log: deque[dict] = deque(maxlen=200)
        self._last_publish = -math.inf
        self._estop_requested = threading.Event()
        self._estop_injected = False
        self._stopping = False
        self._ready = threading.Event()
        self._interp = self._idle_interpreter()
        self._run = self._no_run()
        self._signals_last: dict[str, float] = {}
        self._message = "starting"
        self._fault: dict | None = None
        self.resumable: list[dict] = []

    # ================================================================ life cycle
    def start(self) -> None:
        """Create the runs and programs folders and start the twin's thread."""
        self.runs_dir.mkdir(parents=True, exist_ok=True)
        self.programs_dir.mkdir(parents=True, exist_ok=True)
        self._thread.start()
        self._ready.wait(60)

    def shutdown(self, timeout_s: float = 120.0) -> str:
        """Stop cleanly: abort the running job at its next safe point (its run folder closed
        with summary and report), drop queued jobs, bring the machine to its safe state,
        end the thread. Returns what was done."""
        with self._lock:
            self._stopping = True
            self.queue.clear()
            job = self.current
        if job is not None:
            self._abort_current()
        self._tasks.put(("stop", None, None))
        self._thread.join(timeout_s)
        return f"aborted job {job.id} ({job.name}); run folder {job.run} closed" if job else "no job was running"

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
        self._new_idle_machine()
        self._message = "idle: upload a program and start it, or use the manual commands"
        self._publish(force=True)
        self._ready.set()
        while True:
            kind, payload, fut = self._tasks.get()
            if kind == "stop":
                self._safe_stop_idle("server stop")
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
    def _new_idle_machine(self) -> None:
        """The machine as the operator loaded it, powered: for manual commands before the first job."""
        from fogwind.machine.twin import Twin
        from fogwind.program.machine_link import MachineLink

        twin = Twin(sink=_RecentEvents(self), signal_sink=self._signals, seed=self.seed,
                    **({"block_s": self.block_s} if self.block_s else {}))
        twin.safe_point = self._safe_point
        self._attach(MachineLink(twin, power_on=True))

    def _attach(self, link: Any) -> None:
        """A (new) machine becomes the one the service drives."""
        if self.twin is not None and link.machine is not self.twin:
            self.clock_offset_s += float(self.twin.time_s)
        self.link, self.twin = link, link.machine
        self._estop_injected = False
        self.pacer.reset()

    def clock_s(self) -> float:
        """The server's machine clock: machine time, going on across jobs [s]."""
        return self.clock_offset_s + (float(self.twin.time_s) if self.twin is not None else 0.0)

    def _safe_point(self) -> bool:
        """The twin's hook between its blocks (machine thread): e-stop, publish, pacing.
        A pause or abort holds a wind through the job's run control, not here."""
        if self._estop_requested.is_set() and not self._estop_injected:
            self.twin.inject_fault("emergency_stop")
            self._estop_injected = True
            self._estop_requested.clear()
        self._publish()
        self.pacer.wait(float(self.twin.time_s))
        return False

    def _signals(self, block: dict) -> None:
        """One block of the twin's 500 Hz signals: into the history, the run's turn count, the status."""
        twin = self.twin
        if twin is None or len(block["t_s"]) == 0:
            return
        sets = {n: float(u.set_tension_g) for n, u in twin.units.items()}
        self.history.add_block(block["t_s"] + self.clock_offset_s, {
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

    # ================================================================ jobs
    def upload(self, name: str, text: str, spec_name: str | None = None, spec_text: str | None = None) -> Job:
        """Store a program as a new job (not checked yet)."""
        path = store_program(self.programs_dir, name, text, spec_name, spec_text)
        job = Job(new_job_id(), path.name, path, text)
        with self._lock:
            self.jobs[job.id] = job
        self._publish(force=True)
        return job

    def job(self, job_id: str) -> Job:
        """The job ``job_id`` (:class:`MachineError` ``not_found`` if none)."""
        with self._lock:
            job = self.jobs.get(job_id)
        if job is None:
            raise MachineError("not_found", f"job {job_id!r}: no such job (job.list lists them)")
        return job

    def check(self, job_id: str) -> dict:
        """Check a job's program (static and dry run; in the calling thread, not the machine's)."""
        job = self.job(job_id)
        if job.resume is not None:
            return job.check
        with self._lock:
            if job.state in ("queued", "running", "paused"):
                raise MachineError("wrong_state", f"job {job.id} is {job.state}; it was checked before it was queued")
        check = check_job(job)
        self._publish(force=True)
        return check

    def start_job(self, job_id: str, mode: str = "automatic", run_to: str | None = None) -> Job:
        """Queue a checked job (checking it first if it was not); it starts when the machine is free."""
        from fogwind.program.interpreter import RunTo

        job = self.job(job_id)
        with self._lock:
            if job.state in ("queued", "running", "paused"):
                raise MachineError("wrong_state", f"job {job.id} is already {job.state}")
            if job.state == "done" and job.resume is not None:
                raise MachineError("wrong_state", f"job {job.id} went on with run {job.run}; to go on again, "
                                                  "resume that run (runs.resume)")
        if job.checked is None:
            self.check(job_id)
        if job.checked is None:
            raise MachineError("program_errors", f"job {job.id}: the program has errors; nothing was started",
                               {"errors": job.check["errors"]})
        if run_to is not None:
            try:
                target = RunTo.parse(run_to)
            except FogwindError as exc:
                raise MachineError("invalid_params", str(exc), {"field": "params.run_to"}) from None
            problem = target.refusal(job.checked, job.resume.seq if job.resume else -1)
            if problem:
                raise MachineError("invalid_params", f"run_to {run_to}: {problem}", {"field": "params.run_to"})
        with self._lock:
            if self._stopping:
                raise MachineError("wrong_state", "the server is stopping")
            if job.state == "done":   # run it again: a new run folder
                job.run, job.result, job.error = None, None, None
            job.mode, job.run_to, job.state = mode, run_to, "queued"
            self.queue.append(job.id)
            if self.current is None:
                self._message = f"job {job.id} ({job.name}) queued: starting"
        self._tasks.put(("run_queue", None, None))
        self._publish(force=True)
        return job

    def resume_run(self, run_id: str) -> Job:
        """A job that goes on with a killed or faulted run from its last checkpoint, queued."""
        from fogwind.program.run import resume_point
        from fogwind.server.runs import run_folder

        try:
            folder = run_folder(self.runs_dir, run_id)
            with self._lock:
                if self.current is not None and self.current.run == run_id:
                    raise MachineError("wrong_state", f"run {run_id} is running")
            point = resume_point(folder)
            checked = point.checked()
        except MachineError:
            raise
        except FogwindError as exc:
            raise MachineError("not_found" if "no such run" in str(exc) else "wrong_state", str(exc)) from None
        job = Job(new_job_id(), Path(point.program_path).name, folder / "run.json", point.program_text)
        job.resume, job.checked, job.run = point, checked, run_id
        job.check = {"ok": True, "stage": "resume", "steps": len(checked.steps), "errors": [], "more_errors": False}
        job.state = "checked"
        with self._lock:
            self.jobs[job.id] = job
        return self.start_job(job.id)

    def remove(self, job_id: str) -> None:
        """Remove a job that is not running."""
        job = self.job(job_id)
        with self._lock:
            if job.state in ("running", "paused"):
                raise MachineError("wrong_state", f"job {job.id} is {job.state}; abort it first")
            if job.id in self.queue:
                self.queue.remove(job.id)
            del self.jobs[job.id]
        self._publish(force=True)

    def _task_run_queue(self, _: Any) -> None:
        while True:
            with self._lock:
                if self._stopping or not self.queue or self.current is not None:
                    return
                if self._estop_requested.is_set() or (self.twin is not None and (self.twin.fault is not None
                                                                                   or self.twin.estop)):
                    self._message = "queue held: the machine has a fault; clear it (Clear faults) to go on"
                    return
                job = self.jobs.get(self.queue.popleft())
            if job is not None and job.state == "queued":
                self._run_job(job)

    def _run_job(self, job: Job) -> None:
        from fogwind.outputs import folder_target
        from fogwind.program.interpreter import RunControl, RunTo
        from fogwind.program.run import Session, execute, outcome_payload

        control, operator = RunControl(), ServerOperator(self)
        folder = self.runs_dir / job.run if job.resume else _new_folder(
            self.runs_dir, f"{Path(job.name).stem}-{datetime.now(timezone.utc):%Y%m%dT%H%M%SZ}-{job.id}")
        with self._lock:
            self.current, self.control, self.operator = job, control, operator
            job.state, job.run = "running", folder.name
        self._run = self._new_run(job)
        self._interp = self._idle_interpreter() | {"mode": job.mode, "steps": len(job.checked.steps)}
        self._fault = None
        self._message = f"running {job.name}"
        self._note("job", f"job {job.id} ({job.name}) started: run {folder.name}")
        result = None
        try:
            if not job.resume:
                folder_target(folder, None, new=True)
            session = Session("twin", job.mode, operator, control, RunTo.parse(job.run_to) if job.run_to else None,
                              [], folder, [self._program_event], [self._signals], seed=self.seed, spec=job.spec,
                              safe_point=self._safe_point, on_backend=self._attach, block_s=self.block_s)
            result, link = execute(job.checked, session, job.resume)
            self._message = f"{job.name}: {result.outcome}; writing its summary and report"
            self._publish(force=True)
            job.result = outcome_payload(result, link, folder, str(folder) if job.resume else None)
        except Exception as exc:  # noqa: BLE001 - a job's failure must not end the service
            job.error = str(exc) if isinstance(exc, FogwindError) else f"{type(exc).__name__}: {exc}"
            if not isinstance(exc, FogwindError):
                log.error("job %s failed:\n%s", job.id, traceback.format_exc())
        finally:
            if self.twin is not None:   # the run folder is closed: the machine goes on reporting to the service
                self.twin.sink, self.twin.signal_sink = _RecentEvents(self), self._signals
                self.twin.safe_point = self._safe_point   # no longer the job's pause and abort requests
                self.link.on_hold = None
            with self._lock:
                self.current, self.control, self.operator = None, None, None
                job.state = "done"
            outcome = job.result["outcome"] if job.result else "error"
            self._run["outcome"] = outcome
            self._message = (f"{job.name}: {outcome}" + (f" ({job.error})" if job.error else "")
                             + (f"; report in run {folder.name}" if job.result and job.result.get("report") else ""))
            self._note("job", self._message)
            if self._estop_pending():   # asked for while the job ended: carry it out before anything else
                self._task_estop(None)
            self._refresh_resumable()

    def _new_run(self, job: Job) -> dict:
        layers = {s.seq: int(s.params["turns"]) for s in job.checked.steps if s.name == "layer"}
        start = job.resume.seq + 1 if job.resume else 0
        return {"id": job.run, "job": job.id, "layers": len(layers),
                "turns_total": sum(t for seq, t in layers.items() if seq >= start),
                "turns_done": 0.0, "layer": None, "layer_turns": None, "layer_turns_done": 0.0,
                "started_machine_s": None, "outcome": None, "last_checkpoint": None,
                "_layer_seqs": layers, "_theta": None}

    @staticmethod
    def _no_run() -> dict:
        return {"id": None, "job": None, "layers": 0, "turns_total": 0, "turns_done": 0.0, "layer": None,
                "layer_turns": None, "layer_turns_done": 0.0, "started_machine_s": None, "outcome": None,
                "last_checkpoint": None, "_layer_seqs": {}, "_theta": None}

    @staticmethod
    def _idle_interpreter() -> dict:
        return {"mode": None, "file": None, "line": None, "col": None, "where": None, "main_line": None,
                "step": None, "steps": 0, "command": None, "started_unix": None, "waiting": False, "reason": "",
                "default": None}

    def _program_event(self, event: dict) -> None:
        """An interpreter event of the running job (machine thread)."""
        kind, it, run = event["event"], self._interp, self._run
        job = self.current
        if kind == "run_start":
            run["started_machine_s"] = float(self.twin.time_s)
        elif kind == "command":
            if run["layer"] is not None:
                run["turns_done"] += run["layer_turns_done"]
                run["layer"], run["layer_turns"], run["layer_turns_done"] = None, None, 0.0
            step = job.checked.steps[event["seq"]]
            main = [p for p in (step.pos,) + step.stack if p.file == job.checked.path]
            it.update(step=event["seq"], command=event["command"], where=event["where"], file=step.pos.file,
                      line=step.pos.line, col=step.pos.col, main_line=main[-1].line if main else None,
                      started_unix=round(time.time(), 3))
            if event["command"] == "layer":
                run["layer"], run["layer_turns"] = int(event["params"]["index"]), int(event["params"]["turns"])
                run["layer_turns_done"], run["_theta"] = 0.0, None
            self._message = f"running {job.name}: {event['command']} ({event['where']})"
        elif kind == "mode":
            it["mode"] = event["mode"]
        elif kind == "checkpoint":
            run["last_checkpoint"] = event["label"]
        elif kind in ("fault", "refused"):
            self._fault = self._describe_fault(kind, event["message"])
            self._note(kind, event["message"])
        elif kind == "pause":
            self._note("pause", f"paused at {event['where']}: {event['reason']}"
                       + (f" (within {event['within']}, {event['turns_wound']:.1f} of {event['turns']:g} turns)"
                          if event.get("within") else ""))
        elif kind == "message":
            self._note("message", event["text"])
        elif kind == "run_end":
            if run["layer"] is not None and event["outcome"] == "completed":
                run["turns_done"] += run["layer_turns_done"]
                run["layer"], run["layer_turns_done"] = None, 0.0
        self._publish(force=True)

    def _describe_fault(self, kind: str, message: str) -> dict:
        report = getattr(self.twin, "fault", None) if kind == "fault" else None
        if kind == "fault" and report:
            out = fault_advice.advice(report.get("kind", "?"), report.get("target"))
            out.update(message=message, t_s=report.get("detected_s"), safe_s=report.get("safe_s"))
            return out
        return {**fault_advice.refusal_advice(message), "message": message, "t_s": None, "safe_s": None}

    def _asked(self, step, reason: str, default: str) -> None:
        """The interpreter asks the operator (step None: answered)."""
        it = self._interp
        it.update(waiting=step is not None, reason=reason, default=default or None)
        if step is not None:
            main = [p for p in (step.pos,) + step.stack if p.file == self.current.checked.path]
            it.update(step=step.seq, command=step.name, where=str(step.pos), file=step.pos.file, line=step.pos.line,
                      col=step.pos.col, main_line=main[-1].line if main else None)
            self._message = f"paused at {step.pos} ({step.name}): {reason}; resume, step, run to a line or abort"
            with self._lock:
                if self.current:
                    self.current.state = "paused"
        else:
            with self._lock:
                if self.current and self.current.state == "paused":
                    self.current.state = "running"
            self._message = f"running {self.current.name}" if self.current else self._message
        self._publish(force=True)

    # ================================================================ run control (any thread)
    def _need_job(self) -> tuple[Job, ServerOperator, Any]:
        with self._lock:
            job, op, control = self.current, self.operator, self.control
        if job is None:
            raise MachineError("wrong_state", "no job is running (job.start starts one)")
        return job, op, control

    def pause(self) -> Job:
        """Pause the running job at its next safe point."""
        job, op, control = self._need_job()
        if op.waiting:
            raise MachineError("wrong_state", f"job {job.id} is already paused")
        control.request_pause()
        self.pacer.wake()
        self._message = f"pausing {job.name} at the next safe point"
        return job

    def answer(self, answer: str, verb: str) -> Job:
        """Answer the waiting interpreter: ``continue``, ``step`` or ``run_to:LINE``."""
        job, op, _ = self._need_job()
        if not op.waiting:
            raise MachineError("wrong_state", f"job {job.id} is not paused; {verb} needs a paused job (job.pause)")
        op.answer(answer)
        return job

    def run_to(self, line: int, file: str | None) -> Job:
        """Run the current job on to ``line`` (of ``file``; None: the program), then pause."""
        from fogwind.program.interpreter import RunTo

        job, op, control = self._need_job()
        target = RunTo(line, file)
        after = (self._interp["step"] - 1) if self._interp["step"] is not None else -1
        problem = target.refusal(job.checked, after)
        if problem:
            raise MachineError("invalid_params", f"run_to {file + ':' if file else ''}{line}: {problem}",
                               {"field": "params.line"})
        answer = f"run_to:{file + ':' if file else ''}{line}"
        if not op.waiting:   # pause first; the answer waits for the question
            control.request_pause()
            self.pacer.wake()
        op.answer(answer)
        return job

    def step(self) -> Job:
        """Paused: run one command, then ask again; running: stop before the next command."""
        job, op, control = self._need_job()
        if op.waiting:
            op.answer("step")
        else:
            control.request_mode("single")
        return job

    def set_mode(self, mode: str) -> Job:
        """Run the current job ``automatic`` or ``single`` (step by step)."""
        job, op, control = self._need_job()
        control.request_mode(mode)
        return job

    def abort(self) -> Job:
        """Abort the running job; the machine goes to its safe state."""
        job, _, _ = self._need_job()
        self._abort_current()
        return job

    def _abort_current(self) -> None:
        with self._lock:
            op, control = self.operator, self.control
        if control is not None:
            control.request_abort()
        if op is not None and op.waiting:
            op.answer("abort")
        self.pacer.wake()

    # ================================================================ emergency stop
    def estop(self) -> dict:
        """Always accepted, in every state: the machine stops at once (the twin's emergency
        stop: shaft stopped at its maximum deceleration, both units OFF with their brakes on,
        the axes disabled); a running job ends with the fault."""
        self._estop_requested.set()
        self.pacer.wake()
        with self._lock:
            op = self.operator
        if op is not None and op.waiting:
            op.interrupt_for_estop()
        else:
            self._tasks.put(("estop", None, None))   # the machine is idle, or takes it at its next safe point
        self._note("estop", "emergency stop requested")
        return {"accepted": True}

    def _estop_now(self) -> None:
        """Carry out a requested emergency stop on a machine that is not advancing (machine thread):
        schedule it and let the machine run until its monitor has stopped it. Raises MachineFault."""
        from fogwind.machine import faults as fl

        self._estop_requested.clear()
        twin = self.twin
        if (twin.fault or {}).get("kind") == "emergency_stop":
            return
        if not self._estop_injected:
            twin.inject_fault("emergency_stop")
            self._estop_injected = True
        self.link.dwell(fl.detection_latency("emergency_stop", twin.p.faults) + ESTOP_SETTLE_S)

    def _estop_pending(self) -> bool:
        """An emergency stop was asked for and has not yet stopped the machine."""
        twin = self.twin
        stopped = (twin.fault or {}).get("kind") == "emergency_stop" or (twin.estop and not twin.powered)
        return not stopped and (self._estop_requested.is_set() or self._estop_injected)

    def _task_estop(self, _: Any) -> None:
        from fogwind.machine.backend import MachineFault

        if not self._estop_pending():
            self._estop_requested.clear()
            return
        try:
            self._estop_now()
        except MachineFault as exc:
            self._fault = {**fault_advice.advice("emergency_stop"), "message": str(exc),
                           "t_s": (self.twin.fault or {}).get("detected_s"), "safe_s": (self.twin.fault or {}).get("safe_s")}
            self._message = "emergency stop: the machine is in its safe state"

    # ================================================================ manual commands
    def manual(self, line: str, role: str | None = None) -> cf.Future:
        """Run one command-language line on the machine, as a one-line program (machine thread)."""
        with self._lock:
            if self.current is not None or self.queue:
                raise MachineError("wrong_state", "a job is running or queued; manual commands wait until it ends "
                                                  "(or abort it)")
        return self.submit("manual", (line, role))

    def _task_manual(self, payload: tuple[str, str | None]) -> dict:
        from fogwind.program.checker import SHIPPED, check_text
        from fogwind.program.interpreter import Interpreter
        from fogwind.server.auth import allows

        line, role = payload
        if self.current is not None:
            raise MachineError("wrong_state", "a job is running; manual commands wait until it ends")
        checked = check_text(line, "<manual>", machine=SHIPPED)
        if not checked.ok:
            raise MachineError("program_errors", str(checked.diagnostics[0]),
                               {"errors": [d.to_json() for d in checked.diagnostics]})
        needs = sorted({s.name for s in checked.steps if s.name in ENGINEER_COMMANDS})
        if needs and not allows(role, "engineer"):
            raise MachineError("forbidden", f"{', '.join(needs)}: needs the engineer role (you are {role})",
                               {"needs": "engineer", "role": role})
        events: list[dict] = []
        result = Interpreter(checked, self.link, events=events.append).run()
        self._note("manual", f"{line.strip()}: {result.outcome}")
        if result.outcome == "fault":
            self._fault = self._describe_fault("fault", str(result.diagnostics[0]))
            raise MachineError("fault", str(result.diagnostics[0]), {"fault": self._fault})
        if result.outcome != "completed":
            raise MachineError("refused", str(result.diagnostics[0]),
                               {"diagnostic": result.diagnostics[0].to_json()})
        return {"line": line, "outcome": result.outcome, "machine_time_s": self.clock_s()}

    def engineer(self, action: str, **params: Any) -> cf.Future:
        """An engineer's action on the machine that is no program command (``calibrate_ride``, ``set_feedforward``)."""
        with self._lock:
            if self.current is not None:
                raise MachineError("wrong_state", "a job is running; engineer actions wait until it ends")
        return self.submit("engineer", (action, params))

    def _task_engineer(self, payload: tuple[str, dict]) -> Any:
        action, params = payload
        from fogwind.machine.refusals import Refusal

        try:
            if action == "calibrate_ride":
                return self.twin.calibrate_ride(params["unit"])
            self.twin.set_feedforward(params["unit"], params["on"])
            return {"unit": params["unit"], "feedforward": params["on"]}
        except Refusal as exc:
            raise MachineError("refused", str(exc)) from None

    def clear_faults(self) -> cf.Future:
        """Clear the machine's faults (no job running); a future of the new status."""
        with self._lock:
            if self.current is not None:
                raise MachineError("wrong_state", "a job is running")
        return self.submit("clear", None)

    def _task_clear(self, _: Any) -> dict:
        from fogwind.machine.refusals import Refusal

        try:
            self.twin.clear_faults()
        except Refusal as exc:
            raise MachineError("refused", str(exc)) from None
        self._estop_injected = False
        self._estop_requested.clear()
        self._fault = None
        self._message = "faults cleared: home the axes before moving them"
        self._note("clear", "faults cleared")
        self._tasks.put(("run_queue", None, None))
        return {"cleared": True}

    def _safe_stop_idle(self, reason: str) -> None:
        """The idle machine to its safe state (shaft stopped, units OFF) before the server ends."""
        from fogwind.machine.backend import MachineFault

        if self.link is None or self.twin.fault is not None:
            return
        try:
            self.link.safe_stop(reason)
        except (MachineFault, FogwindError) as exc:
            self._note("stop", f"safe stop: {exc}")

    # ================================================================ status
    def _note(self, kind: str, text: str) -> None:
        self.log.append({"t_s": round(self.clock_s(), 3), "kind": kind, "text": text,
                         "utc": datetime.now(timezone.utc).isoformat(timespec="seconds")})

    def _state(self) -> str:
        twin = self.twin
        if twin is not None and ((twin.fault or {}).get("kind") == "emergency_stop" or (twin.estop and not twin.powered)):
            return "estop"
        if twin is not None and twin.fault is not None:
            return "fault"
        if self._stopping or (twin is not None and self._estop_pending()):
            return "stopping"
        if self.current is not None:
            if self.operator is not None and self.operator.waiting:
                return "paused"
            if self.control is not None and self.control.hold_wanted():
                return "pausing"
            return "running"
        return "idle"

    def _build_status(self) -> dict:
        twin = self.twin
        st = twin.status()
        sig = self._signals_last
        state = self._state()
        fault = self._fault
        if fault is None and twin.fault is not None:
            fault = {**fault_advice.advice(twin.fault.get("kind", "?"), twin.fault.get("target")),
                     "message": "", "t_s": twin.fault.get("detected_s"), "safe_s": twin.fault.get("safe_s")}
        units = {}
        for n, u in st["units"].items():
            units[n] = {"state": u["state"], "tension_g": _r(u["tension_g"], 3),
                        "load_cell_g": _r(sig.get(f"load_cell_{n}_g"), 3), "dancer_mm": _r(u["dancer_mm"], 3),
                        "set_tension_g": _r(twin.units[n].set_tension_g, 3), "coupled": u["coupled"],
                        "clamp": u["clamp"], "brake": u["brake"], "channel": u["channel"]}
        axes = {n: {"position": _r(a["position"], 3), "homed": a["homed"], "fault": a["faulted"],
                    "enabled": a["enabled"]} for n, a in st["axes"].items()}
        run = self._run
        done = run["turns_done"] + (run["layer_turns_done"] if run["layer"] is not None else 0.0)
        total = run["turns_total"] or 0
        progress = min(1.0, done / total) if total else None
        started = run["started_machine_s"]
        elapsed = float(twin.time_s) - started if started is not None and self.current is not None else None
        eta = elapsed * (1 - progress) / progress if elapsed and progress and progress > 0.01 else None
        speed = self.pacer.speed
        with self._lock:
            jobs = [j.to_json() for j in self.jobs.values()]
            queued = list(self.queue)
            current = self.current.id if self.current else None
        return {
            "server": {"version": __version__, "speed": self.speed_name, "started_utc": self.started_utc,
                       "published_unix": round(time.time(), 3)},
            "machine": {"state": state, "message": self._message, "time_s": _r(self.clock_s(), 2),
                        "powered": st["powered"], "estop": bool(twin.estop), "fault": fault,
                        "shaft": {"theta_deg": _r(st["shaft"]["theta_deg"] % 360.0, 1),
                                  "speed_dps": _r(st["shaft"]["speed_dps"], 2),
                                  "coil_build_mm": _r(st["shaft"]["coil_build_mm"], 4),
                                  "coil_radius_mm": _r(st["shaft"]["coil_radius_mm"], 4)},
                        "log": list(self.log)[-20:]},
            "units": units,
            "axes": axes,
            "interpreter": dict(self._interp),
            "run": {"id": run["id"], "job": run["job"], "progress": _r(progress, 4), "turns": _r(done, 2),
                    "turns_total": total, "layer": run["layer"], "layers": run["layers"],
                    "layer_turns": run["layer_turns"],
                    "layer_turns_done": _r(run["layer_turns_done"], 2) if run["layer"] is not None else None,
                    "eta_s": _r(eta, 1), "eta_wall_s": _r(eta / speed, 1) if eta is not None and speed else None,
                    "machine_time_s": _r(float(twin.time_s), 2) if run["id"] else None,
                    "outcome": run["outcome"], "last_checkpoint": run["last_checkpoint"]},
            "job": current,
            "jobs": {"list": jobs, "queued": queued},
            "resumable": list(self.resumable),
        }

    def _publish(self, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self._last_publish < self.publish_period_s:
            return
        self._last_publish = now
        status = self._build_status()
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
        if event["kind"] in ("refusal", "fault", "faults_cleared"):
            self.service._note(event["kind"], event.get("reason") or event.get("fault") or event["kind"])


def _new_folder(parent: Path, name: str) -> Path:
    """``parent/name``, or ``name-2``, ``name-3``, ... when that is taken."""
    folder, k = parent / name, 1
    while folder.exists():
        k += 1
        folder = parent / f"{name}-{k}"
    return folder


def _r(value: float | None, digits: int) -> float | None:
    """Rounded for the status (a change smaller than this is no change); None stays None."""
    if value is None or not math.isfinite(value):
        return None
    return round(float(value), digits)

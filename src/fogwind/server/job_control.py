"""The machine service's job control: programs uploaded as jobs, checked, queued, run
(:func:`fogwind.program.run.execute`, as ``fogwind wind`` runs them, writing a run folder under
``runs/``), resumed from a run folder, and the run control of the running job (pause, resume,
step, run to a line, mode, abort). Part of :class:`fogwind.server.machine.MachineService`: its
state lives there; the run's own thread comes back here for the interpreter's events."""

from __future__ import annotations

import logging
import time
import traceback
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from fogwind.errors import FogwindError
from fogwind.runlog.schema import RUN_JSON
from fogwind.server import fault_advice
from fogwind.server.jobs import ORDER_FIELDS, Job, new_job_id, store_program
from fogwind.server.machine_errors import MachineError
from fogwind.server.operator import ServerOperator

log = logging.getLogger("fogwind.serve")


class JobControl:
    """Jobs and run control of :class:`~fogwind.server.machine.MachineService` (module docstring)."""

    #: records every job's run in the coil database (:class:`fogwind.coildb.recording.CoilRecorder`;
    #: None: not recorded), set by the server
    coil_recorder: Any = None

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
            if job.state == "checking":
                raise MachineError("wrong_state", f"job {job.id} is being checked; wait for its check")
            before, job.state = job.state, "checking"
        self._publish(force=True)
        try:
            machine_file = self.machine.machine_file()
            check = self.checks.check(job, machine_file)   # in a worker process: nothing here waits for it
        except FogwindError as exc:   # a controller whose configuration cannot be read or is not consistent
            job.state = before
            raise MachineError("refused", str(exc)) from None
        except BaseException:
            job.state = before
            raise
        self._publish(force=True)
        return check

    def start_job(self, job_id: str, mode: str = "automatic", run_to: str | None = None,
                  by: str | None = None) -> Job:
        """Queue a checked job (checking it first if it was not); it starts when the machine is free.
        ``by``: the console login's role that started it (the coil record's operator)."""
        from fogwind.program.interpreter import RunTo

        job = self.job(job_id)
        self._refuse_unhomed(f"job {job.id}")
        with self._lock:
            if job.state in ("queued", "running", "paused"):
                raise MachineError("wrong_state", f"job {job.id} is already {job.state}")
            if job.state == "checking":
                raise MachineError("wrong_state", f"job {job.id} is being checked; start it when its check is done")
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
            job.mode, job.run_to, job.state, job.started_by = mode, run_to, "queued", by
            self.queue.append(job.id)
            if self.current is None:
                self._message = f"job {job.id} ({job.name}) queued: starting"
        self._tasks.put(("run_queue", None, None))
        self._publish(force=True)
        return job

    def resume_run(self, run_id: str, by: str | None = None) -> Job:
        """A job that goes on with a killed or faulted run from its last checkpoint, queued (``by``:
        as :meth:`start_job`)."""
        from fogwind.program.run import resume_point
        from fogwind.server.runs import run_folder

        self._refuse_unhomed(f"run {run_id}")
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
        return self.start_job(job.id, by=by)

    def _refuse_unhomed(self, what: str) -> None:
        """Refuse to start ``what`` while a fault's lost home holds (:mod:`fogwind.server.homing`)."""
        problem = self.homing.refusal()
        if problem:
            raise MachineError("refused", f"{what}: {problem}", {"needs": "machine.home"})

    def set_next_order(self, fields: dict[str, str]) -> None:
        """The factory's order for the next job to start (some of :data:`~fogwind.server.jobs.ORDER_FIELDS`;
        the MES view writes them): that job's run records it in ``run.json`` and the fields are
        then empty again."""
        with self._lock:
            self.next_order.update({k: str(v) for k, v in fields.items() if k in ORDER_FIELDS})
        self._publish(force=True)

    def _take_order(self) -> dict | None:
        """The next job's order (None: none was given), emptied for the job after it."""
        with self._lock:
            order = {k: v for k, v in self.next_order.items() if v} or None
            self.next_order = {k: "" for k in ORDER_FIELDS}
        return order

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
                if self._estop_requested.is_set() or self._machine_faulted():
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
        order = None if job.resume else self._take_order()   # a resumed run keeps the order it had
        folder = self.runs_dir / job.run if job.resume else _new_folder(
            self.runs_dir, f"{Path(job.name).stem}-{datetime.now(timezone.utc):%Y%m%dT%H%M%SZ}-{job.id}")
        with self._lock:
            self.current, self.control, self.operator = job, control, operator
            job.state, job.run = "running", folder.name
            job.order = job.resume.order if job.resume else order
        self._run = self._new_run(job)
        self._interp = self._idle_interpreter() | {"mode": job.mode, "steps": len(job.checked.steps)}
        self._fault = None
        self._message = f"running {job.name}"
        self._note("job", f"job {job.id} ({job.name}) started: run {folder.name}")
        if job.resume:
            self._refresh_resumable()   # the run going on is no longer offered for resuming
        result = None
        try:
            if not job.resume:
                folder_target(folder, None, new=True)
            session = Session(**self.machine.session_options(), mode=job.mode, operator=operator, control=control,
                              run_to=RunTo.parse(job.run_to) if job.run_to else None, out=folder,
                              sinks=[self._program_event], signal_sinks=[self._signals], spec=job.spec,
                              safe_point=self._safe_point, on_backend=self.machine.attach, order=order)
            result, link = execute(job.checked, session, job.resume)
            self._message = f"{job.name}: {result.outcome}; writing its summary and report"
            self._publish(force=True)
            self._stop_step(f"job {job.id}: {result.outcome} at machine time {self.machine.time_s():.1f} s; "
                            f"{self._safe_state_text()}; writing run {folder.name}'s summary and report")
            job.result = outcome_payload(result, link, folder, str(folder) if job.resume else None)
        except Exception as exc:  # noqa: BLE001 - a job's failure must not end the service
            job.error = str(exc) if isinstance(exc, FogwindError) else f"{type(exc).__name__}: {exc}"
            if not isinstance(exc, FogwindError):
                log.error("job %s failed:\n%s", job.id, traceback.format_exc())
        finally:
            # the run folder is closed: the machine goes on reporting to the service (no longer the job's
            # pause and abort requests)
            self.machine.release(self._idle_sink(), self._signals, self._safe_point)
            with self._lock:
                self.current, self.control, self.operator = None, None, None
                job.state = "done"
            outcome = job.result["outcome"] if job.result else "error"
            # a coil's run began (not refused before it; a program without layers winds no coil)
            if (job.result is not None or (folder / RUN_JSON).is_file()) and self._run["layers"]:
                self.counters.run_ended(outcome)
                if self.coil_recorder is not None:   # never breaks the job: an unreachable database warns once
                    self.coil_recorder.record_wind(folder, f"console {job.started_by}" if job.started_by else None)
            self._run["outcome"] = outcome
            self._message = (f"{job.name}: {outcome}" + (f" ({job.error})" if job.error else "")
                             + (f"; report in run {folder.name}" if job.result and job.result.get("report") else ""))
            self._note("job", self._message)
            self._stop_step(f"run {folder.name} closed: outcome {outcome}"
                            + (", report.html written" if job.result and job.result.get("report") else ""))
            if self._estop_pending():   # asked for while the job ended: carry it out before anything else
                self._task_estop(None)
            self._refresh_resumable()

    def _new_run(self, job: Job) -> dict:
        layers = {s.seq: int(s.params["turns"]) for s in job.checked.steps if s.name == "layer"}
        start = job.resume.seq + 1 if job.resume else 0   # a resumed run: the layers before it are wound
        return {"id": job.run, "job": job.id, "order": job.order, "layers": len(layers),
                "turns_total": sum(layers.values()),
                "turns_done": float(sum(t for seq, t in layers.items() if seq < start)),
                "layer": None, "layer_turns": None, "layer_turns_done": 0.0,
                "started_machine_s": None, "outcome": None, "last_checkpoint": None,
                "_layer_seqs": layers, "_theta": None}

    @staticmethod
    def _no_run() -> dict:
        return {"id": None, "job": None, "order": None, "layers": 0, "turns_total": 0, "turns_done": 0.0, "layer": None,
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
            run["started_machine_s"] = self.machine.time_s()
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
            if kind == "fault":
                self.counters.fault()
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
        report = self.machine.fault() if kind == "fault" else None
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


def _new_folder(parent: Path, name: str) -> Path:
    """``parent/name``, or ``name-2``, ``name-3``, ... when that is taken."""
    folder, k = parent / name, 1
    while folder.exists():
        k += 1
        folder = parent / f"{name}-{k}"
    return folder

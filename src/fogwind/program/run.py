"""Running a checked program on a machine: the session behind ``fogwind wind`` and ``fogwind serve``.

Both front ends run a program the same way, through these functions: :func:`dry_run`
(the refusals a run would meet), :func:`execute` and :func:`outcome_payload` (what the
run reports). :func:`execute` builds the backend (the twin, writing a run folder, or the call
recorder), schedules ``--fault KIND@TIME`` faults, runs the interpreter and closes
the run folder with the outcome; a pause or abort request holds a running wind at the
twin's next safe point (:attr:`fogwind.machine.twin.Twin.safe_point`), where the
interpreter asks the operator. :func:`resume_point` reads a run folder back: the
last checkpoint a faulted (or killed) run completed, with the machine snapshot
taken there, so :func:`execute` can restore the twin and go on from the next command,
writing on in the same run folder (:meth:`RunRecorder.resume`).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from fogwind.errors import InputError
from fogwind.machine.backend import MachineFault, MachineRefusal
from fogwind.opcua.endpoint import is_opcua
from fogwind.program.checker import CheckedProgram, check_text
from fogwind.program.interpreter import Interpreter, Operator, RunControl, RunResult, RunTo


@dataclass
class ResumePoint:
    """Where a run goes on: the next command after checkpoint ``label`` (``seq``), and the machine there."""

    run: str
    program_path: str
    program_text: str
    seq: int
    label: str
    snapshot: dict
    t_s: float = 0.0   # machine time of the checkpoint
    spec: dict | None = None   # the run's coil spec record (run.json), for the placement's turns
    machine_file: dict | None = None   # the run's machine file record (run.json), None: the shipped one
    order: dict | None = None   # the factory's order the run took (run.json parameters.order), None: none

    def checked(self) -> CheckedProgram:
        """The program as the run stored it (same positions), checked again."""
        checked = check_text(self.program_text, self.program_path)
        if not checked.ok:
            raise InputError(f"{self.run}: the stored program no longer checks: {checked.diagnostics[0]}")
        return checked


@dataclass
class Session:
    """How to run: backend, mode, operator, faults, run folder, extra event sinks."""

    backend: str = "twin"
    mode: str = "automatic"
    operator: Operator | None = None
    control: RunControl = field(default_factory=RunControl)
    run_to: RunTo | None = None
    faults: list[tuple[str, float, str | None]] = field(default_factory=list)
    out: Path | None = None
    sinks: list[Callable[[dict], None]] = field(default_factory=list)
    signal_sinks: list[Callable[[dict], None]] = field(default_factory=list)
    seed: int = 0
    spec: dict | None = None   # the coil spec record (path, TOML text) for run.json
    #: called at each of the twin's safe points (between its blocks, in the run's thread:
    #: pacing, e-stop); a true answer holds a running wind, as a pause request does
    safe_point: Callable[[], bool] | None = None
    #: called with the backend once it is built, before the first command (a server reads its status)
    on_backend: Callable[[Any], None] | None = None
    block_s: float | None = None   # the twin's block length [s] (None: its default)
    #: the machine file the twin runs (:func:`fogwind.machine.params.machine_file_record`; None: the shipped one)
    machine_file: dict | None = None
    #: a controller's security folder (fogwind opcua-setup): Basic256Sha256 SignAndEncrypt, a user
    security: Path | None = None
    #: an open hardware backend to run on (a server's, which keeps it open after the run); None:
    #: connect to ``backend`` for the run and close the link after it
    controller: Any = None
    #: the factory's order for this run (``order_number``, ``operator_note``: the MES's), recorded in
    #: ``run.json`` as ``parameters.order``; None: none
    order: dict | None = None


def _machine_params(record: dict | None):
    """The twin's machine parameters from a machine file record (None: the shipped machine)."""
    if record is None:
        return None
    from fogwind.machine.params import machine_params_of

    return machine_params_of(record)


def dry_run(checked: CheckedProgram, backend_name: str, machine_file: dict | None = None) -> list:
    """The refusals ``checked`` meets on a fresh ``backend_name`` in dry-run mode (every one,
    not just the first); ``machine_file``: the twin's machine file record (None: the shipped)."""
    from fogwind.program.backends import open_backend

    backend = open_backend(backend_name, dry_run=True, machine=_machine_params(machine_file))
    return Interpreter(checked, backend, continue_on_refusal=True).run().diagnostics


def parse_faults(specs: list[str]) -> list[tuple[str, float, str | None]]:
    """``KIND@TIME`` / ``KIND:TARGET@TIME`` options -> (kind, time_s, target); bad ones are InputErrors."""
    from fogwind.machine.faults import parse_fault

    out = []
    for spec in specs:
        try:
            out.append(parse_fault(spec))
        except Exception as exc:  # the machine's Refusal: one line naming the option
            raise InputError(f"--fault {spec!r}: {exc}") from None
    return out


def execute(checked: CheckedProgram, session: Session, resume: ResumePoint | None = None) -> tuple[RunResult, Any]:
    """Run ``checked`` as ``session`` says; returns the result and the backend used."""
    recorder = None
    hardware = is_opcua(session.backend)
    if hardware and session.faults:
        raise InputError("--fault KIND@TIME needs the twin backend (on a controller, write a fault command "
                         "in the program)")
    own_link = hardware and session.controller is None
    # reached, its model checked, before a run folder exists
    controller = (_connect(session) if own_link else session.controller) if hardware else None
    if session.backend == "twin" or hardware:
        from fogwind.machine.events import ListSink
        from fogwind.program.run_folder import RunRecorder

        if session.out is not None and resume is not None:
            recorder = RunRecorder.resume(session.out, checked, checkpoint_t_s=resume.t_s, label=resume.label,
                                          seq=resume.seq, faults=session.faults)
        elif session.out is not None:
            recorder = RunRecorder(session.out, checked, parameters={"backend": session.backend, "mode": session.mode,
                                   "faults": [list(f) for f in session.faults],
                                   **({"machine_file": session.machine_file} if session.machine_file else {}),
                                   **({"order": session.order} if session.order else {})},
                                   spec=session.spec)
        signal_sinks = ([recorder.signals] if recorder else []) + session.signal_sinks

        def signals(block: dict) -> None:
            for sink in signal_sinks:
                sink(block)

        placed = _placed(checked, resume.spec if resume is not None else session.spec)
        if hardware:
            backend = controller
            backend.sink, backend.signal_sink, backend.placed = recorder or ListSink(), signals if signal_sinks else None, placed
            backend.hold_wanted = session.control.hold_wanted   # a pause or abort holds a running wind
            try:
                backend.start(resume.snapshot if resume is not None else None)
                if recorder:
                    recorder.link = backend
                    recorder.states = backend.unit_states()
            except (MachineRefusal, MachineFault) as exc:   # PowerOn or Restore refused, or a fault: not started
                if own_link:
                    backend.close()
                return _not_started(checked, resume, recorder, exc), backend
            except BaseException:
                if own_link:
                    backend.close()
                if recorder:
                    recorder.close(RunResult("aborted", resume.seq + 1 if resume else 0, len(checked.steps)))
                raise
        else:
            from fogwind.machine.twin import Twin
            from fogwind.program.machine_link import MachineLink

            machine_file = resume.machine_file if resume is not None else session.machine_file
            twin = Twin(_machine_params(machine_file), sink=recorder or ListSink(),
                        signal_sink=signals if signal_sinks else None, seed=session.seed,
                        **({"block_s": session.block_s} if session.block_s else {}))
            twin.safe_point = _safe_point(session)
            backend = MachineLink(twin, power_on=resume is None, placed=placed)
            if resume is not None:
                twin.restore(resume.snapshot)
                backend.restore_parameters(resume.snapshot)
            if recorder:
                recorder.link = backend
                recorder.states = {u: st["state"] for u, st in twin.status()["units"].items()}
            for kind, at, target in session.faults:
                twin.inject_fault(kind, at, target)
    else:
        from fogwind.program.backends import open_backend

        if session.faults:
            raise InputError("--fault needs the twin backend")
        backend = open_backend(session.backend)
    sinks = ([recorder.program_event] if recorder else []) + session.sinks

    def emit(event: dict) -> None:
        for sink in sinks:
            sink(event)

    interp = Interpreter(checked, backend, mode=session.mode, operator=session.operator, events=emit,
                         run_to=session.run_to, control=session.control,
                         start_at=resume.seq + 1 if resume else 0)
    if hasattr(backend, "on_hold"):
        backend.on_hold = interp.hold_point
    if session.on_backend is not None:
        session.on_backend(backend)
    result = None
    try:
        result = interp.run()
    finally:
        if recorder:
            recorder.close(result or RunResult("aborted", 0, len(checked.steps)))
        if own_link:
            backend.close()
    return result, backend


def _not_started(checked: CheckedProgram, resume: ResumePoint | None, recorder: Any, exc: Exception) -> RunResult:
    """The result of a run whose start (``PowerOn``, or ``Restore`` of a resumed run) was refused
    (outcome refused) or faulted (fault), at the command it would have begun with. A resumed
    run's folder keeps its previous outcome and message (it can still be resumed), the reason
    added; a fresh one records this outcome."""
    from fogwind.program.nodes import Diagnostic, Pos

    start = resume.seq + 1 if resume is not None else 0
    pos = checked.steps[min(start, len(checked.steps) - 1)].pos if checked.steps else Pos(str(checked.path), 1, 1)
    verb = "resume" if resume is not None else "start"
    result = RunResult("fault" if isinstance(exc, MachineFault) else "refused", start, len(checked.steps),
                       [Diagnostic(pos, f"the run could not {verb}: {exc}")], stopped_at=start)
    if recorder is not None and resume is not None:
        before = recorder.previous_outcome
        recorder.writer.close(before["status"], f"{before.get('message') or ''}; resume refused: {exc}".lstrip("; "),
                              completed=start, total=len(checked.steps), last_checkpoint=resume.seq)
    elif recorder is not None:
        recorder.close(result)
    return result


def _connect(session: Session) -> Any:
    """The hardware backend on the controller ``session.backend`` names (``opcua://HOST:PORT``):
    connected and its information model checked; nothing has moved (``start`` does)."""
    from fogwind.opcua.client import open_controller

    return open_controller(session.backend, session.security)


def _safe_point(session: Session) -> Callable[[], bool]:
    """The twin's hold hook: the session's own (always called), or a pause or abort request."""
    control, extra = session.control, session.safe_point
    if extra is None:
        return control.hold_wanted
    return lambda: bool(extra()) or control.hold_wanted()


def outcome_payload(result: RunResult, backend: Any, folder: Path | None, resumed_from: str | None = None) -> dict:
    """What a run reports (``fogwind wind --json``, a server job's result): the result, the
    machine time, the run folder (and the one it resumed), and for a run folder its summary
    and report (written here: :func:`~fogwind.program.wind_report.finish_run_folder`): the
    paying unit's tension by layer, breaks, faults, the wound coil, its splices and its verdict
    (:mod:`fogwind.program.verdict`)."""
    payload = {**result.to_json(), "machine_time_s": float(backend.now()), "run": str(folder) if folder else None,
               "resumed_from": resumed_from, "tension_by_layer": None, "breaks": None, "faults": None, "coil": None,
               "splices": None, "verdict": None, "report": None}
    if folder:
        from fogwind.runlog.layer_stats import paying_rows
        from fogwind.program.wind_report import finish_run_folder

        summary, report_path = finish_run_folder(folder)
        payload["tension_by_layer"] = [{k: r[k] for k in ("layer", "unit", "mean_g", "std_g", "avg_std_g", "min_g",
                                                          "max_g", "set_point_g")} for r in paying_rows(summary)]
        payload["breaks"], payload["coil"] = summary["breaks"], summary["coil"]
        payload["faults"] = summary["faults"]
        payload["splices"], payload["verdict"] = summary["splices"], summary["verdict"]
        payload["report"] = str(report_path)
    return payload


def _placed(checked: CheckedProgram, spec: dict | None):
    """The placement's turns for the program's layers (None: wind the program's own turns)."""
    from fogwind.program.wound_coil import placed_turns

    layers = [{"index": int(s.params["index"]), "unit": str(s.params["unit"]), "turns": int(s.params["turns"])}
              for s in checked.steps if s.name == "layer"]
    return placed_turns(spec, layers) if layers else None


def resume_point(run: Path) -> ResumePoint:
    """The last completed checkpoint of a run folder (a faulted or killed run), to go on from."""
    from fogwind.runlog import RunReader, is_run_folder

    if not is_run_folder(run):
        raise InputError(f"--resume {run}: not a run folder (no run.json)")
    reader = RunReader(run)
    outcome = reader.meta.get("outcome") or {}
    if outcome.get("status") == "completed":
        raise InputError(f"--resume {run}: the run completed; there is nothing to resume")
    program = reader.meta.get("program") or {}
    checkpoints = [e for e in reader.events() if e.get("kind") == "program.checkpoint" and e.get("snapshot")]
    if not checkpoints:
        raise InputError(f"--resume {run}: the run reached no checkpoint; start it again")
    last = checkpoints[-1]
    return ResumePoint(str(run), program.get("path", "<program>"), program.get("text", ""), int(last["seq"]),
                       str(last["label"]), last["snapshot"], float(last["snapshot"].get("time_s", last["t_s"])),
                       reader.meta.get("spec"), (reader.parameters or {}).get("machine_file"),
                       (reader.parameters or {}).get("order"))

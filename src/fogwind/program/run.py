"""Running a checked program on a machine: the session behind ``fogwind wind``.

:func:`execute` builds the backend (the twin, writing a run folder, or the call
recorder), schedules ``--fault KIND@TIME`` faults, runs the interpreter and closes
the run folder with the outcome. :func:`resume_point` reads a run folder back: the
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
    if session.backend == "twin":
        from fogwind.machine.events import ListSink
        from fogwind.machine.twin import Twin
        from fogwind.program.machine_link import MachineLink
        from fogwind.program.run_folder import RunRecorder

        if session.out is not None and resume is not None:
            recorder = RunRecorder.resume(session.out, checked, checkpoint_t_s=resume.t_s, label=resume.label,
                                          seq=resume.seq, faults=session.faults)
        elif session.out is not None:
            recorder = RunRecorder(session.out, checked, parameters={"backend": "twin", "mode": session.mode,
                                   "faults": [list(f) for f in session.faults]}, spec=session.spec)
        signal_sinks = ([recorder.signals] if recorder else []) + session.signal_sinks

        def signals(block: dict) -> None:
            for sink in signal_sinks:
                sink(block)

        twin = Twin(sink=recorder or ListSink(), signal_sink=signals if signal_sinks else None, seed=session.seed)
        backend = MachineLink(twin, power_on=resume is None,
                              placed=_placed(checked, resume.spec if resume is not None else session.spec))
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
    result = None
    try:
        result = interp.run()
    finally:
        if recorder:
            recorder.close(result or RunResult("aborted", 0, len(checked.steps)))
    return result, backend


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
                       reader.meta.get("spec"))

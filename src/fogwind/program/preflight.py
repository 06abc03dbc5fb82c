"""Everything ``fogwind check`` and ``fogwind wind`` do before any motion.

Choose the machine (:func:`choose_backend`: the twin by default, the call recorder, or a
controller at ``opcua://HOST:PORT``), read a ``--machine`` file (:func:`machine_file`),
check the program statically against what is known of that machine (:func:`machine_of`)
and dry-run it (:func:`dry_run_on`). :func:`check_program_file` is ``fogwind check``;
:func:`prepare_wind` is everything ``fogwind wind`` does before it runs the program (options
refused in the order a user meets them, the run folder claimed, the check, the dry run).

A program with errors (or a dry run with refusals) is :class:`ProgramErrors`: every
diagnostic, and the ``--json`` payload that reports them; the CLI prints them and exits 2.
"""

from __future__ import annotations

import json
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Callable, Iterator, Optional

from fogwind.errors import InputError


class ProgramErrors(Exception):
    """The program (or its dry run) has errors: each ``file:line:col: message`` diagnostic,
    the ``--json`` payload reporting them, and ``note`` (how many more were found) or None."""

    def __init__(self, diagnostics: list, payload: dict, note: str | None = None):
        super().__init__(f"{len(diagnostics)} program errors")
        self.diagnostics, self.payload, self.note = list(diagnostics), payload, note


def _refuse_if_any(diagnostics, payload: dict, note: str | None = None) -> None:
    if diagnostics:
        raise ProgramErrors(diagnostics, payload, note)


def refuse_if_empty(checked: Any, label: str) -> None:
    """A program without a single command (empty, comments only, /dev/null) is refused: there
    is nothing to check or wind, and "ok, 0 commands" would read as a good program."""
    if checked.ok and not checked.steps:
        raise InputError(f"{label}: no command in the program (empty or comments only): nothing to check or wind")


def is_machine(backend: Optional[str]) -> bool:
    """The twin or a controller (``opcua://HOST:PORT``, the shipped machine behind it): a run folder is written."""
    from fogwind.opcua.endpoint import is_opcua

    return backend == "twin" or is_opcua(backend)


def choose_backend(requested: Optional[str]) -> Optional[str]:
    """The backend to run on: ``requested`` (a name of :data:`~fogwind.program.backends.BACKENDS`
    or ``opcua://HOST:PORT``, normalised) or by default the twin (None when it is not in this build)."""
    from fogwind.program.backends import BACKENDS, twin_available

    if requested is None:
        return "twin" if twin_available() else None
    from fogwind.opcua.endpoint import is_opcua, parse_endpoint

    if is_opcua(requested):
        return str(parse_endpoint(requested))
    if requested not in BACKENDS:
        raise InputError(f"--backend {requested!r}: choose one of {', '.join(BACKENDS)} or opcua://HOST:PORT")
    return requested


def machine_file(path: Optional[Path], backend: Optional[str], security: Optional[Path] = None) -> Optional[dict]:
    """The machine file the check and the dry run use: the ``--machine`` file's record (validated),
    or None (the shipped one); a controller's own (read from it, and agreeing with ``--machine``;
    ``security``: the ``--opcua-security`` folder for a secured controller)."""
    from fogwind.machine.params import machine_file_record
    from fogwind.opcua.endpoint import is_opcua

    if is_opcua(backend):
        from fogwind.opcua.configuration import read_configuration

        return read_configuration(backend, machine_file_record(path) if path is not None else None, security)
    if path is None:
        return None
    if backend != "twin":
        raise InputError(f"--machine {path}: only the twin runs a machine file (--backend twin), or a controller "
                         "checks it against its own (--backend opcua://...)")
    return machine_file_record(path)


def machine_of(backend: Optional[str], machine_file: Optional[dict] = None):
    """What the static check knows of the machine that will run the program: the shipped
    machine (or ``machine_file``'s) for the twin, nothing for the call recorder (it is no machine)."""
    from fogwind.program.checker import SHIPPED

    if not is_machine(backend):
        return None
    if machine_file is None:
        return SHIPPED
    from fogwind.machine.envelope import machine_envelope
    from fogwind.machine.params import machine_params_of

    return machine_envelope(machine_params_of(machine_file))


def dry_run_on(checked, backend: str, machine_file: Optional[dict] = None) -> list:
    """Run the checked program on a fresh backend in dry-run mode; the refusals found."""
    from fogwind.program.run import dry_run

    # a controller dry-runs on the twin with the controller's machine configuration (machine_file)
    return dry_run(checked, "twin" if is_machine(backend) else backend, machine_file)


@dataclass(frozen=True)
class CheckReport:
    """A program that checked: the ``--json`` payload and the dry run's backend (None: skipped)."""

    payload: dict
    dry_run: Optional[str]


def security_for(backend: Optional[str], opcua_security: Optional[Path]) -> Optional[Path]:
    """``--opcua-security``'s folder, refused (one line) unless the backend is a controller."""
    if opcua_security is not None and (backend is None or not backend.startswith("opcua://")):
        raise InputError("--opcua-security: only with --backend opcua://USER@HOST:PORT")
    return opcua_security


def check_program_file(program: Path, backend: Optional[str] = None, machine: Optional[Path] = None,
                       no_dry_run: bool = False, opcua_security: Optional[Path] = None) -> CheckReport:
    """``fogwind check``: the static check of ``program`` (on what is known of the machine it
    will run on: a controller's own machine configuration, read with ``opcua_security`` when it
    is secured), then a dry run on ``backend`` (default the twin) unless ``no_dry_run``.
    Errors: :class:`ProgramErrors`."""
    from fogwind.program.checker import check_program

    name = None if no_dry_run and backend is None else choose_backend(backend)
    record = machine_file(machine, name or choose_backend(None), security_for(name, opcua_security))
    checked = check_program(program, machine=machine_of(name or choose_backend(None), record))
    refuse_if_empty(checked, str(program))
    if checked.ok:   # the coil spec the header names must be there, found as `fogwind wind` finds it
        from fogwind.program.wound_coil import spec_from_program

        spec_from_program(checked.files[checked.path].lines, Path(program))
    payload = {"program": str(program), "ok": checked.ok, "steps": len(checked.steps), "dry_run": None,
               "errors": [d.to_json() for d in checked.diagnostics], "more_errors": checked.more_errors}
    _refuse_if_any(checked.diagnostics, payload, checked.more_errors_note())
    name = None if no_dry_run else name
    refusals = dry_run_on(checked, name, record) if name else []
    payload.update(dry_run=name or "skipped", ok=not refusals, errors=[d.to_json() for d in refusals])
    _refuse_if_any(refusals, payload)
    return CheckReport(payload, name)


@dataclass
class WindJob:
    """A program ready to wind: checked and dry-run on ``backend``, its run folder claimed.

    ``finished``: set instead when ``--resume`` only had to write a completed run's missing
    summary and report (:func:`finish_if_only_reports_missing`); nothing is left to wind.
    """

    backend: str
    label: str
    checked: Any = None
    point: Any = None
    folder: Optional[Path] = None
    run_to: Any = None
    faults: list = field(default_factory=list)
    spec: Optional[dict] = None
    machine_file: Optional[dict] = None
    security: Optional[Path] = None
    resumed_from: Optional[str] = None   # the --resume run folder
    finished: Optional[dict] = None

    @property
    def base(self) -> dict:
        """The keys every ``--json`` payload of the wind starts with."""
        return {"program": self.label, "backend": self.backend}


def prepare_wind(program: Optional[Path], *, backend: Optional[str] = None, machine: Optional[Path] = None,
                 run_to: Optional[str] = None, fault: list[str] = (), out: Optional[Path] = None,
                 spec: Optional[Path] = None, resume: Optional[Path] = None, events: Optional[Path] = None,
                 no_dry_run: bool = False, opcua_security: Optional[Path] = None) -> WindJob:
    """Everything ``fogwind wind`` does before the first command: the options checked, the
    run folder (``out``, default ``runs/NAME-UTC``) claimed for a machine backend, the program
    (or ``resume``'s stored one) checked, ``run_to`` and ``fault`` parsed, the coil ``spec``
    read, the dry run. Bad options: :class:`~fogwind.errors.InputError`; program errors:
    :class:`ProgramErrors`."""
    from fogwind.outputs import file_target, folder_target
    from fogwind.program.checker import check_program
    from fogwind.program.interpreter import RunTo
    from fogwind.program.run import parse_faults, resume_point

    name = choose_backend(backend)
    security_for(name, opcua_security)
    if name is None:
        raise InputError("wind: the machine twin is not in this build; use --backend record")
    if (program is None) == (resume is None):
        raise InputError("wind: give a PROGRAM, or --resume RUN (not both)")
    if resume is not None and out is not None:
        raise InputError("wind --resume: the run goes on in its own folder; --out is not used with it")
    if resume is not None and machine is not None:
        raise InputError(f"--machine {machine}: not with --resume (the run goes on with the machine file it "
                         "started on, kept in its run.json)")
    record = machine_file(machine, name, opcua_security)
    target = RunTo.parse(run_to) if run_to else None
    if events is not None:
        file_target(events, "--events")
    if resume is not None:
        finished = finish_if_only_reports_missing(resume)
        if finished is not None:
            return WindJob(name, str(resume), finished=finished)
    point = resume_point(resume) if resume else None
    label = str(program) if program else point.program_path
    folder = None
    if is_machine(name):   # checked before the check and the dry run, not after them
        folder = resume or out or Path("runs") / f"{Path(label).stem}-{datetime.now(timezone.utc):%Y%m%dT%H%M%SZ}"
        if resume is None:
            folder_target(folder, "--out", new=True)
    checked = point.checked() if point else check_program(program, machine=machine_of(name, record))
    refuse_if_empty(checked, label)
    job = WindJob(name, label, checked, point, folder, target, machine_file=record, security=opcua_security,
                  resumed_from=str(resume) if resume else None)
    _refuse_if_any(checked.diagnostics, {**job.base, "outcome": "invalid",
                                         "errors": [d.to_json() for d in checked.diagnostics],
                                         "more_errors": checked.more_errors}, checked.more_errors_note())
    if target is not None:
        problem = target.refusal(checked, point.seq if point else -1)
        if problem:
            raise InputError(f"--run-to {run_to}: {problem}")
    job.faults = parse_faults(list(fault)) if fault else []
    if point is None and is_machine(name):
        from fogwind.program.wound_coil import spec_from_program, spec_record

        spec_path = spec or spec_from_program(checked.files[checked.path].lines, Path(label))
        job.spec = spec_record(spec_path) if spec_path else None
    elif spec is not None:
        raise InputError("wind --spec: not with --resume (the run folder keeps its spec) or --backend record")
    if not no_dry_run and point is None:
        refusals = dry_run_on(checked, name, record)
        _refuse_if_any(refusals, {**job.base, "outcome": "invalid", "errors": [d.to_json() for d in refusals]})
    return job


def finish_if_only_reports_missing(folder: Path) -> Optional[dict]:
    """A run that completed but was killed before its summary and report: write them.

    Returns the ``--json`` payload when that was all ``--resume`` had to do (the run has
    nothing left to wind), else None.
    """
    from fogwind.program.wind_report import REPORT_FILE, finish_run_folder
    from fogwind.runlog import RunReader, is_run_folder

    if not is_run_folder(folder):
        return None
    outcome = RunReader(folder).meta.get("outcome") or {}
    if outcome.get("status") != "completed":
        return None
    if (folder / "summary.json").is_file() and (folder / REPORT_FILE).is_file():
        return None   # complete: resume_point says there is nothing to resume
    summary, report_path = finish_run_folder(folder)
    return {"run": str(folder), "outcome": "completed", "finished": True, "report": str(report_path),
            "breaks": summary["breaks"], "faults": summary["faults"], "splices": summary["splices"],
            "verdict": summary["verdict"]}


@contextmanager
def event_log(path: Optional[Path]) -> Iterator[Optional[Callable[[dict], None]]]:
    """A sink appending each program event as one JSON line to ``path`` (flushed per event),
    or None without a path; the file is closed on exit."""
    if path is None:
        yield None
        return
    with open(path, "a", encoding="utf-8") as log:
        def sink(event: dict) -> None:
            log.write(json.dumps(event) + "\n")
            log.flush()

        yield sink

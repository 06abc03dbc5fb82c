"""Jobs: programs uploaded to the server, their checks, and what became of their runs.

A job is one program (stored as ``programs/NAME`` in the server's state folder, with the
coil spec its ``# coil spec:`` header names beside it when one was uploaded) and, once
started, one run. Its check is ``fogwind check``'s: the whole program statically, then a
dry run on the twin (:func:`fogwind.program.run.dry_run`); every problem is a
``file:line:col`` diagnostic. States: ``uploaded`` -> ``checked`` or ``invalid`` ->
``queued`` -> ``running`` (``paused`` while the operator is asked) -> ``done`` (and again
``queued`` when it is started again: a new run).
A job made from a killed or faulted run goes on in that run's folder from its last
checkpoint (:func:`fogwind.program.run.resume_point`), like ``fogwind wind --resume``.
"""

from __future__ import annotations

import re
import secrets
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from fogwind.errors import FogwindError, InputError

NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,79}$")
MAX_PROGRAM_BYTES = 1 << 20
#: the factory's order for a job (given by the MES, ``fogwind serve --opcua-mes-write``), recorded
#: in its run folder's ``run.json`` as ``parameters.order``
ORDER_FIELDS = ("order_number", "operator_note")


def program_name(name: str, field_name: str = "name", suffix: str = ".wind") -> str:
    """A program (or spec) file name as stored: letters, digits, ``_ . -``, ending in ``suffix``."""
    if not NAME_RE.match(name) or ".." in name:
        raise InputError(f"{field_name}: {name!r}: use letters, digits, '_', '.', '-' (at most 80, no path)")
    return name if name.endswith(suffix) else name + suffix


@dataclass
class Job:
    """One program and its run (see module docstring)."""

    id: str
    name: str
    path: Path
    text: str
    state: str = "uploaded"
    check: dict | None = None          # {"ok", "stage": static|dry_run, "steps", "errors": [...]}
    checked: Any = None                # the CheckedProgram once checked ok
    spec: dict | None = None           # the coil spec record for run.json
    mode: str = "automatic"
    run_to: str | None = None
    resume: Any = None                 # a ResumePoint: go on in that run's folder
    run: str | None = None             # the run folder's name (under runs/)
    result: dict | None = None         # the run's outcome payload (as fogwind wind --json)
    error: str | None = None           # why the job could not run (a bad spec file, ...)
    order: dict | None = None          # the factory's order (ORDER_FIELDS) its run took, or None
    started_by: str | None = None      # the console login's role that started its run (the coil record's operator)
    created_utc: str = field(default_factory=lambda: datetime.now(timezone.utc).isoformat(timespec="seconds"))

    def to_json(self, with_text: bool = False) -> dict:
        out = {"id": self.id, "name": self.name, "state": self.state, "check": self.check, "mode": self.mode,
               "run_to": self.run_to, "run": self.run, "resume_of": self.resume.run if self.resume else None,
               "outcome": (self.result or {}).get("outcome"), "error": self.error, "created_utc": self.created_utc,
               "order": self.order}
        if with_text:
            out["text"] = self.text
            out["layers"] = self.layers()
            out["result"] = self.result
        return out

    def layers(self) -> list[dict]:
        """The program's layers for the cross-section: ``{"seq", "index", "unit", "turns",
        "radius_mm", "x_first_mm", "pitch_mm", "direction"}`` (x of the first turn's centre from
        the spool's mid-plane; None when the layer starts where x is)."""
        from fogwind import units

        if self.checked is None:
            return []
        out = []
        for s in self.checked.steps:
            if s.name != "layer":
                continue
            p = s.params
            out.append({"seq": s.seq, "index": int(p["index"]), "unit": p["unit"], "turns": int(p["turns"]),
                        "radius_mm": units.m_to_mm(p["radius"]),
                        "x_first_mm": None if p.get("x_start") is None else units.m_to_mm(p["x_start"]),
                        "pitch_mm": units.m_to_mm(p["pitch"] or 0.0), "direction": int(p["direction"])})
        return out


def new_job_id() -> str:
    """A fresh job id (8 hex digits)."""
    return secrets.token_hex(4)


def store_program(folder: Path, name: str, text: str, spec_name: str | None = None,
                  spec_text: str | None = None) -> Path:
    """Write an uploaded program (and its coil spec) into ``folder``; returns the program's path."""
    from fogwind.outputs import write_text

    folder.mkdir(parents=True, exist_ok=True)
    path = folder / program_name(name)
    write_text(path, text)
    if spec_text is not None:
        write_text(folder / program_name(spec_name or "spec", "spec_name", ".toml"), spec_text)
    return path


def check_job(job: Job, machine_file: dict | None = None) -> dict:
    """Check ``job``'s program as ``fogwind check`` does (static, then the dry run on the twin, with
    ``machine_file``'s machine: a controller's configuration; None: the shipped machine); sets its
    check, state, checked program and coil spec record; returns the check."""
    from fogwind.program.checker import SHIPPED, check_text
    from fogwind.program.run import dry_run
    from fogwind.program.wound_coil import spec_from_program, spec_record

    machine = SHIPPED
    if machine_file is not None:
        from fogwind.machine.envelope import machine_envelope
        from fogwind.machine.params import machine_params_of

        machine = machine_envelope(machine_params_of(machine_file))
    checked = check_text(job.text, str(job.path.name), machine=machine)
    check = {"ok": checked.ok, "stage": "static", "steps": len(checked.steps),
             "errors": [d.to_json() for d in checked.diagnostics], "more_errors": checked.more_errors}
    spec = None
    if checked.ok and job.resume is None:
        try:
            spec_path = spec_from_program(checked.files[checked.path].lines, job.path, beside_only=True)
            spec = spec_record(spec_path) if spec_path else None
        except FogwindError as exc:
            check.update(ok=False, errors=[{"file": job.path.name, "line": 1, "col": 1, "message": str(exc)}])
    if check["ok"]:
        refusals = dry_run(checked, "twin", machine_file)
        check.update(stage="dry_run", ok=not refusals, errors=[d.to_json() for d in refusals])
    job.check, job.spec = check, spec
    job.checked = checked if check["ok"] else None
    job.state = "checked" if check["ok"] else "invalid"
    return check

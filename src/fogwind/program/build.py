"""A checked program from a coil spec or a wind plan file (``fogwind program``).

:func:`build_program` reads a coil spec (``.toml``) or a wind plan (``.json`` from
``fogwind coil plan --json``), chooses the winding parameters on the shipped machine
(:func:`fogwind.program.compile.choose_parameters`: options refused outside the program
commands' ranges, a speed above the machine's limit refused), compiles the program
(:func:`~fogwind.program.compile.compile_plan`), checks it, and writes it only if it checks.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from fogwind.errors import InputError


@dataclass(frozen=True)
class BuiltProgram:
    """A compiled program: its text, the plan's layer and swap counts, and its check
    (:class:`~fogwind.program.checker.CheckedProgram`; written to ``out`` only when it is ok)."""

    text: str
    layers: int
    swaps: int
    checked: Any
    out: Path | None


def load_plan(path: Path, pattern: str | None = None):
    """(plan, coil spec or None, title) from a coil spec TOML or a plan JSON; ``pattern``
    overrides a spec's pattern (a plan has none to override)."""
    try:
        from fogwind.coil.plan import WindPlan, build_plan
        from fogwind.coil.spec import load_spec
    except ImportError:
        raise InputError("program: the coil planner (fogwind.coil) is not in this build") from None
    if path.suffix == ".json":
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError:
            raise InputError(f"{path}: file not found") from None
        except json.JSONDecodeError as exc:
            raise InputError(f"{path}:{exc.lineno}:{exc.colno}: JSON syntax error: {exc.msg}") from None
        if pattern:
            raise InputError("program: --pattern needs a coil spec (.toml), not a plan")
        return WindPlan.from_json(data, str(path)), None, path.stem
    spec = load_spec(path)
    if pattern:
        spec = spec.with_pattern(pattern)
    return build_plan(spec), spec, getattr(spec, "name", path.stem)


def shipped_envelope():
    """The shipped machine's envelope, or None when the machine package is not in this build."""
    try:
        from fogwind.machine.envelope import machine_envelope
    except ImportError:
        return None
    return machine_envelope()


def spec_line_path(spec: Path, out: Path | None) -> str:
    """The ``# coil spec:`` path of a program written to ``out``: relative to the program's
    folder (how :func:`~fogwind.program.wound_coil.spec_from_program` reads it back), or as
    given when the program is not written to a file."""
    import os

    if out is None:
        return str(spec)
    try:
        return Path(os.path.relpath(Path(spec).resolve(), Path(out).resolve().parent)).as_posix()
    except ValueError:   # another drive: no relative path
        return str(Path(spec).resolve())


def build_program(source: Path, out: Path | None = None, *, pattern: str | None = None,
                  speed_dps: float | None = None, slow_speed_dps: float | None = None,
                  tension_g: float | None = None) -> BuiltProgram:
    """Compile the coil spec or plan file ``source`` into a program and check it; write it to
    ``out`` (when given, refused before any work if it cannot be written) if it checks.

    ``speed_dps`` [deg/s], ``slow_speed_dps`` [deg/s] and ``tension_g`` [gram-force] override
    the defaults (90 dps or the coil's limit, 60 dps, the spec's tension), each refused outside
    the range of the program command it becomes (one line naming the option)."""
    from fogwind.outputs import file_target, write_text
    from fogwind.program.checker import check_text
    from fogwind.program.command_ranges import check_in_range
    from fogwind.program.compile import choose_parameters, compile_plan, spool_of

    for option, value, command in (("--speed", speed_dps, "speed"), ("--slow-speed", slow_speed_dps, "slow_speed"),
                                   ("--tension", tension_g, "set_tension")):
        check_in_range(option, value, command)
    if out is not None:
        file_target(out, "--out")
    plan, coil_spec, title = load_plan(source, pattern)
    params, limit = choose_parameters(plan, coil_spec, shipped_envelope(), speed_dps=speed_dps,
                                      slow_speed_dps=slow_speed_dps, tension_g=tension_g)
    text = compile_plan(plan, params, title=title, source=str(source),
                        spec_path=spec_line_path(source, out) if coil_spec is not None else "",
                        spool=spool_of(plan, coil_spec),
                        speed_limit=limit)
    checked = check_text(text, str(out or "<compiled>"))
    if checked.ok and out is not None:
        write_text(out, text, "--out")
    swaps = sum(1 for a, b in zip(plan.layers, plan.layers[1:]) if a.half != b.half)
    return BuiltProgram(text, len(plan.layers), swaps, checked, out)

"""The coil a run wound: placement defects and the final cross-section.

A run folder knows which layers were wound (from its events: a ``layer`` command
that the next command followed, on the run's continuous timeline) and, when the
wind was given its coil spec, the spec itself (``run.json`` ``spec``: path and TOML
text, so the folder alone suffices). From these, :func:`coil_report` winds the
placement model (:mod:`fogwind.coil.placement`, the spec's pitch strategy, fiber
diameter profile and seed) over exactly those layers of the spec's plan and draws the
cross-section of the wound coil with its defects (:mod:`fogwind.coil.render`).

The twin does not model where each turn lands; the placement model does, from the
same plan the program was compiled from. A program whose layers (index, unit,
turns) differ from the spec's plan gets no placement: the report says why.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path
from typing import Any, Iterable

SPEC_COMMENT = re.compile(r"^#\s*coil spec:\s*(\S.*?)\s*$")
CROSS_SECTION_FILE = "cross_section.png"
MAX_DEFECTS_LISTED = 200


def spec_record(path: str | Path) -> dict:
    """What run.json keeps of a coil spec: its path and TOML text (read errors are InputErrors)."""
    from fogwind.coil.spec import load_spec
    from fogwind.errors import InputError

    path = Path(path)
    load_spec(path)  # refuse a bad spec before anything moves
    try:
        return {"path": str(path), "toml": path.read_text(encoding="utf-8")}
    except OSError as exc:
        raise InputError(f"{path}: cannot read the coil spec ({exc.strerror})") from None


def spec_from_program(lines: Iterable[str], program: Path) -> Path | None:
    """The ``# coil spec: PATH`` line of a compiled program's header, resolved (None if absent or missing).

    PATH is tried as written (relative to the working directory) and beside the program.
    """
    for line in lines:
        if line.strip() and not line.lstrip().startswith("#"):
            break
        m = SPEC_COMMENT.match(line.strip())
        if m:
            raw = Path(m.group(1))
            for cand in (raw, program.parent / raw.name):
                if cand.is_file():
                    return cand
            return None
    return None


def wound_layers(events: Iterable[dict]) -> list[int]:
    """Indices of the layers a run completed, in order, from its continuous event timeline.

    A ``layer`` command is complete once the interpreter moved on (the next command,
    a checkpoint, or the end of a completed run); a fault, refusal or abort at it, or
    the end of the log (a killed run) leaves it incomplete.
    """
    done: list[int] = []
    pending: int | None = None
    for e in events:
        kind = e.get("kind", "")
        if kind in ("program.fault", "program.refused", "program.abort"):
            pending = None
        elif kind in ("program.command", "program.checkpoint") or (
                kind == "program.run_end" and e.get("outcome") == "completed"):
            if pending is not None:
                done.append(pending)
                pending = None
            if kind == "program.command" and e.get("command") == "layer":
                pending = int(e["params"]["index"])
    return done


def _spec_of(record: dict):
    from fogwind.coil.spec import spec_from_dict

    return spec_from_dict(tomllib.loads(record["toml"]), record.get("path", "run.json spec"))


def program_layers(events: Iterable[dict]) -> dict[int, dict]:
    """Layer index -> the SI parameters of its ``layer`` command (the last one given)."""
    return {int(e["params"]["index"]): e["params"] for e in events
            if e.get("kind") == "program.command" and e.get("command") == "layer"}


def coil_report(spec: dict | None, events: list[dict], folder: str | Path | None = None) -> dict[str, Any]:
    """Placement defects of the wound layers and (with ``folder``) the cross-section PNG.

    Returns ``{"spec", "strategy", "layers_wound", "turns", "plan_turns",
    "defects_total", "defects_by_kind", "defects", "max_neighbour_overlap_um",
    "cross_section", "note"}``; without a spec only ``note`` says why nothing is there.
    """
    from dataclasses import replace

    empty = {"spec": None, "strategy": None, "layers_wound": wound_layers(events), "turns": None,
             "plan_turns": None, "defects_total": None, "defects_by_kind": None, "defects": None,
             "max_neighbour_overlap_um": None, "cross_section": None, "note": None}
    if not spec:
        return {**empty, "note": "no coil spec given (fogwind wind --spec SPEC): no placement model"}
    from fogwind.coil.placement import wind
    from fogwind.coil.plan import build_plan

    coil = _spec_of(spec)
    plan = build_plan(coil)
    wound = set(empty["layers_wound"])
    given = program_layers(events)
    by_index = {seg.index: seg for seg in plan.layers}
    for index, p in given.items():
        seg = by_index.get(index)
        if seg is None or seg.half != p["unit"] or seg.turns != int(p["turns"]):
            return {**empty, "spec": spec.get("path"),
                    "note": f"layer {index} of the program does not match the spec's plan "
                            f"(unit, turns): no placement model"}
    layers = [seg for seg in plan.layers if seg.index in wound]
    out = {**empty, "spec": spec.get("path"), "strategy": coil.placement.strategy}
    if not layers:
        from fogwind.coil.placement import DEFECT_KINDS

        return {**out, "turns": 0, "plan_turns": 0, "defects_total": 0, "defects": [],
                "defects_by_kind": {k: 0 for k in DEFECT_KINDS}, "note": "no layer was completed"}
    wound_plan = replace(plan, layers=layers)
    result = wind(coil, wound_plan, strategy=coil.placement.strategy)
    data = result.to_json(max_defects=MAX_DEFECTS_LISTED)
    out.update(turns=data["turns"], plan_turns=data["plan_turns"], defects_total=data["defects_total"],
               defects_by_kind=data["defects_by_kind"], defects=data["defects"],
               max_neighbour_overlap_um=data["max_neighbour_overlap_um"])
    if folder is not None:
        from fogwind.coil.render import render_cross_section

        render_cross_section(coil, wound_plan, [Path(folder) / CROSS_SECTION_FILE], colour="defects",
                             placement=result)
        out["cross_section"] = CROSS_SECTION_FILE
    return out

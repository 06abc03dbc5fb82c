"""The coil a run wound: its placement, defects, fiber and cross-section, from the run folder alone.

The one place that answers "what is on the mandrel after this run", for ``fogwind
wind`` (its ``summary.json``, report and ``coil`` JSON key) and ``fogwind report RUN``
(its ``cross_section`` JSON key and page): both call :func:`of_run_folder` and get
the same dict.

A run folder knows which layers were wound (from its events, on the run's continuous
timeline: a ``layer`` command that the interpreter moved on from) and, when the wind
was given its coil spec, the spec itself (``run.json`` ``spec``: ``{"path", "toml"}``
as :func:`spec_record` writes it, or the spec's TOML tables as a JSON object). From
these, :func:`wound_coil` winds the placement model (:mod:`fogwind.coil.placement`:
the spec's pitch strategy, fiber diameter profile and seed) over exactly the completed
layers of the spec's plan and draws them, defects marked (:mod:`fogwind.coil.render`),
and accounts for the fiber (``fiber``: :mod:`fogwind.coil.accounting`: wound per spool,
leads, what is left on each supply spool).

The placement model also decides the turns the twin winds: with the coil spec, each
``layer`` command winds the turns the placement places in that layer (adaptive pitch
turns around where the camera finds no room, so on fat fiber it may place fewer than
planned; a half's last layer winds on until the half's fiber is used), and the coil's
last layer command then winds the top half's rest layers (:func:`placed_turns`, used by
:class:`fogwind.program.machine_link.MachineLink`). The same model from the same spec
and seed gives the same turns again here.

A layer the run started but did not complete (a fault, a refusal, an abort, or the
end of a truncated folder) is not drawn: the result names it (``layer_interrupted``)
and says so in ``note``. A program whose layers (index, unit, turns) differ from the
spec's plan, or a spec that does not validate, gets no placement: ``note`` (or
``error``) says why, and the twin winds the program's turns. Nothing here raises on a
bad spec record: the tension record of the run stays readable.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

from fogwind.errors import FogwindError
from fogwind.runlog.schema import EVENTS_JSONL
from fogwind.runlog.timeline import timeline

SPEC_COMMENT = re.compile(r"^#\s*coil spec:\s*(\S.*?)\s*$")
CROSS_SECTION_FILE = "cross_section.png"
MAX_DEFECTS_LISTED = 200
# a pause (the operator's, a run-to stop) and an operator's abort come between commands: the
# layer before them is complete; a fault or a refusal strikes the command being run
ENDS_LAYER = ("program.command", "program.checkpoint", "program.pause", "program.abort")
BREAKS_LAYER = ("program.fault", "program.refused")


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


def spec_from_record(record: Any):
    """The CoilSpec of a run.json ``spec`` (``{"path", "toml"}`` or a table); FogwindError if it is none."""
    import tomllib

    from fogwind.coil.spec import spec_from_dict
    from fogwind.errors import InputError

    if not isinstance(record, dict):
        raise InputError(f"run.json: spec is a {type(record).__name__}, not a coil spec table")
    if not isinstance(record.get("toml"), str):
        return spec_from_dict(record, "run.json: spec")
    source = f"run.json: spec ({record.get('path', 'toml text')})"
    try:
        table = tomllib.loads(record["toml"])
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{source}: {exc}") from None
    return spec_from_dict(table, source)


def spec_from_program(lines: Iterable[str], program: Path, beside_only: bool = False) -> Path | None:
    """The ``# coil spec: PATH`` line of a compiled program's header, resolved (None if absent).

    ``fogwind check``, ``fogwind wind`` and the server's jobs all resolve it here, one way: an
    absolute PATH as it is; a relative PATH relative to the program's folder (``fogwind
    program`` writes it so), then its file name beside the program (a program kept or uploaded
    with its spec beside it). Never relative to the working directory. A header that names a
    file found in none of these places is an InputError naming the line: the run would
    otherwise go on without the coil's placement and cross-section.
    ``beside_only``: only its file name beside the program (the server: an uploaded program's
    spec is stored beside it, and nothing outside its folder is read).
    """
    from fogwind.errors import InputError

    for number, line in enumerate(lines, start=1):
        if line.strip() and not line.lstrip().startswith("#"):
            break
        m = SPEC_COMMENT.match(line.strip())
        if m:
            raw = Path(m.group(1))
            if beside_only:
                places = [program.parent / raw.name]
            elif raw.is_absolute():
                places = [raw]
            else:
                places = list(dict.fromkeys((program.parent / raw, program.parent / raw.name)))
            for cand in places:
                if cand.is_file():
                    return cand
            raise InputError(f"{program}:{number}: '# coil spec: {raw}' names a file that is not there (looked for "
                             f"{' and '.join(map(str, places))}; a relative path is relative to the program's "
                             "folder); give the spec with --spec or fix the line")
    return None


def layer_progress(events: Iterable[dict]) -> tuple[list[int], int | None]:
    """(layers completed in order, the layer the run broke off in or None), from a timeline.

    A ``layer`` command is complete once the interpreter moved on (the next command,
    a checkpoint, or the end of a completed run). It is where the run broke off when a
    fault, refusal or abort struck it (an abort while the machine held the layer at a
    safe point names the layer's own step), or when the log ends while it is being wound
    (a killed run), unless a later layer was completed after that. A pause within the
    layer (a ``pause`` event naming what it held, ``within``) does not end it.
    """
    done: list[int] = []
    pending: int | None = None
    pending_seq = None
    struck: int | None = None
    for e in events:
        kind = e.get("kind", "")
        if kind in BREAKS_LAYER or (kind == "program.abort" and pending is not None and e.get("seq") == pending_seq):
            struck = pending if pending is not None else struck
            pending = None
        elif kind == "program.pause" and e.get("within"):
            continue
        elif kind in ENDS_LAYER or (kind == "program.run_end" and e.get("outcome") == "completed"):
            if pending is not None:
                done.append(pending)
                pending = struck = None
            if _is_layer(e):
                pending, pending_seq = _layer_params(e)["index"], e.get("seq")
    return done, pending if pending is not None else struck


def _is_layer(event: dict) -> bool:
    return event.get("kind") == "program.command" and event.get("command") == "layer"


def _layer_params(event: dict, source: str = "events.jsonl") -> dict:
    """``{"index", "unit", "turns"}`` of a ``layer`` command event; InputError (naming ``source``) if it lacks them."""
    from fogwind.errors import InputError

    p = event.get("params")
    try:
        return {"index": int(p["index"]), "unit": str(p["unit"]), "turns": int(p["turns"])}
    except (TypeError, KeyError, ValueError):
        raise InputError(f"{source}: the layer command at t={event.get('t_s')} s (seq {event.get('seq')}) "
                         "lacks params index, unit, turns") from None


def wound_layers(events: Iterable[dict]) -> list[int]:
    """Indices of the layers a run completed, in order (see :func:`layer_progress`)."""
    return layer_progress(events)[0]


def interrupted_layer(events: list[dict]) -> int | None:
    """The layer the run broke off in (see :func:`layer_progress`), None if none."""
    return layer_progress(events)[1]


def program_layers(events: Iterable[dict]) -> dict[int, dict]:
    """Layer index -> ``{"index", "unit", "turns"}`` of its ``layer`` command (the last one given)."""
    given = [_layer_params(e) for e in events if _is_layer(e)]
    return {p["index"]: p for p in given}


def _empty(layers_wound: list[int], interrupted: int | None, spec_path: str | None) -> dict[str, Any]:
    return {"spec": spec_path, "coil": None, "pattern": None, "strategy": None, "layers_planned": None,
            "layers_wound": layers_wound, "layer_interrupted": interrupted, "complete": False,
            "turns": None, "plan_turns": None, "rest_layers": None, "fiber": None, "defects_total": None,
            "defects_by_kind": None, "defects": None, "max_neighbour_overlap_um": None, "cross_section": None,
            "layers": None, "shupe_dph": None, "note": None, "error": None}


def _plan_mismatch(plan, layer_params: Iterable[dict]) -> int | None:
    """The first program layer (``{"index", "unit", "turns"}``) that is not the plan's, or None."""
    by_index = {seg.index: seg for seg in plan.layers}
    for p in layer_params:
        seg = by_index.get(p["index"])
        if seg is None or seg.half != p["unit"] or seg.turns != p["turns"]:
            return p["index"]
    return None


@dataclass(frozen=True)
class PlacedTurns:
    """The turns the machine winds for a program's layers: the placement model's.

    ``layers``: plan layer index -> :class:`fogwind.coil.placement.PlacedLayer`;
    ``rest_after``: plan layer index (the last) -> the rest layers its half winds right
    after it; ``width_m``: the winding width between the flanges (x of the placement is
    from flange 0).
    """

    layers: dict
    rest_after: dict
    width_m: float


def placed_top(coil: Any, plan: Any) -> tuple[int, float]:
    """(layer number, radius [m]) of the outermost layer the wind of ``plan`` lays on the coil
    ``coil`` (a CoilSpec): the placement's, so a rest layer above the plan's last counts (the
    program's speed and acceleration must hold there too)."""
    from fogwind.coil.placement import wind

    top = max(wind(coil, plan, strategy=coil.placement.strategy).layers, key=lambda pl: pl.radius_m)
    return top.level, top.radius_m


def placed_turns(spec: Any, layer_params: Iterable[dict]) -> PlacedTurns | None:
    """The placement of a run's coil (run.json ``spec``) for a program with layers ``layer_params``
    (``{"index", "unit", "turns"}`` each); None without a valid spec or when the program's layers
    are not the spec's plan (then the machine winds the program's turns)."""
    if spec is None:
        return None
    try:
        from fogwind.coil.placement import wind
        from fogwind.coil.plan import build_plan

        coil = spec_from_record(spec)
        plan = build_plan(coil)
    except (ImportError, FogwindError):
        return None
    if _plan_mismatch(plan, layer_params) is not None:
        return None
    result = wind(coil, plan, strategy=coil.placement.strategy)
    rest_after: dict[int, list] = {}
    for pl in result.rest_layers:
        rest_after.setdefault(pl.after_index, []).append(pl)
    return PlacedTurns({pl.index: pl for pl in result.layers if not pl.rest}, rest_after, coil.width_m)


def wound_coil(spec: Any, events: list[dict], out_dir: str | Path | None = None,
               truncated_because: Iterable[str] = ()) -> dict[str, Any]:
    """Placement, defects and (with ``out_dir``) the cross-section PNG of the layers a run completed.

    Parameters
    ----------
    spec : dict or None
        run.json's ``spec`` (``{"path", "toml"}`` or the spec's tables).
    events : list of dict
        The run's events on its continuous timeline (:func:`fogwind.runlog.timeline.timeline`).
    out_dir : path, optional
        Draw ``out_dir/cross_section.png`` (only when at least one layer was completed).
    truncated_because : iterable of str
        Why the run folder ends early (the reader's notes); named in ``note``.

    Returns
    -------
    dict
        ``{"spec", "coil", "pattern", "strategy", "layers_planned", "layers_wound",
        "layer_interrupted", "complete", "turns", "plan_turns", "rest_layers", "fiber",
        "defects_total", "defects_by_kind", "defects", "max_neighbour_overlap_um",
        "cross_section", "layers", "shupe_dph", "note", "error"}``. ``layers``: :func:`placed_layers`;
        ``shupe_dph``: field -> Shupe rate error of the wound turns [deg/h per 1 K/min]
        (:func:`fogwind.coil.thermal.shupe_as_wound`). ``turns`` and ``plan_turns`` count the drawn
        (completed) layers, ``turns`` with the rest layers (``rest_layers``: ``{"index",
        "level", "half", "direction", "turns", "planned_turns", "radius_m", "after_index"}``
        each: what the top half winds after the plan's last layer, ``after_index``); ``fiber`` is the fiber accounting of what was wound
        (:mod:`fogwind.coil.accounting`: ``wound_m``, ``wound_by_spool_m``, ``leads_m``,
        ``left_on_spools_m``, ...); ``cross_section`` is the PNG's file name in ``out_dir`` (None if not
        drawn); ``complete`` is True when every planned layer was wound; ``note`` says
        what is missing and why (None when the whole coil was wound); ``error`` is the
        reason a spec record is not a valid coil spec.
    """
    from dataclasses import replace

    layers_done, interrupted = layer_progress(events)
    spec_path = spec.get("path") if isinstance(spec, dict) and isinstance(spec.get("toml"), str) else None
    out = _empty(layers_done, interrupted, spec_path)
    if spec is None:
        return {**out, "note": "no coil spec given (fogwind wind --spec SPEC): no placement model"}
    from fogwind.coil.placement import wind
    from fogwind.coil.plan import build_plan

    try:
        coil = spec_from_record(spec)
        plan = build_plan(coil)
    except FogwindError as exc:
        return {**out, "error": str(exc), "note": "the run's coil spec is not valid: no placement model"}
    out.update(coil=coil.name, pattern=coil.winding.pattern, strategy=coil.placement.strategy,
               layers_planned=len(plan.layers))
    mismatch = _plan_mismatch(plan, program_layers(events).values())
    if mismatch is not None:
        return {**out, "note": f"layer {mismatch} of the program does not match the spec's plan "
                               f"(unit, turns): no placement model"}
    wound = set(layers_done)
    # the plan's layers in order up to the first one not completed (a resumed run completes them in order)
    prefix = next((k for k, seg in enumerate(plan.layers) if seg.index not in wound), len(plan.layers))
    layers = plan.layers[:prefix]
    out["complete"] = len(layers) == len(plan.layers)
    out["note"] = _missing_note(layers_done, interrupted, len(plan.layers), list(truncated_because))
    result = wind(coil, plan, strategy=coil.placement.strategy, layers=prefix)
    data = result.to_json(max_defects=MAX_DEFECTS_LISTED)
    out.update({k: data[k] for k in ("turns", "plan_turns", "rest_layers", "fiber", "defects_total",
                                     "defects_by_kind", "defects", "max_neighbour_overlap_um")})
    out["layers"] = placed_layers(coil, result)
    if not layers:
        return out
    from fogwind.coil.thermal import shupe_as_wound

    out["shupe_dph"] = {k.removeprefix("shupe_").removesuffix("_dph"): v
                        for k, v in shupe_as_wound(coil, plan, result).items()}
    wound_plan = replace(plan, layers=layers)
    if out_dir is not None:
        from fogwind.coil.render import render_cross_section

        subtitle = None if out["complete"] else f"layers wound: {_ranges(layers_done)} of {len(plan.layers)}"
        render_cross_section(coil, wound_plan, [Path(out_dir) / CROSS_SECTION_FILE], colour="defects",
                             placement=result, subtitle=subtitle, layer_numbers=True)
        out["cross_section"] = CROSS_SECTION_FILE
    return out


def placed_layers(coil: Any, result: Any) -> list[dict]:
    """Each layer as the placement wound it (plan layers, then rest layers): ``{"index", "level",
    "half", "direction", "turns", "planned_turns", "radius_m", "after_index", "length_m"}``
    (``length_m``: the fiber in its turns, m)."""
    import numpy as np

    from fogwind.coil.geometry import CoilGeometry

    lengths = np.asarray(CoilGeometry.from_spec(coil).turn_length(result.r_m), dtype=float) if result.r_m.size \
        else np.zeros(0)
    out = []
    for pl in result.layers:
        row = pl.to_json()
        row["length_m"] = float(lengths[result.layer == pl.level].sum()) if lengths.size else 0.0
        out.append(row)
    return out


def _ranges(layers: list[int]) -> str:
    """``[1, 2, 3, 5]`` -> ``"1-3, 5"``."""
    runs: list[list[int]] = []
    for k in layers:
        if runs and k == runs[-1][1] + 1:
            runs[-1][1] = k
        else:
            runs.append([k, k])
    return ", ".join(f"{a}" if a == b else f"{a}-{b}" for a, b in runs) or "none"


def _missing_note(done: list[int], interrupted: int | None, planned: int, truncated: list[str]) -> str | None:
    """What of the plan is not drawn, and why (None when every planned layer was wound)."""
    if len(set(done)) == planned and not truncated:
        return None
    parts = []
    if truncated:
        parts.append("run folder truncated (" + "; ".join(truncated) + ")")
    if not done:
        parts.append("no layer was completed: nothing drawn")
    elif len(set(done)) == planned:
        parts.append(f"all {planned} planned layers were completed and are drawn")
    else:
        parts.append(f"drawn only the {len(done)} of {planned} planned layers the run completed ({_ranges(done)})")
    if interrupted is not None:
        parts.append(f"layer {interrupted} was started but not completed: not drawn")
    return "; ".join(parts)


def of_run_folder(reader, out_dir: str | Path | None = None, notes: Iterable[str] = ()) -> dict[str, Any]:
    """:func:`wound_coil` of an open run folder (a :class:`fogwind.runlog.RunReader`).

    ``notes``: more reasons the folder ends early, found by whoever streamed its signals
    (added to the reader's own).
    """
    events = timeline(reader.events())
    for e in events:
        if _is_layer(e):
            _layer_params(e, str(reader.folder / EVENTS_JSONL))
    truncated = list(dict.fromkeys([*reader.notes, *notes]))
    return wound_coil(reader.meta.get("spec"), events, out_dir, truncated)


def describe(coil: dict[str, Any]) -> str:
    """One line for a terminal or a report page: turns, layers, defects (or why there is no placement)."""
    if coil.get("defects_total") is None:
        return f"no placement: {coil.get('error') or coil.get('note')}"
    kinds = ", ".join(f"{k} {v}" for k, v in coil["defects_by_kind"].items() if v) or "none"
    rest = f" + {len(coil['rest_layers'])} rest layers" if coil.get("rest_layers") else ""
    line = (f"{coil['coil']} ({coil['pattern']}, {coil['strategy']} pitch, placement model): {coil['turns']} turns "
            f"(plan {coil['plan_turns']}) in {len(coil['layers_wound'])} of {coil['layers_planned']} layers{rest}, "
            f"{coil['defects_total']} defects ({kinds})")
    if coil.get("fiber"):
        from fogwind.coil.accounting import describe_json

        line += f"; {describe_json(coil['fiber'])}"
    return line + (f"; {coil['note']}" if coil.get("note") else "")


def to_html(coil: dict[str, Any], image_src: str | None) -> str:
    """The wound-coil section of a report page: :func:`describe`, the first defects, the cross-section.

    ``image_src``: the ``src`` of the cross-section image (a file name or a data URI), None for none.
    """
    import html

    from fogwind.cli_support import html_table

    parts = ["<h2>Cross-section: the wound coil (placement model)</h2>",
             f"<p>{html.escape(describe(coil))}</p>"]
    if coil.get("defects"):
        parts.append(html_table(["layer", "turn", "kind", "x (mm)", "s (m)"],
                                [[d["layer"], d["turn"], d["kind"], f"{d['x_m'] * 1e3:.3f}", f"{d['s_m']:.3f}"]
                                 for d in coil["defects"][:50]]))
    if image_src:
        parts.append(f'<img src="{image_src}" width="1000">')
    return "".join(parts)

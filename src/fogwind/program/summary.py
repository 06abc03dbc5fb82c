"""The summary of a wind: tension per layer and unit, state timeline, breaks, the wound coil.

Read from a run folder, streaming its signal parts: for each layer and supply unit,
the load-cell tension of every tension-control state the unit was in during that
layer, split into winding (turns counting) and the rest (swaps, transitions: a
state is reported when its transition completes) (n, mean, std, min, max in
gram-force); from the events, on the run's continuous timeline
(:func:`fogwind.runlog.timeline.timeline`:
a resumed run's abandoned stretch left out), every state transition in time order
and every break (fault or kill, and the checkpoint the run went on from); and the
placement defects and cross-section of the layers wound (:mod:`.wound_coil`).
Written as ``summary.json`` (and ``cross_section.png``) in the run folder.
"""

from __future__ import annotations

import bisect
import json
from pathlib import Path

import numpy as np

from fogwind.outputs import write_text
from fogwind.program.wound_coil import of_run_folder
from fogwind.runlog import RunReader
from fogwind.runlog.layer_stats import (TensionByKey, average_rows, set_point_g,
                                         state_column, tension_column)
from fogwind.runlog.timeline import is_resume_break, timeline
from fogwind.vocabulary import TENSION_STATES, UNIT_NAMES

N_STATES = len(TENSION_STATES)


def _key(layer: np.ndarray, state: np.ndarray, turn: np.ndarray) -> np.ndarray:
    """One integer per (layer, state, winding) row of the summary."""
    return (layer.astype(np.int64) * N_STATES + state.astype(np.int64)) * 2 + (np.asarray(turn) > 0)


def breaks(events: list[dict]) -> list[dict]:
    """Every break of the run: ``{"t_s" (the checkpoint it went on from), "checkpoint", "seq",
    "previous_outcome" (fault, refused, aborted, killed, ...), "message", "abandoned_until_t_s"}``."""
    return [{"t_s": e["t_s"], "checkpoint": e["checkpoint"], "seq": e["seq"],
             "previous_outcome": e.get("previous_outcome"), "message": e.get("previous_message", ""),
             "abandoned_until_t_s": e.get("abandoned_until_t_s")}
            for e in events if is_resume_break(e)]


def faults(events: list[dict]) -> list[dict]:
    """Every machine fault of the run, from the whole log (a resumed run keeps its faults):
    ``{"kind", "target", "t_s" (detected), "onset_s", "safe_s", "time_to_safe_s",
    "within_bound", "command" (file:line:col of the command it struck), "message",
    "safe_state": {"shaft_dps", "units", "brakes_on"} or None}``."""
    out: list[dict] = []
    for i, e in enumerate(events):
        if e.get("kind") != "fault":
            continue
        later = events[i + 1:]
        safe = next((x for x in later if x.get("kind") == "safe_state"), None)
        stop = next((x for x in later if x.get("kind") in ("program.fault", "program.refused")), None)
        out.append({"kind": e.get("fault"), "target": e.get("target"), "t_s": e.get("detected_s", e.get("t_s")),
                    "onset_s": e.get("onset_s"), "safe_s": e.get("safe_s"),
                    "time_to_safe_s": e.get("time_to_safe_s"), "within_bound": e.get("within_bound"),
                    "command": (stop or {}).get("where"), "message": (stop or {}).get("message", ""),
                    "safe_state": None if safe is None else {k: safe.get(k) for k in ("shaft_dps", "units", "brakes_on")}})
    return out


def layer_set_points_g(events: list[dict]) -> dict[tuple[int, str], float]:
    """``(layer, unit) -> set tension [gf]`` when the layer's command started: the unit's last
    ``parameter`` event (``set_tension``) at or before the first ``layer`` command of that
    index (a tension profile changes it between layers), in one pass over the time-ordered
    log; a pair the log has no set point for is absent."""
    starts: dict[int, float] = {}
    settings: dict[str, tuple[list[float], list[float]]] = {}   # unit -> (times [s], set points [gf])
    for e in events:
        if e.get("kind") == "program.command" and e.get("command") == "layer":
            starts.setdefault((e.get("params") or {}).get("index"), e["t_s"])
        elif e.get("kind") == "parameter" and "set_tension_g" in e:
            times, values = settings.setdefault(e.get("unit"), ([], []))
            times.append(e["t_s"])
            values.append(float(e["set_tension_g"]))
    out = {}
    for layer, start in starts.items():
        for unit, (times, values) in settings.items():
            k = bisect.bisect_right(times, start)
            if k:
                out[(layer, unit)] = values[k - 1]
    return out


def summarize(run: str | Path, coil_folder: str | Path | None = None) -> dict:
    """``{"run", "layers": [...], "states": [...], "breaks": [...], "faults": [...], "coil": {...},
    "splices": [...], "verdict": {...}}`` of a run folder.

    ``layers``: ``{"layer", "unit", "state", "winding", "n", "mean_g", "std_g", "min_g",
    "max_g", "avg_std_g", "set_point_g", "t_start_s", "t_end_s", "min_avg_g", "min_avg_t_s",
    "min_avg_turn", "slack_s", "slack_t_s", "slack_turn", "slack_below_g"}`` (``set_point_g``:
    :func:`layer_set_points_g`; ``std_g``: the load cell at the record rate; ``avg_std_g``: of
    its 50 ms averages, the thesis's two figures; the rest: :meth:`TensionByKey.result`, slack
    below the acceptance's ``min_tension_g``); ``coil``:
    :func:`fogwind.program.wound_coil.of_run_folder` (its cross-section drawn into
    ``coil_folder`` when given); ``splices``: :func:`fogwind.program.verdict.splices`;
    ``verdict``: :func:`fogwind.program.verdict.run_verdict` (PASS or FAIL against the coil
    spec's ``[acceptance]``).
    """
    from fogwind.program.verdict import run_limits, run_verdict, splices

    reader = RunReader(run)
    m = average_rows(reader.sample_rate_hz)
    limits, coil_class = run_limits(reader.meta.get("spec"), reader.parameters)
    acc = {u: TensionByKey(set_point_g(reader.parameters, u) or 0.0, m, limits.min_tension_g, reader.sample_rate_hz)
           for u in UNIT_NAMES}
    columns = ["t_s", "layer", "turn", *(state_column(u) for u in UNIT_NAMES), *(tension_column(u) for u in UNIT_NAMES)]
    for block in reader.iter_blocks(columns):
        for unit in UNIT_NAMES:
            acc[unit].add(_key(block["layer"], block[state_column(unit)], block["turn"]), block[tension_column(unit)],
                          block["t_s"], block["turn"])
    rows = []
    for unit, a in acc.items():
        for k, st in a.result().items():
            rows.append({"layer": k // (2 * N_STATES), "unit": unit, "state": TENSION_STATES[(k // 2) % N_STATES],
                         "winding": bool(k % 2), **st})
    rows.sort(key=lambda r: (r["layer"], r["unit"], TENSION_STATES.index(r["state"]), r["winding"]))
    logged = reader.events()
    events = timeline(logged)
    set_points = layer_set_points_g(events)
    for row in rows:
        row["set_point_g"] = set_points.get((row["layer"], row["unit"]))
        row["slack_below_g"] = limits.min_tension_g
    states = [{"t_s": e["t_s"], "unit": e["unit"], "from": e["old"], "to": e["new"]}
              for e in events if e.get("kind") == "tension_state"]
    out = {"run": str(run), "layers": rows, "states": states, "breaks": breaks(events),
           "faults": faults(logged), "coil": of_run_folder(reader, coil_folder), "splices": splices(logged)}
    out["verdict"] = run_verdict(out, reader.meta.get("outcome") or {}, limits, coil_class).to_json()
    return out



def write_summary(run: str | Path) -> dict:
    """Summarize a run folder and write ``summary.json`` (and the cross-section) into it."""
    summary = summarize(run, coil_folder=run)
    write_text(Path(run) / "summary.json", json.dumps(summary, indent=1))
    return summary


def folder_summary(folder) -> dict:
    """A run folder's summary with its verdict: its ``summary.json`` when that has one (the
    wind wrote it), else summarized now (a killed run, an older folder; nothing is written)."""
    path = Path(folder) / "summary.json"
    if path.is_file():
        try:
            summary = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            summary = {}
        if isinstance(summary, dict) and "verdict" in summary and "splices" in summary:
            return summary
    return summarize(folder)

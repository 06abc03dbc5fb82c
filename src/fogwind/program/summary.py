"""The summary of a wind: tension per layer and unit, state timeline, breaks, the wound coil.

Read from a run folder, streaming its signal parts: for each layer and supply unit,
the load-cell tension of every tension-control state the unit was in during that
layer, split into winding (turns counting) and the rest (swaps, transitions: a
state is reported when its transition completes) (n, mean, std, min, max in
gram-force); from the events, on the run's continuous timeline (:func:`timeline`:
a resumed run's abandoned stretch left out), every state transition in time order
and every break (fault or kill, and the checkpoint the run went on from); and the
placement defects and cross-section of the layers wound (:mod:`.wound_coil`).
Written as ``summary.json`` (and ``cross_section.png``) in the run folder.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from fogwind.runlog.schema import TENSION_STATES

N_STATES = len(TENSION_STATES)


MAX_LAYERS = 10_000  # the registry's layer index range
SIZE = (MAX_LAYERS + 1) * N_STATES * 2  # key: (layer, state, winding or not)


def _new_accumulator() -> dict:
    return {"n": np.zeros(SIZE), "s": np.zeros(SIZE), "ss": np.zeros(SIZE),
            "lo": np.full(SIZE, np.inf), "hi": np.full(SIZE, -np.inf)}


def _accumulate(acc: dict, layer: np.ndarray, state: np.ndarray, turn: np.ndarray, tension: np.ndarray) -> None:
    """Add a block of rows to the per-(layer, state, winding) sums of one unit."""
    ok = np.isfinite(tension)
    key = ((layer[ok].astype(np.int64) * N_STATES + state[ok].astype(np.int64)) * 2
           + (turn[ok] > 0).astype(np.int64))
    x = tension[ok].astype(np.float64)
    acc["n"] += np.bincount(key, minlength=SIZE)
    acc["s"] += np.bincount(key, x, minlength=SIZE)
    acc["ss"] += np.bincount(key, x * x, minlength=SIZE)
    np.minimum.at(acc["lo"], key, x)
    np.maximum.at(acc["hi"], key, x)


def timeline(events: list[dict]) -> list[dict]:
    """The events of the run as the machine went through them, in order.

    A ``program.resume`` event (written when ``fogwind wind --resume`` goes on from a
    checkpoint) drops the events after that checkpoint's ``program.checkpoint`` event
    (the stretch between the checkpoint and the fault or kill, which the resumed run
    winds again) and is kept itself.
    """
    out: list[dict] = []
    for e in events:
        if e.get("kind") == "program.resume":
            marks = [i for i, x in enumerate(out) if x.get("kind") == "program.checkpoint" and x.get("seq") == e["seq"]]
            if marks:
                del out[marks[-1] + 1:]
        out.append(e)
    return out


def breaks(events: list[dict]) -> list[dict]:
    """Every break of the run: ``{"t_s" (the checkpoint it went on from), "checkpoint", "seq",
    "previous_outcome" (fault, refused, aborted, killed, ...), "message", "abandoned_until_t_s"}``."""
    return [{"t_s": e["t_s"], "checkpoint": e["checkpoint"], "seq": e["seq"],
             "previous_outcome": e.get("previous_outcome"), "message": e.get("previous_message", ""),
             "abandoned_until_t_s": e.get("abandoned_until_t_s")}
            for e in events if e.get("kind") == "program.resume"]


def summarize(run: str | Path, coil_folder: str | Path | None = None) -> dict:
    """``{"run", "layers": [...], "states": [...], "breaks": [...], "coil": {...}}`` of a run folder.

    ``layers``: ``{"layer", "unit", "state", "winding", "n", "mean_g", "std_g", "min_g",
    "max_g"}``; ``coil``: :func:`fogwind.program.wound_coil.of_run_folder` (its
    cross-section drawn into ``coil_folder`` when given).
    """
    from fogwind.program.wound_coil import of_run_folder
    from fogwind.runlog import RunReader

    reader = RunReader(run)
    acc = {"A": _new_accumulator(), "B": _new_accumulator()}
    columns = ["layer", "turn", "state_a", "state_b", "tension_a_g", "tension_b_g"]
    for block in reader.iter_blocks(columns):
        _accumulate(acc["A"], block["layer"], block["state_a"], block["turn"], block["tension_a_g"])
        _accumulate(acc["B"], block["layer"], block["state_b"], block["turn"], block["tension_b_g"])
    rows = []
    for unit, a in acc.items():
        for k in np.flatnonzero(a["n"]).tolist():
            n = int(a["n"][k])
            mean = float(a["s"][k] / n)
            var = max(float(a["ss"][k] / n) - mean * mean, 0.0)
            rows.append({"layer": k // (2 * N_STATES), "unit": unit, "state": TENSION_STATES[(k // 2) % N_STATES],
                         "winding": bool(k % 2), "n": n,
                         "mean_g": mean, "std_g": var ** 0.5, "min_g": float(a["lo"][k]),
                         "max_g": float(a["hi"][k])})
    rows.sort(key=lambda r: (r["layer"], r["unit"], TENSION_STATES.index(r["state"]), r["winding"]))
    events = timeline(reader.events())
    states = [{"t_s": e["t_s"], "unit": e["unit"], "from": e["old"], "to": e["new"]}
              for e in events if e.get("kind") == "tension_state"]
    return {"run": str(run), "layers": rows, "states": states, "breaks": breaks(events),
            "coil": of_run_folder(reader, coil_folder)}


def write_summary(run: str | Path) -> dict:
    """Summarize a run folder and write ``summary.json`` (and the cross-section) into it."""
    from fogwind.outputs import write_text

    summary = summarize(run, coil_folder=run)
    write_text(Path(run) / "summary.json", json.dumps(summary, indent=1))
    return summary


def paying_rows(summary: dict) -> list[dict]:
    """Each layer's paying unit while it winds the layer (ACTIVE, turns counting), layer by layer."""
    return [r for r in summary["layers"] if r["state"] == "ACTIVE" and r["winding"] and r["layer"] > 0]

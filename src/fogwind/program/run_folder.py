"""A program run on the twin, written to a run folder (``fogwind.runlog``) as it goes.

The recorder listens to three streams and writes each as it arrives (crash-safe:
the run writer flushes signals every second and fsyncs every event):

- the interpreter's events (kind ``program.<event>``: every command with its
  position and SI parameters, mode changes, pauses, refusals, faults; a checkpoint
  event carries the machine snapshot a resumed run restores);
- the machine's events (their own kinds: state transitions, clamps, refusals, faults);
- the machine's 500 Hz signals, with the layer and turn being wound and both units'
  tension states added.

The twin reports no supply-spool speed: those two columns are NaN. Signals are
handed to the writer whenever it can flush a full second (500 rows) to disk, so a
killed run loses at most about the last second of signals and none of its events.
"""

from __future__ import annotations

import hashlib
import math
from pathlib import Path
from typing import Any

import numpy as np

from fogwind.program.checker import CheckedProgram
from fogwind.runlog.schema import FLUSH_ROWS, TENSION_STATES

STATE_CODES = {s: i for i, s in enumerate(TENSION_STATES)}


def program_record(checked: CheckedProgram) -> dict:
    """What run.json keeps of the program: path, text, hash, number of commands."""
    text = "\n".join(checked.files[checked.path].lines) + "\n" if checked.path in checked.files else ""
    return {"path": checked.path, "text": text, "sha256": hashlib.sha256(text.encode()).hexdigest(),
            "commands": len(checked.steps)}


def program_parameters(checked: CheckedProgram) -> dict:
    """The winding parameters the program sets (last value of each parameter command), SI."""
    out: dict[str, Any] = {}
    for step in checked.steps:
        if step.spec.kind == "parameter":
            key = step.name + (f"_{step.params['unit']}" if "unit" in step.params else "")
            out[key] = {k: v for k, v in step.params.items() if k != "unit"}
    return out


class RunRecorder:
    """Writes one run folder; hand :meth:`program_event`, :meth:`emit` and :meth:`signals` to the run."""

    def __init__(self, folder: str | Path, checked: CheckedProgram, *, parameters: dict | None = None,
                 resumed_from: dict | None = None):
        from fogwind.runlog import RunWriter

        self.link: Any = None  # the MachineLink, set once it exists (for checkpoint snapshots)
        params = {"program": program_parameters(checked), **(parameters or {})}
        if resumed_from:
            params["resumed_from"] = resumed_from
        self.writer = RunWriter(folder, program=program_record(checked), parameters=params)
        self.folder = Path(folder)
        self.layer = 0
        self.winding_layer = False
        self.layer_start_deg: float | None = None
        self.states = {"A": "OFF", "B": "OFF"}
        self._pending: list[dict[str, np.ndarray]] = []
        self._pending_rows = 0

    # interpreter events ---------------------------------------------------------------
    def program_event(self, event: dict) -> None:
        data = {k: v for k, v in event.items() if k not in ("event", "t")}
        if event["event"] == "command":
            self.winding_layer = event["command"] == "layer"
            if self.winding_layer:
                self.layer = int(event["params"]["index"])
                self.layer_start_deg = None
        elif event["event"] == "checkpoint":  # completed: keep the machine snapshot a resume restores
            data["snapshot"] = getattr(self.link, "snapshot", None)
        self.writer.event("program." + event["event"], event["t"], **data)

    # machine events (EventSink) ---------------------------------------------------------
    def emit(self, event: dict) -> None:
        data = {k: v for k, v in event.items() if k not in ("kind", "time_s")}
        if event["kind"] == "tension_state":
            self.states[event["unit"]] = event["new"]
        elif event["kind"] == "fault":
            self.states = {"A": "OFF", "B": "OFF"}
        self.writer.event(event["kind"], event["time_s"], **_jsonable(data))

    # signals ------------------------------------------------------------------------------
    def signals(self, sig: dict) -> None:
        """One block of the machine's 500 Hz signals; handed to the writer a second at a time."""
        shaft_deg = np.degrees(np.asarray(sig["theta_rad"], dtype=float))  # the twin's angle is unwrapped
        n = shaft_deg.shape[0]
        if n == 0:
            return
        turn: Any = 0
        if self.winding_layer:
            if self.layer_start_deg is None:
                turning = np.abs(np.asarray(sig["shaft_dps"], dtype=float)) > 1e-9
                if turning.any():
                    self.layer_start_deg = float(shaft_deg[np.argmax(turning)])
            if self.layer_start_deg is not None:
                turn = np.maximum(np.floor((shaft_deg - self.layer_start_deg) / 360.0).astype(np.int32) + 1, 1)
        self._pending.append({
            "t_s": np.asarray(sig["t_s"], dtype=float), "tension_a_g": sig["load_cell_A_g"],
            "tension_b_g": sig["load_cell_B_g"], "dancer_a_m": np.asarray(sig["dancer_A_mm"]) * 1e-3,
            "dancer_b_m": np.asarray(sig["dancer_B_mm"]) * 1e-3, "shaft_deg": shaft_deg,
            "layer": np.full(n, self.layer, dtype=np.int32), "turn": np.broadcast_to(np.asarray(turn, np.int32), (n,)),
            "state_a": np.full(n, STATE_CODES[self.states["A"]], dtype=np.int8),
            "state_b": np.full(n, STATE_CODES[self.states["B"]], dtype=np.int8)})
        self._pending_rows += n
        # hand rows over as soon as the writer can flush a full second to disk: at any time
        # less than a second (plus one block) of signals is held in memory
        if self.writer.rows_written % FLUSH_ROWS + self._pending_rows >= FLUSH_ROWS:
            self._flush()

    def _flush(self) -> None:
        if not self._pending:
            return
        cols = {k: np.concatenate([b[k] for b in self._pending]) for k in self._pending[0]}
        nan = np.full(self._pending_rows, math.nan, dtype=np.float32)
        self.writer.append(spool_a_rads=nan, spool_b_rads=nan, **cols)
        self._pending, self._pending_rows = [], 0

    def close(self, result) -> None:
        self._flush()
        self.writer.close(result.outcome, "; ".join(str(d) for d in result.diagnostics),
                          completed=result.completed, total=result.total, last_checkpoint=result.last_checkpoint)


def _jsonable(data: dict) -> dict:
    """Machine event fields as plain JSON (numpy scalars and arrays to Python)."""
    out = {}
    for k, v in data.items():
        if isinstance(v, np.generic):
            v = v.item()
        elif isinstance(v, np.ndarray):
            v = v.tolist()
        out[k] = v
    return out

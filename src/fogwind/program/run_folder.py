"""A program run on the twin, written to a run folder (``fogwind.runlog``) as it goes.

The recorder listens to three streams and writes each as it arrives (crash-safe:
the run writer flushes signals every second and fsyncs every event):

- the interpreter's events (kind ``program.<event>``: every command with its
  position and SI parameters, mode changes, pauses, refusals, faults; a checkpoint
  event carries the machine snapshot a resumed run restores);
- the machine's events (their own kinds: state transitions, clamps, refusals, faults);
- the machine's 500 Hz signals, with the layer and turn being wound and both units'
  tension states added.

Every block of signals goes straight to the writer, which flushes each full second
(500 rows) to disk, so a killed run loses at most the last second of signals and
none of its events; at a checkpoint every pending row is flushed before the
checkpoint event is written, so a run resumed from it has its signals complete up to
that point. :meth:`RunRecorder.resume` reopens a run folder to go on with it from a
checkpoint (signals after it are dropped; a ``program.resume`` event marks the break).
"""

from __future__ import annotations

import hashlib
import math
from pathlib import Path
from typing import Any

import numpy as np

from fogwind import units
from fogwind.program.checker import CheckedProgram
from fogwind.vocabulary import TENSION_STATES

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
                 writer: Any = None, spec: dict | None = None):
        from fogwind.runlog import RunWriter

        self.link: Any = None  # the MachineLink, set once it exists (for checkpoint snapshots)
        params = {"program": program_parameters(checked), **(parameters or {})}
        self.writer = writer or RunWriter(folder, spec=spec, program=program_record(checked), parameters=params)
        self.folder = Path(folder)
        self.layer = 0
        self.winding_layer = False
        self.layer_start_deg: float | None = None
        self.states = {"A": "OFF", "B": "OFF"}

    @classmethod
    def resume(cls, folder: str | Path, checked: CheckedProgram, *, checkpoint_t_s: float, label: str, seq: int,
               faults: list | None = None) -> "RunRecorder":
        """Reopen ``folder`` to go on from checkpoint ``label`` (step ``seq``, machine time
        ``checkpoint_t_s``): signal rows after the checkpoint are dropped (the resumed
        machine starts again from there, so the log stays continuous), every event is
        kept, and a ``program.resume`` event (at the checkpoint's time) marks the break:
        events before it and later than its ``t_s`` belong to the abandoned stretch."""
        from fogwind.runlog import RunReader, RunWriter

        reader = RunReader(folder)
        before = reader.meta.get("outcome") or {"status": "killed", "message": "the run was killed (no outcome)"}
        abandoned = [e for e in reader.events() if e.get("t_s", 0.0) > checkpoint_t_s]
        # rows at or after the checkpoint time are the abandoned stretch's: the machine restarts there
        cut = float(np.nextafter(checkpoint_t_s, -np.inf))
        writer = RunWriter.resume(folder, after_t_s=cut, info={"checkpoint": label, "seq": seq,
                                                               "previous_outcome": before.get("status")})
        self = cls(folder, checked, writer=writer)
        self.previous_outcome = before   # a resume that cannot start keeps it (fogwind.program.run)
        self.writer.event("program.resume", checkpoint_t_s, checkpoint=label, seq=seq,
                          previous_outcome=before.get("status"), previous_message=before.get("message", ""),
                          abandoned_until_t_s=max([e["t_s"] for e in abandoned], default=checkpoint_t_s),
                          abandoned_events=len(abandoned), faults=[list(f) for f in faults or []])
        self.layer = max([int(st.params["index"]) for st in checked.steps[:seq + 1] if st.name == "layer"] or [0])
        return self

    # interpreter events ---------------------------------------------------------------
    def program_event(self, event: dict) -> None:
        """Log an interpreter event (command started, paused, resumed, finished ...) to events.jsonl."""
        data = {k: v for k, v in event.items() if k not in ("event", "t")}
        if event["event"] == "command":
            self.winding_layer = event["command"] == "layer"
            if self.winding_layer:
                self.layer = int(event["params"]["index"])
                self.layer_start_deg = None
        elif event["event"] == "checkpoint":  # completed: keep the machine snapshot a resume restores
            data["snapshot"] = getattr(self.link, "snapshot", None)
            self.writer.flush()  # the signals up to the checkpoint are on disk before it is
        self.writer.event("program." + event["event"], event["t"], **data)

    # machine events (EventSink) ---------------------------------------------------------
    def emit(self, event: dict) -> None:
        """Log a machine event to events.jsonl and follow its state changes (tension states, layers) into
        the signal columns."""
        data = {k: v for k, v in event.items() if k not in ("kind", "time_s")}
        if event["kind"] == "tension_state":
            self.states[event["unit"]] = event["new"]
        elif event["kind"] == "fault":
            self.states = {"A": "OFF", "B": "OFF"}
        self.writer.event(event["kind"], event["time_s"], **_jsonable(data))

    # signals ------------------------------------------------------------------------------
    def signals(self, sig: dict) -> None:
        """One block of the machine's 500 Hz signals, with layer, turn and states added."""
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
        nan = math.nan
        self.writer.append(
            t_s=sig["t_s"], tension_a_g=sig["load_cell_A_g"], tension_b_g=sig["load_cell_B_g"],
            dancer_a_m=units.mm_to_m(np.asarray(sig["dancer_A_mm"])), dancer_b_m=units.mm_to_m(np.asarray(sig["dancer_B_mm"])),
            spool_a_rads=sig.get("spool_A_rads", nan), spool_b_rads=sig.get("spool_B_rads", nan),
            shaft_deg=shaft_deg, layer=self.layer, turn=turn,
            state_a=STATE_CODES[self.states["A"]], state_b=STATE_CODES[self.states["B"]])

    def close(self, result) -> None:
        """Close the run folder with the interpreter's ``result`` (outcome, diagnostics, progress, last
        checkpoint)."""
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

"""The run-folder format: file names, signal columns, units and state codes.

A run folder is what one winding run leaves behind::

    RUN/
      run.json                 spec, program, parameters, software version, outcome
      events.jsonl             one JSON object per line, fsync'd per event
      signals/part-000000.parquet   complete parts, PART_ROWS rows each (the last may be shorter)
      signals/tail-000001.arrows    only while writing or after a crash: the rows after the
                                    last part, as an Arrow IPC stream of 1-second batches

Signals are sampled at ``sample_rate_hz`` (500 Hz by default). Every row has every
column of :data:`SIGNAL_COLUMNS`. Tension is in gram-force, like the thesis's load
cells; the other columns are SI. ``shaft_deg`` is the *unwrapped* main-shaft angle
(it keeps increasing over turns; ``shaft_deg % 360`` is the orientation).
``state_a``/``state_b`` hold codes into :data:`fogwind.vocabulary.TENSION_STATES` (thesis 3.4).
"""

from __future__ import annotations

from fogwind.vocabulary import TENSION_STATES

FORMAT_NAME = "fogwind-run"
FORMAT_VERSION = 1

RUN_JSON = "run.json"
EVENTS_JSONL = "events.jsonl"
SIGNALS_DIR = "signals"
PART_PATTERN = "part-{index:06d}.parquet"
TAIL_PATTERN = "tail-{index:06d}.arrows"

DEFAULT_SAMPLE_RATE_HZ = 500.0
#: rows per tail batch: a killed writer loses at most these (1 s at 500 Hz)
FLUSH_ROWS = 500
#: rows per Parquet part (60 s at 500 Hz): fewer, larger files read fast
PART_ROWS = 30_000

#: name -> (numpy dtype, unit, meaning). Sensor values are float32 (resolution far
#: below the sensors'); time and the unwrapped shaft angle need float64.
SIGNAL_COLUMNS: dict[str, tuple[str, str, str]] = {
    "t_s": ("float64", "s", "time since the start of the run"),
    "tension_a_g": ("float32", "gf", "load-cell tension, supply unit A"),
    "tension_b_g": ("float32", "gf", "load-cell tension, supply unit B"),
    "dancer_a_m": ("float32", "m", "dancer position, unit A (0 = horizontal, down positive: a longer fiber loop, as in fogwind.tension.plant)"),
    "dancer_b_m": ("float32", "m", "dancer position, unit B (0 = horizontal, down positive: a longer fiber loop, as in fogwind.tension.plant)"),
    "spool_a_rads": ("float32", "rad/s", "supply-spool speed, unit A (payout positive)"),
    "spool_b_rads": ("float32", "rad/s", "supply-spool speed, unit B (payout positive)"),
    "shaft_deg": ("float64", "deg", "main-shaft angle, unwrapped (winding sense positive)"),
    "layer": ("int32", "", "layer being wound (1-based; 0 before the first)"),
    "turn": ("int32", "", "turn within the layer (1-based; 0 when not winding)"),
    "state_a": ("int8", "", "tension state of unit A, index into TENSION_STATES"),
    "state_b": ("int8", "", "tension state of unit B, index into TENSION_STATES"),
}

TENSION_COLUMNS = ("tension_a_g", "tension_b_g")
#: columns Parquet dictionary-encodes (few distinct values); noisy float columns are
#: written plain: dictionary encoding them costs 8x the write time and more space
DICTIONARY_COLUMNS = ("layer", "turn", "state_a", "state_b")


def arrow_schema():
    """The pyarrow schema of the signal parts (imported lazily: pyarrow is heavy)."""
    import numpy as np
    import pyarrow as pa

    fields = [pa.field(name, pa.from_numpy_dtype(np.dtype(dt))) for name, (dt, _, _) in SIGNAL_COLUMNS.items()]
    meta = {b"fogwind.format": FORMAT_NAME.encode(), b"fogwind.tension_states": ",".join(TENSION_STATES).encode()}
    return pa.schema(fields, metadata=meta)


def column_units() -> dict[str, str]:
    """Column name -> unit, as recorded in run.json."""
    return {name: unit for name, (_, unit, _) in SIGNAL_COLUMNS.items()}

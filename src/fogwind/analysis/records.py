"""Tension records as a stream of chunks, whatever file they come from.

A record is a sequence of samples at a nominal rate, with one or more tension
channels (gram-force) and, for run folders, auxiliary columns (shaft angle, layer,
turn, tension states). Readers yield :class:`Chunk` objects in time order so that
records far larger than memory can be analysed in one pass.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator, Protocol

import numpy as np


@dataclass
class Chunk:
    """Consecutive samples of a record.

    Attributes
    ----------
    start : int
        Index of the first sample within the record.
    t_s : ndarray
        Sample times in s (from the file's time column, or ``index / rate``).
    channels : dict
        Channel name -> tension in gf (float64; NaN where the file had no value).
    saturated : dict
        Channel name -> bool mask of samples at the ADC's end of range (raw counts only).
    excluded : dict
        Channel name -> bool mask of samples that are valid data but not under
        tension control (a run folder's unit not ACTIVE); left out of statistics.
    aux : dict
        Other columns by name (``shaft_deg``, ``layer``, ``turn``, ``state_a`` ...).
    layer_samples : dict
        Channel name -> bool mask of the samples that enter its per-layer statistics
        (run folders: the unit winding the layer, :func:`fogwind.runlog.layer_stats.winding_mask`);
        a channel without one uses its usable samples.
    """

    start: int
    t_s: np.ndarray
    channels: dict[str, np.ndarray]
    saturated: dict[str, np.ndarray] = field(default_factory=dict)
    excluded: dict[str, np.ndarray] = field(default_factory=dict)
    aux: dict[str, np.ndarray] = field(default_factory=dict)
    layer_samples: dict[str, np.ndarray] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.t_s.size)

    def usable(self, name: str) -> np.ndarray:
        """Mask of samples of channel ``name`` that enter statistics."""
        x = self.channels[name]
        ok = np.isfinite(x)
        if name in self.saturated:
            ok &= ~self.saturated[name]
        if name in self.excluded:
            ok &= ~self.excluded[name]
        return ok


@dataclass
class RecordInfo:
    """What a record is: where from, its nominal rate, channels, and reader notes."""

    source: str
    kind: str  # "run" or "csv"
    sample_rate_hz: float
    channels: list[str]
    has_time_column: bool
    aux: list[str] = field(default_factory=list)
    set_point_g: float | None = None
    notes: list[str] = field(default_factory=list)
    parameters: dict = field(default_factory=dict)
    spec: Any = None  # run folders: run.json's coil spec (None if absent)
    layer_centers_g: dict[str, float] = field(default_factory=dict)  # run folders: per-layer moments' centre
    set_point_source: str = ""  # where set_point_g came from, when the reader knows more than "record"

    def to_json(self) -> dict:
        return {
            "source": self.source,
            "kind": self.kind,
            "sample_rate_hz": self.sample_rate_hz,
            "channels": list(self.channels),
            "has_time_column": self.has_time_column,
            "aux_columns": list(self.aux),
            "set_point_g": self.set_point_g,
            "notes": list(self.notes),
        }


class Record(Protocol):
    """A readable tension record."""

    info: RecordInfo

    def chunks(self) -> Iterator[Chunk]:  # pragma: no cover - protocol
        ...


def open_record(path: str | Path, **options) -> Record:
    """Open a run folder or a DAQ CSV export (see :func:`fogwind.analysis.daq_csv.DaqCsvRecord`)."""
    from fogwind.errors import InputError
    from fogwind.runlog import is_run_folder

    p = Path(path)
    if is_run_folder(p):
        from fogwind.analysis.run_record import RunRecord

        return RunRecord(p, set_point_g=options.get("set_point_g"))
    if p.is_dir():
        raise InputError(f"{p}: a directory without run.json is not a fogwind run folder")
    if not p.exists():
        raise InputError(f"{p}: file not found")
    from fogwind.analysis.daq_csv import DaqCsvRecord

    return DaqCsvRecord(p, **options)


def prefetch(iterator: Iterator, depth: int = 2) -> Iterator:
    """Run ``iterator`` in a background thread, ``depth`` items ahead of the consumer.

    Parsing (pyarrow, which releases the GIL) then overlaps the analysis of the
    previous chunk. Exceptions of the producer are re-raised in the consumer.
    """
    import queue
    import threading

    q: queue.Queue = queue.Queue(maxsize=depth)
    done = object()
    stop = threading.Event()

    def produce() -> None:
        try:
            for item in iterator:
                if stop.is_set():
                    return
                q.put((True, item))
        except BaseException as exc:  # noqa: BLE001 - handed to the consumer
            q.put((False, exc))
            return
        q.put((True, done))

    thread = threading.Thread(target=produce, daemon=True)
    thread.start()
    try:
        while True:
            ok, item = q.get()
            if not ok:
                raise item
            if item is done:
                return
            yield item
    finally:
        stop.set()
        while thread.is_alive():
            try:
                q.get_nowait()
            except queue.Empty:
                thread.join(0.01)


class ArrayRecord:
    """A record held in memory (a twin's run, a test signal), served as one chunk."""

    def __init__(self, t_s: np.ndarray, channels: dict[str, np.ndarray], *, sample_rate_hz: float,
                 source: str = "<array>", set_point_g: float | None = None,
                 aux: dict[str, np.ndarray] | None = None, parameters: dict | None = None) -> None:
        self._t = np.asarray(t_s, dtype=np.float64)
        self._channels = {k: np.asarray(v, dtype=np.float64) for k, v in channels.items()}
        self._aux = dict(aux or {})
        self.info = RecordInfo(source=source, kind="array", sample_rate_hz=float(sample_rate_hz),
                               channels=list(self._channels), has_time_column=True, aux=list(self._aux),
                               set_point_g=set_point_g, parameters=dict(parameters or {}))

    def chunks(self) -> Iterator[Chunk]:
        yield Chunk(start=0, t_s=self._t, channels=self._channels, aux=self._aux)

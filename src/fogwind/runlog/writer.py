"""Writing a run folder while the machine runs, so that a killed process loses little.

Crash safety (SIGKILL, not power loss):

* every event is one line of ``events.jsonl``, written, flushed and ``fsync``'d before
  :meth:`RunWriter.event` returns: no event written before a kill is lost;
* signals are buffered and appended every :data:`~fogwind.runlog.schema.FLUSH_ROWS`
  rows (1 s at 500 Hz) as a batch of an Arrow IPC stream ``signals/tail-NNNNNN.arrows``;
  a kill loses at most the rows not yet flushed;
* every :data:`~fogwind.runlog.schema.PART_ROWS` rows the tail becomes the Parquet part
  ``part-NNNNNN.parquet`` (written to a temporary name and renamed, so a part is either
  whole or absent); the tail of that index is then stale and removed. A reader ignores a
  tail whose part exists, so a kill between the rename and the removal duplicates nothing;
* ``run.json`` is rewritten atomically (temporary file + rename) at open and close; until
  :meth:`RunWriter.close` its ``outcome`` is ``null``.
"""

from __future__ import annotations

import datetime as _dt
import json
import os
import re
import socket
import uuid
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from fogwind import __version__
from fogwind.runlog import schema


def _utc_now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def write_json_atomic(path: Path, payload: Mapping[str, Any]) -> None:
    """Write JSON to ``path`` via a temporary file, fsync and rename (never half-written:
    :func:`fogwind.outputs.write_text`)."""
    from fogwind.outputs import write_text

    write_text(path, json.dumps(payload, indent=2, default=_json_default) + "\n")


def _user() -> str | None:
    """The login name of the process's user (None when the system has none for its uid)."""
    import getpass

    try:
        return getpass.getuser()
    except (KeyError, OSError):
        return None


def _json_default(obj: Any):
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"run log: not JSON serialisable: {type(obj).__name__}")


class RunWriter:
    """Append signals and events to a new run folder; close it with an outcome.

    Parameters
    ----------
    folder : path
        The run folder to create (must not exist or be empty).
    spec, program, parameters : JSON-able
        What was wound (coil spec), the program text or structure, and the run's
        parameters (speeds in dps, tension in g, jog zone in deg, ...), stored in run.json.
    sample_rate_hz : float
        Signal sample rate (500 Hz as on the thesis's DAQ).
    flush_rows, part_rows : int
        Rows per flushed tail batch and per Parquet part (see the module notes).
    fsync_signals : bool
        Also fsync each tail batch (protects against power loss; SIGKILL needs no fsync).

    Notes
    -----
    Use as a context manager: leaving the block by an exception closes the run with
    outcome ``{"status": "error", "message": ...}``.
    """

    def __init__(
        self,
        folder: str | Path,
        *,
        spec: Any = None,
        program: Any = None,
        parameters: Mapping[str, Any] | None = None,
        sample_rate_hz: float = schema.DEFAULT_SAMPLE_RATE_HZ,
        flush_rows: int = schema.FLUSH_ROWS,
        part_rows: int = schema.PART_ROWS,
        fsync_signals: bool = False,
    ) -> None:
        if not sample_rate_hz > 0:
            raise ValueError(f"sample_rate_hz must be > 0 (got {sample_rate_hz})")
        if not 0 < flush_rows <= part_rows:
            raise ValueError("need 0 < flush_rows <= part_rows")
        folder = Path(folder)
        if folder.exists() and any(folder.iterdir()):
            raise FileExistsError(f"{folder}: run folder exists and is not empty")
        (folder / schema.SIGNALS_DIR).mkdir(parents=True, exist_ok=True)
        meta: dict[str, Any] = {
            "format": schema.FORMAT_NAME,
            "format_version": schema.FORMAT_VERSION,
            "software_version": __version__,
            "created_utc": _utc_now(),
            # who and where, for the coil database (fogwind.coildb): a run's own id, the host and the user
            "run_id": uuid.uuid4().hex,
            "host": socket.gethostname(),
            "user": _user(),
            "sample_rate_hz": float(sample_rate_hz),
            "columns": schema.column_units(),
            "tension_states": list(schema.TENSION_STATES),
            "spec": spec,
            "program": program,
            "parameters": dict(parameters or {}),
            "outcome": None,
        }
        self._setup(folder, meta, flush_rows, part_rows, fsync_signals)

    def _setup(self, folder: Path, meta: dict[str, Any], flush_rows: int, part_rows: int,
               fsync_signals: bool, part_index: int = 0, rows_total: int = 0) -> None:
        self.folder = folder
        self.flush_rows = int(flush_rows)
        self.part_rows = int(part_rows)
        self.fsync_signals = fsync_signals
        self._meta = meta
        write_json_atomic(self.folder / schema.RUN_JSON, self._meta)
        self._events = (self.folder / schema.EVENTS_JSONL).open("a", encoding="utf-8")
        self._part_index = part_index
        self._rows_total = rows_total
        self._pending: list[dict[str, np.ndarray]] = []  # not yet in the tail
        self._pending_rows = 0
        self._tail_batches: list[Any] = []  # record batches of the current part
        self._tail_rows = 0
        self._tail_file = None
        self._tail_stream = None
        self._last_t = None
        self.closed = False
        import pyarrow as pa

        self._pa = pa
        self._schema = schema.arrow_schema()

    @classmethod
    def resume(cls, folder: str | Path, *, after_t_s: float | None = None, flush_rows: int = schema.FLUSH_ROWS,
               part_rows: int = schema.PART_ROWS, fsync_signals: bool = False,
               info: Mapping[str, Any] | None = None) -> "RunWriter":
        """Reopen a run folder (closed, or left by a killed writer) to append to it.

        Every readable signal row is kept (a cut tail up to its last whole batch), except
        rows after ``after_t_s`` when given (e.g. the last checkpoint: the run continues
        from there, so time keeps increasing). The rows of the last, partial part are
        moved back into the tail; a torn last event line is dropped; every earlier event
        is kept. run.json gets ``outcome: null`` again and a ``resumes`` entry (with
        ``info`` merged in: what the caller wants said about the resume).
        """
        import pyarrow.parquet as pq

        from fogwind.runlog.reader import RunReader

        folder = Path(folder)
        reader = RunReader(folder)
        meta = dict(reader.meta)
        sig = folder / schema.SIGNALS_DIR
        kept_parts, rows_total, carry = 0, 0, []
        cut = np.inf if after_t_s is None else float(after_t_s)
        parts = reader.part_rows()
        for idx, table in enumerate(reader.iter_tables()):
            t = table.column("t_s").to_numpy()
            is_whole_part = idx < len(parts) and not carry and t.size and t[-1] <= cut
            if is_whole_part:
                kept_parts += 1
                rows_total += t.size
            else:
                carry.append(table.slice(0, int(np.searchsorted(t, cut, side="right"))))
        for p in list(sig.iterdir()):  # everything after the kept parts is rewritten
            m = re.match(r"^(part|tail)-(\d{6})\.(parquet|arrows)(\.tmp)?$", p.name)
            if m and (int(m.group(2)) >= kept_parts or m.group(4)):
                p.unlink()
        events = folder / schema.EVENTS_JSONL
        if events.is_file():
            text = events.read_text(encoding="utf-8", errors="replace")
            if text and not text.endswith("\n"):
                events.write_text(text[: text.rfind("\n") + 1], encoding="utf-8")
        meta["outcome"] = None
        meta.setdefault("resumes", []).append({"resumed_utc": _utc_now(), "after_t_s": after_t_s,
                                               "rows_kept": rows_total + sum(c.num_rows for c in carry),
                                               **dict(info or {})})
        self = cls.__new__(cls)
        self._setup(folder, meta, flush_rows, part_rows, fsync_signals, part_index=kept_parts, rows_total=rows_total)
        last = None
        if kept_parts:
            last = float(pq.read_table(sig / schema.PART_PATTERN.format(index=kept_parts - 1),
                                       columns=["t_s"]).column("t_s")[-1].as_py())
        self._last_t = last
        for table in carry:
            if table.num_rows:
                self.append(**{c: table.column(c).to_numpy() for c in schema.SIGNAL_COLUMNS})
        return self

    # ---- signals -------------------------------------------------------------------
    def append(self, **columns: Any) -> None:
        """Append a block of rows: every column of SIGNAL_COLUMNS as an equal-length array.

        Scalars are broadcast (e.g. ``layer=3``). Time must increase across blocks.
        """
        self._check_open()
        missing = [c for c in schema.SIGNAL_COLUMNS if c not in columns]
        unknown = [c for c in columns if c not in schema.SIGNAL_COLUMNS]
        if missing or unknown:
            raise ValueError(f"run log: missing columns {missing}, unknown columns {unknown}")
        t = np.asarray(columns["t_s"], dtype=np.float64).ravel()
        n = t.size
        if n == 0:
            return
        block = {}
        for name, (dtype, _, _) in schema.SIGNAL_COLUMNS.items():
            arr = np.asarray(columns[name])
            arr = np.broadcast_to(arr, (n,)) if arr.ndim == 0 else arr.ravel()
            if arr.size != n:
                raise ValueError(f"run log: column {name} has {arr.size} rows, t_s has {n}")
            block[name] = np.ascontiguousarray(arr, dtype=dtype)
        if (self._last_t is not None and t[0] <= self._last_t) or np.any(np.diff(t) <= 0):
            raise ValueError("run log: t_s must increase strictly")
        self._last_t = float(t[-1])
        self._pending.append(block)
        self._pending_rows += n
        while True:
            take = min(self.part_rows - self._tail_rows, self.flush_rows)
            if self._pending_rows < take:
                break
            self._flush_rows(take)

    def _take_pending(self, n: int) -> dict[str, np.ndarray]:
        if len(self._pending) == 1:
            merged = self._pending[0]
        else:
            merged = {k: np.concatenate([b[k] for b in self._pending]) for k in schema.SIGNAL_COLUMNS}
        head = {k: v[:n] for k, v in merged.items()}
        rest = {k: v[n:] for k, v in merged.items()}
        self._pending_rows -= n
        self._pending = [rest] if self._pending_rows else []
        return head

    def _flush_rows(self, n: int) -> None:
        """Move ``n`` pending rows into the tail stream; roll the part when it is full."""
        if n <= 0:
            return
        rows = self._take_pending(n)
        batch = self._pa.record_batch([self._pa.array(rows[k]) for k in schema.SIGNAL_COLUMNS], schema=self._schema)
        if self._tail_stream is None:
            path = self.folder / schema.SIGNALS_DIR / schema.TAIL_PATTERN.format(index=self._part_index)
            self._tail_file = path.open("wb")
            self._tail_stream = self._pa.ipc.new_stream(self._tail_file, self._schema)
        self._tail_stream.write_batch(batch)
        self._tail_file.flush()
        if self.fsync_signals:
            os.fsync(self._tail_file.fileno())
        self._tail_batches.append(batch)
        self._tail_rows += n
        self._rows_total += n
        if self._tail_rows >= self.part_rows:
            self._write_part()

    def _write_part(self) -> None:
        import pyarrow.parquet as pq

        if not self._tail_batches:
            return
        table = self._pa.Table.from_batches(self._tail_batches, schema=self._schema)
        sig = self.folder / schema.SIGNALS_DIR
        final = sig / schema.PART_PATTERN.format(index=self._part_index)
        from fogwind.outputs import atomic

        with atomic(final) as tmp:   # parts are written whole: a reader never sees half of one
            pq.write_table(table, tmp, use_dictionary=list(schema.DICTIONARY_COLUMNS))
        self._tail_stream.close()
        self._tail_file.close()
        (sig / schema.TAIL_PATTERN.format(index=self._part_index)).unlink(missing_ok=True)
        self._tail_stream = self._tail_file = None
        self._tail_batches = []
        self._tail_rows = 0
        self._part_index += 1

    def flush(self) -> None:
        """Write every pending row to the tail now (a short batch): after this returns, a
        kill loses no row appended so far. Use it before recording an event that says
        the signals up to it are complete (a checkpoint)."""
        self._check_open()
        while self._pending_rows:
            self._flush_rows(min(self._pending_rows, self.part_rows - self._tail_rows))

    # ---- events --------------------------------------------------------------------
    def event(self, kind: str, t_s: float, **data: Any) -> None:
        """Append one event ``{"t_s", "kind", **data}``; on disk (fsync'd) when this returns."""
        self._check_open()
        record = {"t_s": float(t_s), "kind": str(kind), **data}
        self._events.write(json.dumps(record, default=_json_default, allow_nan=False) + "\n")
        self._events.flush()
        os.fsync(self._events.fileno())

    # ---- closing -------------------------------------------------------------------
    @property
    def rows_written(self) -> int:
        """Rows handed to :meth:`append` so far (flushed or pending)."""
        return self._rows_total + self._pending_rows

    def close(self, status: str = "completed", message: str = "", **summary: Any) -> None:
        """Flush every row into Parquet and record the outcome in run.json."""
        if self.closed:
            return
        self._flush_rows(self._pending_rows)
        self._write_part()
        self._events.close()
        self._meta["outcome"] = {
            "status": status,
            "message": message,
            "ended_utc": _utc_now(),
            "rows": self._rows_total,
            "t_end_s": self._last_t,
            **summary,
        }
        write_json_atomic(self.folder / schema.RUN_JSON, self._meta)
        self.closed = True

    def _check_open(self) -> None:
        if self.closed:
            raise RuntimeError(f"{self.folder}: run writer is closed")

    def __enter__(self) -> "RunWriter":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close("completed")
        else:
            self.close("error", f"{exc_type.__name__}: {exc}")

"""Reading a run folder, whole or cut short by a crash, and saying what was missing."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any, Iterator, Sequence

import numpy as np

from fogwind.errors import InputError
from fogwind.runlog import schema

_PART_RE = re.compile(r"^part-(\d{6})\.parquet$")
_TAIL_RE = re.compile(r"^tail-(\d{6})\.arrows$")


def is_run_folder(path: str | Path) -> bool:
    """True when ``path`` is a directory holding a run.json."""
    p = Path(path)
    return p.is_dir() and (p / schema.RUN_JSON).is_file()


class RunReader:
    """A run folder opened for reading.

    Attributes
    ----------
    meta : dict
        run.json as written (spec, program, parameters, outcome, sample_rate_hz ...).
    notes : list of str
        What is incomplete: no outcome (killed writer), a truncated tail or part,
        a missing part, a torn last event line. Empty for a cleanly closed run.
    damage : list of str
        The notes that a crash cannot explain: a Parquet part missing from the
        sequence or unreadable (parts are written whole, by rename; only the tail is
        cut by a kill). Readers that must not report on part of a run refuse these.
    """

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        self.notes: list[str] = []
        self.damage: list[str] = []
        self._parts: list[Path] = []
        self._tail: Path | None = None
        run_json = self.folder / schema.RUN_JSON
        if not self.folder.is_dir():
            raise InputError(f"{self.folder}: not a directory (expected a fogwind run folder)")
        if not run_json.is_file():
            raise InputError(f"{run_json}: missing: {self.folder} is not a fogwind run folder")
        try:
            self.meta = json.loads(run_json.read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise InputError(f"{run_json}: not valid JSON ({exc})") from None
        if not isinstance(self.meta, dict) or self.meta.get("format") != schema.FORMAT_NAME:
            raise InputError(f"{run_json}: key format: expected {schema.FORMAT_NAME!r}")
        rate = self.meta.get("sample_rate_hz")
        if not isinstance(rate, (int, float)) or not rate > 0:
            raise InputError(f"{run_json}: key sample_rate_hz: must be a number > 0 (got {rate!r})")
        if self.meta.get("outcome") is None:
            self.notes.append("run.json has no outcome: the writer was killed or is still running")
        self._scan_signals()

    # ---- metadata ------------------------------------------------------------------
    @property
    def sample_rate_hz(self) -> float:
        """Signal sample rate [Hz]."""
        return float(self.meta["sample_rate_hz"])

    @property
    def parameters(self) -> dict[str, Any]:
        """The run's winding parameters as run.json records them (set tension [g], speed [dps] ...)."""
        return dict(self.meta.get("parameters") or {})

    @property
    def outcome(self) -> dict[str, Any] | None:
        """The run's outcome from run.json (None while running or after a kill)."""
        return self.meta.get("outcome")

    @property
    def truncated(self) -> bool:
        """True when the folder ends before a clean close (see :attr:`notes`)."""
        return bool(self.notes)

    def _scan_signals(self) -> None:
        sig = self.folder / schema.SIGNALS_DIR
        parts: dict[int, Path] = {}
        tails: dict[int, Path] = {}
        if sig.is_dir():
            for p in sig.iterdir():
                if m := _PART_RE.match(p.name):
                    parts[int(m.group(1))] = p
                elif m := _TAIL_RE.match(p.name):
                    tails[int(m.group(1))] = p
        expected = 0
        for idx in sorted(parts):
            if idx != expected:
                self._note(f"{sig}: part {expected:06d} is missing; signals end at part {expected - 1:06d}",
                           damage=f"{sig}: part {expected:06d} is missing")
                break
            self._parts.append(parts[idx])
            expected += 1
        self._tail = tails.get(expected) if expected == len(parts) else None
        if self._tail is not None:
            self.notes.append(f"{self._tail}: unfinished signal tail (the run was not closed)")

    # ---- signals -------------------------------------------------------------------
    def iter_tables(self, columns: Sequence[str] | None = None) -> Iterator[Any]:
        """Yield pyarrow Tables of signal rows in time order, part by part, then the tail.

        A part or tail that cannot be read completely ends the iteration after the rows
        that could be read; the reason is appended to :attr:`notes`.
        """
        import pyarrow as pa
        import pyarrow.parquet as pq

        cols = list(columns) if columns is not None else None
        for part in self._parts:
            try:
                table = pq.read_table(part, columns=cols)
            except (pa.ArrowInvalid, OSError) as exc:
                self._note(f"{part}: unreadable part ({exc}); signals end before it",
                           damage=f"{part}: not a readable Parquet part ({str(exc).splitlines()[0]})")
                return
            if self._lacks_columns(part, table, cols):
                return
            yield table
        if self._tail is None:
            return
        rows = 0
        try:
            with pa.ipc.open_stream(self._tail) as stream:
                for batch in stream:
                    rows += batch.num_rows
                    table = pa.Table.from_batches([batch])
                    if self._lacks_columns(self._tail, table, cols):
                        return
                    yield table.select(cols) if cols is not None else table
        except (pa.ArrowInvalid, OSError) as exc:
            self._note(f"{self._tail}: truncated after {rows} rows ({exc}); signals end there")

    def _lacks_columns(self, path: Path, table: Any, cols: list[str] | None) -> bool:
        """True (and noted as damage) when ``table`` lacks a signal column asked for (all: None)."""
        missing = [c for c in (cols or schema.SIGNAL_COLUMNS) if c not in table.column_names]
        if missing:
            self._note(f"{path}: no column {', '.join(missing)}; signals end before it",
                       damage=f"{path}: not a fogwind signal file (no column {', '.join(missing)})")
        return bool(missing)

    def iter_blocks(self, columns: Sequence[str] | None = None) -> Iterator[dict[str, np.ndarray]]:
        """Like :meth:`iter_tables`, as dicts of numpy arrays."""
        for table in self.iter_tables(columns):
            yield {name: table.column(name).to_numpy() for name in table.column_names}

    def read_signals(self, columns: Sequence[str] | None = None) -> dict[str, np.ndarray]:
        """All (readable) signal rows at once, as numpy arrays."""
        blocks = list(self.iter_blocks(columns))
        names = list(columns) if columns is not None else list(schema.SIGNAL_COLUMNS)
        if not blocks:
            return {n: np.empty(0, dtype=schema.SIGNAL_COLUMNS[n][0]) for n in names}
        return {n: np.concatenate([b[n] for b in blocks]) for n in names}

    def part_rows(self) -> list[int]:
        """Rows per complete Parquet part (from the footers; nothing else is read)."""
        import pyarrow.parquet as pq

        out = []
        for part in self._parts:
            try:
                out.append(pq.ParquetFile(part).metadata.num_rows)
            except Exception:  # noqa: BLE001 - reported by iter_tables when read
                break
        return out

    # ---- events --------------------------------------------------------------------
    def events(self) -> list[dict[str, Any]]:
        """Every event of events.jsonl in order. A torn last line (killed writer) is skipped
        and noted; a malformed line elsewhere is an InputError naming its line number."""
        path = self.folder / schema.EVENTS_JSONL
        if not path.is_file():
            self._note(f"{path}: missing; no events")
            return []
        lines = path.read_text(encoding="utf-8", errors="replace").split("\n")
        out = []
        for i, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            try:
                obj = json.loads(line)
            except json.JSONDecodeError:
                if i == len(lines):  # no newline after it: written half when killed
                    self._note(f"{path}:{i}: torn last event line skipped")
                    break
                raise InputError(f"{path}:{i}: not a JSON object") from None
            if not isinstance(obj, dict) or "kind" not in obj or "t_s" not in obj:
                raise InputError(f"{path}:{i}: an event needs keys 't_s' and 'kind'")
            out.append(obj)
        return out

    def state_name(self, code: int) -> str:
        """Name of a tension-state code of the state columns."""
        names = self.meta.get("tension_states") or schema.TENSION_STATES
        return names[int(code)] if 0 <= int(code) < len(names) else f"state{int(code)}"

    def _note(self, text: str, damage: str | None = None) -> None:
        """Add ``text`` to :attr:`notes` (once); ``damage``, if given, to :attr:`damage`."""
        if text not in self.notes:
            self.notes.append(text)
        if damage is not None and damage not in self.damage:
            self.damage.append(damage)

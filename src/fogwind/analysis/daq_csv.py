"""DAQ CSV exports: a time column or a sample rate; grams or raw counts; 1-2 channels.

Accepted layout: optional leading comment lines ``# key = value`` (``sample_rate_hz``,
``set_point_g``, ``offset_counts``, ``gain_g_per_count``), one header line, then one row
per sample. Column roles:

* time: ``--time-column`` or the first of ``t_s``, ``time_s``, ``time``, ``t``;
  without one a sample rate is required and times are ``index / rate``;
* tension: ``--column`` (repeatable, at most two) or every column whose name contains
  ``tension`` or ``load``; a name containing ``count`` (or ``--counts``) means raw ADC
  counts, converted with :class:`~fogwind.analysis.calibration.CountsCalibration`;
* ``shaft_deg`` if present (the main-shaft angle, for matching events).

The file is read in blocks (pyarrow's streaming CSV reader in a background thread), so
its size is not limited by memory.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Iterator, Sequence

import numpy as np

from fogwind.analysis.calibration import CountsCalibration
from fogwind.analysis.records import Chunk, RecordInfo, prefetch
from fogwind.errors import InputError

TIME_NAMES = ("t_s", "time_s", "time", "t")
AUX_NAMES = ("shaft_deg",)
HEADER_KEYS = ("sample_rate_hz", "set_point_g", "offset_counts", "gain_g_per_count")


def _read_preamble(path: Path) -> tuple[int, dict[str, float], list[str]]:
    """Comment lines before the header (count and ``key = value`` pairs) and the header."""
    meta: dict[str, float] = {}
    n_comments = 0
    with path.open("r", encoding="utf-8", errors="replace", newline="") as fh:
        for line in fh:
            stripped = line.strip()
            if stripped.startswith("#"):
                n_comments += 1
                body = stripped.lstrip("#").strip()
                for sep in ("=", ":"):
                    if sep in body:
                        key, _, value = body.partition(sep)
                        key = key.strip()
                        if key in HEADER_KEYS:
                            try:
                                meta[key] = float(value.strip())
                            except ValueError:
                                raise InputError(
                                    f"{path}:{n_comments}: header {key}: {value.strip()!r} is not a number"
                                ) from None
                        break
                continue
            if not stripped:
                n_comments += 1
                continue
            header = next(csv.reader([line]))
            return n_comments, meta, [h.strip() for h in header]
    raise InputError(f"{path}: empty file (no header line and no data)")


class DaqCsvRecord:
    """A DAQ CSV export read as a stream of :class:`Chunk` (see the module notes).

    Parameters
    ----------
    path : path
    columns : sequence of str, optional
        Tension columns (at most two). Default: found by name.
    time_column : str, optional
    sample_rate_hz : float, optional
        Required without a time column; with one, the nominal rate (default: from it).
    counts : bool, optional
        The tension columns hold raw ADC counts (default: a name containing ``count``).
    gain_g_per_count, offset_counts, adc_bits, signed_counts :
        The counts calibration (:class:`CountsCalibration`); ``signed_counts`` None means
        signed if the first block has a negative count.
    set_point_g : float, optional
        Tension set point for excursions (default: the header's, else none).
    block_size : int
        Bytes per parsed block.
    """

    def __init__(
        self,
        path: str | Path,
        *,
        columns: Sequence[str] | None = None,
        time_column: str | None = None,
        sample_rate_hz: float | None = None,
        counts: bool | None = None,
        gain_g_per_count: float | None = None,
        offset_counts: float | None = None,
        adc_bits: int = 16,
        signed_counts: bool | None = None,
        set_point_g: float | None = None,
        block_size: int = 1 << 20,
    ) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            raise InputError(f"{self.path}: file not found")
        size = self.path.stat().st_size
        if size == 0:
            raise InputError(f"{self.path}: empty file (no header line and no data)")
        from fogwind import limits

        limits.check("daq_file_bytes", size, str(self.path))   # before a single row is parsed
        self._skip, meta, self.header = _read_preamble(self.path)
        self.block_size = int(block_size)
        names = self.header
        if len(set(names)) != len(names):
            raise InputError(f"{self.path}: header has duplicate column names: {names}")

        if time_column is not None and time_column not in names:
            raise InputError(f"{self.path}: no time column {time_column!r} (columns: {', '.join(names)})")
        self.time_column = time_column or next((n for n in TIME_NAMES if n in names), None)

        if columns:
            columns = list(columns)
            for c in columns:
                if c not in names:
                    raise InputError(f"{self.path}: no column {c!r} (columns: {', '.join(names)})")
        else:
            columns = [
                n for n in names
                if n != self.time_column and n not in AUX_NAMES
                and any(k in n.lower() for k in ("tension", "load", "count"))
            ]
        if not columns:
            raise InputError(
                f"{self.path}: no tension column (columns: {', '.join(names)}); "
                "name one with --column or call it e.g. tension_g"
            )
        if len(columns) > 2:
            raise InputError(f"{self.path}: {len(columns)} tension columns {columns}; at most two (choose with --column)")
        self.columns = columns

        rate = sample_rate_hz if sample_rate_hz is not None else meta.get("sample_rate_hz")
        if rate is not None and not (np.isfinite(rate) and rate > 0):
            raise InputError(f"{self.path}: sample rate must be > 0 (got {rate:g})")
        if rate is None and self.time_column is None:
            raise InputError(
                f"{self.path}: no time column ({'/'.join(TIME_NAMES)}) and no sample rate; give --rate HZ"
            )

        self.counts = any("count" in c.lower() for c in columns) if counts is None else counts
        self.calibration: CountsCalibration | None = None
        self._signed = signed_counts
        self._adc_bits = adc_bits
        if self.counts:
            gain = gain_g_per_count if gain_g_per_count is not None else meta.get("gain_g_per_count")
            if gain is None or gain == 0 or not np.isfinite(gain):
                raise InputError(
                    f"{self.path}: columns {columns} hold raw counts and need a calibration: "
                    "--gain G_PER_COUNT (non-zero) and --offset COUNTS"
                )
            self._gain = float(gain)
            self._offset = float(offset_counts if offset_counts is not None else meta.get("offset_counts", 0.0))
        self.aux_columns = [n for n in AUX_NAMES if n in names]
        self._used = ([self.time_column] if self.time_column else []) + columns + self.aux_columns

        first = self._first_block()
        if first.num_rows == 0:
            raise InputError(f"{self.path}: no data rows after the header")
        if self.time_column:
            t = first.column(self.time_column).to_numpy(zero_copy_only=False)
            dt = np.diff(t[np.isfinite(t)])
            med = float(np.median(dt)) if dt.size else 0.0
            if not med > 0:
                raise InputError(
                    f"{self.path}: column {self.time_column}: time does not increase, sample rate would be zero"
                )
            rate = rate if rate is not None else round(1.0 / med, 6)
        if self.counts and self._signed is None:
            self._signed = bool(any(np.nanmin(first.column(c).to_numpy(zero_copy_only=False)) < 0 for c in columns))
        if self.counts:
            self.calibration = CountsCalibration(self._gain, self._offset, self._adc_bits, bool(self._signed))
        notes = []
        if self.counts:
            lo, hi = self.calibration.count_range
            notes.append(
                f"raw counts: tension = (counts - {self._offset:g}) * {self._gain:g} g; saturated at {lo} or {hi}"
            )
        set_point = set_point_g if set_point_g is not None else meta.get("set_point_g")
        self.info = RecordInfo(
            source=str(self.path),
            kind="csv",
            sample_rate_hz=float(rate),
            channels=[self._channel_name(c) for c in columns],
            has_time_column=self.time_column is not None,
            aux=list(self.aux_columns),
            set_point_g=set_point,
            notes=notes,
        )

    def estimated_samples(self) -> int:
        """Rows in the file, estimated from its size and the length of its first lines."""
        with self.path.open("rb") as fh:
            head = fh.read(1 << 16)
        lines = head.split(b"\n")[self._skip + 1 : -1]
        if not lines:
            return 0
        return int(self.path.stat().st_size / (sum(len(x) + 1 for x in lines) / len(lines)))

    def _channel_name(self, column: str) -> str:
        return column if not self.counts else column + "->g"

    def _reader(self, block_size: int | None = None):
        import pyarrow as pa
        import pyarrow.csv as pc

        return pc.open_csv(
            self.path,
            read_options=pc.ReadOptions(skip_rows=self._skip, block_size=block_size or self.block_size),
            convert_options=pc.ConvertOptions(
                include_columns=self._used, column_types={c: pa.float64() for c in self._used}
            ),
        )

    def _first_block(self):
        import pyarrow as pa

        try:
            reader = self._reader(block_size=1 << 16)
            return reader.read_next_batch()
        except StopIteration:
            return pa.table({c: pa.array([], pa.float64()) for c in self._used})
        except pa.ArrowInvalid as exc:
            raise self._locate_bad_value(exc) from None

    def _locate_bad_value(self, exc: Exception) -> InputError:
        """Find the first non-numeric cell of a used column (only on the error path)."""
        idx = {name: self.header.index(name) for name in self._used}
        with self.path.open("r", encoding="utf-8", errors="replace", newline="") as fh:
            for _ in range(self._skip + 1):
                next(fh, None)
            for lineno, row in enumerate(csv.reader(fh), start=self._skip + 2):
                if len(row) != len(self.header):
                    return InputError(
                        f"{self.path}:{lineno}: expected {len(self.header)} columns, found {len(row)}"
                    )
                for name, i in idx.items():
                    cell = row[i].strip()
                    if cell in ("", "NaN", "nan", "NA", "null", "N/A", "-nan"):
                        continue
                    try:
                        float(cell)
                    except ValueError:
                        return InputError(f"{self.path}:{lineno}: column {name}: {cell!r} is not a number")
        return InputError(f"{self.path}: unreadable CSV ({str(exc).splitlines()[0]})")

    def _batches(self) -> Iterator:
        import pyarrow as pa

        reader = self._reader()
        while True:
            try:
                batch = reader.read_next_batch()
            except StopIteration:
                return
            except pa.ArrowInvalid as exc:
                raise self._locate_bad_value(exc) from None
            yield batch

    def chunks(self) -> Iterator[Chunk]:
        """Yield the record in blocks of about ``block_size`` bytes of text."""
        start = 0
        rate = self.info.sample_rate_hz
        for batch in prefetch(self._batches()):
            n = batch.num_rows
            if n == 0:
                continue
            if self.time_column:
                t = batch.column(self.time_column).to_numpy(zero_copy_only=False)
            else:
                t = (start + np.arange(n)) / rate
            channels, saturated = {}, {}
            for col in self.columns:
                raw = batch.column(col).to_numpy(zero_copy_only=False)
                name = self._channel_name(col)
                if self.calibration is not None:
                    saturated[name] = self.calibration.saturated(raw)
                    channels[name] = self.calibration.to_grams(raw)
                else:
                    channels[name] = raw
            aux = {c: batch.column(c).to_numpy(zero_copy_only=False) for c in self.aux_columns}
            yield Chunk(start=start, t_s=t, channels=channels, saturated=saturated, aux=aux)
            start += n


def write_daq_csv(path: str | Path, columns: dict[str, np.ndarray], *, comments: dict[str, float] | None = None) -> Path:
    """Write a DAQ-style CSV (comment preamble, header, rows): for tests, benchmarks, examples.

    Floats are written in their shortest exact form: round them first for a compact file.
    """
    import pyarrow as pa
    import pyarrow.csv as pc

    path = Path(path)
    with path.open("wb") as fh:
        for key, value in (comments or {}).items():
            fh.write(f"# {key} = {value}\n".encode())
        table = pa.table({k: np.asarray(v) for k, v in columns.items()})
        pc.write_csv(table, fh, write_options=pc.WriteOptions(quoting_style="none"))
    return path

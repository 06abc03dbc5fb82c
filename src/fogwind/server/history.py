"""The server's history of every displayed signal: ring buffers at the display rate.

The twin's signals arrive at 500 Hz in blocks; the history keeps one sample every
``1 / rate_hz`` seconds of machine time (the first sample at or after each multiple of
the period, on the server's machine clock) for the last ``seconds`` of machine time, so a
console that connects late, or reconnects, draws the past. Full-rate data stays in the run
folder. Every sample has a sequence number (counting from 1 since the server started):
a subscriber asks for what came after the last one it has.

Signals (units in their names): ``t_s`` (the server's machine clock), ``tension_A_g``,
``tension_B_g`` (load cells, as the controller reads them), ``set_A_g``, ``set_B_g``
(set points), ``dancer_A_mm``, ``dancer_B_mm``, ``shaft_dps``.
"""

from __future__ import annotations

import math
import threading

import numpy as np

SIGNALS = ("t_s", "tension_A_g", "tension_B_g", "set_A_g", "set_B_g", "dancer_A_mm", "dancer_B_mm", "shaft_dps")
DISPLAY_RATE_HZ = 10.0
KEEP_S = 1800.0   # 30 min of machine time (the console promises at least 20)


class History:
    """Ring buffers of :data:`SIGNALS` (thread-safe: the machine thread adds, the server reads)."""

    def __init__(self, rate_hz: float = DISPLAY_RATE_HZ, seconds: float = KEEP_S):
        self.rate_hz = float(rate_hz)
        self.capacity = int(math.ceil(rate_hz * seconds))
        self._data = {name: np.full(self.capacity, np.nan) for name in SIGNALS}
        self._lock = threading.Lock()
        self.seq = 0                   # samples added so far (the last one's sequence number)
        self._next_cell = -math.inf    # the next sample is the first in this display period (or later)

    def add_block(self, t_s: np.ndarray, columns: dict[str, np.ndarray | float]) -> int:
        """Take the samples of one block that fall on the display grid; returns how many.

        ``t_s``: the block's sample times on the server's machine clock [s], increasing;
        ``columns``: each other signal, an array like ``t_s`` or one value for the block.
        """
        t_s = np.asarray(t_s, dtype=float)
        if t_s.shape[0] == 0:
            return 0
        grid = np.floor(t_s * self.rate_hz + 1e-6)   # the display period of each sample (1e-6: rounding)
        if grid[0] < self._next_cell - 1:   # the clock went back (it should not): start the grid again
            self._next_cell = -math.inf
        # the first sample of each period not sampled yet
        keep = np.flatnonzero(np.concatenate([[True], np.diff(grid) > 0]) & (grid >= self._next_cell))
        if keep.shape[0] == 0:
            return 0
        rows = {"t_s": t_s[keep]}
        for name in SIGNALS[1:]:
            value = columns.get(name, np.nan)
            arr = np.asarray(value, dtype=float)
            rows[name] = arr[keep] if arr.ndim else np.full(keep.shape[0], float(arr))
        n = keep.shape[0]
        with self._lock:
            idx = (self.seq + np.arange(n)) % self.capacity
            for name, values in rows.items():
                self._data[name][idx] = values
            self.seq += n
        self._next_cell = grid[keep[-1]] + 1
        return n

    def since(self, after_seq: int, signals: tuple[str, ...] = SIGNALS, max_points: int | None = None) -> dict:
        """The samples after sequence number ``after_seq`` still held: ``{"seq": last, "from_seq",
        signal: [...]}`` (NaN as None). ``max_points``: keep every k-th so at most that many
        (the last always kept)."""
        with self._lock:
            last = self.seq
            start = max(after_seq, last - self.capacity, 0)
            n = last - start
            idx = (start + np.arange(n)) % self.capacity
            if max_points is not None and n > max_points > 0:
                pick = np.unique(np.linspace(0, n - 1, max_points).round().astype(int))
                idx = idx[pick]
            out = {name: self._data[name][idx] for name in signals if name in self._data}
        return {"seq": last, "from_seq": start, **{k: _jsonable(v) for k, v in out.items()}}

    def query(self, since_t_s: float | None = None, signals: tuple[str, ...] = SIGNALS,
              max_points: int | None = None) -> dict:
        """The samples at or after machine time ``since_t_s`` (None: all held), as :meth:`since`."""
        with self._lock:
            last = self.seq
            start = max(last - self.capacity, 0)
            idx = (start + np.arange(last - start)) % self.capacity
            t = self._data["t_s"][idx]
        if since_t_s is not None:
            first = int(np.searchsorted(t, since_t_s, side="left"))
            start += first
        return self.since(start, signals, max_points)


def _jsonable(values: np.ndarray) -> list:
    """Floats rounded to 4 decimals (far below the sensors' resolution), NaN as None."""
    rounded = np.round(values.astype(float), 4)
    if not np.isnan(rounded).any():
        return rounded.tolist()
    return [None if math.isnan(v) else v for v in rounded.tolist()]

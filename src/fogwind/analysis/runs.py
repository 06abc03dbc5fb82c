"""Runs of consecutive flagged samples (NaNs, saturation, excursions) found in a stream.

A run may span chunk boundaries. The collector counts every run and its duration and
keeps the first ``keep`` runs and the ``largest`` ones (by peak |value|) in detail, so
a record with a million excursions still reports in constant memory.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Run:
    """One run: first and last sample (row index and time), samples, peak |value|."""

    start_row: int
    end_row: int  # inclusive
    start_s: float
    end_s: float
    n: int
    peak: float

    def to_json(self, dt_s: float) -> dict:
        return {
            "start_s": self.start_s,
            "end_s": self.end_s,
            "duration_s": self.end_s - self.start_s + dt_s,
            "start_row": self.start_row,
            "samples": self.n,
            "peak": self.peak,
        }


class RunCollector:
    """Accumulate runs of a boolean mask over chunks.

    Parameters
    ----------
    dt_s : float
        Nominal sample interval; a run of n samples lasts ``end - start + dt``.
    keep, largest : int
        How many first runs and largest runs to keep in detail.
    """

    def __init__(self, dt_s: float, keep: int = 50, largest: int = 10) -> None:
        self.dt_s = float(dt_s)
        self.keep = keep
        self.largest_n = largest
        self.samples = 0
        self.count = 0
        self.duration_s = 0.0
        self.first: list[Run] = []
        self.largest: list[Run] = []
        self._open: Run | None = None

    def update(self, mask: np.ndarray, t: np.ndarray, start: int, value: np.ndarray | None = None) -> None:
        """Add a chunk: ``mask`` flags samples; ``value`` (|.| taken) gives each run's peak."""
        n = mask.size
        if n == 0:
            return
        mask = np.asarray(mask, dtype=bool)
        if self._open is None and not mask.any():
            return
        self.samples += int(np.count_nonzero(mask))
        edges = np.diff(np.concatenate(([0], mask.view(np.int8), [0])))
        s = np.flatnonzero(edges == 1)
        e = np.flatnonzero(edges == -1) - 1  # inclusive ends
        if value is not None and s.size:
            a = np.abs(np.asarray(value, dtype=np.float64))
            a = np.where(np.isfinite(a), a, 0.0)
            peaks = np.maximum.reduceat(np.append(a, 0.0), np.ravel(np.column_stack((s, e + 1))))[::2]
        else:
            peaks = np.zeros(s.size)
        if self._open is not None:
            run, self._open = self._open, None
            if mask[0]:  # the open run continues into this chunk as its first run
                j = int(e[0])
                run.end_row, run.end_s = start + j, float(t[j])
                run.n += j + 1
                run.peak = max(run.peak, float(peaks[0]))
                if j == n - 1:
                    self._open = run
                    return
                s, e, peaks = s[1:], e[1:], peaks[1:]
            self._finish(run)
        if s.size == 0:
            return
        open_last = bool(mask[-1])
        closed = slice(0, s.size - 1) if open_last else slice(0, s.size)
        cs, ce, cp = s[closed], e[closed], peaks[closed]
        if cs.size:
            self.count += int(cs.size)
            self.duration_s += float(np.sum(t[ce] - t[cs]) + cs.size * self.dt_s)
            self._keep_details(cs, ce, cp, t, start)
        if open_last:
            i, j = int(s[-1]), int(e[-1])
            self._open = Run(start + i, start + j, float(t[i]), float(t[j]), j - i + 1, float(peaks[-1]))

    def _keep_details(self, s, e, p, t, start) -> None:
        room = self.keep - len(self.first)
        for k in range(min(room, s.size)):
            self.first.append(Run(start + int(s[k]), start + int(e[k]), float(t[s[k]]), float(t[e[k]]),
                                  int(e[k] - s[k] + 1), float(p[k])))
        if self.largest_n:
            top = np.argsort(-p)[: self.largest_n]
            cand = self.largest + [Run(start + int(s[k]), start + int(e[k]), float(t[s[k]]), float(t[e[k]]),
                                       int(e[k] - s[k] + 1), float(p[k])) for k in top]
            self.largest = sorted(cand, key=lambda r: -r.peak)[: self.largest_n]

    def _finish(self, run: Run) -> None:
        self.count += 1
        self.duration_s += run.end_s - run.start_s + self.dt_s
        if len(self.first) < self.keep:
            self.first.append(run)
        if self.largest_n:
            self.largest = sorted(self.largest + [run], key=lambda r: -r.peak)[: self.largest_n]

    def finish(self) -> "RunCollector":
        """Close a run still open at the end of the record."""
        if self._open is not None:
            self._finish(self._open)
            self._open = None
        return self

    def to_json(self, with_peak: bool = True) -> dict:
        def rj(r: Run) -> dict:
            d = r.to_json(self.dt_s)
            if not with_peak:
                d.pop("peak")
            return d

        return {
            "count": self.count,
            "samples": self.samples,
            "duration_s": self.duration_s,
            "first": [rj(r) for r in self.first],
            **({"largest": [rj(r) for r in self.largest]} if with_peak else {}),
        }

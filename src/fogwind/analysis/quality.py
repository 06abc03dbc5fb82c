"""Record quality: sampling irregularities, gaps, NaNs and saturated samples, found
while streaming and reported with how many and where (never averaged in silently).

Timing: with ``dt0 = 1 / rate`` the nominal interval, an interval is *irregular* if it
differs from dt0 by more than ``jitter_tol`` (1 %) but is shorter than 1.5 dt0; a *gap*
if it is 1.5 dt0 or longer (the samples in between are missing); *backwards* if it is
<= 0. Gaps and backward steps are timing breaks: no block average or spectrum segment
spans them.
"""

from __future__ import annotations

import numpy as np

from fogwind.analysis.runs import RunCollector


class TimingMonitor:
    """Check the time stamps of a stream against the nominal rate."""

    def __init__(self, rate_hz: float, jitter_tol: float = 0.01, keep: int = 20) -> None:
        self.dt0 = 1.0 / float(rate_hz)
        self.tol = jitter_tol
        self.keep = keep
        self.irregular = 0
        self.irregular_where: list[dict] = []
        self.gaps: list[dict] = []
        self.gap_count = 0
        self.missing_samples = 0
        self.backwards = 0
        self.backwards_where: list[dict] = []
        self._last_t: float | None = None
        self.n = 0

    def update(self, t: np.ndarray, start: int) -> np.ndarray:
        """Check a chunk; return ``breaks`` (True where sample i follows a gap or a backward step)."""
        has_prev = self._last_t is not None
        dt = np.diff(np.concatenate(([self._last_t if has_prev else t[0] - self.dt0], t)))
        self._last_t = float(t[-1])
        self.n += t.size
        rel = dt / self.dt0
        backwards = rel <= 0
        gaps = rel >= 1.5
        irregular = (np.abs(rel - 1.0) > self.tol) & ~gaps & ~backwards
        self.irregular += int(irregular.sum())
        for i in np.flatnonzero(irregular)[: max(0, self.keep - len(self.irregular_where))]:
            self.irregular_where.append({"row": start + int(i), "t_s": float(t[i]), "dt_s": float(dt[i])})
        gi = np.flatnonzero(gaps)
        self.gap_count += int(gi.size)
        self.missing_samples += int(np.sum(np.rint(rel[gi]) - 1)) if gi.size else 0
        for i in gi[: max(0, self.keep - len(self.gaps))]:
            self.gaps.append({"row": start + int(i), "after_s": float(t[i] - dt[i]), "duration_s": float(dt[i]),
                              "missing_samples": int(np.rint(rel[i]) - 1)})
        bi = np.flatnonzero(backwards)
        self.backwards += int(bi.size)
        for i in bi[: max(0, self.keep - len(self.backwards_where))]:
            self.backwards_where.append({"row": start + int(i), "t_s": float(t[i]), "dt_s": float(dt[i])})
        return gaps | backwards | ~np.isfinite(rel)

    @property
    def uniform(self) -> bool:
        """The time column had no irregular interval, gap or step backwards."""
        return self.irregular == 0 and self.gap_count == 0 and self.backwards == 0

    def to_json(self) -> dict:
        return {
            "uniform": self.uniform,
            "nominal_dt_s": self.dt0,
            "irregular_intervals": self.irregular,
            "irregular_first": self.irregular_where,
            "gaps": self.gap_count,
            "missing_samples": self.missing_samples,
            "gaps_first": self.gaps,
            "backward_steps": self.backwards,
            "backward_first": self.backwards_where,
        }


class ChannelQuality:
    """NaNs and saturated samples of one channel: counts and runs (where)."""

    def __init__(self, dt_s: float) -> None:
        self.nan = RunCollector(dt_s, keep=20, largest=0)
        self.saturated = RunCollector(dt_s, keep=20, largest=0)
        self.excluded = 0
        self.n = 0

    def update(self, x: np.ndarray, saturated: np.ndarray | None, excluded: np.ndarray | None,
               t: np.ndarray, start: int) -> None:
        """Count a chunk's samples ``x`` [g]: NaN runs, saturated runs (``saturated`` mask), samples
        excluded from statistics; ``t`` [s], ``start`` the chunk's first sample index."""
        self.n += x.size
        self.nan.update(~np.isfinite(x), t, start)
        if saturated is not None:
            self.saturated.update(saturated, t, start)
        if excluded is not None:
            self.excluded += int(np.count_nonzero(excluded))

    def to_json(self) -> dict:
        self.nan.finish()
        self.saturated.finish()
        return {
            "samples": self.n,
            "nan": self.nan.to_json(with_peak=False),
            "saturated": self.saturated.to_json(with_peak=False),
            "excluded_not_active": self.excluded,
        }

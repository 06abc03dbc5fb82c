"""Summary statistics of tension, computed in one streaming pass.

Mean and standard deviation merge chunk moments exactly (Chan et al.'s parallel
update), so they do not depend on how a record is cut into chunks. Percentiles come
from a histogram of bin width ``resolution_g`` (default 0.5 mg, far below a 16-bit
load cell's step), so they are exact to within half a bin.
"""

from __future__ import annotations

import numpy as np

PERCENTILES = (1.0, 5.0, 50.0, 95.0, 99.0)


class StreamingStats:
    """Count, mean, std (population), min, max and percentiles of a stream of values (gf)."""

    def __init__(self, resolution_g: float = 5e-4) -> None:
        self.n = 0
        self.mean = 0.0
        self.m2 = 0.0
        self.min = np.inf
        self.max = -np.inf
        self.res = float(resolution_g)
        self._hist = np.zeros(0, dtype=np.int64)
        self._base = 0  # bin index of _hist[0]

    def update(self, x: np.ndarray) -> None:
        """Add finite values ``x`` (callers remove NaN / flagged samples first)."""
        x = np.asarray(x, dtype=np.float64)
        if x.size == 0:
            return
        n_b = x.size
        mean_b = float(x.mean())
        m2_b = float(np.sum((x - mean_b) ** 2))
        n = self.n + n_b
        delta = mean_b - self.mean
        self.mean += delta * n_b / n
        self.m2 += m2_b + delta * delta * self.n * n_b / n
        self.n = n
        self.min = min(self.min, float(x.min()))
        self.max = max(self.max, float(x.max()))
        idx = np.floor(x / self.res).astype(np.int64)
        lo, hi = int(idx.min()), int(idx.max())
        if self._hist.size == 0:
            self._base = lo
            self._hist = np.zeros(hi - lo + 1, dtype=np.int64)
        elif lo < self._base or hi >= self._base + self._hist.size:
            new_base = min(lo, self._base)
            new = np.zeros(max(hi, self._base + self._hist.size - 1) - new_base + 1, dtype=np.int64)
            new[self._base - new_base : self._base - new_base + self._hist.size] = self._hist
            self._hist, self._base = new, new_base
        self._hist += np.bincount(idx - self._base, minlength=self._hist.size)

    @property
    def std(self) -> float:
        """Population standard deviation of the samples so far (NaN before any)."""
        return float(np.sqrt(self.m2 / self.n)) if self.n else float("nan")

    def percentile(self, q: float) -> float:
        """The q-th percentile (0-100), to within half a histogram bin."""
        if self.n == 0:
            return float("nan")
        cum = np.cumsum(self._hist)
        k = int(np.searchsorted(cum, q / 100.0 * self.n, side="left"))
        k = min(k, self._hist.size - 1)
        return float(np.clip((self._base + k + 0.5) * self.res, self.min, self.max))

    def to_json(self) -> dict:
        return {
            "n": self.n,
            "mean_g": self.mean if self.n else float("nan"),
            "std_g": self.std,
            "min_g": self.min if self.n else float("nan"),
            "max_g": self.max if self.n else float("nan"),
            "percentiles_g": {f"p{q:g}": self.percentile(q) for q in PERCENTILES},
        }


class GroupedStats:
    """Count, mean, std, min, max of values grouped by an integer key (layer, unit, phase).

    Moments are accumulated about ``center`` (the set point) for accuracy.
    """

    def __init__(self, center: float = 0.0) -> None:
        self.center = float(center)
        self._acc: dict[int, list[float]] = {}

    def update(self, keys: np.ndarray, x: np.ndarray) -> None:
        """Add samples ``x`` [g], each to the group of its integer key in ``keys``."""
        if x.size == 0:
            return
        keys = np.asarray(keys, dtype=np.int64)
        uk, inv = np.unique(keys, return_inverse=True)
        d = np.asarray(x, dtype=np.float64) - self.center
        cnt = np.bincount(inv, minlength=uk.size)
        s1 = np.bincount(inv, weights=d, minlength=uk.size)
        s2 = np.bincount(inv, weights=d * d, minlength=uk.size)
        mn = np.full(uk.size, np.inf)
        mx = np.full(uk.size, -np.inf)
        np.minimum.at(mn, inv, d)
        np.maximum.at(mx, inv, d)
        for i, k in enumerate(uk.tolist()):
            a = self._acc.setdefault(k, [0, 0.0, 0.0, np.inf, -np.inf])
            a[0] += int(cnt[i])
            a[1] += float(s1[i])
            a[2] += float(s2[i])
            a[3] = min(a[3], float(mn[i]))
            a[4] = max(a[4], float(mx[i]))

    def result(self) -> dict[int, dict]:
        """Per key: ``{n, mean_g, std_g, min_g, max_g}`` of its samples [g]."""
        out = {}
        for k in sorted(self._acc):
            n, s1, s2, mn, mx = self._acc[k]
            mean = s1 / n
            var = max(s2 / n - mean * mean, 0.0)
            out[k] = {"n": n, "mean_g": mean + self.center, "std_g": float(np.sqrt(var)),
                      "min_g": mn + self.center, "max_g": mx + self.center}
        return out

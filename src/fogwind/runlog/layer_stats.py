"""Tension per layer of a run folder: which samples count, the set point, one accumulator.

The wind summary (:mod:`fogwind.program.summary`) and ``fogwind report`` on a run folder
(:mod:`fogwind.analysis.analyze`) both compute each layer's tension with this module,
over the same samples, so they print the same numbers for the same run:

- the samples of a unit while it **winds** a layer: the unit is ACTIVE (under
  load-cell control) and the layer's turns are counting (``turn > 0``): not the swap
  before it, not the spring-probe step after it while the state column still reads
  ACTIVE (:func:`winding_mask`);
- the set point is the one the program set (``set_tension UNIT VALUE``, kept in
  run.json's ``parameters.program``), not a guess from the data (:func:`set_point_g`);
- :class:`TensionByKey` accumulates count, sum and sum of squares about the set point,
  min and max per integer key, block by block (gram-force), and the same moments of the
  50 ms averages (the thesis's second figure, section 4.3): consecutive rows in blocks
  of ``average_rows``, a block counting for a key when all its rows have that key and
  are finite.
"""

from __future__ import annotations

import numpy as np

from fogwind import units
from fogwind.vocabulary import TENSION_STATES, UNIT_NAMES

ACTIVE = TENSION_STATES.index("ACTIVE")
AVERAGE_S = 0.05   # thesis 4.3: tension averaged over 50 ms blocks


def average_rows(sample_rate_hz: float) -> int:
    """Rows in one 50 ms average at ``sample_rate_hz``."""
    return max(1, int(round(AVERAGE_S * sample_rate_hz)))


def winding_mask(state: np.ndarray, turn: np.ndarray) -> np.ndarray:
    """Samples of a unit winding a layer: its state column is ACTIVE and turns are counting."""
    return (np.asarray(state) == ACTIVE) & (np.asarray(turn) > 0)


def set_point_g(parameters: dict, unit: str | None = None) -> float | None:
    """The tension set point of a run [gf], from run.json's ``parameters``.

    The program's ``set_tension`` of ``unit`` (or of A, else B, when ``unit`` is None),
    else a top-level ``tension_g`` / ``set_point_g``; None when the run names none.
    """
    program = (parameters or {}).get("program") or {}
    for u in ([unit] if unit else UNIT_NAMES):
        entry = program.get(f"set_tension_{u}")
        if isinstance(entry, dict) and isinstance(entry.get("value"), (int, float)):
            return float(units.n_to_gf(entry["value"]))
    for key in ("tension_g", "set_point_g"):
        if isinstance((parameters or {}).get(key), (int, float)):
            return float(parameters[key])
    return None


class TensionByKey:
    """Count, mean, std (population), min, max of tension samples [gf] grouped by an integer key.

    Moments are summed about ``center_g`` (the set point) for accuracy; keys are any
    non-negative integers (the summary packs layer, state and winding into one).
    """

    def __init__(self, center_g: float = 0.0, average_rows: int = 25) -> None:
        self.center = float(center_g)
        self.m = max(1, int(average_rows))
        self._size = 0
        self.n = np.zeros(0)
        self.s = np.zeros(0)
        self.ss = np.zeros(0)
        self.lo = np.zeros(0)
        self.hi = np.zeros(0)
        self.bn = np.zeros(0)      # the 50 ms averages: count, sum, sum of squares (about center)
        self.bs = np.zeros(0)
        self.bss = np.zeros(0)
        self._carry_k = np.zeros(0, dtype=np.int64)   # rows of an unfinished average
        self._carry_x = np.zeros(0)

    def _grow(self, size: int) -> None:
        if size <= self._size:
            return
        extra = size - self._size
        self.n = np.concatenate((self.n, np.zeros(extra)))
        self.s = np.concatenate((self.s, np.zeros(extra)))
        self.ss = np.concatenate((self.ss, np.zeros(extra)))
        self.lo = np.concatenate((self.lo, np.full(extra, np.inf)))
        self.hi = np.concatenate((self.hi, np.full(extra, -np.inf)))
        self.bn = np.concatenate((self.bn, np.zeros(extra)))
        self.bs = np.concatenate((self.bs, np.zeros(extra)))
        self.bss = np.concatenate((self.bss, np.zeros(extra)))
        self._size = size

    def add(self, keys: np.ndarray, tension_g: np.ndarray) -> None:
        """Add consecutive rows (in time order; non-finite ones are left out) under their keys."""
        x_all = np.asarray(tension_g, dtype=np.float64)
        k_all = np.asarray(keys, dtype=np.int64)
        self._add_averages(k_all, x_all)
        ok = np.isfinite(x_all)
        keys = k_all[ok]
        if keys.size == 0:
            return
        d = x_all[ok] - self.center
        self._grow(int(keys.max()) + 1)
        self.n += np.bincount(keys, minlength=self._size)
        self.s += np.bincount(keys, d, minlength=self._size)
        self.ss += np.bincount(keys, d * d, minlength=self._size)
        np.minimum.at(self.lo, keys, d)
        np.maximum.at(self.hi, keys, d)

    def _add_averages(self, keys: np.ndarray, x: np.ndarray) -> None:
        k = np.concatenate((self._carry_k, keys))
        v = np.concatenate((self._carry_x, x))
        nb = k.size // self.m
        self._carry_k, self._carry_x = k[nb * self.m:], v[nb * self.m:]
        if nb == 0:
            return
        kb = k[:nb * self.m].reshape(nb, self.m)
        vb = v[:nb * self.m].reshape(nb, self.m)
        whole = (kb == kb[:, :1]).all(axis=1) & np.isfinite(vb).all(axis=1) & (kb[:, 0] >= 0)
        if not whole.any():
            return
        kk = kb[whole, 0]
        mean = vb[whole].mean(axis=1) - self.center
        self._grow(int(kk.max()) + 1)
        self.bn += np.bincount(kk, minlength=self._size)
        self.bs += np.bincount(kk, mean, minlength=self._size)
        self.bss += np.bincount(kk, mean * mean, minlength=self._size)

    def result(self) -> dict[int, dict]:
        """``{key: {"n", "mean_g", "std_g", "min_g", "max_g", "avg_std_g"}}`` for every key
        with samples (``avg_std_g``: std of its whole 50 ms averages; None without two)."""
        out = {}
        for k in np.flatnonzero(self.n).tolist():
            n = int(self.n[k])
            mean = float(self.s[k] / n)
            var = max(float(self.ss[k] / n) - mean * mean, 0.0)
            out[k] = {"n": n, "mean_g": mean + self.center, "std_g": var ** 0.5,
                      "min_g": float(self.lo[k]) + self.center, "max_g": float(self.hi[k]) + self.center,
                      "avg_std_g": self._avg_std(k)}
        return out

    def _avg_std(self, k: int) -> float | None:
        nb = int(self.bn[k]) if k < self.bn.size else 0
        if nb < 2:
            return None
        mean = float(self.bs[k] / nb)
        return max(float(self.bss[k] / nb) - mean * mean, 0.0) ** 0.5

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


def tension_column(unit: str) -> str:
    """The run-folder column a unit's tension statistics read [gf]: its load cell. The one
    accessor the wind summary and ``fogwind report`` read tension through (a coil-side
    channel would be chosen here)."""
    return f"tension_{unit.lower()}_g"


def state_column(unit: str) -> str:
    """The run-folder column of a unit's tension-control state."""
    return f"state_{unit.lower()}"


def winding_mask(state: np.ndarray, turn: np.ndarray) -> np.ndarray:
    """Samples of a unit winding a layer: its state column is ACTIVE and turns are counting."""
    return (np.asarray(state) == ACTIVE) & (np.asarray(turn) > 0)


def paying_rows(summary: dict) -> list[dict]:
    """A wind summary's rows of each layer's paying unit while it winds the layer (ACTIVE, turns
    counting: :func:`winding_mask`), layer by layer: the rows every per-layer figure reads."""
    return [r for r in summary["layers"] if r["state"] == "ACTIVE" and r["winding"] and r["layer"] > 0]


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

    def __init__(self, center_g: float = 0.0, average_rows: int = 25, slack_below_g: float | None = None,
                 sample_rate_hz: float | None = None) -> None:
        self.center = float(center_g)
        self.m = max(1, int(average_rows))
        #: a 50 ms average below this is slack [gf] (None: slack not counted)
        self.slack_below = None if slack_below_g is None else float(slack_below_g)
        self.block_s = self.m / sample_rate_hz if sample_rate_hz else None
        self._size = 0
        self._cols: dict[str, np.ndarray] = {}
        self._carry: dict[str, np.ndarray] = {"k": np.zeros(0, dtype=np.int64), "x": np.zeros(0),
                                               "t": np.zeros(0), "turn": np.zeros(0)}

    #: per-key columns and their initial value: moments of the rows (n, s, ss about the center),
    #: min and max, first and last time; of the 50 ms averages (bn, bs, bss), their minimum with its
    #: time and turn, slack blocks and the first one's time and turn
    _INIT = {"n": 0.0, "s": 0.0, "ss": 0.0, "lo": np.inf, "hi": -np.inf, "t0": np.inf, "t1": -np.inf,
             "bn": 0.0, "bs": 0.0, "bss": 0.0, "bmin": np.inf, "bmin_t": np.nan, "bmin_turn": np.nan,
             "slack": 0.0, "slack_t": np.inf, "slack_turn": np.nan}

    def _grow(self, size: int) -> None:
        if size <= self._size:
            return
        extra = size - self._size
        for name, init in self._INIT.items():
            self._cols[name] = np.concatenate((self._cols.get(name, np.zeros(0)), np.full(extra, init)))
        self._size = size

    def add(self, keys: np.ndarray, tension_g: np.ndarray, t_s: np.ndarray | None = None,
            turn: np.ndarray | None = None) -> None:
        """Add consecutive rows (in time order; non-finite ones are left out) under their keys;
        ``t_s`` [s] and ``turn`` (optional): where each row is, for the first and last time of a
        key and the place of its lowest average and first slack."""
        x_all = np.asarray(tension_g, dtype=np.float64)
        k_all = np.asarray(keys, dtype=np.int64)
        t_all = np.full(x_all.shape, np.nan) if t_s is None else np.broadcast_to(np.asarray(t_s, float), x_all.shape)
        turn_all = np.full(x_all.shape, np.nan) if turn is None else np.broadcast_to(np.asarray(turn, float), x_all.shape)
        self._add_averages(k_all, x_all, t_all, turn_all)
        ok = np.isfinite(x_all)
        keys = k_all[ok]
        if keys.size == 0:
            return
        d = x_all[ok] - self.center
        self._grow(int(keys.max()) + 1)
        c = self._cols
        c["n"] += np.bincount(keys, minlength=self._size)
        c["s"] += np.bincount(keys, d, minlength=self._size)
        c["ss"] += np.bincount(keys, d * d, minlength=self._size)
        np.minimum.at(c["lo"], keys, d)
        np.maximum.at(c["hi"], keys, d)
        if t_s is not None:
            np.minimum.at(c["t0"], keys, t_all[ok])
            np.maximum.at(c["t1"], keys, t_all[ok])

    def _add_averages(self, keys: np.ndarray, x: np.ndarray, t: np.ndarray, turn: np.ndarray) -> None:
        cat = {name: np.concatenate((self._carry[name], new)) for name, new in
               (("k", keys), ("x", x), ("t", t), ("turn", turn))}
        nb = cat["k"].size // self.m
        self._carry = {name: v[nb * self.m:] for name, v in cat.items()}
        if nb == 0:
            return
        kb = cat["k"][:nb * self.m].reshape(nb, self.m)
        vb = cat["x"][:nb * self.m].reshape(nb, self.m)
        whole = (kb == kb[:, :1]).all(axis=1) & np.isfinite(vb).all(axis=1) & (kb[:, 0] >= 0)
        if not whole.any():
            return
        kk = kb[whole, 0]
        avg = vb[whole].mean(axis=1)
        tb = cat["t"][:nb * self.m].reshape(nb, self.m)[whole, 0]
        turnb = cat["turn"][:nb * self.m].reshape(nb, self.m)[whole, 0]
        mean = avg - self.center
        self._grow(int(kk.max()) + 1)
        c = self._cols
        c["bn"] += np.bincount(kk, minlength=self._size)
        c["bs"] += np.bincount(kk, mean, minlength=self._size)
        c["bss"] += np.bincount(kk, mean * mean, minlength=self._size)
        order = np.lexsort((avg, kk))   # per key, its lowest average first
        first = order[np.r_[True, kk[order][1:] != kk[order][:-1]]]
        lower = avg[first] < c["bmin"][kk[first]]
        for name, values in (("bmin", avg), ("bmin_t", tb), ("bmin_turn", turnb)):
            c[name][kk[first][lower]] = values[first][lower]
        if self.slack_below is not None:
            slack = avg < self.slack_below
            if slack.any():
                c["slack"] += np.bincount(kk[slack], minlength=self._size)
                ks, ts, us = kk[slack], tb[slack], turnb[slack]
                earliest = np.lexsort((ts, ks))
                firsts = earliest[np.r_[True, ks[earliest][1:] != ks[earliest][:-1]]]
                new = ~(c["slack_t"][ks[firsts]] <= ts[firsts])
                c["slack_t"][ks[firsts][new]] = ts[firsts][new]
                c["slack_turn"][ks[firsts][new]] = us[firsts][new]

    def result(self) -> dict[int, dict]:
        """``{key: {"n", "mean_g", "std_g", "min_g", "max_g", "avg_std_g", "t_start_s", "t_end_s",
        "min_avg_g", "min_avg_t_s", "min_avg_turn", "slack_s", "slack_t_s", "slack_turn"}}`` for every
        key with samples (``avg_std_g``: std of its whole 50 ms averages, None without two;
        ``min_avg_g``: its lowest 50 ms average, at ``min_avg_t_s`` in turn ``min_avg_turn``;
        ``slack_s``: the time of its averages below ``slack_below_g``, the first at ``slack_t_s``
        in ``slack_turn``; times None when not given, slack None when not counted)."""
        out: dict[int, dict] = {}
        c = self._cols
        if not self._size:
            return out
        for k in np.flatnonzero(c["n"]).tolist():
            n = int(c["n"][k])
            mean = float(c["s"][k] / n)
            var = max(float(c["ss"][k] / n) - mean * mean, 0.0)
            has_block = bool(np.isfinite(c["bmin"][k]))
            out[k] = {"n": n, "mean_g": mean + self.center, "std_g": var ** 0.5,
                      "min_g": float(c["lo"][k]) + self.center, "max_g": float(c["hi"][k]) + self.center,
                      "avg_std_g": self._avg_std(k), "t_start_s": _finite_or_none(c["t0"][k]),
                      "t_end_s": _finite_or_none(c["t1"][k]),
                      "min_avg_g": float(c["bmin"][k]) if has_block else None,
                      "min_avg_t_s": _finite_or_none(c["bmin_t"][k]), "min_avg_turn": _int_or_none(c["bmin_turn"][k]),
                      "slack_s": (None if self.slack_below is None or self.block_s is None
                                  else float(c["slack"][k] * self.block_s)),
                      "slack_t_s": _finite_or_none(c["slack_t"][k]), "slack_turn": _int_or_none(c["slack_turn"][k])}
        return out

    def _avg_std(self, k: int) -> float | None:
        c = self._cols
        nb = int(c["bn"][k]) if k < self._size else 0
        if nb < 2:
            return None
        mean = float(c["bs"][k] / nb)
        return max(float(c["bss"][k] / nb) - mean * mean, 0.0) ** 0.5


def _finite_or_none(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def _int_or_none(x: float) -> int | None:
    return int(x) if np.isfinite(x) else None

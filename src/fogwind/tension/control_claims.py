"""The rule a control claim is held to: over the model's uncertainty, in 95 % of its draws.

A figure of a controller is a value per machine draw (the posterior's draws and the
extra spreads, :mod:`fogwind.tension.uncertainty`). This module turns those values into
what ``fogwind reproduce control`` states:

* :func:`summary`: the median and the central 90 % interval (the 5 % and 95 % order
  statistics, no interpolation, so a diverged draw, ``inf``, stays ``inf`` and an
  interval never narrows by averaging);
* :func:`beats_fraction`: the paired comparison: the share of draws in which a
  controller's figure is below the thesis's PID's *on the same draw* (the same machine,
  the same noise seed), so the machine's luck cancels;
* :func:`holds`: a claim (beats the thesis, meets the goal) holds when its share of draws
  is at least :data:`CLAIM_FRACTION`.

The conditions, the thesis's figures and the goal the claims are about live here too.
Figures are in grams (gram-force); lower is better.
"""

from __future__ import annotations

import math

import numpy as np

#: condition id -> (scenario, what it is)
CONDITIONS: dict[str, tuple[str, str]] = {
    "constant_speed": ("pid_constant", "winding at 90 dps constant speed (thesis Fig. 4.19)"),
    "slow_zone": ("pid_slowzone", "winding with the 60 dps slow zone once per revolution (thesis Fig. 4.20)"),
}
#: the controller every other is compared with, draw by draw
THESIS_CONTROLLER = "thesis_pid"
#: the thesis's machine (section 4.3, PID) and the issue's goal, per condition [g]
THESIS = {"constant_speed": {"raw_std_g": 1.53, "avg_std_g": 0.37}, "slow_zone": {"raw_std_g": None, "avg_std_g": 0.49}}
GOAL = {"constant_speed": {"raw_std_g": 0.8, "avg_std_g": 0.15}, "slow_zone": {"raw_std_g": None, "avg_std_g": 0.2}}
#: a claim holds in at least this share of the model's draws (issue 20)
CLAIM_FRACTION = 0.95
#: the central interval reported beside each median
INTERVAL = 0.90


def summary(values) -> tuple[float, tuple[float, float]]:
    """``(median, (low, high))`` of ``values`` over draws: low and high the
    ``(1 - INTERVAL) / 2`` and ``(1 + INTERVAL) / 2`` order statistics (``inf`` allowed)."""
    v = np.sort(np.asarray(values, dtype=float))
    if v.size == 0:
        return math.nan, (math.nan, math.nan)
    lo = v[int(math.floor((1.0 - INTERVAL) / 2.0 * (v.size - 1) + 1e-9))]
    hi = v[int(math.ceil((1.0 + INTERVAL) / 2.0 * (v.size - 1) - 1e-9))]
    return float(np.median(v)), (float(lo), float(hi))


def beats_fraction(ours, theirs) -> float:
    """Share of draws where ``ours[i] < theirs[i]`` (paired: the same draw ``i``). A diverged
    draw (``inf``, NaN) of ours never beats; one of theirs is beaten by any finite figure."""
    a, b = np.asarray(ours, dtype=float), np.asarray(theirs, dtype=float)
    if a.shape != b.shape or a.size == 0:
        raise ValueError(f"paired figures need the same draws (got {a.shape} and {b.shape})")
    b = np.where(np.isnan(b), math.inf, b)
    return float(np.mean(np.isfinite(a) & (a < b)))


def within_fraction(values, limit: float) -> float:
    """Share of draws whose figure is at most ``limit`` (a diverged draw never is)."""
    v = np.asarray(values, dtype=float)
    return float(np.mean(np.isfinite(v) & (v <= limit))) if v.size else 0.0


def holds(fraction: float, rule: float = CLAIM_FRACTION) -> bool:
    """Whether a claim true in ``fraction`` of the draws is made (at least ``rule``)."""
    return bool(fraction >= rule - 1e-12)

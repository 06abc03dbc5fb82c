"""Learning control over turns: a repetitive controller of the once-per-rev tension error.

What repeats every revolution of the product spool (the slow zone's speed dip, the ride
clamps' unbalance wobble, what the jog leaves behind) is learned turn after turn and
taken out before it happens. The thesis names learning control as future work (5.2).

Structure (reference-modification repetitive control, an add-on to the two loops):
the shaft's revolution is cut into ``bins_per_rev`` angle bins; a memory ``u[b]`` [N]
holds a tension set-point correction per bin. While the shaft is in bin ``b`` loop 2 is
given the set point ``T_set + u[b]``. The closed tension loop passes a set-point change
at the once-per-rev frequencies with a gain near one, so the learning law needs no
plant model beyond a phase lead:

    after each bin b:     u[b - lead_bins] += learning_gain * mean error of bin b this turn
    after each turn:      u <- forgetting * Q(u)

* ``learning_gain`` (dimensionless, 0-1): the fraction of the repeated error removed per
  turn. The iteration converges where ``|forgetting (1 - learning_gain T(e^{jw}))| < 1``
  for the closed loop's set-point response ``T`` at the turn harmonics that pass the Q
  filter; with ``T`` near 1 there, 0.5 halves the repeated error each turn
  (a few turns to converge);
* ``Q``: a zero-phase circular moving average over ``2 q_half_width_bins + 1`` bins, the
  low-pass that keeps the learning off what does not repeat (noise, the jogs' random-phase
  rings: they average out over turns) and off frequencies where ``T`` has lost its phase;
* ``forgetting`` (< 1): the memory's leak per turn, so an error that stops repeating is
  forgotten (with ``0.98``, in 34 turns to half) and nothing drifts;
* the memory: ``bins_per_rev`` corrections [N], clipped to ``+- limit_g``.

Safety: the memory is learned at one speed profile. Each bin remembers the mean shaft
speed it was learned at; a bin whose mean speed this turn differs from that by more than
``speed_tolerance`` (relative) is cleared and learned afresh at the new speed (a speed
change clears every bin it touches: a new layer's speed clears them all within one
turn), and :meth:`RepetitiveLearner.reset` clears everything at once (a layer change:
the radius and the fiber path change). A cleared bin applies no correction. Below
``min_speed_dps`` (stopped, starting) nothing is applied and nothing learned.

Errors are the *measured* tension (the load cell: what a real machine has) against
``T_set``; units SI inside (N, rad, rad/s), ``g``/``dps`` in the keys.

:func:`fogwind.tension.learning_loop.step_with_learning` runs the compiled kernel with a
learner between its ``update_period_s`` blocks (the scenario runner's and the machine
twin's one way of doing it).
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field

from fogwind import units
from fogwind.config import StrictModel


class LearningConfig(StrictModel):
    """Repetitive (learning) control of the once-per-rev tension error (see the module notes)."""

    enabled: bool = Field(False, description="learn and apply a once-per-rev set-point correction")
    bins_per_rev: int = Field(72, ge=4, le=3600, description="angle bins per revolution (memory length)")
    learning_gain: float = Field(0.5, gt=0, le=1.0, description="fraction of the repeated error removed per turn")
    q_half_width_bins: int = Field(2, ge=0, description="Q filter: circular moving average over 2 n + 1 bins")
    forgetting: float = Field(0.98, gt=0, le=1.0, description="memory kept per turn (Q's gain); 1: no leak")
    lead_bins: int = Field(1, ge=0, description="phase lead: bin b's error corrects bin b - lead")
    limit_g: float = Field(2.0, gt=0, description="largest correction [g]")
    speed_tolerance: float = Field(0.05, gt=0, description="relative speed change at a bin that clears the memory")
    min_speed_dps: float = Field(5.0, ge=0, description="below this shaft speed nothing is learned or applied [deg/s]")
    update_period_s: float = Field(0.01, gt=0, description="how often the applied correction is refreshed [s]")


class RepetitiveLearner:
    """The memory and the learning law of :class:`LearningConfig`, fed block after block.

    Call :meth:`correction` with the shaft angle [rad] and speed [rad/s] at the start of a
    block to get the set-point correction [N] to apply over it, then :meth:`observe` with
    the block's mean tension error [N] (``T_set - measured``). ``turns`` counts completed
    turns since the last reset, ``resets`` the resets so far.
    """

    def __init__(self, cfg: LearningConfig):
        self.cfg = cfg
        n = cfg.bins_per_rev
        self.u = np.zeros(n)
        self.speed = np.full(n, np.nan)      # mean speed each bin was learned at [rad/s]
        self._sum = np.zeros(n)
        self._speed_sum = np.zeros(n)
        self._count = np.zeros(n, dtype=int)
        self.cleared_bins = 0                # bins cleared by a speed change so far
        self._bin: int | None = None
        self._turn_bins = 0
        self.turns = 0
        self.resets = 0
        self._limit = units.gf_to_n(cfg.limit_g)

    def reset(self) -> None:
        """Clear the memory (a layer change, a speed change): no correction until learned again."""
        self.u[:] = 0.0
        self.speed[:] = np.nan
        self._sum[:] = 0.0
        self._speed_sum[:] = 0.0
        self._count[:] = 0
        self._bin = None
        self._turn_bins = 0
        self.turns = 0
        self.resets += 1

    def snapshot(self) -> dict:
        """The memory and the learning in progress as JSON-able data (:meth:`restore`); an
        empty memory is only its counters."""
        counters = {"turns": self.turns, "resets": self.resets, "cleared_bins": self.cleared_bins}
        if not self.learned and self._bin is None and not self._count.any():
            return counters
        return {"u": self.u.tolist(), "speed": [None if not math.isfinite(v) else float(v) for v in self.speed],
                "sum": self._sum.tolist(), "speed_sum": self._speed_sum.tolist(), "count": self._count.tolist(),
                "bin": self._bin, "turn_bins": self._turn_bins, "turns": self.turns, "resets": self.resets,
                "cleared_bins": self.cleared_bins}

    def restore(self, snap: dict) -> None:
        """Put the learner back into a :meth:`snapshot` (same ``bins_per_rev``)."""
        if "u" not in snap:   # an empty memory
            resets = int(snap["resets"])
            self.reset()
            self.turns, self.resets, self.cleared_bins = int(snap["turns"]), resets, int(snap["cleared_bins"])
            return
        self.u = np.array(snap["u"], dtype=float)
        self.speed = np.array([np.nan if v is None else v for v in snap["speed"]], dtype=float)
        self._sum = np.array(snap["sum"], dtype=float)
        self._speed_sum = np.array(snap["speed_sum"], dtype=float)
        self._count = np.array(snap["count"], dtype=int)
        self._bin = snap["bin"]
        self._turn_bins = int(snap["turn_bins"])
        self.turns, self.resets, self.cleared_bins = int(snap["turns"]), int(snap["resets"]), int(snap["cleared_bins"])

    @property
    def learned(self) -> bool:
        """Some bin holds a correction (or has been learned at some speed)."""
        return bool(np.any(self.u) or np.any(np.isfinite(self.speed)))

    def bin_of(self, theta: float) -> int:
        """The bin of shaft angle ``theta`` [rad]."""
        n = self.cfg.bins_per_rev
        return int(math.floor((theta % (2.0 * math.pi)) / (2.0 * math.pi) * n)) % n

    def correction(self, theta: float, omega: float) -> float:
        """Set-point correction [N] for a block starting at ``theta`` [rad], ``omega`` [rad/s]."""
        if abs(omega) < units.dps_to_rads(self.cfg.min_speed_dps):
            return 0.0
        return float(self.u[self.bin_of(theta)])

    def observe(self, theta: float, omega: float, error_N: float) -> None:
        """Add a block's mean tension error [N] at ``theta`` [rad], ``omega`` [rad/s] (the
        block's start); a bin left is learned, a turn completed is Q-filtered."""
        if abs(omega) < units.dps_to_rads(self.cfg.min_speed_dps) or not math.isfinite(error_N):
            self._bin = None
            return
        b = self.bin_of(theta)
        if self._bin is not None and b != self._bin:
            self._learn_bin(self._bin)
        self._bin = b
        self._sum[b] += error_N
        self._speed_sum[b] += omega
        self._count[b] += 1

    def _learn_bin(self, b: int) -> None:
        c = self.cfg
        if self._count[b]:
            target = (b - c.lead_bins) % c.bins_per_rev
            speed = self._speed_sum[b] / self._count[b]
            learned = self.speed[b]
            if np.isfinite(learned) and abs(speed - learned) > c.speed_tolerance * abs(learned):
                self.u[b] = 0.0          # learned at another speed: start this bin afresh
                self.u[target] = 0.0
                self.cleared_bins += 1
            else:
                self.u[target] += c.learning_gain * self._sum[b] / self._count[b]
            self.speed[b] = speed
        self._sum[b] = 0.0
        self._speed_sum[b] = 0.0
        self._count[b] = 0
        self._turn_bins += 1
        if self._turn_bins >= c.bins_per_rev:
            self._turn_bins = 0
            self.turns += 1
            self.u = c.forgetting * q_filter(self.u, c.q_half_width_bins)
        np.clip(self.u, -self._limit, self._limit, out=self.u)


def q_filter(u: np.ndarray, half_width: int) -> np.ndarray:
    """Zero-phase circular moving average of ``u`` over ``2 half_width + 1`` bins."""
    if half_width <= 0:
        return u.copy()
    k = np.ones(2 * half_width + 1) / (2 * half_width + 1)
    padded = np.concatenate([u[-half_width:], u, u[:half_width]])
    return np.convolve(padded, k, mode="valid")


def once_per_rev_profile(theta: np.ndarray, values: np.ndarray, bins: int) -> np.ndarray:
    """Mean of ``values`` per angle bin over samples at shaft angles ``theta`` [rad]
    (NaN where a bin has no sample): the repeatable part over those turns."""
    idx = np.floor((np.asarray(theta) % (2.0 * math.pi)) / (2.0 * math.pi) * bins).astype(int) % bins
    s = np.bincount(idx, weights=values, minlength=bins)
    c = np.bincount(idx, minlength=bins)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(c > 0, s / np.maximum(c, 1), np.nan)


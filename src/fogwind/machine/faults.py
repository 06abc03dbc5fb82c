"""Faults a real winder meets, and the monitors that detect them.

Kinds (:data:`fogwind.vocabulary.FAULT_KINDS`), their target, and how the twin detects them:

=====================  =======  ==========================================================
fiber_break            unit     tension collapses; the slack monitor (measured tension
                                below ``min_tension_g`` for ``detect_fiber_break_s``; on a
                                unit riding the shaft below ``min_tension_g`` minus the
                                compensation residual bound :func:`ride_residual_bound_g`,
                                and also: the reading more than ``fiber_break_drop_g``
                                below its value 2 x that time earlier, see
                                :func:`collapse_mask`)
load_cell_stuck        unit     reading freezes; no change for ``detect_stuck_s``
load_cell_nan          unit     reading NaN; first NaN sample
load_cell_saturation   unit     reading at full scale; first saturated sample
dancer_end_stop        unit     the supply spool jams, the dancer is pulled to its top stop;
                                dancer encoder within 0.2 mm of a travel limit
detection_lost         unit     the clamp's detection input opens while clamped;
                                ``detect_detection_lost_s`` after it opens
axis_drive_fault       axis     drive reports a fault; ``detect_drive_fault_s`` after
emergency_stop         -        the e-stop input; ``detect_estop_s`` after
=====================  =======  ==========================================================

A unit riding the shaft (the riding-unit monitor)
-------------------------------------------------
Its load cell reads the true tension ``T`` plus what the eq.-5 compensation leaves
(:mod:`fogwind.machine.ride`): ``r(w) sin(2 theta + 0.6)`` with ``r(w) = ripple_g
(|w| / 100 dps)^ripple_exponent`` [g], plus noise of std ``sigma = hypot(0.07 g load
cell, noise_std_g)`` [g] per 500 Hz sample. So, with ``z = ride_noise_sigmas``:

* slack test: a healthy riding fiber reads at least ``T - B(w)``, with the residual bound
  ``B(w) = r(w) + z sigma`` [g] (:func:`ride_residual_bound_g`); its slack level is
  ``min_tension_g - B(w)`` (a fixed ``min_tension_g`` tripped on a healthy 3 g fiber
  from about 190 dps on). At rest it is 0.13 g; once the shaft turns (above about 0.01 dps)
  it is below zero: the slack test then cannot see a break (a broken fiber reads
  ``0 +- r(w)``), the collapse test does;
* collapse test (:func:`collapse_mask`): over ``tau = lag x sample`` [s] the ripple
  changes by at most ``2 r(w) sin(omega tau)`` (``omega`` [rad/s]), the difference of two
  samples' noise has std ``sqrt(2) sigma``; a break from ``T`` is a drop of more than
  ``fiber_break_drop_g`` for every sample of the debounce if

      T >= T_c(w) = fiber_break_drop_g + 2 r(w) sin(min(omega tau, pi/2)) + z sqrt(2) sigma   [g]

  (:func:`ride_break_floor_g`: 3.12 g at 300 dps, 2.99 g at 250, 2.76 g at 150; a unit riding in
  OFF holds 3.0 g, so is refused above 252.8 dps). A
  spin or wind at a speed where a riding unit holds less is refused
  (:func:`ride_break_max_speed_dps` gives the speed it allows): the slack test is blind
  there and the collapse test could miss the break.

The reaction is the same for every kind (:func:`safe_state_bound`): the shaft is
decelerated to rest at its maximum deceleration (a controlled stop), the axes stop at
theirs, both units go to OFF with their dancer bias (brakes on), and the positioning
system stays still. Its time is reported with the bound it must stay within.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fogwind import units
from fogwind.machine.params import FaultParams, RideLoadCellParams
from fogwind.machine.ride import residual_amplitude_g
from fogwind.machine.ride_calibration import LOAD_CELL_NOISE_G
from fogwind.machine.refusals import Refusal
from fogwind.vocabulary import FAULT_KINDS
END_STOP_MARGIN_M = 2e-4


@dataclass
class Fault:
    """An injected fault: ``kind`` at machine time ``at_s`` on ``target`` (unit or axis)."""

    kind: str
    at_s: float
    target: str | None = None
    applied: bool = False

    def to_json(self) -> dict:
        return {"kind": self.kind, "at_s": self.at_s, "target": self.target}


def parse_fault(spec: str) -> tuple[str, float, str | None]:
    """``KIND@TIME`` or ``KIND:TARGET@TIME`` (time in s) -> (kind, time_s, target)."""
    head, sep, time_text = spec.partition("@")
    kind, _, target = head.partition(":")
    if kind not in FAULT_KINDS:
        raise Refusal(f"fault {spec!r}", f"unknown kind {kind!r}; choose one of {', '.join(FAULT_KINDS)}")
    try:
        at = float(time_text) if sep else 0.0
    except ValueError:
        raise Refusal(f"fault {spec!r}", f"time {time_text!r} is not a number of seconds") from None
    if not math.isfinite(at) or at < 0:
        raise Refusal(f"fault {spec!r}", "time must be a finite number of seconds >= 0")
    return kind, at, (target or None)


def detection_latency(kind: str, p: FaultParams) -> float:
    """Monitor latency for each kind [s] (signal-detected kinds: the debounce time).

    ``over_tension`` is not injectable: it is what the slack monitor's twin sees when
    the tension exceeds ``max_tension_g``.
    """
    return {
        "fiber_break": p.detect_fiber_break_s,
        "over_tension": p.detect_fiber_break_s,
        "load_cell_stuck": p.detect_stuck_s,
        "load_cell_nan": p.detect_nan_s,
        "load_cell_saturation": p.detect_saturation_s,
        "dancer_end_stop": p.detect_end_stop_s,
        "detection_lost": p.detect_detection_lost_s,
        "axis_drive_fault": p.detect_drive_fault_s,
        "emergency_stop": p.detect_estop_s,
    }[kind]


def safe_state_bound(kind: str, p: FaultParams, shaft_stop_max_s: float, axes_stop_max_s: float,
                     sample_s: float) -> float:
    """Upper bound on onset-to-safe-state time for ``kind`` [s].

    The kind's detection latency + two monitor samples (the signal rate resolution) +
    the slowest controlled stop (shaft or axes from full speed) + brake engagement.
    Onset is the injection for input faults and the first sample of the monitored
    condition for signal faults (slack, frozen reading, dancer at its stop, ...).
    """
    return detection_latency(kind, p) + 2.0 * sample_s + max(shaft_stop_max_s, axes_stop_max_s) + p.brake_engage_s


def first_run(mask: np.ndarray, length: int, carried: int = 0) -> tuple[int, int]:
    """First index at which ``mask`` has been True for ``length`` samples in a row.

    ``carried`` is the run length already True before this block. Returns
    ``(index or -1, run length at the block end)``.
    """
    mask = np.asarray(mask, dtype=bool)
    if not mask.any():
        return -1, 0
    n = mask.shape[0]
    index = np.arange(n)
    last_false = np.maximum.accumulate(np.where(mask, -1, index))   # -1 while the carried run goes on
    run = np.where(last_false < 0, index + 1 + carried, index - last_false)
    hit = run >= max(length, 1)
    if hit.any():
        i = int(np.argmax(hit))
        return i, int(run[i])
    return -1, int(run[-1])


def collapse_mask(meas: np.ndarray, before: np.ndarray, lag: int, drop_g: float) -> tuple[np.ndarray, np.ndarray]:
    """Samples at which the reading lies more than ``drop_g`` below its value ``lag`` samples earlier.

    The slack test (reading under ``min_tension_g``) fails on a unit riding the shaft: its
    load cell carries the residual of the thesis eq.-5 compensation, a 2-theta ripple of
    about +-2 g at 90 dps (``ride.residual_study``), so after a break the reading can stay
    above the slack level for up to half a ripple period (~1 s at 90 dps). The ripple is
    additive and slow (under 0.7 g per 20 ms up to 300 dps), while a break takes the whole
    tension away from one sample to the next: a drop of more than ``drop_g`` within ``lag``
    samples is the break, whatever the ripple does. After a drop the mask is True for
    ``lag`` samples in a row (the debounce needs fewer).

    Parameters
    ----------
    meas : ndarray
        (n,) readings of this block [g].
    before : ndarray
        The readings before it (only the last ``lag`` are used; fewer at the start of a
        run: those samples are not compared) [g].
    lag : int
        Comparison distance [samples].
    drop_g : float
        Drop that counts as a collapse [g].

    Returns
    -------
    (mask (n,) bool, the last ``lag`` readings to pass as ``before`` with the next block)
    """
    meas = np.asarray(meas, dtype=float)
    before = np.asarray(before, dtype=float)[-lag:] if lag > 0 else np.zeros(0)
    pad = np.full(lag - before.shape[0], np.nan)   # no earlier sample yet: not compared
    full = np.concatenate([pad, before, meas])
    mask = meas < full[:meas.shape[0]] - drop_g    # NaN compares False
    return mask, full[full.shape[0] - lag:].copy()


def ride_noise_std_g(ride: RideLoadCellParams) -> float:
    """Noise of one ride load-cell sample [g]: the load cell's (0.07 g) and the rotating
    assembly's broadband ``noise_std_g``, independent."""
    return math.hypot(LOAD_CELL_NOISE_G, ride.noise_std_g)


def ride_residual_bound_g(w_dps, ride: RideLoadCellParams, p: FaultParams):
    """``B(w) = r(|w|) + z sigma`` [g]: how far below its true tension a healthy riding unit
    can read at shaft speed ``w_dps`` [dps] (eq.-5 residual amplitude plus ``z =
    ride_noise_sigmas`` noise std). Array in, array out."""
    return residual_amplitude_g(w_dps, ride) + p.ride_noise_sigmas * ride_noise_std_g(ride)


def collapse_lag(p: FaultParams, sample_s: float) -> int:
    """Comparison distance of :func:`collapse_mask` [samples]: twice the slack debounce."""
    return 2 * max(1, int(math.ceil(p.detect_fiber_break_s / sample_s)))


def ride_break_floor_g(w_dps: float, ride: RideLoadCellParams, p: FaultParams, sample_s: float) -> float:
    """``T_c(w)`` [g]: the least tension a riding unit must hold at ``w_dps`` [dps] for the
    collapse test to catch its break within the debounce at every ripple phase (module
    docstring). ``sample_s``: the monitor's sample period [s]."""
    tau = collapse_lag(p, sample_s) * sample_s
    swing = 2.0 * float(residual_amplitude_g(w_dps, ride)) * math.sin(min(abs(units.deg_to_rad(w_dps)) * tau,
                                                                          math.pi / 2))
    return p.fiber_break_drop_g + swing + p.ride_noise_sigmas * math.sqrt(2.0) * ride_noise_std_g(ride)


def ride_break_max_speed_dps(hold_g: float, max_speed_dps: float, ride: RideLoadCellParams, p: FaultParams,
                             sample_s: float) -> float:
    """Highest shaft speed [dps] (up to ``max_speed_dps``) at which a riding unit holding
    ``hold_g`` [g] meets :func:`ride_break_floor_g` (0 if not even at rest; the floor
    grows with speed, so bisection)."""
    if ride_break_floor_g(max_speed_dps, ride, p, sample_s) <= hold_g:
        return max_speed_dps
    if ride_break_floor_g(0.0, ride, p, sample_s) > hold_g:
        return 0.0
    lo, hi = 0.0, max_speed_dps
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ride_break_floor_g(mid, ride, p, sample_s) <= hold_g else (lo, mid)
    return lo

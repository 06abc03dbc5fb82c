"""Tension events found in a record: jog crossings and slow-zone entries and exits.

Found on the 50 ms blocks:

* a *burst* is a run of blocks whose within-block std exceeds ``burst_factor`` x its
  median: high-frequency disturbance such as the jog of the supply unit (thesis
  Fig. 4.18, 2.2 s and 6.6 s);
* a *transient* is a run of blocks whose mean leaves the set point by more than
  ``max(transient_factor x robust std of the block means, min_transient_g)``: the
  low-frequency tension swing of a speed change (thesis Fig. 4.20, 3 s and 7 s).

With the shaft angle the events are matched to the machine: the change of shaft speed
over ``window_s`` before the event (the tension answers with a lag) says start-up,
slow-zone entry (deceleration) or exit (acceleration); a burst at constant speed is a
jog crossing, and the shaft orientation (angle mod 360) at each event is reported. A
burst inside a transient (its steep flank) is dropped. Without it, a transient is labelled by its
sign (the tension drops when the product spool decelerates and rises when it
accelerates) and marked ``matched_by: "sign"``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class TensionEvent:
    t_s: float
    kind: str  # "burst" | "transient"
    label: str  # "jog crossing", "slow-zone entry", "slow-zone exit", "start-up", "stop", "disturbance"
    peak_g: float  # peak deviation from the set point (transient) or peak within-block std (burst)
    duration_s: float
    matched_by: str  # "shaft" | "sign" | "none"
    shaft_orientation_deg: float | None = None
    shaft_speed_dps: float | None = None

    def to_json(self) -> dict:
        return dict(self.__dict__)


def _runs(mask: np.ndarray, merge_gap: int) -> list[tuple[int, int]]:
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    splits = np.flatnonzero(np.diff(idx) > merge_gap + 1)
    starts = np.r_[idx[0], idx[splits + 1]]
    ends = np.r_[idx[splits], idx[-1]]
    return list(zip(starts.tolist(), ends.tolist()))


def robust_std(x: np.ndarray) -> float:
    """1.4826 x median absolute deviation (NaNs ignored)."""
    x = x[np.isfinite(x)]
    if x.size == 0:
        return float("nan")
    return float(1.4826 * np.median(np.abs(x - np.median(x))))


def find_events(t: np.ndarray, mean: np.ndarray, std: np.ndarray, set_point: float, *,
                shaft_deg: np.ndarray | None = None, burst_factor: float = 3.0,
                transient_factor: float = 4.0, min_transient_g: float = 0.2,
                accel_threshold_dps2: float = 30.0, window_s: float = 0.3) -> list[TensionEvent]:
    """Events of one channel from its block series (see the module notes).

    Parameters
    ----------
    t, mean, std : ndarray
        Block centre times (s), block means and within-block std (gf; NaN for invalid blocks).
    set_point : float
        Tension set point, gf.
    shaft_deg : ndarray, optional
        Block-mean unwrapped shaft angle, deg.
    burst_factor : float
        A burst: within-block std above this multiple of its median.
    transient_factor, min_transient_g : float
        A transient: block mean off the set point by more than ``transient_factor`` x the
        robust std of the block means, and at least ``min_transient_g`` (gf).
    accel_threshold_dps2 : float
        A shaft speed change faster than this (deg/s^2) over ``window_s`` before an event
        labels it start-up, stop or slow-zone entry/exit.
    window_s : float
        How far before an event the speed change is looked for, s.
    """
    if t.size < 3:
        return []
    dtb = float(np.median(np.diff(t)))
    events: list[TensionEvent] = []
    ok = np.isfinite(mean)
    med_std = float(np.nanmedian(std)) if ok.any() else np.nan
    if np.isfinite(med_std) and med_std > 0:
        for a, b in _runs(ok & (std > burst_factor * med_std), merge_gap=2):
            k = a + int(np.nanargmax(std[a : b + 1]))
            events.append(TensionEvent(float(t[k]), "burst", "disturbance", float(std[k]),
                                       float(t[b] - t[a] + dtb), "none"))
    dev = mean - set_point
    thr = max(transient_factor * robust_std(mean), min_transient_g)
    for a, b in _runs(ok & (np.abs(dev) > thr), merge_gap=2):
        k = a + int(np.nanargmax(np.abs(dev[a : b + 1])))
        events.append(TensionEvent(float(t[k]), "transient", "disturbance", float(dev[k]),
                                   float(t[b] - t[a] + dtb), "none"))
    transients = [e.t_s for e in events if e.kind == "transient"]
    events = [e for e in events if e.kind == "transient"
              or not any(abs(e.t_s - tt) <= e.duration_s + 2 * dtb for tt in transients)]
    speed = None
    if shaft_deg is not None and shaft_deg.size == t.size:
        speed = np.gradient(shaft_deg, t)
    back = max(1, int(round(window_s / dtb)))
    ahead = max(1, back // 4)
    for ev in events:
        k = int(np.clip(np.searchsorted(t, ev.t_s), 0, t.size - 1))
        if speed is not None:
            lo, hi = max(0, k - back), min(t.size - 1, k + ahead)
            ev.shaft_orientation_deg = float(shaft_deg[k] % 360.0)
            ev.shaft_speed_dps = float(speed[k])
            ev.matched_by = "shaft"
            # the tension answers a speed change with a lag: look mostly backwards
            change = float(speed[hi] - speed[lo])
            span = float(t[hi] - t[lo]) or dtb
            if abs(change) / span > accel_threshold_dps2:
                if change > 0:
                    ev.label = "start-up" if abs(float(speed[lo])) < 1.0 else "slow-zone exit"
                else:
                    ev.label = "stop" if abs(float(speed[hi])) < 1.0 else "slow-zone entry"
            elif ev.kind == "burst" and abs(ev.shaft_speed_dps) > 1.0:
                ev.label = "jog crossing"
        elif ev.kind == "transient":
            ev.matched_by = "sign"
            ev.label = "slow-zone exit or start-up" if ev.peak_g > 0 else "slow-zone entry"
        else:
            ev.matched_by = "none"
            ev.label = "jog crossing?"
    return sorted(events, key=lambda e: e.t_s)

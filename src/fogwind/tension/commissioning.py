"""Commissioning on the model: the thesis's analog feedforward potentiometer, tuned by its own rule.

The thesis's machine fed the theta motor command through an analog circuit with a
potentiometer into the supply motor (4.3.3): "The potentiometer is tuned so that the
tension transients are at a minimum and the PID loop gains are left unchanged."
:func:`tune_analog_gain` does that on the model instead of fitting the gain to a thesis
figure: it winds a scenario (the section-4.3 slow-zone wind by default: three speed changes
per record) for a grid of potentiometer gains, measures the tension transients as the
engineer saw them (the load cell's 50 ms averages, :func:`transient_error_g`) and returns
the gain where they are least (a parabola through the grid's least point and its two
neighbours). Every gain runs the same noise realisation, so the comparison is of the gain,
not of the noise.

:func:`once_per_rev_amplitude_g` measures the low-frequency sinusoid of Fig. 4.22 (the
ride-clamp unbalance leaking through the theta command) in a record; the model's
``theta_axis.unbalance_Nm`` is sized with it (:func:`size_unbalance`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fogwind import units
from fogwind.tension.simulate import AVERAGE_S, Scenario, SimulationResult, load_scenario, run_scenario

#: how long after a speed change its transient is counted [s]
SETTLE_S = 0.5
#: the potentiometer's range tried by :func:`tune_analog_gain` [-] (1: the ideal J_eff a)
GAIN_GRID = tuple(round(0.2 * i, 1) for i in range(11))
#: the sinusoid of Fig. 4.22: FF's averaged std 0.45 g over PID's 0.37 g (thesis 4.3.3) as an
#: added sinusoid, amplitude sqrt(2 (0.45^2 - 0.37^2)) [g]
FIG_4_22_SINUSOID_G = math.sqrt(2.0 * (0.45 ** 2 - 0.37 ** 2))


def averaged(t: np.ndarray, g: np.ndarray, record_rate_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """50 ms block means of ``g`` sampled at ``t`` [s] (thesis 4.3): (block mid times [s], means)."""
    m = max(1, int(round(AVERAGE_S * record_rate_hz)))
    nb = g.size // m
    return t[:nb * m].reshape(nb, m).mean(axis=1), g[:nb * m].reshape(nb, m).mean(axis=1)


def transient_windows(sc: Scenario) -> list[tuple[float, float]]:
    """Time windows [s] of the speed changes of ``sc``'s profile, each extended by
    :data:`SETTLE_S` (overlapping windows merged)."""
    dt = sc.controller.dt
    _, w = sc.profile.angular_speed(sc.n_steps, dt)
    changing = np.flatnonzero(np.abs(np.diff(w)) > 1e-12)
    out: list[tuple[float, float]] = []
    for k in changing:
        t0, t1 = k * dt, (k + 1) * dt + SETTLE_S
        if out and t0 <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], t1))
        else:
            out.append((t0, t1))
    return out


def transient_error_g(res: SimulationResult) -> float:
    """The tension transients of a run [g]: rms of the load cell's 50 ms averages minus the
    set tension, over the speed changes' windows (:func:`transient_windows`)."""
    sc = res.scenario
    tm, g = averaged(res.t, res.load_cell_g(), sc.record_rate)
    err = g - units.n_to_gf(sc.tension)
    mask = np.zeros(tm.shape, bool)
    for t0, t1 in transient_windows(sc):
        mask |= (tm >= t0) & (tm <= t1)
    return float(np.sqrt(np.mean(err[mask] ** 2))) if mask.any() else 0.0


@dataclass
class AnalogTuning:
    """The potentiometer the rule finds: ``gain`` [-], and the grid it tried with each
    gain's transient error [g]."""

    gain: float
    grid: list[float] = field(default_factory=list)
    errors_g: list[float] = field(default_factory=list)

    def to_json(self) -> dict:
        return {"gain": round(self.gain, 4), "grid": self.grid, "transient_error_g": [round(e, 4) for e in self.errors_g]}


def tune_analog_gain(sc: Scenario | str = "ff_slowzone", grid: tuple[float, ...] = GAIN_GRID, *,
                     refine: int = 4, seed_offset: int = 0) -> AnalogTuning:
    """The thesis's rule on the model: the analog feedforward gain with the least tension
    transients (:func:`transient_error_g`) on ``sc`` (a scenario with
    ``feedforward.source = "theta_command"``), loop gains unchanged. The coarse ``grid``'s
    least point is refined on a grid ``refine`` times finer between its neighbours, then
    by the parabola through the finer grid's least point and its neighbours. A gain whose
    wind diverges has infinite transients."""
    sc = load_scenario(sc) if isinstance(sc, str) else sc
    tried: dict[float, float] = {}

    def error(g: float) -> float:
        g = round(float(g), 6)
        if g not in tried:
            res = run_scenario(sc.with_values({"controller.feedforward.analog_gain": g}), seed_offset=seed_offset,
                               raise_on_divergence=False)
            tried[g] = math.inf if res.diverged_at_s is not None else transient_error_g(res)
        return tried[g]

    def least(points: list[float]) -> int:
        return int(np.argmin([error(g) for g in points]))

    points = [float(g) for g in grid]
    i = least(points)
    if refine > 1 and len(points) > 1:
        lo, hi = points[max(i - 1, 0)], points[min(i + 1, len(points) - 1)]
        points = list(np.linspace(lo, hi, 2 * refine + 1 if 0 < i < len(grid) - 1 else refine + 1))
        i = least(points)
    gain = points[i]
    if 0 < i < len(points) - 1 and all(math.isfinite(error(g)) for g in points[i - 1:i + 2]):
        x = np.asarray(points[i - 1:i + 2], float)
        a, b, _ = np.polyfit(x, [error(g) for g in x], 2)
        if a > 0:  # the parabola's vertex, within the bracket
            gain = float(np.clip(-b / (2 * a), x[0], x[2]))
    keys = sorted(tried)
    return AnalogTuning(gain, keys, [tried[k] for k in keys])


def once_per_rev_amplitude_g(res: SimulationResult, start_s: float = 2.0) -> float:
    """Amplitude [g] of the once-per-revolution sinusoid in the load cell's 50 ms averages
    after ``start_s`` (least squares at the wind's rotation frequency)."""
    sc = res.scenario
    tm, g = averaged(res.t, res.load_cell_g(), sc.record_rate)
    keep = tm >= start_s
    f = sc.profile.speed_dps / 360.0
    a = np.column_stack([np.sin(2 * math.pi * f * tm[keep]), np.cos(2 * math.pi * f * tm[keep]), np.ones(keep.sum())])
    coef, *_ = np.linalg.lstsq(a, g[keep], rcond=None)
    return float(math.hypot(coef[0], coef[1]))


def size_unbalance(sc: Scenario | str = "ff_constant", target_g: float = FIG_4_22_SINUSOID_G, *,
                   iterations: int = 3, seed_offset: int = 0) -> tuple[float, float]:
    """The ride-clamp unbalance [N m] that makes ``sc``'s once-per-rev sinusoid ``target_g``
    (Fig. 4.22's), by secant steps on the (nearly linear) amplitude; returns (unbalance,
    amplitude reached [g])."""
    sc = load_scenario(sc) if isinstance(sc, str) else sc
    u = sc.disturbances.theta_axis.unbalance_Nm or 0.5
    amp = 0.0
    for _ in range(iterations):
        amp = once_per_rev_amplitude_g(run_scenario(sc.with_values({"disturbances.theta_axis.unbalance_Nm": u}),
                                                    seed_offset=seed_offset))
        if amp <= 0:
            break
        u = u * target_g / amp
    return u, amp


#: PID's raw std at constant speed (thesis 4.3.2, Fig. 4.19) [g]: what the shaft mode's
#: excitation is solved against (that target is consumed by it)
PID_RAW_STD_G = 1.53


def size_shaft_mode(sc: Scenario | str = "pid_constant", target_g: float = PID_RAW_STD_G, *,
                    iterations: int = 3, seed_offset: int = 0) -> tuple[float, float]:
    """The shaft mode's rms rotation [urad] that gives ``sc``'s load-cell reading the raw std
    ``target_g`` (Fig. 4.19's 1.53 g): the reading's variance is the line's (quadratic in the
    rms) plus the rest, so each step solves ``raw^2 = a + b rms^2`` through the last two
    points. Returns (rms [urad], raw std reached [g])."""
    sc = load_scenario(sc) if isinstance(sc, str) else sc

    def raw(rms: float) -> float:
        res = run_scenario(sc.with_values({"disturbances.shaft_mode.rms_urad": rms}), seed_offset=seed_offset)
        return res.metrics["std_measured_g"]

    r0 = 0.0
    v0 = raw(r0) ** 2
    r1 = sc.disturbances.shaft_mode.rms_urad or 100.0
    v1 = raw(r1) ** 2
    for _ in range(iterations):
        b = (v1 - v0) / (r1 ** 2 - r0 ** 2)
        if b <= 0:
            break
        r_new = math.sqrt(max(target_g ** 2 - v0 + b * r0 ** 2, 0.0) / b)
        r0, v0, r1, v1 = r1, v1, r_new, raw(r_new) ** 2
    return r1, math.sqrt(v1)

"""Linear analysis of a supply unit's two loops with python-control: stability and margins.

The plant is the taut, friction-free linearization (:func:`fogwind.tension.plant.linear_matrices`,
inputs ``[E_s, E_d, F_p]``, outputs ``[T, V_d, x_d]``), discretized with a zero-order
hold at the control period (the kernel holds the commands over a period). Each loop is
the kernel's discrete law (:func:`fogwind.tension.control.pid_step`) as a transfer
function from its measurement to its command, measurement filters (low-pass, notch)
included:

    u = -(kp + ki dt z^-1 / (1 - z^-1) + kd (1 - z^-1) / ((tf + dt) - tf z^-1)) F(z) y

(the sign: a measurement above its set point lowers the command; the integrator is
forward Euler, the derivative acts on the measurement). Loop 1: ``y = x_d`` [m] ->
``E_s`` [N m]; loop 2: ``y = T`` [N] -> ``E_d`` [N]. The sensors sample at the period's
start and the command acts over that period (no extra delay).

:func:`analyse` gives the closed loop's largest pole radius (stable below 1) and each
loop's gain and phase margins and crossover with the other loop closed
(:func:`control.stability_margins`). :func:`check_stable` turns an unstable set of gains
into one :class:`~fogwind.errors.InputError` line naming the loop's key. Coulomb friction,
quantization and the end stops are outside this model: the twin's runs judge those.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np

from fogwind.errors import InputError
from fogwind.tension.control import ControllerConfig, PIDGains, lowpass_biquad
from fogwind.tension.notch import notch_biquad
from fogwind.tension.plant import PlantParams, linear_matrices


def discrete_plant(plant: PlantParams, dt: float) -> ct.StateSpace:
    """The linearized plant sampled every ``dt`` [s] (ZOH): inputs ``E_s, E_d``, outputs ``x_d, T``."""
    a, b, c, d = linear_matrices(plant, with_position=True)
    sys = ct.ss(a, b[:, :2], c[[2, 0], :], d[[2, 0], :2])
    return ct.c2d(sys, dt, method="zoh")


def _biquad_tf(coeffs, dt: float) -> ct.TransferFunction:
    b0, b1, b2, a1, a2 = coeffs
    return ct.tf([b0, b1, b2], [1.0, a1, a2], dt)


def loop_tf(g: PIDGains, dt: float) -> ct.TransferFunction:
    """The loop's law from measurement to command, ``C(z) F(z)`` (sign: ``u = -C F y``)."""
    z = ct.tf([1.0, 0.0], [1.0], dt)
    integ = g.ki * dt / (z - 1.0)
    deriv = g.kd * (z - 1.0) / ((g.derivative_filter_s + dt) * z - g.derivative_filter_s)
    pid = g.kp + integ + deriv
    filt = _biquad_tf(lowpass_biquad(g.filter_hz, dt), dt) * _biquad_tf(notch_biquad(g.notch_hz, g.notch_q, dt), dt)
    return ct.minreal(pid * filt, verbose=False)


@dataclass
class Margins:
    """One loop's margins from its open-loop frequency response (the other loop closed):
    gain margin [dB] (inf: the phase never crosses -180 deg where the gain is below 1),
    phase margin [deg] at the highest gain crossover [Hz], and the modulus margin
    ``min |1 + L|`` (the distance of the Nyquist curve from -1; 1 is ideal)."""

    gain_margin_db: float
    phase_margin_deg: float
    crossover_hz: float
    modulus_margin: float

    def to_json(self) -> dict:
        def r(v, n):
            return None if not math.isfinite(v) else round(float(v), n)

        return {"gain_margin_db": r(self.gain_margin_db, 2), "phase_margin_deg": r(self.phase_margin_deg, 2),
                "crossover_hz": r(self.crossover_hz, 3), "modulus_margin": r(self.modulus_margin, 4)}


@dataclass
class LoopAnalysis:
    """Largest closed-loop pole radius (stable below 1), per-loop stability and margins."""

    pole_radius: float
    loop1_alone_stable: bool
    loop1: Margins
    loop2: Margins

    @property
    def stable(self) -> bool:
        return self.pole_radius < 1.0

    def to_json(self) -> dict:
        return {"stable": self.stable, "pole_radius": round(self.pole_radius, 6),
                "loop1_alone_stable": self.loop1_alone_stable, "loop1": self.loop1.to_json(),
                "loop2": self.loop2.to_json()}


#: frequency grid of the margins [Hz]: 0.01 Hz to just below Nyquist (set per sample period)
N_FREQ = 4000


def frequency_grid(dt: float) -> np.ndarray:
    """Log-spaced frequencies [Hz] from 0.01 Hz to 0.999 Nyquist."""
    return np.logspace(-2, math.log10(0.999 * 0.5 / dt), N_FREQ)


def margins_from_response(freq_hz: np.ndarray, loop: np.ndarray) -> Margins:
    """Margins of an open loop ``L`` given as its complex response at ``freq_hz`` (negative
    feedback: the closed loop is ``L / (1 + L)``)."""
    mag = np.abs(loop)
    ang = np.angle(loop)                       # (-pi, pi]; -1 is at +-pi
    down = np.flatnonzero((mag[:-1] >= 1.0) & (mag[1:] < 1.0))
    if down.size:
        i = down[-1]
        pm = 180.0 - abs(math.degrees(ang[i + 1]))
        fc = float(freq_hz[i + 1])
    else:
        pm, fc = math.inf, math.nan
    # phase crossovers: the angle jumps across +-pi
    cross = np.flatnonzero((np.abs(np.diff(ang)) > math.pi) & (mag[1:] < 1.0))
    gm = float(np.min(-20.0 * np.log10(mag[cross + 1]))) if cross.size else math.inf
    return Margins(gm, pm, fc, float(np.min(np.abs(1.0 + loop))))


def _response(sys, freq_hz: np.ndarray, dt: float) -> np.ndarray:
    """Complex response of a discrete SISO system at ``freq_hz`` (``z = exp(j w dt)``)."""
    return np.asarray(ct.frequency_response(sys, 2.0 * math.pi * freq_hz).complex, dtype=complex).reshape(-1)


def _radius(sys) -> float:
    p = ct.poles(sys)
    return float(np.max(np.abs(p))) if p.size else 0.0


def analyse(plant: PlantParams, cfg: ControllerConfig) -> LoopAnalysis:
    """Closed-loop stability and the margins of each loop with the other closed (see the module notes)."""
    dt = cfg.dt
    p = discrete_plant(plant, dt)
    c1, c2 = loop_tf(cfg.loop1, dt), loop_tf(cfg.loop2, dt)
    s1, s2 = ct.ss(c1), ct.ss(c2)
    zero = ct.ss(ct.tf([0.0], [1.0], dt))
    closed = ct.feedback(p, ct.append(s1, s2))     # diagonal controller: x_d -> E_s, T -> E_d
    k1_only = ct.append(s1, zero)
    k2_only = ct.append(zero, s2)
    with_loop1 = ct.feedback(p, k1_only)
    with_loop2 = ct.feedback(p, k2_only)
    f = frequency_grid(dt)
    l1 = _response(s1, f, dt) * _response(with_loop2[0, 0], f, dt)
    l2 = _response(s2, f, dt) * _response(with_loop1[1, 1], f, dt)
    return LoopAnalysis(_radius(closed), _radius(with_loop1) < 1.0, margins_from_response(f, l1),
                        margins_from_response(f, l2))


def check_stable(plant: PlantParams, cfg: ControllerConfig, source: str, table: str = "controller") -> LoopAnalysis:
    """:func:`analyse`, refusing gains whose closed loop is unstable: one InputError line
    naming ``source`` and the loop's key (``table.loop1`` when loop 1 alone is unstable,
    else ``table.loop2``)."""
    a = analyse(plant, cfg)
    if not a.stable:
        loop = "loop1" if not a.loop1_alone_stable else "loop2"
        m = a.loop1 if loop == "loop1" else a.loop2
        raise InputError(f"{source}: {table}.{loop}: these gains make the loop unstable (linearized closed loop: "
                         f"largest pole |z| = {a.pole_radius:.4f} > 1; {loop} gain margin "
                         f"{m.gain_margin_db:.1f} dB, phase margin {m.phase_margin_deg:.1f} deg)")
    return a

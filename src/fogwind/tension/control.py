"""The two tension-control loops of a supply unit and the disturbance feedforward.

Loop 1 (thesis Fig. 2.3): dancer encoder -> supply-spool motor torque ``E_s``,
keeping the dancer horizontal (``x_d = 0``). Loop 2: load-cell tension -> dancer
motor force ``E_d``, on top of the open-loop term ``gain1 * T_set`` ("Gain 1" of the
thesis Simulink model; at rest the dancer force is twice the load-cell tension, so
``gain1 = 2`` is the physical value).

Sign conventions (those of :mod:`fogwind.tension.plant`): ``x_d`` positive down
(longer fiber loop). A dancer above its setpoint (``x_d < 0``: the product takes
more fiber than the spool gives) gives a positive error and so a positive ``E_s``
(pay out faster). A tension below its set point gives a positive error and a
positive ``E_d`` (push the dancer down).

Disturbance feedforward (thesis 4.2, built in software as the thesis recommends):
the torque that accelerates the supply spool and the dancer pulley together with the
product fiber, ``E_ff = gain * (J_s / r_s + r_s J_d / r_d^2) * a_p``, added to loop
1's output. ``a_p`` [m/s^2] comes either from the product-spool speed profile
(:func:`fiber_acceleration_from_profile`) or from the theta-axis motor command
(:func:`fiber_acceleration_from_theta_command`, the signal the thesis used on the
machine through an analog circuit).

The discrete PID (:func:`pid_step`) is numba-compiled and works on slices of plain
arrays so the stepping kernel can call it; its gains and state layouts are the
``G_*`` and ``PS_*`` indices below.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numba import njit
from pydantic import Field, model_validator

from fogwind.config import StrictModel
from fogwind.tension.learning import LearningConfig
from fogwind.tension.notch import notch_biquad
from fogwind.tension.plant import FAST

# --- PID gain-array layout (17 floats per loop) ---------------------------------------
# gains and limits, then the measurement filter's two biquads in cascade (b0 b1 b2 a1 a2
# each): the low-pass (``filter_hz``), then the notch (``notch_hz``, :mod:`fogwind.tension.notch`)
G_KP, G_KI, G_KD, G_TF, G_UMIN, G_UMAX, G_TT, G_FB0, G_FB1, G_FB2, G_FA1, G_FA2 = range(12)
G_NB0, G_NB1, G_NB2, G_NA1, G_NA2 = range(12, 17)
N_GAINS = 17
# --- PID state layout (8 floats per loop) ---------------------------------------------
PS_I, PS_D, PS_YPREV, PS_INIT, PS_F1, PS_F2, PS_N1, PS_N2 = range(8)
N_PID_STATE = 8


def lowpass_biquad(corner_hz: float, dt: float) -> tuple[float, float, float, float, float]:
    """2nd-order Butterworth low-pass at ``corner_hz`` sampled every ``dt`` [s], as
    ``(b0, b1, b2, a1, a2)`` of ``y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2) x``
    (unit DC gain); ``corner_hz = 0`` is the identity ``(1, 0, 0, 0, 0)``."""
    if corner_hz <= 0.0:
        return 1.0, 0.0, 0.0, 0.0, 0.0
    from scipy import signal

    b, a = signal.butter(2, corner_hz, fs=1.0 / dt)
    return float(b[0]), float(b[1]), float(b[2]), float(a[1]), float(a[2])


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def biquad_step(b0: float, b1: float, b2: float, a1: float, a2: float, s1: float, s2: float, x: float):
    """One sample of the biquad (transposed direct form II). Returns ``(y, s1, s2)``."""
    y = b0 * x + s1
    return y, b1 * x - a1 * y + s2, b2 * x - a2 * y


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def biquad_rest(b0: float, b1: float, b2: float, a1: float, a2: float, x: float):
    """Biquad states ``(s1, s2)`` at rest on a constant input ``x`` (output ``x``)."""
    s2 = (b2 - a2) * x
    return (b1 - a1) * x + s2, s2


@njit(cache=True, inline="always", error_model="numpy", fastmath=FAST)
def pid_step(kp: float, ki: float, kd: float, tf: float, umin: float, umax: float, tt: float,
             integ: float, deriv: float, y_prev: float, setpoint: float, measurement: float,
             offset: float, dt: float):
    """One sample of a discrete PID with filtered derivative, limits and anti-windup.

    ``u = clip(offset + kp e + I + D, umin, umax)`` with ``e = setpoint - measurement``.
    The derivative acts on the measurement (no kick on set-point steps) through the
    first-order filter ``-kd s / (tf s + 1)`` (backward Euler). The integrator is
    forward Euler; anti-windup by back-calculation with tracking time ``tt`` when
    ``tt > 0``, else by conditional clamping (the integrator stops while the output is
    saturated and the error would drive it further).

    Parameters
    ----------
    kp, ki, kd, tf, umin, umax, tt : gains (``G_*`` layout), same units as the loop.
    integ, deriv, y_prev : the loop's memory (``PS_I``, ``PS_D``, ``PS_YPREV``).
    setpoint, measurement : same unit (m for loop 1, N for loop 2).
    offset : open-loop term added before the limits (bias, Gain 1, feedforward).
    dt : sample period [s].

    Returns
    -------
    (u, integ, deriv, y_prev) : the output and the updated memory (plain floats, so the
    compiled kernel keeps them in registers).
    """
    e = setpoint - measurement
    d = (tf * deriv - kd * (measurement - y_prev)) / (tf + dt)
    if abs(d) < 1e-200:
        # a decaying filter state (quantized measurement at rest) would otherwise sink
        # into subnormal floats, which cost ~100 cycles per operation on x86
        d = 0.0
    v = offset + kp * e + integ + d
    u = v
    if u > umax:
        u = umax
    elif u < umin:
        u = umin
    if tt > 0.0:
        integ += ki * dt * e + dt / tt * (u - v)
    elif u == v or (v > umax and ki * e < 0.0) or (v < umin and ki * e > 0.0):
        integ += ki * dt * e
    return u, integ, d, measurement


class PIDGains(StrictModel):
    """Gains and limits of one discrete PID loop (units per loop: see the loop)."""

    kp: float = Field(..., ge=0, description="proportional gain")
    ki: float = Field(0.0, ge=0, description="integral gain [per s]")
    kd: float = Field(0.0, ge=0, description="derivative gain [s]")
    derivative_filter_s: float = Field(2e-3, ge=0, description="derivative filter time constant tf [s]")
    out_min: float = Field(..., description="lower output limit (motor limit)")
    out_max: float = Field(..., description="upper output limit (motor limit)")
    tracking_time_s: float = Field(0.0, ge=0, description="anti-windup back-calculation time [s]; 0: clamping")
    filter_hz: float = Field(0.0, ge=0, description="measurement low-pass before the PID: 2nd-order Butterworth "
                             "corner [Hz]; 0: none (keeps the loop off the fiber path's resonances)")
    notch_hz: float = Field(0.0, ge=0, description="measurement notch after the low-pass: centre [Hz] of a line "
                            "the loop must not act on (e.g. the shaft resonance, 59.62 Hz); 0: none")
    notch_q: float = Field(5.0, gt=0, description="quality factor of the notch (centre / -3 dB width)")

    @model_validator(mode="after")
    def _limits_ordered(self):
        if not self.out_min < self.out_max:
            raise ValueError(f"out_min ({self.out_min}) must be below out_max ({self.out_max})")
        return self

    def to_array(self, dt: float) -> np.ndarray:
        """The ``G_*`` block for a loop sampled every ``dt`` [s]."""
        for key in ("filter_hz", "notch_hz"):
            if getattr(self, key) >= 0.5 / dt:
                raise ValueError(f"{key} ({getattr(self, key):g} Hz) must be below the Nyquist frequency "
                                 f"({0.5 / dt:g} Hz)")
        g = np.empty(N_GAINS)
        g[G_KP], g[G_KI], g[G_KD] = self.kp, self.ki, self.kd
        g[G_TF], g[G_UMIN], g[G_UMAX], g[G_TT] = self.derivative_filter_s, self.out_min, self.out_max, self.tracking_time_s
        g[G_FB0:G_FA2 + 1] = lowpass_biquad(self.filter_hz, dt)
        g[G_NB0:G_NA2 + 1] = notch_biquad(self.notch_hz, self.notch_q, dt)
        return g


def _loop1_default() -> PIDGains:
    return PIDGains(kp=2.0, ki=20.0, kd=0.02, out_min=-0.05, out_max=0.05)


def _loop2_default() -> PIDGains:
    return PIDGains(kp=1.0, ki=40.0, kd=0.0, out_min=-1.0, out_max=1.0)


class FeedforwardConfig(StrictModel):
    """Disturbance feedforward from the product-fiber acceleration onto loop 1."""

    gain: float = Field(1.0, ge=0, description="fraction of the ideal acceleration torque applied")
    source: Literal["profile", "theta_command", "theta_reference"] = Field(
        "profile", description="acceleration estimate: the speed profile; the theta-axis motor command (the "
        "thesis's analog circuit); or fogwind's software feedforward from the theta command's trajectory "
        "(acceleration and the spool's viscous torque, fogwind.tension.theta_feedforward)")
    analog_gain: float = Field(1.0, ge=0, description="with source = theta_command: the gain of the thesis's "
                               "analog circuit (its potentiometer) on the command's acceleration estimate")


class ControllerConfig(StrictModel):
    """Gains of one supply unit's two loops (thesis: tuned per unit) and the sample rate.

    ``loop1``: dancer position [m] -> supply torque [N m] (gains in N m/m, N m/(m s),
    N m s/m). ``loop2``: load-cell tension [N] -> dancer force [N] (dimensionless
    gains). ``gain1``: the open-loop dancer force per newton of set tension.
    """

    sample_rate_hz: float = Field(1000.0, gt=0, description="control sample rate [Hz]")
    loop1: PIDGains = Field(default_factory=_loop1_default)
    loop2: PIDGains = Field(default_factory=_loop2_default)
    gain1: float = Field(2.0, description="open-loop dancer force per set tension (Gain 1)")
    feedforward: FeedforwardConfig = Field(default_factory=FeedforwardConfig)
    learning: LearningConfig = Field(default_factory=LearningConfig)

    @model_validator(mode="after")
    def _filters_below_nyquist(self):
        for name in ("loop1", "loop2"):
            for key in ("filter_hz", "notch_hz"):
                f = getattr(getattr(self, name), key)
                if f >= 0.5 * self.sample_rate_hz:
                    raise ValueError(f"{name}.{key} ({f:g} Hz) must be below half the sample rate "
                                     f"({0.5 * self.sample_rate_hz:g} Hz)")
        return self

    @property
    def dt(self) -> float:
        """Control period [s]."""
        return 1.0 / self.sample_rate_hz


def feedforward_torque_per_accel(J_s: float, r_s: float, J_d: float, r_d: float) -> float:
    """Supply torque per product-fiber acceleration that keeps the loop in step [N m s^2/m].

    Accelerating the fiber at ``a`` needs ``J_s a / r_s`` for the supply spool and,
    because the pulley takes ``J_d a / r_d^2`` of the tension difference ``T2 - T1``,
    ``r_s J_d a / r_d^2`` more at the spool to keep ``T2`` unchanged.
    """
    return J_s / r_s + r_s * J_d / r_d**2


def fiber_acceleration_from_profile(fiber_speed: np.ndarray, dt: float) -> np.ndarray:
    """Product-fiber acceleration [m/s^2] per control step from the speed samples [m/s].

    Backward difference: sample ``k`` is ``(F_p[k+1] - F_p[k]) / dt``, the acceleration
    over the coming period (the motion controller knows the profile it will execute).
    """
    a = np.zeros_like(fiber_speed)
    a[:-1] = np.diff(fiber_speed) / dt
    return a


def fiber_acceleration_from_theta_command(theta_command: np.ndarray, axis_inertia: float,
                                          winding_radius: float) -> np.ndarray:
    """Product-fiber acceleration estimate [m/s^2] from the theta-axis torque command [N m].

    The motion controller's torque command is proportional to the product-spool
    acceleration (thesis 4.3.3): ``a = u / J_theta * R``. Whatever else the command
    carries (friction compensation, ride-clamp unbalance) leaks into the estimate, which
    is the weakness the thesis saw on the machine.
    """
    return np.asarray(theta_command, dtype=float) / axis_inertia * winding_radius

"""The disturbances the thesis measured on its machine (section 4.3), as per-step streams.

Parameters (:class:`MachineDisturbances`, the ``[disturbances]`` table of a unit model):

* ``load_cell``: the load cell at rest (Fig. 4.16): broadband electrical noise and the two
  lines the thesis found, 17.03 Hz (vibration through the positioning system) and
  59.62 Hz (the main-shaft resonance);
* ``spinning``: the shaft turning (Fig. 4.17): more broadband noise and a louder 59.62 Hz
  line, both in proportion to the shaft speed (the resonance driven by the shaft's own
  motion, reaching the load cell through the frame);
* ``shaft_mode``: the main shaft's 59.62 Hz resonance (thesis 4.3.1) as a torsional mode
  of the theta axis, driven by broadband shaft torque noise that rises with speed; it moves
  the product spool's surface, i.e. the fiber's end, so with fiber attached it reaches the
  load cell as real tension through segment 3 and the guide wheel
  (:mod:`fogwind.tension.kernel`); the theta encoder sees a share of it, so the theta
  motor command carries it;
* ``jog``: each coordinated jog of the supply unit rings the positioning system at
  17.03 Hz (Fig. 4.18);
* ``theta_axis``: the product-spool axis under its PD servo (plus the model feedforward
  ``J alpha + B omega``) against its viscous and coulomb friction and the ride clamps'
  unbalance ``U sin(theta + phi)`` (thesis 4.3.3): its actual motion (plus the shaft
  mode's) is the product fiber's speed, its motor command is what the thesis's analog
  feedforward used.

The load-cell terms (``load_cell``, ``spinning``, ``jog``) are what the thesis measured
with no fiber attached: sensor noise, added to what the load cell reads (and so to what
loop 2 sees), not to the fiber's tension. The theta axis and its mode act on the true
tension through the fiber speed. :class:`LoadCellDisturbance` and :class:`ThetaAxisMotion`
are streams: called block after block they give exactly the samples of one long call.
Sign conventions: shaft angle and speed positive in the winding sense; a disturbance adds
to the measured tension. Units: g in key names (gram-force), SI inside.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from pydantic import Field

from fogwind import units
from fogwind.config import StrictModel


class RestNoise(StrictModel):
    """The load cell at rest, no fiber (thesis Fig. 4.16: std 0.07 g, lines at 17.03 and 59.62 Hz)."""

    broadband_std_g: float = Field(0.06, ge=0, description="white electrical noise, std [g]")
    tone_17_g: float = Field(0.04, ge=0, description="17.03 Hz line (positioning-system vibration), amplitude [g]")
    tone_59_g: float = Field(0.03, ge=0, description="59.62 Hz line (main-shaft resonance) at rest, amplitude [g]")
    freq_17_hz: float = Field(17.03, gt=0, description="positioning-system vibration line [Hz] (thesis 4.3.1)")
    freq_59_hz: float = Field(59.62, gt=0, description="main-shaft resonance line [Hz] (thesis 4.3.1)")


class Spinning(StrictModel):
    """Shaft turning, no fiber (thesis Fig. 4.17: std 0.1544 g at 90 dps); in proportion to speed."""

    broadband_std_g: float = Field(0.09, ge=0, description="extra white noise at the reference speed, std [g]")
    resonance_g: float = Field(0.12, ge=0, description="growth of the 59.62 Hz line at the reference speed, amplitude [g]")
    reference_speed_dps: float = Field(90.0, gt=0, description="speed the two figures are given at [deg/s]")


class ShaftMode(StrictModel):
    """The main shaft's resonance (thesis 4.3.1: 59.62 Hz) as a torsional mode of the theta axis.

    Modal coordinate ``phi``: the product spool's rotation relative to the rigid axis
    [rad]; the fiber's end moves with ``R dphi/dt``. Equation (white torque noise ``w``,
    unit variance per control period, held over it; ``s = (|omega| / omega_ref)^n``)::

        phi'' + 2 zeta w_r phi' + w_r^2 phi = g s w

    with ``g`` set so that the stationary rms of ``phi`` at the reference speed is
    ``rms_urad`` (exact discretization per period). The servo's reaction on the mode is
    inside ``damping_ratio`` (the mode with the servo closed); the theta encoder sees
    ``encoder_participation * phi``.
    """

    freq_hz: float = Field(59.62, gt=0, description="the mode's frequency [Hz] (thesis 4.3.1)")
    damping_ratio: float = Field(0.02, gt=0, lt=1, description="modal damping ratio, servo closed [-]")
    rms_urad: float = Field(0.0, ge=0, description="rms of the mode's rotation at the reference speed [urad]")
    reference_speed_dps: float = Field(90.0, gt=0, description="speed rms_urad is given at [deg/s]")
    speed_exponent: float = Field(1.0, ge=0, description="the excitation's rms rises as (speed/reference)^n [-]")
    encoder_participation: float = Field(0.0, ge=0, le=1, description="share of the mode's rotation the theta "
                                         "motor's encoder sees (mode shape at the motor / at the spool) [-]")


class Jog(StrictModel):
    """One coordinated jog of the supply unit per revolution (thesis Fig. 4.18: breaks +-1 g)."""

    peak_g: float = Field(1.6, ge=0, description="ring amplitude at the jog's start [g]")
    freq_hz: float = Field(17.03, gt=0, description="ring frequency: the positioning system's [Hz]")
    decay_s: float = Field(0.08, gt=0, description="ring-down time constant [s]")
    duration_s: float = Field(0.3, gt=0, description="how long one jog rings [s]")


class ThetaAxis(StrictModel):
    """The product-spool (theta) axis: rigid inertia under a PD servo, ride-clamp unbalance."""

    inertia_kgm2: float = Field(0.02, gt=0, description="motor + mandrel inertia [kg m^2]")
    viscous_Nms: float = Field(0.002, ge=0, description="viscous friction [N m s]")
    coulomb_Nm: float = Field(0.0, ge=0, description="coulomb friction (bearings, slip rings) [N m]")
    unbalance_Nm: float = Field(0.0, ge=0, description="ride-clamp unbalance torque amplitude [N m] (thesis 4.3.3)")
    unbalance_phase_deg: float = Field(0.0, description="angle of the unbalance's heavy side from theta = 0 [deg]")
    servo_bandwidth_hz: float = Field(8.0, gt=0, description="PD servo natural frequency: kp = J w^2 [Hz]")
    servo_damping_ratio: float = Field(1.0, gt=0, description="PD servo damping: kd = 2 zeta J w")


class MachineDisturbances(StrictModel):
    """The machine's measured disturbances (thesis 4.3); ``enabled = false``: none (the
    thesis's idealized simulation: fiber speed = the profile, no load-cell disturbance)."""

    enabled: bool = Field(False, description="the machine's measured disturbances act")
    load_cell: RestNoise = Field(default_factory=RestNoise)
    spinning: Spinning = Field(default_factory=Spinning)
    shaft_mode: ShaftMode = Field(default_factory=ShaftMode)
    jog: Jog = Field(default_factory=Jog)
    theta_axis: ThetaAxis = Field(default_factory=ThetaAxis)
    seed: int = Field(43, ge=0, description="random seed of the disturbance streams")


def rest_noise_std_g(d: MachineDisturbances) -> float:
    """Std of the load cell at rest [g]: the broadband noise and the two lines (sinusoids)."""
    lc = d.load_cell
    return math.sqrt(lc.broadband_std_g**2 + 0.5 * lc.tone_17_g**2 + 0.5 * lc.tone_59_g**2)


# --- the theta axis ------------------------------------------------------------------------

#: the theta axis's coulomb friction is linear inside this speed band (a regularization of
#: the sign at rest, where the servo holds the axis) [rad/s]
THETA_FRICTION_BAND_RADPS = 0.02


@njit(cache=True)
def _theta_servo(theta_ref, omega_ref, dt, J, B, C, U, phi, kp, kd, beta, mode, white, state,
                 theta, omega, command, mode_rate):  # pragma: no cover
    """PD servo + model feedforward on the theta axis against its friction, ``U sin(theta + phi)``
    and its shaft mode (which the encoder sees as ``beta * phi_m``).

    ``omega_ref`` has one sample more than the block (the next block's first), for the
    reference acceleration of the last period. ``mode = (Phi00, Phi01, Phi10, Phi11, G0, G1,
    gain, omega_ref_rad, exponent)``: the mode's exact step and its excitation scale;
    ``white``: unit white noise per period. ``state = [theta, omega, phi_m, dphi_m]`` is advanced.
    """
    n = theta.shape[0]
    x, v, q, qd = state[0], state[1], state[2], state[3]
    p00, p01, p10, p11, g0, g1, gain, w_ref, expo = (mode[0], mode[1], mode[2], mode[3], mode[4], mode[5],
                                                     mode[6], mode[7], mode[8])
    for k in range(n):
        theta[k] = x
        omega[k] = v
        mode_rate[k] = qd
        a_ref = (omega_ref[k + 1] - omega_ref[k]) / dt
        cmd = (J * a_ref + B * omega_ref[k] + kp * (theta_ref[k] - x - beta * q)
               + kd * (omega_ref[k] - v - beta * qd))
        command[k] = cmd
        r = v / THETA_FRICTION_BAND_RADPS
        fric = C * (1.0 if r > 1.0 else (-1.0 if r < -1.0 else r))
        acc = (cmd - B * v - fric - U * math.sin(x + phi)) / J
        if gain > 0.0:
            s = abs(v) / w_ref
            u = gain * (s ** expo if expo != 1.0 else s) * white[k]
            q, qd = p00 * q + p01 * qd + g0 * u, p10 * q + p11 * qd + g1 * u
        v += acc * dt  # semi-implicit Euler: stable for servo bandwidths far below 1/dt
        x += v * dt
    state[0] = x
    state[1] = v
    state[2] = q
    state[3] = qd


def mode_step(mode: ShaftMode, dt: float) -> np.ndarray:
    """The shaft mode's exact step over ``dt`` and its excitation scale, as
    :func:`_theta_servo` takes it: ``(Phi00, Phi01, Phi10, Phi11, G0, G1, gain,
    omega_ref [rad/s], exponent)``; ``gain`` makes the stationary rms of the modal
    rotation ``rms_urad`` at the reference speed (discrete Lyapunov equation)."""
    from scipy.linalg import expm, solve_discrete_lyapunov

    w = 2.0 * math.pi * mode.freq_hz
    a = np.array([[0.0, 1.0], [-w * w, -2.0 * mode.damping_ratio * w]])
    big = np.zeros((3, 3))
    big[:2, :2] = a
    big[1, 2] = 1.0
    e = expm(big * dt)
    phi, gam = e[:2, :2], e[:2, 2]
    var = solve_discrete_lyapunov(phi, np.outer(gam, gam))[0, 0]
    gain = mode.rms_urad * 1e-6 / math.sqrt(var)
    return np.array([phi[0, 0], phi[0, 1], phi[1, 0], phi[1, 1], gam[0], gam[1], gain,
                     units.dps_to_rads(mode.reference_speed_dps), mode.speed_exponent])


class ThetaAxisMotion:
    """The theta axis following a reference, block after block, with its shaft mode.

    :meth:`advance` takes the reference angle and speed of a block (plus the next
    sample's speed) and returns the axis's actual angle [rad], speed [rad/s], motor
    command [N m] and the shaft mode's rate [rad/s] per control period (the product
    spool's surface moves at ``R (omega + mode_rate)``). ``mode``: the shaft mode (None:
    none); ``seed``, ``seed_offset``: its excitation's random stream.
    """

    def __init__(self, axis: ThetaAxis, dt: float, theta0: float = 0.0, omega0: float = 0.0, *,
                 mode: ShaftMode | None = None, seed: int = 0, seed_offset: int = 0):
        self.axis = axis
        self.dt = float(dt)
        w = 2.0 * math.pi * axis.servo_bandwidth_hz
        self.kp = axis.inertia_kgm2 * w * w
        self.kd = 2.0 * axis.servo_damping_ratio * axis.inertia_kgm2 * w
        self.mode = mode
        self.beta = mode.encoder_participation if mode is not None else 0.0
        self.mode_tab = mode_step(mode, self.dt) if mode is not None and mode.rms_urad > 0 else np.zeros(9)
        if not self.mode_tab[7] > 0:
            self.mode_tab[7] = 1.0
        self.rng = np.random.default_rng(np.random.SeedSequence([seed, seed_offset, 59]))
        self.state = np.array([theta0, omega0, 0.0, 0.0], dtype=float)

    def advance(self, theta_ref: np.ndarray, omega_ref: np.ndarray,
                omega_next: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Follow the reference angle ``theta_ref`` [rad] and rate ``omega_ref`` [rad/s] one control period
        each: (actual angle [rad], actual rate [rad/s], motor command [N m], shaft-mode rate [rad/s]) per
        period; ``omega_next``: the rate after the block (None: the last one)."""
        n = theta_ref.shape[0]
        w_ext = np.empty(n + 1)
        w_ext[:n] = omega_ref
        if omega_next is not None:
            w_ext[n] = omega_next
        else:  # the reference is held after the block
            w_ext[n] = omega_ref[-1] if n else self.state[1]
        th, om, cmd, mr = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
        white = self.rng.standard_normal(n) if self.mode_tab[6] > 0 else np.zeros(n)
        a = self.axis
        _theta_servo(np.ascontiguousarray(theta_ref, float), w_ext, self.dt, a.inertia_kgm2, a.viscous_Nms,
                     a.coulomb_Nm, a.unbalance_Nm, math.radians(a.unbalance_phase_deg), self.kp, self.kd, self.beta,
                     self.mode_tab, white, self.state, th, om, cmd, mr)
        return th, om, cmd, mr

    def snapshot(self) -> dict:
        """The axis state: angle [rad], rate [rad/s], the mode's rotation [rad] and rate [rad/s] and its
        excitation's generator."""
        return {"theta": float(self.state[0]), "omega": float(self.state[1]), "mode": float(self.state[2]),
                "mode_rate": float(self.state[3]), "rng": self.rng.bit_generator.state}

    def restore(self, snap: dict) -> None:
        """Put the axis back into a :meth:`snapshot`."""
        self.state[:] = (snap["theta"], snap["omega"], snap.get("mode", 0.0), snap.get("mode_rate", 0.0))
        if "rng" in snap:
            self.rng.bit_generator.state = snap["rng"]


# --- the load cell -----------------------------------------------------------------------------

class LoadCellDisturbance:
    """The machine's additive load-cell disturbance [N], block after block (see module notes).

    Each source draws from its own seeded generator, so switching one source on or off
    does not change the others' samples. ``jog_start_deg``: the angle at which the
    supply unit jogs once per revolution (a jog rings when the shaft passes it going
    forward); ``seed_offset`` shifts every seed (another noise realisation).
    """

    def __init__(self, d: MachineDisturbances, dt: float, *, jog_start_deg: float = 0.0, seed_offset: int = 0):
        self.d, self.dt = d, float(dt)
        base = np.random.SeedSequence([d.seed, seed_offset])
        seeds = base.spawn(6)
        # (seeds[2] drew the fiber-borne line this model no longer paints on the reading)
        self.rng_rest, self.rng_spin, self.rng_jog = (np.random.default_rng(seeds[i]) for i in (0, 1, 3))
        phases = np.random.default_rng(seeds[4]).uniform(0.0, 2.0 * math.pi, 2)
        self.phase17, self.phase59 = float(phases[0]), float(phases[1])
        self.step = 0
        self.jog_start = math.radians(jog_start_deg)
        self.rings: list[tuple[int, float]] = []   # (start step, phase) of jogs still ringing

    def samples(self, omega: np.ndarray, theta: np.ndarray, *, spinning: bool = True,
                jogging: bool = True) -> np.ndarray:
        """Sensor disturbance [N] for a block with shaft speed ``omega`` [rad/s] and unwrapped
        angle ``theta`` [rad] per step; ``spinning``/``jogging`` select the sources (the rest
        noise always acts). What the fiber brings (the shaft mode) is real tension, not here."""
        d, dt = self.d, self.dt
        n = omega.shape[0]
        t = (self.step + np.arange(n)) * dt
        lc = d.load_cell
        g = lc.broadband_std_g * self.rng_rest.standard_normal(n)
        g += lc.tone_17_g * np.sin(2.0 * math.pi * lc.freq_17_hz * t + self.phase17)
        amp59 = np.full(n, lc.tone_59_g)
        white_spin = self.rng_spin.standard_normal(n)
        if spinning:
            s = np.abs(omega) / units.dps_to_rads(d.spinning.reference_speed_dps)
            g += s * d.spinning.broadband_std_g * white_spin
            amp59 = amp59 + s * d.spinning.resonance_g
        g += amp59 * np.sin(2.0 * math.pi * lc.freq_59_hz * t + self.phase59)
        if jogging:
            g += self._jog_rings(theta, n)
        self.step += n
        return units.gf_to_n(g)

    def snapshot(self) -> dict:
        """JSON-able state of every source (an exact rewind with :meth:`restore`)."""
        return {"rngs": [r.bit_generator.state for r in (self.rng_rest, self.rng_spin, self.rng_jog)],
                "rings": [list(r) for r in self.rings], "step": self.step}

    def restore(self, snap: dict) -> None:
        """Put the generators and filter back into a ``snapshot``."""
        for r, state in zip((self.rng_rest, self.rng_spin, self.rng_jog), snap["rngs"]):
            r.bit_generator.state = state
        self.rings = [(int(a), float(b)) for a, b in snap["rings"]]
        self.step = int(snap["step"])

    def _jog_rings(self, theta: np.ndarray, n: int) -> np.ndarray:
        j = self.d.jog
        out = np.zeros(n)
        # a jog starts where the shaft passes the jog angle going forward
        k = np.floor((theta - self.jog_start) / (2.0 * math.pi))
        for i in np.flatnonzero(np.diff(k) > 0) + 1:
            self.rings.append((self.step + int(i), float(self.rng_jog.uniform(0.0, 2.0 * math.pi))))
        length = int(round(j.duration_s / self.dt))
        keep = []
        for start, phase in self.rings:
            lo = max(start - self.step, 0)
            hi = min(start + length - self.step, n)
            if hi > lo:
                tau = (self.step + np.arange(lo, hi) - start) * self.dt
                out[lo:hi] += j.peak_g * np.exp(-tau / j.decay_s) * np.sin(2.0 * math.pi * j.freq_hz * tau + phase)
            if start + length > self.step + n:
                keep.append((start, phase))
        self.rings = keep
        return out

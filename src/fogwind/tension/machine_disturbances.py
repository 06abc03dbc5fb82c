"""The disturbances the thesis measured on its machine (section 4.3), as per-step streams.

Parameters (:class:`MachineDisturbances`, the ``[disturbances]`` table of a unit model):

* ``load_cell``: the load cell at rest (Fig. 4.16): broadband electrical noise and the two
  lines the thesis found, 17.03 Hz (vibration through the positioning system) and
  59.62 Hz (the main-shaft resonance);
* ``spinning``: the shaft turning (Fig. 4.17): more broadband noise and a louder 59.62 Hz
  line, both in proportion to the shaft speed (the resonance driven by the shaft's own
  motion, reaching the load cell through the frame);
* ``fiber``: with fiber from the product spool over the guide wheel, the shaft's vibration
  reaches the load cell through the fiber (thesis 4.3.1): narrowband around 59.62 Hz, in
  proportion to the shaft speed;
* ``jog``: each coordinated jog of the supply unit rings the positioning system at
  17.03 Hz (Fig. 4.18);
* ``theta_axis``: the product-spool axis under its PD servo (plus the model feedforward
  ``J alpha + B omega``) against the ride clamps' unbalance ``U sin(theta + phi)``
  (thesis 4.3.3): its actual motion is the product fiber's speed, its motor command is
  what the thesis's analog feedforward used.

The load-cell terms are measurement disturbances: they add to what the load cell reads
(and so to what loop 2 sees), not to the fiber's tension. The theta axis acts on the true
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


class FiberVibration(StrictModel):
    """Fiber attached: the main shaft's vibration through the fiber to the load cell (thesis 4.3.1)."""

    vibration_std_g: float = Field(1.5, ge=0, description="narrowband 59.62 Hz vibration at the reference speed, std [g]")
    resonance_q: float = Field(20.0, gt=0, description="quality factor of the shaft resonance's band")
    reference_speed_dps: float = Field(90.0, gt=0, description="speed the std is given at [deg/s]")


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
    fiber: FiberVibration = Field(default_factory=FiberVibration)
    jog: Jog = Field(default_factory=Jog)
    theta_axis: ThetaAxis = Field(default_factory=ThetaAxis)
    seed: int = Field(43, ge=0, description="random seed of the disturbance streams")


def rest_noise_std_g(d: MachineDisturbances) -> float:
    """Std of the load cell at rest [g]: the broadband noise and the two lines (sinusoids)."""
    lc = d.load_cell
    return math.sqrt(lc.broadband_std_g**2 + 0.5 * lc.tone_17_g**2 + 0.5 * lc.tone_59_g**2)


# --- the theta axis ------------------------------------------------------------------------

@njit(cache=True)
def _theta_servo(theta_ref, omega_ref, dt, J, B, U, phi, kp, kd, state, theta, omega, command):  # pragma: no cover
    """PD servo + model feedforward on a rigid axis against ``U sin(theta + phi)``.

    ``omega_ref`` has one sample more than the block (the next block's first), for the
    reference acceleration of the last period. ``state = [theta, omega]`` is advanced.
    """
    n = theta.shape[0]
    x, v = state[0], state[1]
    for k in range(n):
        theta[k] = x
        omega[k] = v
        a_ref = (omega_ref[k + 1] - omega_ref[k]) / dt
        cmd = J * a_ref + B * omega_ref[k] + kp * (theta_ref[k] - x) + kd * (omega_ref[k] - v)
        command[k] = cmd
        acc = (cmd - B * v - U * math.sin(x + phi)) / J
        v += acc * dt  # semi-implicit Euler: stable for servo bandwidths far below 1/dt
        x += v * dt
    state[0] = x
    state[1] = v


class ThetaAxisMotion:
    """The theta axis following a reference, block after block.

    :meth:`advance` takes the reference angle and speed of a block (plus the next
    sample's speed) and returns the axis's actual angle [rad], speed [rad/s] and motor
    command [N m] per control period.
    """

    def __init__(self, axis: ThetaAxis, dt: float, theta0: float = 0.0, omega0: float = 0.0):
        self.axis = axis
        self.dt = float(dt)
        w = 2.0 * math.pi * axis.servo_bandwidth_hz
        self.kp = axis.inertia_kgm2 * w * w
        self.kd = 2.0 * axis.servo_damping_ratio * axis.inertia_kgm2 * w
        self.state = np.array([theta0, omega0], dtype=float)

    def advance(self, theta_ref: np.ndarray, omega_ref: np.ndarray,
                omega_next: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Follow the reference angle ``theta_ref`` [rad] and rate ``omega_ref`` [rad/s] one control period
        each: (actual angle [rad], actual rate [rad/s], motor command) per period; ``omega_next``: the
        rate after the block (None: the last one)."""
        n = theta_ref.shape[0]
        w_ext = np.empty(n + 1)
        w_ext[:n] = omega_ref
        if omega_next is not None:
            w_ext[n] = omega_next
        else:  # the reference is held after the block
            w_ext[n] = omega_ref[-1] if n else self.state[1]
        th, om, cmd = np.empty(n), np.empty(n), np.empty(n)
        a = self.axis
        _theta_servo(np.ascontiguousarray(theta_ref, float), w_ext, self.dt, a.inertia_kgm2, a.viscous_Nms,
                     a.unbalance_Nm, math.radians(a.unbalance_phase_deg), self.kp, self.kd, self.state, th, om, cmd)
        return th, om, cmd

    def snapshot(self) -> dict:
        """The axis state: angle [rad] and rate [rad/s]."""
        return {"theta": float(self.state[0]), "omega": float(self.state[1])}

    def restore(self, snap: dict) -> None:
        """Put the axis back into a :meth:`snapshot`."""
        self.state[:] = (snap["theta"], snap["omega"])


# --- the load cell -----------------------------------------------------------------------------

def _peak_filter(f0: float, q: float, dt: float):
    """2nd-order resonance at ``f0`` with quality ``q`` and its output std for unit white input."""
    from scipy import signal

    b, a = signal.iirpeak(f0, q, fs=1.0 / dt)
    h = signal.lfilter(b, a, np.r_[1.0, np.zeros(20_000)])
    return b, a, float(np.sqrt(np.sum(h * h)))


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
        self.rng_rest, self.rng_spin, self.rng_fiber, self.rng_jog = (np.random.default_rng(s) for s in seeds[:4])
        phases = np.random.default_rng(seeds[4]).uniform(0.0, 2.0 * math.pi, 2)
        self.phase17, self.phase59 = float(phases[0]), float(phases[1])
        self.step = 0
        f = d.fiber
        self.b, self.a, self.peak_std = _peak_filter(d.load_cell.freq_59_hz, f.resonance_q, dt)
        self.zi = np.zeros(max(len(self.a), len(self.b)) - 1)
        self.jog_start = math.radians(jog_start_deg)
        self.rings: list[tuple[int, float]] = []   # (start step, phase) of jogs still ringing

    def samples(self, omega: np.ndarray, theta: np.ndarray, *, spinning: bool = True, fiber: bool = True,
                jogging: bool = True) -> np.ndarray:
        """Disturbance [N] for a block with shaft speed ``omega`` [rad/s] and unwrapped angle
        ``theta`` [rad] per step; ``spinning``/``fiber``/``jogging`` select the sources
        (the rest noise always acts)."""
        from scipy import signal

        d, dt = self.d, self.dt
        n = omega.shape[0]
        t = (self.step + np.arange(n)) * dt
        lc = d.load_cell
        g = lc.broadband_std_g * self.rng_rest.standard_normal(n)
        g += lc.tone_17_g * np.sin(2.0 * math.pi * lc.freq_17_hz * t + self.phase17)
        amp59 = np.full(n, lc.tone_59_g)
        white_spin = self.rng_spin.standard_normal(n)
        white_fiber = self.rng_fiber.standard_normal(n)
        if spinning:
            s = np.abs(omega) / units.dps_to_rads(d.spinning.reference_speed_dps)
            g += s * d.spinning.broadband_std_g * white_spin
            amp59 = amp59 + s * d.spinning.resonance_g
        g += amp59 * np.sin(2.0 * math.pi * lc.freq_59_hz * t + self.phase59)
        narrow, self.zi = signal.lfilter(self.b, self.a, white_fiber, zi=self.zi)
        if fiber:
            s = np.abs(omega) / units.dps_to_rads(d.fiber.reference_speed_dps)
            g += s * d.fiber.vibration_std_g * narrow / self.peak_std
        if jogging:
            g += self._jog_rings(theta, n)
        self.step += n
        return units.gf_to_n(g)

    def snapshot(self) -> dict:
        """JSON-able state of every source (an exact rewind with :meth:`restore`)."""
        return {"rngs": [r.bit_generator.state for r in (self.rng_rest, self.rng_spin, self.rng_fiber, self.rng_jog)],
                "zi": self.zi.tolist(), "rings": [list(r) for r in self.rings], "step": self.step}

    def restore(self, snap: dict) -> None:
        """Put the generators and filter back into a ``snapshot``."""
        for r, state in zip((self.rng_rest, self.rng_spin, self.rng_fiber, self.rng_jog), snap["rngs"]):
            r.bit_generator.state = state
        self.zi = np.array(snap["zi"], dtype=float)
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

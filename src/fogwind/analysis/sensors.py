"""The twin's sensors and the section-4.3 machine disturbances, as per-step input arrays.

The calibration is the shipped ``sensors.toml`` (see its header for what is the thesis's
and what is fitted). This module turns it into the arrays the tension kernel takes
(:func:`fogwind.tension.kernel.step_closed_loop`), all at the control rate:

* :func:`load_cell_noise` - additive load-cell noise [N]: broadband + the 17.03 Hz and
  59.62 Hz lines at rest; more broadband and more 59.62 Hz with the shaft spinning
  (scaled by speed); a ring-down at 17.03 Hz at each jog of the supply unit; and with
  fiber attached, main-shaft vibration (narrowband around 59.62 Hz) reaching the load
  cell through the fiber (scaled by speed);
* :func:`shaft_torque` - mechanism A's spinning-shaft torque excitation [N m] on the
  mandrel side of the theta axis (``[shaft_mode]``), narrowband around 59.62 Hz or white;
* :func:`fogwind.analysis.theta_axis.theta_axis` - the product-spool axis under its
  servo against the ride-clamp unbalance (own module: it is compiled).

Sign conventions: shaft angle and speed positive in the winding sense; noise adds to
the measured tension.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field

from fogwind import units
from fogwind.analysis.spectra import SpectralLine
from fogwind.config import StrictModel, validate

CALIBRATION_FILE = "sensors.toml"


class Daq(StrictModel):
    sample_rate_hz: float = Field(500.0, gt=0)
    record_s: float = Field(10.0, gt=0)
    block_s: float = Field(0.05, gt=0)


class Experiment(StrictModel):
    set_point_g: float = Field(6.0, gt=0)
    speed_dps: float = Field(90.0, gt=0)
    slow_speed_dps: float = Field(60.0, gt=0)
    accel_dps2: float = Field(480.0, gt=0)
    start_s: float = Field(0.6, ge=0)
    jog_start_deg: float = 200.0
    jog_zone_deg: float = Field(22.0, gt=0, lt=360)
    unit: str = Field("A", description="supply unit of machine.toml that ran the experiments")
    gains: dict[str, float] | None = Field(
        None, description="the experiments' loop gains (keys loop1_kp .. loop2_kd); None: the unit's machine.toml gains")


class LoadCell(StrictModel):
    broadband_std_g: float = Field(..., ge=0)
    tone_17_g: float = Field(..., ge=0)
    tone_59_g: float = Field(..., ge=0)
    freq_17_hz: float = Field(17.03, gt=0)
    freq_59_hz: float = Field(59.62, gt=0)
    seed: int = Field(43, ge=0)


class Spinning(StrictModel):
    broadband_std_g: float = Field(..., ge=0)
    resonance_g: float = Field(..., ge=0)
    reference_speed_dps: float = Field(90.0, gt=0)


class Jog(StrictModel):
    peak_g: float = Field(..., ge=0)
    freq_hz: float = Field(17.03, gt=0)
    decay_s: float = Field(0.08, gt=0)
    duration_s: float = Field(0.3, gt=0)


class Winding(StrictModel):
    vibration_std_g: float = Field(..., ge=0)
    resonance_q: float = Field(8.0, gt=0)
    reference_speed_dps: float = Field(90.0, gt=0)


class ThetaAxisModel(StrictModel):
    inertia_kgm2: float = Field(0.02, gt=0)
    viscous_Nms: float = Field(0.0, ge=0)
    unbalance_Nm: float = Field(0.0, ge=0)
    unbalance_phase_deg: float = 0.0
    servo_bandwidth_hz: float = Field(8.0, gt=0)
    servo_damping_ratio: float = Field(1.0, gt=0, description="PD damping: kd = 2 zeta J w_servo (1: critical)")
    feedforward_gain: float = Field(1.0, ge=0)


class FiberPath(StrictModel):
    """Mechanism A: the fiber path's small-signal stiffness at winding tension.

    The thesis's 12.57 N/m is a bending-stiffness lump (chapter-4 SIMULINK model); a tight
    glass fiber is axially stiff (E A / L: 73 GPa, 125 um, 0.4 m: about 2200 N/m). Replaces
    both segments' stiffness of the section-4.3 supply unit (absent: the chapter-4 value).
    """

    stiffness_Npm: float = Field(..., gt=0, description="both segments' stiffness at winding tension [N/m]")


class ShaftMode(StrictModel):
    """Mechanism A: the theta axis as motor + main shaft + mandrel (two inertias).

    The motor (inertia ``motor_inertia_kgm2``, the encoder and the PD servo) drives the
    mandrel side (``theta_axis.inertia_kgm2`` minus it) through the main shaft's
    torsional spring; ``mode_hz`` is the shaft's torsional frequency with the motor free
    (sets the spring), ``damping_ratio`` its structural damping. The spinning shaft
    excites it with a torque on the mandrel side, std ``torque_std_Nm`` at
    ``reference_speed_dps``, in proportion to speed: narrowband around ``excitation_hz``
    (quality ``excitation_q``), or, when ``excitation_q`` is absent, broadband (bearing
    noise, torque ripple): flat across ``excitation_band_hz`` (white without it, up to
    the control rate's Nyquist frequency). ``velocity_loop``:
    the servo's derivative (velocity) term is ``"sampled"`` with the position loop at
    the control rate, or ``"analog"`` (the drive's own fast velocity loop, integrated
    continuously). The mandrel surface motion is the product fiber's speed F_p.
    """

    motor_inertia_kgm2: float = Field(..., gt=0)
    mode_hz: float = Field(..., gt=0)
    damping_ratio: float = Field(0.05, ge=0)
    torque_std_Nm: float = Field(..., ge=0)
    excitation_hz: float = Field(59.62, gt=0)
    excitation_q: float | None = Field(None, gt=0, description="None: broadband excitation")
    excitation_band_hz: tuple[float, float] | None = Field(
        None, description="broadband excitation's band (2nd-order Butterworth band-pass); None: white")
    velocity_loop: Literal["sampled", "analog"] = "sampled"
    reference_speed_dps: float = Field(90.0, gt=0)
    seed: int = Field(1043, ge=0, description="its own noise stream (the load-cell noise stays the same)")


class Line(StrictModel):
    freq_hz: float = Field(..., gt=0)
    label: str


class SensorCalibration(StrictModel):
    """The whole of ``sensors.toml``."""

    daq: Daq = Field(default_factory=Daq)
    experiment: Experiment = Field(default_factory=Experiment)
    load_cell: LoadCell
    spinning: Spinning
    jog: Jog
    winding: Winding
    theta_axis: ThetaAxisModel = Field(default_factory=ThetaAxisModel)
    fiber_path: FiberPath | None = None
    shaft_mode: ShaftMode | None = None
    spectral_lines: list[Line] = Field(default_factory=list)


def calibration_path() -> Path:
    return Path(str(resources.files("fogwind.analysis").joinpath(CALIBRATION_FILE)))


@lru_cache(maxsize=1)
def load_calibration() -> SensorCalibration:
    """The shipped calibration, validated (errors name the file and key)."""
    from fogwind.config import read_toml

    path = calibration_path()
    return validate(SensorCalibration, read_toml(path), str(path))


def spectral_lines() -> list[SpectralLine]:
    """The machine's known spectral lines, for labelling peaks."""
    return [SpectralLine(ln.freq_hz, ln.label) for ln in load_calibration().spectral_lines]


# --- load-cell noise --------------------------------------------------------------------

def _narrowband(rng, n: int, f0: float, q: float, fs: float) -> np.ndarray:
    """Unit-std Gaussian noise through a 2nd-order resonance at ``f0`` with quality ``q``."""
    from scipy import signal

    b, a = signal.iirpeak(f0, q, fs=fs)
    x = signal.lfilter(b, a, rng.standard_normal(n + 2000))[2000:]  # drop the filter's start
    return x / x.std()


def _broadband(rng, n: int, band_hz: tuple[float, float] | None, fs: float) -> np.ndarray:
    """Unit-std Gaussian noise, white or through a 2nd-order Butterworth band-pass."""
    if band_hz is None:
        return rng.standard_normal(n)
    from scipy import signal

    sos = signal.butter(2, band_hz, btype="bandpass", fs=fs, output="sos")
    x = signal.sosfilt(sos, rng.standard_normal(n + 2000))[2000:]
    return x / x.std()


def shaft_torque(cal: SensorCalibration, omega_rads: np.ndarray, dt: float, *, seed_offset: int = 0) -> np.ndarray | None:
    """Mechanism A: the spinning shaft's narrowband torque on the mandrel side [N m] per
    step (``[shaft_mode]``; None when the calibration has no shaft mode)."""
    sm = cal.shaft_mode
    if sm is None:
        return None
    rng = np.random.default_rng(sm.seed + seed_offset)
    s = np.abs(omega_rads) / units.dps_to_rads(sm.reference_speed_dps)
    if sm.excitation_q is None:
        return sm.torque_std_Nm * s * _broadband(rng, omega_rads.size, sm.excitation_band_hz, 1.0 / dt)
    return sm.torque_std_Nm * s * _narrowband(rng, omega_rads.size, sm.excitation_hz, sm.excitation_q, 1.0 / dt)


def jog_times(theta_rad: np.ndarray, dt: float, jog_start_deg: float) -> np.ndarray:
    """Times [s] at which the shaft orientation crosses ``jog_start_deg`` going forward."""
    k = np.floor((theta_rad - np.deg2rad(jog_start_deg)) / (2 * np.pi))
    return np.flatnonzero(np.diff(k) > 0).astype(float) * dt + dt


def load_cell_noise(cal: SensorCalibration, omega_rads: np.ndarray, theta_rad: np.ndarray, dt: float, *,
                    spinning: bool, jogging: bool, fiber: bool, seed_offset: int = 0) -> np.ndarray:
    """Additive load-cell noise [N] per control step (see the module notes).

    Parameters
    ----------
    omega_rads, theta_rad : ndarray
        Shaft speed [rad/s] and unwrapped angle [rad] per step.
    dt : float
        Control period [s].
    spinning, jogging, fiber : bool
        Which sources act: shaft vibration (scaled by |speed|), the supply unit's jog
        at each pass of the jog-zone start, fiber-transmitted shaft vibration.
    """
    lc = cal.load_cell
    n = omega_rads.size
    fs = 1.0 / dt
    t = np.arange(n) * dt
    rng = np.random.default_rng(lc.seed + seed_offset)
    g = lc.broadband_std_g * rng.standard_normal(n)
    g += lc.tone_17_g * np.sin(2 * np.pi * lc.freq_17_hz * t + rng.uniform(0, 2 * np.pi))
    amp59 = np.full(n, lc.tone_59_g)  # one physical line: the main-shaft resonance, louder when spinning
    if spinning:
        s = np.abs(omega_rads) / units.dps_to_rads(cal.spinning.reference_speed_dps)
        g += s * cal.spinning.broadband_std_g * rng.standard_normal(n)
        amp59 = amp59 + s * cal.spinning.resonance_g
    g += amp59 * np.sin(2 * np.pi * lc.freq_59_hz * t + rng.uniform(0, 2 * np.pi))
    if fiber:
        s = np.abs(omega_rads) / units.dps_to_rads(cal.winding.reference_speed_dps)
        g += s * cal.winding.vibration_std_g * _narrowband(rng, n, lc.freq_59_hz, cal.winding.resonance_q, fs)
    if jogging:
        j = cal.jog
        for t0 in jog_times(theta_rad, dt, cal.experiment.jog_start_deg):
            k0 = int(round(t0 / dt))
            k1 = min(n, k0 + int(round(j.duration_s / dt)))
            tau = t[k0:k1] - t[k0]
            g[k0:k1] += j.peak_g * np.exp(-tau / j.decay_s) * np.sin(2 * np.pi * j.freq_hz * tau + rng.uniform(0, 2 * np.pi))
    return units.gf_to_n(g)

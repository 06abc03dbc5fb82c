"""The thesis's section-4.3 experiments run on the twin: records at 500 Hz for 10 s.

Cases (thesis 4.3, nominal 90 dps, slow zone 60 dps, 6 g):

==============  ====================================================================
noise_rest      load cell at rest, no fiber (Fig. 4.16)
noise_spinning  main shaft spinning at 90 dps, no fiber (Fig. 4.17)
noise_jog       spinning + a jog of the supply unit each revolution, no fiber (Fig. 4.18)
pid_constant    winding at constant speed, PID (Fig. 4.19)
pid_slowzone    winding with the slow zone, PID (Fig. 4.20)
ff_constant     constant speed, PID + feedforward from the theta motor command (Fig. 4.22)
ff_slowzone     slow zone, PID + that feedforward (Fig. 4.23)
==============  ====================================================================

The supply unit is the tension area's chapter-4 twin (plant, DAQ and encoder
quantization, unchanged) with the machine twin's tuned loop gains of the unit the
experiments ran on (``machine/data/machine.toml``: one set of gains); this module builds its per-step inputs from the calibration
of :mod:`fogwind.analysis.sensors`: the fiber speed from the theta axis's actual motion,
the feedforward signal from the theta motor command, the load-cell noise. With mechanism
A in the calibration (``[fiber_path]``, ``[shaft_mode]``, see
:mod:`fogwind.analysis.mechanism_a`) the plant's fiber segments get the stiff path's
stiffness and the theta axis carries the shaft's vibration into F_p and the command. The
record is the measured (load-cell) tension, as the thesis's DAQ recorded it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fogwind import units
from fogwind.analysis.sensors import SensorCalibration, load_calibration, load_cell_noise, shaft_torque
from fogwind.analysis.theta_axis import theta_axis

NOISE_CASES = ("noise_rest", "noise_spinning", "noise_jog")
WIND_CASES = ("pid_constant", "pid_slowzone", "ff_constant", "ff_slowzone")
CASES = NOISE_CASES + WIND_CASES


@dataclass
class CaseRecord:
    """One experiment's record at the DAQ rate."""

    name: str
    t_s: np.ndarray
    tension_g: np.ndarray  # what the DAQ records: measured load-cell tension
    shaft_deg: np.ndarray
    set_point_g: float
    true_tension_g: np.ndarray | None = None  # the plant's tension (twin only)
    supply_torque_Nm: np.ndarray | None = None  # the supply motor's torque (twin only)
    notes: list[str] = field(default_factory=list)


def _chapter4_scenario():
    from fogwind.tension.simulate import load_scenario

    return load_scenario("slowzone_friction_noise")  # chapter-4 plant (with friction), gains, sensors


GAIN_KEYS = ("loop1_kp", "loop1_ki", "loop1_kd", "loop2_kp", "loop2_ki", "loop2_kd")


def machine_gains(cal: SensorCalibration) -> dict[str, float]:
    """The experiments' loop gains: ``[experiment.gains]`` of the calibration when given,
    else the machine twin's tuned gains of the experiments' supply unit
    (``machine/data/machine.toml``, ``[units.<unit>]``); keys :data:`GAIN_KEYS`."""
    from fogwind.errors import InputError
    from fogwind.machine.params import load_machine_params

    if cal.experiment.gains is not None:
        missing = sorted(set(GAIN_KEYS) - set(cal.experiment.gains))
        extra = sorted(set(cal.experiment.gains) - set(GAIN_KEYS))
        if missing or extra:
            raise InputError(f"sensors.toml: experiment.gains: needs exactly {', '.join(GAIN_KEYS)}"
                             f" (missing: {', '.join(missing) or '-'}; unknown: {', '.join(extra) or '-'})")
        return dict(cal.experiment.gains)
    units_ = load_machine_params().units
    if cal.experiment.unit not in units_:
        raise InputError(f"sensors.toml: experiment.unit: no unit {cal.experiment.unit!r} in machine.toml "
                         f"(units: {', '.join(sorted(units_))})")
    return units_[cal.experiment.unit].gains()


def machine_scenario(cal: SensorCalibration, gains: dict[str, float] | None = None):
    """The chapter-4 supply unit with the machine's loop gains (:func:`machine_gains`, or
    ``gains`` with the same keys); derivative filters and limits stay chapter 4's."""
    sc = _chapter4_scenario()
    g = machine_gains(cal) if gains is None else gains
    for name in ("loop1", "loop2"):
        update = {k: g[f"{name}_{k}"] for k in ("kp", "ki", "kd")}
        setattr(sc.controller, name, getattr(sc.controller, name).model_copy(update=update))
    return sc


def section43_plant(cal: SensorCalibration, sc):
    """The supply unit's plant of the experiments: chapter 4's, with the fiber path's
    stiffness of ``[fiber_path]`` when the calibration has one (mechanism A)."""
    plant = sc.effective_plant()
    if cal.fiber_path is not None:
        k = cal.fiber_path.stiffness_Npm
        plant = plant.model_copy(update={"k1": k, "k2": k})
    return plant


def run_case(name: str, cal: SensorCalibration | None = None, *, seed_offset: int = 0,
             gains: dict[str, float] | None = None) -> CaseRecord:
    """Run one case (see the module table) and return its 500 Hz record (``gains``:
    loop gains instead of the machine's, keys :data:`GAIN_KEYS`; for the calibration)."""
    from fogwind.tension import kernel as K
    from fogwind.tension.control import fiber_acceleration_from_theta_command
    from fogwind.tension.profiles import SpeedProfile

    if name not in CASES:
        raise ValueError(f"unknown case {name!r}; cases: {', '.join(CASES)}")
    cal = cal or load_calibration()
    sc = machine_scenario(cal, gains)
    dt = sc.controller.dt
    n = int(round(cal.daq.record_s / dt))
    decim = max(1, int(round(1.0 / (dt * cal.daq.sample_rate_hz))))
    ex = cal.experiment
    if name in NOISE_CASES:
        w = 0.0 if name == "noise_rest" else units.dps_to_rads(ex.speed_dps)
        omega = np.full(n, w)
        theta = np.deg2rad(ex.jog_start_deg - 80.0) + w * np.arange(n) * dt  # first jog ~0.9 s in
        noise = load_cell_noise(cal, omega, theta, dt, spinning=w > 0, jogging=name == "noise_jog", fiber=False,
                                seed_offset=seed_offset)
        lsb = sc.sensors.daq_lsb_N()
        meas = np.round(noise / lsb) * lsb if lsb > 0 else noise
        rec = units.n_to_gf(meas[::decim])
        t = np.arange(rec.size) * dt * decim
        return CaseRecord(name, t, rec, np.rad2deg(theta[::decim]), 0.0)

    slow = name.endswith("slowzone")
    use_ff = name.startswith("ff")
    prof = SpeedProfile(rest_s=ex.start_s, accel_dps2=ex.accel_dps2, speed_dps=ex.speed_dps, slow_zone=slow,
                        slow_speed_dps=ex.slow_speed_dps, jog_start_deg=ex.jog_start_deg, jog_zone_deg=ex.jog_zone_deg,
                        winding_radius_m=sc.profile.winding_radius_m)
    th_ref, om_ref = prof.angular_speed(n, dt)
    theta, omega, command = theta_axis(cal, th_ref, om_ref, dt, shaft_torque(cal, om_ref, dt, seed_offset=seed_offset))
    radius = prof.winding_radius_m
    f_p = omega * radius
    ff = cal.theta_axis.feedforward_gain * fiber_acceleration_from_theta_command(
        command, cal.theta_axis.inertia_kgm2, radius)
    noise = load_cell_noise(cal, omega, theta, dt, spinning=True, jogging=True, fiber=True, seed_offset=seed_offset)
    plant = section43_plant(cal, sc)
    c = K.controller_array(sc.controller, plant, daq_lsb_N=sc.sensors.daq_lsb_N(), daq_range_N=sc.sensors.daq_range_N(),
                           encoder_lsb_m=sc.sensors.encoder_lsb_m(plant.arm_length), decimation=decim)
    set_n = units.gf_to_n(ex.set_point_g)
    flags = K.settings_array(tension_set_N=set_n, feedforward=use_ff)
    x = K.initial_state(plant, set_n, 0.0, gain1=sc.controller.gain1)
    out = K.output_buffer(n, decim)
    rows, diverged = K.step_closed_loop(x, plant.to_array(), c, flags, f_p, ff, noise, out)
    notes = [] if diverged < 0 else [f"the loop diverged at t = {(diverged + 1) * dt:.3f} s"]
    rec = out[:rows]
    return CaseRecord(name, rec[:, K.O_T], units.n_to_gf(rec[:, K.O_TMEAS]), np.rad2deg(theta[::decim][:rows]),
                      ex.set_point_g, units.n_to_gf(rec[:, K.O_TTRUE]), rec[:, K.O_ES].copy(), notes)

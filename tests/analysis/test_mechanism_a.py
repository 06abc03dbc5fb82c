"""Mechanism A of the section-4.3 calibration: a stiff fiber path and a two-inertia theta axis.

``sensors.toml`` ``[fiber_path]``: the supply unit's fiber segments at a tight glass
fiber's axial stiffness; ``[shaft_mode]``: the theta axis as motor + main shaft +
mandrel with the spinning shaft's torque excitation on the mandrel side. These tests
prove the mechanism's pieces (the conclusions themselves: test_section43.py).
"""

from __future__ import annotations

import numpy as np
import pytest

from fogwind import units
from fogwind.analysis.sensors import load_calibration, shaft_torque
from fogwind.analysis.theta_axis import shaft_stiffness, theta_axis

DT = 1e-3


def _band_amplitude(x, fs, lo, hi):
    x = x - x.mean()
    f = np.fft.rfftfreq(x.size, 1.0 / fs)
    p = np.abs(np.fft.rfft(x)) ** 2
    return np.sqrt(2.0 * p[(f >= lo) & (f < hi)].sum()) / x.size


def rigid_calibration():
    """The calibration without mechanism A's shaft mode (rigid theta axis)."""
    return load_calibration().model_copy(update={"shaft_mode": None})


def test_only_the_section43_twin_has_the_stiff_fiber_path():
    """The chapter-4 reproduction (the thesis's SIMULINK model) keeps 12.57 N/m; the
    section-4.3 supply unit gets the calibration's tight-fiber stiffness."""
    from fogwind.analysis.experiments43 import _chapter4_scenario, machine_scenario, section43_plant

    cal = load_calibration()
    ch4 = _chapter4_scenario().effective_plant()
    assert (ch4.k1, ch4.k2) == (12.57, 12.57)
    p = section43_plant(cal, machine_scenario(cal))
    assert p.k1 == p.k2 == cal.fiber_path.stiffness_Npm > 1000.0
    assert p.model_copy(update={"k1": 12.57, "k2": 12.57}) == ch4  # nothing else changed


def test_two_mass_axis_with_a_stiff_shaft_is_the_rigid_axis():
    """A very stiff shaft makes the two-inertia axis follow the rigid one (same servo,
    same unbalance); the shaft's free frequency is what the stiffness was built for."""
    rigid = rigid_calibration().model_copy(deep=True)
    rigid.theta_axis.servo_damping_ratio = 1.0  # a velocity gain the 1 kHz sampled loop holds on the motor alone
    two = load_calibration().model_copy(deep=True)
    two.theta_axis.servo_damping_ratio = 1.0
    two.shaft_mode.velocity_loop = "sampled"
    two.shaft_mode.mode_hz = 2000.0
    two.shaft_mode.damping_ratio = 0.1  # the stiff shaft's own ringing damped out
    n = 20_000
    w_ref = np.full(n, units.dps_to_rads(90.0))
    th_ref = w_ref * np.arange(n) * DT
    th0, w0, u0 = theta_axis(rigid, th_ref, w_ref, DT)
    th1, w1, u1 = theta_axis(two, th_ref, w_ref, DT)
    np.testing.assert_allclose(th1, th0, atol=2e-5)
    np.testing.assert_allclose(u1, u0, atol=0.02 * rigid.theta_axis.unbalance_Nm)
    J, Jm = 0.02, 0.005
    k = shaft_stiffness(J, Jm, 100.0)
    assert np.sqrt(k * J / (Jm * (J - Jm))) / (2 * np.pi) == pytest.approx(100.0)


def _shaken_at_constant_speed(n: int):
    """The shipped axis without unbalance at 90 dps for ``n`` steps with the shipped shaft
    torque: ``(cal, theta_ref, omega_ref, torque)``."""
    cal = load_calibration().model_copy(deep=True)
    cal.theta_axis.unbalance_Nm = 0.0
    w_ref = np.full(n, units.dps_to_rads(90.0))
    return cal, w_ref * np.arange(n) * DT, w_ref, shaft_torque(cal, w_ref, DT)


def test_shaft_excitation_moves_the_mandrel_and_the_command_carries_it():
    """The spinning shaft's torque excitation makes the mandrel surface vibrate at the
    main-shaft resonance (micrometres), and the servo's command carries that vibration."""
    cal, th_ref, w_ref, tq = _shaken_at_constant_speed(10_000)
    assert tq.std() == pytest.approx(cal.shaft_mode.torque_std_Nm, rel=0.01)
    _, w, u = theta_axis(cal, th_ref, w_ref, DT, tq)
    r = 0.0127
    surface_um = np.cumsum((w - w_ref) * r) * DT * 1e6
    surface_um -= np.convolve(surface_um, np.ones(101) / 101, "same")
    vib = _band_amplitude(surface_um[1000:-1000], 1 / DT, 55, 65)
    assert 1.0 < vib < 100.0  # micrometres at the mandrel surface
    assert _band_amplitude(u, 1 / DT, 55, 65) > 0.1 * _band_amplitude(tq, 1 / DT, 55, 65)
    _, w0, u0 = theta_axis(cal, th_ref, w_ref, DT, np.zeros(len(tq)))
    assert _band_amplitude(u0, 1 / DT, 55, 65) < 1e-6


#: the loop gains fitted for the thesis's soft springs (the calibration before mechanism A);
#: the stiff-path gains are not stable on the soft plant
SOFT_FIBER_GAINS = {"loop1_kp": 0.629, "loop1_ki": 3.27, "loop1_kd": 0.0825,
                    "loop2_kp": 0.609, "loop2_ki": 0.586, "loop2_kd": 0.00883}


def _true59(name, cal, gains=None):
    from fogwind.analysis.experiments43 import run_case

    r = run_case(name, cal, gains=gains)
    assert not r.notes
    return _band_amplitude(r.true_tension_g[500:], 500.0, 50.0, 70.0)


def test_feedforward_cancels_part_of_the_true_tension_line_only_with_a_stiff_fiber():
    """The mechanism: with the stiff fiber path, feedforward from the theta command
    cancels part of the TRUE tension at the main-shaft resonance; with the thesis's soft
    springs (and the gains fitted for them) the same shaft vibration makes almost no
    tension and FF changes nothing."""
    stiff = load_calibration()
    pid_stiff, ff_stiff = _true59("pid_constant", stiff), _true59("ff_constant", stiff)
    assert ff_stiff < 0.8 * pid_stiff
    soft = stiff.model_copy(deep=True)
    soft.fiber_path = None
    pid_soft, ff_soft = _true59("pid_constant", soft, SOFT_FIBER_GAINS), _true59("ff_constant", soft, SOFT_FIBER_GAINS)
    assert pid_soft < 0.1 * pid_stiff  # the soft springs turn the vibration into almost no tension
    assert abs(pid_soft - ff_soft) < 0.1 * (pid_stiff - ff_stiff)  # so FF has nothing to cancel


def test_stiff_fiber_loop_matches_scipy():
    """The kernel with the stiff segments (the what-if's stiffness) and the section-4.3
    loop gains, driven by a fiber speed vibrating at 59.62 Hz with the feedforward on,
    against scipy DOP853 on the same sampled controller: within 0.001 g (no friction:
    the reference uses the smooth variant)."""
    from fogwind.analysis.experiments43 import machine_scenario, section43_plant
    from fogwind.tension import kernel as kn
    from fogwind.tension import plant as pl
    from fogwind.tension import reference

    cal = load_calibration()
    sc = machine_scenario(cal)
    params = section43_plant(cal, sc).model_copy(update={"coulomb_friction_N": 0.0})
    p = params.to_array()
    c = kn.controller_array(sc.controller, params, decimation=1)
    n = 1500
    t = np.arange(n) * DT
    f_p = 0.02 + 0.005 * np.sin(2 * np.pi * 59.62 * t) * np.clip(t / 0.2, 0, 1)
    ff = np.gradient(f_p, DT)
    noise = np.zeros(n)
    set_n = units.gf_to_n(6.0)
    flags = kn.settings_array(tension_set_N=set_n, feedforward=True)
    x0 = kn.initial_state(params, set_n, 0.02, gain1=sc.controller.gain1)
    x = x0.copy()
    out = kn.output_buffer(n, 1)
    rows, div = kn.step_closed_loop(x, p, c, flags, f_p, ff, noise, out)
    assert div < 0 and rows == n
    tension_g = units.n_to_gf(out[:n, kn.O_TTRUE])
    assert tension_g[500:].std() > 0.05  # the vibration makes tension: the check has teeth
    law = reference.kernel_controller(p, c, flags, x0, f_p, ff, noise)
    ref = reference.simulate_scipy(params, x0[:pl.N_STATES], (n - 1) * DT, DT, law, f_p[:n - 1])
    err = np.abs(units.n_to_gf(ref.tension(params)) - tension_g)
    assert err.max() < 1e-3, err.max()


def test_what_mechanism_a_asks_of_the_machine_is_within_its_limits():
    """The report's plausibility numbers: micrometres of shaft vibration, the supply
    motor's torque well inside its limit, no slack fiber, and FF taking a real part off
    the true-tension line (the measured fraction the conclusions rest on)."""
    from fogwind.analysis.mechanism_a import plausibility

    p = plausibility(load_calibration())
    assert 1.0 < p["mandrel_vibration_um_rms"] < 50.0
    assert p["supply_torque_max_Nm"] < 0.5 * p["supply_torque_limit_Nm"]
    assert p["min_true_tension_g"] > 0.0
    assert p["ff_over_pid_line"] < 0.8
    assert p["true_line_pid_g_rms"] > 0.5  # the line is a real part of the 1.5 g raw std


# --- the 59.62 Hz line as a closed-loop resonance of the main shaft ---------------------

LINE_HZ = 59.62


def test_the_59_62_hz_line_is_a_lightly_damped_closed_loop_shaft_mode():
    """With the servo in the loop, the axis has a lightly damped mode at the thesis's
    59.62 Hz (set by the shaft stiffness, the inertias and the servo's velocity loop),
    while the excitation is flat across the line: the mode sets the frequency."""
    from scipy import signal

    from fogwind.analysis.calibrate43 import is_resonance
    from fogwind.analysis.mechanism_a import closed_loop_modes, resonance_peak_hz, torque_response

    cal = load_calibration()
    assert is_resonance(cal)
    assert resonance_peak_hz(cal) == pytest.approx(LINE_HZ, abs=0.05)
    f_mode, damping = closed_loop_modes(cal)[0]
    assert f_mode == pytest.approx(LINE_HZ, abs=0.5)
    assert 0.02 <= damping <= 0.1
    f = np.linspace(40.0, 80.0, 401)
    gain = np.abs(torque_response(cal, f)[0])
    half = f[gain >= gain.max() / np.sqrt(2)]
    assert half.max() - half.min() == pytest.approx(2 * damping * f_mode, rel=0.15)  # -3 dB width of the mode
    sos = signal.butter(2, cal.shaft_mode.excitation_band_hz, btype="bandpass", fs=1 / DT, output="sos")
    _, h = signal.sosfreqz(sos, worN=f[(f >= 50) & (f <= 70)], fs=1 / DT)
    assert np.abs(h).max() / np.abs(h).min() < 1.1  # the torque is flat (+-0.4 dB) across the line


def test_simulated_axis_has_the_linear_model_resonance():
    """The compiled axis (position loop sampled at 1 kHz, velocity loop analog), shaken by
    the shipped broadband torque at constant speed, has the linear model's response from
    torque to mandrel speed (Welch estimate) around the mode."""
    from scipy import signal

    from fogwind.analysis.mechanism_a import torque_response

    cal, th_ref, w_ref, tq = _shaken_at_constant_speed(60_000)
    _, w, _ = theta_axis(cal, th_ref, w_ref, DT, tq)
    # the mandrel speed sampled at the step's start answers the torque held over the step before
    f, pxy = signal.csd(tq[1000:-1], w[1001:] - w_ref[1001:], fs=1 / DT, nperseg=2048)
    _, pxx = signal.welch(tq[1000:-1], fs=1 / DT, nperseg=2048)
    h_sim = np.abs(pxy / pxx)
    band = (f > 40) & (f < 80)
    assert f[band][np.argmax(h_sim[band])] == pytest.approx(LINE_HZ, abs=0.5)
    for f0 in (50.0, LINE_HZ, 70.0):
        k = np.argmin(np.abs(f - f0))
        assert h_sim[k] == pytest.approx(abs(torque_response(cal, f[k])[0][0]), rel=0.15)


def test_a_plain_pd_servo_cannot_make_the_mode():
    """With the servo's velocity gain at critical damping of the rigid axis (the round-1
    PD, kd = 2 J w), no shaft stiffness (free frequency 40-400 Hz) gives a closed-loop mode
    in 50-70 Hz damped less than 0.25 (the least: 0.28): the stiff velocity loop is
    what makes the shaft ring."""
    from fogwind.analysis.mechanism_a import closed_loop_modes

    cal = load_calibration().model_copy(deep=True)
    cal.theta_axis.servo_damping_ratio = 1.0
    damping = []
    for mode_hz in np.geomspace(40.0, 400.0, 200):
        cal.shaft_mode.mode_hz = mode_hz
        damping += [z for f, z in closed_loop_modes(cal) if 50.0 <= f <= 70.0]
    assert damping and min(damping) > 0.25
    shipped = load_calibration()
    assert closed_loop_modes(shipped)[0][1] < 0.1  # the same check on the shipped servo


def test_the_command_carries_the_mandrel_motion_at_the_line():
    """What lets the feedforward cut the line: at the resonance the servo command is a
    large, nearly in-phase share of the mandrel's inertial torque J a (the shaft passes
    the ringing mandrel's torque to the held motor)."""
    from fogwind.analysis.mechanism_a import torque_response

    _, seen = torque_response(load_calibration(), LINE_HZ)
    assert 0.4 < abs(seen[0]) < 1.0
    assert abs(np.angle(seen[0], deg=True)) < 30.0


def test_a_motor_heavy_axis_rings_on_less_torque_but_the_feedforward_sees_less():
    """The trade-off the shipped axis sits on (what-if, same mandrel vibration, resonance
    re-placed at 59.62 Hz): with most of the inertia on the motor side the mode rings on
    a smaller torque and the servo spends less, but its command then carries less of
    the mandrel's motion, so the feedforward cuts less of the true-tension line."""
    from fogwind.analysis.mechanism_a import closed_loop_modes, plausibility, resonance_peak_hz, what_if_axis

    cal = load_calibration()
    base = plausibility(cal)
    alt_cal = what_if_axis(cal, motor_inertia_kgm2=0.016)
    assert cal.shaft_mode.motor_inertia_kgm2 != 0.016  # the shipped calibration is untouched
    assert resonance_peak_hz(alt_cal) == pytest.approx(LINE_HZ, abs=0.05)
    assert closed_loop_modes(alt_cal)[0][1] < 0.1
    alt = plausibility(alt_cal)
    assert alt["mandrel_vibration_um_rms"] == pytest.approx(base["mandrel_vibration_um_rms"], rel=0.02)
    assert alt["shaft_torque_std_Nm"] < 0.5 * base["shaft_torque_std_Nm"]
    assert alt["theta_command_line_Nm_rms"] < 0.5 * base["theta_command_line_Nm_rms"]
    assert alt["command_sees_mandrel"] < 0.5 * base["command_sees_mandrel"]
    assert alt["ff_over_pid_line"] > base["ff_over_pid_line"] + 0.1

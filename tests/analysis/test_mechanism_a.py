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
    rigid = rigid_calibration()
    two = load_calibration().model_copy(deep=True)
    two.shaft_mode.mode_hz = 2000.0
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


def test_shaft_excitation_moves_the_mandrel_and_the_command_carries_it():
    """The spinning shaft's torque excitation makes the mandrel surface vibrate at the
    main-shaft resonance (micrometres), and the servo's command carries that vibration."""
    cal = load_calibration().model_copy(deep=True)
    cal.theta_axis.unbalance_Nm = 0.0
    n = 10_000
    w_ref = np.full(n, units.dps_to_rads(90.0))
    th_ref = w_ref * np.arange(n) * DT
    tq = shaft_torque(cal, w_ref, DT)
    assert tq.std() == pytest.approx(cal.shaft_mode.torque_std_Nm, rel=0.01)
    _, w, u = theta_axis(cal, th_ref, w_ref, DT, tq)
    r = 0.0127
    surface_um = np.cumsum((w - w_ref) * r) * DT * 1e6
    surface_um -= np.convolve(surface_um, np.ones(101) / 101, "same")
    vib = _band_amplitude(surface_um[1000:-1000], 1 / DT, 55, 65)
    assert 1.0 < vib < 100.0  # micrometres at the mandrel surface
    assert _band_amplitude(u, 1 / DT, 55, 65) > 0.1 * _band_amplitude(tq, 1 / DT, 55, 65)
    _, w0, u0 = theta_axis(cal, th_ref, w_ref, DT, np.zeros(n))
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

"""The compiled closed-loop kernel: physics invariants, events, blocks, divergence."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind import units
from fogwind.tension import control as ctl
from fogwind.tension import kernel as K
from fogwind.tension import plant as pl
from fogwind.tension.profiles import SpeedProfile
from fogwind.tension.simulate import load_scenario

T_SET = units.gf_to_n(6.0)


@pytest.fixture(scope="module")
def cal():
    """The chapter-4 calibration (gains, plant) via its slow-zone friction scenario."""
    return load_scenario("slowzone_friction")


def simulate(sc_plant, cfg, f_p, *, flags=None, x=None, decim=1, substeps=None, noise=None, ff=None, **carr):
    p = sc_plant.to_array()
    c = K.controller_array(cfg, sc_plant, decimation=decim, substeps=substeps, **carr)
    flags = K.settings_array(tension_set_N=T_SET) if flags is None else flags
    x = K.initial_state(sc_plant, T_SET, gain1=cfg.gain1) if x is None else x
    n = len(f_p)
    out = K.output_buffer(n, decim)
    rows, div = K.step_closed_loop(x, p, c, flags, f_p, np.zeros(n) if ff is None else ff,
                                   np.zeros(n) if noise is None else noise, out)
    return x, out[:rows], div


def test_steady_state_tension_is_half_the_dancer_force_at_rest(cal):
    plant = cal.plant.model_copy(update={"coulomb_friction_N": 0.0})
    x0 = K.initial_state(plant, T_SET)
    x0[K.K_XK2] *= 1.3  # start off the set point; the loops bring it back
    x, rec, div = simulate(plant, cal.controller, np.zeros(20000), x=x0)
    assert div == -1
    last = rec[-1]
    assert last[K.O_TTRUE] == pytest.approx(T_SET, rel=1e-4)
    assert last[K.O_TTRUE] == pytest.approx(last[K.O_ED] / 2, rel=1e-4)


def test_steady_winding_pulley_drag_splits_the_tensions(cal):
    plant = cal.plant.model_copy(update={"coulomb_friction_N": 0.0})
    v = 0.02
    x0 = K.initial_state(plant, T_SET, fiber_speed=v)
    x, rec, div = simulate(plant, cal.controller, np.full(5000, v), x=x0)
    assert div == -1
    last = rec[-1]
    drag = plant.B_rd * v / plant.r_d**2
    assert last[K.O_TTRUE] - last[K.O_T1] == pytest.approx(drag, rel=1e-6)
    assert last[K.O_ED] == pytest.approx(last[K.O_TTRUE] + last[K.O_T1], rel=1e-6)
    assert last[K.O_WS] * plant.r_s == pytest.approx(v, rel=1e-6)


def test_fiber_is_conserved(cal):
    """Paid out = wound on + change of the loop's fiber length (2 x_d minus stretch)."""
    plant = cal.plant
    f_p = SpeedProfile(slow_zone=True, winding_radius_m=0.0128).fiber_speed(10000, 1e-3)
    x0 = K.initial_state(plant, T_SET)
    start = x0.copy()
    x, rec, div = simulate(plant, cal.controller, f_p, x=x0)
    assert div == -1
    paid, wound = x[K.K_LPAID], x[K.K_LWOUND]
    assert wound == pytest.approx(f_p.sum() * 1e-3, rel=1e-12)
    loop_change = 2 * (x[K.K_XD] - start[K.K_XD]) - (x[K.K_XK1] + x[K.K_XK2] - start[K.K_XK1] - start[K.K_XK2])
    assert paid > 0.1
    assert paid == pytest.approx(wound + loop_change, abs=1e-10)


def test_dancer_natural_frequency_matches_the_parameters():
    plant = pl.PlantParams()
    cfg = ctl.ControllerConfig()
    x0 = K.initial_state(plant, T_SET)
    x0[K.K_PLD] = plant.M_d * 1e-3  # a 1 mm/s kick
    flags = K.settings_array(loop1=False, loop2=False, brake=True, dancer_bias_N=2 * T_SET)
    dt = 1e-3
    x, rec, div = simulate(plant, cfg, np.zeros(4000), x=x0, flags=flags)
    xd = rec[:, K.O_XD] - rec[:, K.O_XD].mean()
    up = np.nonzero((xd[:-1] < 0) & (xd[1:] >= 0))[0]
    frac = -xd[up] / (xd[up + 1] - xd[up])
    period = np.diff((up + frac) * dt).mean()
    f_measured = 1.0 / period
    # the linear model with the spool braked (spool states removed)
    A = pl.linear_matrices(plant, with_position=True)[0]
    keep = [1, 2, 3, 4, 5]
    w_lin = np.abs(np.linalg.eigvals(A[np.ix_(keep, keep)]).imag).max()
    assert f_measured == pytest.approx(w_lin / (2 * np.pi), rel=2e-3)
    # and the mass on the two fiber springs, sqrt((k1 + k2) / M_d), within the pulley coupling
    f_simple = np.sqrt((plant.k1 + plant.k2) / plant.M_d) / (2 * np.pi)
    assert f_measured == pytest.approx(f_simple, rel=0.03)


@given(st.lists(st.integers(1, 700), min_size=1, max_size=6))
@settings(max_examples=25, deadline=None)
def test_block_after_block_equals_one_call(blocks):
    sc = load_scenario("slowzone_friction_noise")
    plant, cfg = sc.plant, sc.controller
    n = sum(blocks)
    f_p = sc.profile.model_copy(update={"rest_s": 0.1}).fiber_speed(n, cfg.dt)
    noise = sc.noise.samples(n, cfg.dt)
    ff = ctl.fiber_acceleration_from_profile(f_p, cfg.dt)
    flags = K.settings_array(tension_set_N=T_SET, feedforward=True)
    x_one, rec_one, _ = simulate(plant, cfg, f_p, noise=noise, ff=ff, flags=flags, decim=3)
    x = K.initial_state(plant, T_SET, gain1=cfg.gain1)
    c = K.controller_array(cfg, plant, decimation=3)
    rows = []
    k0 = 0
    for b in blocks:
        out = K.output_buffer(b, 3)
        r, _ = K.step_closed_loop(x, plant.to_array(), c, flags, f_p[k0:k0 + b], ff[k0:k0 + b], noise[k0:k0 + b], out)
        rows.append(out[:r])
        k0 += b
    np.testing.assert_array_equal(np.vstack(rows), rec_one)
    np.testing.assert_array_equal(x, x_one)


def test_stuck_dancer_has_zero_velocity_and_friction_never_exceeds_its_level(cal):
    sc = load_scenario("slowzone_friction")
    from fogwind.tension.simulate import run_scenario

    res = run_scenario(sc)
    v = res.signals["dancer_vel_mps"]
    f = res.signals["friction_N"]
    fc = sc.plant.coulomb_friction_N
    fs = fc * sc.plant.static_friction_ratio
    assert fs > fc  # the model's breakaway level is above the kinetic
    stuck = v == 0.0
    assert 0.05 < stuck.mean() < 0.95  # it both sticks and slips
    assert np.all(np.abs(f) <= fs * (1 + 1e-9))  # stuck: up to the static level
    assert np.abs(f[stuck]).max() > fc  # held beyond the kinetic level at times (breakaway)
    assert np.all(np.abs(f[~stuck]) == pytest.approx(fc))  # sliding: the kinetic level


def test_slack_segment_and_event_accuracy():
    """A large mandrel at 90 dps whose product spool stops dead: the supply spool keeps
    paying out and segment 1 goes slack; events keep RK4 with one substep accurate."""
    sc = load_scenario("constant")
    plant = sc.plant.model_copy(update={"coulomb_friction_N": 0.0})
    f_p = sc.profile.model_copy(update={"winding_radius_m": 0.2}).fiber_speed(4000, 1e-3)
    f_p[2500:] = 0.0   # a crash stop of the product spool
    # a slower loop 1 (the earlier point fit's gains) lets segment 1 go slack; the shipped one
    # stops the spool before it does
    cfg = sc.controller.model_copy(update={"loop1": sc.controller.loop1.model_copy(
        update={"kp": 0.9976, "ki": 0.4108, "kd": 0.02329})})
    _, rec1, d1 = simulate(plant, cfg, f_p, substeps=1)
    _, rec16, d16 = simulate(plant, cfg, f_p, substeps=16)
    assert d1 == d16 == -1
    t1 = rec16[:, K.O_T1]
    assert np.any(t1 == 0.0) and np.all(t1 >= 0.0)  # slack episodes, never negative
    err_g = units.n_to_gf(np.abs(rec1[:, K.O_TTRUE] - rec16[:, K.O_TTRUE])).max()
    assert err_g < 1e-3


def test_unstable_gains_are_reported_as_divergence():
    plant = pl.PlantParams()
    cfg = ctl.ControllerConfig(loop2=ctl.PIDGains(kp=60.0, ki=500.0, kd=0.0, out_min=-50, out_max=50))
    f_p = SpeedProfile().fiber_speed(5000, 1e-3)
    x, rec, div = simulate(plant, cfg, f_p)
    assert 0 <= div < 5000
    assert x[K.K_STEP] == div + 1
    assert np.all(np.isfinite(rec))


def test_loops_off_hold_the_bias_commands():
    plant = pl.PlantParams()
    cfg = ctl.ControllerConfig()
    flags = K.settings_array(loop1=False, loop2=False, brake=True, dancer_bias_N=0.05, supply_bias_Nm=-0.001)
    x, rec, div = simulate(plant, cfg, np.zeros(100), flags=flags)
    np.testing.assert_allclose(rec[:, K.O_ED], 0.05)
    np.testing.assert_allclose(rec[:, K.O_ES], -0.001)
    np.testing.assert_allclose(rec[:, K.O_WS], 0.0)  # braked spool stays still


def test_tension_states_driven_block_after_block(cal):
    """Thesis 3.4 states as flag changes between kernel calls: OFF -> PASSIVE -> ACTIVE.

    ACTIVE lowers the dancer from the spring probe to horizontal by ramping loop 1's set
    point (a step from the probe would slacken the fiber), with loop 2 engaged.
    """
    plant, cfg = cal.plant.model_copy(update={"coulomb_friction_N": 0.0}), cal.controller
    p = plant.to_array()
    c = K.controller_array(cfg, plant, decimation=10)
    x = K.initial_state(plant, T_SET, gain1=cfg.gain1)

    def block(flags, n):
        zeros = np.zeros(n)
        out = K.output_buffer(n, 10)
        rows, div = K.step_closed_loop(x, p, c, flags, zeros, zeros, zeros, out)
        assert div == -1
        return out[:rows]

    off = block(K.settings_array(loop1=False, loop2=False, brake=True, dancer_bias_N=2 * T_SET), 3000)
    assert np.all(off[:, K.O_WS] == 0.0)
    assert off[-1, K.O_TTRUE] == pytest.approx(T_SET, rel=0.02)  # the bias keeps the tension
    pull = units.gf_to_n(20.0) * plant.r_s  # supply pulls back with 20 g at the spool rim
    passive = block(K.settings_array(loop1=False, loop2=False, dancer_bias_N=units.gf_to_n(2.0), supply_bias_Nm=-pull), 8000)
    assert passive[-1, K.O_XD] < plant.probe_position  # dancer up against the spring probe
    assert passive[-1, K.O_T1] == pytest.approx(units.gf_to_n(20.0), rel=0.02)
    x_probe = x[K.K_XD]
    hold = -T_SET * plant.r_s  # known holding torque as the supply bias
    for i in range(40):  # 2 s ramp of the dancer set point to horizontal
        block(K.settings_array(tension_set_N=T_SET, supply_bias_Nm=hold, dancer_set_m=x_probe * (1 - (i + 1) / 40)), 50)
    active = block(K.settings_array(tension_set_N=T_SET, supply_bias_Nm=hold), 15000)
    assert abs(active[-1, K.O_XD]) < 5e-5  # servo brought the dancer back to horizontal
    assert active[-1, K.O_TTRUE] == pytest.approx(T_SET, rel=0.02)   # loop 2 integrates slowly
    assert x[K.K_STEP] == 3000 + 8000 + 2000 + 15000


def test_kernel_matches_solve_ivp_open_loop_with_slack():
    """Commands held, no friction: the kernel's RK4 + events vs scipy at tight tolerance."""
    from scipy.integrate import solve_ivp

    plant = pl.PlantParams()
    p = plant.to_array()
    cfg = ctl.ControllerConfig()
    n = 1500
    dt = cfg.dt
    t = np.arange(n) * dt
    f_p = 0.03 * np.sin(2 * np.pi * 1.5 * t) ** 2 + 0.02 * (t > 0.5)  # tugs that slacken segment 1
    flags = K.settings_array(loop1=False, loop2=False, dancer_bias_N=2 * T_SET, supply_bias_Nm=0.3 * T_SET * plant.r_s)
    x0 = K.initial_state(plant, T_SET)
    _, rec, div = simulate(plant, cfg, f_p, x=x0.copy(), flags=flags)
    assert div == -1
    y = x0[:pl.N_STATES].copy()
    ref = np.empty(n)
    e_s, e_d = 0.3 * T_SET * plant.r_s, 2 * T_SET
    for k in range(n):
        ref[k] = pl.load_cell_tension(y, p)
        sol = solve_ivp(lambda _t, s: pl.rhs(s, e_s, e_d, f_p[k], p), (0.0, dt), y, method="DOP853", rtol=1e-11, atol=1e-14)
        y = sol.y[:, -1]
    assert np.any(rec[:, K.O_T1] == 0.0)  # slack episodes happened
    err_g = units.n_to_gf(np.abs(rec[:, K.O_TTRUE] - ref)).max()
    assert err_g < 1e-4

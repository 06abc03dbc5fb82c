"""The exact step of the braked supply unit (spool held) against RK4 and scipy.

A riding unit of the machine twin runs with its brake on and both loops off, the dancer
motor at a bias. Between events its plant is linear, so the kernel takes the exact affine
step with the braked tables (:func:`kernel.affine_step_tables` ``[1, mode]``); contact,
slack and the stick/slip switches still go through RK4 with event location. Checked on
braked scenarios with every kind of event: the brake engaged while the spool turns,
fiber drawn against the brake onto the spring probe and past its lift-off, fiber fed
back until the dancer hits its lower end stop, dancer-bias steps with slack episodes and
stick/slip switches; and random braked scenarios (hypothesis).
"""

from __future__ import annotations

from fogwind.tension.plant import NO_GUIDE_WHEEL  # the reference solvers' plant

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from fogwind import units
from fogwind.tension import control as ctl
from fogwind.tension import kernel as kn
from fogwind.tension import plant as pl
from fogwind.tension import reference

DT = 1e-3
T = units.gf_to_n(6.0)
FRICTION_N = 0.034  # the chapter-4 calibration's dancer-motor coulomb friction
CFG = ctl.ControllerConfig()  # loops off: only the period and the output limits matter


def plant(friction: bool) -> pl.PlantParams:
    return pl.load_plant_params().model_copy(update={**NO_GUIDE_WHEEL, "coulomb_friction_N": FRICTION_N if friction else 0.0})


def braked_run(params: pl.PlantParams, blocks, x0: np.ndarray, how: str) -> tuple[np.ndarray, np.ndarray]:
    """Brake on, loops off; ``blocks`` = [(dancer bias [N], F_p per step [m/s]), ...].

    ``how``: ``"exact"`` (the kernel as shipped: tables, one step per period),
    ``"rk4"`` (tables dropped: RK4 + events, one substep), ``"fine"`` (RK4 + events,
    16 substeps: the reference). Returns ``(record at decimation 1, final state)``.
    """
    p = params.to_array()
    c = kn.controller_array(CFG, params, decimation=1, substeps=1)
    if how != "exact":
        c[kn.C_AFF_H] = 0.0
        c[kn.C_NSUB] = 16 if how == "fine" else 1
    x = x0.copy()
    rows = []
    for e_d, fp in blocks:
        flags = kn.settings_array(loop1=False, loop2=False, brake=True, dancer_bias_N=e_d)
        out = kn.output_buffer(len(fp), 1)
        n, div = kn.step_closed_loop(x, p, c, flags, fp, np.zeros(len(fp)), np.zeros(len(fp)), out)
        assert div < 0
        rows.append(out[:n])
    return np.vstack(rows), x


def gram(rec: np.ndarray, col: int = kn.O_TTRUE) -> np.ndarray:
    return units.n_to_gf(rec[:, col])


def errors_g(params, blocks, x0) -> tuple[float, float, np.ndarray]:
    """(|exact - fine|, |rk4 - fine|) max tension error [g] and the exact record."""
    exact, _ = braked_run(params, blocks, x0, "exact")
    rk4, _ = braked_run(params, blocks, x0, "rk4")
    fine, _ = braked_run(params, blocks, x0, "fine")
    return (float(np.abs(gram(exact) - gram(fine)).max()), float(np.abs(gram(rk4) - gram(fine)).max()), exact)


def steady(params, fiber_speed: float = 0.0) -> np.ndarray:
    return kn.initial_state(params, T, fiber_speed, gain1=CFG.gain1)


def stick_slip_switches(rec: np.ndarray) -> int:
    stuck = rec[:, kn.O_VD] == 0.0
    return int(np.count_nonzero(stuck[1:] != stuck[:-1]))


def scenario(name: str, params: pl.PlantParams):
    """(blocks, x0) of the named braked scenario."""
    if name == "brake_at_speed":        # engaged while paying out 20 mm/s
        return [(2 * T, np.zeros(2000))], steady(params, 0.02)
    if name == "drawn_onto_probe":      # fiber drawn against the brake: the dancer rises onto the probe
        return [(2 * T, np.full(1500, 0.03)), (2 * T, np.zeros(500))], steady(params)
    if name == "fed_back_to_stop":      # fiber fed back: the dancer sinks onto its lower stop
        return [(2 * T, np.full(1500, -0.02)), (2 * T, np.zeros(500))], steady(params)
    if name == "bias_steps":            # bias stepped down and up: slack episodes, stick/slip
        return [(2 * T * f, np.zeros(300)) for f in (1.5, 0.7, 1.2, 0.9, 1.0, 2.0, 0.5)], steady(params)
    raise ValueError(name)


def test_braked_tables_hold_the_spool():
    """The braked tables keep the spool momentum and the fiber paid out as they are and
    let the supply torque act on nothing; the unbraked tables are those of before."""
    params = plant(False)
    tab = kn.affine_step_tables(params, DT)
    assert tab.shape == (2, 2, 8, kn.N_AFF_COLS)
    for mode in (0, 1):
        b = tab[1, mode]
        for held in (kn.K_PRS, kn.K_LPAID):                                   # P_rs (the kernel keeps it
            expect = np.zeros(kn.N_AFF_COLS)                                  # at 0) and the fiber paid
            expect[held] = 1.0                                                # out stay as they are
            np.testing.assert_array_equal(b[held], expect)
        col = b[:, kn.K_PRS].copy()
        col[kn.K_PRS] = 0.0
        np.testing.assert_array_equal(col, np.zeros(8))                       # w_s = 0 acts on nothing
        np.testing.assert_array_equal(b[:, 8], np.zeros(8))                   # nor does E_s
        assert np.abs(tab[0, mode, :, kn.K_PRS]).max() > 0                    # unbraked: the spool couples
    c = kn.controller_array(CFG, params, substeps=1)
    np.testing.assert_array_equal(c[kn.C_AFF:kn.C_GW_ON], tab.ravel())


@pytest.mark.parametrize("friction", [False, True])
def test_one_exact_braked_step_is_the_limit_of_rk4(friction):
    """From states in the linear region (pulley turning, dancer moving or stuck), one exact
    braked step equals RK4 with 4096 substeps to 1e-12 of each state's scale, in both
    friction modes; RK4 with 1 substep is visibly worse."""
    params = plant(friction)
    q = pl.params_tuple(params.to_array())
    c = kn.controller_array(CFG, params, substeps=1)
    rng = np.random.default_rng(7)
    scale = np.array([1.0, 1e-6, 1e-5, 1e-3, 1e-3, 1e-3, 1.0, 1.0])
    modes = (pl.FRICTION_SLIP_POS, pl.FRICTION_STICK) if friction else (pl.FRICTION_SLIP_POS,)
    for fmode in modes:
        for _ in range(5):
            y = (0.0, *(scale[1:6] * rng.uniform(-1, 1, 5) + np.array([0, 0, 5e-3, 5e-3, 0])), 0.3, 0.2)
            if fmode == pl.FRICTION_STICK:
                y = (*y[:2], 0.0, *y[3:])
            e_d, f_p = 0.1 + 0.05 * rng.uniform(), 0.01 * rng.uniform(-1, 1)
            u3 = -params.dancer_weight_N - (fmode * params.coulomb_friction_N if fmode != pl.FRICTION_STICK else 0.0)
            exact = np.array(kn._affine_step(c, 2 + (fmode == pl.FRICTION_STICK), y, 0.0, e_d, f_p, u3))
            ref = np.array(y)
            for _ in range(4096):
                ref = np.array(kn._rk4(tuple(ref), DT / 4096, 0.0, e_d, f_p, 1.0, fmode, q))
            one = np.array(kn._rk4(y, DT, 0.0, e_d, f_p, 1.0, fmode, q))
            err = np.abs(exact - ref) / scale
            assert err.max() < 1e-12, err
            assert exact[kn.K_PRS] == 0.0 and exact[kn.K_LPAID] == y[kn.K_LPAID]
            plant_err = (np.abs(exact - ref) / scale)[:6]          # the accumulators carry only rounding
            assert (np.abs(one - ref) / scale)[:6].max() > 10 * plant_err.max()


@pytest.mark.parametrize("friction", [False, True])
@pytest.mark.parametrize("name", ["brake_at_speed", "drawn_onto_probe", "fed_back_to_stop", "bias_steps"])
def test_braked_scenarios_match_fine_rk4(name, friction):
    """Exact braked step (+ RK4 with events where the plant is not linear) vs RK4 with 16
    substeps: within 1e-4 g (0.1 mg, 30x below the DAQ's resolution), and of the order of
    RK4's own error with 1 substep (contact,
    slack and the switches go through RK4 in both, so their errors do not add up the same
    way). Each scenario is checked to contain the events it is about."""
    params = plant(friction)
    blocks, x0 = scenario(name, params)
    err_exact, err_rk4, rec = errors_g(params, blocks, x0)
    assert err_exact < 1e-4, err_exact
    assert err_exact <= 2.0 * err_rk4 + 1e-9, (err_exact, err_rk4)
    xd = rec[:, kn.O_XD]
    assert np.all(rec[:, kn.O_WS] == 0.0)          # the brake holds the spool
    if name == "brake_at_speed":
        assert steady(params, 0.02)[kn.K_PRS] > 0   # it was turning
        assert gram(rec).min() < 5.8                # and the pulley's stop shows in the tension
    if name == "drawn_onto_probe":
        assert xd.min() < params.probe_position - params.probe_preload_N / params.stop_stiffness  # lifted
        assert gram(rec).max() > 8.0
    if name == "fed_back_to_stop" and not friction:
        assert xd.max() > params.travel_max
    if name == "fed_back_to_stop" and friction:
        assert xd.max() > 6e-3
    if name == "bias_steps":
        assert np.count_nonzero(rec[:, kn.O_TTRUE] == 0.0) > 20   # slack episodes
        assert np.count_nonzero(rec[:, kn.O_TTRUE] > 0.0) > 1000
    if friction and name != "brake_at_speed":
        assert stick_slip_switches(rec) >= 2


def test_exact_braked_step_on_a_linear_stretch_matches_scipy():
    """No friction, no event: the brake engaged at speed leaves the dancer and pulley
    ringing in their free travel. The exact step matches scipy DOP853 (rtol 1e-12) to
    1e-9 g, over 100x closer than RK4 with one substep per period."""
    params = plant(False)
    blocks, x0 = scenario("brake_at_speed", params)
    x0[kn.K_PRS] = 0.0   # the spool held from the start (the kernel zeroes it at the first step)
    exact, _ = braked_run(params, blocks, x0, "exact")
    rk4, _ = braked_run(params, blocks, x0, "rk4")
    xd = exact[:, kn.O_XD]
    assert params.probe_position < xd.min() and xd.max() < params.travel_max
    assert np.all(exact[:, kn.O_T1] > 0) and np.all(exact[:, kn.O_TTRUE] > 0)
    n = len(exact) - 1
    law = reference.command_replay(np.column_stack([exact[:n, kn.O_ES], exact[:n, kn.O_ED], np.ones(n)]))
    ref = reference.simulate_scipy(params, x0[:pl.N_STATES], n * DT, DT, law, np.zeros(n), rtol=1e-12,
                                   atol=reference.DEFAULT_ATOL * 1e-3)
    ref_g = units.n_to_gf(ref.tension(params, 0.0))   # the product spool at rest
    err_exact = np.abs(gram(exact) - ref_g).max()
    err_rk4 = np.abs(gram(rk4) - ref_g).max()
    assert err_exact < 1e-9, err_exact
    assert err_rk4 > 100 * err_exact, (err_rk4, err_exact)
    assert np.ptp(gram(exact)) > 0.5   # it did ring (damped by the fiber path)


@pytest.mark.parametrize("name", ["drawn_onto_probe", "fed_back_to_stop", "bias_steps"])
def test_braked_scenarios_with_contact_and_slack_match_scipy(name):
    """No friction (scipy's Karnopp friction is a different model): the braked kernel,
    exact step and events, against scipy DOP853 restarted at every kink."""
    params = plant(False)
    blocks, x0 = scenario(name, params)
    exact, _ = braked_run(params, blocks, x0, "exact")
    n = len(exact) - 1
    law = reference.command_replay(np.column_stack([exact[:n, kn.O_ES], exact[:n, kn.O_ED], np.ones(n)]))
    speed = np.concatenate([fp for _, fp in blocks])
    ref = reference.simulate_scipy(params, x0[:pl.N_STATES], n * DT, DT, law, speed[:n])
    err = np.abs(gram(exact) - units.n_to_gf(ref.tension(params, speed[:n + 1]))).max()
    assert err < 1e-4, err


@settings(max_examples=25, deadline=None)
@given(friction=st.booleans(), bias=st.floats(0.3, 2.5), fp_mm_s=st.floats(-15.0, 15.0),
       speed_mm_s=st.floats(0.0, 25.0), draw_steps=st.integers(0, 600), rest_steps=st.integers(1, 400))
@example(friction=False, bias=0.3104128433004125, fp_mm_s=-6.3125, speed_mm_s=0.0, draw_steps=95, rest_steps=63)
def test_braked_runs_match_fine_rk4_property(friction, bias, fp_mm_s, speed_mm_s, draw_steps, rest_steps):
    """Random braked runs (brake engaged at a random payout speed, dancer bias, fiber drawn
    or fed back, then at rest): exact = fine RK4 within 2e-5 g while the fiber stays taut;
    a run through a slack episode takes its event steps (slack, re-contact) with one RK4
    substep, so there it is no worse than RK4 with events (a hypothesis draw found 1.02e-4 g
    there, RK4 alike); the spool never turns, no fiber is paid out, the wound length is the
    integral of F_p."""
    params = plant(friction)
    x0 = steady(params, speed_mm_s * 1e-3)
    blocks = [(2 * T * bias, np.full(draw_steps, fp_mm_s * 1e-3)), (2 * T * bias, np.zeros(rest_steps))]
    blocks = [b for b in blocks if len(b[1])]
    exact, x_end = braked_run(params, blocks, x0, "exact")
    fine, _ = braked_run(params, blocks, x0, "fine")
    err_exact = np.abs(gram(exact) - gram(fine)).max()
    if gram(exact).min() > 0.0:
        assert err_exact < 2e-5
    else:
        rk4, _ = braked_run(params, blocks, x0, "rk4")
        assert err_exact <= 1.05 * np.abs(gram(rk4) - gram(fine)).max() + 1e-6
        assert err_exact < 5e-4
    assert np.all(exact[:, kn.O_WS] == 0.0) and x_end[kn.K_PRS] == 0.0
    assert x_end[kn.K_LPAID] == x0[kn.K_LPAID]
    assert x_end[kn.K_LWOUND] == pytest.approx(x0[kn.K_LWOUND] + fp_mm_s * 1e-3 * draw_steps * DT, abs=1e-12)


@pytest.mark.parametrize("how", ["exact", "rk4"])
def test_a_decaying_braked_pulley_never_ends_subnormal(how):
    """Balanced segments, stuck dancer, brake on, the pulley with a last 1e-20 of momentum:
    the RK4 decay used to end on a subnormal fixed point (2e-323 kg m^2/s, ~20x slower
    arithmetic every step after); the kernel flushes momenta below TINY_MOMENTUM to zero.
    The tension is the one of the balanced rest either way."""
    params = plant(True)
    x0 = steady(params)
    x0[kn.K_PRD] = 1e-20
    rec, x = braked_run(params, [(2 * T, np.zeros(10_000))], x0, how)
    tiny = np.finfo(float).tiny   # smallest normal double
    for i in (kn.K_PRS, kn.K_PRD, kn.K_PLD):
        assert x[i] == 0.0 or abs(x[i]) >= tiny, (i, x[i])
    np.testing.assert_allclose(gram(rec), 6.0, atol=1e-9)

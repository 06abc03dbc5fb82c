"""The compiled kernel against scipy ``solve_ivp`` at tight tolerances, same inputs.

Accuracy is not traded for speed: with the commands held between samples exactly as the
kernel holds them, the kernel's load-cell tension must match an adaptive DOP853 solution
(rtol 1e-10, restarted at every kink) to well below 0.01 g, through slack episodes.
No coulomb friction here (the reference uses the smooth Karnopp variant, the kernel
explicit stick/slip modes: different models at the stick band by design).
"""

from __future__ import annotations

from fogwind.tension.plant import NO_GUIDE_WHEEL  # the reference solvers' plant

import numpy as np
import pytest

from fogwind import units
from fogwind.tension import control as ctl
from fogwind.tension import kernel as kn
from fogwind.tension import plant as pl
from fogwind.tension import profiles, reference
from fogwind.tension.disturbances import LoadCellNoise

DT = 1e-3
T_SET = units.gf_to_n(6.0)
TOL_G = 1e-3  # "well below 0.01 g"


def gram(x):
    return np.asarray(x) / units.gf_to_n(1.0)


def stable_config() -> ctl.ControllerConfig:
    """Gains that keep this plant stable over the test horizon (not the calibration)."""
    return ctl.ControllerConfig(
        loop1=ctl.PIDGains(kp=0.5, ki=5.0, kd=0.02, out_min=-0.05, out_max=0.05),
        loop2=ctl.PIDGains(kp=0.3, ki=10.0, out_min=-1.0, out_max=1.0),
    )


def kernel_open_loop(params: pl.PlantParams, blocks: list[tuple[float, float]], steps_per_block: int,
                     f_p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Run the kernel with both loops off, commands set block by block through the biases.

    Returns ``(x0, record)``; ``record`` has one row per step (decimation 1).
    """
    cfg = stable_config()
    p = params.to_array()
    c = kn.controller_array(cfg, params, decimation=1, substeps=1)
    x0 = kn.initial_state(params, T_SET, gain1=cfg.gain1)
    x = x0.copy()
    rows = []
    for b, (e_s, e_d) in enumerate(blocks):
        flags = kn.settings_array(loop1=False, loop2=False, supply_bias_Nm=e_s, dancer_bias_N=e_d)
        seg = f_p[b * steps_per_block:(b + 1) * steps_per_block]
        out = kn.output_buffer(len(seg), 1)
        n, div = kn.step_closed_loop(x, p, c, flags, seg, np.zeros(len(seg)), np.zeros(len(seg)), out)
        assert div < 0
        rows.append(out[:n])
    return x0, np.vstack(rows)


def toggling_commands(params: pl.PlantParams, low_N: float, n_blocks: int) -> list[tuple[float, float]]:
    """Dancer force toggling between the 6 g holding force and ``low_N`` every 2 blocks."""
    _, e_s, e_d = pl.steady_state(params, T_SET)
    return [(e_s, e_d) if b % 4 < 2 else (e_s * low_N / e_d, low_N) for b in range(n_blocks)]


def replay_error_g(params, x0, record, f_p) -> np.ndarray:
    """|kernel - scipy| tension [g] at the sample instants, scipy driven by the kernel's commands."""
    m = len(record) - 1
    ref = reference.simulate_scipy(params, x0[:pl.N_STATES], m * DT, DT,
                                   reference.command_replay(record[:, [kn.O_ES, kn.O_ED]]), f_p[:m])
    return np.abs(gram(ref.tension(params, f_p[:m + 1])) - gram(record[:m + 1, kn.O_TTRUE]))


def test_open_loop_slack_episodes_match_scipy():
    """Dancer force dropped far enough that both fiber segments go slack and re-tension
    again, repeatedly, while the product spool moves; the dancer stays off the stops (the
    spring probe moved up out of the way for this test: slack is what it is about)."""
    params = pl.load_plant_params().model_copy(update={**NO_GUIDE_WHEEL, "coulomb_friction_N": 0.0, "probe_position": -7.9e-3})
    n_blocks, per = 16, 100
    t = np.arange(n_blocks * per) * DT
    f_p = 0.002 * np.sin(2 * np.pi * 0.7 * t)  # product spool winding and unwinding [m/s]
    x0, rec = kernel_open_loop(params, toggling_commands(params, 0.03, n_blocks), per, f_p)
    slack1 = np.count_nonzero(rec[:, kn.O_T1] == 0.0)
    slack2 = np.count_nonzero(rec[:, kn.O_TTRUE] == 0.0)
    assert slack1 > 20 and slack2 > 20, (slack1, slack2)  # slack episodes happened
    assert np.count_nonzero(rec[:, kn.O_TTRUE] > 0) > len(rec) // 2  # and taut phases
    xd = rec[:, kn.O_XD]
    assert params.probe_position < xd.min() and xd.max() < params.travel_max  # no contact
    err = replay_error_g(params, x0, rec, f_p)
    assert err.max() < TOL_G, err.max()
    # the comparison has teeth: the same commands one sample late are far off
    late = rec.copy()
    late[1:, [kn.O_ES, kn.O_ED]] = rec[:-1, [kn.O_ES, kn.O_ED]]
    assert replay_error_g(params, x0, late, f_p).max() > 10 * TOL_G


def test_closed_loop_matches_scipy_with_the_kernel_controller():
    """The full sampled loop (both PIDs, Gain 1, feedforward, noise samples) integrated by
    scipy between samples, the kernel's own controller evaluated at each sample: the
    start-up transient of a 60 mm coil leaves segment 1 slack for a while and puts the
    dancer on its lower stop."""
    params = pl.load_plant_params().model_copy(update={**NO_GUIDE_WHEEL, "coulomb_friction_N": 0.0})
    cfg = stable_config()
    p = params.to_array()
    c = kn.controller_array(cfg, params, decimation=1, substeps=1)
    n = 2500
    f_p = profiles.SpeedProfile(rest_s=0.3, winding_radius_m=0.06).fiber_speed(n, DT)
    ff = ctl.fiber_acceleration_from_profile(f_p, DT)
    noise = LoadCellNoise(enabled=True, peak_g=0.05, seed=3).samples(n, DT)
    flags = kn.settings_array(tension_set_N=T_SET, feedforward=True)
    x0 = kn.initial_state(params, T_SET, gain1=cfg.gain1)
    x = x0.copy()
    out = kn.output_buffer(n, 1)
    rows, div = kn.step_closed_loop(x, p, c, flags, f_p, ff, noise, out)
    assert div < 0 and rows == n
    assert np.count_nonzero(out[:rows, kn.O_T1] == 0.0) > 100  # slack segment 1
    law = reference.kernel_controller(p, c, flags, x0, f_p, ff, noise)
    ref = reference.simulate_scipy(params, x0[:pl.N_STATES], (n - 1) * DT, DT, law, f_p[:n - 1])
    err = np.abs(gram(ref.tension(params, f_p[:n])) - gram(out[:n, kn.O_TTRUE]))
    assert err.max() < TOL_G, err.max()
    # the reference applied the same commands the kernel applied
    np.testing.assert_allclose(ref.u[:, 1], out[:n - 1, kn.O_ED], atol=1e-6)


@pytest.mark.parametrize("low_N, contact", [(0.04, "probe"), (0.0, "lower stop")])
def test_open_loop_contact_matches_scipy(low_N, contact):
    """As the slack test, with the dancer rising onto the spring probe (preloaded, stiff
    contact then lift-off; the probe set 2 mm lower for it) or, with no dancer force,
    swinging down onto its end stop."""
    # (no supply-spool friction: the spool must turn freely for the dancer to reach its stop)
    params = pl.load_plant_params().model_copy(update={**NO_GUIDE_WHEEL, "coulomb_friction_N": 0.0, "probe_position": -4e-3,
                                                       "supply_coulomb_Nm": 0.0})
    n_blocks, per = 20, 100
    f_p = np.zeros(n_blocks * per)
    x0, rec = kernel_open_loop(params, toggling_commands(params, low_N, n_blocks), per, f_p)
    xd = rec[:, kn.O_XD]
    if contact == "probe":
        assert xd.min() < params.probe_position - params.probe_preload_N / params.stop_stiffness  # lifted
    else:
        assert xd.max() > params.travel_max
    err = replay_error_g(params, x0, rec, f_p)
    assert err.max() < TOL_G, err.max()


def test_python_control_peer_is_the_same_loop_as_scipy():
    """Both reference peers run the kernel controller on the same plant: they agree."""
    params = pl.load_plant_params().model_copy(update={**NO_GUIDE_WHEEL, "coulomb_friction_N": 0.0})
    cfg = stable_config()
    p = params.to_array()
    c = kn.controller_array(cfg, params, decimation=1)
    n = 300
    f_p = profiles.SpeedProfile(rest_s=0.05, winding_radius_m=0.03).fiber_speed(n, DT)
    ff = ctl.fiber_acceleration_from_profile(f_p, DT)
    noise = np.zeros(n)
    flags = kn.settings_array(tension_set_N=T_SET)
    x0 = kn.initial_state(params, T_SET, gain1=cfg.gain1)
    runs = []
    for simulate in (reference.simulate_scipy, reference.simulate_control):
        law = reference.kernel_controller(p, c, flags, x0, f_p, ff, noise)
        runs.append(simulate(params, x0[:pl.N_STATES], n * DT, DT, law, f_p))
    a, b = runs
    speed = f_p[:n + 1] if f_p.size > n else np.r_[f_p, f_p[-1]]
    assert np.abs(gram(a.tension(params, speed)) - gram(b.tension(params, speed))).max() < 1e-3
    assert gram(a.tension(params, speed)).max() > 6.05  # the start-up transient is in the window

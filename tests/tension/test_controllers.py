"""fogwind's tension controllers (issue 14 item 1): notch, software feedforward from the
theta command, learning control over turns, the linear loop analysis, automatic tuning,
the per-unit selection and ``fogwind reproduce control``."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from fogwind import units
from fogwind.errors import InputError
from fogwind.tension.learning import LearningConfig, RepetitiveLearner, once_per_rev_profile
from fogwind.tension.notch import notch_biquad
from tests.hang_guard import HANG_GUARD_S

FOGWIND_GAINS = {"controller.loop2.kp": 6.0, "controller.loop2.filter_hz": 80.0, "controller.loop1.kp": 0.5,
                 "controller.loop1.kd": 0.05}


# --- the notch ---------------------------------------------------------------------------

def test_notch_removes_its_line_and_passes_dc_and_the_loop_band():
    b0, b1, b2, a1, a2 = notch_biquad(59.62, 5.0, 1e-3)
    f, h = signal.freqz([b0, b1, b2], [1.0, a1, a2], worN=[0.0, 5.0, 59.62], fs=1000.0)
    assert abs(h[0]) == pytest.approx(1.0, abs=1e-9)
    assert abs(h[2]) < 1e-6
    # little phase cost at the loop's crossover: about 1 deg at 5 Hz (the docs' reason for a notch)
    assert abs(math.degrees(np.angle(h[1]))) < 1.5
    assert notch_biquad(0.0, 5.0, 1e-3) == (1.0, 0.0, 0.0, 0.0, 0.0)


def _line_amplitude(res, f0=59.62, half_width=2.0, signal="tension_N"):
    g = units.n_to_gf(res.signals[signal])
    sel = res.t > 1.0
    x = g[sel] - g[sel].mean()
    spec = np.abs(np.fft.rfft(x)) * 2 / x.size
    f = np.fft.rfftfreq(x.size, res.t[1] - res.t[0])
    return float(np.sqrt(np.sum(spec[(f > f0 - half_width) & (f < f0 + half_width)] ** 2)))


def test_the_shaft_line_reaches_the_coil_and_a_controller_changes_it():
    """The 59.62 Hz line is real tension (thesis 4.3.1: through the fiber from the product
    spool to the guide wheel): it is in what the coil receives under every controller, and
    the tension loop changes its amplitude (the reading is no longer a floor): loop 2's gain
    at 60 Hz moves the dancer, and with it segment 2 and the guide wheel (same noise seed)."""
    from fogwind.tension.simulate import load_scenario, run_scenario

    from tests.tension.commissioned import COMMISSIONED

    base = load_scenario("pid_constant").with_values(COMMISSIONED)   # the values this was designed at
    pid = run_scenario(base, seed_offset=5)
    hot = run_scenario(base.with_values(FOGWIND_GAINS | {"controller.loop2.notch_hz": 59.62}), seed_offset=5)
    for res in (pid, hot):
        assert _line_amplitude(res, signal="tension_coil_N") > 1.0   # > 1 g at the coil
    coil_pid, coil_hot = _line_amplitude(pid, signal="tension_coil_N"), _line_amplitude(hot, signal="tension_coil_N")
    assert abs(coil_hot - coil_pid) > 0.05 * coil_pid
    meas_pid, meas_hot = _line_amplitude(pid, signal="tension_meas_N"), _line_amplitude(hot, signal="tension_meas_N")
    assert abs(meas_hot - meas_pid) > 0.05 * meas_pid


def test_notch_above_nyquist_is_refused_naming_the_key():
    from fogwind.tension.unit_model import load_unit_model

    with pytest.raises(InputError, match=r"loop2\.notch_hz"):
        load_unit_model(overrides={"controller": {"loop2": {"notch_hz": 600.0}}})


# --- software feedforward from the theta command --------------------------------------------

def test_theta_reference_feedforward_is_acceleration_plus_the_spools_friction():
    from fogwind.tension.control import feedforward_torque_per_accel
    from fogwind.tension.plant import PlantParams
    from fogwind.tension.theta_feedforward import feedforward_from_theta_reference

    p = PlantParams()
    dt, r = 1e-3, 0.04
    w = np.r_[np.zeros(100), np.linspace(0, 1.5, 200), np.full(300, 1.5)]
    ff = feedforward_from_theta_reference(w, dt, r, p)
    j_eff = feedforward_torque_per_accel(p.J_s, p.r_s, p.J_d, p.r_d)
    assert np.all(ff[:99] == 0.0)                     # at rest: no torque
    accel = (1.5 / 199) / dt * r
    assert ff[150] == pytest.approx(accel + p.B_rs * w[150] * r / (p.r_s * j_eff))
    # at constant speed: exactly the torque that holds the spool's viscous friction
    assert ff[-10] * j_eff == pytest.approx(p.B_rs * 1.5 * r / p.r_s)


# --- learning control over turns --------------------------------------------------------------

def test_learner_converges_on_a_repeating_error_and_ignores_noise():
    """Set-point response T = 1 (what the learner assumes at the turn harmonics): the error
    is d(theta) - u; the repeated part goes, the noise stays."""
    cfg = LearningConfig(enabled=True, bins_per_rev=72, learning_gain=0.5, q_half_width_bins=2,
                         forgetting=1.0, lead_bins=0, min_speed_dps=1.0)
    learner = RepetitiveLearner(cfg)
    rng = np.random.default_rng(3)
    omega = units.dps_to_rads(90.0)
    blocks_per_turn = 400
    residual = []
    for turn in range(8):
        errs = []
        for i in range(blocks_per_turn):
            th = 2 * math.pi * (turn + i / blocks_per_turn)
            u = learner.correction(th, omega)
            e = 0.01 * math.sin(th) + 0.004 * math.sin(3 * th) - u + 0.002 * rng.standard_normal()
            learner.observe(th, omega, e)
            errs.append(e - 0.0)
        residual.append(np.std(errs))
    assert learner.turns >= 7
    assert residual[-1] < 0.4 * residual[0]
    assert residual[-1] > 0.0015          # the noise (0.002 N) is not learned away


def test_learner_clears_bins_learned_at_another_speed_and_resets():
    cfg = LearningConfig(enabled=True, bins_per_rev=36, min_speed_dps=1.0)
    learner = RepetitiveLearner(cfg)
    w = units.dps_to_rads(90.0)
    for turn in range(3):
        for i in range(360):
            th = 2 * math.pi * (turn + i / 360)
            learner.observe(th, w, 0.01)
    assert np.all(learner.u > 0)
    for i in range(360):                     # a new layer's speed: every bin cleared within a turn
        th = 2 * math.pi * (3 + i / 360)
        learner.observe(th, 0.5 * w, 0.0)
    assert learner.cleared_bins >= 35
    assert np.count_nonzero(learner.u) <= 2
    learner.reset()
    assert learner.resets == 1 and not np.any(learner.u)
    assert learner.correction(1.0, 0.0) == 0.0       # stopped: nothing applied


def _once_per_rev_std(res, sc, bins=72):
    meas = units.n_to_gf(res.signals["tension_meas_N"]) - units.n_to_gf(sc.tension)
    theta = sc.profile.angular_speed(sc.n_steps, sc.controller.dt)[0][::sc.decimation][:res.t.size]
    turn = np.floor(theta / (2 * math.pi)).astype(int)
    return [float(np.nanstd(once_per_rev_profile(theta[turn == j], meas[turn == j], bins)))
            for j in range(1, int(turn.max()))]


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="issue 20: the learning set's gain and lead were tuned on the painted model's "
                   "near-unstable loops; on the commissioned loops it does not converge (turn 1 0.15 g, turns 6-8 "
                   "0.21 g): to be retuned with the controller comparison over the posterior")
def test_learning_controller_lowers_the_once_per_rev_error_on_the_twin():
    """Slow zone, no feedforward, dancer friction on: a once-per-rev error the loops leave.
    Over 10 turns the learning controller takes most of it out; without it, it stays."""
    from fogwind.tension.simulate import load_scenario, run_scenario

    base = load_scenario("pid_slowzone").with_values({**FOGWIND_GAINS, "disturbances.enabled": False})
    base = base.model_copy(update={"duration": 40.0})
    off = run_scenario(base)
    on_sc = base.with_values({"controller.learning.enabled": True})
    on = run_scenario(on_sc)
    a_off, a_on = _once_per_rev_std(off, base), _once_per_rev_std(on, on_sc)
    assert on.extras["learning_turns"] >= 8
    assert a_on[0] == pytest.approx(a_off[0], rel=0.2)        # turn 1: nothing learned yet
    assert np.mean(a_on[5:8]) < 0.6 * a_on[0]                 # converged within a few turns
    assert np.mean(a_off[5:8]) > 0.8 * a_off[0]               # without learning it stays
    assert on.metrics["avg_std_measured_g"] < off.metrics["avg_std_measured_g"]


# --- linear analysis and tuning ---------------------------------------------------------------

def test_linear_analysis_agrees_with_the_twin_on_unstable_gains():
    """Loop-1 ki = 20 diverges on the twin; the analysis calls it unstable and names loop 1."""
    from fogwind.errors import DivergenceError
    from fogwind.tension.loop_design import analyse, check_stable
    from fogwind.tension.simulate import load_scenario, run_scenario
    from fogwind.tension.unit_model import load_unit_model

    m = load_unit_model()
    assert analyse(m.plant, m.controller).stable
    for name in m.controllers:
        assert analyse(m.plant, m.controllers[name]).stable, name
    bad = m.controller.model_copy(update={"loop1": m.controller.loop1.model_copy(update={"ki": 20.0})})
    with pytest.raises(InputError, match=r"model\.toml: controller\.loop1: these gains make the loop unstable"):
        check_stable(m.plant, bad, "model.toml")
    with pytest.raises(DivergenceError):
        run_scenario(load_scenario("pid_constant").with_values({"controller.loop1.ki": 20.0}))


def test_tension_loops_cli_refuses_unstable_gains_with_exit_2(cli, tmp_path):
    from fogwind.tension.unit_model import model_path

    text = model_path("thesis").read_text() + "\n[controllers.too_hot]\nloop2.kp = 40.0\nloop2.filter_hz = 40.0\n" \
        "loop2.notch_hz = 59.62\n"
    path = tmp_path / "hot.toml"
    path.write_text(text)
    r = cli("tension", "loops", path, "--controller", "too_hot")
    assert r.code == 2
    assert "controllers.too_hot.loop2" in r.err and "unstable" in r.err
    ok = cli("tension", "loops", path, "--controller", "fogwind_ff", "--json")
    assert ok.code == 0 and ok.json()["stable"] is True
    assert ok.json()["loop2"]["modulus_margin"] > 0.2


def test_tune_identifies_designs_and_writes_a_machine_file(cli, tmp_path):
    from fogwind.machine.params import load_machine_params
    from fogwind.tension.loop_design import analyse
    from fogwind.tension.unit_model import load_unit_model

    out = tmp_path / "tuned.toml"
    r = cli("tension", "tune", "--out", out, "--unit", "B", "--controller", "fogwind_ff", "--json")
    assert r.code == 0, r.err
    j = r.json()
    p = load_machine_params(out)
    assert p.units["B"].controller == "fogwind_ff"
    assert p.units["B"].loop2_kp == pytest.approx(j["gains"]["loop2_kp"], rel=1e-5)
    gm = j["identified_margins"]["gain_margin_db"]   # None: infinite (the phase never crosses -180 deg)
    assert j["identified_margins"]["modulus_margin"] >= 0.4 and (gm is None or gm >= 6.0)
    assert j["model_analysis"]["stable"] is True
    m = load_unit_model().with_controller("fogwind_ff").with_gains(p.units["B"].gains())
    assert analyse(m.plant, m.controller).stable
    assert p.units["A"].loop2_kp is None                      # the other unit untouched
    bad = cli("tension", "tune", "--out", tmp_path / "x.toml", "--controller", "nope")
    assert bad.code == 2 and "units.A.controller" in bad.err


# --- selection per unit, in scenarios and in the machine file ---------------------------------

def test_unknown_controller_set_in_a_scenario_names_the_key(tmp_path):
    from fogwind.tension.simulate import load_scenario

    path = tmp_path / "s.toml"
    path.write_text('conditions = "section43"\ncontroller_set = "nope"\n')
    with pytest.raises(InputError, match=r"controller_set: no controller set 'nope'"):
        load_scenario(path)
    path.write_text('conditions = "section43"\ncontroller_set = "fogwind_notch"\n')
    assert load_scenario(path).controller.loop2.notch_hz == pytest.approx(59.62)


def _params_with(controller):
    from fogwind.machine.params import load_machine_params

    p = load_machine_params()
    unit_a = p.units["A"].model_copy(update={"controller": controller})
    return p.model_copy(update={"units": {**p.units, "A": unit_a}})


def test_a_unit_runs_the_controller_set_its_machine_file_names():
    from fogwind.machine.twin import Twin

    twin = Twin(params=_params_with("fogwind_ff"))
    assert twin.units["A"].unit_model.controller.loop2.notch_hz == pytest.approx(59.62)
    assert twin.units["A"].unit_model.controller.feedforward.source == "theta_reference"
    assert twin.units["B"].unit_model.controller.loop2.notch_hz == 0.0
    with pytest.raises(InputError, match=r"units\.A\.controller: no controller set 'nope'"):
        Twin(params=_params_with("nope"))
    learning = Twin(params=_params_with("fogwind_learning"))
    assert learning.units["A"].model.learner is not None and learning.units["B"].model.learner is None


# --- fogwind reproduce control (over the model's uncertainty: tests/tension/test_control_posterior.py) ------

@pytest.mark.slow
def test_the_control_guide_prints_what_it_shows():
    """docs/guides/control.md's sessions (reproduce control, tension loops, tension tune) rerun."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    r = subprocess.run([sys.executable, str(root / "tools" / "guide_sessions.py"), str(root / "docs/guides/control.md")],
                       capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert r.returncode == 0, r.stdout + r.stderr


def _wind_short(controller, feedforward):
    from pathlib import Path

    from fogwind.machine.twin import Twin
    from fogwind.program.checker import check_text
    from fogwind.program.interpreter import Interpreter
    from fogwind.program.machine_link import MachineLink

    text = (Path(__file__).resolve().parents[1] / "server" / "data" / "short.wind").read_text()
    signals = []
    twin = Twin(params=_params_with(controller), signal_sink=signals.append)
    if feedforward:
        twin.set_feedforward("A", True)
    result = Interpreter(check_text(text, "short.wind"), MachineLink(twin)).run()
    assert result.outcome == "completed"

    def cat(k):
        return np.concatenate([np.atleast_1d(np.asarray(s[k], float)) for s in signals])

    at_speed = np.abs(cat("shaft_dps") - 90.0) < 1.0
    return float(cat("tension_A_g")[at_speed].std())


@pytest.mark.slow
def test_a_wind_on_the_twin_with_fogwinds_controller_holds_the_tension_tighter():
    """The program winds the same on the twin; unit A's true tension at 90 dps varies less
    under fogwind_ff (feedforward on) than under the thesis's PID (0.94x on the mechanisms
    model; the painted model's near-unstable PID had made it < 0.5x)."""
    thesis = _wind_short(None, False)
    ours = _wind_short("fogwind_ff", True)
    assert ours < thesis

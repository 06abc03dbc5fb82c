"""``fogwind reproduce control`` over the model's uncertainty (issue 20): the 95 % paired rule,
every controller set of the model file, the [uncertainty] table, the posterior's columns and
bad input."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from fogwind.errors import InputError
from fogwind.tension import control_claims as claims
from fogwind.tension.control_comparison import compare_controllers, controller_scenario, controllers_of
from fogwind.tension.control_draws import Case, DrawRunner, draw_scenarios, run_draws
from fogwind.tension.uncertainty import Posterior, write_posterior
from fogwind.tension.unit_model import model_machine_draws, model_path, model_uncertainty

THESIS_TOML = model_path("thesis")


def _model_copy(tmp_path: Path, extra: str = "", name: str = "m") -> Path:
    path = tmp_path / f"{name}.toml"
    path.write_text(THESIS_TOML.read_text() + "\n" + extra)
    return path


# --- the rule, on constructed numbers ------------------------------------------------------

@pytest.mark.parametrize("wins, beats", [(96, True), (95, True), (94, False), (100, True), (0, False)])
def test_a_controller_beats_the_thesis_only_in_95_percent_of_paired_draws(wins, beats):
    theirs = np.full(100, 0.35)
    ours = np.where(np.arange(100) < wins, 0.30, 0.40)   # draw i: ours beats theirs on the same draw i
    f = claims.beats_fraction(ours, theirs)
    assert f == pytest.approx(wins / 100)
    assert claims.holds(f) is beats


def test_pairing_is_by_draw_not_by_distribution():
    # the same values, shuffled against each other: as distributions they tie, paired one wins every draw
    theirs = np.linspace(0.1, 1.0, 100)
    assert claims.beats_fraction(theirs * 0.99, theirs) == 1.0
    assert claims.beats_fraction(theirs[::-1] * 0.99, theirs) == pytest.approx(0.5)
    with pytest.raises(ValueError, match="same draws"):
        claims.beats_fraction(theirs[:10], theirs)


def test_a_diverged_draw_never_beats_and_is_beaten_by_any_finite_figure():
    assert claims.beats_fraction([math.inf, 0.1], [0.2, math.inf]) == 0.5
    assert claims.within_fraction([0.1, math.inf, 0.3], 0.2) == pytest.approx(1 / 3)


def test_the_interval_is_order_statistics_and_keeps_a_diverged_draw():
    v = np.arange(101, dtype=float)          # 0..100
    med, (lo, hi) = claims.summary(v)
    assert (med, lo, hi) == (50.0, 5.0, 95.0)
    med, (lo, hi) = claims.summary([*([1.0] * 19), math.inf])
    assert med == 1.0 and hi == math.inf


# --- the registry: every controller set of the model file ----------------------------------

def test_a_new_controller_set_in_a_model_file_appears_in_reproduce_control(tmp_path):
    model = _model_copy(tmp_path, "[controllers.my_set]\nloop2.kp = 5.0\nloop2.filter_hz = 60.0\n"
                                  "feedforward.source = \"theta_reference\"\n")
    sets = controllers_of(model)
    assert list(sets)[-1] == "my_set" and sets["my_set"].feedforward
    assert sets["my_set"].own_keys == {"loop2.kp", "loop2.filter_hz", "feedforward.source"}
    res = compare_controllers(tmp_path / "out", model=model, draws=2, conditions=["constant_speed"], holdout=[5])
    j = res.to_json()
    assert "my_set" in {c["id"] for c in j["controllers"]}
    row = next(r for r in j["results"] if r["controller"] == "my_set")
    assert row["draws"] == 2 and set(row["beats_thesis_fraction"]) == set(row["median"])
    assert controller_scenario("constant_speed", sets["my_set"], model).controller.loop2.kp == 5.0
    assert "my_set" in (tmp_path / "out" / "report.md").read_text()


def test_the_comparison_json_its_medians_intervals_and_the_report(tmp_path):
    res = compare_controllers(tmp_path, draws=3, holdout=[5, 6, 7])
    j = res.to_json()
    names = {c["id"] for c in j["controllers"]}
    assert names == set(controllers_of("thesis"))
    assert len(j["results"]) == len(names) * 2
    assert j["machine_draws"]["draws"] == 3 and j["rule"]["claim_fraction"] == 0.95
    for r in j["results"]:
        for f in ("raw_std_g", "avg_std_g", "coil_raw_std_g", "coil_avg_std_g"):
            lo, hi = r["interval_90"][f]
            assert 0.0 < lo <= r["median"][f] <= hi and r[f] == r["median"][f]
        if r["controller"] == "thesis_pid":
            assert r["beats_thesis_fraction"] is None
        else:
            assert all(0.0 <= v <= 1.0 for v in r["beats_thesis_fraction"].values())
        assert r["meets_goal"] == (r["goal_fraction"] >= 0.95)
        # the load cell reads no less than its own disturbance alone
        assert r["median"]["raw_std_g"] > 0.9 * j["measurement_floor"][r["condition"]]["median"]["raw_std_g"]
    by = {(r["controller"], r["condition"]): r for r in j["results"]}
    for cond in ("constant_speed", "slow_zone"):   # the software feedforward beats the thesis's PID on every draw
        assert by[("fogwind_ff", cond)]["beats_thesis_fraction"]["avg_std_g"] == 1.0
    for name in ("report.md", "control.json", "intervals.png"):
        assert (tmp_path / name).stat().st_size > 0


def test_draws_in_a_process_pool_are_the_draws_in_process():
    sets = controllers_of("thesis")
    cases = [Case("slow_zone", sets[n], controller_scenario("slow_zone", sets[n])) for n in ("thesis_pid", "fogwind_ff")]
    runner = DrawRunner(cases, model_machine_draws("thesis", 3, 7), [5, 6])
    assert run_draws(runner, workers=2) == run_draws(runner, workers=0)


# --- the machine draws ---------------------------------------------------------------------

def test_the_uncertainty_table_is_drawn_and_reaches_the_machine_not_the_design():
    table = model_uncertainty("thesis")
    assert "disturbances.shaft_mode.freq_hz" in table and all(p.source for p in table.values())
    draws = model_machine_draws("thesis", 40, 3)
    assert draws.source == "posterior" and len(draws) == 40   # the shipped thesis_posterior.csv
    freq = draws.draws.draws[:, draws.draws.keys.index("disturbances.shaft_mode.freq_hz")]
    assert 56.62 <= freq.min() and freq.max() <= 62.62 and freq.std() > 1.0
    assert np.array_equal(model_machine_draws("thesis", 40, 3).draws.draws, draws.draws.draws)   # seeded
    sets = controllers_of("thesis")
    case = Case("constant_speed", sets["fogwind_ff"], controller_scenario("constant_speed", sets["fogwind_ff"]))
    values = draws.draw(0)
    design, machine = draw_scenarios(case, values)
    assert machine.disturbances.shaft_mode.freq_hz == values["disturbances.shaft_mode.freq_hz"] != 59.62
    assert machine.plant.coulomb_friction_N == values["plant.coulomb_friction_N"]
    # the controller is designed for the nominal model; the machine tells it only the coil's radius
    assert design.plant.coulomb_friction_N == case.scenario.plant.coulomb_friction_N
    assert design.profile.winding_radius_m == machine.profile.winding_radius_m == values["profile.winding_radius_m"]
    assert machine.controller.loop2.notch_hz == 59.62    # the notch stays where it was designed


def test_posterior_columns_come_first_and_calibrated_gains_apply_only_to_the_thesis_loops(tmp_path):
    model = _model_copy(tmp_path)
    rng = np.random.default_rng(0)
    draws = np.column_stack([rng.normal(12.57, 1.0, 30), rng.uniform(0.015, 0.03, 30), rng.normal(3.5, 0.2, 30),
                             rng.uniform(0.2, 0.5, 30)])
    write_posterior(tmp_path / "m_posterior.csv", Posterior(
        ["plant.k1", "plant.coulomb_friction_N", "controller.loop2.kp", "controller.loop2.ki"], draws,
        {"population": "30"}))
    m = model_machine_draws(model, 10, 1)
    assert m.source == "posterior" and len(m) == 10
    assert m.calibrated_keys() == ["plant.k1", "plant.coulomb_friction_N", "controller.loop2.kp", "controller.loop2.ki"]
    assert "plant.coulomb_friction_N" in m.covered and "plant.coulomb_friction_N" not in m.extra
    sets = controllers_of(model)
    values = m.draw(0)
    nominal_ki = controller_scenario("constant_speed", sets["fogwind_ff"], model).controller.loop2.ki
    for name, kp, ki in (("thesis_pid", values["controller.loop2.kp"], values["controller.loop2.ki"]),
                         ("thesis_analog_ff", values["controller.loop2.kp"], values["controller.loop2.ki"]),
                         ("fogwind_ff", 6.0, nominal_ki)):   # its own loops: the file's values, inherited ki too
        case = Case("constant_speed", sets[name], controller_scenario("constant_speed", sets[name], model))
        design, machine = draw_scenarios(case, values)
        for sc in (design, machine):
            assert sc.controller.loop2.kp == pytest.approx(kp) and sc.controller.loop2.ki == pytest.approx(ki)
        assert machine.plant.k1 == values["plant.k1"] and design.plant.k1 == case.scenario.plant.k1


def test_without_a_posterior_the_priors_are_sampled_and_labelled_prior_predictive(tmp_path):
    model = _model_copy(tmp_path, '[priors."plant.k1"]\ndist = "uniform"\nlow = 8.0\nhigh = 16.0\nunit = "N/m"\n'
                                  'source = "assumed"\n')
    m = model_machine_draws(model, 12, 2)
    assert m.source == "prior predictive" and "plant.k1" in m.calibrated_keys()   # with the model's own priors
    k1 = m.draws.draws[:, m.draws.keys.index("plant.k1")]
    assert 8.0 <= k1.min() and k1.max() <= 16.0


def test_a_posterior_with_an_unknown_key_is_one_line_naming_the_file_and_the_key(tmp_path):
    model = _model_copy(tmp_path)
    bad = tmp_path / "m_posterior.csv"
    write_posterior(bad, Posterior(["plant.k1", "plant.bogus"], np.array([[12.0, 1.0], [13.0, 2.0]])))
    with pytest.raises(InputError) as err:
        compare_controllers(tmp_path / "out", model=model, draws=2, conditions=["constant_speed"], holdout=[5])
    text = str(err.value)
    assert "\n" not in text and str(bad) in text and "plant.bogus" in text
    bad.unlink()
    model.write_text(model.read_text() + '\n[uncertainty."plant.nope"]\ndist = "uniform"\nlow = 1\nhigh = 2\nsource = "x"\n')
    with pytest.raises(InputError, match=r"\[uncertainty\].*plant\.nope") as err:
        compare_controllers(tmp_path / "out2", model=model, draws=2, conditions=["constant_speed"], holdout=[5])
    assert str(model) in str(err.value)


def test_reproduce_options_are_checked_before_anything_runs(cli, tmp_path):
    r = cli("reproduce", "chapter4", "--draws", 3, "--out", tmp_path / "a")
    assert r.code == 2 and "--draws" in r.err and len(r.err.strip().splitlines()) == 1
    r = cli("reproduce", "control", "--draws", 0, "--out", tmp_path / "b")
    assert r.code == 2 and "--draws 0" in r.err and len(r.err.strip().splitlines()) == 1


def test_a_run_is_settled_on_its_50_ms_means_a_shaft_line_passes_a_limit_cycle_fails():
    from types import SimpleNamespace

    from fogwind import units
    from fogwind.tension.control_draws import settled

    t = np.arange(0.0, 10.0, 1 / 500)

    def run(grams, diverged=None):
        return SimpleNamespace(t=t, diverged_at_s=diverged, scenario=SimpleNamespace(record_rate=500.0),
                               signals={"tension_N": units.gf_to_n(grams)})

    assert settled(run(6.0 + 2.0 * np.sin(2 * np.pi * 59.62 * t)), 6.0)      # 2 g line, its 50 ms means ~0
    assert not settled(run(6.0 + 1.5 * np.sin(2 * np.pi * 1.5 * t)), 6.0)    # a 1.5 Hz limit cycle of 1.5 g
    assert not settled(run(6.0 + 0.2 * t), 6.0)                               # a drift to 8 g
    assert not settled(run(np.full_like(t, 6.0), diverged=3.0), 6.0)
    line = run(6.0 + 0.1 * np.sin(2 * np.pi * 59.62 * t))
    line.signals["tension_coil_N"] = units.gf_to_n(6.0 + 0.2 * t)              # the coil-side channel, where recorded
    assert not settled(line, 6.0)


def test_reproduce_control_json_on_the_command_line(cli, tmp_path):
    r = cli("reproduce", "control", "--draws", 2, "--workers", 0, "--out", tmp_path, "--json")
    assert r.code == 0, r.err
    j = r.json()
    assert j["machine_draws"]["draws"] == 2 and j["machine_draws"]["source"] in ("posterior", "prior predictive", "nominal")
    assert {row["draws"] for row in j["results"]} == {2}
    assert all({"median", "interval_90", "beats_thesis_fraction", "raw_std_g", "avg_std_g"} <= set(row)
               for row in j["results"])
    assert (tmp_path / "intervals.png").is_file()

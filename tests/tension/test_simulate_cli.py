"""Scenarios, `fogwind tension simulate` (and its hidden alias `fogwind simulate`), `fogwind reproduce chapter4`, and bad input."""

from __future__ import annotations

import json

import pytest

from fogwind.tension.reproduce import THESIS_CASES, TOLERANCE
from fogwind.tension.simulate import shipped_scenarios

METRIC_KEYS = {"name", "diverged_at_s", "mean_g", "std_g", "peak_deviation_g", "settling_time_s",
               "std_measured_g", "avg_std_measured_g", "dancer_peak_mm", "fiber_paid_out_m", "fiber_wound_m", "figures",
               "mean_coil_g", "std_coil_g", "avg_std_coil_g"}


def test_every_thesis_case_is_a_shipped_scenario():
    assert set(THESIS_CASES) <= set(shipped_scenarios())


def test_simulate_shipped_scenario_writes_plots_and_metrics(cli, tmp_path):
    res = cli("simulate", "slowzone_friction_noise", "--out", tmp_path, "--json")
    assert res.code == 0, res.err
    data = res.json()
    assert set(data) == METRIC_KEYS
    assert data["diverged_at_s"] is None
    assert 5.5 < data["mean_g"] < 6.5
    assert data["std_measured_g"] > data["std_g"]  # the measurement carries the noise
    assert (tmp_path / "slowzone_friction_noise_tension.png").stat().st_size > 10_000
    assert (tmp_path / "slowzone_friction_noise_friction.png").exists()  # Fig. 4.10 style
    assert json.loads((tmp_path / "metrics.json").read_text())["std_g"] == data["std_g"]


def test_user_scenario_overrides_its_conditions(cli, tmp_path):
    f = tmp_path / "mine.toml"
    f.write_text('duration = "3 s"\ntension = "8 g"\nfriction = false\n[profile]\nspeed_dps = 60.0\n'
                 'winding_radius_m = 0.0128\n')
    res = cli("simulate", f, "--out", tmp_path / "r", "--json")
    assert res.code == 0, res.err
    data = res.json()
    assert data["name"] == "mine"
    assert 7.5 < data["mean_g"] < 8.5
    assert data["fiber_wound_m"] == pytest.approx(0.0128 * 3.14159 / 3 * 1.9, rel=0.1)  # 60 dps for ~1.9 s


def test_tension_simulate_and_the_hidden_alias_give_the_same_run(cli, tmp_path):
    """`fogwind simulate` (the name before the command joined the tension group) is the same
    command: same metrics, same files, same text; bad input the same one line and exit 2."""
    f = tmp_path / "short.toml"
    f.write_text('duration = "1 s"\ntension = "7 g"\n')
    runs = {argv[0]: cli(*argv, f, "--out", tmp_path / argv[0], "--json")
            for argv in (("tension", "simulate"), ("simulate",))}
    grouped, alias = (runs[k].json() for k in ("tension", "simulate"))
    assert runs["tension"].code == runs["simulate"].code == 0
    figures = [[p.replace(str(tmp_path / k), "OUT") for p in d.pop("figures")]
               for k, d in (("tension", grouped), ("simulate", alias))]
    assert figures[0] == figures[1] and figures[0]
    assert grouped == alias
    assert sorted(p.name for p in (tmp_path / "tension").iterdir()) == sorted(p.name for p in (tmp_path / "simulate").iterdir())
    text = [cli(*argv, f, "--out", tmp_path / "t").out.replace("report: " + str(tmp_path / "t"), "")
            for argv in (("tension", "simulate"), ("simulate",))]
    assert text[0] == text[1] and "load cell std" in text[0]
    bad = [cli(*argv, "no_such_case") for argv in (("tension", "simulate"), ("simulate",))]
    assert bad[0].code == bad[1].code == 2 and bad[0].err == bad[1].err and "no_such_case" in bad[0].err


def test_a_scenario_on_another_model_and_profile(cli, tmp_path):
    """A scenario names its model and profile: the machine profile's disturbances act."""
    f = tmp_path / "machine.toml"
    f.write_text('conditions = "chapter4"\nmodel_profile = "machine"\nduration = "3 s"\n')
    res = cli("simulate", f, "--out", tmp_path / "r", "--json")
    assert res.code == 0, res.err
    assert res.json()["std_measured_g"] > 0.5     # the fiber-borne vibration at the load cell


@pytest.mark.parametrize(
    "text, key",
    [
        ("[plant]\nJ_ss = 1e-4\n", "plant.J_ss: unknown key"),
        ('tension = 6\n', "tension: Value error, missing unit"),
        ("[plant]\nJ_s = -9e-5\n", "plant.J_s: Input should be greater than 0"),
        ("[controller]\nsample_rate_hz = 0\n", "controller.sample_rate_hz: Input should be greater than 0"),
        ('duration = "10 parsecs"\n', "duration: Value error, unknown time unit"),
        ("[profile\n", "TOML syntax error"),
    ],
)
def test_bad_scenario_gets_one_line_naming_file_and_key(cli, tmp_path, text, key):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    res = cli("simulate", f, "--out", tmp_path / "r")
    assert res.code == 2
    assert res.out == ""
    lines = res.err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in res.err
    assert str(f) in lines[0] and key in lines[0]


def test_unknown_scenario_name(cli, tmp_path):
    res = cli("simulate", "no_such_case", "--out", tmp_path)
    assert res.code == 2 and "no_such_case" in res.err and "constant" in res.err


def test_unstable_gains_reported_as_divergence_with_time(cli, tmp_path):
    f = tmp_path / "unstable.toml"
    f.write_text("friction = false\n[controller.loop2]\nkp = 300.0\nki = 500.0\nkd = 0.0\nout_min = -50.0\nout_max = 50.0\n"
                 "filter_hz = 23.81\n")  # the lag of a 24 Hz low-pass makes these gains unstable
    res = cli("simulate", f, "--out", tmp_path / "r", "--json")
    assert res.code == 3
    from fogwind.tension.simulate import load_scenario, run_scenario

    at = run_scenario(load_scenario(f), raise_on_divergence=False).diverged_at_s
    assert 0.0 < at < 10.0  # inside the record
    assert f"diverged at t = {at:.3f} s" in res.err and "nan" not in res.err.lower()
    assert len(res.err.strip().splitlines()) == 1


def test_chapter4_cli_writes_its_table_and_report(cli, tmp_path):
    """The table's content is checked by tests/validation (fits, hold-out seeds, the page)."""
    res = cli("reproduce", "chapter4", "--out", tmp_path, "--json")
    assert res.code == 0, res.err
    data = res.json()
    cases = {c["name"]: c for c in data["cases"]}
    assert list(cases) == list(THESIS_CASES)
    for name, (thesis, _) in THESIS_CASES.items():
        assert cases[name]["thesis_std_g"] == thesis
    assert set(data["orderings"]) == {"noise_raises_std", "noise_dithers_friction", "feedforward_beats_pid_slowzone",
                                      "feedforward_no_worse_constant"}
    assert {"figures", "conclusions", "fit_seeds", "holdout_seeds", "all_reproduced"} <= set(data)
    report = (tmp_path / "report.md").read_text()
    assert "| constant | Fig. 4.4 | 0.14 |" in report
    assert (tmp_path / "std_thesis_vs_fogwind.png").exists()


def test_theta_command_feedforward_equals_profile_feedforward_without_unbalance():
    from fogwind.tension.simulate import load_scenario, run_scenario

    base = load_scenario("slowzone_feedforward")
    theta = load_scenario("slowzone_theta_feedforward").with_values({"controller.feedforward.analog_gain": 1.0,
                                                                     "disturbances.theta_axis.viscous_Nms": 0.0})
    a = run_scenario(base).signals["tension_N"]
    b = run_scenario(theta).signals["tension_N"]
    assert abs(a - b).max() < 1e-9  # u / J * R is exactly the profile's fiber acceleration (no friction)
    # on the machine the unbalanced theta axis leaks into the estimate: the torque then differs
    machine = theta.with_values({"disturbances.enabled": True})
    c = run_scenario(machine).signals["supply_torque_Nm"]
    assert abs(c - run_scenario(theta).signals["supply_torque_Nm"]).max() > 1e-5


@pytest.mark.parametrize("rate", [500.0, 2000.0])
def test_sample_rate_is_configurable(rate):
    from fogwind.tension.simulate import load_scenario, run_scenario

    sc = load_scenario("constant")
    ref = run_scenario(sc).metrics["std_g"]
    other = sc.model_copy(update={"controller": sc.controller.model_copy(update={"sample_rate_hz": rate})})
    res = run_scenario(other)
    assert res.t[1] - res.t[0] == pytest.approx(1.0 / min(rate, 500.0))
    assert res.metrics["std_g"] == pytest.approx(ref, rel=0.2)  # same loop, other discretization

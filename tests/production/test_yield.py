"""fogwind yield / sweep: determinism (in-process, a LocalCluster, an existing cluster on
127.0.0.1), the Parquet schema, physics of the fast path, the limits and the bad inputs."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind.coil.spec import load_spec
from fogwind.production import results
from fogwind.production.fast_wind import FastPath, layer_window, shupe_as_wound, tension_layers, wind_coil
from fogwind.production.limits import YieldLimits, load_limits, yield_of
from fogwind.production.variation import VARIED_PLANT, Variation, draw, load_variation
from tests.hang_guard import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[2]
SMALL = ROOT / "tests" / "program" / "data" / "small_quadrupole.toml"


def _table(folder: Path):
    return pq.read_table(folder / results.PARQUET_FILE)


def test_same_seed_same_rows_different_seed_other_rows(cli, tmp_path):
    a = cli("yield", SMALL, "--runs", 3, "--workers", 0, "--out", tmp_path / "a", "--json")
    b = cli("yield", SMALL, "--runs", 3, "--workers", 0, "--out", tmp_path / "b", "--json")
    c = cli("yield", SMALL, "--runs", 3, "--workers", 0, "--seed", 2, "--out", tmp_path / "c", "--json")
    assert (a.code, b.code, c.code) == (0, 0, 0), a.err + b.err + c.err
    assert _table(tmp_path / "a").equals(_table(tmp_path / "b"))
    ta, tc = _table(tmp_path / "a").to_pylist(), _table(tmp_path / "c").to_pylist()
    assert [r["fiber_seed"] for r in ta] != [r["fiber_seed"] for r in tc]
    assert [r["layer_std_g"] for r in ta] != [r["layer_std_g"] for r in tc]


def test_local_cluster_and_existing_scheduler_give_the_in_process_rows(cli, tmp_path):
    """A real LocalCluster (2 worker processes, 127.0.0.1) and an existing scheduler give
    exactly the rows the in-process run gives."""
    from distributed import LocalCluster

    base = ("yield", SMALL, "--runs", 4, "--max-std-g", 1.6, "--json")
    inproc = cli(*base, "--workers", 0, "--out", tmp_path / "inproc")
    local = cli(*base, "--workers", 2, "--out", tmp_path / "local")
    with LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1", dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        remote = cli(*base, "--scheduler", cluster.scheduler_address, "--out", tmp_path / "remote")
    assert (inproc.code, local.code, remote.code) == (0, 0, 0), inproc.err + local.err + remote.err
    reference = _table(tmp_path / "inproc")
    assert reference.num_rows == 4
    assert _table(tmp_path / "local").equals(reference)
    assert _table(tmp_path / "remote").equals(reference)
    assert local.json()["where"].startswith("LocalCluster, 2 workers on 127.0.0.1")
    assert remote.json()["where"] == cluster.scheduler_address
    for key in ("yield", "distributions", "per_layer"):
        assert inproc.json()["designs"][0][key] == local.json()["designs"][0][key]


def test_parquet_schema_and_outputs(cli, tmp_path):
    r = cli("yield", SMALL, "--runs", 3, "--workers", 0, "--max-defects", 0, "--max-shupe", 0.15,
            "--out", tmp_path, "--json")
    assert r.code == 0, r.err
    table = _table(tmp_path)
    limits = YieldLimits(max_defects=0, max_shupe_dph=0.15)
    assert table.schema.equals(results.schema(None, limits))
    assert table.num_rows == 3
    rows = table.to_pylist()
    assert [row["run"] for row in rows] == [0, 1, 2]
    for row in rows:
        assert len(row["layer_level"]) == len(row["layer_std_g"]) == len(row["layer_avg_std_g"]) == row["layers"]
        assert row["std_g_max"] == max(row["layer_std_g"])
        assert row["passed"] == (row["defects"] <= 0 and row["shupe_worst_dph"] <= 0.15 and not row["diverged"])
    summary = r.json()
    y = summary["designs"][0]["yield"]
    assert y["passed"] == sum(row["passed"] for row in rows) and y["runs"] == 3
    assert y["ci_low"] <= y["yield"] <= y["ci_high"]
    for name in ("summary.png", "report.html", "summary.json"):
        assert (tmp_path / name).stat().st_size > 0
    html = (tmp_path / "report.html").read_text()
    assert "What the fast path leaves out" in html and "summary.png" in html


def test_sweep_writes_one_design_column_per_axis_and_the_same_coils_at_every_point(cli, tmp_path):
    r = cli("sweep", SMALL, "--set", "speed_dps=45,90", "--set", "pattern=quadrupole,dipole", "--runs", 2,
            "--workers", 0, "--out", tmp_path, "--json")
    assert r.code == 0, r.err
    rows = _table(tmp_path).to_pylist()
    assert len(rows) == 8
    assert [d["design"] for d in r.json()["designs"]] == [
        "speed_dps=45 pattern=quadrupole", "speed_dps=45 pattern=dipole",
        "speed_dps=90 pattern=quadrupole", "speed_dps=90 pattern=dipole"]
    assert {row["speed_dps"] for row in rows} == {45.0, 90.0}
    assert {row["pattern"] for row in rows} == {"quadrupole", "dipole"}
    # common random numbers: run k draws the same coil at every design point
    assert len({(row["run"], row["fiber_seed"]) for row in rows}) == 2
    winding = {d["design"]: d["winding"] for d in r.json()["designs"]}
    assert winding["speed_dps=45 pattern=dipole"]["speed_dps"] == 45.0
    assert winding["speed_dps=45 pattern=dipole"]["pattern"] == "dipole"


def test_sweep_gains_reach_the_unit_models(cli, tmp_path):
    r = cli("sweep", SMALL, "--set", "loop2_kp=1,3.517", "--runs", 1, "--workers", 0, "--out", tmp_path, "--json")
    assert r.code == 0, r.err
    designs = r.json()["designs"]
    assert [d["winding"]["gains_A"]["loop2_kp"] for d in designs] == [1.0, 3.517]
    std = [row["layer_true_std_g"] for row in _table(tmp_path).to_pylist()]
    assert std[0] != std[1]   # the gain changes the fiber's tension, same coil, same noise


# --- the fast path's physics ------------------------------------------------------------------------

def test_as_wound_shupe_of_a_perfect_coil_is_the_plans():
    """On the plan's own turns the as-wound Shupe sum is the plan's (coil/thermal.py), every
    built-in field (to the 0.1 % by which the turn length there differs from the plan's);
    fixed pitch on fiber of exactly nominal diameter lays the plan's turns, seated in their
    grooves (within a third of a diameter of the plan's lattice; the first turn of layers 3
    and 4 in its flange pocket, 25-50 um off the plan's site): within 5 % of it."""
    from types import SimpleNamespace

    from fogwind import units
    from fogwind.coil.fields import BUILTIN_FIELDS, WindingExtent, builtin_field
    from fogwind.coil.placement import wind
    from fogwind.coil.plan import build_plan
    from fogwind.coil.spec import spec_from_dict
    from fogwind.coil.thermal import shupe_rate
    from fogwind.config import read_toml

    data = read_toml(SMALL)
    data["fiber"]["diameter_tolerance_pct"] = 0.0
    data["placement"] = {"strategy": "fixed"}
    spec = spec_from_dict(data, "perfect")
    plan = build_plan(spec)
    placed = wind(spec, plan, strategy="fixed")
    assert placed.defect_count == 0 and placed.x_m.size == plan.turns.x_m.size
    assert np.max(np.abs(placed.r_m - plan.turns.r_m)) < spec.fiber_diameter_m / 3
    on_plan = shupe_as_wound(spec, plan, SimpleNamespace(r_m=plan.turns.r_m, x_m=plan.turns.x_m, s_m=plan.turns.s_m))
    as_wound = shupe_as_wound(spec, plan, placed)
    extent = WindingExtent.of_plan(plan, spec.fiber_diameter_m, spec.width_m)
    for name in BUILTIN_FIELDS:
        field = builtin_field(name, extent, units.k_per_min_to_k_per_s(1.0))
        want = units.rads_to_dph(shupe_rate(spec, plan, field))
        key = f"shupe_{name.replace('-', '_')}_dph"
        assert on_plan[key] == pytest.approx(want, rel=1e-3)
        assert as_wound[key] == pytest.approx(want, rel=0.05)


def test_layer_window_physics():
    """The window holds the design's set point; without the machine's disturbances the load
    cell reads the fiber (to the DAQ's 1.5 mg step); with them its raw std is several times
    the fiber's own (they act on the reading) and the 50 ms averages remove the fast part;
    slowing down over the jog zone once a turn disturbs the fiber more than constant speed."""
    from fogwind.production.design import design_of
    from fogwind.tension.unit_model import load_unit_model

    spec = load_spec(SMALL)
    slow, constant = design_of(spec, tension_g=8.0), design_of(spec, tension_g=8.0, slow_speed_dps=90.0)
    quiet = load_unit_model("thesis", "idealized")
    quiet = quiet.model_copy(update={"plant": quiet.plant.model_copy(update={"coulomb_friction_N": 0.0})})
    q_slow, q_const = layer_window(slow, quiet, 0.0476, 2.0, 2.0, 0), layer_window(constant, quiet, 0.0476, 2.0, 2.0, 0)
    loud = layer_window(slow, load_unit_model(), 0.0476, 2.0, 2.0, 0)
    for w in (q_slow, q_const, loud):
        assert not w["diverged"]
        assert w["mean_g"] == pytest.approx(8.0, abs=0.05)
    assert abs(q_slow["std_g"] - q_slow["true_std_g"]) < 0.005
    assert loud["std_g"] > 3 * loud["true_std_g"]
    assert loud["std_g"] > 2 * loud["avg_std_g"]
    assert q_slow["true_std_g"] > 1.2 * q_const["true_std_g"]


def test_a_long_layer_from_a_short_window_is_the_whole_layer():
    """A 24-turn layer estimated from a 3-turn window (its first turn once, the later turns
    standing for the rest) agrees with the whole layer simulated (same streams): the 50 ms
    std within 10 %, the raw std within 10 %; the window without that weighting
    overweights the start from rest."""
    from fogwind.production.design import design_of
    from fogwind.tension.unit_model import load_unit_model

    design, model = design_of(load_spec(SMALL)), load_unit_model()
    whole = layer_window(design, model, 0.0476, 24.0, 24.0, 5)
    short = layer_window(design, model, 0.0476, 24.0, 3.0, 5)
    as_if_short = layer_window(design, model, 0.0476, 3.0, 3.0, 5)
    assert short["avg_std_g"] == pytest.approx(whole["avg_std_g"], rel=0.10)
    assert short["std_g"] == pytest.approx(whole["std_g"], rel=0.10)
    assert short["mean_g"] == pytest.approx(whole["mean_g"], abs=0.05)
    assert abs(short["true_std_g"] - whole["true_std_g"]) < abs(as_if_short["true_std_g"] - whole["true_std_g"])


@settings(max_examples=50, deadline=None)
@given(first=st.lists(st.floats(-10, 10), min_size=1, max_size=20), rest=st.lists(st.floats(-10, 10), min_size=1, max_size=20),
       k=st.integers(1, 5))
def test_pooled_std_counts_the_rest_k_times(first, rest, k):
    from fogwind.production.fast_wind import pooled_std

    want = float(np.std(np.array(first + rest * k)))
    assert pooled_std(np.array(first), np.array(rest), k) == pytest.approx(want, rel=1e-9, abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32), run=st.integers(0, 10**6))
def test_draws_stay_in_their_tolerance_bands(seed, run):
    variation = load_variation()
    d = draw(variation, seed, run)
    assert d == draw(variation, seed, run)
    for name, factor in d.plant_factors.items():
        tol = getattr(variation.plant, name) / 100.0
        assert 1 - tol <= factor <= 1 + tol
    assert abs(d.unbalance_factor - 1) <= variation.unbalance.amplitude_pct / 100.0
    assert abs(d.unbalance_phase_shift_deg) <= variation.unbalance.phase_deg
    fixed = draw(Variation(), seed, run)
    assert fixed.plant_factors == {} and fixed.unbalance_factor == 1.0 and fixed.unbalance_phase_shift_deg == 0.0
    # the seeds do not depend on the tolerances: a coil keeps its fiber when a tolerance changes
    assert (fixed.fiber_seed, fixed.camera_seed, fixed.noise_seed) == (d.fiber_seed, d.camera_seed, d.noise_seed)


def test_a_draw_moves_the_model_it_is_applied_to():
    from fogwind.tension.unit_model import load_unit_model

    model = load_unit_model()
    d = draw(load_variation(), 7, 3)
    moved = d.apply(model)
    for name in VARIED_PLANT:
        assert getattr(moved.plant, name) == pytest.approx(getattr(model.plant, name) * d.plant_factors.get(name, 1.0))
    assert moved.disturbances.theta_axis.unbalance_Nm == pytest.approx(
        model.disturbances.theta_axis.unbalance_Nm * d.unbalance_factor)


def test_tension_layers_and_window_options_reach_the_fast_path(cli, tmp_path):
    r = cli("yield", SMALL, "--runs", 2, "--workers", 0, "--tension-layers", 2, "--out", tmp_path / "two")
    assert r.code == 0, r.err
    assert [row["layer_level"][:1] + row["layer_level"][-1:] for row in _table(tmp_path / "two").to_pylist()] \
        == [[1, row["layers"]] for row in _table(tmp_path / "two").to_pylist()]
    assert all(len(row["layer_level"]) == 2 for row in _table(tmp_path / "two").to_pylist())
    w8 = cli("yield", SMALL, "--runs", 2, "--workers", 0, "--window-turns", 8, "--out", tmp_path / "w8")
    assert w8.code == 0, w8.err
    rows3 = _table(tmp_path / "two").to_pylist()
    rows8 = _table(tmp_path / "w8").to_pylist()
    assert rows8[0]["layer_std_g"][0] != rows3[0]["layer_std_g"][0]


def test_tension_layers_spread_first_and_last():
    assert tension_layers(5, 0) == [0, 1, 2, 3, 4]
    assert tension_layers(35, 4) == [0, 11, 23, 34]
    assert tension_layers(3, 8) == [0, 1, 2]


def test_limits_judge_each_bound_and_divergence():
    limits = YieldLimits(max_defects=1, max_std_g=1.5)
    row = {"defects": 1, "std_g_max": 1.5, "avg_std_g_max": 9.0, "shupe_worst_dph": 9.0, "diverged": False}
    assert limits.check(row) == {"pass_max_defects": True, "pass_max_std_g": True, "passed": True}
    assert limits.check({**row, "defects": 2})["passed"] is False
    assert limits.check({**row, "std_g_max": math.nan})["pass_max_std_g"] is False
    assert limits.check({**row, "diverged": True})["passed"] is False
    y = yield_of([True] * 9 + [False])
    assert y["yield"] == 0.9 and 0.55 < y["ci_low"] < 0.9 < y["ci_high"] < 1.0


def test_limits_file_and_option_over_it(tmp_path):
    path = tmp_path / "limits.toml"
    path.write_text("[limits]\nmax_defects = 2\nmax_avg_std_g = 0.4\n")
    limits = load_limits(path, {"max_defects": 0, "max_std_g": None})
    assert limits.given() == {"max_defects": 0, "max_avg_std_g": 0.4}


# --- bad input: one line naming the option, file or key; exit 2 -------------------------------------

@pytest.mark.parametrize("args, names", [
    (("--runs", 0), "--runs 0"),
    (("--max-std-g", -1), "--max-std-g -1"),
    (("--max-shupe", 0), "--max-shupe 0"),
    (("--speed", 1000), "--speed 1000"),
    (("--tension", 0.1), "--tension 0.1"),
    (("--window-turns", 0), "--window-turns 0"),
    (("--workers", -1), "--workers -1"),
    (("--seed", 2**63), f"--seed {2**63}"),
    (("--machine", "nope.toml"), "--machine nope.toml"),
    (("--scheduler", "tcp://127.0.0.1:9"), "--scheduler tcp://127.0.0.1:9"),
])
def test_bad_yield_options_are_one_line_and_exit_2(cli, tmp_path, args, names):
    r = cli("yield", SMALL, "--runs", 1, *args, "--out", tmp_path / "out")
    assert r.code == 2
    assert r.err.count("\n") == 1 and "Traceback" not in r.err
    assert names in r.err


@pytest.mark.parametrize("sets, names", [
    (("foo=1,2",), "unknown key 'foo'"),
    (("tension_g=a",), "'a' is not a number"),
    (("tension_g=",), "write KEY=V1,V2"),
    (("loop1_kp=-1",), "must be a finite number >= 0"),
    (("tension_g=4", "tension_g=6"), "given twice"),
    (("pattern=nonsense",), "design point pattern=nonsense"),
    (("speed_dps=90,1000",), "design point speed_dps=1000"),
])
def test_bad_sweep_axes_are_one_line_and_exit_2(cli, tmp_path, sets, names):
    args = [a for s in sets for a in ("--set", s)]
    r = cli("sweep", SMALL, *args, "--runs", 1, "--workers", 0, "--out", tmp_path / "out")
    assert r.code == 2
    assert r.err.count("\n") == 1 and "Traceback" not in r.err
    assert names in r.err


def test_sweep_caps_its_coils(cli, tmp_path):
    r = cli("sweep", SMALL, "--set", "tension_g=4,5,6,7,8,9,10,11,12,13,14", "--runs", 100000, "--out", tmp_path)
    assert r.code == 2 and r.err.count("\n") == 1
    assert "--runs 100000: 1100000 coils over 11 design points" in r.err


def test_sweep_needs_an_axis(cli, tmp_path):
    r = cli("sweep", SMALL, "--runs", 1, "--out", tmp_path)
    assert r.code == 2 and "--set" in r.err


@pytest.mark.parametrize("kind, text, names", [
    ("variation", "[plant]\nJ_x = 5\n", "plant.J_x: unknown key"),
    ("variation", "[plant]\nJ_s = 150\n", "plant.J_s"),
    ("limits", "[limit]\nmax_defects = 1\n", "limit: unknown table"),
    ("limits", "[limits]\nmax_std = 1\n", "max_std: unknown key"),
])
def test_bad_files_name_the_file_and_key(cli, tmp_path, kind, text, names):
    path = tmp_path / f"{kind}.toml"
    path.write_text(text)
    r = cli("yield", SMALL, "--runs", 1, "--workers", 0, f"--{kind}", path, "--out", tmp_path / "out")
    assert r.code == 2 and r.err.count("\n") == 1
    assert str(path) in r.err and names in r.err


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="issue 20: on the mechanisms model the fast path's 50 ms std is 8-23 % below a "
                   "full wind's on layers 1, 2, 4 (0.178 vs 0.210 g on layer 1); the raw std agrees within 8 %. Not yet "
                   "explained (the twin's coil radius under the shaft mode, its carried unit or its jogs)")
def test_fast_path_agrees_with_a_full_wind_on_the_small_coil():
    """The same coil wound in full on the twin and on the fast path: the same turns and
    defects (the same placement model and seeds), and per layer the raw and 50 ms std
    within 15 % (two noise realisations of the same unit model; the guide reports the
    3-seed comparison: within 3 %)."""
    from fogwind.production.validation import compare_with_full_wind

    out = compare_with_full_wind(SMALL, (0,), (0, 1))
    assert out["placement"]["full"] == out["placement"]["fast"]
    assert [r["layer"] for r in out["layers"]] == [1, 2, 3, 4]
    for r in out["layers"]:
        # (the raw std is the shaft mode's narrowband line, damping 0.02: ~2.4 Hz wide, whose
        # variance one layer's record knows to ~10 %; the averaged std stays within 15 %)
        assert 0.8 < r["std_g_ratio"] < 1.2, r
        assert 0.85 < r["avg_std_g_ratio"] < 1.15, r


# --- progress on a terminal, the machine file -------------------------------------------------------

def test_progress_bar_with_eta_on_a_terminal_and_nothing_in_a_pipe(tmp_path):
    """On a (pseudo-)terminal stderr shows ``k/N coils`` and an ETA while the coils are wound;
    in a pipe stderr stays empty and stdout has only the results."""
    import os
    import pty
    import re
    import subprocess
    import sys

    from tests.program.test_progress import _read_pty

    fogwind = str(Path(sys.executable).parent / "fogwind")
    args = [fogwind, "yield", str(SMALL), "--runs", "12", "--workers", "0"]
    leader, follower = pty.openpty()
    proc = subprocess.Popen([*args, "--out", str(tmp_path / "tty")], stdin=follower, stdout=follower,
                            stderr=follower, env=dict(os.environ, COLUMNS="120", TERM="xterm"), close_fds=True)
    os.close(follower)
    try:
        out = _read_pty(leader, proc)
    finally:
        os.close(leader)
    plain = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", out)
    assert proc.returncode == 0, plain
    assert re.search(r"yield .* \d+/12 coils \d:\d\d:\d\d", plain), plain[-2000:]
    piped = subprocess.run([*args, "--out", str(tmp_path / "pipe")], capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert piped.returncode == 0 and piped.stderr == ""
    assert piped.stdout.startswith("12 coils (no limits given: no yield)")


def test_the_machine_files_unit_gains_reach_their_unit(cli, tmp_path):
    from fogwind.machine.params import default_machine_path

    text = default_machine_path().read_text().replace("[units.A]\n", "[units.A]\nloop2_kp = 1.25\n", 1)
    machine = tmp_path / "machine.toml"
    machine.write_text(text)
    r = cli("yield", SMALL, "--runs", 1, "--workers", 0, "--machine", machine, "--out", tmp_path / "out", "--json")
    assert r.code == 0, r.err
    winding = r.json()["designs"][0]["winding"]
    from fogwind.tension.unit_model import load_unit_model

    base_kp = load_unit_model().controller.loop2.kp
    assert winding["gains_A"]["loop2_kp"] == 1.25 and winding["gains_B"]["loop2_kp"] == base_kp
    assert r.json()["machine"] == str(machine)


def test_a_tension_profile_sets_each_layers_window_and_tension_overrides_it(cli, tmp_path):
    """The spec's [winding.tension_profile] (as `fogwind program` compiles it) sets each layer's
    set point in its window; --tension winds every layer at one tension, as it does there."""
    text = SMALL.read_text() + '\n[winding.tension_profile]\nby = "layer"\npoints = [[1, 8.0], [4, 5.0]]\n'
    spec = tmp_path / "profiled.toml"
    spec.write_text(text)
    r = cli("yield", spec, "--runs", 1, "--workers", 0, "--out", tmp_path / "p", "--json")
    assert r.code == 0, r.err
    assert r.json()["designs"][0]["winding"]["layer_tensions_g"] == {"1": 8.0, "2": 7.0, "3": 6.0, "4": 5.0}
    row = _table(tmp_path / "p").to_pylist()[0]
    assert row["layers"] == 4
    assert row["layer_mean_g"] == pytest.approx([8.0, 7.0, 6.0, 5.0], abs=0.05)
    flat = cli("yield", spec, "--runs", 1, "--workers", 0, "--tension", 6, "--out", tmp_path / "f", "--json")
    assert flat.code == 0 and flat.json()["designs"][0]["winding"]["layer_tensions_g"] == {}
    assert _table(tmp_path / "f").to_pylist()[0]["layer_mean_g"] == pytest.approx([6.0] * 4, abs=0.05)


def test_the_machine_files_controller_set_is_the_units_and_learning_control_is_refused(cli, tmp_path):
    from fogwind.machine.params import default_machine_path

    base = default_machine_path().read_text()
    notch = tmp_path / "notch.toml"
    notch.write_text(base.replace("[units.A]\n", '[units.A]\ncontroller = "fogwind_notch"\n', 1))
    r = cli("yield", SMALL, "--runs", 1, "--workers", 0, "--machine", notch, "--out", tmp_path / "n", "--json")
    assert r.code == 0, r.err
    winding = r.json()["designs"][0]["winding"]
    from fogwind.tension.unit_model import load_unit_model

    assert winding["gains_A"]["loop2_kp"] == 6.0
    assert winding["gains_B"]["loop2_kp"] == load_unit_model().controller.loop2.kp
    learning = tmp_path / "learning.toml"
    learning.write_text(base.replace("[units.B]\n", '[units.B]\ncontroller = "fogwind_learning"\n', 1))
    bad = cli("yield", SMALL, "--runs", 1, "--workers", 0, "--machine", learning, "--out", tmp_path / "l")
    assert bad.code == 2 and bad.err.count("\n") == 1
    assert f"{learning}: units.B.controller: 'fogwind_learning' runs learning control" in bad.err

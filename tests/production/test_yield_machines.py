"""``fogwind yield --machine-draws``: the machine drawn from the model's uncertainty (epistemic)
beside the coil variation (aleatory), and which dominates."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from fogwind.production.machines import machine_values, variance_split
from fogwind.tension.uncertainty import Posterior, write_posterior
from fogwind.tension.unit_model import model_path

ROOT = Path(__file__).resolve().parents[2]
SMALL = ROOT / "tests" / "program" / "data" / "small_quadrupole.toml"


def _rows(value):
    return [{"machine_draw": m, "run": k, "std_g_max": value(m, k)} for m in range(4) for k in range(6)]


def test_the_split_finds_the_machine_when_the_machine_dominates_by_construction():
    s = variance_split(_rows(lambda m, k: 1.0 + 0.5 * m + 0.01 * k), "std_g_max")
    assert s["dominates"].startswith("epistemic") and s["epistemic_share"] > 0.99
    # the components are the two one-way variances: over machines of one coil, over coils of one machine
    assert s["epistemic_var"] == pytest.approx(np.var(0.5 * np.arange(4), ddof=1))
    assert s["aleatory_var"] == pytest.approx(np.var(0.01 * np.arange(6), ddof=1))


def test_the_split_finds_the_coil_when_the_coil_dominates_by_construction():
    s = variance_split(_rows(lambda m, k: 1.0 + 0.001 * m + 0.3 * (k % 3)), "std_g_max")
    assert s["dominates"].startswith("aleatory") and s["epistemic_share"] < 0.01


def test_the_split_needs_two_machines_and_two_coils_and_skips_a_diverged_coil():
    assert variance_split([r for r in _rows(lambda m, k: 1.0) if r["machine_draw"] == 0], "std_g_max") is None
    rows = _rows(lambda m, k: float("nan") if k == 0 else 1.0 + m)
    assert variance_split(rows, "std_g_max")["dominates"].startswith("epistemic")


def test_a_yield_study_machine_draws_keep_the_coils_and_move_the_machine(cli, tmp_path):
    r = cli("yield", SMALL, "--runs", 2, "--machine-draws", 2, "--workers", 0, "--tension-layers", 1,
            "--max-avg-std-g", 0.3, "--out", tmp_path, "--json")
    assert r.code == 0, r.err
    s = r.json()
    g = s["designs"][0]
    assert s["machine_draws"] == 2 and g["runs"] == 4
    m = g["machines"]
    assert m["draws"] == 2 and m["source"] in ("posterior", "prior predictive", "nominal")
    assert set(m["split"]) >= {"std_g_max", "avg_std_g_max", "passed"}
    assert 0.0 <= m["yield_by_machine"]["median"] <= 1.0
    assert "variance over machines" in (tmp_path / "report.html").read_text()
    t = pq.read_table(tmp_path / "coils.parquet").to_pylist()
    assert sorted((row["machine_draw"], row["run"]) for row in t) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    by = {(row["machine_draw"], row["run"]): row for row in t}
    for k in (0, 1):   # the same coil on both machines: the same draw, another machine's tension
        assert by[(0, k)]["fiber_seed"] == by[(1, k)]["fiber_seed"] and by[(0, k)]["turns"] == by[(1, k)]["turns"]
        assert by[(0, k)]["layer_std_g"] != by[(1, k)]["layer_std_g"]


def test_without_machine_draws_a_yield_is_on_the_nominal_model(cli, tmp_path):
    r = cli("yield", SMALL, "--runs", 1, "--workers", 0, "--tension-layers", 1, "--out", tmp_path, "--json")
    assert r.code == 0 and r.json()["machine_draws"] == 0 and "machines" not in r.json()["designs"][0]


def test_a_machine_draw_sets_the_physics_not_the_gains_nor_the_coil():
    values = {"plant.k1": 11.0, "disturbances.fiber.resonance_q": 12.0, "controller.loop2.kp": 9.0,
              "profile.winding_radius_m": 0.04}
    assert machine_values(values, "x") == {"plant.k1": 11.0, "disturbances.fiber.resonance_q": 12.0}


def test_a_posterior_key_no_model_has_is_one_line_naming_the_file_and_the_key(cli, tmp_path):
    model = tmp_path / "m.toml"
    model.write_text(model_path("thesis").read_text())
    bad = tmp_path / "m_posterior.csv"
    write_posterior(bad, Posterior(["plant.k1", "plant.bogus"], np.array([[12.0, 1.0], [13.0, 2.0]])))
    r = cli("yield", SMALL, "--model", model, "--runs", 1, "--machine-draws", 2, "--workers", 0, "--out", tmp_path / "o")
    assert r.code == 2 and len(r.err.strip().splitlines()) == 1
    assert str(bad) in r.err and "plant.bogus" in r.err
    r = cli("yield", SMALL, "--runs", 1, "--machine-draws", -1, "--workers", 0, "--out", tmp_path / "o2")
    assert r.code == 2 and "--machine-draws -1" in r.err

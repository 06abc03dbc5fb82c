"""Events found in a tension record and matched to the shaft; per-layer / per-unit /
per-phase statistics and the HTML report of a run folder."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from fogwind.analysis.analyze import analyze
from fogwind.analysis.events import find_events
from fogwind.analysis.records import ArrayRecord
from fogwind.runlog import RunWriter, TENSION_STATES

FS = 500.0


def shaft_with_slow_zone(t):
    """90 dps, slowing to 60 dps between 3.0 and 3.5 s (decel/accel ramps of 0.1 s)."""
    w = np.full(t.size, 90.0)
    w = np.where((t > 2.9) & (t < 3.0), 90 - 300 * (t - 2.9), w)
    w = np.where((t >= 3.0) & (t <= 3.5), 60.0, w)
    w = np.where((t > 3.5) & (t < 3.6), 60 + 300 * (t - 3.5), w)
    return np.cumsum(w) / FS, w


def test_slow_zone_and_jog_events_matched_to_the_shaft():
    rng = np.random.default_rng(0)
    t = np.arange(int(8 * FS)) / FS
    shaft, _ = shaft_with_slow_zone(t)
    x = 6.0 + 0.05 * rng.standard_normal(t.size)
    x -= 1.2 * np.exp(-(((t - 3.02) / 0.05) ** 2))  # tension drops entering the slow zone
    x += 1.2 * np.exp(-(((t - 3.62) / 0.05) ** 2))  # and rises leaving it
    burst = (t > 6.0) & (t < 6.15)
    x[burst] += 1.5 * np.sin(2 * np.pi * 59.0 * t[burst])  # a jog at constant speed
    rec = ArrayRecord(t, {"tension_g": x}, sample_rate_hz=FS, set_point_g=6.0, aux={"shaft_deg": shaft})
    ev = analyze(rec).channels[0].events
    labels = {(e.kind, e.label): e for e in ev}
    entry = labels[("transient", "slow-zone entry")]
    exit_ = labels[("transient", "slow-zone exit")]
    jog = labels[("burst", "jog crossing")]
    assert entry.t_s == pytest.approx(3.02, abs=0.05) and entry.peak_g < -0.8
    assert exit_.t_s == pytest.approx(3.62, abs=0.05) and exit_.peak_g > 0.8
    assert jog.t_s == pytest.approx(6.07, abs=0.1)
    assert all(e.matched_by == "shaft" for e in ev)
    assert jog.shaft_speed_dps == pytest.approx(90.0, abs=2.0)
    assert jog.shaft_orientation_deg == pytest.approx(shaft[int(jog.t_s * FS)] % 360, abs=5.0)


def test_without_shaft_transients_are_labelled_by_sign():
    t = np.arange(int(4 * FS)) / FS
    mean = 6.0 + np.where((t > 1.0) & (t < 1.2), -1.0, 0.0)
    ev = find_events(t, mean, np.full(t.size, 0.05), 6.0)
    assert len(ev) == 1 and ev[0].label == "slow-zone entry" and ev[0].matched_by == "sign"


def test_quiet_record_has_no_events():
    rng = np.random.default_rng(1)
    t = np.arange(400) * 0.05
    assert find_events(t, 6 + 0.02 * rng.standard_normal(t.size), 0.1 + 0.005 * rng.standard_normal(t.size), 6.0) == []


def _wind_run(folder, spec=None, layer_commands=()):
    """Two layers, unit A active in layer 1 and unit B in layer 2, a RIDE gap between.

    ``layer_commands``: the interpreter's ``layer`` command parameters of each layer
    (``{"index", "unit", "turns"}``), logged as ``program.command`` events at its start.
    """
    active, ride = TENSION_STATES.index("ACTIVE"), TENSION_STATES.index("RIDE")
    with RunWriter(folder, spec=spec, parameters={"tension_g": 6.0, "jog_zone_deg": [150.0, 172.0]},
                   part_rows=2000) as w:
        for layer, (ta, tb, mean) in enumerate([(active, ride, 6.1), (ride, active, 5.8)], start=1):
            t = (layer - 1) * 10 + np.arange(int(10 * FS)) / FS
            if layer <= len(layer_commands):
                w.event("program.command", float(t[0]), seq=layer - 1, command="layer",
                        params=layer_commands[layer - 1])
            rng = np.random.default_rng(layer)
            x = mean + 0.1 * rng.standard_normal(t.size)
            other = np.zeros(t.size)
            w.append(t_s=t, tension_a_g=x if ta == active else other, tension_b_g=x if tb == active else other,
                     dancer_a_m=0.0, dancer_b_m=0.0, spool_a_rads=1.0, spool_b_rads=1.0, shaft_deg=90.0 * t,
                     layer=layer, turn=(90.0 * t // 360).astype(int) + 1, state_a=ta, state_b=tb)
            w.event("layer_done", float(t[-1]), layer=layer)
        if layer_commands:
            w.event("program.run_end", 20.0, outcome="completed")


def test_run_folder_statistics_per_layer_unit_and_phase(tmp_path):
    from fogwind.analysis.record_files import open_record

    _wind_run(tmp_path / "run")
    a = analyze(open_record(tmp_path / "run"))
    ch_a, ch_b = a.channel("tension_a_g"), a.channel("tension_b_g")
    assert ch_a.raw["n"] == ch_b.raw["n"] == 5000  # each unit only while ACTIVE
    assert ch_a.raw["mean_g"] == pytest.approx(6.1, abs=0.01) and ch_b.raw["mean_g"] == pytest.approx(5.8, abs=0.01)
    assert list(ch_a.per_layer) == [1] and list(ch_b.per_layer) == [2]
    assert ch_a.quality["excluded_not_active"] == 5000
    phases = ch_a.per_phase
    jog_share = phases["jog zone"]["n"] / sum(p["n"] for p in phases.values())
    assert jog_share == pytest.approx(22 / 360, abs=0.02)
    assert [(s["unit"], s["state"]) for s in a.state_timeline] == [("A", "ACTIVE"), ("A", "RIDE"), ("B", "RIDE"), ("B", "ACTIVE")]
    assert a.layers == [{"layer": 1, "start_s": 0.0, "end_s": pytest.approx(9.998)},
                        {"layer": 2, "start_s": 10.0, "end_s": pytest.approx(19.998)}]
    assert a.logged_events == {"layer_done": 2}


def test_report_command_writes_html_with_figures_and_json(cli, tmp_path):
    _wind_run(tmp_path / "run")
    res = cli("report", tmp_path / "run", "--out", tmp_path / "rep", "--json")
    assert res.code == 0, res.err
    d = res.json()
    page = (tmp_path / "rep" / "report.html").read_text()
    assert page.count("data:image/png;base64,") >= 6  # two-panel + spectra per unit, per layer, timeline
    assert "Per layer" in page and "State timeline" in page
    assert d["channels"][0]["per_layer"]["1"]["n"] == 5000
    assert (tmp_path / "rep" / "report.json").is_file()
    cs = d["cross_section"]  # no coil spec in run.json: no placement, and the page says why
    assert cs["defects_total"] is None and cs["cross_section"] is None and "--spec" in cs["note"]
    assert "no placement: no coil spec given" in page
    assert not (tmp_path / "rep" / "cross_section.png").exists()


def _spec_table():
    from fogwind.config import read_toml

    return read_toml(EXAMPLE)


EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "tactical_quadrupole.toml"


@pytest.mark.parametrize("as_text", [True, False], ids=["path+toml (fogwind wind --spec)", "table"])
def test_report_draws_the_cross_section_of_the_layers_wound(cli, tmp_path, as_text):
    from fogwind.coil.placement import wind
    from fogwind.coil.plan import build_plan
    from fogwind.coil.spec import spec_from_dict

    table = _spec_table()
    coil = spec_from_dict(table)
    plan = build_plan(coil)
    spec = {"path": str(EXAMPLE), "toml": EXAMPLE.read_text()} if as_text else table
    commands = [{"index": seg.index, "unit": seg.half, "turns": seg.turns} for seg in plan.layers[:2]]
    _wind_run(tmp_path / "run", spec=spec, layer_commands=commands)
    res = cli("report", tmp_path / "run", "--out", tmp_path / "rep", "--json")
    assert res.code == 0, res.err
    cs = res.json()["cross_section"]
    assert cs["layers_planned"] == len(plan.layers) > 2
    assert cs["layers_wound"] == [1, 2] and not cs["complete"]  # the run completed layers 1 and 2 only
    assert cs["plan_turns"] == plan.layers[0].turns + plan.layers[1].turns
    expected = wind(coil, plan, strategy=coil.placement.strategy, layers=2)  # the plan's first 2 layers
    assert cs["turns"] == expected.x_m.size and cs["defects_total"] == expected.defect_count
    assert f"drawn only the 2 of {len(plan.layers)} planned layers" in cs["note"]
    assert (tmp_path / "rep" / cs["cross_section"]).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    page = (tmp_path / "rep" / "report.html").read_text()
    assert "Cross-section" in page and f"in 2 of {len(plan.layers)} layers" in page
    assert json.loads((tmp_path / "rep" / "report.json").read_text())["cross_section"] == cs


def test_invalid_spec_is_reported_and_the_tension_report_still_written(cli, tmp_path):
    spec = _spec_table()
    spec["fiber"]["diameter_um"] = -1.0
    _wind_run(tmp_path / "run", spec=spec)
    res = cli("report", tmp_path / "run", "--out", tmp_path / "rep", "--json")
    assert res.code == 0, res.err
    d = res.json()
    assert "fiber.diameter_um" in d["cross_section"]["error"] and d["cross_section"]["cross_section"] is None
    assert d["channels"][0]["raw"]["n"] == 5000
    assert "no placement: " in (tmp_path / "rep" / "report.html").read_text()


def test_spec_toml_text_that_does_not_parse_is_reported(cli, tmp_path):
    _wind_run(tmp_path / "run", spec={"path": "coil.toml", "toml": "[fiber\nlength_m = 1"})
    res = cli("report", tmp_path / "run", "--out", tmp_path / "rep", "--json")
    assert res.code == 0, res.err
    assert res.json()["cross_section"]["error"].startswith("run.json: spec (coil.toml): ")

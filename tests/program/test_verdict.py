"""The verdict of a wind from its run folder: each tension limit on constructed records, the coil's
limits on a constructed summary, and a break resumed on the twin read as a splice."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from fogwind.program.summary import summarize
from fogwind.program.verdict import figures, splices
from fogwind.coil.acceptance import class_limits, judge
from fogwind.runlog import RunWriter
from fogwind.vocabulary import TENSION_STATES

RATE = 500.0
LAYER_S = 200.0      # each layer: 50 turns of 4 s (90 dps)
TURN_S = 4.0
ACTIVE, PASSIVE = TENSION_STATES.index("ACTIVE"), TENSION_STATES.index("PASSIVE")
PAYING = {1: "A", 2: "B", 3: "B"}


def write_run(folder: Path, shape=None, seed: int = 1) -> Path:
    """A run folder of three layers wound at 6 g, the paying unit's load cell 6 g + 0.1 g noise
    (the other unit passive), ``shape(layer, t_in_layer) -> added tension [g]`` on top.

    Its tactical-class limits (no coil spec, set tension 6 g): raw std 2 g, 50 ms std 0.5 g,
    slack below 3 g at most 0.5 s."""
    rng = np.random.default_rng(seed)
    w = RunWriter(folder, program={"path": "made.wind", "sha256": "0" * 64}, parameters={"tension_g": 6.0})
    t0 = 0.0
    for layer, unit in PAYING.items():
        w.event("program.command", t0, seq=layer - 1, command="layer", params={"index": layer, "unit": unit, "turns": 50})
        t = t0 + np.arange(int(LAYER_S * RATE)) / RATE
        local = t - t0
        x = 6.0 + 0.1 * rng.standard_normal(t.size) + (shape(layer, local) if shape else 0.0)
        other = np.full(t.size, 6.0)
        turn = (local // TURN_S).astype(np.int32) + 1
        w.append(t_s=t, tension_a_g=x if unit == "A" else other, tension_b_g=x if unit == "B" else other,
                 dancer_a_m=0.0, dancer_b_m=0.0, spool_a_rads=0.0, spool_b_rads=0.0, shaft_deg=local * 90.0,
                 layer=layer, turn=turn, state_a=ACTIVE if unit == "A" else PASSIVE,
                 state_b=ACTIVE if unit == "B" else PASSIVE)
        t0 = float(t[-1]) + 1.0 / RATE
    w.event("program.run_end", t0, outcome="completed", completed=3)
    w.close("completed", completed=3, total=3)
    return folder


def _failures(folder: Path) -> list[dict]:
    return summarize(folder)["verdict"]["failures"]


def test_a_steady_record_passes_its_tension_limits_and_says_what_it_could_not_judge(tmp_path):
    verdict = summarize(write_run(tmp_path / "run"))["verdict"]
    assert verdict["verdict"] == "PASS" and verdict["coil_class"] == "tactical"
    assert set(verdict["not_judged"]) == {"max_defects", "max_shupe_dph", "min_fiber_left_m"}   # no coil spec


def test_raw_std_over_the_limit_on_one_layer_fails_that_limit_alone(tmp_path):
    # a 100 Hz line of 4 g: raw std 2.8 g on layer 2, gone in the 50 ms averages (5 whole periods)
    run = write_run(tmp_path / "run", lambda layer, t: 4.0 * np.sin(2 * np.pi * 100.0 * t) if layer == 2 else 0.0)
    (f,) = _failures(run)
    assert f["limit"] == "max_std_g" and f["where"]["layer"] == 2 and f["where"]["unit"] == "B"
    assert f["where"]["t_s"] == pytest.approx(LAYER_S, abs=0.01)   # the layer's start
    assert f["value"] == pytest.approx(4.0 / np.sqrt(2), rel=0.02)
    assert "layer 2 (unit B) at t=200.0 s" in f["text"]


def test_averaged_std_over_the_limit_fails_that_limit_alone(tmp_path):
    # a 0.25 Hz swing of 1 g on layer 3: 50 ms std 0.71 g, raw std 0.72 g
    run = write_run(tmp_path / "run", lambda layer, t: 1.0 * np.sin(2 * np.pi * 0.25 * t) if layer == 3 else 0.0)
    (f,) = _failures(run)
    assert f["limit"] == "max_avg_std_g" and f["where"]["layer"] == 3
    assert f["value"] == pytest.approx(1.0 / np.sqrt(2), rel=0.03)


def test_slack_longer_than_allowed_fails_min_tension_with_its_turn_and_time(tmp_path):
    # 0.8 s at 2 g in layer 2's turn 11 (from 41.0 s into the layer): slack 0.8 s > 0.5 s
    def dip(layer, t):
        return np.where((t >= 41.0) & (t < 41.8), -4.0, 0.0) if layer == 2 else 0.0

    run = write_run(tmp_path / "run", dip)
    summary = summarize(run)
    (f,) = summary["verdict"]["failures"]
    assert f["limit"] == "min_tension_g"
    assert (f["where"]["layer"], f["where"]["turn"]) == (2, 11)
    assert f["where"]["t_s"] == pytest.approx(LAYER_S + 41.0, abs=0.06)
    row = next(r for r in summary["layers"] if r["layer"] == 2 and r["unit"] == "B" and r["state"] == "ACTIVE"
               and r["winding"])
    assert row["slack_s"] == pytest.approx(0.8, abs=0.06) and row["min_avg_g"] == pytest.approx(2.0, abs=0.1)
    assert "turn 11" in f["text"] and "0.80 s below 3 g" in f["text"]


def test_a_short_dip_within_the_slack_allowed_passes(tmp_path):
    run = write_run(tmp_path / "run", lambda layer, t: np.where((t >= 41.0) & (t < 41.3), -4.0, 0.0)
                    if layer == 2 else 0.0)
    assert summarize(run)["verdict"]["verdict"] == "PASS"


def _summary(**coil) -> dict:
    base = {"defects_total": 0, "defects": [], "complete": True, "layers_wound": [1, 2], "layers_planned": 2,
            "layer_interrupted": None, "shupe_dph": {"radial": 0.05}, "fiber": {"left_on_spools_m": {"A": 0.1, "B": 0.1}}}
    return {"layers": [], "coil": {**base, **coil}, "splices": []}


def test_the_coil_limits_of_a_summary_name_where_they_failed():
    limits = class_limits("navigation", 6.0)
    completed = {"status": "completed", "t_end_s": 500.0}
    assert judge(figures(_summary(), completed), limits).passed
    fails = judge(figures(_summary(defects_total=1, defects=[{"layer": 2, "turn": 7}]), completed), limits).failures
    assert [f.limit for f in fails] == ["max_defects"] and "layer 2 turn 7" in fails[0].text
    fails = judge(figures(_summary(shupe_dph={"radial": 0.05, "axial": -0.3}), completed), limits).failures
    assert [f.limit for f in fails] == ["max_shupe_dph"] and "0.3 deg/h per 1 K/min in the axial field" in fails[0].text
    fails = judge(figures(_summary(complete=False, layers_wound=[1], layer_interrupted=2),
                          {"status": "fault", "t_end_s": 300.0}), limits).failures
    assert [f.limit for f in fails] == ["complete"] and "layer 2 at t=300.0 s" in fails[0].text


def test_a_splice_takes_its_lost_fiber_off_the_paying_spool():
    summary = _summary()
    summary["splices"] = [{"unit": "B", "paying_unit": "B", "layer": 2, "turn": 4, "t_s": 80.0, "checkpoint": "layer 1",
                           "checkpoint_t_s": 50.0, "turns_lost": 3.5, "radius_m": 0.02, "lost_m": 0.44}]
    fig = figures(summary, {"status": "completed"})
    assert fig.fiber_left_m == pytest.approx({"A": 0.1, "B": 0.1 - 0.44})
    fails = judge(fig, class_limits("navigation", 6.0)).failures
    assert [f.limit for f in fails] == ["min_fiber_left_m", "max_splices"]
    assert "layer 2 turn 4 (unit B) at t=80.0 s" in fails[1].text and "0.44 m of fiber lost" in fails[1].text


def test_an_operator_abort_resumed_is_no_splice():
    events = [{"t_s": 10.0, "kind": "program.checkpoint", "seq": 3, "label": "layer 1", "snapshot": {"shaft": {"angle": 0.0}}},
              {"t_s": 12.0, "kind": "program.abort", "seq": 4},
              {"t_s": 10.0, "kind": "program.resume", "seq": 3, "checkpoint": "layer 1", "previous_outcome": "aborted"}]
    assert splices(events) == []


@pytest.mark.slow
def test_a_break_resumed_on_the_twin_is_a_splice_in_the_verdict_and_the_report(cli, small):
    # layer 3 (unit B) winds from t=106.6 s at 4 s a turn: the break at 130 s strikes its 6th turn
    first = cli("wind", small, "--out", "run", "--fault", "fiber_break:B@130", "--no-dry-run", "--json")
    assert first.code == 4, first.err
    res = cli("wind", "--resume", "run")
    assert res.code == 0, res.err   # a failed coil is a result, not an error
    out = res.out.splitlines()
    splice_line = next(line for line in out if line.startswith("splice: "))
    assert "fiber B broke at layer 3 turn 6 (unit B)" in splice_line and "m of fiber lost" in splice_line
    assert out[-2].startswith("verdict: FAIL against the tactical class")   # the verdict ends the output
    assert out[-1].startswith("  failed min_fiber_left_m: spool B has -")
    summary = json.loads(Path("run/summary.json").read_text())
    (s,) = summary["splices"]
    assert (s["layer"], s["paying_unit"], s["checkpoint"]) == (3, "B", "layer 2")
    assert 5.0 < s["turns_lost"] < 6.0
    assert s["lost_m"] == pytest.approx(2 * np.pi * s["radius_m"] * s["turns_lost"])
    assert summary["verdict"]["verdict"] == "FAIL"
    page = Path("run/report.html").read_text()
    assert "Splices" in page and f"{s['lost_m']:.2f} m of fiber lost" in page
    assert page.index("Verdict: FAIL") < page.index("<h2>Layers</h2>")
    rep = cli("report", "run", "--out", "rep")
    assert rep.code == 0 and rep.out.splitlines()[-2].startswith("verdict: FAIL")

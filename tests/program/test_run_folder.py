"""fogwind wind on the twin: the run folder, faults from the CLI, resume after a fault and after SIGKILL."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("fogwind.machine.twin")

from fogwind.runlog.timeline import timeline  # noqa: E402
from fogwind.runlog import RunReader  # noqa: E402
from tests.hang_guard import HANG_GUARD_S

SAMPLE_S = 1.0 / 500.0

FAULT_KINDS = ["fiber_break", "load_cell_stuck", "load_cell_nan", "load_cell_saturation", "dancer_end_stop",
               "detection_lost", "axis_drive_fault", "emergency_stop"]


def _assert_continuous(folder):
    """One row every 2 ms from the first to the last: no gap, no overlap, across any break."""
    t = RunReader(folder).read_signals(["t_s"])["t_s"]
    steps = np.diff(t)
    assert steps.min() == pytest.approx(SAMPLE_S, abs=1e-6) and steps.max() == pytest.approx(SAMPLE_S, abs=1e-6)
    return t


def _events(folder):
    return [json.loads(l) for l in (Path(folder) / "events.jsonl").read_text().splitlines()]


def test_wind_writes_a_complete_run_folder(cli, small):
    res = cli("wind", small, "--out", "run", "--json")
    assert res.code == 0, res.err
    data = res.json()
    assert data["outcome"] == "completed" and data["run"] == "run"
    meta = json.loads(Path("run/run.json").read_text())
    assert meta["outcome"]["status"] == "completed" and meta["program"]["path"] == small
    # the compiled speed: the thesis's 90 dps, which the thesis machine holds on the small coil
    assert meta["parameters"]["program"]["speed"]["value"] == pytest.approx(90 * 3.141592653589793 / 180)
    reader = RunReader("run")
    sig = reader.read_signals()
    assert reader.sample_rate_hz == 500.0
    assert set(sig["layer"].tolist()) == {0, 1, 2, 3, 4}
    assert sig["turn"].max() == 8
    assert abs(sig["t_s"][-1] - data["machine_time_s"]) < 0.01
    _assert_continuous("run")
    # A in ACTIVE: the load cell sees tension; raw it swings with the shaft's vibration through
    # the fiber (thesis 4.3: std about 1.5 g), so in its 50 ms averages (whole blocks)
    from fogwind.runlog.layer_stats import average_rows

    active = sig["tension_a_g"][sig["state_a"] == 2]
    n = average_rows(reader.sample_rate_hz)
    blocks = active[: active.size // n * n].reshape(-1, n).mean(axis=1)
    assert blocks.size > 100 and (blocks > 3.0).all()
    # supply-spool speeds: the paying spool gives the fiber the product spool takes
    # (the coil radius: on layer 1 the hub of the program's spool, the small coil's 47.5 mm
    # mandrel, x shaft rate / supply-spool radius 0.81 in, on average over the layer); a
    # braked (riding or OFF) spool stands still
    from fogwind.tension.unit_model import load_unit_model

    SUPPLY_RADIUS_M = load_unit_model().plant.r_s

    assert "spool radius=47.5 mm flange=3 mm width=1.37 mm" in Path(small).read_text().splitlines()
    assert np.isfinite(sig["spool_a_rads"]).all() and np.isfinite(sig["spool_b_rads"]).all()
    layer1 = (sig["layer"] == 1) & (sig["turn"] > 0)
    shaft_rads = np.diff(np.radians(sig["shaft_deg"][layer1])).sum() / (layer1.sum() * SAMPLE_S)
    assert shaft_rads == pytest.approx(np.radians(90), rel=0.1)
    expected = 0.0475 * shaft_rads / SUPPLY_RADIUS_M
    assert sig["spool_a_rads"][layer1].mean() == pytest.approx(expected, rel=0.05)
    assert np.abs(sig["spool_b_rads"][layer1]).max() < 1e-9  # B rides, braked, while A winds layer 1
    # the summary: each layer's paying unit, near the 6 g set point, also in summary.json
    by_layer = data["tension_by_layer"]
    assert [(r["layer"], r["unit"]) for r in by_layer] == [(1, "A"), (2, "B"), (3, "B"), (4, "A")]
    # (its 50 ms averages within the thesis machine's scatter: 4.3 measured 0.35 g)
    assert all(abs(r["mean_g"] - 6.0) < 0.3 and r["avg_std_g"] < 0.6 for r in by_layer), by_layer
    summary = json.loads(Path("run/summary.json").read_text())
    assert [s["to"] for s in summary["states"] if s["unit"] == "A"][:2] == ["PASSIVE", "ACTIVE"]
    assert summary["breaks"] == [] and data["breaks"] == []
    # the wound coil on the placement model: every planned turn, adaptive pitch, no defect
    coil = data["coil"]
    assert coil == summary["coil"] and coil["spec"] == "small.toml" and coil["strategy"] == "adaptive"
    assert coil["layers_wound"] == [1, 2, 3, 4] and coil["turns"] == coil["plan_turns"] == 30
    assert coil["defects_total"] == 0 and coil["defects"] == []
    assert Path("run", coil["cross_section"]).stat().st_size > 10_000
    report = Path(data["report"]).read_text()
    assert data["report"] == "run/report.html" and "0 defects" in report
    assert report.count("data:image/png;base64,") == 2 and "src=\"cross_section.png" not in report   # embedded
    assert Path("run/tension_by_layer.png").stat().st_size > 10_000
    kinds = [e["kind"] for e in _events("run")]
    assert kinds.count("program.command") == data["total"]
    assert kinds.count("program.checkpoint") == 5 and "tension_state" in kinds and "clamp" in kinds


def test_wind_placement_finds_defects_of_fixed_pitch(cli, small):
    """The same coil with fixed pitch on fat fiber (+-10 %, seed 4): the placement model reports defects."""
    text = Path("small.toml").read_text().replace('layers = 4', 'layers = 4\n\n[placement]\nstrategy = "fixed"\nseed = 4')
    Path("fixed.toml").write_text(text)
    res = cli("wind", "small.wind", "--spec", "fixed.toml", "--out", "run", "--json", "--no-dry-run")
    coil = res.json()["coil"]
    assert res.code == 0 and coil["strategy"] == "fixed" and coil["spec"] == "fixed.toml"
    assert coil["defects_total"] == len(coil["defects"]) == sum(coil["defects_by_kind"].values())
    assert coil["defects_total"] > 0


@pytest.mark.parametrize("kind", FAULT_KINDS)
def test_resume_after_every_fault_kind(cli, small, kind):
    res = cli("wind", small, "--out", "run", "--fault", f"{kind}@130", "--json", "--no-dry-run")
    first = res.json()
    assert res.code == 4 and first["outcome"] == "fault", res.err
    assert first["last_checkpoint"] is not None and kind in first["errors"][0]["message"]
    assert json.loads(Path("run/run.json").read_text())["outcome"]["status"] == "fault"
    done_before = first["coil"]["layers_wound"]  # the layer the fault struck is not wound
    assert done_before and done_before == list(range(1, len(done_before) + 1)) and len(done_before) < 4
    res = cli("wind", "--resume", "run", "--json")
    second = res.json()
    assert res.code == 0, res.err
    assert second["outcome"] == "completed" and second["completed"] == second["total"] == first["total"]
    assert second["run"] == "run" and second["resumed_from"] == "run"  # the same run folder, continued
    # the log is continuous: signals every 2 ms from start to end, each layer wound once
    t = _assert_continuous("run")
    checkpoint = [e for e in _events("run") if e["kind"] == "program.checkpoint"][len(done_before) - 1]
    assert t[0] < checkpoint["t_s"] < t[-1] and abs(t[-1] - second["machine_time_s"]) < 0.01
    events = timeline(_events("run"))
    seqs = [e["seq"] for e in events if e["kind"] == "program.command"]
    assert seqs == list(range(first["total"]))
    assert second["coil"]["layers_wound"] == [1, 2, 3, 4] and second["coil"]["defects_total"] == 0
    # the break: the fault stays in the log, before the resume that went on from the checkpoint
    raw = _events("run")
    kinds = [e["kind"] for e in raw]
    assert kinds.index("fault") < kinds.index("program.resume")
    assert "fault" not in [e["kind"] for e in events]
    (brk,) = second["breaks"]
    assert brk["previous_outcome"] == "fault" and kind in brk["message"]
    assert brk["checkpoint"] == checkpoint["label"] and brk["t_s"] == pytest.approx(checkpoint["t_s"], abs=1e-6)
    meta = json.loads(Path("run/run.json").read_text())
    assert meta["outcome"]["status"] == "completed"
    assert [(r["checkpoint"], r["previous_outcome"]) for r in meta["resumes"]] == [(checkpoint["label"], "fault")]
    # the resumed run winds on at the program's speed on its spool (the checkpoint keeps both)
    winds = [e for e in raw if e["kind"] == "wind"]
    assert len(winds) >= 4 and {e["speed_dps"] for e in winds} == {90.0}
    sig = RunReader("run").read_signals(["layer", "turn"])
    for layer, turns in zip((1, 2, 3, 4), (8, 7, 8, 7)):
        assert sig["turn"][sig["layer"] == layer].max() == turns


def test_resume_refuses_a_run_without_checkpoint(cli, small):
    res = cli("wind", small, "--out", "run", "--fault", "emergency_stop@5", "--no-dry-run")
    assert res.code == 4
    res = cli("wind", "--resume", "run")
    assert res.code == 2 and "reached no checkpoint" in res.err
    assert cli("wind", "--resume", "nowhere").code == 2


def test_resume_refuses_a_completed_run_and_a_second_folder(cli, small):
    assert cli("wind", small, "--out", "run", "--no-dry-run").code == 0
    res = cli("wind", "--resume", "run")
    assert res.code == 2 and "the run completed" in res.err
    res = cli("wind", "--resume", "run", "--out", "other")
    assert res.code == 2 and "--out" in res.err and not Path("other").exists()


def test_resume_after_sigkill(small, tmp_path):
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    cmd = [sys.executable, "-m", "fogwind", "wind", small, "--out", "run", "--no-dry-run", "--json"]
    proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    events = tmp_path / "run" / "events.jsonl"
    deadline = time.monotonic() + HANG_GUARD_S
    while time.monotonic() < deadline:
        if events.exists() and '"label": "layer 2"' in events.read_text():
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert '"label": "layer 2"' in events.read_text(), "the run never reached its second checkpoint"
    # every event written before the kill is readable; the outcome was never recorded
    lines = events.read_text().splitlines()
    assert all(json.loads(l) for l in lines[:-1])
    assert json.loads((tmp_path / "run" / "run.json").read_text())["outcome"] is None
    res = subprocess.run([sys.executable, "-m", "fogwind", "wind", "--resume", "run", "--json"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert out["outcome"] == "completed" and out["completed"] == out["total"] and out["run"] == "run"
    assert out["breaks"][0]["previous_outcome"] == "killed"
    assert out["coil"]["layers_wound"] == [1, 2, 3, 4]
    _assert_continuous(tmp_path / "run")
    seqs = [e["seq"] for e in timeline(_events(tmp_path / "run")) if e["kind"] == "program.command"]
    assert seqs == list(range(out["total"]))


def test_check_finds_interlocks_in_its_dry_run_on_the_twin(cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("bad.wind").write_text("home\ncall swap from=A to=B\ndwell 1 s\n")
    res = cli("check", "bad.wind", "--json")
    data = res.json()
    assert res.code == 2 and data["dry_run"] == "twin" and data["ok"] is False
    first = data["errors"][0]
    assert (first["file"], first["line"], first["col"]) == ("bad.wind", 2, 1)
    assert first["message"].startswith("tension: refused: tension A RIDE: transition OFF -> RIDE is not allowed")
    assert "(at fogwind:lib/swap.wind:" in first["message"]
    # wind runs the same dry run first: nothing is wound, no run folder is made
    res = cli("wind", "bad.wind", "--out", "run")
    assert res.code == 2 and "bad.wind:2:1: tension: refused" in res.err and not Path("run").exists()


def test_recorder_holds_less_than_a_second_of_signals(tmp_path):
    from fogwind.program.checker import check_text
    from fogwind.program.run_folder import RunRecorder

    rec = RunRecorder(tmp_path / "run", check_text("home\n", "h.wind"))
    for k in range(200):  # 20 s of 0.1 s blocks at 500 Hz
        t = (k * 50 + np.arange(50)) / 500.0
        rec.signals({"t_s": t, "theta_rad": t * 0.0, "shaft_dps": t * 0.0, "load_cell_A_g": t * 0 + 6.0,
                     "load_cell_B_g": t * 0 + 20.0, "dancer_A_mm": t * 0.0, "dancer_B_mm": t * 0.0})
        assert rec.writer._pending_rows < 500  # not yet on disk: less than a second
    assert rec.writer.rows_written == 200 * 50
    rec.writer.flush()  # what a checkpoint does: every row on disk
    assert rec.writer._pending_rows == 0

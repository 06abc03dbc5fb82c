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

from fogwind.program.compile import compile_plan  # noqa: E402
from fogwind.runlog import RunReader  # noqa: E402
from tests.program.test_twin import small_quadrupole  # noqa: E402

FAULT_KINDS = ["fiber_break", "load_cell_stuck", "load_cell_nan", "load_cell_saturation", "dancer_end_stop",
               "detection_lost", "axis_drive_fault", "emergency_stop"]


@pytest.fixture
def small(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "small.wind").write_text(compile_plan(small_quadrupole(turns=8)))
    return "small.wind"


def _events(folder):
    return [json.loads(l) for l in (Path(folder) / "events.jsonl").read_text().splitlines()]


def test_wind_writes_a_complete_run_folder(cli, small):
    res = cli("wind", small, "--out", "run", "--json")
    assert res.code == 0, res.err
    data = res.json()
    assert data["outcome"] == "completed" and data["run"] == "run"
    meta = json.loads(Path("run/run.json").read_text())
    assert meta["outcome"]["status"] == "completed" and meta["program"]["path"] == small
    assert meta["parameters"]["program"]["speed"]["value"] == pytest.approx(90 * 3.141592653589793 / 180)
    reader = RunReader("run")
    sig = reader.read_signals()
    assert reader.sample_rate_hz == 500.0
    assert set(sig["layer"].tolist()) == {0, 1, 2, 3, 4}
    assert sig["turn"].max() == 8
    assert abs(sig["t_s"][-1] - data["machine_time_s"]) < 0.01
    assert (sig["tension_a_g"][sig["state_a"] == 2] > 1.0).all()  # A in ACTIVE: load cell sees tension
    # the summary: each layer's paying unit, near the 6 g set point, also in summary.json
    by_layer = data["tension_by_layer"]
    assert [(r["layer"], r["unit"]) for r in by_layer] == [(1, "A"), (2, "B"), (3, "B"), (4, "A")]
    assert all(abs(r["mean_g"] - 6.0) < 1.0 and r["min_g"] > 0.5 for r in by_layer)
    summary = json.loads(Path("run/summary.json").read_text())
    assert [s["to"] for s in summary["states"] if s["unit"] == "A"][:2] == ["PASSIVE", "ACTIVE"]
    kinds = [e["kind"] for e in _events("run")]
    assert kinds.count("program.command") == data["total"]
    assert kinds.count("program.checkpoint") == 5 and "tension_state" in kinds and "clamp" in kinds


@pytest.mark.parametrize("kind", FAULT_KINDS)
def test_resume_after_every_fault_kind(cli, small, kind):
    res = cli("wind", small, "--out", "run", "--fault", f"{kind}@130", "--json", "--no-dry-run")
    first = res.json()
    assert res.code == 4 and first["outcome"] == "fault", res.err
    assert first["last_checkpoint"] is not None and kind in first["errors"][0]["message"]
    assert json.loads(Path("run/run.json").read_text())["outcome"]["status"] == "fault"
    res = cli("wind", "--resume", "run", "--json")
    second = res.json()
    assert res.code == 0, res.err
    assert second["outcome"] == "completed" and second["completed"] == second["total"] == first["total"]
    assert second["run"] == "run+resume1"
    # the resumed run starts at the last checkpoint's machine time and goes on from there
    checkpoint = [e for e in _events("run") if e["kind"] == "program.checkpoint"][-1]
    sig = RunReader("run+resume1").read_signals(["t_s", "layer"])
    assert sig["t_s"][0] == pytest.approx(checkpoint["t_s"], abs=0.05)
    meta = json.loads(Path("run+resume1/run.json").read_text())
    assert meta["parameters"]["resumed_from"] == {"run": "run", "checkpoint": checkpoint["label"],
                                                  "seq": checkpoint["seq"]}


def test_resume_refuses_a_run_without_checkpoint(cli, small):
    res = cli("wind", small, "--out", "run", "--fault", "emergency_stop@5", "--no-dry-run")
    assert res.code == 4
    res = cli("wind", "--resume", "run")
    assert res.code == 2 and "reached no checkpoint" in res.err
    assert cli("wind", "--resume", "nowhere").code == 2


def test_resume_after_sigkill(small, tmp_path):
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    cmd = [sys.executable, "-m", "fogwind", "wind", small, "--out", "run", "--no-dry-run", "--json"]
    proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    events = tmp_path / "run" / "events.jsonl"
    deadline = time.monotonic() + 120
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
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert out["outcome"] == "completed" and out["completed"] == out["total"]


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
        unflushed = rec._pending_rows + rec.writer.rows_written % 500
        assert unflushed < 500 + 50
    assert rec.writer.rows_written + rec._pending_rows == 200 * 50

"""Pause, continue, abort, kill, run-to: every way a wind ends leaves a complete, readable run folder.

The runs go through :func:`fogwind.program.run.execute` with a scripted operator and the
same pause and abort requests the CLI's Ctrl-C and SIGTERM handlers make, then
:func:`fogwind.program.wind_report.finish_run_folder`, as ``fogwind wind`` does; one test
sends a real SIGTERM to a real ``fogwind wind`` process.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("fogwind.machine.twin")

from fogwind.program.checker import check_program, check_text  # noqa: E402
from fogwind.program.interpreter import Interpreter, RunControl, RunTo  # noqa: E402
from fogwind.program.run import Session, execute  # noqa: E402
from fogwind.program.wind_report import finish_run_folder  # noqa: E402

from tests.program.fake_machine import FakeMachine  # noqa: E402
from tests.hang_guard import HANG_GUARD_S


class Scripted:
    """An operator answering from a list; records what it was asked and told."""

    def __init__(self, answers):
        self.answers = list(answers)
        self.asked: list[tuple[int, str]] = []
        self.told: list[str] = []

    def ask(self, step, reason, default):
        self.asked.append((step.pos.line, reason))
        return self.answers.pop(0) if self.answers else default

    def tell(self, text):
        self.told.append(text)


def _layer_seqs(checked):
    return [s.seq for s in checked.steps if s.name == "layer"]


def _wind(program: str, folder: Path, answers=(), request=None, at_layer: int = 2):
    """Run ``program`` on the twin into ``folder``; ``request`` ("pause" or "abort") is made
    when layer ``at_layer``'s command starts (so it takes effect within that layer: the twin
    holds the wind at its next safe point)."""
    checked = check_program(program)
    control = RunControl()
    target = _layer_seqs(checked)[at_layer - 1]

    def on_event(e):
        if request and e.get("event") == "command" and e["seq"] == target:
            getattr(control, f"request_{request}")()

    op = Scripted(answers)
    session = Session("twin", "automatic", op, control, None, [], folder, [on_event], spec=None)
    result, _ = execute(checked, session)
    summary, report = finish_run_folder(folder)
    return result, summary, report.read_text(), op


def _complete_folder(folder: Path, outcome: str):
    meta = json.loads((folder / "run.json").read_text())
    assert meta["outcome"]["status"] == outcome
    assert Path(json.loads((folder / "summary.json").read_text())["run"]).name == folder.name
    assert (folder / "report.html").stat().st_size > 1000


def test_pause_then_continue_completes_with_summary_and_report(small, tmp_path):
    """Was a KeyError 'checkpoint' in the summary: the pause's resume event is not a break."""
    result, summary, report, op = _wind(small, tmp_path / "run", answers=["continue"], request="pause")
    assert result.outcome == "completed" and op.asked and op.asked[0][1] == "paused"
    _complete_folder(tmp_path / "run", "completed")
    assert summary["breaks"] == [] and summary["coil"]["layers_wound"] == [1, 2, 3, 4]
    assert "<summary>Breaks (resumed runs) (0)</summary><p>none</p>" in report


def test_pause_then_abort_keeps_the_completed_layers(small, tmp_path):
    """The layer wound before the pause is complete; the one the pause held (within it) is
    the layer the run broke off in."""
    result, summary, report, op = _wind(small, tmp_path / "run", answers=["abort"], request="pause")
    assert result.outcome == "aborted"
    layer_2_line = next(s.pos.line for s in check_program(small).steps
                        if s.name == "layer" and s.seq == _layer_seqs(check_program(small))[1])
    assert op.asked[0] == (layer_2_line, "paused")   # asked within layer 2, at its line
    _complete_folder(tmp_path / "run", "aborted")
    assert summary["coil"]["layers_wound"] == [1] and summary["coil"]["layer_interrupted"] == 2
    states = [s for s in summary["states"] if s["to"] == "OFF"]
    assert {s["unit"] for s in states} == {"A", "B"}   # the abort's safe stop: both units OFF


def test_pause_then_run_to_a_comment_is_refused_and_asked_again(small, tmp_path):
    checked = check_program(small)
    lines = checked.files[small].lines
    comment = next(i for i, l in enumerate(lines, start=1) if l.startswith("# layer 3"))
    result, summary, _, op = _wind(small, tmp_path / "run", answers=[f"run_to:{comment}", "continue"],
                                   request="pause")
    assert result.outcome == "completed"
    assert len(op.asked) == 2 and op.told and f"{small}:{comment} is a comment" in op.told[0]
    _complete_folder(tmp_path / "run", "completed")


def test_abort_request_stops_safely_with_summary_and_report(small, tmp_path):
    """What SIGTERM (and Ctrl-C with nobody at the terminal) asks for."""
    result, summary, report, _ = _wind(small, tmp_path / "run", request="abort", at_layer=3)
    assert result.outcome == "aborted"
    _complete_folder(tmp_path / "run", "aborted")
    assert summary["coil"]["layers_wound"] == [1, 2] and summary["coil"]["layer_interrupted"] == 3


def test_sigterm_to_a_real_wind_ends_in_a_complete_folder(small, tmp_path):
    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parents[2] / "src")}
    proc = subprocess.Popen([sys.executable, "-m", "fogwind", "wind", small, "--out", "run", "--no-dry-run"],
                            cwd=tmp_path, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    events = tmp_path / "run" / "events.jsonl"
    deadline = time.monotonic() + HANG_GUARD_S
    while time.monotonic() < deadline and proc.poll() is None:
        if events.is_file() and '"program.checkpoint"' in events.read_text():
            break
        time.sleep(0.02)
    proc.send_signal(signal.SIGTERM)
    out, err = proc.communicate(timeout=HANG_GUARD_S)
    assert proc.returncode == 130, (out, err)
    assert "Traceback" not in err
    _complete_folder(tmp_path / "run", "aborted")


def test_a_run_killed_before_its_summary_is_finished_by_resume(cli, small):
    assert cli("wind", small, "--out", "run", "--no-dry-run").code == 0
    for name in ("summary.json", "report.html"):   # what a kill after the last command leaves
        Path("run", name).unlink()
    res = cli("wind", "--resume", "run")
    assert res.code == 0 and "the run had completed; wrote its summary and report" in res.out, res.err
    _complete_folder(Path("run"), "completed")
    res = cli("wind", "--resume", "run")   # now complete: nothing to do, and it says so
    assert res.code == 2 and "nothing to resume" in res.err


def test_summary_and_report_agree_on_every_layer(cli, small):
    """Same code, same samples (ACTIVE and winding), the set point from run.json."""
    res = cli("wind", small, "--out", "run", "--json", "--no-dry-run")
    by_layer = res.json()["tension_by_layer"]
    rep = cli("report", "run", "--json", "--no-html")
    assert rep.code == 0, rep.err
    data = rep.json()
    assert data["set_point_g"] == pytest.approx(6.0) and data["set_point_source"] == "record"
    channels = {c["name"]: c for c in data["channels"]}
    for row in by_layer:
        layer = channels[f"tension_{row['unit'].lower()}_g"]["per_layer"][str(row["layer"])]
        for key in ("mean_g", "std_g", "min_g", "max_g"):
            assert layer[key] == row[key], (row["layer"], key)   # identical, not approximately


def test_a_fault_is_in_the_html_report(cli, small):
    res = cli("wind", small, "--out", "run", "--fault", "fiber_break@130", "--json", "--no-dry-run")
    assert res.code == 4
    (fault,) = res.json()["faults"]
    assert fault["kind"] == "fiber_break" and fault["command"].startswith(f"{small}:")
    assert fault["safe_state"]["brakes_on"] is True
    report = Path("run/report.html").read_text()
    faults_section = report.split("<summary>Faults (1)</summary>")[1].split("</details>")[0]
    assert "fiber_break" in faults_section and fault["command"] in faults_section
    assert "brakes on" in faults_section and f"{fault['t_s']:.3f}" in faults_section


PROGRAM = "home\n# a comment\ndwell 1 s\n\ndwell 2 s\n"


# asked at line 3 after line 1 ran: line 1 is behind, so the nearest command line ahead is 3
@pytest.mark.parametrize("line, words", [("2", "p.wind:2 is a comment; the nearest command line is 3"),
                                         ("4", "p.wind:4 is blank; the nearest command lines are 3 and 5"),
                                         ("99", "line 99 is past the end of p.wind (5 lines)")])
def test_single_mode_r_refuses_a_line_with_no_command(line, words):
    checked = check_text(PROGRAM, "p.wind", machine=None)
    op = Scripted(["step", f"run_to:{line}", "continue"])
    result = Interpreter(checked, FakeMachine(), mode="single", operator=op).run()
    assert result.outcome == "completed"
    assert op.told == [f"cannot run to {line}: {words}"]
    assert RunTo.parse("3").refusal(checked) is None
    assert RunTo.parse("1").refusal(checked, after_seq=0) == "p.wind:1 has no command left to run; " \
                                                              "the nearest command line is 3"

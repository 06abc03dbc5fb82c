"""Interpreter: golden event streams, modes, pause, resume, abort, run-to-line, refusals."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from fogwind.program.checker import check_text
from fogwind.program.interpreter import Interpreter, RunControl, RunTo
from fogwind.program.recorder import RecordingBackend
from tests.program.fake_machine import FakeMachine
from tests.program.programs import HERE, events_of

GOLDEN = sorted((HERE / "golden").glob("*.wind"))

PROGRAM = """home
tension A PASSIVE
tension A ACTIVE
layer index=1 unit=A configuration=a direction=+1 turns=2 radius=48 mm s_start=0 m s_end=-0.6 m
checkpoint "layer 1"
dwell 2 s
message "half way"
layer index=2 unit=A configuration=a direction=-1 turns=2 radius=48.14 mm s_start=-0.6 m s_end=-1.2 m
checkpoint "layer 2"
"""


@pytest.mark.parametrize("program", GOLDEN, ids=lambda p: p.stem)
def test_golden_event_stream(program: Path, in_programs):
    expected = [json.loads(line) for line in program.with_suffix(".events.jsonl").read_text().splitlines()]
    assert events_of(str(program.relative_to(HERE))) == expected


class Scripted:
    """An operator answering from a list; records what it was asked."""

    def __init__(self, answers):
        self.answers = list(answers)
        self.asked: list[tuple[int, str, str]] = []
        self.told: list[str] = []

    def ask(self, step, reason, default):
        self.asked.append((step.pos.line, reason, default))
        return self.answers.pop(0) if self.answers else default

    def tell(self, text):
        self.told.append(text)


def _run(answers=(), **kw):
    checked = check_text(PROGRAM, "p.wind", machine=None)
    backend = FakeMachine()
    op = Scripted(answers)
    events: list[dict] = []
    result = Interpreter(checked, backend, operator=op, events=events.append, **kw).run()
    return result, backend, op, events


def test_automatic_runs_everything_without_asking():
    result, backend, op, _ = _run()
    assert result.outcome == "completed" and result.completed == 9
    assert op.asked == [] and op.told == ["half way"]
    assert [c["call"] for c in backend.calls].count("wind_layer") == 2
    assert result.last_checkpoint == 8


def test_single_mode_asks_before_every_command():
    result, backend, op, _ = _run(mode="single")
    assert result.outcome == "completed"
    assert [line for line, _, _ in op.asked] == [1, 2, 3, 4, 5, 6, 7, 8, 9]
    assert all(reason == "single" and default == "step" for _, reason, default in op.asked)


def test_single_then_continue_switches_to_automatic():
    result, _, op, events = _run(["step", "continue"], mode="single")
    assert result.outcome == "completed" and len(op.asked) == 2
    assert {"event": "mode", "mode": "automatic", "seq": 1} in [
        {k: e[k] for k in ("event", "mode", "seq")} for e in events if e["event"] == "mode"]


def test_abort_in_single_mode_stops_safely_and_runs_nothing_more():
    result, backend, op, events = _run(["step", "step", "abort"], mode="single")
    assert result.outcome == "aborted" and result.completed == 2 and result.stopped_at == 2
    calls = [c["call"] for c in backend.calls]
    assert calls == ["home", "set_tension_state", "safe_stop"]
    assert backend.stopped_by == "operator abort"
    assert events[-2]["event"] == "abort" and events[-1] == {**events[-1], "outcome": "aborted"}


def test_run_to_line_hands_over_to_the_operator():
    result, backend, op, events = _run(["step", "continue"], run_to=RunTo(6))
    assert op.asked[0] == (6, "reached line 6", "step")
    assert result.outcome == "completed"
    pause = next(e for e in events if e["event"] == "pause")
    assert pause["where"] == "p.wind:6:1" and pause["seq"] == 5


def test_run_to_line_unattended_stops_there():
    checked = check_text(PROGRAM, "p.wind", machine=None)
    backend = RecordingBackend()
    result = Interpreter(checked, backend, run_to=RunTo(6)).run()
    assert result.outcome == "stopped" and result.stopped_at == 5 and result.completed == 5
    assert [c["call"] for c in backend.calls][-1] == "checkpoint"


def test_operator_run_to_from_single_mode():
    result, _, op, _ = _run(["run_to:8", "continue"], mode="single")
    assert [line for line, _, _ in op.asked] == [1, 8]
    assert result.outcome == "completed"


def test_pause_request_then_resume():
    control = RunControl()
    checked = check_text(PROGRAM, "p.wind", machine=None)
    backend = FakeMachine()
    op = Scripted(["continue"])
    events: list[dict] = []

    def sink(e):
        events.append(e)
        if e["event"] == "command" and e["seq"] == 3:
            control.request_pause()  # as Ctrl-C would, during the first layer

    result = Interpreter(checked, backend, operator=op, events=sink, control=control).run()
    assert result.outcome == "completed"
    assert op.asked == [(5, "paused", "continue")]
    kinds = [e["event"] for e in events]
    i = kinds.index("pause")
    assert kinds[i + 1] == "resume" and events[i]["seq"] == 4


def test_pause_command_waits_for_the_operator_and_is_logged_unattended():
    checked = check_text('home\npause "check the crossover"\nhome x\n', "q.wind", machine=None)
    op = Scripted(["abort"])
    result = Interpreter(checked, RecordingBackend(), operator=op).run()
    assert result.outcome == "aborted" and op.asked == [(2, "pause: check the crossover", "continue")]
    events: list[dict] = []
    result = Interpreter(checked, RecordingBackend(), events=events.append).run()
    assert result.outcome == "completed"
    assert any(e["event"] == "pause" and e["reason"] == "check the crossover" for e in events)


def test_refusal_stops_the_run_at_the_command_and_moves_nothing():
    checked = check_text("tension A PASSIVE\nlayer index=1 unit=A configuration=a direction=+1 turns=2 "
                         "radius=48 mm s_start=0 m s_end=-0.6 m\ndwell 1 s\n", "r.wind", machine=None)
    backend = FakeMachine()
    result = Interpreter(checked, backend).run()
    assert result.outcome == "refused" and result.stopped_at == 1
    assert [str(d) for d in result.diagnostics] == [
        "r.wind:2:1: layer: refused: wind_layer before homing; home the axes first"]
    assert [c["call"] for c in backend.calls] == ["set_tension_state"]


def test_resume_from_a_checkpoint_runs_the_rest_only():
    checked = check_text(PROGRAM, "p.wind", machine=None)
    backend = RecordingBackend()
    result = Interpreter(checked, backend, start_at=5).run()
    assert result.outcome == "completed" and result.completed == 9
    assert [c["call"] for c in backend.calls] == ["dwell", "wind_layer", "checkpoint"]


def test_dry_run_skips_fault_commands_and_reports_every_refusal():
    checked = check_text("fault fiber_break\nposition A payout\nhome\nposition A payout\nclamp A\n", "d.wind", machine=None)
    backend = FakeMachine()
    result = Interpreter(checked, backend, continue_on_refusal=True).run()
    assert [str(d) for d in result.diagnostics] == [
        "d.wind:2:1: position: refused: position before homing; home the axes first",
        "d.wind:5:1: clamp: refused: clamp A: unit A is not detected at its ride clamp"]
    assert "inject_fault" not in [c["call"] for c in backend.calls]

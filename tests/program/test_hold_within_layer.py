"""A pause (or abort) during a layer holds it at the twin's next safe point, on the path
`fogwind wind` and `fogwind serve` share (:func:`fogwind.program.run.execute`): the operator is
asked within the layer, and going on winds exactly the rest of it."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("fogwind.machine.twin")

from fogwind.program.checker import check_text  # noqa: E402
from fogwind.program.interpreter import RunControl  # noqa: E402
from fogwind.program.run import Session, execute  # noqa: E402
from fogwind.program.summary import summarize  # noqa: E402

SHORT = Path(__file__).resolve().parents[1] / "server" / "data" / "short.wind"   # two layers of half A, no swap


class Answers:
    def __init__(self, answers):
        self.answers, self.asked = list(answers), []

    def ask(self, step, reason, default):
        self.asked.append((step.name, reason))
        return self.answers.pop(0) if self.answers else default

    def tell(self, text):
        pass


def _run(tmp_path, answers, request="pause"):
    checked = check_text(SHORT.read_text(), "short.wind")
    first_layer = next(s.seq for s in checked.steps if s.name == "layer")
    control, events = RunControl(), []

    def on_event(e):
        events.append(e)
        if request and e["event"] == "command" and e["seq"] == first_layer:
            getattr(control, f"request_{request}")()

    op = Answers(answers)
    result, link = execute(checked, Session("twin", "automatic", op, control, None, [], tmp_path / "run", [on_event]))
    return result, link, events, op


def test_a_pause_holds_the_layer_and_continuing_winds_the_rest(tmp_path):
    straight, link0, _, _ = _run(tmp_path / "a", [], request=None)   # the same run, not paused
    result, link, events, op = _run(tmp_path / "b", ["continue"])
    assert result.outcome == straight.outcome == "completed"
    assert op.asked == [("layer", "paused")]
    (pause,) = [e for e in events if e["event"] == "pause"]
    assert pause["within"] == "layer" and pause["turns"] == 8
    assert 0 < pause["turns_wound"] < 8 and pause["turns_wound"] + pause["turns_left"] == pytest.approx(8)
    # the shaft ends where the straight run's does: the held layer was finished, no turn more or less
    assert link.machine.shaft.angle == pytest.approx(link0.machine.shaft.angle, rel=1e-9)
    assert summarize(tmp_path / "b" / "run")["coil"]["layers_wound"] == [1, 2]


def test_an_abort_during_a_layer_stops_there_safely(tmp_path):
    result, link, events, op = _run(tmp_path, [], request="abort")
    assert result.outcome == "aborted" and op.asked == []          # no question: the abort holds and ends
    st = link.machine.status()
    assert st["shaft"]["speed_dps"] == 0.0 and {u["state"] for u in st["units"].values()} == {"OFF"}
    assert 0 < link.machine.shaft.angle / (2 * 3.141592653589793) < 8
    coil = summarize(tmp_path / "run")["coil"]
    assert coil["layers_wound"] == [] and coil["layer_interrupted"] == 1

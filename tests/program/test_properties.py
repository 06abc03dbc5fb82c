"""Property tests: no program, however broken, crashes the checker or the interpreter.

Every problem is a diagnostic with a position inside the program and a one-line
message; every checked program runs to an outcome on the fake machine.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fogwind.program.checker import check_text
from fogwind.program.commands import REGISTRY
from fogwind.program.interpreter import Interpreter, RunControl
from tests.program.fake_machine import FakeMachine

NAMES = sorted(REGISTRY)
PARAMS = sorted({p.name for s in REGISTRY.values() for p in s.params})
TOKENS = (NAMES + PARAMS + ["sub", "end", "call", "swap", "start", "finish", "=", "(", ")", ",", "$unit",
                            "$to", '"x"', '"', "#", "A", "B", "C", "ACTIVE", "RIDE", "on", "off", "all",
                            "90 dps", "6 g", "12 mm", "-1", "+1", "3", "2.5", "1e3", "5 s", "480 deg/s2",
                            "25 deg", "0 m", "-3 m", "7 fortnights", "\t", "é", "\\"])

line = st.lists(st.sampled_from(TOKENS), max_size=8).map(" ".join)
program_text = st.lists(line, max_size=12).map("\n".join)


def _assert_well_formed(diagnostics, text, file):
    nlines = max(len(text.splitlines()), 1)
    for d in diagnostics:
        if d.pos.file.startswith("fogwind:lib/"):
            continue
        assert d.pos.file == file
        assert 1 <= d.pos.line <= nlines + 1 and d.pos.col >= 1
        assert d.message and "\n" not in d.message


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(program_text)
def test_random_text_never_crashes_the_checker(text):
    checked = check_text(text, "r.wind")
    _assert_well_formed(checked.diagnostics, text, "r.wind")
    assert checked.ok or not checked.steps


def _value_for(param, draw):
    """A value for a parameter: usually valid, sometimes out of range or of the wrong kind."""
    wrong = draw(st.integers(0, 9)) == 0
    if param.kind == "choice":
        return draw(st.sampled_from(list(param.choices) + (["Z"] if wrong else [])))
    if param.kind == "text":
        return '"' + draw(st.text("abc xyz", max_size=6)) + '"'
    if param.allowed:
        return draw(st.sampled_from(["+1", "-1"] + (["0"] if wrong else [])))
    lo = param.minimum if param.minimum is not None else -10.0
    hi = param.maximum if param.maximum is not None else 10.0
    x = draw(st.floats(lo - (abs(lo) + 1 if wrong else 0), hi + (abs(hi) + 1 if wrong else 0),
                       allow_nan=False, allow_infinity=False))
    if param.kind == "integer":
        x = round(x)
    text = f"{x:.6g}"
    return f"{text} {param.unit}" if param.kind == "quantity" else text


@st.composite
def command_program(draw):
    lines = []
    for _ in range(draw(st.integers(0, 15))):
        spec = REGISTRY[draw(st.sampled_from([n for n in NAMES if n != "pause"]))]
        args = []
        for p in spec.params:
            if p.required or draw(st.booleans()):
                args.append(f"{p.name}={_value_for(p, draw)}")
        lines.append(" ".join([spec.name] + args))
        if draw(st.integers(0, 6)) == 0:
            lines.append(draw(st.sampled_from(["call swap from=A to=B", "call swap B A",
                                               "call start active=A", "call finish A B"])))
    return "\n".join(lines) + "\n"


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(command_program(), st.booleans(), st.integers(0, 20))
def test_random_programs_never_crash_the_interpreter(text, dry, pause_at):
    checked = check_text(text, "g.wind")
    _assert_well_formed(checked.diagnostics, text, "g.wind")
    if not checked.ok:
        return
    control = RunControl()

    def sink(event):
        if event["event"] == "command" and event["seq"] == pause_at:
            control.request_pause()

    result = Interpreter(checked, FakeMachine(), continue_on_refusal=dry, control=control, events=sink).run()
    assert result.outcome in ("completed", "refused", "fault", "aborted")
    _assert_well_formed(result.diagnostics, text, "g.wind")
    if result.outcome == "completed":
        assert result.completed == len(checked.steps) and not result.diagnostics

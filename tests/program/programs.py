"""Running the test program folders: check, then dry-run on the fake machine."""

from __future__ import annotations

from pathlib import Path

from fogwind.program.checker import check_program
from fogwind.program.interpreter import Interpreter

from tests.program.fake_machine import FakeMachine

HERE = Path(__file__).parent


def diagnostics_of(path: str) -> list[str]:
    """Every ``file:line:col: message`` of a program (relative path), static then dry run."""
    checked = check_program(path, machine=None)  # the fake machine, not the shipped one: no machine check
    if not checked.ok:
        return [str(d) for d in checked.diagnostics]
    result = Interpreter(checked, FakeMachine(), continue_on_refusal=True).run()
    return [str(d) for d in result.diagnostics]


def events_of(path: str) -> list[dict]:
    """The event stream of a program run automatically on the fake machine."""
    events: list[dict] = []
    Interpreter(check_program(path, machine=None), FakeMachine(), events=events.append).run()
    return events

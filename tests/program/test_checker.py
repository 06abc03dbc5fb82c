"""The static check and the must-refuse folder: every error as file:line:col: message."""

from __future__ import annotations

from pathlib import Path

import pytest

from fogwind.program.checker import check_program, check_text, standard_library
from tests.program.programs import HERE, diagnostics_of

REFUSE = sorted((HERE / "refuse").glob("*.wind"))
GOLDEN = sorted((HERE / "golden").glob("*.wind"))


@pytest.mark.parametrize("program", REFUSE, ids=lambda p: p.stem)
def test_must_refuse(program: Path, in_programs):
    rel = str(program.relative_to(HERE))
    expected = program.with_suffix(".expected").read_text().splitlines()
    assert expected, "a must-refuse program needs its expected messages"
    assert diagnostics_of(rel) == expected


@pytest.mark.parametrize("program", GOLDEN, ids=lambda p: p.stem)
def test_golden_programs_check_clean(program: Path, in_programs):
    checked = check_program(str(program.relative_to(HERE)), machine=None)  # golden runs: the fake machine
    assert checked.ok, [str(d) for d in checked.diagnostics]
    assert checked.steps


def test_standard_library_is_clean_and_swap_exchanges_the_units():
    lib = standard_library()
    assert {"start", "swap", "finish"} <= set(lib)
    checked = check_text("call swap from=A to=B\n", "s.wind")
    assert checked.ok
    steps = [(s.name, s.params.get("unit"), s.params.get("state") or s.params.get("pose")) for s in checked.steps]
    # the paying unit parks on its ride clamp before the riding unit is fetched
    assert steps.index(("clamp", "A", None)) < steps.index(("couple", "B", None))
    assert steps[-1] == ("tension", "B", "ACTIVE")
    assert ("tension", "A", "RIDE_ACTIVE") in steps
    assert all(s.stack[0].file == "s.wind" for s in checked.steps)


def test_values_reach_si_through_block_arguments():
    checked = check_text("sub w(t, p=0.2 mm)\n    wind turns=$t direction=-1 pitch=$p\nend\ncall w 2.5\n"
                         "call w t=1 p=150 um\n")
    assert checked.ok
    assert [s.params for s in checked.steps] == [
        {"turns": 2.5, "direction": -1, "pitch": pytest.approx(0.0002)},
        {"turns": 1.0, "direction": -1, "pitch": pytest.approx(0.00015)}]


def test_bad_argument_reported_once_at_the_call():
    checked = check_text("call swap from=A to=C\n", "p.wind")
    assert [str(d) for d in checked.diagnostics] == [
        "p.wind:1:21: argument to is C, must be one of A, B (used as position unit at fogwind:lib/swap.wind:25:5)"]
    assert checked.steps == []


def test_errors_come_sorted_and_all_of_them():
    checked = check_text("speed 900 dps\nhome nowhere\nspeed 1 dps\njog_zone 3 deg\n", "m.wind")
    assert [d.pos.line for d in checked.diagnostics] == [1, 2, 4]


def test_expansion_limit_stops_exponential_programs():
    lines = ["sub l0()\n    home\nend\n"]
    for i in range(1, 8):
        lines.append(f"sub l{i}()\n" + f"    call l{i - 1}\n" * 10 + "end\n")
    lines.append("call l7\n")
    checked = check_text("".join(lines), "x.wind")
    assert not checked.ok
    assert any("expands to more than" in d.message for d in checked.diagnostics)

"""The CLI: fogwind check / wind / program, and single mode driven through a pseudo-terminal."""

from __future__ import annotations

import json
import sys

import pexpect
import pytest

from tests.program.programs import HERE
from tests.hang_guard import HANG_GUARD_S

DEMO = """# demo
home
tension A PASSIVE
tension A ACTIVE
layer index=1 unit=A configuration=a direction=+1 turns=3 radius=48 mm s_start=0 m s_end=-0.9 m
pause "look at the layer"
checkpoint "layer 1"
"""


@pytest.fixture
def demo(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "demo.wind").write_text(DEMO)
    return "demo.wind"


def test_check_reports_every_error_and_exits_2(cli, in_programs):
    res = cli("check", "refuse/out_of_range.wind")
    assert res.code == 2
    assert res.err.splitlines() == (HERE / "refuse/out_of_range.expected").read_text().splitlines()
    assert "Traceback" not in res.err
    res = cli("check", "refuse/syntax.wind", "--json")
    data = res.json()
    assert res.code == 2 and data["ok"] is False
    assert [(e["line"], e["col"]) for e in data["errors"]] == [(2, 8), (3, 9)]


def test_check_missing_file(cli, tmp_path):
    res = cli("check", tmp_path / "nope.wind")
    assert res.code == 2 and res.err.strip() == f"{tmp_path / 'nope.wind'}:1:1: file not found"


def test_check_ok_and_dry_run_on_the_recorder(cli, demo):
    res = cli("check", demo, "--backend", "record", "--json")
    assert res.code == 0
    assert res.json() == {"program": demo, "ok": True, "steps": 6, "dry_run": "record", "errors": [],
                          "more_errors": 0}


def test_wind_on_the_recorder_writes_every_event(cli, demo, tmp_path):
    res = cli("wind", demo, "--backend", "record", "--json", "--events", "ev.jsonl")
    assert res.code == 0, res.err
    data = res.json()
    assert data["outcome"] == "completed" and data["completed"] == data["total"] == 6
    assert data["machine_time_s"] == pytest.approx(3 * 4.0)  # 3 turns at 90 dps
    events = [json.loads(x) for x in (tmp_path / "ev.jsonl").read_text().splitlines()]
    assert [e["seq"] for e in events if e["event"] == "command"] == list(range(6))
    assert events[-1]["event"] == "run_end"


def test_wind_run_to_line_unattended_stops(cli, demo):
    res = cli("wind", demo, "--backend", "record", "--json", "--run-to", "5")
    assert res.code == 0 and res.json()["outcome"] == "stopped" and res.json()["stopped_at"] == 3


def test_wind_refuses_bad_programs_before_anything_runs(cli, in_programs, tmp_path):
    events = tmp_path / "ev.jsonl"
    res = cli("wind", "refuse/bad_choice.wind", "--backend", "record", "--events", events)
    assert res.code == 2 and "refuse/bad_choice.wind:1:11: tension: state is ACTIV" in res.err
    assert not events.exists()


def test_bad_options_are_one_line(cli, demo):
    assert cli("wind", demo, "--backend", "hardware").code == 2
    res = cli("wind", demo, "--backend", "record", "--run-to", "x")
    assert res.code == 2 and "--run-to 'x'" in res.err


def _spawn(*args, cwd):
    return pexpect.spawn(sys.executable, ["-m", "fogwind", *args], cwd=str(cwd), encoding="utf-8", timeout=HANG_GUARD_S)


PROMPT = r"\(Enter=[sc]\) > "


def _answer(child, *answers):
    """Wait for each prompt and answer it."""
    for answer in answers:
        child.expect(PROMPT)
        child.sendline(answer)


def _finish(child, summary: str) -> int:
    """Wait for the last line and the end; the exit status."""
    child.expect(summary)
    child.expect(pexpect.EOF)
    child.close()
    return child.exitstatus


def test_single_mode_through_a_terminal(demo, tmp_path):
    child = _spawn("wind", demo, "--backend", "record", "--single", cwd=tmp_path)
    child.expect(r"\[single\] demo.wind:2:1: home")
    child.expect(PROMPT)
    child.sendline("")  # Enter: run this one
    child.expect(r"\[single\] demo.wind:3:1: tension A PASSIVE")
    child.expect(PROMPT)
    child.sendline("?")
    child.expect("r LINE: run to line")
    child.expect(PROMPT)
    child.sendline("r 7")  # run automatically to line 7 ...
    child.expect(r"\[pause: look at the layer\] demo.wind:6:1")  # ... the pause command still asks
    child.expect(PROMPT)
    child.sendline("")
    child.expect(r"\[reached line 7\] demo.wind:7:1: checkpoint")
    _answer(child, "c")
    assert _finish(child, "demo.wind: completed, 6/6 commands") == 0


def test_single_mode_abort_exits_130(demo, tmp_path):
    child = _spawn("wind", demo, "--backend", "record", "--single", cwd=tmp_path)
    _answer(child, "s", "a")
    assert _finish(child, "demo.wind: aborted, 1/6 commands") == 130


def test_ctrl_c_pauses_an_automatic_run(demo, tmp_path):
    child = _spawn("wind", demo, "--backend", "record", cwd=tmp_path)
    child.expect(r"\[pause: look at the layer\]")
    child.expect(PROMPT)
    child.sendintr()  # Ctrl-C: a pause request, handled before the next command
    child.sendline("c")
    child.expect(r"\[paused\] demo.wind:7:1: checkpoint")
    _answer(child, "")  # Enter = continue
    assert _finish(child, "demo.wind: completed, 6/6 commands") == 0

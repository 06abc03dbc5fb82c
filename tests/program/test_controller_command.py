"""``controller UNIT NAME``: a unit's controller set chosen by the program (issue 14).

The static check knows the names; the twin refuses a switch while the unit's loops hold
the fiber (ACTIVE), switches it otherwise with the unit's physical state kept, logs the
switch, and a resumed run goes on with the set the program chose.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from tests.program.conftest import SMALL_SPEC

SHORT = Path(__file__).resolve().parents[1] / "server" / "data" / "short.wind"


@pytest.fixture
def short(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    shutil.copy(SHORT, tmp_path / "short.wind")
    return "short.wind"


def _with(text: str, after: str, line: str) -> str:
    assert after in text
    return text.replace(after, after + line + "\n", 1)


def _events(run: str) -> list[dict]:
    return [json.loads(line) for line in (Path(run) / "events.jsonl").read_text().splitlines()]


def test_check_refuses_an_unknown_set_at_its_line_listing_the_sets(cli, short):
    Path("bad.wind").write_text("speed 90 dps\ncontroller A fogwind_lerning\n")
    bad = cli("check", "bad.wind")
    assert bad.code == 2 and "Traceback" not in bad.err
    assert bad.err.startswith("bad.wind:2:"), bad.err
    for name in ("thesis_pid", "thesis_analog_ff", "fogwind_notch", "fogwind_ff", "fogwind_learning"):
        assert name in bad.err
    Path("good.wind").write_text("controller A fogwind_learning\ncontroller unit=B name=thesis_pid\n")
    assert cli("check", "good.wind", "--no-dry-run").code == 0


def test_the_command_reaches_the_backend_in_its_terms(short):
    from fogwind.program.checker import check_text
    from fogwind.program.interpreter import Interpreter
    from fogwind.program.recorder import RecordingBackend

    rec = RecordingBackend()
    text = "controller A fogwind_learning\ncontroller B thesis_pid\n"
    assert Interpreter(check_text(text, "p.wind", machine=None), rec).run().outcome == "completed"
    assert [c["args"] for c in rec.calls if c["call"] == "set_controller"] == [
        {"unit": "A", "name": "fogwind_learning"}, {"unit": "B", "name": "thesis_pid"}]


def test_a_switch_while_the_unit_is_active_is_refused_naming_the_line(cli, short):
    """After ``call start active=A`` unit A is ACTIVE: the dry run (of ``fogwind check`` and of
    ``fogwind wind``, before anything moves or a run folder exists) refuses the switch at its line."""
    text = _with(Path(short).read_text(), "call start active=A\n", "controller A fogwind_learning")
    Path("late.wind").write_text(text)
    line = text.splitlines().index("controller A fogwind_learning") + 1
    for res in (cli("check", "late.wind"), cli("wind", "late.wind", "--out", "run", "--unattended")):
        assert res.code == 2 and "Traceback" not in res.err and res.err.count("\n") == 1, res.err
        assert res.err.startswith(f"late.wind:{line}:") and "unit A is ACTIVE (its loops hold the fiber)" in res.err
    assert not Path("run").exists()
    early = _with(Path(short).read_text(), "set_tension A 6 g\n", "controller A fogwind_learning")
    Path("early.wind").write_text(early)
    assert cli("check", "early.wind").code == 0


def test_the_twin_switches_a_units_set_keeping_its_tension_and_dancer():
    """Unit B rides clamp 2 braked (OFF): the switch changes its loops' set and nothing of its
    physical state; back in ACTIVE it runs the new set (a notch on the shaft line)."""
    from fogwind.machine.refusals import Refusal
    from fogwind.machine.twin import Twin

    twin = Twin()
    twin.power_on()
    b = twin.units["B"]
    x_before = b.model.x.copy()
    twin.set_controller("B", "fogwind_notch")
    np.testing.assert_array_equal(b.model.x, x_before)
    assert b.controller == "fogwind_notch" and b.unit_model.controller.loop2.notch_hz == pytest.approx(59.62)
    ev = [e for e in twin.sink.events if e["kind"] == "controller"][-1]
    assert ev["unit"] == "B" and ev["old"] == "thesis_pid" and ev["new"] == "fogwind_notch"
    assert ev["tension_g"] == pytest.approx(twin.status()["units"]["B"]["tension_g"])
    with pytest.raises(Refusal, match="unknown unit"):
        twin.set_controller("C", "fogwind_ff")
    with pytest.raises(Refusal, match="no controller set 'nope'"):
        twin.set_controller("A", "nope")
    assert twin.units["A"].controller == "thesis_pid"


def test_the_thesis_analog_feedforward_is_a_set_the_twin_runs():
    """``controller A thesis_analog_ff``: the base loops with the analog circuit's feedforward from
    the theta motor command, the thesis's own (what ``fogwind reproduce control`` compares)."""
    from fogwind.machine.twin import Twin

    twin = Twin()
    twin.power_on()
    base = twin.units["A"].unit_model.controller
    twin.set_controller("A", "thesis_analog_ff")
    analog = twin.units["A"].unit_model.controller
    assert analog.feedforward.source == "theta_command" and base.feedforward.source == "profile"
    assert analog.model_dump(exclude={"feedforward"}) == base.model_dump(exclude={"feedforward"})


def test_a_wind_with_learning_on_both_units_completes_without_defects_or_breaks(cli, tmp_path, monkeypatch):
    """The small quadrupole (ABBA, two swaps) with both units switched to fogwind_learning at
    the program's start: it completes, 0 placement defects, no break; each unit's memory
    was cleared (and logged) at its layer and swap changes."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "small.toml").write_text(SMALL_SPEC.read_text())
    assert cli("program", "small.toml", "--out", "small.wind").code == 0
    text = Path("small.wind").read_text()
    first = next(line for line in text.splitlines() if line.startswith("spool "))
    text = _with(text, first + "\n", "controller A fogwind_learning\ncontroller B fogwind_learning")
    Path("learn.wind").write_text(text)
    res = cli("wind", "learn.wind", "--out", "run", "--json")
    assert res.code == 0, res.err
    out = res.json()
    assert out["outcome"] == "completed" and out["breaks"] == [] and out["faults"] == []
    assert out["coil"]["complete"] and out["coil"]["defects_total"] == 0
    events = _events("run")
    assert [(e["unit"], e["new"]) for e in events if e["kind"] == "controller"] == [
        ("A", "fogwind_learning"), ("B", "fogwind_learning")]
    resets = [e for e in events if e["kind"] == "learning_reset"]
    assert {e["unit"] for e in resets} == {"A", "B"} and all(e["turns"] >= 1 for e in resets)


def test_a_resumed_run_goes_on_with_the_set_the_program_chose(cli, short):
    """Faulted in layer 2 after switching A to fogwind_learning at the start: the resumed run
    (from the layer-1 checkpoint, the controller command behind it) learns on layer 2."""
    text = _with(Path(short).read_text(), "set_tension A 6 g\n", "controller A fogwind_learning")
    Path("learn.wind").write_text(text)
    res = cli("wind", "learn.wind", "--out", "run", "--fault", "fiber_break:A@60", "--unattended")
    assert res.code != 0
    resumed = cli("wind", "--resume", "run", "--json", "--unattended")
    assert resumed.code == 0, resumed.err
    assert resumed.json()["outcome"] == "completed"
    run = Path(resumed.json()["run"]) if resumed.json().get("run") else Path("run")
    events = _events(str(run))
    after = [e for e in events if e["kind"] == "learning_reset" and e["t_s"] > 60.0]
    assert after and after[-1]["unit"] == "A" and after[-1]["reason"].startswith("coil build")
    assert not [e for e in events if e["kind"] == "controller" and e["t_s"] > 60.0]   # no second switch ran


def test_the_coil_spec_names_the_controller_the_compiled_program_switches_to(cli, tmp_path, monkeypatch):
    """``[winding] controller``/``feedforward``: the compiled program switches both units before
    ``call start`` (and checks); an unknown set is refused naming the key."""
    monkeypatch.chdir(tmp_path)
    spec = SMALL_SPEC.read_text().replace("[winding]\n", '[winding]\ncontroller = "fogwind_learning"\nfeedforward = true\n', 1)
    Path("learn.toml").write_text(spec)
    assert cli("program", "learn.toml", "--out", "learn.wind").code == 0
    lines = Path("learn.wind").read_text().splitlines()
    start = lines.index("call start active=A")
    for line in ("controller A fogwind_learning", "controller B fogwind_learning", "feedforward A on", "feedforward B on"):
        assert lines.index(line) < start
    assert cli("check", "learn.wind").code == 0
    plain = cli("program", str(SMALL_SPEC), "--out", "plain.wind")
    assert plain.code == 0
    assert not [line for line in Path("plain.wind").read_text().splitlines() if line.startswith(("controller ", "feedforward "))]
    Path("bad.toml").write_text(spec.replace('"fogwind_learning"', '"fogwind_fast"'))
    bad = cli("program", "bad.toml", "--out", "bad.wind")
    assert bad.code == 2 and bad.err.count("\n") == 1 and "Traceback" not in bad.err
    assert "bad.toml" in bad.err and "winding.controller" in bad.err and "fogwind_learning" in bad.err, bad.err

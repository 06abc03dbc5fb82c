"""``--machine FILE``: the static check, the dry run, the wind and its resume all on that machine.

A machine file written by ``fogwind tension tune`` (or by hand) reaches the twin only this
way; run.json keeps the file's text, so ``--resume`` goes on with the machine the run
started on even if the file changed since.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest

from fogwind.machine.params import default_machine_path

SHORT = Path(__file__).resolve().parents[1] / "server" / "data" / "short.wind"


def _machine(tmp_path: Path, name: str, **replace: tuple[str, str]) -> Path:
    """The shipped machine file with ``key = value`` lines replaced (regex on the line start)."""
    text = default_machine_path().read_text()
    for key, (old, new) in replace.items():
        text, n = re.subn(rf"(?m)^{re.escape(key)} = {re.escape(old)}", f"{key} = {new}", text)
        assert n >= 1, key
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.fixture
def short(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    shutil.copy(SHORT, tmp_path / "short.wind")
    return "short.wind"


def test_the_static_check_uses_the_machine_files_shaft(cli, short, tmp_path):
    """Must-fail: a machine whose shaft accelerates at most 100 deg/s2 refuses the program's
    114 at the command's line, where the shipped machine (480) takes it."""
    slow = _machine(tmp_path, "slow.toml", max_accel_dps2=("480.0", "100.0"))
    assert cli("check", short, "--no-dry-run").code == 0
    res = cli("check", short, "--machine", str(slow), "--no-dry-run")
    assert res.code == 2
    assert res.err.strip().splitlines() == ["short.wind:6:1: accel: 114 deg/s2 is above the main shaft's 100 deg/s2"]


def test_a_bad_machine_file_is_one_line_naming_it(cli, short, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(default_machine_path().read_text().replace("max_speed_dps = 300.0", "max_speed_dps = -3"))
    for argv in (["check", short, "--machine", str(bad)], ["wind", short, "--machine", str(bad), "--out", "r"],
                 ["wind", short, "--machine", "missing.toml", "--out", "r2"]):
        res = cli(*argv)
        assert res.code == 2 and "Traceback" not in res.err, res.err
        assert ("bad.toml: shaft.max_speed_dps" in res.err) or ("missing.toml: file not found" in res.err), res.err
    assert not Path("r").exists() and not Path("r2").exists()
    res = cli("wind", short, "--machine", str(default_machine_path()), "--backend", "record")
    assert res.code == 2 and "--machine" in res.err and "only the twin" in res.err


def test_the_wind_runs_the_machine_file_and_run_json_keeps_it(cli, short, tmp_path):
    """Unit A on the fogwind_ff controller set (machine file ``units.A.controller``) holds a
    tighter tension than the shipped machine's thesis PID on the same wind; run.json keeps
    the file's text."""
    text = default_machine_path().read_text().replace("[units.A]\n", '[units.A]\ncontroller = "fogwind_ff"\n', 1)
    ff = tmp_path / "ff.toml"
    ff.write_text(text)
    plain = cli("wind", short, "--out", "plain", "--json")
    tuned = cli("wind", short, "--machine", str(ff), "--out", "tuned", "--json")
    assert plain.code == 0 and tuned.code == 0, (plain.err, tuned.err)
    meta = json.loads(Path("tuned/run.json").read_text())
    assert meta["parameters"]["machine_file"] == {"path": str(ff), "toml": text}
    assert "machine_file" not in json.loads(Path("plain/run.json").read_text())["parameters"]
    std = {name: [r["avg_std_g"] for r in res.json()["tension_by_layer"]] for name, res in (("plain", plain), ("tuned", tuned))}
    # another machine ran: the averaged std falls from ~0.14 g (thesis PID) to ~0.084 g
    assert max(std["tuned"]) < 0.7 * min(std["plain"]), std


def test_resume_goes_on_with_the_machine_the_run_started_on(cli, short, tmp_path):
    """A run faulted after layer 1 on a machine file that is then deleted: --resume goes on
    from run.json's copy; --machine with --resume is refused."""
    ff = tmp_path / "ff.toml"
    ff.write_text(default_machine_path().read_text().replace("[units.A]\n", '[units.A]\ncontroller = "fogwind_ff"\n', 1))
    res = cli("wind", short, "--machine", str(ff), "--out", "run", "--fault", "fiber_break:A@60", "--unattended")
    assert res.code != 0
    ff.unlink()
    refused = cli("wind", "--resume", "run", "--machine", str(default_machine_path()))
    assert refused.code == 2 and "not with --resume" in refused.err
    resumed = cli("wind", "--resume", "run", "--json", "--unattended")
    assert resumed.code == 0, resumed.err
    assert resumed.json()["outcome"] == "completed"


def test_the_feedforward_command_switches_the_units_feedforward_on(cli, short, tmp_path):
    """``feedforward A on`` in the program: on fogwind_ff (theta-reference feedforward) the
    averaged std falls again (~0.16 -> ~0.09 g on this wind); the call recorder records it."""
    ff = tmp_path / "ff.toml"
    ff.write_text(default_machine_path().read_text().replace("[units.A]\n", '[units.A]\ncontroller = "fogwind_ff"\n', 1))
    text = Path(short).read_text().replace("set_tension A 6 g\n", "set_tension A 6 g\nfeedforward A on\n", 1)
    Path("ff_on.wind").write_text(text)
    off = cli("wind", short, "--machine", str(ff), "--out", "off", "--json")
    on = cli("wind", "ff_on.wind", "--machine", str(ff), "--out", "on", "--json")
    assert off.code == 0 and on.code == 0, (off.err, on.err)
    avg = {k: [r["avg_std_g"] for r in res.json()["tension_by_layer"]] for k, res in (("off", off), ("on", on))}
    assert max(avg["on"]) < 0.85 * min(avg["off"]), avg   # ~0.084 g -> ~0.065 g
    events = [json.loads(line) for line in Path("on/events.jsonl").read_text().splitlines()]
    assert {"kind": "parameter", "unit": "A", "feedforward": True}.items() <= next(
        e for e in events if e.get("kind") == "parameter" and "feedforward" in e).items()
    from fogwind.program.checker import check_text
    from fogwind.program.interpreter import Interpreter
    from fogwind.program.recorder import RecordingBackend

    rec = RecordingBackend()
    assert Interpreter(check_text(text, "ff_on.wind", machine=None), rec).run().outcome == "completed"
    assert {"call": "set_feedforward", "args": {"unit": "A", "on": True}}.items() <= next(
        c for c in rec.calls if c["call"] == "set_feedforward").items()
    bad = cli("check", "bad.wind") if Path("bad.wind").write_text("feedforward A maybe\n") else None
    assert bad.code == 2 and bad.err.startswith("bad.wind:1:"), bad.err

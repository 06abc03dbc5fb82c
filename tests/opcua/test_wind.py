"""The same program wound through the soft PLC (``--backend opcua://``) and directly on the twin:
the same event sequence (states, swaps, layers, refusals) and layer tension statistics within 10 %."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.opcua.conftest import SHORT, SMALL_SPEC

TOLERANCE = 0.10
STAT_KEYS = ("mean_g", "std_g", "avg_std_g")


def _events(run: Path) -> list[dict]:
    return [json.loads(line) for line in (run / "events.jsonl").read_text().splitlines()]


def _sequence(run: Path) -> list[tuple]:
    """What happened, in order, without times: each event's kind and its identifying fields."""
    out = []
    for e in _events(run):
        keys = ("unit", "old", "new", "label", "command", "seq", "outcome", "message", "action", "reason")
        out.append((e["kind"], *(str(e.get(k)) for k in keys if k in e)))
    return out


def _wind_both(cli, tmp_path, plc, program: Path, *extra: str):
    twin = cli("wind", program, "--out", tmp_path / "twin", "--json", "--no-dry-run", "--unattended", *extra)
    hard = cli("wind", program, "--backend", plc.url, "--out", tmp_path / "plc", "--json", "--no-dry-run",
               "--unattended", *extra)
    return twin, hard


def _assert_same_run(twin, hard, tmp_path):
    a, b = twin.json(), hard.json()
    assert (a["outcome"], a["completed"], a["total"]) == (b["outcome"], b["completed"], b["total"])
    assert [e["message"] for e in a["errors"]] == [e["message"] for e in b["errors"]]
    assert _sequence(tmp_path / "twin") == _sequence(tmp_path / "plc")
    rows_a, rows_b = a["tension_by_layer"], b["tension_by_layer"]
    assert [(r["layer"], r["unit"]) for r in rows_a] == [(r["layer"], r["unit"]) for r in rows_b]
    for ra, rb in zip(rows_a, rows_b):
        for key in STAT_KEYS:
            assert abs(rb[key] - ra[key]) <= TOLERANCE * abs(ra[key]), (ra["layer"], key, ra[key], rb[key])
    return a, b


def test_short_program_winds_the_same_through_the_soft_plc(cli, tmp_path, plc):
    twin, hard = _wind_both(cli, tmp_path, plc, SHORT)
    assert twin.code == hard.code == 0, hard.err
    a, b = _assert_same_run(twin, hard, tmp_path)
    assert [r["layer"] for r in b["tension_by_layer"]] == [1, 2]
    assert b["backend"] == plc.url
    meta = json.loads((tmp_path / "plc" / "run.json").read_text())
    assert meta["parameters"]["backend"] == plc.url


@pytest.mark.slow
def test_compiled_quadrupole_winds_the_same_swaps_and_placement(cli, tmp_path, plc):
    """The small quadrupole compiled from its spec: two swaps, the placement's turns, four layers."""
    program = tmp_path / "q.wind"
    assert cli("program", SMALL_SPEC, "--out", program).code == 0
    twin, hard = _wind_both(cli, tmp_path, plc, program)
    assert twin.code == hard.code == 0, hard.err
    a, b = _assert_same_run(twin, hard, tmp_path)
    kinds = [e["kind"] for e in _events(tmp_path / "plc")]
    assert kinds.count("clamp") >= 2 and kinds.count("unclamp") >= 2   # the swaps went through the controller
    assert [r["unit"] for r in b["tension_by_layer"]] == ["A", "B", "B", "A"]
    assert a["coil"]["turns"] == b["coil"]["turns"] > 0


def test_a_refusal_comes_back_with_the_controllers_message(cli, tmp_path, plc):
    """A command the machine refuses (a unit's tension state out of order) is refused through the
    controller with the twin's own message, at the same line, and the run ends the same way."""
    text = SHORT.read_text().replace("layer index=1", "tension unit=B state=RIDE_ACTIVE\nlayer index=1")
    program = tmp_path / "refused.wind"
    program.write_text(text)
    twin, hard = _wind_both(cli, tmp_path, plc, program)
    assert twin.code == hard.code != 0
    a, b = _assert_same_run(twin, hard, tmp_path)
    assert b["outcome"] == "refused" and "RIDE_ACTIVE" in b["errors"][0]["message"]
    assert "refused" in hard.err and "Traceback" not in hard.err

"""The continuous timeline of a resumed run and the layers a run wound, from event streams."""

from __future__ import annotations

import pytest

from fogwind.errors import InputError
from fogwind.program.wound_coil import interrupted_layer, spec_from_program, wound_coil, wound_layers
from fogwind.program.summary import breaks
from fogwind.runlog.timeline import timeline


def _cmd(seq, t, command="dwell", **params):
    return {"t_s": t, "kind": "program.command", "seq": seq, "command": command, "params": params}


def _layer(seq, t, index):
    return _cmd(seq, t, "layer", index=index, unit="A", turns=8)


def _cp(seq, t, label):
    return {"t_s": t, "kind": "program.checkpoint", "seq": seq, "label": label}


FAULTED_AND_RESUMED = [
    _layer(0, 0.0, 1), _cp(1, 10.0, "layer 1"),
    _layer(2, 10.0, 2), {"t_s": 13.0, "kind": "fault", "fault": "fiber_break"},
    {"t_s": 13.0, "kind": "program.fault", "seq": 2},
    {"t_s": 10.0, "kind": "program.resume", "seq": 1, "checkpoint": "layer 1", "previous_outcome": "fault",
     "previous_message": "fiber_break", "abandoned_until_t_s": 13.0},
    _layer(2, 10.0, 2), _cp(3, 20.0, "layer 2"),
    {"t_s": 20.0, "kind": "program.run_end", "outcome": "completed"},
]


def test_timeline_drops_the_abandoned_stretch_and_keeps_the_break():
    events = timeline(FAULTED_AND_RESUMED)
    kinds = [e["kind"] for e in events]
    assert "fault" not in kinds and "program.fault" not in kinds
    assert [e["seq"] for e in events if e["kind"] == "program.command"] == [0, 2]
    assert [e["t_s"] for e in events] == sorted(e["t_s"] for e in events)
    (brk,) = breaks(events)
    assert (brk["checkpoint"], brk["previous_outcome"], brk["abandoned_until_t_s"]) == ("layer 1", "fault", 13.0)


def test_wound_layers_counts_completed_layers_only():
    assert wound_layers(timeline(FAULTED_AND_RESUMED)) == [1, 2]
    assert wound_layers(FAULTED_AND_RESUMED[:5]) == [1]        # the fault struck layer 2
    assert wound_layers(FAULTED_AND_RESUMED[:3]) == [1]        # killed while winding layer 2
    assert wound_layers([_layer(0, 0.0, 1), {"t_s": 1.0, "kind": "program.run_end", "outcome": "completed"}]) == [1]
    assert wound_layers([_layer(0, 0.0, 1), {"t_s": 1.0, "kind": "program.refused", "seq": 0}]) == []


def test_interrupted_layer_is_the_one_a_break_or_the_end_of_the_log_struck():
    assert interrupted_layer(timeline(FAULTED_AND_RESUMED)) is None   # resumed and completed
    assert interrupted_layer(FAULTED_AND_RESUMED) is None             # ... also on the raw log: wound again
    assert interrupted_layer(FAULTED_AND_RESUMED[:5]) == 2            # the fault struck layer 2
    assert interrupted_layer(FAULTED_AND_RESUMED[:3]) == 2            # killed while winding layer 2
    assert interrupted_layer(FAULTED_AND_RESUMED[:2]) is None         # killed between layers
    assert interrupted_layer([_layer(0, 0.0, 1), {"t_s": 1.0, "kind": "program.refused", "seq": 0}]) == 1


def test_wound_coil_without_spec_or_with_a_foreign_program_says_why():
    report = wound_coil(None, FAULTED_AND_RESUMED)
    assert report["defects_total"] is None and "--spec" in report["note"]
    from pathlib import Path

    spec = {"path": "small.toml", "toml": (Path(__file__).parent / "data" / "small_quadrupole.toml").read_text()}
    foreign = [_cmd(0, 0.0, "layer", index=1, unit="B", turns=8)]
    report = wound_coil(spec, foreign)
    assert report["defects_total"] is None and "does not match" in report["note"]


def test_spec_line_of_a_compiled_program(tmp_path):
    (tmp_path / "c.toml").write_text("x")
    prog = tmp_path / "p.wind"
    assert spec_from_program(["# fogwind program", "# coil spec: c.toml", "", "home"], prog) == tmp_path / "c.toml"
    assert spec_from_program(["home", "# coil spec: c.toml"], prog) is None   # only the header counts
    with pytest.raises(InputError, match=r":1: '# coil spec: missing.toml' names a file that is not there"):
        spec_from_program(["# coil spec: missing.toml"], prog)   # not silently dropped

"""Every fault kind reaches the safe state within its bound, is logged, and the machine
can resume from its last checkpoint."""

from __future__ import annotations

import json

import pytest

from fogwind.machine.faults import FAULT_KINDS, parse_fault
from fogwind.machine.refusals import FaultStop, Refusal

CASES = {
    "fiber_break": ("A", "fiber_break"),
    "load_cell_stuck": ("A", "load_cell_stuck"),
    "load_cell_nan": ("A", "load_cell_nan"),
    "load_cell_saturation": ("A", "load_cell_saturation"),
    "dancer_end_stop": ("A", None),        # jammed spool: the dancer is pulled up; tension may trip first
    "detection_lost": ("B", "detection_lost"),
    "axis_drive_fault": ("x", "axis_drive_fault"),
    "emergency_stop": (None, "emergency_stop"),
}


def test_cases_cover_every_kind():
    assert set(CASES) == set(FAULT_KINDS)


@pytest.mark.parametrize("kind", list(CASES))
def test_fault_during_winding_reaches_the_safe_state(ready, params, kind):
    tw = ready
    target, expect = CASES[kind]
    cp = tw.checkpoint("layer 0")
    json.dumps(cp)                                   # a checkpoint is plain data
    t_fault = tw.time_s + 3.0
    tw.inject_fault(kind, at_s=t_fault, target=target)
    with pytest.raises(FaultStop) as exc:
        tw.wind(20, 90, pitch_mm=0.15)
    rep = exc.value.report
    if expect is not None:
        assert rep["kind"] == expect
    else:
        assert rep["kind"] in ("dancer_end_stop", "over_tension")
    assert rep["onset_s"] >= t_fault - 1e-9
    assert rep["within_bound"] and 0 <= rep["time_to_safe_s"] <= rep["bound_s"]
    # the safe state: shaft at rest, every unit OFF with its bias and its brake on
    assert tw.shaft.speed == 0.0
    for u in tw.units.values():
        assert u.state.value == "OFF" and u.settings.brake and u.settings.dancer_bias_N > 0
    kinds = tw.sink.kinds()
    assert kinds[-2:] == ["fault", "safe_state"] and "fault_onset" in kinds
    assert tw.sink.events[-2]["fault"] == rep["kind"]
    # faulted: nothing moves until the fault is cleared
    with pytest.raises(Refusal, match="not cleared"):
        tw.move({"y": 150})
    # the fiber never went over the maximum before the safe state (a break is slack by definition)
    hi = max(r["max_g"] for r in tw.tension_record) if tw.tension_record else 0.0
    assert hi < params.tension.max_tension_g
    # resume: clear, restore the checkpoint, home what lost homing, wind again
    tw.clear_faults()
    tw.restore(cp)
    assert tw.status()["units"]["A"]["state"] == "ACTIVE" and tw.units["B"].clamp == 2
    tw.wind(1, 90)
    assert tw.fault is None


def test_drive_fault_loses_homing_and_estop_disables_every_drive(ready):
    ready.inject_fault("axis_drive_fault", target="y")
    with pytest.raises(FaultStop):
        ready.dwell(0.5)
    assert not ready.axes["y"].homed and ready.axes["y"].faulted
    ready.clear_faults()
    with pytest.raises(Refusal, match="axis y not homed"):
        ready.move({"y": 150})
    ready.inject_fault("emergency_stop")
    with pytest.raises(FaultStop) as exc:
        ready.dwell(0.5)
    assert exc.value.report["time_to_safe_s"] <= exc.value.report["bound_s"]
    assert not any(ax.enabled for ax in ready.axes.axes.values())


def test_fault_during_a_move_stops_the_axes_on_the_path(ready):
    tw = ready
    tw.inject_fault("axis_drive_fault", at_s=tw.time_s + 0.3, target="z")
    with pytest.raises(FaultStop):
        tw.move({"y": 150, "z": 50})
    y = tw.axes["y"].encoder_reading
    assert 0.1178 < y < 0.150                       # stopped part way, on the straight line
    z = tw.axes["z"].encoder_reading
    assert (y - 0.1178) / (0.150 - 0.1178) == pytest.approx(z / 0.050, rel=1e-6)


def test_parse_fault_spec():
    assert parse_fault("fiber_break@12.5") == ("fiber_break", 12.5, None)
    assert parse_fault("axis_drive_fault:y@3") == ("axis_drive_fault", 3.0, "y")
    with pytest.raises(Refusal, match="unknown kind"):
        parse_fault("meteor@1")
    with pytest.raises(Refusal, match="not a number"):
        parse_fault("fiber_break@soon")

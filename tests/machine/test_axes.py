"""Positioning system: trapezoidal moves, limits, homing, encoders."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind.machine.axes import Axis, PositioningSystem, trapezoid
from fogwind.machine.refusals import Refusal


@given(d=st.floats(1e-6, 1.0), v=st.floats(1e-3, 1.0), a=st.floats(1e-2, 10.0))
def test_trapezoid_reaches_distance_within_limits(d, v, a):
    tr = trapezoid(d, v, a)
    t = np.linspace(0.0, tr.t_total, 2001)
    pos = tr.position(t)
    vel = tr.velocity(t)
    assert pos[0] == pytest.approx(0.0, abs=1e-12)
    assert pos[-1] == pytest.approx(d, rel=1e-9, abs=1e-12)
    assert np.all(np.diff(pos) >= -1e-12)            # monotonic, rest to rest
    assert vel.max() <= v * (1 + 1e-9)
    acc = np.diff(vel) / np.diff(t)
    assert np.all(np.abs(acc) <= a * (1 + 1e-6) + 1e-9)
    assert vel[0] == pytest.approx(0.0, abs=1e-12) and vel[-1] == pytest.approx(0.0, abs=1e-9)


def test_triangle_and_trapezoid_durations():
    # triangle: d = a t^2 (two halves), trapezoid: d/v + v/a
    assert trapezoid(0.01, 1.0, 1.0).t_total == pytest.approx(2 * math.sqrt(0.01))
    assert trapezoid(1.0, 0.1, 1.0).t_total == pytest.approx(1.0 / 0.1 + 0.1 / 1.0)


def test_coordinated_move_keeps_each_axis_within_its_limits(params):
    ps = PositioningSystem(params.axes)
    for ax in ps.axes.values():
        ax.home()
    target = {"x": 0.1, "y": -0.05, "a": math.radians(90)}
    prof, deltas = ps.profile(target)
    for n, d in deltas.items():
        if d:
            assert abs(d) * prof.v_peak <= ps[n].max_speed * (1 + 1e-9)
            assert abs(d) * prof.accel <= ps[n].max_accel * (1 + 1e-9)
    # the binding axis is at one of its limits
    assert any(abs(abs(d) * prof.v_peak - ps[n].max_speed) < 1e-9 or abs(abs(d) * prof.accel - ps[n].max_accel) < 1e-9
               for n, d in deltas.items() if d)


def test_homing_lost_on_disable_and_fault(params):
    ax = Axis("y", params.axes["y"])
    assert not ax.ready and "not homed" in ax.not_ready_reason()
    ax.home()
    assert ax.ready
    ax.disable()
    assert not ax.homed and "disabled" in ax.not_ready_reason()
    ax.enable()
    assert not ax.ready and "not homed" in ax.not_ready_reason()
    ax.home()
    ax.fault()
    assert not ax.homed and "drive fault" in ax.not_ready_reason()


def test_linear_encoder_has_no_placement_error_rotary_has_backlash(params):
    lin = Axis("x", params.axes["x"])
    rot = Axis("x", params.axes["x"].model_copy(update={"encoder": "rotary"}))
    b = params.axes["x"].backlash_um * 1e-6
    for ax in (lin, rot):
        ax.home()
        ax.set_commanded(0.010)
        ax.set_commanded(0.005)   # reversal
    assert lin.placement_error == 0.0
    assert rot.encoder_reading == pytest.approx(0.005)
    assert rot.position == pytest.approx(0.005 + 0.5 * b)   # stage lags on the new flank
    assert abs(rot.placement_error) == pytest.approx(0.5 * b)


def test_twin_refuses_motion_before_homing_and_nothing_moves(params, snapshot_of):
    from fogwind.machine.twin import Twin

    frozen = snapshot_of
    tw = Twin(params)
    tw.power_on(previous_cleanup=True)
    before = frozen(tw)
    with pytest.raises(Refusal, match=r"^move y=150: axis y not homed$"):
        tw.move({"y": 150})
    assert frozen(tw) == before
    assert tw.sink.events[-1]["kind"] == "refusal"


def test_travel_limit_refused(ready, snapshot_of):
    frozen = snapshot_of

    before = frozen(ready)
    with pytest.raises(Refusal, match="outside travel"):
        ready.move({"x": 500})
    assert frozen(ready) == before


def test_move_takes_the_profile_time(ready):
    t0 = ready.time_s
    ready.move({"y": 150})
    dy = abs(0.150 - 0.1178)
    ax = ready.axes["y"]
    expected = trapezoid(dy, ax.max_speed, ax.max_accel).t_total
    assert ready.time_s - t0 == pytest.approx(expected, abs=2e-3)
    assert ready.status()["axes"]["y"]["position"] == pytest.approx(150.0)

"""The twin's hold hook (``Twin.safe_point``): a wind held at a safe point and finished later
ends where the same wind run straight through ends; a hook that never holds changes nothing."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fogwind.machine.refusals import WindHeld

from tests.machine.conftest import make_ready

TURNS, SPEED, PITCH = 6.0, 90.0, 0.2


def _hold_after(calls: int):
    """A safe point that holds at its ``calls``-th call, once."""
    seen = {"n": 0}

    def safe_point() -> bool:
        seen["n"] += 1
        return seen["n"] == calls

    return safe_point


def _state(tw) -> tuple[float, float]:
    st = tw.status()
    return tw.shaft.angle, st["axes"]["x"]["position"]


def test_a_held_wind_stops_at_rest_and_finishes_where_a_straight_wind_ends(params):
    straight = make_ready(params)
    straight.wind(TURNS, SPEED, pitch_mm=PITCH)
    end_angle, end_x = _state(straight)

    tw = make_ready(params)
    tw.safe_point = _hold_after(3)
    x0 = tw.status()["axes"]["x"]["position"]
    with pytest.raises(WindHeld) as info:
        tw.wind(TURNS, SPEED, pitch_mm=PITCH)
    held = info.value
    assert 0 < held.turns_wound < TURNS and held.turns_left == pytest.approx(TURNS - held.turns_wound)
    assert tw.status()["shaft"]["speed_dps"] == 0.0 and not tw.shaft.turning
    assert tw.units["A"].state.value == "ACTIVE"            # paused, not stopped: the loop holds tension
    angle, x = _state(tw)
    assert angle / (2 * math.pi) == pytest.approx(held.turns_wound, rel=1e-9)
    assert x - x0 == pytest.approx(PITCH * held.turns_wound, abs=2e-3)   # x stopped with the shaft
    assert held.dx_left_mm == pytest.approx(PITCH * held.turns_left, rel=1e-9)
    assert any(e["kind"] == "wind_held" for e in tw.sink.events)

    tw.wind(held.turns_left, SPEED, pitch_mm=held.dx_left_mm / held.turns_left)
    angle, x = _state(tw)
    assert angle == pytest.approx(end_angle, rel=1e-9)
    assert x == pytest.approx(end_x, abs=2e-3)


def test_a_safe_point_that_never_holds_changes_nothing(params):
    runs = []
    for hook in (None, lambda: False):
        tw = make_ready(params)
        sig = []
        tw.signal_sink = sig.append
        tw.safe_point = hook
        tw.wind(3.0, SPEED, pitch_mm=PITCH)
        runs.append(np.concatenate([s["load_cell_A_g"] for s in sig]))
    assert np.array_equal(runs[0], runs[1])


def test_no_hold_when_the_wind_would_stop_sooner_by_itself():
    from fogwind.machine.twin_stepper import Motion, held_rates

    dt, accel = 1e-3, 2.0
    ramp = np.linspace(1.0, 0.0, 501)[1:]             # braking at 2 rad/s^2 from 1 rad/s
    omega = np.concatenate([np.full(1000, 1.0), ramp])
    late = Motion("wind", hold_accel=accel)
    assert held_rates(omega, 1000, late, dt) is omega and not late.held          # already braking: no change
    early = Motion("wind", hold_accel=accel)
    out = held_rates(omega, 200, early, dt)
    assert early.held and out.shape[0] == 200 + 500 and out[-1] == 0.0      # the same brake, 800 periods sooner
    assert np.all(np.diff(out[200:]) < 0)


def test_other_actions_are_not_held(params):
    tw = make_ready(params)
    tw.safe_point = lambda: True
    tw.dwell(3.0)            # a dwell goes on: only winds hold
    assert tw.time_s > 3.0

"""Property tests over random action sequences: whatever the operator does, the fiber is
never slack and never over the maximum, and a refused action changes nothing."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fogwind import units
from fogwind.machine.refusals import FaultStop, Refusal
from fogwind.machine.tension_states import TensionState

STATES = [s.value for s in TensionState]
unit = st.sampled_from(["A", "B"])
action = st.one_of(
    st.tuples(st.just("state"), unit, st.sampled_from(STATES)),
    st.tuples(st.just("wind"), st.floats(0.2, 3.0), st.floats(20.0, 200.0)),
    st.tuples(st.just("spin"), st.floats(10.0, 200.0)),
    st.tuples(st.just("stop")),
    st.tuples(st.just("dwell"), st.floats(0.0, 2.0)),
    st.tuples(st.just("goto"), st.sampled_from(["active", "dock1", "dock2"])),
    st.tuples(st.sampled_from(["clamp", "unclamp", "couple", "decouple"]), unit),
    st.tuples(st.just("tension"), unit, st.floats(1.0, 20.0)),
    st.tuples(st.just("relays"), st.booleans()),
    st.tuples(st.just("build"), st.floats(0.0, 8.0)),
)


def _do(tw, act):
    kind = act[0]
    if kind == "state":
        tw.set_tension_state(act[1], act[2])
    elif kind == "wind":
        tw.wind(act[1], act[2])
    elif kind == "spin":
        tw.spin(act[1])
    elif kind == "stop":
        tw.stop_shaft()
    elif kind == "dwell":
        tw.dwell(act[1])
    elif kind == "goto":
        tw.goto(act[1])
    elif kind == "tension":
        tw.set_tension(act[1], act[2])
    elif kind == "relays":
        tw.set_ride_relays(act[1])
    elif kind == "build":
        tw.set_coil_build(act[1])
    else:
        getattr(tw, kind)(act[1])


# a script that makes swaps likely: the sequence of a real swap, mixed into random actions
SWAP = [("state", "A", "RIDE"), ("goto", "dock1"), ("clamp", "A"), ("decouple", "A"),
        ("state", "A", "RIDE_PREP"), ("state", "A", "RIDE_ACTIVE"), ("goto", "dock2"), ("couple", "B"),
        ("unclamp", "B"), ("goto", "active"), ("state", "B", "PASSIVE"), ("state", "B", "ACTIVE"),
        ("wind", 1.0, 90.0)]


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(actions=st.lists(action, min_size=1, max_size=10), mix=st.lists(st.booleans(), min_size=13, max_size=13))
def test_fiber_in_band_and_refusals_change_nothing(params, snapshot_of, actions, mix):
    _check_swap_script(params, snapshot_of, actions, mix)


def _check_swap_script(params, snapshot_of, actions, mix):
    """Run SWAP with ``actions`` mixed in (before step i when ``mix[i]``, the rest after);
    every record in band, every refusal leaves the machine untouched."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from conftest import make_ready

    tw = make_ready(params)
    script = []
    it = iter(actions)
    for step, use_random in zip(SWAP, mix):
        if use_random:
            script.extend([a for a in [next(it, None)] if a is not None])
        script.append(step)
    script.extend(it)
    lo, hi = params.tension.min_tension_g, params.tension.max_tension_g
    for act in script:
        before = snapshot_of(tw)
        try:
            _do(tw, act)
        except Refusal:
            assert snapshot_of(tw) == before, act
        except FaultStop as exc:
            rep = exc.report
            assert rep["within_bound"], rep
            assert tw.shaft.speed == 0.0 and all(u.state is TensionState.OFF for u in tw.units.values())
            tw.clear_faults()
        bad = [r for r in tw.tension_record
               if not (lo < r["min_g"] and r["max_g"] < hi and lo < r["segment1_min_g"])]
        assert not bad, (act, bad)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(moves=st.lists(st.fixed_dictionaries({
    "x": st.floats(-150, 150), "y": st.floats(-260, 260), "z": st.floats(-260, 260),
    "a": st.floats(-200, 200)}), min_size=1, max_size=6))
def test_accepted_moves_never_interfere_on_a_5x_finer_path(params, snapshot_of, moves):
    """Independent check of the swept-path interlock: every move the machine executes is
    re-checked at five times the sampling density; refused moves change nothing."""
    import numpy as np

    from fogwind.machine.geometry import obb_overlap
    from fogwind.machine.twin import Twin

    tw = Twin(params, tension_model="equilibrium")
    tw.power_on(previous_cleanup=True)
    tw.home()
    for mv in moves:
        start = tw.axes.pose()
        before = snapshot_of(tw)
        try:
            tw.move(mv)
        except Refusal:
            assert snapshot_of(tw) == before
            continue
        end = tw.axes.pose()
        parts = tw.geometry.carried_parts()
        obstacles = tw.obstacles()
        from fogwind.machine.interlocks import n_samples

        for s in np.linspace(0.0, 1.0, 5 * n_samples(start, end)):
            pose = {k: start[k] + (end[k] - start[k]) * s for k in start}
            world = tw.shape.boxes(pose, with_unit=tw.carried_unit() is not None)
            assert not any(obb_overlap(p, o) for p in world for o in obstacles), (mv, s)
        assert len(world) == len(parts)


def test_lowering_set_tension_while_winding_fast_is_refused(params, snapshot_of):
    """Found by the property test above: a 6 -> 4 g set-point step while winding at 71 dps
    rang the spool-side segment down to 0.4 g; the machine refuses a set-tension change
    while the active unit pays out on a turning shaft, and nothing changes."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from conftest import make_ready

    tw = make_ready(params)
    tw.spin(71.0)
    active = tw.active_unit()
    before = snapshot_of(tw)
    with pytest.raises(Refusal, match="shaft is turning and unit"):
        tw.set_tension(active, 4.0)
    assert snapshot_of(tw) == before
    tw.stop_shaft()
    tw.set_tension(active, 4.0)  # at rest the same value is fine


def test_found_example_a_set_point_step_before_the_wind_keeps_segment1_taut(params, snapshot_of):
    """Found by the property test (unseeded): B made ACTIVE at 11 g, set to 5 g at rest,
    then a 1-turn wind at 90 dps: the set-point step slackened the spool-side segment to
    0.0 g. The machine now ramps an ACTIVE unit's set point (and lets it settle)."""
    actions = [("stop",), ("spin", 10.0), ("state", "A", "OFF"), ("state", "A", "OFF"), ("spin", 10.0),
               ("tension", "B", 11.0), ("tension", "B", 5.0)]
    _check_swap_script(params, snapshot_of, actions, [False] * 6 + [True] * 7)


@pytest.mark.parametrize("high_g, low_g", [(11.0, 5.0), (20.0, 4.0)])
def test_lowering_set_tension_at_rest_is_ramped_and_keeps_segment1_taut(params, high_g, low_g):
    """A downward set-point step at rest made loop 1 overrun the spool (11 -> 5 g: spool-side
    segment 0.0 g within 0.1 s; 20 -> 4 g: dancer end stop). Ramped, the segment stays
    taut, the ramp takes machine time, and a wind right after stays in band."""
    import sys
    from pathlib import Path

    from fogwind.machine import twin_units as twin_mod

    sys.path.insert(0, str(Path(__file__).parent))
    from conftest import make_ready

    tw = make_ready(params)
    unit = tw.active_unit()
    tw.set_tension(unit, high_g)
    tw.dwell(2.0)
    t0, n0 = tw.time_s, len(tw.tension_record)
    tw.set_tension(unit, low_g)
    took_s = tw.time_s - t0
    tw.wind(1.0, 40.0)
    recs = [r for r in tw.tension_record[n0:] if r["unit"] == unit]
    lo = params.tension.min_tension_g
    assert recs and min(r["segment1_min_g"] for r in recs) > lo
    assert min(r["min_g"] for r in recs) > lo
    assert tw.units[unit].settings.tension_set_N == pytest.approx(units.gf_to_n(low_g))
    ramp_s = (high_g - low_g) / twin_mod.SET_POINT_RATE_G_PER_S + twin_mod.SET_POINT_SETTLE_S
    assert took_s == pytest.approx(ramp_s, abs=2e-3)

"""The six tension-control states (thesis 3.4): transitions, behaviour, tension band."""

from __future__ import annotations

import itertools

import pytest

from fogwind import units
from fogwind.machine.refusals import Refusal, TensionStateError
from fogwind.tension.unit_model import load_unit_model

PROBE_POSITION_M = load_unit_model().plant.probe_position
from fogwind.machine.tension_states import ALLOWED, TensionState, check_transition, parse_state

S = TensionState
ILLEGAL = [(a, b) for a, b in itertools.product(S, S) if a != b and b not in ALLOWED[a]]


def test_every_state_can_reach_off_and_the_table_is_the_thesis_order():
    assert all(S.OFF in ALLOWED[s] for s in S if s != S.OFF)
    assert ALLOWED[S.OFF] == {S.PASSIVE}
    assert S.RIDE_ACTIVE in ALLOWED[S.RIDE_PREP] and S.RIDE_ACTIVE not in ALLOWED[S.RIDE]
    assert len(ILLEGAL) == 36 - 6 - sum(len(v) for v in ALLOWED.values())


@pytest.mark.parametrize("old,new", ILLEGAL, ids=[f"{a.value}->{b.value}" for a, b in ILLEGAL])
def test_illegal_transition_is_an_error_naming_both_states(old, new):
    with pytest.raises(TensionStateError) as exc:
        check_transition("A", old, new)
    msg = str(exc.value)
    assert msg.startswith(f"tension A {new.value}: transition {old.value} -> {new.value} is not allowed")


def test_parse_state_spellings():
    assert parse_state("ride prep") is S.RIDE_PREP
    assert parse_state("Ride-Active") is S.RIDE_ACTIVE
    with pytest.raises(TensionStateError, match="unknown state"):
        parse_state("SPIN")


def test_illegal_transition_on_the_twin_moves_nothing(ready, snapshot_of):
    before = snapshot_of(ready)
    with pytest.raises(TensionStateError, match="ACTIVE -> RIDE_ACTIVE is not allowed"):
        ready.set_tension_state("A", "RIDE_ACTIVE")
    assert snapshot_of(ready) == before


def _band_ok(tw, params):
    lo, hi = params.tension.min_tension_g, params.tension.max_tension_g
    bad = [r for r in tw.tension_record if not lo < r["min_g"] <= r["max_g"] < hi]
    return bad


def _goto_ride_side(tw):
    """B (on clamp 2) coupled and brought to RIDE, then released: ready for RIDE_PREP."""
    from fogwind.machine.sequences import park

    park(tw, "A", 1, ride_active=False)
    tw.goto("dock2")
    tw.couple("B")
    tw.set_tension_state("B", "PASSIVE")
    tw.set_tension_state("B", "RIDE")
    tw.decouple("B")


# every allowed transition, each in a context where the machine permits it
SCENARIOS = {
    "OFF->PASSIVE->OFF": ("A", ["OFF", "PASSIVE", "OFF"], None),
    "ACTIVE->PASSIVE->RIDE->PASSIVE": ("A", ["PASSIVE", "RIDE", "PASSIVE"], None),
    "ACTIVE->OFF": ("A", ["OFF"], None),
    "ACTIVE->PASSIVE->ACTIVE": ("A", ["PASSIVE", "ACTIVE"], None),
    "ACTIVE->RIDE->OFF": ("A", ["RIDE", "OFF"], None),
    "RIDE->RIDE_PREP->RIDE_ACTIVE->RIDE": ("B", ["RIDE_PREP", "RIDE_ACTIVE", "RIDE"], _goto_ride_side),
    "RIDE_PREP->RIDE, RIDE_PREP->OFF": ("B", ["RIDE_PREP", "RIDE", "RIDE_PREP", "OFF"], _goto_ride_side),
    "RIDE_ACTIVE->OFF": ("B", ["RIDE_PREP", "RIDE_ACTIVE", "OFF"], _goto_ride_side),
}


@pytest.mark.parametrize("name", list(SCENARIOS))
def test_allowed_transitions_keep_tension_in_band(ready, params, name):
    unit, path, setup = SCENARIOS[name]
    if setup:
        setup(ready)
    ready.tension_record.clear()
    for state in path:
        ready.set_tension_state(unit, state)
        assert ready.units[unit].state.value == state
        ev = ready.sink.events[-1]
        assert ev["kind"] == "tension_state" and ev["unit"] == unit and ev["new"] == state
    assert _band_ok(ready, params) == []


def test_every_allowed_transition_is_exercised():
    seen = set()
    start = {"A": "ACTIVE", "B": "RIDE"}
    for unit, path, setup in SCENARIOS.values():
        cur = start[unit]
        for s in path:
            seen.add((cur, s))
            cur = s
    allowed = {(a.value, b.value) for a in S for b in ALLOWED[a]}
    assert allowed <= seen


def test_state_behaviour_matches_thesis(ready, params):
    tw = ready
    a = tw.units["A"]
    # ACTIVE: both loops on, dancer near horizontal, tension at the set point
    assert a.settings.loop1 and a.settings.loop2 and not a.settings.brake
    tw.dwell(1.0)
    assert abs(a.model.dancer_m()) < 2e-3
    assert units.n_to_gf(a.model.tension_N()) == pytest.approx(params.tension.set_tension_g, abs=0.8)
    # PASSIVE: brake released, supply spool pulls back, dancer up against the spring probe
    tw.set_tension_state("A", "PASSIVE")
    assert not a.settings.brake and a.settings.supply_bias_Nm < 0 and not a.settings.loop1
    assert a.model.dancer_m() <= PROBE_POSITION_M + 1e-4
    # RIDE: pulled up against the probe with the 20 g spring tension, then the brake
    tw.set_tension_state("A", "RIDE")
    assert a.settings.brake
    assert units.n_to_gf(a.model.tension_N()) == pytest.approx(a.cal.ride_spring_tension_g, abs=1.5)
    assert a.model.dancer_m() <= PROBE_POSITION_M + 1e-4
    # OFF: brake on, the dancer motor keeps a small bias (never disabled)
    tw.set_tension_state("A", "OFF")
    assert a.settings.brake and a.settings.dancer_bias_N >= units.gf_to_n(a.cal.off_dancer_bias_g)
    assert units.n_to_gf(a.model.tension_N()) > params.tension.min_tension_g


def test_ride_prep_lowers_dancer_and_ride_active_holds_open_loop(ready, params):
    _goto_ride_side(ready)
    b = ready.units["B"]
    ready.set_tension_state("B", "RIDE_PREP")
    # off the spring probe, near horizontal (coulomb friction holds it within a few mm)
    assert b.settings.brake and abs(b.model.dancer_m()) < 4e-3 and b.model.dancer_m() > PROBE_POSITION_M + 2e-3
    ready.set_tension_state("B", "RIDE_ACTIVE")
    assert b.settings.brake and not b.settings.loop2 and b.settings.dancer_bias_N > 0
    t = units.n_to_gf(b.model.tension_N())
    assert params.tension.min_tension_g < t < params.tension.max_tension_g


@pytest.mark.parametrize("state,reason", [
    ("RIDE_PREP", "not clamped on a ride clamp"),
])
def test_ride_side_states_need_the_clamp(ready, snapshot_of, state, reason):
    ready.set_tension_state("A", "RIDE")
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match=reason):
        ready.set_tension_state("A", state)
    assert snapshot_of(ready) == before


def test_active_needs_the_payout_position(ready, snapshot_of):
    _goto_ride_side(ready)
    ready.set_tension_state("B", "OFF")
    ready.set_tension_state("B", "PASSIVE")
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match="not on the positioning system in the payout position"):
        ready.set_tension_state("B", "ACTIVE")
    assert snapshot_of(ready) == before

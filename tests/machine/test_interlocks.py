"""Interlocks: swept-path interference and every refusal; a refusal moves nothing."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fogwind.machine.geometry import Box, aligned, obb_overlap, rot_x
from fogwind.machine.interlocks import check_path, n_samples
from fogwind.machine.refusals import Refusal


def test_touching_boxes_do_not_interfere_overlapping_ones_do():
    a = aligned("a", (0, 0, 0), (1, 1, 1))
    assert not obb_overlap(a, aligned("b", (1, 0, 0), (2, 1, 1)))        # face contact
    assert obb_overlap(a, aligned("c", (0.99, 0, 0), (2, 1, 1)))
    # a box rotated 45 deg about x near the corner of a: separated only on an edge axis
    r = Box("r", np.array([0.5, 1.0 + 0.5 * math.sqrt(2) + 0.01, 1.0]), rot_x(math.pi / 4), np.array([0.5, 0.5, 0.5]))
    assert not obb_overlap(a, r)
    r2 = Box("r2", np.array([0.5, 1.3, 1.3]), rot_x(math.pi / 4), np.array([0.5, 0.5, 0.5]))
    assert obb_overlap(a, r2)


def test_path_sampling_is_fine_enough():
    start = {"x": 0.0, "y": 0.0, "z": 0.0, "a": 0.0, "b": 0.0}
    end = dict(start, x=0.1, a=math.radians(10))
    n = n_samples(start, end)
    assert 0.1 / (n - 1) <= 1e-3 and math.radians(10) / (n - 1) <= math.radians(0.25)


def test_a_move_through_the_spool_is_refused_though_both_ends_are_clear(ready, snapshot_of):
    tw = ready
    parts = tw.geometry.carried_parts()
    start = tw.axes.pose()
    end = dict(start, y=-start["y"] - 0.05, a=0.0)    # the far side, facing away: clear
    assert check_path(end, end, parts, tw.obstacles()) is None
    assert check_path(start, start, parts, tw.obstacles()) is None
    before = snapshot_of(tw)
    with pytest.raises(Refusal) as exc:
        tw.move({"y": end["y"] * 1e3})
    msg = str(exc.value)
    assert msg.startswith("move y=") and "interference: guide wheel would hit coil" in msg
    assert snapshot_of(tw) == before


def test_a_move_into_the_riding_unit_is_refused(ready, snapshot_of):
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match="guide wheel would hit flange 2 at 15% of the path"):
        ready.move({"x": 130})
    assert snapshot_of(ready) == before
    ready.move({"y": 150})      # above the flanges
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match="would hit .*riding unit B"):
        ready.move({"x": 130})
    assert snapshot_of(ready) == before


def test_swept_volume_of_the_turning_shaft(ready, snapshot_of):
    tw = ready
    tw.move({"y": 150, "z": -100})
    tw.move({"x": 130})             # shaft at rest: clear of riding unit B's box
    tw.move({"x": 0})
    tw.spin(60)
    before = snapshot_of(tw)
    with pytest.raises(Refusal, match=r"would hit riding unit B \(turning\)"):
        tw.move({"x": 130})         # the same move crosses B's swept cylinder
    assert snapshot_of(tw) == before
    tw.stop_shaft()


def _at_dock1(tw):
    tw.set_tension_state("A", "RIDE")
    tw.goto("dock1")


def test_clamping_an_undetected_unit_is_refused(ready, snapshot_of):
    _at_dock1(ready)
    ready.wiring.jumper_ok["A"] = False      # the jumper does not short the input
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match=r"^clamp A: unit A not detected at clamp 1 \(detection input open\)$"):
        ready.clamp("A")
    assert snapshot_of(ready) == before and not ready.clamps[1].closed


def test_coupling_an_undetected_unit_is_refused(ready, snapshot_of, park):
    park(ready, "A", 1, ride_active=False)
    ready.goto("dock2")
    ready.wiring.jumper_ok["B"] = False
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match="^couple B: unit B not detected at clamp 2$"):
        ready.couple("B")
    assert snapshot_of(ready) == before


def test_clamping_away_from_a_dock_is_refused(ready, snapshot_of):
    ready.set_tension_state("A", "RIDE")
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match="not at a clamp's docking pose"):
        ready.clamp("A")
    assert snapshot_of(ready) == before


@pytest.mark.parametrize("action", ["clamp", "unclamp", "couple", "decouple_then_couple"])
def test_swapping_while_the_shaft_turns_is_refused(ready, snapshot_of, action):
    tw = ready
    tw.spin(30)
    before = snapshot_of(tw)
    with pytest.raises(Refusal, match="the main shaft is turning|the shaft is winding|rides on the turning shaft"):
        if action == "clamp":
            tw.clamp("A")
        elif action == "unclamp":
            tw.unclamp("B")
        elif action == "couple":
            tw.couple("B")
        else:
            tw.set_tension_state("A", "RIDE")
    assert snapshot_of(tw) == before


def test_winding_without_the_active_unit_in_active_is_refused(ready, snapshot_of):
    ready.set_tension_state("A", "PASSIVE")
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match=r"^wind 2 turns at 90 dps: active unit A is in PASSIVE, not ACTIVE$"):
        ready.wind(2, 90)
    assert snapshot_of(ready) == before


def test_decouple_before_ride_and_unclamp_without_coupler_are_refused(ready, snapshot_of):
    tw = ready
    _at_dock1(tw)
    tw.clamp("A")
    tw.set_tension_state("A", "PASSIVE")
    before = snapshot_of(tw)
    with pytest.raises(Refusal, match="set RIDE before the payout clamp lets go"):
        tw.decouple("A")
    assert snapshot_of(tw) == before
    with pytest.raises(Refusal, match="coupled and clamped"):
        tw.move({"y": 200})
    assert snapshot_of(tw) == before
    with pytest.raises(Refusal, match=r"^unclamp B: unit B is not coupled to the positioning system \(it would fall\)$"):
        tw.unclamp("B")
    assert snapshot_of(tw) == before


def test_clamping_height_grows_with_the_coil_and_must_reach_the_pcb(ready, snapshot_of, params):
    tw = ready
    tw.set_coil_build(2.0)
    assert tw.dock_pose(1)["y"] == pytest.approx((params.shaft.hub_radius_mm + 2.0 + params.ride_clamp.dock_offset_mm
                                                  + params.supply_unit.depth_mm) * 1e-3)
    tw.set_tension_state("A", "RIDE")
    tw.move({"y": 200})
    tw.set_coil_build(50.0)          # the unit would clamp above the PCB's copper lines
    tw.goto("dock1")
    before = snapshot_of(tw)
    with pytest.raises(Refusal, match=r"clamping height 67.8 mm outside the PCB contact range \[15, 65\] mm"):
        tw.clamp("A")
    assert snapshot_of(tw) == before


def test_every_refusal_is_logged_as_an_event(ready):
    with pytest.raises(Refusal):
        ready.wind(0, 90)
    ev = ready.sink.events[-1]
    assert ev["kind"] == "refusal" and ev["action"].startswith("wind 0 turns") and "turns must be" in ev["reason"]


def test_too_fast_for_the_dancer_pulley_drag_is_refused(params, snapshot_of):
    """Segment 1 (spool -> dancer) loses B_rd F_p / r_d^2 to the pulley drag: with a drag of
    2e-4 N m s on the pulley's rotation (the thesis's figure read as rotational; injected
    into the twin) the limit at 6 g on the 12.8 mm hub is 141.6 dps (steady spool side 1.5 g
    above slack). The thesis model's drag leaves only the shaft's own 300 dps."""
    from fogwind.machine import sequences
    from fogwind.machine.twin import Twin
    from fogwind.tension.unit_model import load_unit_model

    ready = Twin(params, unit_model=load_unit_model(overrides={"plant": {"B_rd": 2e-4}}))
    sequences.prepare(ready)
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match=r"spool-side fiber would be left with .* on the 12.8 mm coil radius\), under its "
                                      r"2 g floor; at 6 g wind at most 141.6 dps$"):
        ready.wind(1, 250)
    assert snapshot_of(ready) == before
    ready.set_tension("A", 10.0)      # more tension, more headroom
    ready.wind(0.5, 250, accel_dps2=200.0)
    assert min(r["segment1_min_g"] for r in ready.tension_record if r["action"].startswith("wind")) > 0.5

"""The product spool on the shaft: the coil's own hub radius reaches the fiber speed, the
wind limits (pulley drag, the loops' acceleration) and every radius-dependent interlock;
the machine file's spool is only the default."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind import units
from fogwind.machine import sequences
from fogwind.machine import wind_limits as pd
from fogwind.machine.refusals import Refusal
from fogwind.machine.twin import Twin
from fogwind.tension.unit_model import load_unit_model
from tests.machine.conftest import make_ready

EXAMPLE_HUB_MM = 47.5      # examples/strategic_quadrupole.toml: inner_diameter_mm = 95
EXAMPLE_FLANGE_MM = 5.5


def _spy_fiber_speed(tw, unit="A"):
    """Record the fiber speed [m/s] the twin hands ``unit``'s tension model, with the shaft rates."""
    seen: list[tuple[np.ndarray, np.ndarray]] = []
    real = tw.stepper.fiber_speed

    def spy(name, omega):
        out = real(name, omega)
        if name == unit:
            seen.append((np.array(omega), np.array(out)))
        return out

    tw.stepper.fiber_speed = spy
    return seen


def _mounted(params, model="equilibrium", unit_model=None):
    tw = Twin(params, tension_model=model, unit_model=unit_model)
    sequences.prepare(tw)
    tw.goto("home")  # the spool is mounted before the coupler comes near it
    tw.load_spool(EXAMPLE_HUB_MM, EXAMPLE_FLANGE_MM)
    tw.goto("active")
    return tw


MODEL = load_unit_model()
#: the rotational reading of the thesis's pulley drag (what fogwind ran before): 2e-4 N m s
DRAG_MODEL = load_unit_model(overrides={"plant": {"B_rd": 2e-4}})
#: the thesis model with its dancer-position loop (loop 1) ten times weaker: the loops, not the
#: shaft, then set the acceleration limit
WEAK_LOOP1_MODEL = load_unit_model(overrides={"controller": {"loop1": {
    "kp": 0.1 * MODEL.controller.loop1.kp, "ki": 0.1 * MODEL.controller.loop1.ki,
    "kd": 0.1 * MODEL.controller.loop1.kd}}})


def _quiet(model):
    """``model`` without the machine's measured disturbances: the shaft turns exactly at its
    speed profile (no unbalance wobble of the theta axis)."""
    return model.without_disturbances()


def test_limit_formula_and_values(params):
    """F_max = (T - T_floor) r_d^2 / B_rd; at it the spool side keeps exactly its floor. With
    the thesis plant as its printed matrix places the drag, no winder reaches it."""
    plant = MODEL.plant
    t = params.tension
    floor = pd.spool_side_floor_g(t)
    assert floor == pytest.approx(t.min_tension_g + t.spool_side_margin_g) == pytest.approx(2.0)
    f_max = pd.max_fiber_speed(MODEL, 6.0, t)
    assert f_max == pytest.approx(units.gf_to_n(4.0) * plant.r_d**2 / plant.B_rd)
    assert f_max > 100.0                                                     # m/s
    assert 6.0 - pd.drag_g(MODEL, f_max) == pytest.approx(floor)
    assert pd.drag_g(MODEL, units.dps_to_rads(90.0) * 0.052) < 0.01          # 90 dps, the example's outer layer
    assert pd.max_wind_speed_dps(MODEL, 0.052, 6.0, t) > params.shaft.max_speed_dps
    assert pd.max_fiber_speed(MODEL, 1.0, t) == 0.0                          # below the floor
    # the rotational reading gave the old 31.6 mm/s (38.2 dps on the example mandrel)
    assert units.m_to_mm(pd.max_fiber_speed(DRAG_MODEL, 6.0, t)) == pytest.approx(31.6, abs=0.05)
    assert pd.max_wind_speed_dps(DRAG_MODEL, 0.0475, 6.0, t) == pytest.approx(38.2, abs=0.1)


@settings(max_examples=60, deadline=None)
@given(radius_mm=st.floats(5.0, 200.0), tension_g=st.floats(2.5, 20.0), frac=st.floats(0.0, 2.0))
def test_limit_separates_held_from_slack_speeds(params, radius_mm, tension_g, frac):
    """Below the limit the steady spool side keeps its floor, above it it does not."""
    t = params.tension
    v_max = pd.max_wind_speed_dps(DRAG_MODEL, units.mm_to_m(radius_mm), tension_g, t)
    v = frac * v_max
    left = tension_g - pd.drag_g(DRAG_MODEL, units.mm_to_m(radius_mm) * units.dps_to_rads(v))
    floor = pd.spool_side_floor_g(t)
    if frac <= 0.999:
        assert left > floor
    elif frac >= 1.001:
        assert left < floor
    # a larger coil lowers the limit in proportion: the fiber speed is the same
    assert pd.max_wind_speed_dps(DRAG_MODEL, units.mm_to_m(2 * radius_mm), tension_g, t) == pytest.approx(v_max / 2)


def test_machine_default_spool_without_a_coil(params):
    tw = make_ready(params, "equilibrium")
    assert tw.shaft.hub_radius == pytest.approx(units.mm_to_m(params.shaft.hub_radius_mm))
    seen = _spy_fiber_speed(tw)
    tw.wind(0.5, 90)
    omega, fiber = np.concatenate([s[0] for s in seen]), np.concatenate([s[1] for s in seen])
    assert omega.max() > 0 and np.allclose(fiber, omega * units.mm_to_m(params.shaft.hub_radius_mm))


def test_mounted_spool_sets_the_fiber_speed_and_the_geometry(params):
    tw = _mounted(params, unit_model=_quiet(MODEL))
    hub = units.mm_to_m(EXAMPLE_HUB_MM)
    assert tw.status()["shaft"]["hub_radius_mm"] == pytest.approx(EXAMPLE_HUB_MM)
    assert tw.shaft.flange_radius == pytest.approx(units.mm_to_m(EXAMPLE_HUB_MM + EXAMPLE_FLANGE_MM))
    # unit B (loaded on clamp 2) re-seated at the new coil's clamping height; poses follow the radius
    dock = units.mm_to_m(params.ride_clamp.dock_offset_mm)
    depth = units.mm_to_m(params.supply_unit.depth_mm)
    assert tw.clamps[2].height == pytest.approx(hub + dock)
    assert tw.dock_pose(2)["y"] == pytest.approx(hub + dock + depth)
    assert tw.active_pose()["y"] == pytest.approx(hub + units.mm_to_m(params.supply_unit.active_gap_mm) + depth)
    coil = next(o for o in tw.obstacles() if o.name == "coil")
    assert coil.half[1] == pytest.approx(hub)
    tw.shaft.speed = 1.0   # the swept volume of the riding unit B at its new height
    try:
        swept = next(o for o in tw.obstacles() if o.name.startswith("riding unit B"))
    finally:
        tw.shaft.speed = 0.0
    assert swept.half[1] == pytest.approx(hub + dock + depth)
    # fiber speed = omega (hub + build), at the build of a later layer too
    seen = _spy_fiber_speed(tw)
    for build_mm in (0.0, 2.0):
        tw.set_coil_build(build_mm)
        seen.clear()
        tw.wind(0.3, 35)
        omega, fiber = np.concatenate([s[0] for s in seen]), np.concatenate([s[1] for s in seen])
        assert omega.max() == pytest.approx(units.dps_to_rads(35))
        assert np.allclose(fiber, omega * (hub + units.mm_to_m(build_mm)))


def test_speed_limit_enforced_at_the_coils_radius(params, snapshot_of):
    """The thesis model winds the example coil at 90 dps; a twin given the rotational drag
    reading (injected, nothing patched) refuses it with the drag's limit."""
    tw = _mounted(params)
    tw.wind(0.2, 90.0)                       # the thesis's speed on the 47.5 mm coil: accepted
    tw = _mounted(params, unit_model=DRAG_MODEL)
    v_max = pd.max_wind_speed_dps(DRAG_MODEL, units.mm_to_m(EXAMPLE_HUB_MM), 6.0, params.tension)
    before = snapshot_of(tw)
    with pytest.raises(Refusal, match=r"^wind 1 turns at 90 dps: the spool-side fiber would be left with -3\.4 g "
                                      r"\(dancer-pulley drag at 75 mm/s on the 47\.5 mm coil radius\), under its "
                                      r"2 g floor; at 6 g wind at most 38\.1 dps$"):
        tw.wind(1, 90)
    with pytest.raises(Refusal, match="wind at most 38.1 dps"):
        tw.spin(v_max + 0.2)
    assert snapshot_of(tw) == before
    # under the limit: accepted, at the acceleration the loops hold there (the drag leaves
    # less margin for the start ramp the nearer the speed is to the limit: at 0.8 v_max the
    # commissioned loops hold none)
    tw.wind(0.2, 0.7 * v_max)


@pytest.mark.parametrize("hub_mm", [EXAMPLE_HUB_MM, 52.0])   # the example's inner and outer layers
def test_kernel_holds_the_spool_side_at_the_thesis_speed(params, hub_mm):
    """The full tension model at the coil's radius at the thesis's 90 dps with its 60 dps
    slow zone, at the model's acceleration limit, two layers back to back (the restart
    from the first one's stop is the hard case): the spool-side segment stays off slack."""
    tw = make_ready(params, "kernel")
    tw.goto("home")
    tw.load_spool(hub_mm, EXAMPLE_FLANGE_MM)
    tw.goto("active")
    for pitch in (0.165, -0.165):
        tw.wind(2.5, 90.0, pitch_mm=pitch, slow_zone=(0.0, 25.0, 60.0))
    rec = [r for r in tw.tension_record if r["action"].startswith("wind") and r["unit"] == "A"]
    assert len(rec) == 2 and min(r["segment1_min_g"] for r in rec) > params.tension.min_tension_g, rec


def test_acceleration_limit_is_the_one_the_loops_hold(params, snapshot_of):
    """alpha_max = min(shaft limit, a_f,max / r), a_f,max found on the model's own closed loop:
    at it the start-stop test profile keeps the spool side at its floor and the dancer clear
    of the probe and the lower stop; 10 % above it one of them is crossed. The thesis loops
    hold the shaft's own limit; with loop 1 ten times weaker the loops set it, a wind without
    an acceleration uses it and a faster one is refused."""
    t = params.tension
    v = units.dps_to_rads(90.0) * 0.052
    shaft_limit = params.shaft.max_accel_dps2
    assert pd.max_fiber_accel(MODEL, 6.0, v, t) >= pd.ACCEL_SEARCH_M_S2[1]
    assert pd.max_shaft_accel_dps2(MODEL, 0.052, 90.0, 6.0, t, shaft_limit) == shaft_limit
    weak = WEAK_LOOP1_MODEL
    a = pd.max_fiber_accel(weak, 6.0, v, t)
    assert pd.ACCEL_SEARCH_M_S2[0] < a < units.deg_to_rad(shaft_limit) * 0.052
    plant = weak.plant
    floor = pd.spool_side_floor_g(t)
    quiet = _quiet(weak)

    def holds(acc):
        t1, lo, hi = pd.start_stop_extremes(quiet, 6.0, v, acc)
        return t1 >= floor and lo >= plant.probe_position + pd.DANCER_MARGIN_M and hi <= plant.travel_max - pd.DANCER_MARGIN_M

    assert holds(a)
    assert not holds(1.1 * a)
    limit = pd.max_shaft_accel_dps2(weak, 0.052, 90.0, 6.0, t, shaft_limit)
    assert limit == pytest.approx(units.rads_to_dps(a / 0.052))
    tw = _mounted(params, unit_model=quiet)
    before = snapshot_of(tw)
    expected = pd.max_shaft_accel_dps2(weak, units.mm_to_m(EXAMPLE_HUB_MM), 90.0, 6.0, t, shaft_limit)
    assert expected < shaft_limit
    with pytest.raises(Refusal, match=r"the tension loops hold at 90 dps; at most"):
        tw.wind(1, 90, 1.2 * expected)
    assert snapshot_of(tw) == before
    seen = _spy_fiber_speed(tw)
    tw.wind(0.5, 90)
    omega = np.concatenate([s[0] for s in seen])
    alpha = np.diff(omega[:50]).max() / tw.dt    # the start ramp (the last sample closes the angle exactly)
    assert alpha == pytest.approx(units.deg_to_rad(expected), rel=1e-6)


def test_spool_refusals_leave_everything(params, snapshot_of):
    tw = make_ready(params, "equilibrium")
    tw.goto("home")
    before = snapshot_of(tw)
    with pytest.raises(Refusal, match=r"unit B on clamp 2: clamping height 75\.0 mm outside the PCB contact range"):
        tw.load_spool(70.0, 5.0)
    with pytest.raises(Refusal, match="must be numbers > 0"):
        tw.load_spool(-1.0, 5.0)
    assert snapshot_of(tw) == before
    tw.goto("active")
    with pytest.raises(Refusal, match="interference"):   # the guide wheel would be inside the new coil
        tw.load_spool(40.0, 5.0)
    tw.goto("home")
    tw.set_coil_build(1.0)
    with pytest.raises(Refusal, match="the mounted spool carries 1.00 mm of fiber"):
        tw.load_spool(EXAMPLE_HUB_MM, EXAMPLE_FLANGE_MM)
    assert tw.shaft.hub_radius == pytest.approx(units.mm_to_m(params.shaft.hub_radius_mm))


def test_checkpoint_keeps_the_spool(params):
    tw = _mounted(params)
    tw.set_coil_build(1.5)
    snap = tw.checkpoint("x")
    fresh = make_ready(params, "equilibrium")
    fresh.restore(snap)
    assert fresh.shaft.hub_radius == pytest.approx(units.mm_to_m(EXAMPLE_HUB_MM))
    assert fresh.shaft.coil_radius == pytest.approx(units.mm_to_m(EXAMPLE_HUB_MM + 1.5))
    fresh.load_spool(EXAMPLE_HUB_MM, EXAMPLE_FLANGE_MM)   # the spool on the shaft: no change, no refusal

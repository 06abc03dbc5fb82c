"""Main shaft speed profiles and the ride clamps' lead screw."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind import units
from fogwind.machine.ride_clamp import RideClamp
from fogwind.machine.shaft import Shaft

DT = 1e-3


@settings(max_examples=40, deadline=None)
@given(turns=st.floats(0.05, 5.0), speed=st.floats(20.0, 300.0), accel=st.floats(100.0, 480.0),
       start=st.floats(0.0, 360.0))
def test_wind_profile_covers_the_angle_within_limits(params, turns, speed, accel, start):
    sh = Shaft(params.shaft)
    sh.angle = math.radians(start)
    w = sh.speed_profile(2 * math.pi * turns, units.dps_to_rads(speed), units.dps_to_rads(accel), DT)
    assert np.sum(w) * DT == pytest.approx(2 * math.pi * turns, rel=1e-9, abs=1e-9)
    assert w.max() <= units.dps_to_rads(speed) * (1 + 1e-9)
    a = np.diff(np.concatenate([[0.0], w])) / DT
    assert np.all(np.abs(a[:-1]) <= units.dps_to_rads(accel) * (1 + 1e-6))
    assert w.min() >= 0.0


def test_slow_zone_is_crossed_at_the_slow_speed(params):
    sh = Shaft(params.shaft)
    zone = (units.deg_to_rad(150.0), units.deg_to_rad(180.0), units.dps_to_rads(30.0))
    w = sh.speed_profile(2 * math.pi * 3, units.dps_to_rads(90.0), units.dps_to_rads(480.0), DT, zone)
    theta = (np.cumsum(w) * DT - w * DT) % (2 * math.pi)        # angle at the start of each step
    in_zone = (theta >= zone[0]) & (theta < zone[1])
    assert in_zone.any()
    assert w[in_zone].max() <= units.dps_to_rads(30.0) * (1 + 1e-6)
    assert w.max() == pytest.approx(units.dps_to_rads(90.0))
    assert np.sum(w) * DT == pytest.approx(6 * math.pi)


def test_coil_radius_grows_with_the_build(params):
    sh = Shaft(params.shaft)
    sh.coil_build = 0.004
    assert sh.coil_radius == pytest.approx(units.mm_to_m(params.shaft.hub_radius_mm) + 0.004)


def test_ride_clamp_lead_screw_timing_and_height(params):
    c = RideClamp(1, params.ride_clamp)
    rc = params.ride_clamp
    assert c.stroke_time_s == pytest.approx(rc.stroke_mm / (rc.lead_pitch_mm * rc.motor_speed_rpm / 60.0))
    assert c.close("A", 0.0128) == c.stroke_time_s
    assert c.closed and c.unit == "A" and c.height == pytest.approx(0.0128 + rc.dock_offset_mm * 1e-3)
    assert c.height_reason(0.0128) is None and "outside the PCB" in c.height_reason(0.065)
    c.open()
    assert not c.closed and c.unit is None

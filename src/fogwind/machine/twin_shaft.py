"""The twin's main-shaft actions: wind, spin, stop, dwell, the product spool and the coil build.

Each action validates its arguments, checks its interlocks (:mod:`fogwind.machine.twin_checks`;
a refusal leaves everything untouched), plans the shaft's rates (and the x traverse) and
runs them on the stepper. Speeds are in dps, accelerations in dps^2 and lengths in mm at
this interface, SI inside; the shaft turns in the winding sense (positive).
"""

from __future__ import annotations

import math

import numpy as np

from fogwind import units
from fogwind.machine import twin_checks as check
from fogwind.machine.interlocks import check_path
from fogwind.machine.refusals import WindHeld
from fogwind.machine.twin_geometry import TwinGeometry
from fogwind.machine.twin_motion import MotionActions
from fogwind.machine.twin_state import TwinState, n_periods
from fogwind.machine.twin_stepper import Motion, Stepper


class ShaftActions:
    """The main shaft's actions on the machine in ``state`` (``motion``: the positioning
    actions, for a layer's move to its first turn)."""

    def __init__(self, state: TwinState, geometry: TwinGeometry, stepper: Stepper, motion: MotionActions):
        self.st, self.geo, self.stepper, self.motion = state, geometry, stepper, motion

    def _winding_accel(self, action: str, accel_dps2: float | None, speed_dps: float) -> float:
        """The shaft acceleration [dps^2] of a wind or spin at ``speed_dps``: the limit at the
        coil radius (:func:`~fogwind.machine.twin_checks.accel_limit_dps2`) when none is
        given; a given one above it is refused."""
        limit = check.accel_limit_dps2(self.st, speed_dps)
        if accel_dps2 is None:
            return limit
        self.st.check(action, check.accel(self.st, accel_dps2, speed_dps, limit))
        return accel_dps2

    def _layer_traverse(self, action: str, turns: float, pitch: float, first_x: float) -> tuple[float, float, float]:
        """The guide wheel's traverse for turns centred at ``first_x + k pitch`` (k = 0 ..
        turns - 1) [m]: ``(wheel start, wheel end, lead)``. Where the wheel cannot come
        next to a flange (:meth:`~fogwind.machine.twin_geometry.TwinGeometry.wheel_reach`) it
        stops at its reach and the fiber's free span (``active_gap`` long) bridges the
        ``lead`` to the turn against the flange. Refuses turns outside the flanges and a
        wheel that does not fit between them."""
        st, geo = self.st, self.geo
        last_x = first_x + pitch * (turns - 1)
        st.check(action, check.turns_within_flanges(st, first_x, last_x))
        pose = geo.layer_start_pose(first_x)
        reach = geo.wheel_reach(pose)
        if reach is None:
            return first_x, last_x, 0.0
        lo, hi = reach
        if lo > hi:
            st.refuse(action, geo.wheel_fit_reason(st.shaft.flange_radius - geo.wheel_tip_radius(pose)))
        w0, w1 = min(max(first_x, lo), hi), min(max(last_x, lo), hi)
        return w0, w1, max(abs(first_x - w0), abs(last_x - w1))

    def wind(self, turns: float, speed_dps: float, accel_dps2: float | None = None, pitch_mm: float = 0.0,
             slow_zone: tuple[float, float, float] | None = None, first_turn_x_mm: float | None = None) -> None:
        """Wind ``turns`` (rest to rest) at ``speed_dps``; x traverses ``pitch_mm`` per turn
        (:meth:`fogwind.machine.twin.Twin.wind`); raises WindHeld when held at a safe point."""
        st = self.st
        action = f"wind {turns:g} turns at {speed_dps:g} dps"
        # validate
        if not (math.isfinite(turns) and turns > 0):
            st.refuse(action, "turns must be a number > 0")
        st.check(action, check.shaft_speed(st, speed_dps))
        if st.shaft.turning:
            st.refuse(action, "the shaft is spinning (stop_shaft first)")
        # check the units, the speed, the acceleration
        st.check(action, check.winding(st, self.geo))
        st.check(action, check.pulley_drag(st, speed_dps))   # the speed first: above it no acceleration holds
        accel_dps2 = self._winding_accel(action, accel_dps2, speed_dps)
        # plan the traverse (and the move to a layer's first turn)
        x_ax = st.axes["x"]
        start, lead, to_start = st.axes.pose(), 0.0, None
        if first_turn_x_mm is None:
            dx = units.mm_to_m(pitch_mm) * turns
        else:
            w0, w1, lead = self._layer_traverse(action, turns, units.mm_to_m(pitch_mm), units.mm_to_m(first_turn_x_mm))
            goal = self.geo.layer_start_pose(w0)
            to_start = self.motion.plan_move(action, start, {n: goal[n] for n in ("x", "y")})
            if to_start is not None:
                start = to_start[1]
            dx = w1 - w0
        if dx != 0.0:
            st.check(action, check.x_traverse(st, start["x"], dx, pitch_mm, speed_dps))
        zone = None
        if slow_zone is not None:
            st.check(action, check.slow_zone(slow_zone, speed_dps))
            z0, z1, vs = slow_zone
            zone = (units.deg_to_rad(z0), units.deg_to_rad(z1), units.dps_to_rads(vs))
        st.check(action, check.ride_break_detection(st, speed_dps))
        end = dict(start, x=start["x"] + dx)
        st.shaft.speed = units.dps_to_rads(speed_dps)  # check against the turning shaft's swept volumes
        try:
            st.check(action, check.path_clear(st, self.geo, start, end))
        finally:
            st.shaft.speed = 0.0
        # run
        if to_start is not None:
            self.motion.execute_move(action, *to_start)
        omega = st.shaft.speed_profile(2 * math.pi * turns, units.dps_to_rads(speed_dps),
                                       units.dps_to_rads(accel_dps2), st.dt, zone)
        x_per_rad = dx / (2 * math.pi * turns)
        motion, theta0 = Motion("wind", start, {"x": dx}, None, x_per_rad, units.dps_to_rads(accel_dps2)), st.shaft.angle
        self.stepper.advance(omega, label=action, motion=motion)
        if motion.held:
            swept = st.shaft.angle - theta0
            x_ax.set_commanded(start["x"] + x_per_rad * swept)
            st.shaft.speed = 0.0
            done = swept / (2 * math.pi)
            st.emit("wind_held", turns=float(turns), turns_wound=done, x_mm=units.m_to_mm(start["x"] + x_per_rad * swept))
            raise WindHeld(action, done, turns - done, units.m_to_mm(x_per_rad * (2 * math.pi * turns - swept)))
        x_ax.set_commanded(end["x"])
        st.shaft.speed = 0.0
        st.emit("wind", turns=float(turns), speed_dps=float(speed_dps), pitch_mm=float(pitch_mm),
                theta_deg=units.rad_to_deg(st.shaft.angle),
                x_placement_error_um=units.m_to_um(x_ax.placement_error),
                x_start_mm=units.m_to_mm(start["x"]), x_end_mm=units.m_to_mm(end["x"]),
                lead_mm=units.m_to_mm(lead),
                fleet_angle_deg=units.rad_to_deg(math.atan2(lead, st.active_gap)))

    def spin(self, speed_dps: float, accel_dps2: float | None = None) -> None:
        """Ramp the shaft to a steady ``speed_dps`` and leave it turning."""
        st = self.st
        action = f"spin {speed_dps:g} dps"
        st.check(action, check.shaft_speed(st, speed_dps))
        st.check(action, check.winding(st, self.geo))
        st.check(action, check.pulley_drag(st, speed_dps))   # the speed first: above it no acceleration holds
        accel = units.dps_to_rads(self._winding_accel(action, accel_dps2, speed_dps))
        st.check(action, check.ride_break_detection(st, speed_dps))
        w1 = units.dps_to_rads(speed_dps)
        n = n_periods(abs(w1 - st.shaft.speed) / accel, st.dt)
        omega = np.linspace(st.shaft.speed, w1, n + 1)[1:]
        self.stepper.advance(omega, label=action)
        st.shaft.speed = w1
        st.emit("spin", speed_dps=float(speed_dps))

    def stop_shaft(self) -> None:
        """Decelerate the shaft to rest at its maximum deceleration."""
        st = self.st
        if not st.shaft.turning:
            return
        self.stepper.advance(self.stepper.stop_profile(st.shaft.speed), label="stop shaft")
        st.shaft.speed = 0.0
        st.emit("shaft_stopped", theta_deg=units.rad_to_deg(st.shaft.angle))

    def load_spool(self, hub_radius_mm: float, flange_height_mm: float | None = None,
                   width_mm: float | None = None) -> None:
        """Mount the product spool (:meth:`fogwind.machine.twin.Twin.load_spool`) [mm]."""
        st, geo = self.st, self.geo
        sh = st.shaft
        default_flange = st.p.shaft.flange_radius_mm - st.p.shaft.hub_radius_mm
        flange_mm = default_flange if flange_height_mm is None else flange_height_mm
        width = 2.0 * st.p.shaft.spool_half_width_mm if width_mm is None else width_mm
        action = f"spool hub {hub_radius_mm:g} mm flange {flange_mm:g} mm width {width:g} mm"
        if not all(math.isfinite(v) and v > 0 for v in (hub_radius_mm, flange_mm, width)):
            st.refuse(action, "hub radius, flange height and width must be numbers > 0")
        hub, flange = units.mm_to_m(hub_radius_mm), units.mm_to_m(hub_radius_mm + flange_mm)
        half_width = 0.5 * units.mm_to_m(width)
        if all(abs(new - old) < check.MOVE_RESOLUTION for new, old in
               ((hub, sh.hub_radius), (flange, sh.flange_radius), (half_width, sh.half_width))):
            return
        st.check(action, check.spool_mount(st, hub))
        before = sh.spool()
        sh.mount(hub, flange, half_width)
        reason = geo.wheel_fit_reason(flange - hub - st.active_gap)   # in the payout pose on the bare hub
        if reason:
            sh.mount(before["hub_radius"], before["flange_radius"], before["half_width"])
            st.refuse(action, reason)
        pose = st.axes.true_pose()
        hit = check_path(pose, pose, geo.carried_parts(), geo.obstacles())
        if hit is not None:
            sh.mount(before["hub_radius"], before["flange_radius"], before["half_width"])
            st.refuse(action, f"interference: {hit.describe()}")
        for c in st.clamps.values():
            if c.closed:
                c.reseat(sh.coil_radius)
        st.reset_learning("spool")
        st.emit("spool", hub_radius_mm=float(hub_radius_mm), flange_radius_mm=units.m_to_mm(flange),
                half_width_mm=units.m_to_mm(sh.half_width), width_mm=float(width))

    def set_coil_build(self, build_mm: float) -> None:
        """Radial thickness of the fiber wound so far [mm] (the interpreter knows the layers)."""
        st = self.st
        if not (math.isfinite(build_mm) and build_mm >= 0):
            st.refuse(f"coil build {build_mm:g} mm", "must be a number >= 0")
        if st.shaft.turning:
            st.refuse(f"coil build {build_mm:g} mm", "the main shaft is turning (the build changes between layers)")
        build = units.mm_to_m(build_mm)
        if build != st.shaft.coil_build:
            st.reset_learning("coil build (a new layer: its radius and fiber path)")
        st.shaft.coil_build = build
        st.emit("coil_build", build_mm=float(build_mm))

    def dwell(self, seconds: float) -> None:
        """Let ``seconds`` pass (the shaft keeps its speed if spinning)."""
        if not (math.isfinite(seconds) and seconds >= 0):
            self.st.refuse(f"dwell {seconds:g} s", "must be a number of seconds >= 0")
        self.stepper.advance(self.stepper.shaft_hold(seconds), label=f"dwell {seconds:g} s")

"""The twin's interlocks as pure checks: each returns why an action may not run, or None.

Every function reads a :class:`~fogwind.machine.twin_state.TwinState` (and its
:class:`~fogwind.machine.twin_geometry.TwinGeometry`) and changes nothing; the first
reason found is the refusal's message (the actions of :mod:`fogwind.machine.twin_actions`
refuse with it before anything moves). Arguments are in the units their names carry
(``_g`` gram-force, ``_dps`` deg/s, ``_dps2`` deg/s^2; poses and ``x`` SI, m and rad).
"""

from __future__ import annotations

import math
from typing import Mapping

from fogwind import units
from fogwind.machine import faults as fl
from fogwind.machine import wind_limits
from fogwind.machine.interlocks import check_path
from fogwind.machine.params import GAIN_KEYS
from fogwind.machine.ride import residual_amplitude_g
from fogwind.machine.supply_unit import SupplyUnit
from fogwind.machine.tension_states import BRAKED, RIDE_SIDE, TensionState
from fogwind.machine.twin_geometry import TwinGeometry
from fogwind.machine.twin_state import TwinState

S = TensionState
MOVE_RESOLUTION = 1e-9  # [m or rad]: smaller commanded changes are no move (encoder resolution)


def ready(st: TwinState) -> str | None:
    """The machine is initialised and no fault is pending clearance."""
    if not st.powered:
        return "machine not initialised (power_on first)"
    if st.fault is not None:
        return f"fault {st.fault['kind']} not cleared"
    return None


def shaft_at_rest(st: TwinState, why: str) -> str | None:
    """The main shaft is at rest (``why``: what turning would do, for the message)."""
    return f"the main shaft is turning ({why})" if st.shaft.turning else None


def known_axes(st: TwinState, names) -> str | None:
    """Every name in ``names`` is an axis."""
    for n in names:
        if n not in st.axes.axes:
            return f"unknown axis {n!r} (x, y, z, a, b)"
    return None


def not_coupled_and_clamped(st: TwinState) -> str | None:
    """No unit is held by the coupler and a ride clamp at once."""
    for n, u in st.units.items():
        if u.coupled and u.clamp is not None:
            return f"unit {n} is coupled and clamped on clamp {u.clamp} (decouple or unclamp first)"
    return None


def path_clear(st: TwinState, geo: TwinGeometry, start: Mapping[str, float], end: Mapping[str, float]) -> str | None:
    """The carried parts hit nothing on the straight joint-space path ``start`` -> ``end`` (SI)."""
    hit = check_path(start, end, geo.carried_parts(), geo.obstacles())
    return None if hit is None else f"interference: {hit.describe()}"


def home(st: TwinState, names) -> str | None:
    """Homing ``names``: initialised, no e-stop, known axes, no unit coupled and clamped."""
    if not st.powered:
        return "machine not initialised (power_on first)"
    if st.estop:
        return "emergency stop active (clear faults first)"
    return known_axes(st, names) or not_coupled_and_clamped(st)


def move_targets(st: TwinState, targets: Mapping[str, float]) -> str | None:
    """A move's targets (user units) name known axes and are finite."""
    for n, v in targets.items():
        if n not in st.axes.axes:
            return f"unknown axis {n!r} (x, y, z, a, b)"
        if not math.isfinite(float(v)):
            return f"axis {n} target is not a finite number"
    return None


def moving_axes(st: TwinState, goal: Mapping[str, float], moving) -> str | None:
    """Each moving axis is ready (homed, enabled, no fault) and its target within travel."""
    for n in moving:
        reason = st.axes[n].not_ready_reason() or st.axes[n].check_target(goal[n])
        if reason:
            return reason
    return None


# ---------------------------------------------------------------- tension states and set points
def state_change(st: TwinState, geo: TwinGeometry, name: str, u: SupplyUnit, new: TensionState) -> str | None:
    """What ``new`` needs of unit ``name`` beyond the allowed transition (thesis 3.4)."""
    releases_brake = new in (S.PASSIVE, S.ACTIVE, S.RIDE, S.RIDE_PREP)
    if st.shaft.turning:
        if name == st.active_unit() and u.state == S.ACTIVE:
            return f"the shaft is winding and unit {name} pays out (stop the shaft first)"
        if releases_brake and u.clamp is not None:
            return f"unit {name} rides on the turning shaft; {new.value} releases its brake"
    if new == S.ACTIVE and not (u.coupled and u.clamp is None):
        return f"unit {name} is not on the positioning system in the payout position"
    if new == S.RIDE and u.state in (S.ACTIVE, S.PASSIVE) and not u.coupled:
        return f"unit {name} is not held by the payout coupler (RIDE is set before it lets go)"
    if new in RIDE_SIDE or (new == S.RIDE and u.state in RIDE_SIDE and not u.coupled):
        if u.clamp is None:
            return f"unit {name} is not clamped on a ride clamp"
        if not geo.detected(u.clamp):
            return f"unit {name} not detected at clamp {u.clamp}"
        ch = st.channel_of(name)
        if ch != name:
            return (f"unit {name} is on channel {ch}: wrong load-cell compensation and gains "
                    f"(switch the ride relays)")
    return None


def tension_value(st: TwinState, tension_g: float) -> str | None:
    """A set or ride tension [g] within the machine file's range."""
    t = st.p.tension
    if not (math.isfinite(tension_g) and t.set_tension_min_g <= tension_g <= t.set_tension_max_g):
        return f"tension must lie in [{t.set_tension_min_g:g}, {t.set_tension_max_g:g}] g"
    return None


def set_point_change(st: TwinState, unit: str, u: SupplyUnit, tension_g: float) -> str | None:
    """A paying unit's set tension changes only at rest: a step while winding rings through the
    spool-side segment (a 6 -> 4 g step at 71 dps dipped it to 0.4 g)."""
    if st.shaft.turning and st.active_unit() == unit and tension_g != u.set_tension_g:
        return f"the shaft is turning and unit {unit} pays out (stop_shaft first, then set the tension)"
    return None


def controller_switch(u: SupplyUnit) -> str | None:
    """A unit's controller set changes only while its loops are off (not ACTIVE): the new set's
    filters, notch and integrators would start from nothing with the fiber under load, and a
    learning memory learned on the old loops would be wrong on the new ones."""
    if u.settings.loop1 or u.settings.loop2:
        return (f"unit {u.name} is {u.state.value} (its loops hold the fiber); set another state first "
                f"(or switch before `tension {u.name} ACTIVE`)")
    return None


def gains(st: TwinState, unit: str, values: Mapping[str, float]) -> str | None:
    """Known gain names (``loop1_kp`` ... ``loop2_kd``), each finite and >= 0."""
    for k, v in values.items():
        if k not in GAIN_KEYS:   # (the unit's own gains() are only those its machine file sets)
            return f"unknown gain {k!r} ({', '.join(GAIN_KEYS)})"
        if not (math.isfinite(v) and v >= 0):
            return f"gain {k} must be a finite number >= 0"
    return None


# ---------------------------------------------------------------- clamps, coupling, wiring
def swap_step(st: TwinState) -> str | None:
    """What clamp, unclamp and couple need first: machine ready, shaft at rest."""
    return ready(st) or ("the main shaft is turning (swaps only at rest)" if st.shaft.turning else None)


def clamp(st: TwinState, geo: TwinGeometry, unit: str, u: SupplyUnit, here: int | None) -> str | None:
    """Closing the ride clamp ``here`` (the one the coupler is docked at) on the carried ``unit``."""
    if u.clamp is not None:
        return f"unit {unit} is already clamped on clamp {u.clamp}"
    if not u.coupled:
        return f"unit {unit} is not on the positioning system"
    if here is None:
        return f"unit {unit} is not at a clamp's docking pose (goto dock1 or dock2)"
    if st.clamps[here].closed:
        return f"clamp {here} already holds unit {st.clamps[here].unit}"
    if not geo.detected(here):
        return f"unit {unit} not detected at clamp {here} (detection input open)"
    return st.clamps[here].height_reason(st.shaft.coil_radius) or None


def unclamp(unit: str, u: SupplyUnit) -> str | None:
    """Opening ``unit``'s ride clamp: the coupler holds it, and it is not on the ride side."""
    if u.clamp is None:
        return f"unit {unit} is not clamped"
    if not u.coupled:
        return f"unit {unit} is not coupled to the positioning system (it would fall)"
    if u.state in RIDE_SIDE:
        return f"unit {unit} is in {u.state.value}; set RIDE first (active ride needs the slip ring)"
    return None


def couple(st: TwinState, geo: TwinGeometry, unit: str, u: SupplyUnit) -> str | None:
    """Coupling a clamped, detected ``unit`` with the coupler at its clamp's docking pose."""
    if u.coupled:
        return f"unit {unit} is already coupled"
    if st.carried_unit() is not None:
        return f"the positioning system already carries unit {st.carried_unit()}"
    if u.clamp is None:
        return f"unit {unit} is not in a ride clamp"
    if not geo.detected(u.clamp):
        return f"unit {unit} not detected at clamp {u.clamp}"
    if not st.at_pose(geo.dock_pose(u.clamp)):
        return f"the coupler is not at clamp {u.clamp}'s docking pose (goto dock{u.clamp})"
    return None


def decouple(geo: TwinGeometry, unit: str, u: SupplyUnit) -> str | None:
    """Letting a coupled, clamped, detected, braked ``unit`` go."""
    if not u.coupled:
        return f"unit {unit} is not coupled"
    if u.clamp is None:
        return f"unit {unit} is not clamped (it would fall)"
    if not geo.detected(u.clamp):
        return f"unit {unit} not detected at clamp {u.clamp}"
    if u.state not in BRAKED:
        return f"unit {unit} is in {u.state.value}; set RIDE before the payout clamp lets go"
    return None


def drive(st: TwinState, axis: str, enabled: bool) -> str | None:
    """A drive change: a known axis; x stays enabled while it traverses a wind."""
    if axis not in st.axes.axes:
        return f"unknown axis {axis!r} (x, y, z, a, b)"
    if not enabled and st.shaft.turning and axis == "x" and st.active_unit() is not None:
        return "the x axis traverses while the shaft winds (stop the shaft first)"
    return None


def relays(st: TwinState) -> str | None:
    """Switching the ride relays: ready, at rest, no unit on the ride side of its channel."""
    reason = ready(st) or shaft_at_rest(st, "the units' control channels would switch mid-wind")
    if reason:
        return reason
    for n, u in st.units.items():
        if u.state in RIDE_SIDE:
            return f"unit {n} is in {u.state.value} on its channel (set RIDE first)"
    return None


def ride_calibration(st: TwinState, unit: str, u: SupplyUnit) -> str | None:
    """The open-loop ride calibration: ready, at rest, the unit in RIDE_PREP."""
    reason = ready(st) or shaft_at_rest(st, "the calibration needs the unit stationary")
    if reason:
        return reason
    if u.state != S.RIDE_PREP:
        return f"unit {unit} is in {u.state.value}; the calibration starts from RIDE_PREP"
    return None


# ---------------------------------------------------------------- winding
def winding(st: TwinState, geo: TwinGeometry) -> str | None:
    """Everything winding (or spinning) needs of the units: one ACTIVE paying unit, every unit
    on its own channel, riding units braked and detected."""
    reason = ready(st)
    if reason:
        return reason
    active = st.active_unit()
    if active is None:
        return "no supply unit on the positioning system pays out"
    ua = st.units[active]
    if ua.state != S.ACTIVE:
        return f"active unit {active} is in {ua.state.value}, not ACTIVE"
    for n, u in st.units.items():
        if u.coupled and u.clamp is not None:
            return f"unit {n} is coupled and clamped (the shaft would tear it)"
        ch = st.channel_of(n)
        if ch != n:
            return f"unit {n} is on channel {ch}: wrong load-cell compensation and gains"
    for n in st.riding_units():
        u = st.units[n]
        if u.state not in BRAKED:
            return f"riding unit {n} is in {u.state.value} (its brake must hold)"
        if not geo.detected(u.clamp):
            return f"riding unit {n} not detected at clamp {u.clamp}"
    return None


def shaft_speed(st: TwinState, speed_dps: float) -> str | None:
    """A wind or spin speed [dps] within the shaft's limit."""
    if not (0 < speed_dps <= st.p.shaft.max_speed_dps):
        return f"speed must lie in (0, {st.p.shaft.max_speed_dps:g}] dps"
    return None


def pulley_drag(st: TwinState, speed_dps: float) -> str | None:
    """A speed [dps] at which the dancer pulley's drag (``B_rd F_p / r_d^2``, see
    :mod:`fogwind.machine.wind_limits`) would leave the spool-side segment under its floor
    (``min_tension_g + spool_side_margin_g``) at the coil's radius."""
    set_g = st.units[st.active_unit()].set_tension_g
    r = st.shaft.coil_radius
    f_p = r * units.dps_to_rads(speed_dps)
    t1 = set_g - wind_limits.drag_g(st.unit_model, f_p)
    floor = wind_limits.spool_side_floor_g(st.p.tension)
    if t1 < floor:
        v_max = wind_limits.max_wind_speed_dps(st.unit_model, r, set_g, st.p.tension)
        return (f"the spool-side fiber would be left with {t1:.1f} g (dancer-pulley drag at "
                f"{units.m_to_mm(f_p):.0f} mm/s on the {units.m_to_mm(r):.1f} mm coil radius), "
                f"under its {floor:g} g floor; at {set_g:g} g wind at most "
                f"{math.floor(v_max * 10) / 10:g} dps")
    return None


def ride_break_detection(st: TwinState, speed_dps: float) -> str | None:
    """A speed [dps] at which a riding unit's break could go unseen: its tension under the
    collapse test's floor ``T_c(w)`` (:func:`~fogwind.machine.faults.ride_break_floor_g`; the
    slack test is blind there, the residual exceeds the slack level). The tension is what
    the unit holds now (on a real machine: its reading averaged at rest)."""
    fp, ride = st.p.faults, st.p.ride_load_cell
    sample_s = st.dt * st.decim
    for n in st.riding_units():
        u = st.units[n]
        hold = units.n_to_gf(u.model.tension_N())
        need = fl.ride_break_floor_g(speed_dps, ride, fp, sample_s)
        if hold < need:
            v = fl.ride_break_max_speed_dps(hold, st.p.shaft.max_speed_dps, ride, fp, sample_s)
            r = float(residual_amplitude_g(speed_dps, ride))
            slower = f"turn the shaft at most {math.floor(v * 10) / 10:g} dps" if v > 0 else "do not turn the shaft"
            return (f"riding unit {n} holds {hold:.2f} g ({u.state.value}); at {speed_dps:g} dps "
                    f"its load-cell residual (+-{r:.2f} g) hides a break from the slack test and "
                    f"the collapse test needs at least {need:.2f} g; {slower}, or ride it in "
                    f"RIDE_ACTIVE at a higher ride tension")
    return None


def accel_limit_dps2(st: TwinState, speed_dps: float) -> float:
    """The most shaft acceleration [dps^2] the tension loops hold at the coil radius at
    ``speed_dps`` (:func:`~fogwind.machine.wind_limits.max_shaft_accel_dps2`)."""
    active = st.active_unit()
    set_g = st.units[active].set_tension_g if active else st.p.tension.set_tension_g
    return wind_limits.max_shaft_accel_dps2(st.unit_model, st.shaft.coil_radius, speed_dps, set_g, st.p.tension,
                                            st.p.shaft.max_accel_dps2)


def accel(st: TwinState, accel_dps2: float, speed_dps: float, limit_dps2: float) -> str | None:
    """A given acceleration [dps^2] within the shaft's and the tension loops' limit ``limit_dps2``."""
    if not (0 < accel_dps2 <= st.p.shaft.max_accel_dps2):
        return f"acceleration must lie in (0, {st.p.shaft.max_accel_dps2:g}] dps^2"
    if accel_dps2 > limit_dps2 * (1 + 1e-9):
        r = st.shaft.coil_radius
        a_f = r * units.deg_to_rad(accel_dps2)
        a_max = r * units.deg_to_rad(limit_dps2)
        return (f"acceleration {accel_dps2:g} dps^2 accelerates the fiber at {units.m_to_mm(a_f):.0f} "
                f"mm/s^2 on the {units.m_to_mm(r):.1f} mm coil radius, above the "
                f"{units.m_to_mm(a_max):.0f} mm/s^2 the tension loops hold at {speed_dps:g} dps; "
                f"at most {math.floor(limit_dps2 * 10) / 10:g} dps^2")
    return None


def turns_within_flanges(st: TwinState, first_x: float, last_x: float) -> str | None:
    """A layer's first and last turn centres [m] lie between the flange faces."""
    sh = st.shaft
    for x in (first_x, last_x):
        if abs(x) > sh.half_width + MOVE_RESOLUTION:
            side = 2 if x > 0 else 1
            return (f"a turn at x = {units.m_to_mm(x):.3f} mm lies beyond flange {side}'s face at "
                    f"x = {units.m_to_mm(math.copysign(sh.half_width, x)):.3f} mm (the spool is "
                    f"{units.m_to_mm(2 * sh.half_width):g} mm wide between its flanges)")
    return None


def slow_zone(zone: tuple[float, float, float], speed_dps: float) -> str | None:
    """``(start_deg, end_deg, speed_dps)`` within a revolution, no faster than the wind."""
    z0, z1, vs = zone
    if not (0 <= z0 < z1 <= 360 and 0 < vs <= speed_dps):
        return "slow zone must be (start_deg < end_deg within 0..360, 0 < speed <= wind speed)"
    return None


def x_traverse(st: TwinState, start_x: float, dx: float, pitch_mm: float, speed_dps: float) -> str | None:
    """The x axis can traverse ``dx`` [m] from ``start_x`` [m] at ``pitch_mm`` per turn and ``speed_dps``."""
    x_ax = st.axes["x"]
    reason = x_ax.not_ready_reason() or x_ax.check_target(start_x + dx)
    if reason:
        return reason
    v_x = abs(units.mm_to_m(pitch_mm)) * speed_dps / 360.0
    if v_x > x_ax.max_speed:
        return f"x traverse {units.m_to_mm(v_x):.1f} mm/s exceeds the x speed limit"
    return None


def spool_mount(st: TwinState, hub: float) -> str | None:
    """Mounting a spool of hub radius ``hub`` [m]: shaft at rest, no fiber on the mounted one,
    every clamped unit still within its PCB contact range."""
    sh = st.shaft
    if sh.turning:
        return "the main shaft is turning"
    if sh.coil_build > 0.0:
        return f"the mounted spool carries {units.m_to_mm(sh.coil_build):.2f} mm of fiber"
    for i, c in st.clamps.items():
        reason = c.height_reason(hub) if c.closed else None
        if reason:
            return f"unit {c.unit} on clamp {i}: {reason}"
    return None

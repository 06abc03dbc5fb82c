"""The twin's supply-unit actions: tension states and set points, clamps, coupling, relays.

Each action validates its arguments, checks its interlocks (:mod:`fogwind.machine.twin_checks`;
a refusal leaves everything untouched), plans what it changes and runs it on the stepper.
Tensions are in gram-force at this interface, N inside.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, Mapping

import numpy as np

from fogwind import units
from fogwind.machine import twin_checks as check
from fogwind.machine.ride_calibration import calibrate_ride
from fogwind.machine.tension_link import expand_phase
from fogwind.machine.tension_states import TensionState, parse_state
from fogwind.machine.twin_geometry import TwinGeometry
from fogwind.machine.twin_state import TwinState, n_periods
from fogwind.machine.twin_stepper import Stepper

S = TensionState
SET_POINT_RATE_G_PER_S = 5.0  # an ACTIVE unit's set tension ramps at this rate (loop 2 follows it)
SET_POINT_STEP_G = 0.25       # largest step of that ramp [g]
SET_POINT_SETTLE_S = 0.5      # then held this long: loop 2 takes up the ramp's lag (about 0.3 g)


class UnitActions:
    """The supply units' actions on the machine in ``state``."""

    def __init__(self, state: TwinState, geometry: TwinGeometry, stepper: Stepper):
        self.st, self.geo, self.stepper = state, geometry, stepper

    # ---------------------------------------------------------------- tension states
    def set_tension_state(self, unit: str, state: str) -> None:
        """Change ``unit``'s tension-control state (allowed transitions only, thesis 3.4),
        running its entry phases (dancer travel, brake release) with the shaft as it is."""
        st = self.st
        new = parse_state(state)
        action = f"tension {unit} {new.value}"
        u = st.unit(action, unit)
        st.check(action, check.ready(st))
        u.check(new)
        if new == u.state:
            return
        st.check(action, check.state_change(st, self.geo, unit, u, new))
        old = u.state
        phases = u.phases(new, st.channel_cal(unit))
        for phase in phases[:-1]:
            hold = u.model.holding_commands(u.settings.brake)
            for ph in expand_phase(phase, hold, u.model.dancer_m()):
                u.settings = ph.settings
                self.stepper.advance(self.stepper.shaft_hold(ph.duration_s), label=action)
        u.settings = phases[-1].settings
        u.state = new
        st.reset_learning(f"tension state {new.value}", (unit,))
        st.emit("tension_state", unit=unit, old=old.value, new=new.value,
                tension_g=units.n_to_gf(u.model.tension_N()), channel=st.channel_of(unit))

    def _settings_update(self, unit: str) -> None:
        u = self.st.units[unit]
        u.settings = u.phases(u.state, self.st.channel_cal(unit))[-1].settings

    def set_tension(self, unit: str, tension_g: float) -> None:
        """Set tension for ACTIVE [g]; within [set_tension_min_g, set_tension_max_g]. An
        ACTIVE unit's loop-2 set point ramps to it (:meth:`_ramp_set_point`)."""
        st = self.st
        action = f"set tension {unit} {tension_g:g} g"
        u = st.unit(action, unit)
        st.check(action, check.tension_value(st, tension_g))
        st.check(action, check.set_point_change(st, unit, u, tension_g))
        if float(tension_g) != u.set_tension_g:
            st.reset_learning("set point", (unit,))
        u.set_tension_g = float(tension_g)
        if u.state == S.ACTIVE:
            self._ramp_set_point(action, unit)
        st.emit("parameter", unit=unit, set_tension_g=float(tension_g))

    def _ramp_set_point(self, action: str, unit: str) -> None:
        """Take an ACTIVE unit's loop-2 set point to its new set tension at
        :data:`SET_POINT_RATE_G_PER_S` in steps of at most :data:`SET_POINT_STEP_G`, then
        hold :data:`SET_POINT_SETTLE_S` (shaft at rest; the wind starts settled). A step
        is not followed: loop 2 drops the dancer force at once, the dancer rises, loop 1
        spins the spool up to 7 rad/s to pay that out and the spool's momentum overruns
        it (an 11 -> 5 g step slackened the spool-side segment to 0.0 g within 0.1 s, shaft
        at rest; a 20 -> 4 g step drove the dancer into its end stop)."""
        u = self.st.units[unit]
        start_N = u.settings.tension_set_N
        target = u.phases(S.ACTIVE, self.st.channel_cal(unit))[-1].settings
        if target.tension_set_N == start_N:
            u.settings = target
            return
        delta_g = units.n_to_gf(target.tension_set_N - start_N)
        n = max(1, int(math.ceil(abs(delta_g) / SET_POINT_STEP_G)))
        step_s = abs(delta_g) / SET_POINT_RATE_G_PER_S / n
        for k in range(1, n + 1):
            u.settings = replace(target, tension_set_N=start_N + (target.tension_set_N - start_N) * k / n)
            self.stepper.advance(self.stepper.shaft_hold(step_s), label=action)
        u.settings = target
        self.stepper.advance(self.stepper.shaft_hold(SET_POINT_SETTLE_S), label=action)

    def set_ride_tension(self, unit: str, tension_g: float) -> None:
        """Open-loop RIDE_ACTIVE tension [g] (applied at the next RIDE_ACTIVE entry)."""
        st = self.st
        action = f"set ride tension {unit} {tension_g:g} g"
        u = st.unit(action, unit)
        st.check(action, check.tension_value(st, tension_g))
        u.ride_tension_g = float(tension_g)
        st.emit("parameter", unit=unit, ride_tension_g=float(tension_g))

    def set_gains(self, unit: str, gains: Mapping[str, float]) -> None:
        """Override loop gains (``loop1_kp`` ... ``loop2_kd``) of ``unit``'s channel."""
        st = self.st
        action = f"set gains {unit}"
        u = st.unit(action, unit)
        st.check(action, check.gains(st, unit, gains))
        u.gain_overrides.update({k: float(v) for k, v in gains.items()})
        st.emit("parameter", unit=unit, gains=dict(gains))

    def set_feedforward(self, unit: str, on: bool) -> None:
        """Switch ``unit``'s loop-1 feedforward on or off (at once if it is ACTIVE)."""
        u = self.st.unit(f"feedforward {unit}", unit)
        u.feedforward = bool(on)
        if u.state == S.ACTIVE:
            self._settings_update(unit)
        self.st.emit("parameter", unit=unit, feedforward=bool(on))

    def set_controller(self, unit: str, name: str) -> None:
        """Run controller set ``name`` on ``unit`` from now on (:meth:`SupplyUnit.switch_controller`:
        tension, dancer position, gains kept); refused while its loops run (ACTIVE)."""
        st = self.st
        action = f"controller {unit} {name}"
        u = st.unit(action, unit)
        try:
            model = st.unit_model.with_controller(name)
        except ValueError as exc:
            st.refuse(action, str(exc))
        st.check(action, check.controller_switch(u))
        old = u.controller
        u.switch_controller(name, model)
        st.emit("controller", unit=unit, old=old, new=name, state=u.state.value,
                tension_g=units.n_to_gf(u.model.tension_N()), dancer_mm=units.m_to_mm(u.model.dancer_m()),
                learning=model.controller.learning.enabled)

    # ---------------------------------------------------------------- clamps and coupling
    def clamp(self, unit: str) -> None:
        """Close the ride clamp at which the carried ``unit`` is docked."""
        st = self.st
        action = f"clamp {unit}"
        u = st.unit(action, unit)
        st.check(action, check.swap_step(st))
        i = self.geo.clamp_here()
        st.check(action, check.clamp(st, self.geo, unit, u, i))
        duration = st.clamps[i].close(unit, st.shaft.coil_radius)
        u.clamp = i
        st.reset_learning("clamped (a swap)", (unit,))
        self.stepper.advance(np.zeros(n_periods(duration, st.dt)), label=action)
        st.emit("clamp", unit=unit, clamp=i, height_mm=units.m_to_mm(st.clamps[i].height))

    def unclamp(self, unit: str) -> None:
        """Open ``unit``'s ride clamp; the coupler must hold it."""
        st = self.st
        action = f"unclamp {unit}"
        u = st.unit(action, unit)
        st.check(action, check.swap_step(st))
        st.check(action, check.unclamp(unit, u))
        i = u.clamp
        duration = st.clamps[i].open()
        u.clamp = None
        st.reset_learning("unclamped (a swap)", (unit,))
        self.stepper.advance(np.zeros(n_periods(duration, st.dt)), label=action)
        st.emit("unclamp", unit=unit, clamp=i)

    def couple(self, unit: str) -> None:
        """Couple the positioning system (mechanically and electrically) to a clamped unit."""
        st = self.st
        action = f"couple {unit}"
        u = st.unit(action, unit)
        st.check(action, check.swap_step(st))
        st.check(action, check.couple(st, self.geo, unit, u))
        u.coupled = True
        st.reset_learning("coupled (a swap)", (unit,))
        st.emit("couple", unit=unit, clamp=u.clamp)

    def decouple(self, unit: str) -> None:
        """Let the positioning system go of a clamped unit (the payout clamp disengages)."""
        st = self.st
        action = f"decouple {unit}"
        u = st.unit(action, unit)
        st.check(action, check.ready(st))
        st.check(action, check.decouple(self.geo, unit, u))
        u.coupled = False
        st.reset_learning("decoupled (a swap)", (unit,))
        st.emit("decouple", unit=unit, clamp=u.clamp)

    def set_ride_relays(self, swapped: bool) -> None:
        """Energise (or release) both ride-switching relay modules together."""
        st = self.st
        action = f"ride relays {'on' if swapped else 'off'}"
        st.check(action, check.relays(st))
        st.wiring.board.set_ride_swap(bool(swapped))
        st.reset_learning("relays (the channels change)")
        st.emit("relays", swapped=bool(swapped), channels={n: st.channel_of(n) for n in st.units})

    def calibrate_ride(self, unit: str) -> dict[str, Any]:
        """Open-loop ride calibration of a clamped, stationary unit in RIDE_PREP (thesis 3.5):
        its fit, repeatability and accuracy (``RideReport.to_json``)."""
        st = self.st
        action = f"calibrate ride {unit}"
        u = st.unit(action, unit)
        st.check(action, check.ride_calibration(st, unit, u))
        rep = calibrate_ride(st.p, unit, st.channel_of(unit), seed=int(st.rng.integers(1 << 31)),
                             with_residuals=False, plant=u.model.snapshot()["model"],   # the unit's own physics
                             unit_model=st.unit_model)
        u.ride_fit = rep.fit
        self.stepper.advance(np.zeros(n_periods(rep.duration_s, st.dt)), label=action)
        out = rep.to_json()
        st.emit("ride_calibration", unit=unit, fit=out["fit"],
                repeatability_g=rep.repeatability_g, accuracy_g=rep.accuracy_g)
        return out

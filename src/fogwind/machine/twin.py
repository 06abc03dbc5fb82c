"""The digital twin of the winder: the default :class:`~fogwind.machine.backend.Backend`.

It composes the positioning system, the main shaft, the two ride clamps, the wiring,
the two supply units and their tension models, and advances them together in blocks
of control periods (:meth:`Twin._advance`) between machine events. Every action
checks its interlocks first (a refusal leaves everything untouched), then runs; the
safety monitors watch every block and a fault interrupts the action, brings the
machine to its safe state and raises :class:`FaultStop`.

Initial layout (the operator has loaded the machine): unit A on the positioning
system's coupler, unit B clamped on ride clamp 2, both in OFF, the relay board off
(ring 1 -> channel A, ring 2 -> channel B), coil build 0, nothing homed.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Mapping

import numpy as np

from fogwind import units
from fogwind.errors import InputError
from fogwind.machine import faults as fl
from fogwind.machine.axes import PositioningSystem, Trapezoid
from fogwind.machine.events import EventSink, ListSink, make_event
from fogwind.machine.geometry import TOUCH_TOL_M, Box, UnitShape, aligned
from fogwind.machine.interlocks import check_path, path_clearance, radial_block, swept_cylinder
from fogwind.machine.params import AXIS_NAMES, UNIT_NAMES, MachineParams, load_machine_params
from fogwind.machine.refusals import FaultStop, Refusal, WindHeld
from fogwind.machine.ride import residual_amplitude_g
from fogwind.machine.ride_clamp import RideClamp
from fogwind.machine.supply_unit import SupplyUnit
from fogwind.machine.tension_link import UnitSettings, expand_phase
from fogwind.machine.tension_states import BRAKED, RIDE_SIDE, TensionState, parse_state
from fogwind.machine.wiring import Wiring, ring_of_clamp
from fogwind.tension.control import fiber_acceleration_from_theta_command
from fogwind.tension.machine_disturbances import ThetaAxisMotion
from fogwind.tension.unit_model import SupplyUnitModel, load_unit_model

S = TensionState
CHUNK_S = 1.0            # default monitor block length [s] (a detection rolls back to its exact sample)
SIGNAL_RATE_HZ = 500.0   # decimated signal rate (thesis DAQ)
MOVE_RESOLUTION = 1e-9  # [m or rad]: smaller commanded changes are no move (encoder resolution)
POSE_TOL_M = 0.5e-3
POSE_TOL_RAD = units.deg_to_rad(0.2)
ARC_STEP_RAD = units.deg_to_rad(15.0)
SHAFT_X_HALF = 0.2       # main shaft rod extent along x [m]
SHAFT_ROD_RADIUS = 0.006
SET_POINT_RATE_G_PER_S = 5.0  # an ACTIVE unit's set tension ramps at this rate (loop 2 follows it)
SET_POINT_STEP_G = 0.25       # largest step of that ramp [g]
SET_POINT_SETTLE_S = 0.5      # then held this long: loop 2 takes up the ramp's lag (about 0.3 g)


@dataclass
class _Motion:
    """What moves during an advance, so a fault can stop it where it is."""

    kind: str = "idle"                     # idle | move | wind
    start: dict[str, float] = field(default_factory=dict)
    deltas: dict[str, float] = field(default_factory=dict)
    profile: Trapezoid | None = None
    x_per_rad: float = 0.0                 # wind: x traverse per shaft radian [m/rad]
    hold_accel: float = 0.0                # wind: deceleration when held at a safe point [rad/s^2]
    held: bool = False                     # wind: the safe point asked to hold it (it ends early, at rest)


class Twin:
    """The physical digital twin (see module docstring).

    Parameters
    ----------
    params : MachineParams, optional
        Machine parameters (default: the shipped ``machine/data/machine.toml``).
    sink : EventSink, optional
        Receives every event (default: a :class:`ListSink`, at :attr:`sink`).
    signal_sink : callable, optional
        Called with a dict of 500 Hz arrays after every block: ``t_s``, ``theta_rad``,
        ``shaft_dps``, ``tension_A_g``, ``tension_B_g`` (true), ``load_cell_A_g``,
        ``load_cell_B_g`` (as the controller reads them), ``dancer_A_mm``, ``dancer_B_mm``.
    seed : int
        Seed of the noise generators.
    tension_model : str
        ``"kernel"`` (default) or ``"equilibrium"`` (quasi-static, for dry runs).
    unit_model : SupplyUnitModel, optional
        The supply-unit model both units run (default: the shipped thesis model in its
        machine profile, :func:`fogwind.tension.unit_model.load_unit_model`). With its
        machine disturbances on, the product spool follows its theta-axis servo against
        the ride-clamp unbalance (the fiber speed and the analog feedforward's signal
        come from it) and the load cells read the measured disturbances; the load cells
        always read their rest noise (a noiseless reading is what a stuck sensor gives).
    block_s : float
        Length of the blocks the twin advances in between monitor checks [s] (a
        detection rolls back to its exact sample, so results do not depend on it;
        longer blocks cost less per simulated second, a fault's rollback more).

    Attributes
    ----------
    safe_point : callable or None
        The hold hook: called with no argument after every block (a safe point: the
        block is committed, its signals sent). A true answer during a ``wind`` holds it:
        the shaft decelerates to rest at the wind's acceleration, x stops with it, and
        :meth:`wind` raises :class:`~fogwind.machine.refusals.WindHeld` with the turns
        left (wind them with another ``wind`` to finish). Other actions go on. A caller
        may pace the twin or schedule faults from it (it runs in the twin's thread).
    """

    def __init__(self, params: MachineParams | None = None, sink: EventSink | None = None,
                 signal_sink: Callable[[dict], None] | None = None, seed: int = 0, tension_model: str = "kernel",
                 block_s: float = CHUNK_S, unit_model: SupplyUnitModel | None = None):
        self.p = params or load_machine_params()
        self.unit_model = unit_model if unit_model is not None else load_unit_model()
        self.sink = sink if sink is not None else ListSink()
        self.signal_sink = signal_sink
        self.rng = np.random.default_rng(seed)
        self.time_s = 0.0
        self.step = 0                           # control periods since the twin started
        self.dt = self.p.tension.control_period_s
        self.decim = max(1, int(round(1.0 / (SIGNAL_RATE_HZ * self.dt))))
        self.block_s = float(block_s)
        self.axes = PositioningSystem(self.p.axes)
        from fogwind.machine.shaft import Shaft

        self.shaft = Shaft(self.p.shaft)
        self.clamps = {1: RideClamp(1, self.p.ride_clamp), 2: RideClamp(2, self.p.ride_clamp)}
        self.wiring = Wiring(self.p.wiring)
        self.units = {n: SupplyUnit(n, self.p, np.random.default_rng(seed + 1 + i), self._unit_model_of(n),
                                    tension_model, seed_offset=seed * 16 + i)
                      for i, n in enumerate(UNIT_NAMES)}
        dist = self.unit_model.disturbances
        self.theta_axis = ThetaAxisMotion(dist.theta_axis, self.dt) if dist.enabled else None
        g = self.p.supply_unit
        self.shape = UnitShape(units.mm_to_m(g.half_length_mm), units.mm_to_m(g.depth_mm),
                               units.mm_to_m(g.half_height_mm), units.mm_to_m(g.head_depth_mm),
                               wheel_half_length=units.mm_to_m(g.wheel_half_thickness_mm))
        self.active_gap = units.mm_to_m(g.active_gap_mm)
        self.powered = False
        self.faults: list[fl.Fault] = []
        self.fault: dict | None = None         # the fault report while faulted
        self.estop = False
        self.tension_record: list[dict] = []   # per action and unit: state, min/max true tension
        self._monitor_runs: dict[tuple[str, str], Any] = {}  # debounce runs, collapse history
        self._pending_detect: list[tuple[float, str, str | None, float]] = []
        self.safe_point: Callable[[], bool] | None = None
        # initial layout
        self.units["A"].coupled = True
        self.units["B"].clamp = 2
        self.clamps[2].close("B", self.shaft.coil_radius)

    # ================================================================ helpers
    def _emit(self, kind: str, **fields: Any) -> None:
        self.sink.emit(make_event(self.time_s, kind, **fields))

    def _refuse(self, action: str, reason: str):
        self._emit("refusal", action=action, reason=reason)
        raise Refusal(action, reason)

    def _unit(self, action: str, name: str) -> SupplyUnit:
        if name not in self.units:
            self._refuse(action, f"unknown unit {name!r} (A or B)")
        return self.units[name]

    def _require_ready(self, action: str) -> None:
        if not self.powered:
            self._refuse(action, "machine not initialised (power_on first)")
        if self.fault is not None:
            self._refuse(action, f"fault {self.fault['kind']} not cleared")

    def carried_unit(self) -> str | None:
        return next((n for n, u in self.units.items() if u.coupled), None)

    def active_unit(self) -> str | None:
        """The unit paying out: carried by the positioning system and not clamped."""
        return next((n for n, u in self.units.items() if u.coupled and u.clamp is None), None)

    def riding_units(self) -> list[str]:
        return [n for n, u in self.units.items() if u.clamp is not None and not u.coupled]

    def path_of(self, unit: str) -> str:
        """How the unit is connected: its clamp's slip ring, or the coupler (``"head"``)."""
        u = self.units[unit]
        return ring_of_clamp(u.clamp) if u.clamp is not None else "head"

    def channel_of(self, unit: str) -> str:
        riding = [ring_of_clamp(self.units[n].clamp) for n in self.riding_units() if n != unit]
        return self.wiring.board.channel_of(self.path_of(unit), riding[0] if riding else None)

    def _channel_cal(self, unit: str):
        return self.p.units[self.channel_of(unit)]

    def detected(self, clamp: int) -> bool:
        """Detection input of ``clamp`` reads 'unit present' (shorted to ground)."""
        return not self.wiring.detection_input(clamp, self._unit_at_clamp(clamp))

    def _unit_at_clamp(self, clamp: int) -> str | None:
        """Unit whose body sits at the clamp's docking pose (clamped or held there)."""
        c = self.clamps[clamp]
        if c.closed:
            return c.unit
        carried = self.carried_unit()
        if carried is not None and self._at_pose(self.dock_pose(clamp)):
            return carried
        return None

    # ================================================================ geometry
    def dock_angle(self, clamp: int) -> float:
        """Direction of the clamp's docking face at the current shaft angle [rad]."""
        return self.shaft.angle

    def dock_pose(self, clamp: int) -> dict[str, float]:
        """Coupler pose (SI) that docks a unit at ``clamp``: at the clamping height of the
        unit it holds, or for the current coil when it is open."""
        phi = self.dock_angle(clamp)
        c = self.clamps[clamp]
        r = (c.height if c.closed else c.dock_height(self.shaft.coil_radius)) + self.shape.depth
        a = _wrap(phi)
        return {"x": self.clamps[clamp].center_x, "y": r * math.cos(phi), "z": r * math.sin(phi), "a": a, "b": 0.0}

    def active_pose(self, x: float = 0.0) -> dict[str, float]:
        """Payout pose: guide wheel ``active_gap`` above the coil, facing it from +y."""
        return {"x": x, "y": self.shaft.coil_radius + self.active_gap + self.shape.depth, "z": 0.0, "a": 0.0, "b": 0.0}

    def clear_radius(self) -> float:
        """Radius at which a carried unit clears everything on the shaft [m]."""
        top = max(c.dock_height(self.shaft.coil_radius) for c in self.clamps.values()) + self.shape.depth
        return top + self.shape.depth + 0.01

    def poses(self) -> dict[str, dict[str, float]]:
        """Named poses in user units (mm, deg): ``active``, ``dock1``, ``dock2``, ``home``."""
        out = {"active": self.active_pose(), "dock1": self.dock_pose(1), "dock2": self.dock_pose(2),
               "home": {n: ax.home_position for n, ax in self.axes.axes.items()}}
        return {k: self._to_user(v) for k, v in out.items()}

    def _to_user(self, pose: Mapping[str, float]) -> dict[str, float]:
        return {n: self.axes[n].user_value(v) for n, v in pose.items()}

    def _at_pose(self, target: Mapping[str, float]) -> bool:
        pose = self.axes.pose()
        for n, v in target.items():
            tol = POSE_TOL_M if self.axes[n].kind == "linear" else POSE_TOL_RAD
            if abs(pose[n] - v) > tol:
                return False
        return True

    def obstacles(self) -> list[Box]:
        """World boxes of everything the carried parts must not enter."""
        sh = self.shaft
        hw, ft = sh.half_width, 0.003
        obs = [aligned("main shaft", (-SHAFT_X_HALF, -SHAFT_ROD_RADIUS, -SHAFT_ROD_RADIUS),
                       (SHAFT_X_HALF, SHAFT_ROD_RADIUS, SHAFT_ROD_RADIUS)),
               aligned("coil", (-hw, -sh.coil_radius, -sh.coil_radius), (hw, sh.coil_radius, sh.coil_radius)),
               aligned("flange 1", (-hw - ft, -sh.flange_radius, -sh.flange_radius), (-hw, sh.flange_radius, sh.flange_radius)),
               aligned("flange 2", (hw, -sh.flange_radius, -sh.flange_radius), (hw + ft, sh.flange_radius, sh.flange_radius))]
        turning = sh.turning
        for i, c in self.clamps.items():
            ht = 0.6 * c.hub_radius
            if turning:
                obs.append(swept_cylinder(f"ride clamp {i} (turning)", c.center_x - c.half_width,
                                          c.center_x + c.half_width, math.hypot(c.hub_radius, ht)))
            else:
                obs.append(radial_block(f"ride clamp {i}", c.center_x, c.half_width, 0.0, c.hub_radius, ht,
                                        self.dock_angle(i)))
        for n in self.riding_units():
            u = self.units[n]
            if turning:
                r = self.clamps[u.clamp].height + self.shape.depth
                c = self.clamps[u.clamp]
                obs.append(swept_cylinder(f"riding unit {n} (turning)", c.center_x - self.shape.half_length,
                                          c.center_x + self.shape.half_length, r))
            else:
                obs.extend(self.shape.boxes(self.dock_pose(u.clamp), with_unit=True, tag=f" of riding unit {n}")[1:])
        return obs

    def _carried_parts(self) -> list[Box]:
        zero = {"x": 0.0, "y": 0.0, "z": 0.0, "a": 0.0, "b": 0.0}
        return self.shape.boxes(zero, with_unit=self.carried_unit() is not None)

    def _check_motion(self, action: str, start: dict[str, float], end: dict[str, float]) -> None:
        hit = check_path(start, end, self._carried_parts(), self.obstacles())
        if hit is not None:
            self._refuse(action, f"interference: {hit.describe()}")

    # ================================================================ start-up, clean-up
    def power_on(self, previous_cleanup: bool | None = None) -> dict[str, Any]:
        """Initialise the DIO card (the start-up flash) and power the relay board.

        ``previous_cleanup``: whether the last session ran :meth:`cleanup` (None: as
        the board's state says). If the board was live, the flash released the z brake:
        z slipped and must be homed.
        """
        if previous_cleanup is not None:
            self.wiring.board.charged = not previous_cleanup
            self.wiring.board.powered = self.wiring.board.powered and not previous_cleanup
        info = self.wiring.initialise_dio()
        if info["z_slipped"]:
            self.axes["z"].slip(-units.mm_to_m(self.p.wiring.z_slip_mm))
        self.time_s += info["flash_s"]
        self.powered = True
        self._emit("dio_flash", **info)
        return info

    def cleanup(self) -> dict[str, Any]:
        """Cut relay-board power and pulse the two unused relays (thesis 3.3)."""
        if self.shaft.turning:
            self._refuse("cleanup", "the main shaft is turning (stop it first)")
        info = self.wiring.cleanup()
        self._advance(np.zeros(int(round(info["discharge_s"] / self.dt))), label="cleanup", monitors=False)
        self.powered = False
        self._emit("cleanup", **info)
        return info

    # ================================================================ positioning
    def home(self, axes: list[str] | None = None) -> None:
        """Home ``axes`` (default all): drive to the home switches, zero the encoders."""
        names = list(axes) if axes else list(AXIS_NAMES)
        action = f"home {' '.join(names)}"
        if not self.powered:
            self._refuse(action, "machine not initialised (power_on first)")
        if self.estop:
            self._refuse(action, "emergency stop active (clear faults first)")
        for n in names:
            if n not in self.axes.axes:
                self._refuse(action, f"unknown axis {n!r} (x, y, z, a, b)")
        self._refuse_if_coupled_and_clamped(action)
        start = self.axes.true_pose()
        end = dict(start)
        for n in names:
            end[n] = self.axes[n].home_position
        self._check_motion(action, start, end)
        duration = max(abs(end[n] - start[n]) / self.axes[n].max_speed for n in names)
        self._advance(self._shaft_hold(duration), label=action)
        for n in names:
            self.axes[n].home()
        self._emit("home", axes=names)

    def _refuse_if_coupled_and_clamped(self, action: str) -> None:
        for n, u in self.units.items():
            if u.coupled and u.clamp is not None:
                self._refuse(action, f"unit {n} is coupled and clamped on clamp {u.clamp} (decouple or unclamp first)")

    def move(self, targets: Mapping[str, float]) -> None:
        """Coordinated move to ``targets`` in user units (mm, deg); other axes stay."""
        action = "move " + " ".join(f"{k}={v:g}" for k, v in targets.items())
        self._require_ready(action)
        goal = {}
        for n, v in targets.items():
            if n not in self.axes.axes:
                self._refuse(action, f"unknown axis {n!r} (x, y, z, a, b)")
            if not math.isfinite(float(v)):
                self._refuse(action, f"axis {n} target is not a finite number")
            goal[n] = float(v) * self.axes[n].params.scale
        self._move_si(action, goal)

    def _move_si(self, action: str, goal: dict[str, float]) -> None:
        plan = self._plan_move(action, self.axes.pose(), goal)
        if plan is not None:
            self._execute_move(action, *plan)

    def _plan_move(self, action: str, start: dict[str, float], goal: dict[str, float]):
        """Check a move from ``start``; returns ``(start, end, moving)`` or None (no motion)."""
        moving = [n for n, v in goal.items() if abs(v - start[n]) > MOVE_RESOLUTION]
        for n in moving:
            reason = self.axes[n].not_ready_reason()
            if reason:
                self._refuse(action, reason)
            reason = self.axes[n].check_target(goal[n])
            if reason:
                self._refuse(action, reason)
        if not moving:
            return None
        self._refuse_if_coupled_and_clamped(action)
        end = dict(start)
        end.update({n: goal[n] for n in moving})
        self._check_motion(action, start, end)
        return start, end, moving

    def _execute_move(self, action: str, start: dict[str, float], end: dict[str, float], moving: list[str]) -> None:
        prof, deltas = self.axes.profile(end)
        motion = _Motion("move", start, deltas, prof)
        self._advance(self._shaft_hold(prof.t_total), label=action, motion=motion)
        for n in moving:
            self.axes[n].set_commanded(end[n])
        self._emit("move", targets=self._to_user({n: end[n] for n in moving}), duration_s=prof.t_total)

    def goto(self, pose: str) -> None:
        """Go to a named pose (``active``, ``dock1``, ``dock2``, ``home``) round the shaft.

        Path: out radially to the clear radius, along x, round the clear circle in
        15 deg steps (the unit keeps facing the shaft), then radially in. Every leg is
        a checked move.
        """
        action = f"goto {pose}"
        targets = {"active": self.active_pose, "dock1": lambda: self.dock_pose(1), "dock2": lambda: self.dock_pose(2)}
        if pose == "home":
            self._move_si(action, {n: ax.home_position for n, ax in self.axes.axes.items()})
            return
        if pose not in targets:
            self._refuse(action, "unknown pose (active, dock1, dock2, home)")
        self._require_ready(action)
        plans, pose_now = [], self.axes.pose()
        for leg in self._legs(targets[pose]()):   # check every leg before the first moves
            plan = self._plan_move(action, pose_now, leg)
            if plan is not None:
                plans.append(plan)
                pose_now = plan[1]
        for plan in plans:
            self._execute_move(action, *plan)

    def _legs(self, goal: dict[str, float]) -> list[dict[str, float]]:
        cur = self.axes.pose()
        rc = self.clear_radius()
        ang0 = math.atan2(cur["z"], cur["y"]) if math.hypot(cur["y"], cur["z"]) > 1e-9 else 0.0
        ang1 = math.atan2(goal["z"], goal["y"])
        a0 = cur["a"]
        legs = [{"y": rc * math.cos(ang0), "z": rc * math.sin(ang0), "a": a0 + _wrap(ang0 - a0), "b": goal["b"]},
                {"x": goal["x"]}]
        a_start = a0 + _wrap(ang0 - a0)
        turn = _wrap(ang1 - ang0)
        a_end = a_start + turn
        lo, hi = self.axes["a"].travel
        if not lo <= a_end <= hi:  # go round the other way
            turn = turn - math.copysign(2 * math.pi, turn)
        steps = max(1, int(math.ceil(abs(turn) / ARC_STEP_RAD)))
        for k in range(1, steps + 1):
            ang = ang0 + turn * k / steps
            legs.append({"y": rc * math.cos(ang), "z": rc * math.sin(ang), "a": a_start + turn * k / steps})
        legs.append({"y": goal["y"], "z": goal["z"]})
        return legs

    # ================================================================ tension states
    def set_tension_state(self, unit: str, state: str) -> None:
        """Change ``unit``'s tension-control state (allowed transitions only, thesis 3.4)."""
        new = parse_state(state)
        action = f"tension {unit} {new.value}"
        u = self._unit(action, unit)
        self._require_ready(action)
        u.check(new)
        if new == u.state:
            return
        self._check_state_preconditions(action, unit, u, new)
        old = u.state
        phases = u.phases(new, self._channel_cal(unit))
        for phase in phases[:-1]:
            hold = u.model.holding_commands(u.settings.brake)
            for ph in expand_phase(phase, hold, u.model.dancer_m()):
                u.settings = ph.settings
                self._advance(self._shaft_hold(ph.duration_s), label=action)
        u.settings = phases[-1].settings
        u.state = new
        self._emit("tension_state", unit=unit, old=old.value, new=new.value,
                   tension_g=units.n_to_gf(u.model.tension_N()), channel=self.channel_of(unit))

    def _check_state_preconditions(self, action: str, name: str, u: SupplyUnit, new: TensionState) -> None:
        releases_brake = new in (S.PASSIVE, S.ACTIVE, S.RIDE, S.RIDE_PREP)
        if self.shaft.turning:
            if name == self.active_unit() and u.state == S.ACTIVE:
                self._refuse(action, f"the shaft is winding and unit {name} pays out (stop the shaft first)")
            if releases_brake and u.clamp is not None:
                self._refuse(action, f"unit {name} rides on the turning shaft; {new.value} releases its brake")
        if new == S.ACTIVE and not (u.coupled and u.clamp is None):
            self._refuse(action, f"unit {name} is not on the positioning system in the payout position")
        if new == S.RIDE and u.state in (S.ACTIVE, S.PASSIVE) and not u.coupled:
            self._refuse(action, f"unit {name} is not held by the payout coupler (RIDE is set before it lets go)")
        if new in RIDE_SIDE or (new == S.RIDE and u.state in RIDE_SIDE and not u.coupled):
            if u.clamp is None:
                self._refuse(action, f"unit {name} is not clamped on a ride clamp")
            if not self.detected(u.clamp):
                self._refuse(action, f"unit {name} not detected at clamp {u.clamp}")
            ch = self.channel_of(name)
            if ch != name:
                self._refuse(action, f"unit {name} is on channel {ch}: wrong load-cell compensation and gains "
                                     f"(switch the ride relays)")

    def _settings_update(self, unit: str) -> None:
        u = self.units[unit]
        u.settings = u.phases(u.state, self._channel_cal(unit))[-1].settings

    def _check_tension_value(self, action: str, tension_g: float) -> None:
        t = self.p.tension
        if not (math.isfinite(tension_g) and t.set_tension_min_g <= tension_g <= t.set_tension_max_g):
            self._refuse(action, f"tension must lie in [{t.set_tension_min_g:g}, {t.set_tension_max_g:g}] g")

    def set_tension(self, unit: str, tension_g: float) -> None:
        """Set tension for ACTIVE [g]; within [set_tension_min_g, set_tension_max_g]."""
        action = f"set tension {unit} {tension_g:g} g"
        u = self._unit(action, unit)
        self._check_tension_value(action, tension_g)
        if self.shaft.turning and self.active_unit() == unit and tension_g != u.set_tension_g:
            # a set-point step while winding rings through the spool-side segment (a 6 -> 4 g
            # step at 71 dps dipped it to 0.4 g): change it at rest
            self._refuse(action, f"the shaft is turning and unit {unit} pays out (stop_shaft first, then set the tension)")
        u.set_tension_g = float(tension_g)
        if u.state == S.ACTIVE:
            self._ramp_set_point(action, unit)
        self._emit("parameter", unit=unit, set_tension_g=float(tension_g))

    def _ramp_set_point(self, action: str, unit: str) -> None:
        """Take an ACTIVE unit's loop-2 set point to its new set tension at
        :data:`SET_POINT_RATE_G_PER_S` in steps of at most :data:`SET_POINT_STEP_G`, then
        hold :data:`SET_POINT_SETTLE_S` (shaft at rest; the wind starts settled). A step
        is not followed: loop 2 drops the dancer force at once, the dancer rises, loop 1
        spins the spool up to 7 rad/s to pay that out and the spool's momentum overruns
        it (an 11 -> 5 g step slackened the spool-side segment to 0.0 g within 0.1 s, shaft
        at rest; a 20 -> 4 g step drove the dancer into its end stop)."""
        u = self.units[unit]
        start_N = u.settings.tension_set_N
        target = u.phases(S.ACTIVE, self._channel_cal(unit))[-1].settings
        if target.tension_set_N == start_N:
            u.settings = target
            return
        delta_g = units.n_to_gf(target.tension_set_N - start_N)
        n = max(1, int(math.ceil(abs(delta_g) / SET_POINT_STEP_G)))
        step_s = abs(delta_g) / SET_POINT_RATE_G_PER_S / n
        for k in range(1, n + 1):
            u.settings = replace(target, tension_set_N=start_N + (target.tension_set_N - start_N) * k / n)
            self._advance(self._shaft_hold(step_s), label=action)
        u.settings = target
        self._advance(self._shaft_hold(SET_POINT_SETTLE_S), label=action)

    def set_ride_tension(self, unit: str, tension_g: float) -> None:
        """Open-loop RIDE_ACTIVE tension [g] (applied at the next RIDE_ACTIVE entry)."""
        action = f"set ride tension {unit} {tension_g:g} g"
        u = self._unit(action, unit)
        self._check_tension_value(action, tension_g)
        u.ride_tension_g = float(tension_g)
        self._emit("parameter", unit=unit, ride_tension_g=float(tension_g))

    def set_gains(self, unit: str, gains: Mapping[str, float]) -> None:
        """Override loop gains (``loop1_kp`` ... ``loop2_kd``) of ``unit``'s channel."""
        action = f"set gains {unit}"
        u = self._unit(action, unit)
        known = set(self.p.units[unit].gains())
        for k, v in gains.items():
            if k not in known:
                self._refuse(action, f"unknown gain {k!r} ({', '.join(sorted(known))})")
            if not (math.isfinite(v) and v >= 0):
                self._refuse(action, f"gain {k} must be a finite number >= 0")
        u.gain_overrides.update({k: float(v) for k, v in gains.items()})
        self._emit("parameter", unit=unit, gains=dict(gains))

    def set_feedforward(self, unit: str, on: bool) -> None:
        u = self._unit(f"feedforward {unit}", unit)
        u.feedforward = bool(on)
        if u.state == S.ACTIVE:
            self._settings_update(unit)
        self._emit("parameter", unit=unit, feedforward=bool(on))

    # ================================================================ clamps and coupling
    def _swap_step(self, action: str, unit: str) -> SupplyUnit:
        """Common checks of clamp, unclamp and couple: known unit, machine ready, shaft at rest."""
        u = self._unit(action, unit)
        self._require_ready(action)
        if self.shaft.turning:
            self._refuse(action, "the main shaft is turning (swaps only at rest)")
        return u

    def _clamp_here(self) -> int | None:
        for i in self.clamps:
            if self._at_pose(self.dock_pose(i)):
                return i
        return None

    def clamp(self, unit: str) -> None:
        """Close the ride clamp at which the carried ``unit`` is docked."""
        action = f"clamp {unit}"
        u = self._swap_step(action, unit)
        if u.clamp is not None:
            self._refuse(action, f"unit {unit} is already clamped on clamp {u.clamp}")
        if not u.coupled:
            self._refuse(action, f"unit {unit} is not on the positioning system")
        i = self._clamp_here()
        if i is None:
            self._refuse(action, f"unit {unit} is not at a clamp's docking pose (goto dock1 or dock2)")
        if self.clamps[i].closed:
            self._refuse(action, f"clamp {i} already holds unit {self.clamps[i].unit}")
        if not self.detected(i):
            self._refuse(action, f"unit {unit} not detected at clamp {i} (detection input open)")
        reason = self.clamps[i].height_reason(self.shaft.coil_radius)
        if reason:
            self._refuse(action, reason)
        duration = self.clamps[i].close(unit, self.shaft.coil_radius)
        u.clamp = i
        self._advance(np.zeros(_n(duration, self.dt)), label=action)
        self._emit("clamp", unit=unit, clamp=i, height_mm=units.m_to_mm(self.clamps[i].height))

    def unclamp(self, unit: str) -> None:
        """Open ``unit``'s ride clamp; the coupler must hold it."""
        action = f"unclamp {unit}"
        u = self._swap_step(action, unit)
        if u.clamp is None:
            self._refuse(action, f"unit {unit} is not clamped")
        if not u.coupled:
            self._refuse(action, f"unit {unit} is not coupled to the positioning system (it would fall)")
        if u.state in RIDE_SIDE:
            self._refuse(action, f"unit {unit} is in {u.state.value}; set RIDE first (active ride needs the slip ring)")
        i = u.clamp
        duration = self.clamps[i].open()
        u.clamp = None
        self._advance(np.zeros(_n(duration, self.dt)), label=action)
        self._emit("unclamp", unit=unit, clamp=i)

    def couple(self, unit: str) -> None:
        """Couple the positioning system (mechanically and electrically) to a clamped unit."""
        action = f"couple {unit}"
        u = self._swap_step(action, unit)
        if u.coupled:
            self._refuse(action, f"unit {unit} is already coupled")
        if self.carried_unit() is not None:
            self._refuse(action, f"the positioning system already carries unit {self.carried_unit()}")
        if u.clamp is None:
            self._refuse(action, f"unit {unit} is not in a ride clamp")
        if not self.detected(u.clamp):
            self._refuse(action, f"unit {unit} not detected at clamp {u.clamp}")
        if not self._at_pose(self.dock_pose(u.clamp)):
            self._refuse(action, f"the coupler is not at clamp {u.clamp}'s docking pose (goto dock{u.clamp})")
        u.coupled = True
        self._emit("couple", unit=unit, clamp=u.clamp)

    def decouple(self, unit: str) -> None:
        """Let the positioning system go of a clamped unit (the payout clamp disengages)."""
        action = f"decouple {unit}"
        u = self._unit(action, unit)
        self._require_ready(action)
        if not u.coupled:
            self._refuse(action, f"unit {unit} is not coupled")
        if u.clamp is None:
            self._refuse(action, f"unit {unit} is not clamped (it would fall)")
        if not self.detected(u.clamp):
            self._refuse(action, f"unit {unit} not detected at clamp {u.clamp}")
        if u.state not in BRAKED:
            self._refuse(action, f"unit {unit} is in {u.state.value}; set RIDE before the payout clamp lets go")
        u.coupled = False
        self._emit("decouple", unit=unit, clamp=u.clamp)

    def set_drive(self, axis: str, enabled: bool) -> None:
        """Enable or disable an axis drive; disabling loses its homing."""
        action = f"drive {axis} {'on' if enabled else 'off'}"
        if axis not in self.axes.axes:
            self._refuse(action, f"unknown axis {axis!r} (x, y, z, a, b)")
        if not enabled and self.shaft.turning and axis == "x" and self.active_unit() is not None:
            self._refuse(action, "the x axis traverses while the shaft winds (stop the shaft first)")
        if enabled:
            self.axes[axis].enable()
        else:
            self.axes[axis].disable()
        self._emit("drive", axis=axis, enabled=bool(enabled), homed=self.axes[axis].homed)

    def set_ride_relays(self, swapped: bool) -> None:
        """Energise (or release) both ride-switching relay modules together."""
        action = f"ride relays {'on' if swapped else 'off'}"
        self._require_ready(action)
        if self.shaft.turning:
            self._refuse(action, "the main shaft is turning (the units' control channels would switch mid-wind)")
        for n, u in self.units.items():
            if u.state in RIDE_SIDE:
                self._refuse(action, f"unit {n} is in {u.state.value} on its channel (set RIDE first)")
        self.wiring.board.set_ride_swap(bool(swapped))
        self._emit("relays", swapped=bool(swapped), channels={n: self.channel_of(n) for n in self.units})

    def calibrate_ride(self, unit: str) -> dict[str, Any]:
        """Open-loop ride calibration of a clamped, stationary unit (thesis 3.5)."""
        from fogwind.machine.ride_calibration import calibrate_ride

        action = f"calibrate ride {unit}"
        u = self._unit(action, unit)
        self._require_ready(action)
        if self.shaft.turning:
            self._refuse(action, "the main shaft is turning (the calibration needs the unit stationary)")
        if u.state != S.RIDE_PREP:
            self._refuse(action, f"unit {unit} is in {u.state.value}; the calibration starts from RIDE_PREP")
        rep = calibrate_ride(self.p, unit, self.channel_of(unit), seed=int(self.rng.integers(1 << 31)),
                             with_residuals=False, plant=u.model.snapshot()["model"],   # the unit's own physics
                             unit_model=self.unit_model)
        u.ride_fit = rep.fit
        self._advance(np.zeros(_n(rep.duration_s, self.dt)), label=action)
        out = rep.to_json()
        self._emit("ride_calibration", unit=unit, fit=out["fit"],
                   repeatability_g=rep.repeatability_g, accuracy_g=rep.accuracy_g)
        return out

    # ================================================================ shaft
    def _winding_interlocks(self, action: str) -> str | None:
        """Check everything winding needs; returns the active unit."""
        self._require_ready(action)
        active = self.active_unit()
        if active is None:
            self._refuse(action, "no supply unit on the positioning system pays out")
        ua = self.units[active]
        if ua.state != S.ACTIVE:
            self._refuse(action, f"active unit {active} is in {ua.state.value}, not ACTIVE")
        for n, u in self.units.items():
            if u.coupled and u.clamp is not None:
                self._refuse(action, f"unit {n} is coupled and clamped (the shaft would tear it)")
            ch = self.channel_of(n)
            if ch != n:
                self._refuse(action, f"unit {n} is on channel {ch}: wrong load-cell compensation and gains")
        for n in self.riding_units():
            u = self.units[n]
            if u.state not in BRAKED:
                self._refuse(action, f"riding unit {n} is in {u.state.value} (its brake must hold)")
            if not self.detected(u.clamp):
                self._refuse(action, f"riding unit {n} not detected at clamp {u.clamp}")
        return active

    def _check_pulley_drag(self, action: str, speed_dps: float) -> None:
        """Refuse a speed at which the dancer pulley's drag (``B_rd F_p / r_d^2``, see
        :mod:`fogwind.machine.wind_limits`) would leave the spool-side segment under its
        floor (``min_tension_g + spool_side_margin_g``) at the coil's radius."""
        from fogwind.machine import wind_limits as pd

        set_g = self.units[self.active_unit()].set_tension_g
        r = self.shaft.coil_radius
        f_p = r * units.dps_to_rads(speed_dps)
        t1 = set_g - pd.drag_g(self.unit_model, f_p)
        floor = pd.spool_side_floor_g(self.p.tension)
        if t1 < floor:
            v_max = pd.max_wind_speed_dps(self.unit_model, r, set_g, self.p.tension)
            self._refuse(action, f"the spool-side fiber would be left with {t1:.1f} g (dancer-pulley drag at "
                                 f"{units.m_to_mm(f_p):.0f} mm/s on the {units.m_to_mm(r):.1f} mm coil radius), "
                                 f"under its {floor:g} g floor; at {set_g:g} g wind at most "
                                 f"{math.floor(v_max * 10) / 10:g} dps")

    def _check_ride_break_detection(self, action: str, speed_dps: float) -> None:
        """Refuse a speed at which a riding unit's break could go unseen: its tension under
        the collapse test's floor ``T_c(w)`` (:func:`~fogwind.machine.faults.ride_break_floor_g`;
        the slack test is blind there, the residual exceeds the slack level). The tension is
        what the unit holds now (on a real machine: its reading averaged at rest)."""
        fp, ride = self.p.faults, self.p.ride_load_cell
        sample_s = self.dt * self.decim
        for n in self.riding_units():
            u = self.units[n]
            hold = units.n_to_gf(u.model.tension_N())
            need = fl.ride_break_floor_g(speed_dps, ride, fp, sample_s)
            if hold < need:
                v = fl.ride_break_max_speed_dps(hold, self.p.shaft.max_speed_dps, ride, fp, sample_s)
                r = float(residual_amplitude_g(speed_dps, ride))
                slower = f"turn the shaft at most {math.floor(v * 10) / 10:g} dps" if v > 0 else "do not turn the shaft"
                self._refuse(action, f"riding unit {n} holds {hold:.2f} g ({u.state.value}); at {speed_dps:g} dps "
                                     f"its load-cell residual (+-{r:.2f} g) hides a break from the slack test and "
                                     f"the collapse test needs at least {need:.2f} g; {slower}, or ride it in "
                                     f"RIDE_ACTIVE at a higher ride tension")

    def _winding_accel(self, action: str, accel_dps2: float | None, speed_dps: float) -> float:
        """The shaft acceleration [dps^2] of a wind or spin at ``speed_dps``: the limit at the
        coil radius (:func:`~fogwind.machine.wind_limits.max_shaft_accel_dps2`, from the unit
        model's closed loop) when none is given; a given one above it is refused."""
        from fogwind.machine import wind_limits

        r = self.shaft.coil_radius
        active = self.active_unit()
        set_g = self.units[active].set_tension_g if active else self.p.tension.set_tension_g
        limit = wind_limits.max_shaft_accel_dps2(self.unit_model, r, speed_dps, set_g, self.p.tension,
                                                 self.p.shaft.max_accel_dps2)
        if accel_dps2 is None:
            return limit
        if not (0 < accel_dps2 <= self.p.shaft.max_accel_dps2):
            self._refuse(action, f"acceleration must lie in (0, {self.p.shaft.max_accel_dps2:g}] dps^2")
        if accel_dps2 > limit * (1 + 1e-9):
            a_f = r * units.deg_to_rad(accel_dps2)
            a_max = r * units.deg_to_rad(limit)
            self._refuse(action, f"acceleration {accel_dps2:g} dps^2 accelerates the fiber at {units.m_to_mm(a_f):.0f} "
                                 f"mm/s^2 on the {units.m_to_mm(r):.1f} mm coil radius, above the "
                                 f"{units.m_to_mm(a_max):.0f} mm/s^2 the tension loops hold at {speed_dps:g} dps; "
                                 f"at most {math.floor(limit * 10) / 10:g} dps^2")
        return accel_dps2

    def wheel_reach(self, pose: Mapping[str, float] | None = None) -> tuple[float, float] | None:
        """The x range [m] the guide wheel's centre can take in the payout pose at the coil
        radius without touching a flange, or None when its tip (:meth:`_wheel_tip_radius`)
        is above the flange tops and it passes over them.

        Between the flanges the centre keeps its half thickness plus the path checker's
        clearance (:func:`~fogwind.machine.interlocks.path_clearance`) from each flange
        face (flange faces at ``-half_width`` and ``+half_width``); an empty range (low >
        high) means the wheel does not fit between them.
        """
        sh = self.shaft
        if self._wheel_tip_radius(pose) >= sh.flange_radius + path_clearance(self._carried_parts()):
            return None
        keep = self.wheel_keep()
        return -sh.half_width + keep, sh.half_width - keep

    def wheel_keep(self) -> float:
        """How far the guide wheel's centre must stay from a flange face while below the
        flange tops [m]: its half thickness plus the clearance the path checker keeps for
        the carried unit's parts (plus the touch tolerance)."""
        zero = {"x": 0.0, "y": 0.0, "z": 0.0, "a": 0.0, "b": 0.0}
        parts = self.shape.boxes(zero, with_unit=True)
        return self.shape.wheel_half_length + path_clearance(parts) + TOUCH_TOL_M

    def _wheel_fit_reason(self, tip_below_m: float) -> str:
        """Why the guide wheel does not fit between the mounted spool's flanges with its tip
        ``tip_below_m`` below their tops ("" if it does)."""
        sh, keep = self.shaft, self.wheel_keep()
        if tip_below_m <= 0.0 or sh.half_width >= keep:
            return ""
        return (f"the guide wheel cannot reach between the flanges: at r = {units.m_to_mm(sh.coil_radius):.3f} mm "
                f"its tip is {units.m_to_mm(tip_below_m):.2f} mm below the flange tops, and its centre must keep "
                f"{units.m_to_mm(keep):.2f} mm (half thickness {units.m_to_mm(self.shape.wheel_half_length):g} mm + "
                f"path clearance) from each flange face, but the faces are only "
                f"{units.m_to_mm(2 * sh.half_width):g} mm apart")

    def _wheel_tip_radius(self, pose: Mapping[str, float] | None = None) -> float:
        """Distance of the guide wheel's tip from the shaft axis at ``pose`` (default: the
        commanded one) [m] (the unit faces the shaft; ``active_gap`` above the coil in the
        payout pose)."""
        p = self.axes.pose() if pose is None else pose
        return math.hypot(p["y"], p["z"]) - self.shape.depth

    def _layer_start_pose(self, x: float) -> dict[str, float]:
        """Where a layer starts: the payout pose over the coil as it is now at ``x`` when the
        unit faces the shaft from +y (its gap follows the coil build from layer to layer),
        else the present pose at ``x``."""
        p = self.axes.pose()
        facing = abs(p["z"]) < POSE_TOL_M and abs(p["a"]) < POSE_TOL_RAD and abs(p["b"]) < POSE_TOL_RAD and p["y"] > 0
        return self.active_pose(x) if facing else dict(p, x=x)

    def _layer_traverse(self, action: str, turns: float, pitch: float, first_x: float) -> tuple[float, float, float]:
        """The guide wheel's traverse for turns centred at ``first_x + k pitch`` (k = 0 ..
        turns - 1) [m]: ``(wheel start, wheel end, lead)``. Where the wheel cannot come
        next to a flange (:meth:`wheel_reach`) it stops at its reach and the fiber's free
        span (``active_gap`` long) bridges the ``lead`` to the turn against the flange.
        Refuses turns outside the flanges and a wheel that does not fit between them."""
        sh = self.shaft
        last_x = first_x + pitch * (turns - 1)
        for x in (first_x, last_x):
            if abs(x) > sh.half_width + MOVE_RESOLUTION:
                side = 2 if x > 0 else 1
                self._refuse(action, f"a turn at x = {units.m_to_mm(x):.3f} mm lies beyond flange {side}'s face at "
                                     f"x = {units.m_to_mm(math.copysign(sh.half_width, x)):.3f} mm (the spool is "
                                     f"{units.m_to_mm(2 * sh.half_width):g} mm wide between its flanges)")
        pose = self._layer_start_pose(first_x)
        reach = self.wheel_reach(pose)
        if reach is None:
            return first_x, last_x, 0.0
        lo, hi = reach
        if lo > hi:
            self._refuse(action, self._wheel_fit_reason(sh.flange_radius - self._wheel_tip_radius(pose)))
        w0, w1 = min(max(first_x, lo), hi), min(max(last_x, lo), hi)
        return w0, w1, max(abs(first_x - w0), abs(last_x - w1))

    def wind(self, turns: float, speed_dps: float, accel_dps2: float | None = None, pitch_mm: float = 0.0,
             slow_zone: tuple[float, float, float] | None = None, first_turn_x_mm: float | None = None) -> None:
        """Wind ``turns`` (rest to rest) at ``speed_dps``; x traverses ``pitch_mm`` per turn.

        ``accel_dps2``: shaft acceleration (default: the most the tension loops hold at the
        coil radius, :meth:`_winding_accel`). ``slow_zone``: ``(start_deg, end_deg,
        speed_dps)`` within each revolution. ``first_turn_x_mm``: a layer's turns, centred
        at ``first_turn_x_mm + k pitch_mm`` (k = 0 .. turns - 1, x from the spool's
        mid-plane): the guide wheel first moves to the first turn (in the payout pose, at
        ``active_gap`` over the coil as built so far: :meth:`_layer_start_pose`), then
        traverses to the last as far as it reaches (:meth:`_layer_traverse`). Without it x traverses
        ``pitch_mm * turns`` from where it is.
        """
        action = f"wind {turns:g} turns at {speed_dps:g} dps"
        if not (math.isfinite(turns) and turns > 0):
            self._refuse(action, "turns must be a number > 0")
        if not (0 < speed_dps <= self.p.shaft.max_speed_dps):
            self._refuse(action, f"speed must lie in (0, {self.p.shaft.max_speed_dps:g}] dps")
        if self.shaft.turning:
            self._refuse(action, "the shaft is spinning (stop_shaft first)")
        self._winding_interlocks(action)
        self._check_pulley_drag(action, speed_dps)   # the speed first: above it no acceleration holds
        accel_dps2 = self._winding_accel(action, accel_dps2, speed_dps)
        x_ax = self.axes["x"]
        start, lead, to_start = self.axes.pose(), 0.0, None
        if first_turn_x_mm is None:
            dx = units.mm_to_m(pitch_mm) * turns
        else:
            w0, w1, lead = self._layer_traverse(action, turns, units.mm_to_m(pitch_mm), units.mm_to_m(first_turn_x_mm))
            goal = self._layer_start_pose(w0)
            to_start = self._plan_move(action, start, {n: goal[n] for n in ("x", "y")})
            if to_start is not None:
                start = to_start[1]
            dx = w1 - w0
        if dx != 0.0:
            reason = x_ax.not_ready_reason() or x_ax.check_target(start["x"] + dx)
            if reason:
                self._refuse(action, reason)
            v_x = abs(units.mm_to_m(pitch_mm)) * speed_dps / 360.0
            if v_x > x_ax.max_speed:
                self._refuse(action, f"x traverse {units.m_to_mm(v_x):.1f} mm/s exceeds the x speed limit")
        zone = None
        if slow_zone is not None:
            z0, z1, vs = slow_zone
            if not (0 <= z0 < z1 <= 360 and 0 < vs <= speed_dps):
                self._refuse(action, "slow zone must be (start_deg < end_deg within 0..360, 0 < speed <= wind speed)")
            zone = (units.deg_to_rad(z0), units.deg_to_rad(z1), units.dps_to_rads(vs))
        self._check_ride_break_detection(action, speed_dps)
        end = dict(start, x=start["x"] + dx)
        self.shaft.speed = units.dps_to_rads(speed_dps)  # check against the turning shaft's swept volumes
        try:
            self._check_motion(action, start, end)
        finally:
            self.shaft.speed = 0.0
        if to_start is not None:
            self._execute_move(action, *to_start)
        omega = self.shaft.speed_profile(2 * math.pi * turns, units.dps_to_rads(speed_dps),
                                         units.dps_to_rads(accel_dps2), self.dt, zone)
        x_per_rad = dx / (2 * math.pi * turns)
        motion, theta0 = _Motion("wind", start, {"x": dx}, None, x_per_rad, units.dps_to_rads(accel_dps2)), self.shaft.angle
        self._advance(omega, label=action, motion=motion)
        if motion.held:
            swept = self.shaft.angle - theta0
            x_ax.set_commanded(start["x"] + x_per_rad * swept)
            self.shaft.speed = 0.0
            done = swept / (2 * math.pi)
            self._emit("wind_held", turns=float(turns), turns_wound=done, x_mm=units.m_to_mm(start["x"] + x_per_rad * swept))
            raise WindHeld(action, done, turns - done, units.m_to_mm(x_per_rad * (2 * math.pi * turns - swept)))
        x_ax.set_commanded(end["x"])
        self.shaft.speed = 0.0
        self._emit("wind", turns=float(turns), speed_dps=float(speed_dps), pitch_mm=float(pitch_mm),
                   theta_deg=units.rad_to_deg(self.shaft.angle),
                   x_placement_error_um=units.m_to_um(x_ax.placement_error),
                   x_start_mm=units.m_to_mm(start["x"]), x_end_mm=units.m_to_mm(end["x"]),
                   lead_mm=units.m_to_mm(lead),
                   fleet_angle_deg=units.rad_to_deg(math.atan2(lead, self.active_gap)))

    def spin(self, speed_dps: float, accel_dps2: float | None = None) -> None:
        """Ramp the shaft to a steady ``speed_dps`` and leave it turning (see :meth:`dwell`)."""
        action = f"spin {speed_dps:g} dps"
        if not (0 < speed_dps <= self.p.shaft.max_speed_dps):
            self._refuse(action, f"speed must lie in (0, {self.p.shaft.max_speed_dps:g}] dps")
        self._winding_interlocks(action)
        self._check_pulley_drag(action, speed_dps)   # the speed first: above it no acceleration holds
        accel = units.dps_to_rads(self._winding_accel(action, accel_dps2, speed_dps))
        self._check_ride_break_detection(action, speed_dps)
        w1 = units.dps_to_rads(speed_dps)
        n = _n(abs(w1 - self.shaft.speed) / accel, self.dt)
        omega = np.linspace(self.shaft.speed, w1, n + 1)[1:]
        self._advance(omega, label=action)
        self.shaft.speed = w1
        self._emit("spin", speed_dps=float(speed_dps))

    def stop_shaft(self) -> None:
        """Decelerate the shaft to rest at its maximum deceleration."""
        if not self.shaft.turning:
            return
        self._advance(self._stop_profile(self.shaft.speed), label="stop shaft")
        self.shaft.speed = 0.0
        self._emit("shaft_stopped", theta_deg=units.rad_to_deg(self.shaft.angle))

    def load_spool(self, hub_radius_mm: float, flange_height_mm: float | None = None,
                   width_mm: float | None = None) -> None:
        """Mount the product spool of the coil to be wound: winding-surface (hub) radius,
        flange height above it and winding width between the flanges [mm] (defaults: the
        machine file's spool's). The spool is centred on x = 0: its flange faces stand at
        x = -width/2 (flange 1) and +width/2 (flange 2).

        Everything that depends on the coil follows: the fiber speed ``omega (hub +
        build)``, the wind-speed limit, the payout and docking poses, the clamping height of
        a clamped unit (re-seated on its PCB lines), the swept volumes, the flange boxes
        and the guide wheel's reach between them (:meth:`wheel_reach`). Refused while the
        shaft turns, on a spool that already carries fiber, where a clamped unit would leave
        its PCB contact range, where the guide wheel does not fit between flanges taller than
        its payout gap (:meth:`wheel_keep`) or where the carried parts would be inside the
        new spool.
        Mounting the spool already on the shaft is no change.
        """
        sh = self.shaft
        default_flange = self.p.shaft.flange_radius_mm - self.p.shaft.hub_radius_mm
        flange_mm = default_flange if flange_height_mm is None else flange_height_mm
        width = 2.0 * self.p.shaft.spool_half_width_mm if width_mm is None else width_mm
        action = f"spool hub {hub_radius_mm:g} mm flange {flange_mm:g} mm width {width:g} mm"
        if not all(math.isfinite(v) and v > 0 for v in (hub_radius_mm, flange_mm, width)):
            self._refuse(action, "hub radius, flange height and width must be numbers > 0")
        hub, flange = units.mm_to_m(hub_radius_mm), units.mm_to_m(hub_radius_mm + flange_mm)
        half_width = 0.5 * units.mm_to_m(width)
        if all(abs(new - old) < MOVE_RESOLUTION for new, old in
               ((hub, sh.hub_radius), (flange, sh.flange_radius), (half_width, sh.half_width))):
            return
        if sh.turning:
            self._refuse(action, "the main shaft is turning")
        if sh.coil_build > 0.0:
            self._refuse(action, f"the mounted spool carries {units.m_to_mm(sh.coil_build):.2f} mm of fiber")
        for i, c in self.clamps.items():
            reason = c.height_reason(hub) if c.closed else None
            if reason:
                self._refuse(action, f"unit {c.unit} on clamp {i}: {reason}")
        before = sh.spool()
        sh.mount(hub, flange, half_width)
        reason = self._wheel_fit_reason(flange - hub - self.active_gap)   # in the payout pose on the bare hub
        if reason:
            sh.mount(before["hub_radius"], before["flange_radius"], before["half_width"])
            self._refuse(action, reason)
        pose = self.axes.true_pose()
        hit = check_path(pose, pose, self._carried_parts(), self.obstacles())
        if hit is not None:
            sh.mount(before["hub_radius"], before["flange_radius"], before["half_width"])
            self._refuse(action, f"interference: {hit.describe()}")
        for c in self.clamps.values():
            if c.closed:
                c.reseat(sh.coil_radius)
        self._emit("spool", hub_radius_mm=float(hub_radius_mm), flange_radius_mm=units.m_to_mm(flange),
                   half_width_mm=units.m_to_mm(sh.half_width), width_mm=float(width))

    def set_coil_build(self, build_mm: float) -> None:
        """Radial thickness of the fiber wound so far [mm] (the interpreter knows the layers)."""
        if not (math.isfinite(build_mm) and build_mm >= 0):
            self._refuse(f"coil build {build_mm:g} mm", "must be a number >= 0")
        if self.shaft.turning:
            self._refuse(f"coil build {build_mm:g} mm", "the main shaft is turning (the build changes between layers)")
        self.shaft.coil_build = units.mm_to_m(build_mm)
        self._emit("coil_build", build_mm=float(build_mm))

    def dwell(self, seconds: float) -> None:
        """Let ``seconds`` pass (the shaft keeps its speed if spinning)."""
        if not (math.isfinite(seconds) and seconds >= 0):
            self._refuse(f"dwell {seconds:g} s", "must be a number of seconds >= 0")
        self._advance(self._shaft_hold(seconds), label=f"dwell {seconds:g} s")

    def _shaft_hold(self, seconds: float) -> np.ndarray:
        return np.full(_n(seconds, self.dt), self.shaft.speed)

    def _stop_profile(self, w0: float) -> np.ndarray:
        n = _n(abs(w0) / self.shaft.max_accel, self.dt)
        return np.linspace(w0, 0.0, n + 1)[1:] if n > 0 else np.zeros(0)

    # ================================================================ faults
    def inject_fault(self, kind: str, at_s: float | None = None, target: str | None = None) -> None:
        """Schedule a fault at machine time ``at_s`` (default: now) on ``target``.

        Unit faults default to the active unit (``detection_lost``: the riding unit),
        ``axis_drive_fault`` to axis x. It takes effect while time advances.
        """
        if kind not in fl.FAULT_KINDS:
            raise Refusal(f"fault {kind}", f"unknown kind; choose one of {', '.join(fl.FAULT_KINDS)}")
        if target is None:
            if kind == "detection_lost":
                target = (self.riding_units() or [None])[0]
            elif kind in fl.UNIT_FAULTS:
                target = self.active_unit() or "A"
            elif kind == "axis_drive_fault":
                target = "x"
        if kind in fl.UNIT_FAULTS and target not in self.units:
            raise Refusal(f"fault {kind}", f"target {target!r} is not a unit (A or B)")
        if kind == "axis_drive_fault" and target not in self.axes.axes:
            raise Refusal(f"fault {kind}", f"target {target!r} is not an axis (x, y, z, a, b)")
        at = self.time_s if at_s is None else max(float(at_s), self.time_s)
        self.faults.append(fl.Fault(kind, at, target))
        self._emit("fault_scheduled", fault=kind, at_s=at, target=target)

    def _apply_fault(self, f: fl.Fault) -> None:
        f.applied = True
        lat = fl.detection_latency(f.kind, self.p.faults)
        if f.kind == "fiber_break":
            self.units[f.target].model.break_fiber()
        elif f.kind.startswith("load_cell_"):
            u = self.units[f.target]
            u.load_cell_fault = f.kind.removeprefix("load_cell_")
            u.stuck_value_g = units.n_to_gf(u.model.tension_N())
        elif f.kind == "dancer_end_stop":
            self.units[f.target].jammed = True
        elif f.kind == "detection_lost":
            self.wiring.jumper_ok[f.target] = False
            self._pending_detect.append((self.time_s + lat, f.kind, f.target, self.time_s))
        elif f.kind == "axis_drive_fault":
            self.axes[f.target].fault()
            self._pending_detect.append((self.time_s + lat, f.kind, f.target, self.time_s))
        elif f.kind == "emergency_stop":
            self.estop = True
            self._pending_detect.append((self.time_s + lat, f.kind, None, self.time_s))
        self._emit("fault_onset", fault=f.kind, target=f.target)

    def clear_faults(self) -> None:
        """Clear faults once the machine is at rest: splice the fiber, reset the load
        cells, free the jam, restore detection, release the e-stop. Axes that faulted
        or were disabled stay un-homed."""
        if self.shaft.turning:
            self._refuse("clear faults", "the main shaft is turning")
        for u in self.units.values():
            u.load_cell_fault = None
            u.jammed = False
            u.model.repair_fiber(units.gf_to_n(u.cal.off_dancer_bias_g) / 2.0)
        for ax in self.axes.axes.values():
            if ax.faulted:
                ax.faulted = False
            if not ax.enabled:
                ax.enable()
        self.wiring.jumper_ok = {n: True for n in UNIT_NAMES}
        self.faults = [f for f in self.faults if not f.applied]
        self._pending_detect.clear()
        self._monitor_runs.clear()
        self.estop = False
        self.fault = None
        self._emit("faults_cleared")

    # ================================================================ checkpoints, status
    def checkpoint(self, label: str = "") -> dict[str, Any]:
        """The complete machine state as JSON-able data (resume with :meth:`restore`)."""
        snap = {
            "label": label, "time_s": self.time_s, "powered": self.powered,
            "axes": {n: {"position": ax.position, "motor_position": ax.motor_position, "homed": ax.homed,
                         "enabled": ax.enabled, "faulted": ax.faulted, "last_dir": ax._last_dir}
                     for n, ax in self.axes.axes.items()},
            "shaft": {"angle": self.shaft.angle, "coil_build": self.shaft.coil_build, "spool": self.shaft.spool()},
            "clamps": {str(i): {"closed": c.closed, "unit": c.unit, "height": c.height} for i, c in self.clamps.items()},
            "units": {n: u.snapshot() for n, u in self.units.items()},
            "relays": dict(self.wiring.board.coils), "board": {"powered": self.wiring.board.powered,
                                                              "charged": self.wiring.board.charged},
        }
        self._emit("checkpoint", label=label)
        return copy.deepcopy(snap)

    def restore(self, snapshot: Mapping[str, Any]) -> None:
        """Put the machine back into a checkpointed state (shaft at rest, faults cleared).

        A snapshot may carry ``step`` (:attr:`step` when it was taken; the program's
        machine link adds it): a twin restored at the snapshot's time (a resumed run in a
        fresh twin) then samples its 500 Hz signals on the same grid as before.
        """
        s = copy.deepcopy(dict(snapshot))
        self.time_s = max(self.time_s, s["time_s"])
        self.powered = s["powered"]
        for n, a in s["axes"].items():
            ax = self.axes[n]
            ax.position, ax.motor_position, ax.homed = a["position"], a["motor_position"], a["homed"]
            ax.enabled, ax.faulted, ax._last_dir = a["enabled"], a["faulted"], a["last_dir"]
        if "spool" in s["shaft"]:
            sp = s["shaft"]["spool"]
            self.shaft.mount(sp["hub_radius"], sp["flange_radius"], sp.get("half_width"))
        self.shaft.angle, self.shaft.coil_build, self.shaft.speed = s["shaft"]["angle"], s["shaft"]["coil_build"], 0.0
        for i, c in s["clamps"].items():
            cl = self.clamps[int(i)]
            cl.closed, cl.unit, cl.height = c["closed"], c["unit"], c["height"]
        if "step" in s and s["time_s"] >= self.time_s - 1e-12:
            self.step = int(s["step"])  # the 500 Hz sample grid goes on where it was
        for n, us in s["units"].items():
            self.units[n].restore(us)
            self.units[n].jammed = False
            self.units[n].model.set_clock(self.step)
        if self.theta_axis is not None:
            self.theta_axis.restore({"theta": self.shaft.angle, "omega": 0.0})   # at rest where the shaft is
        self.wiring.board.coils.update(s["relays"])
        self.wiring.board.powered, self.wiring.board.charged = s["board"]["powered"], s["board"]["charged"]
        self.wiring.jumper_ok = {n: True for n in UNIT_NAMES}
        self.faults, self.fault, self.estop = [], None, False
        self._pending_detect.clear()
        self._monitor_runs.clear()
        self._emit("restored", label=s.get("label", ""))

    def status(self) -> dict[str, Any]:
        """Everything an operator display shows, in user units."""
        return {
            "time_s": self.time_s, "powered": self.powered, "fault": self.fault,
            "axes": {n: {"position": ax.user_value(ax.encoder_reading), "homed": ax.homed, "enabled": ax.enabled,
                         "faulted": ax.faulted} for n, ax in self.axes.axes.items()},
            "shaft": {"theta_deg": units.rad_to_deg(self.shaft.angle), "speed_dps": units.rads_to_dps(self.shaft.speed),
                      "coil_build_mm": units.m_to_mm(self.shaft.coil_build),
                      "hub_radius_mm": units.m_to_mm(self.shaft.hub_radius),
                      "coil_radius_mm": units.m_to_mm(self.shaft.coil_radius)},
            "clamps": {i: {"closed": c.closed, "unit": c.unit, "detected": self.detected(i)} for i, c in self.clamps.items()},
            "units": {n: {"state": u.state.value, "coupled": u.coupled, "clamp": u.clamp, "channel": self.channel_of(n),
                          "tension_g": units.n_to_gf(u.model.tension_N()), "dancer_mm": units.m_to_mm(u.model.dancer_m()),
                          "brake": bool(u.settings.brake)} for n, u in self.units.items()},
            "relays_swapped": self.wiring.board.ride_swapped,
        }

    # ================================================================ the time loop
    def _fiber_speed(self, name: str, omega: np.ndarray) -> np.ndarray:
        if name == self.active_unit():
            return self.shaft.coil_radius * omega
        return np.zeros_like(omega)

    def _settings_of(self, u: SupplyUnit) -> UnitSettings:
        return replace(u.settings, brake=True) if u.jammed else u.settings

    def _advance(self, omega: np.ndarray, label: str, motion: _Motion | None = None, monitors: bool = True) -> None:
        """Advance everything by ``len(omega)`` control periods at shaft rates ``omega``.

        Runs in blocks of :data:`CHUNK_S`; applies scheduled faults at their time, runs
        the monitors, and on a detection stops the machine (:meth:`_react`).
        """
        motion = motion or _Motion()
        n = omega.shape[0]
        chunk = max(self.decim, int(round(self.block_s / self.dt)) // self.decim * self.decim)
        record = {name: [math.inf, -math.inf, u.state.value, math.inf] for name, u in self.units.items()}
        pos = 0
        cum = 0.0
        while pos < n or (pos == n and self._due_now()):
            for f in self.faults:
                if not f.applied and f.at_s <= self.time_s + 1e-12:
                    self._apply_fault(f)
            if pos >= n:
                break
            m = min(chunk, n - pos)
            nxt = min((f.at_s for f in self.faults if not f.applied), default=math.inf)
            if nxt < self.time_s + m * self.dt:
                m = max(1, int(math.ceil((nxt - self.time_s) / self.dt - 1e-9)))
            w = omega[pos:pos + m]
            snaps = self._dynamics_snapshot()
            runs = dict(self._monitor_runs)
            blocks = self._run_block(w, motion.kind == "wind")
            readings = self._readings(blocks, w)
            hit = (self._monitor(blocks, w, m, readings) if (monitors and self.powered and self.fault is None)
                   else None)
            if hit is not None:
                k, kind, target, onset = hit
                self._dynamics_restore(snaps)
                self._monitor_runs = runs
                if k > 0:
                    blocks = self._run_block(w[:k], motion.kind == "wind")
                    self._commit(blocks, w[:k], record)
                    cum += float(np.sum(w[:k])) * self.dt
                w_now = float(w[k - 1]) if k > 0 else (float(w[0]) if m else 0.0)
                self._record(label, record)
                self._react(kind, target, onset, w_now, motion, pos + k, cum, label)
                return
            self._commit(blocks, w, record, readings)
            cum += float(np.sum(w)) * self.dt
            pos += m
            if self.safe_point is not None and self.safe_point() and motion.kind == "wind" and pos < n:
                omega = _held(omega, pos, motion, self.dt)
                n = omega.shape[0]
        self._record(label, record)

    def _due_now(self) -> bool:
        return any(not f.applied and f.at_s <= self.time_s + 1e-12 for f in self.faults)

    def _dynamics_snapshot(self) -> dict:
        """Everything a block changes that a monitor's rollback must rewind exactly."""
        snap = {name: (u.model.snapshot(), u.disturbance.snapshot()) for name, u in self.units.items()}
        snap["theta_axis"] = None if self.theta_axis is None else self.theta_axis.snapshot()
        return snap

    def _dynamics_restore(self, snap: dict) -> None:
        for name, u in self.units.items():
            u.model.restore(snap[name][0], keep_clock=False)
            u.disturbance.restore(snap[name][1])
        if self.theta_axis is not None:
            self.theta_axis.restore(snap["theta_axis"])

    def _run_block(self, w: np.ndarray, winding: bool = False) -> dict:
        """Advance both units by the block of commanded shaft rates ``w`` [rad/s].

        The product spool's actual motion is the theta axis's (when the model's machine
        disturbances are on); the active unit takes its fiber, its feedforward signal
        (the profile's acceleration, or the analog circuit's from the theta command) and
        its load cell's fiber-borne vibration and jog rings (``winding``: the traverse
        jogs once per revolution); every load cell reads its rest noise, the carried unit's
        also the spinning shaft's vibration.
        """
        dist = self.unit_model.disturbances
        theta = self.shaft.angle + np.cumsum(w) * self.dt - w * self.dt   # angle at each period's start
        if self.theta_axis is not None and w.shape[0]:
            _, omega, command = self.theta_axis.advance(theta, w)
        else:
            omega, command = w, None
        active = self.active_unit()
        out = {}
        for name, u in self.units.items():
            u.configure_channel(self._channel_cal(name))
            is_active = name == active
            fs = self._fiber_speed(name, omega)
            # the carried unit stands on the positioning system by the spinning shaft; a unit
            # riding a clamp or parked reads its rest noise (what the ride-break monitor's
            # thresholds are set for, faults.ride_noise_std_g)
            near = dist.enabled and u.coupled
            fiber = near and is_active and not u.model.broken   # the vibration comes through the fiber
            noise = u.disturbance.samples(omega, theta, spinning=near, fiber=fiber, jogging=near and is_active and winding)
            out[name] = u.model.advance(self._settings_of(u), fs, self.decim, ff=self._feedforward(fs, command, u.unit_model, w if is_active else None),
                                        disturbance=noise)
        return out

    def _unit_model_of(self, name: str) -> SupplyUnitModel:
        """The unit model with the controller set unit ``name`` selects in the machine file."""
        try:
            return self.unit_model.with_controller(self.p.units[name].controller)
        except ValueError as exc:
            raise InputError(f"machine file: units.{name}.controller: {exc}") from None

    def _feedforward(self, fiber_speed: np.ndarray, command: np.ndarray | None, unit_model: SupplyUnitModel,
                     w_ref: np.ndarray | None = None) -> np.ndarray | None:
        """The feedforward signal of a unit (running ``unit_model``) taking ``fiber_speed``
        (None: the model's software feedforward from the fiber speed itself); ``w_ref``: the
        shaft's commanded speed [rad/s] per period, for the feedforward from the theta command."""
        ffc = unit_model.controller.feedforward
        if ffc.source == "theta_reference" and w_ref is not None and np.any(fiber_speed):
            from fogwind.tension.theta_feedforward import feedforward_from_theta_reference

            return feedforward_from_theta_reference(w_ref, self.dt, self.shaft.coil_radius, unit_model.plant)
        if ffc.source != "theta_command" or command is None or not np.any(fiber_speed):
            return None
        ax = self.unit_model.disturbances.theta_axis
        return ffc.analog_gain * fiber_acceleration_from_theta_command(command, ax.inertia_kgm2, self.shaft.coil_radius)

    def _measured(self, name: str, reading_N: np.ndarray, theta: np.ndarray, w_dps: np.ndarray) -> np.ndarray:
        u = self.units[name]
        rotating = self._rotating(name)
        return u.measured_g(units.n_to_gf(reading_N), theta - math.pi / 2 if rotating else None,
                            w_dps if rotating else None)

    def _rotating(self, name: str) -> bool:
        """The unit rides the shaft: clamped, not held by the coupler."""
        u = self.units[name]
        return u.clamp is not None and not u.coupled

    def _readings(self, blocks: dict, w: np.ndarray) -> dict:
        """The 500 Hz samples of a block as the sensors give them: ``idx`` (control periods
        into the block), ``theta`` and ``w_dps`` there, and per unit the true tension
        ``true_g`` and the load cell ``load_cell_g`` (noise drawn once: the monitors and
        the signals see the same reading)."""
        ang = self.shaft.angle + np.cumsum(w) * self.dt
        idx = self._signal_index(w.shape[0])
        L = min([idx.shape[0]] + [b.trace_N.shape[0] for b in blocks.values()]
                + [b.meas_trace_N.shape[0] for b in blocks.values()])
        idx = idx[:L]
        theta, w_dps = ang[idx], units.rads_to_dps(w[idx])
        out = {"idx": idx, "theta": theta, "w_dps": w_dps, "end_angle": float(ang[-1]) if w.shape[0] else None}
        for name, b in blocks.items():
            tg = units.n_to_gf(b.trace_N[:L])
            out[name] = {"true_g": tg, "load_cell_g": self._measured(name, b.meas_trace_N[:L], theta, w_dps)}
        return out

    def _commit(self, blocks: dict, w: np.ndarray, record: dict, readings: dict | None = None) -> None:
        m = w.shape[0]
        for name, b in blocks.items():
            r = record[name]
            r[0] = min(r[0], units.n_to_gf(b.tension_min_N))
            r[1] = max(r[1], units.n_to_gf(b.tension_max_N))
            r[3] = min(r[3], units.n_to_gf(b.segment1_min_N))
        if m == 0:
            return
        if self.signal_sink is not None:
            rd = readings = readings if readings is not None else self._readings(blocks, w)
            idx = rd["idx"]
            L = idx.shape[0]
            sig = {"t_s": self.time_s + idx * self.dt, "theta_rad": rd["theta"], "shaft_dps": rd["w_dps"]}
            for name, b in blocks.items():
                sig[f"tension_{name}_g"] = rd[name]["true_g"]
                sig[f"load_cell_{name}_g"] = rd[name]["load_cell_g"]
                sig[f"dancer_{name}_mm"] = units.m_to_mm(b.dancer_trace_m[:L])
                spool = b.spool_trace_rads
                sig[f"spool_{name}_rads"] = spool[:L] if spool is not None else np.full(L, math.nan)
            self.signal_sink(sig)
        self.shaft.angle = (float(readings["end_angle"]) if readings is not None
                            else float(self.shaft.angle + np.cumsum(w)[-1] * self.dt))
        self.time_s += m * self.dt
        self.step += m

    def _signal_index(self, m: int) -> np.ndarray:
        """Indices in a block of ``m`` periods of the 500 Hz samples (global step multiples)."""
        return np.arange((-self.step) % self.decim, m, self.decim)

    def _monitor(self, blocks: dict, w: np.ndarray, m: int, readings: dict):
        """Earliest detection in this block: (sample index, kind, target, onset time) or None."""
        fp = self.p.faults
        tp = self.p.tension
        best = None
        sample_dt = self.dt * self.decim

        def consider(k, kind, target, onset):
            nonlocal best
            k = min(max(k, 0), m)
            if best is None or k < best[0]:
                best = (k, kind, target, onset)

        for t_det, kind, target, onset in self._pending_detect:
            if t_det < self.time_s + m * self.dt:
                consider(int(math.ceil((t_det - self.time_s) / self.dt - 1e-9)), kind, target, onset)
        L = readings["idx"].shape[0]
        for name, b in blocks.items():
            meas = readings[name]["load_cell_g"]
            slack = meas < tp.min_tension_g
            if self._rotating(name):   # the eq.-5 residual: a lower slack level, and the collapse itself
                bound = fl.ride_residual_bound_g(readings["w_dps"], self.p.ride_load_cell, fp)
                slack = meas < tp.min_tension_g - bound
                lag = fl.collapse_lag(fp, sample_dt)
                key = (name, "collapse_history")
                drop, self._monitor_runs[key] = fl.collapse_mask(meas, self._monitor_runs.get(key, meas[:0]), lag,
                                                                 fp.fiber_break_drop_g)
                slack = slack | drop
            checks = [
                ("load_cell_nan", np.isnan(meas), fp.detect_nan_s),
                ("load_cell_saturation", np.abs(meas) >= fp.load_cell_full_scale_g, fp.detect_saturation_s),
                ("load_cell_stuck", np.concatenate([[False], np.diff(meas) == 0.0]), fp.detect_stuck_s),
                ("fiber_break", slack, fp.detect_fiber_break_s),
                ("over_tension", meas > tp.max_tension_g, fp.detect_fiber_break_s),
                ("dancer_end_stop", (b.dancer_trace_m[:L] <= self.unit_model.plant.travel_min + fl.END_STOP_MARGIN_M)
                 | (b.dancer_trace_m[:L] >= self.unit_model.plant.travel_max - fl.END_STOP_MARGIN_M),
                 fp.detect_end_stop_s),
            ]
            for kind, mask, latency in checks:
                key = (name, kind)
                need = max(1, int(math.ceil(latency / sample_dt)))
                i, run = fl.first_run(mask, need, self._monitor_runs.get(key, 0))
                self._monitor_runs[key] = run
                if i >= 0:
                    onset_i = i - need + 1
                    onset = self.time_s + onset_i * sample_dt
                    consider((i + 1) * self.decim, kind, name, onset)
        return best

    def _react(self, kind: str, target: str | None, onset: float, w0: float, motion: _Motion, k: int,
               swept: float, label: str) -> None:
        """Bring the machine to its safe state after detecting ``kind``; raise FaultStop."""
        t_detect = self.time_s
        for f in self.faults:
            if f.applied and f.kind == kind:
                onset = min(onset, f.at_s) if kind in ("detection_lost", "axis_drive_fault", "emergency_stop") else onset
        # while the shaft decelerates, a unit whose brake is off holds its present tension
        # open loop (spool and dancer biases that balance it; no load cell needed); braking
        # it at once would let the fiber drawn during the stop slacken the spool side
        for u in self.units.values():
            if not u.settings.brake:
                e_s, e_d = u.model.holding_commands(False)
                u.settings = UnitSettings(brake=False, supply_bias_Nm=e_s, dancer_bias_N=e_d)
        # controlled stop of the shaft; the axes stop with it (wind) or at their own decel (move)
        stop = self._stop_profile(w0)
        axes_stop = 0.0
        if motion.kind == "wind":
            x_stop = motion.start["x"] + motion.x_per_rad * (swept + float(np.sum(stop)) * self.dt)
            self.axes["x"].set_commanded(x_stop)
            axes_stop = stop.shape[0] * self.dt
        elif motion.kind == "move" and motion.profile is not None:
            t_move = k * self.dt
            prof = motion.profile
            s_now = float(prof.position(t_move))
            v_now = float(prof.velocity(t_move))
            s_stop = min(1.0, s_now + v_now**2 / (2 * prof.accel)) if prof.accel > 0 else s_now
            axes_stop = v_now / prof.accel if prof.accel > 0 else 0.0
            for n, d in motion.deltas.items():
                if d != 0.0:
                    self.axes[n].set_commanded(motion.start[n] + d * s_stop)
        self.fault = {"kind": kind}   # monitors off while stopping
        stop_record = {n: [math.inf, -math.inf, "OFF", math.inf] for n in self.units}
        self._run_stop(stop, stop_record)
        self.shaft.speed = 0.0
        rest = max(axes_stop - stop.shape[0] * self.dt, 0.0) + self.p.faults.brake_engage_s
        # at rest: units OFF with their bias (brakes on)
        for name, u in self.units.items():
            old = u.state
            u.state = S.OFF
            u.settings = u.phases(S.OFF, self._channel_cal(name))[-1].settings
            if old != S.OFF:
                self._emit("tension_state", unit=name, old=old.value, new="OFF", forced_by=kind,
                           tension_g=units.n_to_gf(u.model.tension_N()))
        self._run_stop(np.zeros(_n(rest, self.dt)), stop_record)
        self._record(f"{label} (stop after {kind})", stop_record)
        if kind == "emergency_stop":
            for ax in self.axes.axes.values():
                ax.disable()
        t_safe = self.time_s
        sh_max = self.shaft.max_speed / self.shaft.max_accel
        ax_max = max(ax.max_speed / ax.max_accel for ax in self.axes.axes.values())
        bound = fl.safe_state_bound(kind, self.p.faults, sh_max, ax_max, self.dt * self.decim)
        injected = [f.at_s for f in self.faults if f.applied and f.kind == kind]
        report = {"kind": kind, "target": target, "action": label,
                  "injected_s": injected[-1] if injected else None, "onset_s": onset, "detected_s": t_detect,
                  "safe_s": t_safe, "time_to_safe_s": t_safe - onset, "bound_s": bound,
                  "within_bound": t_safe - onset <= bound + 1e-9,
                  "theta_deg": units.rad_to_deg(self.shaft.angle)}
        self.fault = report
        self._emit("fault", **{("fault" if k == "kind" else k): v for k, v in report.items()})
        self._emit("safe_state", fault=kind, shaft_dps=0.0, units={n: "OFF" for n in self.units},
                   brakes_on=all(u.settings.brake for u in self.units.values()))
        raise FaultStop(report)

    def _run_stop(self, omega: np.ndarray, record: dict) -> None:
        if omega.shape[0] == 0:
            return
        blocks = self._run_block(omega)
        self._commit(blocks, omega, record)

    def _record(self, label: str, record: dict) -> None:
        for name, (lo, hi, state, lo1) in record.items():
            if math.isfinite(lo):
                self.tension_record.append({"action": label, "unit": name, "state": state,
                                            "state_after": self.units[name].state.value,
                                            "min_g": lo, "max_g": hi, "segment1_min_g": lo1})


def _held(omega: np.ndarray, pos: int, motion: _Motion, dt: float) -> np.ndarray:
    """A wind's shaft rates held at period ``pos``: what ran, then a stop at the wind's
    acceleration (``motion.held`` set), unless the wind would end sooner by itself."""
    w0 = float(omega[pos - 1]) if pos > 0 else 0.0
    stop = np.linspace(w0, 0.0, _n(w0 / motion.hold_accel, dt) + 1)[1:] if motion.hold_accel > 0 else np.zeros(0)
    if motion.held or float(np.sum(omega[pos:])) <= float(np.sum(stop)):
        return omega
    motion.held = True
    return np.concatenate([omega[:pos], stop])


def _wrap(angle: float) -> float:
    """Angle wrapped to (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


def _n(seconds: float | None, dt: float) -> int:
    return max(0, int(round((seconds or 0.0) / dt)))

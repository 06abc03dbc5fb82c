"""The twin's state: its parts and flags, what they say about each other, and checkpoints.

One :class:`TwinState` holds everything the twin's parts share: the positioning system,
the main shaft, the two ride clamps, the wiring, the two supply units (each with its
tension model), the theta axis, the machine flags (powered, faulted, e-stop), the
scheduled faults, machine time and the event sink. Its queries (which unit pays out, which
channel a unit is on, whether a clamp detects a unit) change nothing; :meth:`checkpoint`
and :meth:`restore` take and put back the whole state; :meth:`status` is what an operator
display shows, in user units.

Initial layout (the operator has loaded the machine): unit A on the positioning
system's coupler, unit B clamped on ride clamp 2, both in OFF, the relay board off
(ring 1 -> channel A, ring 2 -> channel B), coil build 0, nothing homed.
"""

from __future__ import annotations

import copy
import math
from typing import Any, Callable, Mapping

import numpy as np

from fogwind import units
from fogwind.errors import InputError
from fogwind.machine import faults as fl
from fogwind.machine.axes import PositioningSystem
from fogwind.machine.events import EventSink, ListSink, make_event
from fogwind.machine.geometry import UnitShape
from fogwind.machine.params import MachineParams, UnitCalibration, load_machine_params
from fogwind.machine.refusals import Refusal
from fogwind.machine.ride_clamp import RideClamp
from fogwind.machine.shaft import Shaft
from fogwind.machine.supply_unit import SupplyUnit
from fogwind.machine.wiring import Wiring, ring_of_clamp
from fogwind.tension.machine_disturbances import ThetaAxisMotion
from fogwind.tension.unit_model import SupplyUnitModel, load_unit_model
from fogwind.vocabulary import UNIT_NAMES

CHUNK_S = 1.0            # default monitor block length [s] (a detection rolls back to its exact sample)
SIGNAL_RATE_HZ = 500.0   # decimated signal rate (thesis DAQ)
POSE_TOL_M = 0.5e-3
POSE_TOL_RAD = units.deg_to_rad(0.2)


class TwinState:
    """Everything the twin's parts share (module docstring); parameters as :class:`~fogwind.machine.twin.Twin`'s."""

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
        self.shaft = Shaft(self.p.shaft)
        self.clamps = {1: RideClamp(1, self.p.ride_clamp), 2: RideClamp(2, self.p.ride_clamp)}
        self.wiring = Wiring(self.p.wiring)
        self.units = {n: SupplyUnit(n, self.p, np.random.default_rng(seed + 1 + i), self.unit_model_of(n),
                                    tension_model, seed_offset=seed * 16 + i)
                      for i, n in enumerate(UNIT_NAMES)}
        dist = self.unit_model.disturbances
        self.theta_axis = (ThetaAxisMotion(dist.theta_axis, self.dt, mode=dist.shaft_mode, seed=dist.seed, seed_offset=seed)
                           if dist.enabled else None)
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
        self.monitor_runs: dict[tuple[str, str], Any] = {}  # debounce runs, collapse history
        self.pending_detect: list[tuple[float, str, str | None, float]] = []
        self.safe_point: Callable[[], bool] | None = None
        # initial layout
        self.units["A"].coupled = True
        self.units["B"].clamp = 2
        self.clamps[2].close("B", self.shaft.coil_radius)

    def unit_model_of(self, name: str) -> SupplyUnitModel:
        """The unit model with the controller set unit ``name`` selects in the machine file."""
        try:
            return self.unit_model.with_controller(self.p.units[name].controller)
        except ValueError as exc:
            raise InputError(f"machine file: units.{name}.controller: {exc}") from None

    # ---------------------------------------------------------------- events, refusals
    def emit(self, kind: str, **fields: Any) -> None:
        """Send an event stamped with machine time [s] to the sink."""
        self.sink.emit(make_event(self.time_s, kind, **fields))

    def refuse(self, action: str, reason: str):
        """Log a refusal of ``action`` and raise :class:`~fogwind.machine.refusals.Refusal` (nothing moved)."""
        self.emit("refusal", action=action, reason=reason)
        raise Refusal(action, reason)

    def check(self, action: str, reason: str | None) -> None:
        """Refuse ``action`` if an interlock check gave a ``reason``."""
        if reason:
            self.refuse(action, reason)

    def unit(self, action: str, name: str) -> SupplyUnit:
        """The supply unit ``name``, or a refusal of ``action`` naming an unknown one."""
        if name not in self.units:
            self.refuse(action, f"unknown unit {name!r} (A or B)")
        return self.units[name]

    def reset_learning(self, reason: str, names: tuple[str, ...] | None = None) -> None:
        """Clear the learning controllers' memories of units ``names`` (default: both): what
        repeated each turn no longer will (``reason``: a layer, a swap, a state change). Each
        memory that held something is logged as a ``learning_reset`` event."""
        for n in names or tuple(self.units):
            held = self.units[n].model.reset_learning()
            if held is not None:
                self.emit("learning_reset", unit=n, reason=reason, **held)

    # ---------------------------------------------------------------- who is where
    def carried_unit(self) -> str | None:
        """The unit on the positioning system's coupler (clamped or not), or None."""
        return next((n for n, u in self.units.items() if u.coupled), None)

    def active_unit(self) -> str | None:
        """The unit paying out: carried by the positioning system and not clamped."""
        return next((n for n, u in self.units.items() if u.coupled and u.clamp is None), None)

    def riding_units(self) -> list[str]:
        """The units on a ride clamp that the coupler does not hold (they turn with the shaft)."""
        return [n for n, u in self.units.items() if u.clamp is not None and not u.coupled]

    def rotating(self, name: str) -> bool:
        """The unit rides the shaft: clamped, not held by the coupler."""
        u = self.units[name]
        return u.clamp is not None and not u.coupled

    def path_of(self, unit: str) -> str:
        """How the unit is connected: its clamp's slip ring, or the coupler (``"head"``)."""
        u = self.units[unit]
        return ring_of_clamp(u.clamp) if u.clamp is not None else "head"

    def channel_of(self, unit: str) -> str:
        """The control channel (``"A"``/``"B"``: load-cell compensation, gains) ``unit`` is wired to."""
        riding = [ring_of_clamp(self.units[n].clamp) for n in self.riding_units() if n != unit]
        return self.wiring.board.channel_of(self.path_of(unit), riding[0] if riding else None)

    def channel_cal(self, unit: str) -> UnitCalibration:
        """The calibration of the channel ``unit`` is wired to."""
        return self.p.units[self.channel_of(unit)]

    def at_pose(self, target: Mapping[str, float]) -> bool:
        """The commanded pose is within 0.5 mm / 0.2 deg of ``target`` (SI) on each named axis."""
        pose = self.axes.pose()
        for n, v in target.items():
            tol = POSE_TOL_M if self.axes[n].kind == "linear" else POSE_TOL_RAD
            if abs(pose[n] - v) > tol:
                return False
        return True

    def faults_due_now(self) -> bool:
        """A scheduled fault's time has come and it is not applied yet."""
        return any(not f.applied and f.at_s <= self.time_s + 1e-12 for f in self.faults)

    # ---------------------------------------------------------------- checkpoints, status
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
        self.emit("checkpoint", label=label)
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
            name = us.get("controller", self.units[n].controller)
            if name != self.units[n].controller:   # a controller command ran before the checkpoint
                self.units[n].switch_controller(name, self.unit_model.with_controller(name))
            self.units[n].restore(us)
            self.units[n].jammed = False
            self.units[n].model.set_clock(self.step)
        if self.theta_axis is not None:
            self.theta_axis.restore({"theta": self.shaft.angle, "omega": 0.0})   # at rest where the shaft is
        self.wiring.board.coils.update(s["relays"])
        self.wiring.board.powered, self.wiring.board.charged = s["board"]["powered"], s["board"]["charged"]
        self.wiring.jumper_ok = {n: True for n in UNIT_NAMES}
        self.faults, self.fault, self.estop = [], None, False
        self.pending_detect.clear()
        self.monitor_runs.clear()
        self.emit("restored", label=s.get("label", ""))

    def status(self, detected: Callable[[int], bool]) -> dict[str, Any]:
        """Everything an operator display shows, in user units (mm, deg, dps, g);
        ``detected(clamp)``: the clamp's detection input (:meth:`TwinGeometry.detected`)."""
        return {
            "time_s": self.time_s, "powered": self.powered, "fault": self.fault,
            "axes": {n: {"position": ax.user_value(ax.encoder_reading), "homed": ax.homed, "enabled": ax.enabled,
                         "faulted": ax.faulted} for n, ax in self.axes.axes.items()},
            "shaft": {"theta_deg": units.rad_to_deg(self.shaft.angle), "speed_dps": units.rads_to_dps(self.shaft.speed),
                      "coil_build_mm": units.m_to_mm(self.shaft.coil_build),
                      "hub_radius_mm": units.m_to_mm(self.shaft.hub_radius),
                      "coil_radius_mm": units.m_to_mm(self.shaft.coil_radius)},
            "clamps": {i: {"closed": c.closed, "unit": c.unit, "detected": detected(i)} for i, c in self.clamps.items()},
            "units": {n: {"state": u.state.value, "coupled": u.coupled, "clamp": u.clamp, "channel": self.channel_of(n),
                          "tension_g": units.n_to_gf(u.model.tension_N()), "dancer_mm": units.m_to_mm(u.model.dancer_m()),
                          "brake": bool(u.settings.brake)} for n, u in self.units.items()},
            "relays_swapped": self.wiring.board.ride_swapped,
        }


def n_periods(seconds: float | None, dt: float) -> int:
    """Control periods of length ``dt`` [s] in ``seconds`` (rounded; None: 0)."""
    return max(0, int(round((seconds or 0.0) / dt)))


def wrap(angle: float) -> float:
    """Angle wrapped to (-pi, pi] [rad]."""
    return math.atan2(math.sin(angle), math.cos(angle))

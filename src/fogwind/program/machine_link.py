"""The :class:`~fogwind.machine.backend.Backend` on the digital twin.

The interpreter speaks the Backend protocol: SI and program terms (``position A ride``,
``layer ...``); the twin's operator methods (:class:`fogwind.machine.twin.Twin`) speak
user units and its own poses (``goto dock1``, ``wind(turns, speed_dps, ...)``), as the
console's manual commands do. This link translates (units through :mod:`fogwind.units`), keeps
the winding parameters the parameter commands set (the machine's ``wind`` takes them
per call), tells the machine the coil build as layers are wound (the ride clamps'
height follows it), mounts the coil's product spool (``spool``: the hub radius the
fiber speed and every radius-dependent interlock use), keeps the last checkpoint's
machine snapshot (with the link's own parameters, so a resumed run winds on at the
program's speed and coil build), turns the machine's
:class:`~fogwind.machine.refusals.FaultStop` into :class:`MachineFault`, and finishes a
wind the machine held at a safe point (:class:`~fogwind.machine.refusals.WindHeld`, a
pause) once its ``on_hold`` handler says to go on (or raises :class:`CommandAborted`).
Refusals pass through unchanged (they are :class:`fogwind.errors.FogwindError`).

Given the run's placement (``placed``, :func:`fogwind.program.wound_coil.placed_turns`:
the coil spec's pitch strategy on its fiber), a ``layer`` command winds the turns the
placement places in that layer, where it places them, instead of the plan's count (adaptive
pitch turns around where no turn fits; a half's last layer winds until its fiber is used),
and the coil's last layer command then winds the rest layers that take the top half's
remaining fiber.
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Any

from fogwind import units
from fogwind.machine.backend import Backend, CommandAborted, HoldHandler, MachineFault, MachineRefusal
from fogwind.machine.refusals import FaultStop, WindHeld
from fogwind.machine.tension_states import BRAKED
from fogwind.vocabulary import UNIT_NAMES

OWN_CLAMP = {"A": 1, "B": 2}
BRAKED_STATES = frozenset(s.value for s in BRAKED)
ESTOP_SETTLE_S = 0.5     # machine time after the e-stop's detection latency to let its stop finish [s]
DEFAULT_LAYER_PITCH_MM = 0.15  # radial build of a layer before a second layer shows it
#: what the link keeps between commands (the machine's wind takes it per call); checkpoints store it
LINK_PARAMETERS = ("speed_dps", "slow_speed_dps", "accel_dps2", "jog_zone_deg", "first_radius_m", "last_radius_m")


def placed_windings(placed: Any, index: int, unit: str, pitch: float | None) -> list[tuple] | None:
    """What the run's placement (``placed``, a PlacedTurns) winds for layer ``index`` paid out by
    ``unit``: ``(radius [m], turns, step [m along x per turn, signed], x_start [m from the spool's
    mid-plane, the first turn's centre])`` for the layer and, after the coil's last layer, the top
    half's rest layers; None: the placement does not place this layer (wind the program's turns).
    A layer whose half's fiber ran out before it has no winding."""
    layer = placed.layers.get(index) if placed is not None else None
    if layer is None or layer.half != unit:
        return None
    out = []
    for pl, pl_pitch in [(layer, pitch)] + [(rest, None) for rest in placed.rest_after.get(index, [])]:
        if pl.turns == 0:
            continue
        x0, x1 = pl.x_first_m, pl.x_last_m
        step = (x1 - x0) / (pl.turns - 1) if pl.turns > 1 else (1 if pl.direction == "+x" else -1) * (pl_pitch or 0.0)
        out.append((pl.radius_m, pl.turns, step, x0 - 0.5 * placed.width_m))
    return out


class MachineLink(Backend):
    """Implements :class:`fogwind.machine.backend.Backend` on the twin (each method as the
    protocol documents it).

    Parameters
    ----------
    machine
        The :class:`~fogwind.machine.twin.Twin` (or anything with its operator methods).
    power_on
        Initialise the machine (its DIO start-up) before the first command.
    placed
        The run's placement (:class:`fogwind.program.wound_coil.PlacedTurns`): ``layer``
        commands wind its turns; None: the program's turns.
    """

    def __init__(self, machine: Any, power_on: bool = True, placed: Any = None):
        self.machine = machine
        #: asked whether to go on after the machine held a wind (None: nobody to ask, the run aborts)
        self.on_hold: HoldHandler | None = None
        self.placed = placed  # a PlacedTurns (program.wound_coil), or None: the program's turns
        self.speed_dps = 90.0
        self.slow_speed_dps = 30.0
        self.accel_dps2: float | None = None
        self.jog_zone_deg = 25.0
        self.first_radius_m: float | None = None
        self.last_radius_m: float | None = None
        self.snapshot: dict | None = None
        self.last_fault: dict | None = None
        if power_on:
            with self._faults():
                machine.power_on()

    @contextmanager
    def _faults(self):
        try:
            yield
        except FaultStop as exc:
            self.last_fault = exc.report
            raise MachineFault(str(exc)) from None

    def _status(self, unit: str) -> dict:
        return self.machine.status()["units"][unit]

    def now(self) -> float:
        return float(self.machine.time_s)

    # positioning -----------------------------------------------------------------
    def home(self, axes: str | None) -> None:
        with self._faults():
            self.machine.home(None if axes in (None, "all") else [axes])

    def move(self, x, y, z, a, b) -> None:
        targets = {n: units.m_to_mm(v) for n, v in (("x", x), ("y", y), ("z", z)) if v is not None}
        targets.update({n: units.rad_to_deg(v) for n, v in (("a", a), ("b", b)) if v is not None})
        with self._faults():
            self.machine.move(targets)

    def position(self, unit: str, pose: str) -> None:
        """payout: the coupler (carrying ``unit``) to the active pose; ride: to ``unit``'s ride clamp."""
        st = self._status(unit)
        if pose == "payout":
            if not st["coupled"]:
                raise MachineRefusal(f"position {unit} payout: unit {unit} is not on the positioning system")
            target = "active"
        else:
            target = f"dock{st['clamp'] or OWN_CLAMP[unit]}"
        with self._faults():
            self.machine.goto(target)

    # supply units, clamps, wiring -----------------------------------------------------
    def set_tension_state(self, unit: str, state: str) -> None:
        with self._faults():
            self.machine.set_tension_state(unit, state)

    def clamp(self, unit: str, ride: int | None) -> None:
        if ride is not None:
            docks = self.machine.poses()
            here = self.machine.status()["axes"]
            at = [i for i in (1, 2) if all(abs(here[n]["position"] - v) < 0.5 for n, v in docks[f"dock{i}"].items())]
            if at and at[0] != ride:
                raise MachineRefusal(f"clamp {unit} ride={ride}: unit {unit} is docked at clamp {at[0]}")
        with self._faults():
            self.machine.clamp(unit)

    def unclamp(self, unit: str) -> None:
        with self._faults():
            self.machine.unclamp(unit)

    def couple(self, unit: str) -> None:
        with self._faults():
            self.machine.couple(unit)

    def decouple(self, unit: str) -> None:
        with self._faults():
            self.machine.decouple(unit)

    def set_brake(self, unit: str, engaged: bool) -> None:
        """The brake follows the tension state on this machine: accept what holds, refuse the rest."""
        state = self._status(unit)["state"]
        if (state in BRAKED_STATES) != engaged:
            how = "OFF or RIDE" if engaged else "PASSIVE or ACTIVE"
            raise MachineRefusal(f"brake {unit} {'on' if engaged else 'off'}: the brake follows the tension "
                                 f"state (unit {unit} is {state}); set tension {unit} {how}")

    def switch_relays(self, switched: bool) -> None:
        with self._faults():
            self.machine.set_ride_relays(switched)

    # main shaft ---------------------------------------------------------------------------
    def _wind(self, turns: float, pitch_mm: float, first_turn_x_mm: float | None = None) -> None:
        zone = (0.0, self.jog_zone_deg, self.slow_speed_dps) if self.slow_speed_dps < self.speed_dps else None
        with self._faults():
            try:
                self.machine.wind(turns, self.speed_dps, self.accel_dps2, pitch_mm, zone, first_turn_x_mm)
            except WindHeld as held:
                self._finish_held(held, turns, zone)

    def _finish_held(self, held: Any, turns: float, zone: tuple | None) -> None:
        """A wind the machine held at a safe point: ask :attr:`on_hold`, then wind the turns left
        from where x stopped, at the same x traverse per turn (held again as often as asked)."""
        while True:
            done = {"action": held.action, "turns": float(turns), "turns_wound": float(turns) - held.turns_left,
                    "turns_left": held.turns_left}
            if self.on_hold is None or not self.on_hold(done):
                raise CommandAborted(f"{held.action}: aborted after {done['turns_wound']:.2f} turns")
            try:
                self.machine.wind(held.turns_left, self.speed_dps, self.accel_dps2,
                                  held.dx_left_mm / held.turns_left, zone, None)
                return
            except WindHeld as again:
                held = again

    def wind_turns(self, turns: float, direction: int, pitch: float | None) -> None:
        self._wind(turns, direction * units.m_to_mm(pitch or 0.0))

    def wind_layer(self, index: int, unit: str, configuration: str, direction: int, turns: int,
                   radius: float, s_start: float, s_end: float, pitch: float | None,
                   x_start: float | None = None) -> None:
        """Wind the layer with ``unit`` paying out; the coil build follows the layer radii.
        With ``x_start`` the layer's turns run from there (its first turn's centre) to
        ``x_start + direction pitch (turns - 1)``: flange to flange on a compiled program.
        With the run's placement, the placement's turns of the layer (and, after the coil's
        last layer, the top half's rest layers)."""
        st = self._status(unit)
        if not st["coupled"] or st["clamp"] is not None:
            raise MachineRefusal(f"layer {index}: unit {unit} must pay out but is not on the positioning "
                                 f"system in the payout position (swap first)")
        windings = placed_windings(self.placed, index, unit, pitch)
        if windings is None:
            self._wind_at(radius, turns, direction * (pitch or 0.0), x_start)
            return
        for w_radius, w_turns, step, first_x in windings:
            self._wind_at(w_radius, w_turns, step, first_x)

    def _wind_at(self, radius: float, turns: float, step: float, x_start: float | None) -> None:
        """Wind ``turns`` at ``radius`` [m], ``step`` [m] along x per turn (signed), from the first
        turn's centre ``x_start`` [m from the mid-plane] (None: where x is); the coil build follows."""
        if self.first_radius_m is None:
            self.first_radius_m = radius
        layer_pitch = (radius - self.last_radius_m) if self.last_radius_m not in (None, radius) else None
        with self._faults():
            self.machine.set_coil_build(max(0.0, units.m_to_mm(radius - self.first_radius_m)))
        self._wind(turns, units.m_to_mm(step), None if x_start is None else units.m_to_mm(x_start))
        built = units.m_to_mm(radius - self.first_radius_m) + (
            units.m_to_mm(layer_pitch) if layer_pitch else DEFAULT_LAYER_PITCH_MM)
        self.last_radius_m = radius
        with self._faults():
            self.machine.set_coil_build(max(0.0, built))

    def dwell(self, time: float) -> None:
        with self._faults():
            self.machine.dwell(time)

    def checkpoint(self, label: str) -> None:
        """Keep the machine's snapshot, with its control-period counter (a resumed twin
        then goes on on the same 500 Hz sample grid) and the link's parameters."""
        self.snapshot = self.machine.checkpoint(label)
        if hasattr(self.machine, "step"):
            self.snapshot["step"] = int(self.machine.step)
        self.snapshot["link"] = {k: getattr(self, k) for k in LINK_PARAMETERS}

    def restore_parameters(self, snapshot: dict) -> None:
        """Take the link's parameters back from a checkpoint snapshot (a resumed run)."""
        for k, v in (snapshot.get("link") or {}).items():
            if k in LINK_PARAMETERS:
                setattr(self, k, v)

    def inject_fault(self, kind: str, unit: str | None, axis: str | None) -> None:
        """Schedule the fault now; it strikes while the machine next advances."""
        self.machine.inject_fault(kind, None, unit or axis)

    # parameters ---------------------------------------------------------------------------
    def set_winding_speed(self, value: float) -> None:
        self.speed_dps = units.rads_to_dps(value)

    def set_slow_zone_speed(self, value: float) -> None:
        self.slow_speed_dps = units.rads_to_dps(value)

    def set_acceleration(self, value: float) -> None:
        self.accel_dps2 = units.rads_to_dps(value)

    def set_jog_zone(self, angle: float) -> None:
        self.jog_zone_deg = units.rad_to_deg(angle)

    def set_tension_setpoint(self, unit: str, value: float) -> None:
        self.machine.set_tension(unit, units.n_to_gf(value))

    def set_spool(self, radius: float, flange: float | None, width: float | None = None) -> None:
        with self._faults():
            self.machine.load_spool(units.m_to_mm(radius), None if flange is None else units.m_to_mm(flange),
                                    None if width is None else units.m_to_mm(width))

    def set_feedforward(self, unit: str, on: bool) -> None:
        with self._faults():
            self.machine.set_feedforward(unit, on)

    def set_controller(self, unit: str, name: str) -> None:
        with self._faults():
            self.machine.set_controller(unit, name)

    def set_gains(self, unit: str, kp: float, ki: float | None, kd: float | None) -> None:
        gains = {f"loop2_{k}": v for k, v in (("kp", kp), ("ki", ki), ("kd", kd)) if v is not None}
        self.machine.set_gains(unit, gains)

    # run control ---------------------------------------------------------------------------
    def emergency_stop(self, scheduled: bool = False) -> None:
        """The emergency stop on a machine that is not advancing: scheduled now (``scheduled``: it
        already is), then the machine runs until its monitor has stopped it (the stop's detection
        latency and :data:`ESTOP_SETTLE_S`); raises :class:`MachineFault`. A machine an emergency
        stop already stopped is left as it is."""
        from fogwind.machine.faults import detection_latency

        if (self.machine.fault or {}).get("kind") == "emergency_stop":
            return
        if not scheduled:
            self.machine.inject_fault("emergency_stop")
        self.dwell(detection_latency("emergency_stop", self.machine.p.faults) + ESTOP_SETTLE_S)

    def safe_stop(self, reason: str) -> None:
        """Stop the shaft under control and drop both units to OFF (brakes on, bias kept)."""
        with self._faults():
            self.machine.stop_shaft()
            for unit in UNIT_NAMES:
                self.machine.set_tension_state(unit, "OFF")

"""The digital twin of the winder, with the operator's methods in user units (mm, deg, dps, g).

Programs run on it through :class:`fogwind.program.machine_link.MachineLink`, the
:class:`~fogwind.machine.backend.Backend` (SI) on the twin; the console's manual commands
call these methods directly.

:class:`Twin` is a facade over parts with one job each:

=====================================================  =====================================
:class:`~fogwind.machine.twin_state.TwinState`          the parts and flags, who is where,
                                                       checkpoints, status
:mod:`~fogwind.machine.twin_geometry`                   poses, obstacles, the guide wheel's
                                                       reach
:mod:`~fogwind.machine.twin_checks`                     the interlocks, as pure checks that
                                                       return a reason
:mod:`~fogwind.machine.twin_motion`,                    the actions: validate, check, plan,
:mod:`~fogwind.machine.twin_units`,                     run
:mod:`~fogwind.machine.twin_shaft`
:class:`~fogwind.machine.twin_stepper.Stepper`          the time loop, block by block
:class:`~fogwind.machine.twin_monitors.FaultMonitor`    faults, the monitors, the fault
                                                       reaction
=====================================================  =====================================

Every action checks its interlocks first (a refusal leaves everything untouched), then
runs; the safety monitors watch every block and a fault interrupts the action, brings the
machine to its safe state and raises :class:`~fogwind.machine.refusals.FaultStop`.
Initial layout: :mod:`fogwind.machine.twin_state`.
"""

from __future__ import annotations

from typing import Any, Callable, Mapping

import numpy as np

from fogwind import units
from fogwind.machine.events import EventSink
from fogwind.machine.geometry import Box
from fogwind.machine.params import MachineParams
from fogwind.machine.twin_geometry import TwinGeometry
from fogwind.machine.twin_motion import MotionActions
from fogwind.machine.twin_shaft import ShaftActions
from fogwind.machine.twin_state import CHUNK_S, TwinState
from fogwind.machine.twin_stepper import Stepper
from fogwind.machine.twin_units import UnitActions
from fogwind.tension.unit_model import SupplyUnitModel


def _state_attribute(name: str, doc: str) -> property:
    """An attribute of the twin that is its state's ``name`` (read and written through)."""
    return property(lambda self: getattr(self.state, name), lambda self, value: setattr(self.state, name, value),
                    doc=doc)


class Twin:
    """The physical digital twin (see module docstring).

    Parameters
    ----------
    params : MachineParams, optional
        Machine parameters (default: the shipped ``machine/data/machine.toml``).
    sink : EventSink, optional
        Receives every event (default: a :class:`~fogwind.machine.events.ListSink`, at :attr:`sink`).
    signal_sink : callable, optional
        Called with a dict of 500 Hz arrays after every block: ``t_s``, ``theta_rad``,
        ``shaft_dps``, ``tension_A_g``, ``tension_B_g`` (true, the load cell's segment),
        ``coil_A_g``, ``coil_B_g`` (what the coil receives: the tension at the product
        spool), ``load_cell_A_g``, ``load_cell_B_g`` (as the controller reads them),
        ``dancer_A_mm``, ``dancer_B_mm``.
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
    state, geometry, stepper : the parts (module docstring); ``stepper.monitor`` the monitors.
    """

    def __init__(self, params: MachineParams | None = None, sink: EventSink | None = None,
                 signal_sink: Callable[[dict], None] | None = None, seed: int = 0, tension_model: str = "kernel",
                 block_s: float = CHUNK_S, unit_model: SupplyUnitModel | None = None):
        self.state = TwinState(params, sink, signal_sink, seed, tension_model, block_s, unit_model)
        self.geometry = TwinGeometry(self.state)
        self.stepper = Stepper(self.state)
        self._motion = MotionActions(self.state, self.geometry, self.stepper)
        self._units = UnitActions(self.state, self.geometry, self.stepper)
        self._shaft = ShaftActions(self.state, self.geometry, self.stepper, self._motion)

    p = _state_attribute("p", "The machine parameters (:class:`~fogwind.machine.params.MachineParams`).")
    unit_model = _state_attribute("unit_model", "The supply-unit model both units run.")
    sink = _state_attribute("sink", "The event sink.")
    signal_sink = _state_attribute("signal_sink", "Called with each block's 500 Hz signals (or None).")
    safe_point = _state_attribute("safe_point", "The hold hook (class docstring) or None.")
    rng = _state_attribute("rng", "The twin's own noise generator.")
    time_s = _state_attribute("time_s", "Machine time [s]; it advances only inside the actions.")
    step = _state_attribute("step", "Control periods since the twin started.")
    dt = _state_attribute("dt", "The control period [s].")
    decim = _state_attribute("decim", "Control periods per 500 Hz signal sample.")
    block_s = _state_attribute("block_s", "Length of the blocks between monitor checks [s].")
    axes = _state_attribute("axes", "The positioning system.")
    shaft = _state_attribute("shaft", "The main shaft with the product spool.")
    clamps = _state_attribute("clamps", "The ride clamps, 1 and 2.")
    wiring = _state_attribute("wiring", "Relay board, slip rings, detection inputs.")
    units = _state_attribute("units", "The supply units, A and B.")
    theta_axis = _state_attribute("theta_axis", "The theta-axis servo (machine disturbances on) or None.")
    shape = _state_attribute("shape", "The supply unit's and coupler's boxes.")
    active_gap = _state_attribute("active_gap", "The guide wheel's gap over the coil in the payout pose [m].")
    powered = _state_attribute("powered", "The DIO card is initialised and the relay board powered.")
    faults = _state_attribute("faults", "The scheduled faults.")
    fault = _state_attribute("fault", "The fault report while faulted, else None.")
    estop = _state_attribute("estop", "The emergency stop is active.")
    tension_record = _state_attribute("tension_record", "Per action and unit: state, min/max true tension [g].")

    # ---------------------------------------------------------------- who is where, poses
    def carried_unit(self) -> str | None:
        """The unit on the positioning system's coupler, or None."""
        return self.state.carried_unit()

    def active_unit(self) -> str | None:
        """The unit paying out: carried by the positioning system and not clamped."""
        return self.state.active_unit()

    def riding_units(self) -> list[str]:
        """The units riding the shaft on a ride clamp."""
        return self.state.riding_units()

    def path_of(self, unit: str) -> str:
        """How the unit is connected: its clamp's slip ring, or the coupler (``"head"``)."""
        return self.state.path_of(unit)

    def channel_of(self, unit: str) -> str:
        """The control channel ``unit`` is wired to."""
        return self.state.channel_of(unit)

    def detected(self, clamp: int) -> bool:
        """Detection input of ``clamp`` reads 'unit present'."""
        return self.geometry.detected(clamp)

    def dock_angle(self, clamp: int) -> float:
        """Direction of the clamp's docking face at the current shaft angle [rad]."""
        return self.geometry.dock_angle(clamp)

    def dock_pose(self, clamp: int) -> dict[str, float]:
        """Coupler pose (SI) that docks a unit at ``clamp``."""
        return self.geometry.dock_pose(clamp)

    def active_pose(self, x: float = 0.0) -> dict[str, float]:
        """Payout pose (SI) at ``x`` [m]."""
        return self.geometry.active_pose(x)

    def clear_radius(self) -> float:
        """Radius at which a carried unit clears everything on the shaft [m]."""
        return self.geometry.clear_radius()

    def poses(self) -> dict[str, dict[str, float]]:
        """Named poses in user units (mm, deg): ``active``, ``dock1``, ``dock2``, ``home``."""
        return self.geometry.poses()

    def obstacles(self) -> list[Box]:
        """World boxes of everything the carried parts must not enter."""
        return self.geometry.obstacles()

    def wheel_reach(self, pose: Mapping[str, float] | None = None) -> tuple[float, float] | None:
        """The x range [m] the guide wheel's centre can take between the flanges, or None above them."""
        return self.geometry.wheel_reach(pose)

    def wheel_keep(self) -> float:
        """How far the guide wheel's centre stays from a flange face below the flange tops [m]."""
        return self.geometry.wheel_keep()

    # ---------------------------------------------------------------- start-up, clean-up
    def power_on(self, previous_cleanup: bool | None = None) -> dict[str, Any]:
        """Initialise the DIO card (the start-up flash) and power the relay board.

        ``previous_cleanup``: whether the last session ran :meth:`cleanup` (None: as
        the board's state says). If the board was live, the flash released the z brake:
        z slipped and must be homed.
        """
        st = self.state
        if previous_cleanup is not None:
            st.wiring.board.charged = not previous_cleanup
            st.wiring.board.powered = st.wiring.board.powered and not previous_cleanup
        info = st.wiring.initialise_dio()
        if info["z_slipped"]:
            st.axes["z"].slip(-units.mm_to_m(st.p.wiring.z_slip_mm))
        st.time_s += info["flash_s"]
        st.powered = True
        st.emit("dio_flash", **info)
        return info

    def cleanup(self) -> dict[str, Any]:
        """Cut relay-board power and pulse the two unused relays (thesis 3.3)."""
        st = self.state
        if st.shaft.turning:
            st.refuse("cleanup", "the main shaft is turning (stop it first)")
        info = st.wiring.cleanup()
        self.stepper.advance(np.zeros(int(round(info["discharge_s"] / st.dt))), label="cleanup", monitors=False)
        st.powered = False
        st.emit("cleanup", **info)
        return info

    # ---------------------------------------------------------------- actions (user units)
    def home(self, axes: list[str] | None = None) -> None:
        """Home ``axes`` (default all): drive to the home switches, zero the encoders."""
        self._motion.home(axes)

    def move(self, targets: Mapping[str, float]) -> None:
        """Coordinated move to ``targets`` in user units (mm, deg); other axes stay."""
        self._motion.move(targets)

    def goto(self, pose: str) -> None:
        """Go to a named pose (``active``, ``dock1``, ``dock2``, ``home``) round the shaft."""
        self._motion.goto(pose)

    def set_drive(self, axis: str, enabled: bool) -> None:
        """Enable or disable an axis drive; disabling loses its homing."""
        self._motion.set_drive(axis, enabled)

    def set_tension_state(self, unit: str, state: str) -> None:
        """Change ``unit``'s tension-control state (allowed transitions only, thesis 3.4)."""
        self._units.set_tension_state(unit, state)

    def set_tension(self, unit: str, tension_g: float) -> None:
        """Set tension for ACTIVE [g]; within [set_tension_min_g, set_tension_max_g]."""
        self._units.set_tension(unit, tension_g)

    def set_ride_tension(self, unit: str, tension_g: float) -> None:
        """Open-loop RIDE_ACTIVE tension [g] (applied at the next RIDE_ACTIVE entry)."""
        self._units.set_ride_tension(unit, tension_g)

    def set_gains(self, unit: str, gains: Mapping[str, float]) -> None:
        """Override loop gains (``loop1_kp`` ... ``loop2_kd``) of ``unit``'s channel."""
        self._units.set_gains(unit, gains)

    def set_feedforward(self, unit: str, on: bool) -> None:
        """Switch ``unit``'s loop-1 feedforward on or off."""
        self._units.set_feedforward(unit, on)

    def set_controller(self, unit: str, name: str) -> None:
        """Run controller set ``name`` on ``unit`` (refused while it is ACTIVE), its physical state kept."""
        self._units.set_controller(unit, name)

    def clamp(self, unit: str) -> None:
        """Close the ride clamp at which the carried ``unit`` is docked."""
        self._units.clamp(unit)

    def unclamp(self, unit: str) -> None:
        """Open ``unit``'s ride clamp; the coupler must hold it."""
        self._units.unclamp(unit)

    def couple(self, unit: str) -> None:
        """Couple the positioning system (mechanically and electrically) to a clamped unit."""
        self._units.couple(unit)

    def decouple(self, unit: str) -> None:
        """Let the positioning system go of a clamped unit (the payout clamp disengages)."""
        self._units.decouple(unit)

    def set_ride_relays(self, swapped: bool) -> None:
        """Energise (or release) both ride-switching relay modules together."""
        self._units.set_ride_relays(swapped)

    def calibrate_ride(self, unit: str) -> dict[str, Any]:
        """Open-loop ride calibration of a clamped, stationary unit (thesis 3.5)."""
        return self._units.calibrate_ride(unit)

    def wind(self, turns: float, speed_dps: float, accel_dps2: float | None = None, pitch_mm: float = 0.0,
             slow_zone: tuple[float, float, float] | None = None, first_turn_x_mm: float | None = None) -> None:
        """Wind ``turns`` (rest to rest) at ``speed_dps``; x traverses ``pitch_mm`` per turn.

        ``accel_dps2``: shaft acceleration (default: the most the tension loops hold at the
        coil radius, :func:`~fogwind.machine.twin_checks.accel_limit_dps2`). ``slow_zone``:
        ``(start_deg, end_deg, speed_dps)`` within each revolution. ``first_turn_x_mm``: a
        layer's turns, centred at ``first_turn_x_mm + k pitch_mm`` (k = 0 .. turns - 1, x
        from the spool's mid-plane): the guide wheel first moves to the first turn (in the
        payout pose, at ``active_gap`` over the coil as built so far), then traverses to the
        last as far as it reaches. Without it x traverses ``pitch_mm * turns`` from where
        it is. Held at a safe point (:attr:`safe_point`): raises
        :class:`~fogwind.machine.refusals.WindHeld`.
        """
        self._shaft.wind(turns, speed_dps, accel_dps2, pitch_mm, slow_zone, first_turn_x_mm)

    def spin(self, speed_dps: float, accel_dps2: float | None = None) -> None:
        """Ramp the shaft to a steady ``speed_dps`` and leave it turning (see :meth:`dwell`)."""
        self._shaft.spin(speed_dps, accel_dps2)

    def stop_shaft(self) -> None:
        """Decelerate the shaft to rest at its maximum deceleration."""
        self._shaft.stop_shaft()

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
        new spool. Mounting the spool already on the shaft is no change.
        """
        self._shaft.load_spool(hub_radius_mm, flange_height_mm, width_mm)

    def set_coil_build(self, build_mm: float) -> None:
        """Radial thickness of the fiber wound so far [mm] (the interpreter knows the layers)."""
        self._shaft.set_coil_build(build_mm)

    def dwell(self, seconds: float) -> None:
        """Let ``seconds`` pass (the shaft keeps its speed if spinning)."""
        self._shaft.dwell(seconds)

    # ---------------------------------------------------------------- faults, checkpoints, status
    def inject_fault(self, kind: str, at_s: float | None = None, target: str | None = None) -> None:
        """Schedule a fault at machine time ``at_s`` [s] (default: now) on ``target``.

        Unit faults default to the active unit (``detection_lost``: the riding unit),
        ``axis_drive_fault`` to axis x. It takes effect while time advances.
        """
        self.stepper.monitor.schedule(kind, at_s, target)

    def clear_faults(self) -> None:
        """Clear faults once the machine is at rest: splice the fiber, reset the load
        cells, free the jam, restore detection, release the e-stop. Axes that faulted
        or were disabled stay un-homed."""
        if self.state.shaft.turning:
            self.state.refuse("clear faults", "the main shaft is turning")
        self.stepper.monitor.clear()

    def checkpoint(self, label: str = "") -> dict[str, Any]:
        """The complete machine state as JSON-able data (resume with :meth:`restore`)."""
        return self.state.checkpoint(label)

    def restore(self, snapshot: Mapping[str, Any]) -> None:
        """Put the machine back into a checkpointed state (shaft at rest, faults cleared);
        see :meth:`fogwind.machine.twin_state.TwinState.restore`."""
        self.state.restore(snapshot)

    def status(self) -> dict[str, Any]:
        """Everything an operator display shows, in user units."""
        return self.state.status(self.geometry.detected)

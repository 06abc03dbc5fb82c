"""The one machine interface: the :class:`Backend` protocol, in SI units.

Every command of a ``.wind`` program with a backend method (:mod:`fogwind.program.commands`)
calls the method of that name with its parameters as keyword arguments, named as in the
registry, in SI units; an absent optional parameter is ``None``. What implements it:

* :class:`fogwind.program.machine_link.MachineLink` on the digital twin
  (:class:`fogwind.machine.twin.Twin`, whose own operator methods speak the user units
  mm, deg, dps and g: the link converts, once, through :mod:`fogwind.units`);
* :class:`fogwind.program.recorder.RecordingBackend`, which records the calls;
* a hardware backend (issue 15: OPC UA) implements the same methods.

Units and signs, for every method:

=================  =====================================================================
length, position   m. ``x`` is along the main shaft from the product spool's mid-plane (its
                   flange faces at ``-width/2``, flange 1, and ``+width/2``, flange 2); ``y``
                   and ``z`` place the coupler round the shaft axis, the payout pose facing
                   the coil from ``+y``
angle              rad. ``a`` turns the carried unit round the shaft (``a = 0`` at ``+y``,
                   positive towards ``+z``); ``b`` tilts it about ``z``; the jog zone is
                   measured from shaft angle 0 in the winding sense
speed              rad/s for the main shaft, winding sense positive (> 0)
acceleration       rad/s^2 (> 0), the limit for speeding up and slowing down alike
tension            N of fiber tension (a pull, >= 0)
time               s of machine time
traverse           ``direction`` +1 winds towards ``+x``, -1 towards ``-x``; ``pitch`` is the
                   axial advance per turn, m (>= 0; ``None``: x stays)
=================  =====================================================================

How a call ends: it returns with the machine at rest (the shaft stops after a wind); or it
raises :class:`MachineRefusal` (or any :class:`fogwind.errors.FogwindError`) naming the
action and the reason, having moved nothing; or it raises :class:`MachineFault` after a
fault stopped the machine in its safe state (shaft at rest, both units OFF, brakes on). The
interpreter reports both as ``file:line:col: message`` at the command that caused them.

A machine that can hold a running command at a safe point (the twin's winds, on a pause or
abort request) asks its ``on_hold`` handler (a :data:`HoldHandler`, given by whoever runs
the program) whether to go on with the rest; on a no it raises :class:`CommandAborted`, at
rest where it held. The reference page ``docs/reference/backend.md`` is generated from
this module.
"""

from __future__ import annotations

from typing import Callable, Protocol, runtime_checkable

from fogwind.errors import FogwindError


class MachineRefusal(FogwindError):
    """The machine refused an action (an interlock); nothing moved."""


class MachineFault(FogwindError):
    """A fault stopped the machine during an action; it is in its safe state."""


class CommandAborted(Exception):
    """The run was aborted while the machine held a command at a safe point (the machine
    is at rest there; the interpreter then brings it to its safe state). Not a
    FogwindError: it is the operator's decision, not a refusal."""


#: Called with what a held command did and has left (``{"action", "turns",
#: "turns_wound", "turns_left"}`` for a wind); True: go on with the rest, False: abort.
HoldHandler = Callable[[dict], bool]


@runtime_checkable
class Backend(Protocol):
    """What a machine must answer for programs to run on it (units SI, module docstring)."""

    def now(self) -> float:
        """Machine time since the start of the run [s]; it advances only inside the calls."""

    # execution ---------------------------------------------------------------
    def home(self, axes: str | None) -> None:
        """Home ``axes``: ``"all"`` (``None`` means all) or one of ``x``, ``y``, ``z``, ``a``,
        ``b``: drive to the home switches and zero the encoders (no motion before homing)."""

    def move(self, x: float | None, y: float | None, z: float | None, a: float | None,
             b: float | None) -> None:
        """Coordinated absolute move of the named axes: ``x``, ``y``, ``z`` [m], ``a``, ``b``
        [rad] (signs: module docstring); ``None`` leaves an axis where it is."""

    def position(self, unit: str, pose: str) -> None:
        """Carry (or reach) supply unit ``unit`` (``"A"``/``"B"``) to ``pose``: ``"payout"``
        (its guide wheel at the product spool) or ``"ride"`` (at its ride clamp, at the
        present clamping height), round the shaft on a checked path."""

    def wind_turns(self, turns: float, direction: int, pitch: float | None) -> None:
        """Wind ``turns`` (> 0) with the paying unit at the winding speed, x traversing
        ``direction`` (+1 towards +x, -1 towards -x) at ``pitch`` [m per turn, >= 0; None: x
        stays]; the shaft starts and ends at rest."""

    def wind_layer(self, index: int, unit: str, configuration: str, direction: int, turns: int,
                   radius: float, s_start: float, s_end: float, pitch: float | None,
                   x_start: float | None = None) -> None:
        """Wind layer ``index`` (1 = on the mandrel) of the plan with ``unit`` paying out in
        machine ``configuration`` (``a``-``d``, thesis Fig. 2.1): ``turns`` at ``radius`` [m,
        fiber centre], from fiber position ``s_start`` to ``s_end`` [m from the fiber's
        midpoint; half A negative], x traversing ``direction`` (+1/-1) at ``pitch`` [m per
        turn]. ``x_start`` [m from the spool's mid-plane]: the axial centre of the first turn
        (the turns run to ``x_start + direction pitch (turns - 1)``); None: from where x is."""

    def set_tension_state(self, unit: str, state: str) -> None:
        """Tension-control state of ``unit``: ``OFF``, ``PASSIVE``, ``ACTIVE``, ``RIDE``,
        ``RIDE_PREP``, ``RIDE_ACTIVE`` (:class:`fogwind.vocabulary.TensionState`; transitions
        out of order are refused, :mod:`fogwind.machine.tension_states`)."""

    def clamp(self, unit: str, ride: int | None) -> None:
        """Close the ride clamp ``unit`` is docked at (``ride``: 1 or 2 expected, refused if
        it is docked at the other; None: whichever)."""

    def unclamp(self, unit: str) -> None:
        """Open the ride clamp holding ``unit`` (the coupler must hold it)."""

    def couple(self, unit: str) -> None:
        """Couple the positioning system to ``unit``, mechanically and electrically."""

    def decouple(self, unit: str) -> None:
        """Decouple the positioning system from ``unit`` (it must be clamped)."""

    def set_brake(self, unit: str, engaged: bool) -> None:
        """Engage (True) or release (False) the supply-spool brake of ``unit``."""

    def switch_relays(self, switched: bool) -> None:
        """Ride relay board: False = slip ring 1 to unit A, ring 2 to B; True = crossed."""

    def dwell(self, time: float) -> None:
        """Hold everything as it is for ``time`` [s, >= 0] (a turning shaft keeps turning)."""

    def checkpoint(self, label: str) -> None:
        """A completed stage (normally a layer): the state a faulted run resumes from."""

    def inject_fault(self, kind: str, unit: str | None, axis: str | None) -> None:
        """Schedule a fault (:data:`fogwind.vocabulary.FAULT_KINDS`) on ``unit`` (unit faults;
        None: the paying unit, ``detection_lost``: the riding one) or ``axis``
        (``axis_drive_fault``; None: x). It strikes while the machine next advances; the
        call then raises :class:`MachineFault` once the machine is safe."""

    # parameters --------------------------------------------------------------
    def set_winding_speed(self, value: float) -> None:
        """Main-shaft winding speed [rad/s, > 0, winding sense]."""

    def set_slow_zone_speed(self, value: float) -> None:
        """Main-shaft speed inside the jog zone [rad/s, > 0]; a zone slower than the winding
        speed is slowed through, once per revolution."""

    def set_acceleration(self, value: float) -> None:
        """Main-shaft acceleration (and deceleration) limit [rad/s^2, > 0]."""

    def set_jog_zone(self, angle: float) -> None:
        """Width of the jog zone [rad], from shaft angle 0 in the winding sense."""

    def set_tension_setpoint(self, unit: str, value: float) -> None:
        """Fiber tension set point of ``unit`` in ACTIVE [N, a pull]."""

    def set_gains(self, unit: str, kp: float, ki: float | None, kd: float | None) -> None:
        """Loop-2 PID gains of ``unit`` (load-cell tension [N] -> dancer force [N]: ``kp``
        dimensionless, ``ki`` [1/s], ``kd`` [s]; all >= 0; None keeps the value in force)."""

    def set_feedforward(self, unit: str, on: bool) -> None:
        """Switch the tension feedforward of ``unit`` on (True) or off (False): loop 1 adds the
        fiber-acceleration term its controller set's ``feedforward.source`` names."""

    def set_controller(self, unit: str, name: str) -> None:
        """Run controller set ``name`` on ``unit`` from now on (the unit model's
        ``[controllers.NAME]``, or ``thesis_pid``: its base ``[controller]``), its tension and
        dancer position kept. Refused (:class:`MachineRefusal`) while ``unit`` is ACTIVE."""

    def set_spool(self, radius: float, flange: float | None, width: float | None = None) -> None:
        """Mount the coil's product spool: winding-surface (hub) radius, flange height above
        it and winding width between the flanges [m] (None: the machine spool's). The spool
        is centred on x = 0."""

    # run control -------------------------------------------------------------
    def safe_stop(self, reason: str) -> None:
        """Abort: stop the shaft under control, both units OFF with their bias, brakes on,
        axes still. ``reason``: what the operator or the interpreter gave."""

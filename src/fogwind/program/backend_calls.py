"""The calls the interpreter makes on a machine: the Backend protocol as the program sees it.

Each registered command with a ``backend_method`` calls the method of that name with
its parameters as keyword arguments, named as in :mod:`fogwind.program.commands`,
in SI units (m, rad, rad/s, rad/s^2, N, s); absent optional parameters are None.
The machine twin (``fogwind.machine``) and, later, hardware implement it.

A machine refuses an unsafe action by raising :class:`MachineRefusal` (or any
:class:`fogwind.errors.FogwindError`) with a message naming the action and the
reason, having moved nothing. A fault during an action raises :class:`MachineFault`
after the machine has reached its safe state. The interpreter turns both into
``file:line:col: message`` at the command that caused them.

A machine that can hold a running command at a safe point (the twin's winds, on a
pause or abort request) asks its ``on_hold`` handler (a :data:`HoldHandler`, given by
whoever runs the program) whether to go on with the rest; on a no it raises
:class:`CommandAborted`, at rest where it held.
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
    """What a machine must answer for programs to run on it. Units: SI."""

    def now(self) -> float:
        """Machine time since the start of the run, s."""

    # execution ---------------------------------------------------------------
    def home(self, axes: str | None) -> None:
        """Home ``axes``: 'all' (None means all) or one of x, y, z, a, b."""

    def move(self, x: float | None, y: float | None, z: float | None, a: float | None,
             b: float | None) -> None:
        """Absolute move of the named axes (x, y, z in m; a, b in rad)."""

    def position(self, unit: str, pose: str) -> None:
        """Move the positioning system to unit 'A'/'B' at pose 'payout' or 'ride'."""

    def wind_turns(self, turns: float, direction: int, pitch: float | None) -> None:
        """Wind ``turns`` with the active unit, traversing +1/-1 along x at ``pitch`` m per turn."""

    def wind_layer(self, index: int, unit: str, configuration: str, direction: int, turns: int,
                   radius: float, s_start: float, s_end: float, pitch: float | None,
                   x_start: float | None = None) -> None:
        """Wind one plan layer (radius, s_start, s_end, pitch, x_start in m; s from the fiber
        midpoint; x_start: the first turn's axial centre from the spool's mid-plane, None:
        the layer starts where x is)."""

    def set_tension_state(self, unit: str, state: str) -> None:
        """Tension-control state: OFF, PASSIVE, ACTIVE, RIDE, RIDE_PREP, RIDE_ACTIVE."""

    def clamp(self, unit: str, ride: int | None) -> None:
        """Close the ride clamp ``unit`` is docked at (``ride``: 1 or 2 expected; None: any)."""

    def unclamp(self, unit: str) -> None:
        """Open the ride clamp holding ``unit``."""

    def couple(self, unit: str) -> None:
        """Couple the positioning system to ``unit``."""

    def decouple(self, unit: str) -> None:
        """Decouple the positioning system from ``unit``."""

    def set_brake(self, unit: str, engaged: bool) -> None:
        """Engage (True) or release the spool brake of ``unit``."""

    def switch_relays(self, switched: bool) -> None:
        """Ride relay board: False = slip ring 1 to A, 2 to B; True = crossed."""

    def dwell(self, time: float) -> None:
        """Hold everything for ``time`` s."""

    def checkpoint(self, label: str) -> None:
        """A completed stage: the state a faulted run resumes from."""

    def inject_fault(self, kind: str, unit: str | None, axis: str | None) -> None:
        """Inject a fault (see commands.FAULT_KINDS); raises MachineFault once safe."""

    # parameters --------------------------------------------------------------
    def set_winding_speed(self, value: float) -> None:
        """Main-shaft winding speed, rad/s."""

    def set_slow_zone_speed(self, value: float) -> None:
        """Main-shaft speed in the jog zone, rad/s."""

    def set_acceleration(self, value: float) -> None:
        """Main-shaft acceleration limit, rad/s^2."""

    def set_jog_zone(self, angle: float) -> None:
        """Jog-zone width, rad."""

    def set_tension_setpoint(self, unit: str, value: float) -> None:
        """Tension set point of ``unit``, N."""

    def set_gains(self, unit: str, kp: float, ki: float | None, kd: float | None) -> None:
        """Tension-loop PID gains of ``unit`` (None keeps the current value)."""

    def set_spool(self, radius: float, flange: float | None, width: float | None = None) -> None:
        """Mount the coil's product spool: winding-surface radius, flange height and width
        between the flanges (None: the machine spool's), m."""

    # run control -------------------------------------------------------------
    def safe_stop(self, reason: str) -> None:
        """Abort: stop the shaft under control, brakes on, units OFF with bias, axes still."""

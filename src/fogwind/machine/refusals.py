"""Why the machine said no: refusals (nothing moved), faults (safe state reached), holds.

A :class:`Refusal` is raised *before* anything moves; its message names the action and
the reason (``"move y: axis not homed"``). The interpreter reports it at the command's
``file:line:col`` and carries on. A :class:`FaultStop` is raised when an injected or
detected fault interrupted an action: the machine has already reached its safe state.
A :class:`WindHeld` is raised when a wind was held at a safe point on request (a pause):
the machine is at rest, the rest of the wind still to do.
"""

from __future__ import annotations

from fogwind.errors import FogwindError


class Refusal(FogwindError):
    """The machine refused an action; nothing moved.

    Attributes
    ----------
    action : str
        The refused action as the operator would name it (``"clamp A"``).
    reason : str
        Why, in a few words (``"unit A not detected at clamp 1"``).
    """

    def __init__(self, action: str, reason: str):
        self.action = action
        self.reason = reason
        super().__init__(f"{action}: {reason}")


class TensionStateError(Refusal):
    """A tension-control state transition that is not in the allowed table."""


class FaultStop(FogwindError):
    """An action was interrupted by a fault; the machine is in its safe state.

    Attributes
    ----------
    report : dict
        The fault report (kind, onset_s, detected_s, safe_s, time_to_safe_s, bound_s, ...).
    """

    exit_code = 4

    def __init__(self, report: dict):
        self.report = report
        super().__init__(
            f"fault {report['kind']} at t={report['onset_s']:.3f} s: safe state after "
            f"{report['time_to_safe_s']:.3f} s (bound {report['bound_s']:.3f} s)"
        )


class WindHeld(Exception):
    """A wind was held at a safe point on request (:attr:`Twin.safe_point`): the shaft
    decelerated to rest at the wind's acceleration and x stopped with it; the machine is
    as after a shorter wind. Not an error: wind ``turns_left`` more turns, traversing
    ``dx_left_mm`` along x, to finish it.

    Attributes
    ----------
    action : str
        The wind as the machine named it (``"wind 8 turns at 90 dps"``).
    turns_wound, turns_left : float
        Turns wound before the hold and still to wind.
    dx_left_mm : float
        The x traverse still to go [mm] (signed).
    """

    def __init__(self, action: str, turns_wound: float, turns_left: float, dx_left_mm: float):
        self.action = action
        self.turns_wound = float(turns_wound)
        self.turns_left = float(turns_left)
        self.dx_left_mm = float(dx_left_mm)
        super().__init__(f"{action}: held after {turns_wound:.2f} turns ({turns_left:.2f} left)")

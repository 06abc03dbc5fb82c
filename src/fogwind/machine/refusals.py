"""Why the machine said no: refusals (nothing moved) and faults (safe state reached).

A :class:`Refusal` is raised *before* anything moves; its message names the action and
the reason (``"move y: axis not homed"``). The interpreter reports it at the command's
``file:line:col`` and carries on. A :class:`FaultStop` is raised when an injected or
detected fault interrupted an action: the machine has already reached its safe state.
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

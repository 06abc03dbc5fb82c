"""The interlock after a fault that takes the axes' reference: no job starts until they are homed.

An emergency stop or an axis drive's fault disables the axes, and a disabled axis has lost
its home (:mod:`fogwind.machine.axes`); the fault's advice says to home them again
(:data:`fogwind.server.fault_advice.NEEDS_HOMING`). From such a fault until every axis of
the served machine is homed (``machine.home``), ``job.start`` and ``runs.resume`` are
refused with the reason; the status shows it as ``machine.homing_required``.
"""

from __future__ import annotations

from fogwind.server.fault_advice import NEEDS_HOMING


class HomingInterlock:
    """Tracks whether the axes must be homed before a job may start (module docstring)."""

    def __init__(self) -> None:
        self.fault_kind: str | None = None   # the fault that took the axes' home, until they are homed again

    def observe(self, fault: dict | None, axes: dict[str, dict]) -> None:
        """The machine as published: its ``fault`` (``{kind, ...}`` or None) and ``axes``
        (name -> ``{homed, ...}``)."""
        if fault is not None and fault.get("kind") in NEEDS_HOMING:
            self.fault_kind = fault["kind"]
        elif self.fault_kind is not None and axes and all(a.get("homed") for a in axes.values()):
            self.fault_kind = None

    def refusal(self) -> str | None:
        """Why no job may start now (None: it may)."""
        if self.fault_kind is None:
            return None
        what = "the emergency stop" if self.fault_kind == "emergency_stop" else f"the fault ({self.fault_kind})"
        return (f"the axes must be homed after {what}: clear the faults (Clear faults), home the axes "
                "(Home, machine.home), then start")

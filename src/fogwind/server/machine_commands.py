"""The machine service's commands outside a job: the emergency stop (in every state), manual
command lines (a one-line program through the same checker, interpreter and machine link as a
job, so the same interlocks refuse it with the same message), the engineer's actions, clearing
faults, the safe stop before the server ends. Part of
:class:`fogwind.server.machine.MachineService`: its state lives there."""

from __future__ import annotations

import concurrent.futures as cf
from typing import Any

from fogwind.errors import FogwindError
from fogwind.server import fault_advice
from fogwind.server.machine_errors import MachineError

ENGINEER_COMMANDS = ("gains", "fault")   # program commands a manual line needs the engineer role for
FAULT_STRIKE_S = 1.0   # machine time a manual ``fault`` line holds the idle machine for, so the fault strikes [s]


class MachineCommands:
    """The emergency stop, manual commands and faults of :class:`~fogwind.server.machine.MachineService`."""

    def estop(self) -> dict:
        """Always accepted, in every state: the machine stops at once (the twin's emergency
        stop: shaft stopped at its maximum deceleration, both units OFF with their brakes on,
        the axes disabled); a running job ends with the fault."""
        self._estop_requested.set()
        self.pacer.wake()
        with self._lock:
            op = self.operator
        if op is not None and op.waiting:
            op.interrupt_for_estop()
        else:
            self._tasks.put(("estop", None, None))   # the machine is idle, or takes it at its next safe point
        self._note("estop", "emergency stop requested")
        return {"accepted": True}

    def _estop_now(self) -> None:
        """Carry out a requested emergency stop on a machine that is not advancing (machine thread):
        schedule it and let the machine run until its monitor has stopped it. Raises MachineFault."""
        self._estop_requested.clear()
        scheduled, self._estop_injected = self._estop_injected, True
        self.machine.estop_now(scheduled)

    def _estop_pending(self) -> bool:
        """An emergency stop was asked for and has not yet stopped the machine."""
        return not self.machine.estop_stopped() and (self._estop_requested.is_set() or self._estop_injected)

    def _task_estop(self, _: Any) -> None:
        from fogwind.machine.backend import MachineFault

        if not self._estop_pending():
            self._estop_requested.clear()
            return
        try:
            self._estop_now()
        except MachineFault as exc:
            report = self.machine.fault() or {}
            self._fault = {**fault_advice.advice("emergency_stop"), "message": str(exc),
                           "t_s": report.get("detected_s"), "safe_s": report.get("safe_s")}
            self._message = "emergency stop: the machine is in its safe state"

    # ================================================================ manual commands
    def manual(self, line: str, role: str | None = None) -> cf.Future:
        """Run one command-language line on the machine, as a one-line program (machine thread)."""
        with self._lock:
            if self.current is not None or self.queue:
                raise MachineError("wrong_state", "a job is running or queued; manual commands wait until it ends "
                                                  "(or abort it)")
        return self.submit("manual", (line, role))

    def _task_manual(self, payload: tuple[str, str | None]) -> dict:
        from fogwind.program.checker import SHIPPED, check_text
        from fogwind.program.interpreter import Interpreter
        from fogwind.server.auth import allows

        line, role = payload
        if self.current is not None:
            raise MachineError("wrong_state", "a job is running; manual commands wait until it ends")
        if self.machine.unavailable():
            raise MachineError("refused", f"{line.strip()}: {self.machine.unavailable()}")
        checked = check_text(line, "<manual>", machine=SHIPPED)
        if not checked.ok:
            raise MachineError("program_errors", str(checked.diagnostics[0]),
                               {"errors": [d.to_json() for d in checked.diagnostics]})
        needs = sorted({s.name for s in checked.steps if s.name in ENGINEER_COMMANDS})
        if needs and not allows(role, "engineer"):
            raise MachineError("forbidden", f"{', '.join(needs)}: needs the engineer role (you are {role})",
                               {"needs": "engineer", "role": role})
        if any(st.name == "fault" for st in checked.steps):
            # an injected fault strikes while machine time advances; the idle machine does not advance
            # by itself, so the line holds the machine as it is until the fault has struck
            checked = check_text(f"{line}\ndwell {FAULT_STRIKE_S:g} s", "<manual>", machine=SHIPPED)
        events: list[dict] = []
        result = Interpreter(checked, self.machine.link, events=events.append).run()
        self._note("manual", f"{line.strip()}: {result.outcome}")
        if result.outcome == "fault":
            self._fault = self._describe_fault("fault", str(result.diagnostics[0]))
            raise MachineError("fault", str(result.diagnostics[0]), {"fault": self._fault})
        if result.outcome != "completed":
            raise MachineError("refused", str(result.diagnostics[0]),
                               {"diagnostic": result.diagnostics[0].to_json()})
        return {"line": line, "outcome": result.outcome, "machine_time_s": self.clock_s()}

    def engineer(self, action: str, **params: Any) -> cf.Future:
        """An engineer's action on the machine that is no program command (``calibrate_ride``, ``set_feedforward``)."""
        with self._lock:
            if self.current is not None:
                raise MachineError("wrong_state", "a job is running; engineer actions wait until it ends")
        return self.submit("engineer", (action, params))

    def _task_engineer(self, payload: tuple[str, dict]) -> Any:
        action, params = payload
        try:
            return self.machine.engineer(action, params)
        except FogwindError as exc:   # the machine's refusal
            raise MachineError("refused", str(exc)) from None

    def clear_faults(self) -> cf.Future:
        """Clear the machine's faults (no job running); a future of the new status."""
        with self._lock:
            if self.current is not None:
                raise MachineError("wrong_state", "a job is running")
        return self.submit("clear", None)

    def _task_clear(self, _: Any) -> dict:
        try:
            self.machine.clear_faults()
        except FogwindError as exc:   # the machine's refusal (the shaft turns; the controller is not reached)
            raise MachineError("refused", str(exc)) from None
        self._estop_injected = False
        self._estop_requested.clear()
        self._fault = None
        self._message = "faults cleared: home the axes before moving them"
        self._note("clear", "faults cleared")
        self._tasks.put(("run_queue", None, None))
        return {"cleared": True}

    def _safe_stop_idle(self, reason: str) -> None:
        """The idle machine to its safe state (shaft stopped, units OFF) before the server ends."""
        from fogwind.machine.backend import MachineFault

        if self.machine.link is None or self.machine.fault() is not None:
            return
        try:
            self.machine.link.safe_stop(reason)
        except (MachineFault, FogwindError) as exc:
            self._note("stop", f"safe stop: {exc}")

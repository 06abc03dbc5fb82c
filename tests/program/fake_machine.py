"""A recording backend with a few interlocks, for testing how refusals reach the operator.

Not a machine model (that is fogwind.machine): just enough state to refuse motion
before homing, winding without the paying unit in ACTIVE, clamping a unit that is
not beside the shaft, and to raise a fault on ``fault``. A refused call records
nothing, as a refused action moves nothing.
"""

from __future__ import annotations

from fogwind.machine.backend import MachineFault, MachineRefusal
from fogwind.program.recorder import RecordingBackend


class FakeMachine(RecordingBackend):
    def __init__(self, dry_run: bool = False) -> None:
        super().__init__()
        self.homed = False
        self.state = {"A": "OFF", "B": "OFF"}
        self.pose: dict[str, str] = {}
        self.stopped_by: str | None = None

    def home(self, axes):
        self.homed = True
        super()._record("home", {"axes": axes})

    def _need_home(self, action: str) -> None:
        if not self.homed:
            raise MachineRefusal(f"{action} before homing; home the axes first")

    def move(self, **kw):
        self._need_home("move")
        super()._record("move", kw)

    def position(self, unit, pose):
        self._need_home("position")
        self.pose[unit] = pose
        super()._record("position", {"unit": unit, "pose": pose})

    def set_tension_state(self, unit, state):
        self.state[unit] = state
        super()._record("set_tension_state", {"unit": unit, "state": state})

    def clamp(self, unit, ride):
        if self.pose.get(unit) != "ride":
            raise MachineRefusal(f"clamp {unit}: unit {unit} is not detected at its ride clamp")
        super()._record("clamp", {"unit": unit, "ride": ride})

    def wind_layer(self, **kw):
        self._need_home("wind_layer")
        if self.state[kw["unit"]] != "ACTIVE":
            raise MachineRefusal(f"winding with unit {kw['unit']} in {self.state[kw['unit']]}, not ACTIVE")
        super().wind_layer(**kw)

    def inject_fault(self, kind, unit, axis):
        super()._record("inject_fault", {"kind": kind, "unit": unit, "axis": axis})
        raise MachineFault(f"{kind}: shaft stopped, brakes on, units OFF")

    def safe_stop(self, reason):
        self.stopped_by = reason
        super()._record("safe_stop", {"reason": reason})

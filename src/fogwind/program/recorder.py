"""A backend that only records the calls it receives (the program's canonical output).

Like LinuxCNC's interpreter run without hardware, a program run on the recorder
yields the exact list of machine calls, with SI arguments, that a real backend would
receive. It has no physics and no interlocks: it never refuses. Its clock advances
by dwell times and by winding time at the current winding speed, so runs on it are
deterministic.
"""

from __future__ import annotations

import inspect
import math

from fogwind import units
from fogwind.machine.backend import Backend

DEFAULT_WINDING_SPEED_DPS = 90.0


class RecordingBackend:
    """Implements every :class:`Backend` method by appending ``{"t", "call", "args"}`` to ``calls``."""

    def __init__(self) -> None:
        self.calls: list[dict] = []
        self.t = 0.0
        self._speed = units.dps_to_rads(DEFAULT_WINDING_SPEED_DPS)

    def now(self) -> float:
        """Machine time of the recorded calls [s]."""
        return self.t

    def _record(self, method: str, args: dict) -> None:
        self.calls.append({"t": round(self.t, 6), "call": method, "args": dict(args)})

    def _advance_turns(self, turns: float) -> None:
        self.t += turns * 2.0 * math.pi / self._speed

    def dwell(self, time: float) -> None:
        """Record the dwell of ``time`` [s] and let it pass."""
        self._record("dwell", {"time": time})
        self.t += time

    def wind_turns(self, turns: float, direction: int, pitch: float | None) -> None:
        """Record the wind; time passes as the turns at the winding speed."""
        self._record("wind_turns", {"turns": turns, "direction": direction, "pitch": pitch})
        self._advance_turns(turns)

    def wind_layer(self, **args) -> None:
        """Record the layer (its arguments as given, SI); time passes as its turns at the winding speed."""
        self._record("wind_layer", args)
        self._advance_turns(args["turns"])

    def set_winding_speed(self, value: float) -> None:
        """Record the winding speed ``value`` [rad/s]; later winds take their time at it."""
        self._record("set_winding_speed", {"value": value})
        self._speed = value


def _recording(name: str, signature: inspect.Signature):
    def method(self, *args, **kwargs):
        bound = signature.bind(self, *args, **kwargs)
        self._record(name, {k: v for k, v in bound.arguments.items() if k != "self"})

    method.__name__ = name
    method.__doc__ = f"Record a call of Backend.{name}."
    return method


for _name, _member in inspect.getmembers(Backend, inspect.isfunction):
    if not _name.startswith("_") and not hasattr(RecordingBackend, _name):
        setattr(RecordingBackend, _name, _recording(_name, inspect.signature(_member)))

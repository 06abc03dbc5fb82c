"""The event sink: what the machine tells a run log.

An event is a plain dict ``{"time_s": float, "kind": str, **fields}`` with JSON-able
fields; a run-folder writer consumes them in order. :class:`ListSink` keeps them in a
list (tests, dry runs); anything with an ``emit(event: dict)`` method can replace it.
"""

from __future__ import annotations

from typing import Any, Protocol


class EventSink(Protocol):
    """Receives machine events in time order."""

    def emit(self, event: dict[str, Any]) -> None:
        """Receive one event ``{time_s, kind, **fields}``."""


class ListSink:
    """Keeps every event in :attr:`events` (a list of dicts)."""

    def __init__(self) -> None:
        self.events: list[dict[str, Any]] = []

    def emit(self, event: dict[str, Any]) -> None:
        """Keep the event."""
        self.events.append(event)

    def kinds(self) -> list[str]:
        """The event kinds in order (handy in tests)."""
        return [e["kind"] for e in self.events]

    def of_kind(self, kind: str) -> list[dict[str, Any]]:
        """The events of ``kind``, in order."""
        return [e for e in self.events if e["kind"] == kind]


def make_event(time_s: float, kind: str, **fields: Any) -> dict[str, Any]:
    """Build an event dict; ``time_s`` is machine time in seconds."""
    return {"time_s": float(time_s), "kind": kind, **fields}

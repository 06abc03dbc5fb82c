"""The machine service's refusals of a request, with the JSON-RPC error code they map to."""

from __future__ import annotations

from fogwind.errors import FogwindError


class MachineError(FogwindError):
    """A request the machine service refuses: ``code`` says why (see :mod:`fogwind.server.rpc`)."""

    def __init__(self, code: str, message: str, data: dict | None = None):
        self.code, self.data = code, data or {}
        super().__init__(message)

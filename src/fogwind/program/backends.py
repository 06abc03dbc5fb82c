"""Which machine a program runs on: the digital twin (default) or the call recorder.

The recorder (:mod:`fogwind.program.recorder`) needs nothing; the twin comes from
``fogwind.machine`` and is used when that package provides it.
"""

from __future__ import annotations

import importlib
from typing import Any

from fogwind.errors import InputError

BACKENDS = ("twin", "record")


def twin_available() -> bool:
    """True when ``fogwind.machine`` provides the digital twin backend."""
    try:
        module = importlib.import_module("fogwind.machine.twin")
    except ModuleNotFoundError:
        return False
    return hasattr(module, "Twin")


def open_backend(name: str, *, dry_run: bool = False) -> Any:
    """A fresh backend by name. The twin has no reduced mode yet, so a dry run is a full twin run."""
    if name == "record":
        from fogwind.program.recorder import RecordingBackend

        return RecordingBackend()
    if name == "twin":
        if not twin_available():
            raise InputError("--backend twin: the machine twin (fogwind.machine.twin.Twin) is not in this "
                             "build; use --backend record")
        from fogwind.machine.twin import Twin
        from fogwind.program.machine_link import MachineLink

        return MachineLink(Twin(tension_model="equilibrium" if dry_run else "kernel"))
    raise InputError(f"--backend {name!r}: choose one of {', '.join(BACKENDS)}")

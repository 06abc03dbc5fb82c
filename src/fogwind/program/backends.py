"""Which machine a program runs on: the digital twin (default) or the call recorder.

The recorder (:mod:`fogwind.program.recorder`) needs nothing; the twin comes from
``fogwind.machine`` and is used when that package provides it.
"""

from __future__ import annotations

import importlib
from typing import Any

from fogwind.errors import InputError

BACKENDS = ("twin", "record")
#: block length of the dry-run twin [s]: no signals are kept and a detection rolls back
#: to its exact sample, so long blocks find the same refusals and faults, 8x faster
DRY_RUN_BLOCK_S = 60.0


def twin_available() -> bool:
    """True when ``fogwind.machine`` provides the digital twin backend."""
    try:
        module = importlib.import_module("fogwind.machine.twin")
    except ModuleNotFoundError:
        return False
    return hasattr(module, "Twin")


def open_backend(name: str, *, dry_run: bool = False, machine: Any = None) -> Any:
    """A fresh backend by name. ``dry_run``: the twin on its quasi-static (equilibrium) tension
    model in long blocks: every interlock and state transition as in the real run, in
    seconds for a whole coil. ``machine``: the twin's
    :class:`~fogwind.machine.params.MachineParams` (None: the shipped machine file)."""
    if name == "record":
        from fogwind.program.recorder import RecordingBackend

        return RecordingBackend()
    if name == "twin":
        if not twin_available():
            raise InputError("--backend twin: the machine twin (fogwind.machine.twin.Twin) is not in this "
                             "build; use --backend record")
        from fogwind.machine.twin import Twin
        from fogwind.program.machine_link import MachineLink

        if dry_run:
            return MachineLink(Twin(machine, tension_model="equilibrium", block_s=DRY_RUN_BLOCK_S))
        return MachineLink(Twin(machine))
    raise InputError(f"--backend {name!r}: choose one of {', '.join(BACKENDS)}")

"""The controller's machine configuration (``MachineConfiguration`` in the winder model): the machine
file it runs, so a host's static check and dry run use the controller's machine, not its own.

A controller serves the machine file's text (``MachineConfiguration/Toml``: fogwind's machine
TOML) and its version (``MachineConfiguration/Version``: the SHA-256 of the text, hex). A host
takes it only when the text hashes to the version, validates as a machine file, and agrees with
a machine file the user gave (``--machine``); otherwise it refuses in one line naming the
controller.
"""

from __future__ import annotations

import hashlib
from typing import Any

from fogwind.errors import InputError


def config_version(toml: str) -> str:
    """``MachineConfiguration/Version`` of a machine file's text: its SHA-256 (hex)."""
    return hashlib.sha256(toml.encode("utf-8")).hexdigest()


def configuration_record(where: str, toml: Any, version: Any, given: dict | None = None) -> dict:
    """The machine file record (:func:`fogwind.machine.params.machine_file_record`'s shape:
    ``{"path", "toml"}``) of what the controller at ``where`` serves, checked (module docstring);
    ``given``: the user's machine file record to agree with (None: none given)."""
    from fogwind.machine.params import machine_params_of

    source = f"{where} MachineConfiguration"
    if not toml or not version:
        raise InputError(f"--backend {where}: the controller serves no machine configuration "
                         "(MachineConfiguration/Toml and /Version are empty): the dry run needs it")
    if config_version(toml) != version:
        raise InputError(f"--backend {where}: the controller's machine configuration does not match its version "
                         f"(MachineConfiguration/Version {str(version)[:12]}..., the text hashes to "
                         f"{config_version(toml)[:12]}...): read it again once the controller has written both")
    record = {"path": source, "toml": toml}
    params = machine_params_of(record)   # a configuration that is no valid machine file: one line naming it
    if given is not None and machine_params_of(given) != params:
        raise InputError(f"--machine {given['path']}: disagrees with the machine configuration of the controller "
                         f"at {where} (version {version[:12]}...); leave --machine out to use the controller's")
    return record


def read_configuration(url: str, given: dict | None = None, security: Any = None) -> dict:
    """Connect to the controller ``url`` (``opcua://...``) for a look only (no heartbeat, nothing
    moves), read its machine configuration and check it (:func:`configuration_record`).
    ``security``: a security folder path (fogwind opcua-setup), password from the environment."""
    from fogwind.opcua.client import open_controller

    link = open_controller(url, security, supervise=False)
    try:
        toml, version = link.machine_configuration()
    finally:
        link.close()
    return configuration_record(str(link.endpoint), toml, version, given)

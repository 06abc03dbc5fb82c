"""The machine a server drives, injected into :class:`fogwind.server.machine.MachineService`.

Two kinds answer the same questions (what the service needs besides the
:class:`~fogwind.machine.backend.Backend` its jobs and manual commands run on):

* :class:`TwinMachine`: the digital twin in this process. Each job runs on a fresh twin
  (built by :func:`fogwind.program.run.execute`, as for ``fogwind wind``), paced by the
  service; between jobs the last one stays for manual commands.
* :class:`ControllerMachine`: a controller over OPC UA (``fogwind serve --backend
  opcua://HOST:PORT[/PATH]``, the soft PLC in the tests): one
  :class:`~fogwind.opcua.client.OpcuaBackend` for jobs and manual commands alike, its state
  from the controller's subscriptions, paced by the controller. A lost link is a fault
  (``link_lost``) while the controller's watchdog holds the machine safe; the service asks
  :meth:`ControllerMachine.tick` when idle, which connects again.

Status shapes are the twin's user units (mm, deg, dps, g), as the console shows them; the
controller's SI values are converted through :mod:`fogwind.units`.
"""

from __future__ import annotations

import time
from typing import Any, Callable

from fogwind import units
from fogwind.errors import FogwindError, InputError
from fogwind.machine.backend import MachineFault
from fogwind.opcua.model import MACHINE_IDENTIFICATION
from fogwind.vocabulary import AXIS_NAMES, UNIT_NAMES

RECONNECT_S = 1.0   # how often an idle server tries a lost controller again [s of wall time]


class TwinMachine:
    """The twin as the served machine (module docstring). ``block_s``: the twin's block length
    [s] (None: its default); ``seed``: its noise seed."""

    paced_here = True   # the service paces the twin to real time x speed

    def __init__(self, seed: int = 0, block_s: float | None = None):
        self.seed, self.block_s = seed, block_s
        self.link: Any = None
        self.twin: Any = None
        self.clock_offset_s = 0.0   # the machine time of the twins before this one [s]
        self.backend = "twin"

    def open(self, sink: Any, signal_sink: Callable[[dict], None], safe_point: Callable[[], bool]) -> str:
        """The machine as the operator loaded it, powered (manual commands before the first job)."""
        from fogwind.machine.twin import Twin
        from fogwind.program.machine_link import MachineLink

        twin = Twin(sink=sink, signal_sink=signal_sink, seed=self.seed,
                    **({"block_s": self.block_s} if self.block_s else {}))
        twin.safe_point = safe_point
        self.attach(MachineLink(twin, power_on=True))
        return "machine twin"

    def attach(self, link: Any) -> None:
        """A job's machine (a fresh twin) becomes the one served."""
        if self.twin is not None and link.machine is not self.twin:
            self.clock_offset_s += float(self.twin.time_s)
        self.link, self.twin = link, link.machine

    def session_options(self) -> dict:
        """What :class:`fogwind.program.run.Session` needs to run a job on this machine."""
        return {"backend": "twin", "seed": self.seed, "block_s": self.block_s}

    def release(self, sink: Any, signal_sink: Callable[[dict], None], safe_point: Callable[[], bool]) -> None:
        """A job ended: the machine reports to the service again (no longer to the run folder)."""
        if self.twin is not None:
            self.twin.sink, self.twin.signal_sink = sink, signal_sink
            self.twin.safe_point = safe_point
            self.link.on_hold = None

    def time_s(self) -> float:
        """This machine's time [s] (a job's machine time)."""
        return float(self.twin.time_s) if self.twin is not None else 0.0

    def status(self) -> dict:
        """The twin's status (:meth:`fogwind.machine.twin.Twin.status`), each unit with ``set_tension_g``."""
        st = self.twin.status()
        for n, u in st["units"].items():
            u["set_tension_g"] = float(self.twin.units[n].set_tension_g)
        st["estop"] = bool(self.twin.estop)
        return st

    def set_points_g(self) -> dict[str, float]:
        """Both units' tension set points [g]."""
        return {n: float(u.set_tension_g) for n, u in self.twin.units.items()}

    def fault(self) -> dict | None:
        """The fault holding the machine (``kind``, ``target``, ``detected_s``, ``safe_s``), or None."""
        return self.twin.fault if self.twin is not None else None

    def estop_stopped(self) -> bool:
        """An emergency stop has stopped the machine (it stays stopped until faults are cleared)."""
        twin = self.twin
        return twin is not None and ((twin.fault or {}).get("kind") == "emergency_stop"
                                     or (twin.estop and not twin.powered))

    def schedule_estop(self) -> None:
        """At a safe point of a running command: the emergency stop strikes as the machine goes on."""
        self.twin.inject_fault("emergency_stop")

    def estop_now(self, scheduled: bool) -> None:
        """The emergency stop on a machine that is not advancing; raises MachineFault."""
        self.link.emergency_stop(scheduled)

    def clear_faults(self) -> None:
        """Clear the faults (a Refusal while the shaft turns)."""
        self.twin.clear_faults()

    def engineer(self, action: str, params: dict) -> Any:
        """``calibrate_ride`` (its report) or ``set_feedforward``."""
        if action == "calibrate_ride":
            return self.twin.calibrate_ride(params["unit"])
        self.twin.set_feedforward(params["unit"], params["on"])
        return {"unit": params["unit"], "feedforward": params["on"]}

    def unavailable(self) -> str | None:
        """Why commands cannot reach the machine now (None: they can)."""
        return None

    def identification(self) -> dict[str, str]:
        """The machine's OPC 40001 identification (:data:`~fogwind.opcua.model.MACHINE_IDENTIFICATION` names): the twin of this process."""
        from fogwind import __version__

        return {"Manufacturer": "fogwind", "Model": "fogwind winder (digital twin)", "SerialNumber": f"twin-{self.seed}",
                "ProductInstanceUri": f"urn:fogwind:twin:{self.seed}", "SoftwareRevision": __version__}

    def machine_file(self) -> dict | None:
        """The machine file a job's check and dry run use (None: the shipped one, the twin's)."""
        return None

    def tick(self) -> str | None:
        """Idle housekeeping; nothing to do on the twin."""
        return None

    def close(self) -> None:
        """Nothing to release."""


class ControllerMachine:
    """A controller over OPC UA as the served machine (module docstring).

    ``connect(sink, signal_sink)`` opens the link (an
    :class:`~fogwind.opcua.client.OpcuaBackend`; an InputError when it cannot); ``url`` is the
    ``--backend`` address it names."""

    paced_here = False   # the controller runs in its own time

    def __init__(self, url: str, connect: Callable[..., Any]):
        self.backend = url
        self._connect = connect
        self.link: Any = None
        self.clock_offset_s = 0.0   # machine time of the controllers before a reconnection [s]
        self.lost: str | None = None   # the link's failure while it stays lost
        self._handlers: tuple = ()
        self._last_try = 0.0
        self._last_time = 0.0

    def open(self, sink: Any, signal_sink: Callable[[dict], None], safe_point: Callable[[], bool]) -> str:
        """Connect, hand the controller's events and signals to the service, power the machine on."""
        self._handlers = (sink, signal_sink, safe_point)
        link = self._connect()
        self.link, self.lost = link, None
        self.release(sink, signal_sink, safe_point)
        if not link.state().get("Powered"):
            _wait_state(link)
            if not link.state().get("Powered") and not link.state().get("FaultKind"):
                link.power_on()
        return f"controller {self.backend}"

    def attach(self, link: Any) -> None:
        """The job runs on this very link (nothing to take over)."""

    def session_options(self) -> dict:
        """A job runs on the open link (``Session.controller``), which stays open after it."""
        return {"backend": self.backend, "controller": self.link}

    def release(self, sink: Any, signal_sink: Callable[[dict], None], safe_point: Callable[[], bool]) -> None:
        """A job ended: the link reports to the service again."""
        link = self.link
        if link is not None:
            link.sink, link.signal_sink, link.placed = sink, signal_sink, None
            link.safe_point = safe_point
            link.on_hold, link.hold_wanted = None, None

    def _state(self) -> dict:
        return self.link.state() if self.link is not None else {}

    def time_s(self) -> float:
        """The controller's machine time [s] (the last one heard while the link is lost)."""
        if self.link is not None:
            self._last_time = max(float(self.link.time_s), float(self._state().get("MachineTime") or 0.0))
        return self._last_time

    def status(self) -> dict:
        """The controller's state variables in the twin's status shape (user units)."""
        v = self._state()
        swapped = bool(v.get("Relays/Swapped"))
        out = {"powered": bool(v.get("Powered")), "estop": bool(v.get("EmergencyStop")), "units": {}, "axes": {},
               "shaft": {"theta_deg": float(units.rad_to_deg(v.get("MainShaft/Angle") or 0.0)),
                         "speed_dps": float(units.rads_to_dps(v.get("MainShaft/Speed") or 0.0)),
                         "coil_build_mm": float(units.m_to_mm(v.get("MainShaft/CoilBuild") or 0.0)),
                         "coil_radius_mm": float(units.m_to_mm((v.get("MainShaft/HubRadius") or 0.0)
                                                               + (v.get("MainShaft/CoilBuild") or 0.0)))}}
        for n in UNIT_NAMES:
            b = f"SupplyUnits/{n}"
            out["units"][n] = {"state": v.get(f"{b}/TensionState") or "OFF",
                               "tension_g": float(units.n_to_gf(v.get(f"{b}/Tension") or 0.0)),
                               "dancer_mm": float(units.m_to_mm(v.get(f"{b}/DancerPosition") or 0.0)),
                               "set_tension_g": float(units.n_to_gf(v.get(f"{b}/TensionSetpoint") or 0.0)),
                               "coupled": bool(v.get(f"{b}/Coupled")), "clamp": v.get(f"{b}/Clamp") or None,
                               "brake": bool(v.get(f"{b}/Brake")),
                               "channel": v.get(f"{b}/Channel") or (n if not swapped else "?")}
        for a in AXIS_NAMES:
            b = f"Axes/{a.upper()}"
            pos = v.get(f"{b}/Position") or 0.0
            out["axes"][a] = {"position": float(units.m_to_mm(pos) if a in ("x", "y", "z") else units.rad_to_deg(pos)),
                              "homed": bool(v.get(f"{b}/Homed")), "enabled": bool(v.get(f"{b}/Enabled")),
                              "faulted": bool(v.get(f"{b}/Fault"))}
        return out

    def set_points_g(self) -> dict[str, float]:
        """Both units' tension set points [g], as the controller serves them."""
        v = self._state()
        return {n: float(units.n_to_gf(v.get(f"SupplyUnits/{n}/TensionSetpoint") or 0.0)) for n in UNIT_NAMES}

    def fault(self) -> dict | None:
        """The lost link (``link_lost``), or the controller's fault, or None."""
        if self.lost or (self.link is not None and self.link.link_error):
            return {"kind": "link_lost", "target": self.backend, "message": self.lost or self.link.link_error,
                    "detected_s": None, "safe_s": None}
        v = self._state()
        if not v.get("FaultKind"):
            return None
        last = (self.link.last_fault or {}) if self.link is not None else {}
        return {"kind": v["FaultKind"], "target": v.get("FaultTarget") or None, "message": v.get("Fault") or "",
                "detected_s": last.get("detected_s"), "safe_s": last.get("safe_s")}

    def estop_stopped(self) -> bool:
        """The controller's emergency stop has stopped the machine."""
        v = self._state()
        return v.get("FaultKind") == "emergency_stop" or (bool(v.get("EmergencyStop")) and not v.get("Powered"))

    def schedule_estop(self) -> None:
        """While a command runs: ``EmergencyStop`` on the monitor session, not waiting."""
        self.link.request_emergency_stop()

    def estop_now(self, scheduled: bool) -> None:
        """``EmergencyStop`` (the controller stops the machine); raises MachineFault. A machine an
        emergency stop already stopped is left as it is."""
        if self.estop_stopped():
            return
        self.link.emergency_stop()
        _wait_state(self.link, lambda v: v.get("FaultKind") == "emergency_stop")
        raise MachineFault("emergency stop: the controller stops the running command and holds the machine safe")

    def clear_faults(self) -> None:
        """``ClearFaults`` on the controller (refused while the shaft turns, or the link is lost)."""
        if self.unavailable():
            raise FogwindError(f"clear faults: {self.unavailable()}")
        self.link.clear_faults()
        _wait_state(self.link, lambda v: not v.get("FaultKind"))

    def engineer(self, action: str, params: dict) -> Any:
        """``set_feedforward`` on the controller; ``calibrate_ride`` runs on the twin only."""
        if action == "calibrate_ride":
            raise FogwindError(f"calibrate_ride: runs on the twin (fogwind serve without --backend); the "
                               f"controller at {self.backend} has no ride calibration method")
        self.link.set_feedforward(params["unit"], params["on"])
        return {"unit": params["unit"], "feedforward": params["on"]}

    def machine_file(self) -> dict:
        """The controller's machine configuration (its subscription's values), checked
        (:func:`fogwind.opcua.configuration.configuration_record`): what a job's dry run runs on."""
        from fogwind.opcua.configuration import configuration_record

        if self.unavailable():
            raise FogwindError(f"the dry run needs the controller's machine configuration: {self.unavailable()}")
        v = self._state()
        return configuration_record(self.backend, v.get("MachineConfiguration/Toml"),
                                    v.get("MachineConfiguration/Version"))

    def unavailable(self) -> str | None:
        """The lost link, while it stays lost (None: commands reach the controller)."""
        if self.link is None or self.link.link_error:
            return (f"the link to the controller at {self.backend} is lost "
                    f"({self.lost or (self.link.link_error if self.link else '?')}); it is tried again every "
                    f"{RECONNECT_S:g} s")
        return None

    def identification(self) -> dict[str, str]:
        """The controller's own ``Identification`` variables (:data:`~fogwind.opcua.model.MACHINE_IDENTIFICATION`; "" while unknown)."""
        v = self._state()
        return {name: str(v.get(f"Identification/{name}") or "") for name in MACHINE_IDENTIFICATION}

    def tick(self) -> str | None:
        """Idle: hand on what the controller sent; a lost link is tried again (at most every
        :data:`RECONNECT_S`). Returns a message when the link was lost or came back."""
        if self.link is not None and not self.link.link_error:
            self.link.poll()
            return None
        if self.link is not None:   # lost since the last tick
            self.lost = self.link.link_error
            self._last_time = self.time_s()
            try:
                self.link.close()
            except Exception:  # noqa: BLE001 - the link is gone already
                pass
            self.link = None
            return (f"the link to the controller at {self.backend} was lost ({self.lost}); its watchdog holds the "
                    "machine in its safe state; trying again")
        now = time.monotonic()
        if now - self._last_try < RECONNECT_S:
            return None
        self._last_try = now
        try:
            self.open(*self._handlers)
        except FogwindError:
            return None
        self.clock_offset_s += self._last_time
        return (f"connected again to the controller at {self.backend}: resume the cut run from its last checkpoint "
                "(Past runs: Resume)")

    def close(self) -> None:
        """End the link (the controller's watchdog then stands guard)."""
        if self.link is not None:
            self.link.close()


def _wait_state(link: Any, done: Callable[[dict], bool] = lambda v: "Powered" in v, timeout_s: float = 5.0) -> None:
    """Until the subscriptions have brought the state ``done`` asks for (or the deadline)."""
    deadline = time.monotonic() + timeout_s
    while not done(link.state()) and time.monotonic() < deadline and not link.link_error:
        time.sleep(0.02)


def open_machine(backend: str | None, seed: int = 0, block_s: float | None = None,
                 security: Any = None) -> TwinMachine | ControllerMachine:
    """The machine ``fogwind serve --backend`` names: None or ``twin``: the twin; ``opcua://...``:
    the controller there (``security``: a security folder path, fogwind opcua-setup)."""
    from fogwind.opcua.endpoint import is_opcua, parse_endpoint

    if backend in (None, "twin"):
        return TwinMachine(seed, block_s)
    if not is_opcua(backend):
        raise InputError(f"--backend {backend!r}: choose twin or opcua://HOST:PORT[/PATH]")
    url = str(parse_endpoint(backend))

    def connect() -> Any:
        from fogwind.opcua.client import open_controller

        return open_controller(url, security)

    return ControllerMachine(url, connect)

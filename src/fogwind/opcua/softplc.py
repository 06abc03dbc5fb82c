"""The soft PLC: the winder's information model served on 127.0.0.1 with the digital twin behind it.

What a real controller does, done here on the twin so the whole hardware path runs without hardware:

* every ``Commands`` method runs the :class:`~fogwind.machine.backend.Backend` method of that
  name on :class:`~fogwind.program.machine_link.MachineLink` over a
  :class:`~fogwind.machine.twin.Twin`, in one worker thread (commands are serialised, as on a
  PLC), and answers :data:`~fogwind.opcua.model.METHOD_OUTPUTS`: a refusal comes back as
  Status 1 with the twin's message, a fault as Status 2 (the machine is in its safe state);
* the twin is paced in real time: machine time runs at ``speed`` times the wall clock
  (None: as fast as it computes); the pacing sleeps at the twin's safe points, between blocks;
* every machine event and every block of signals is an OPC UA event
  (``MachineEventType``, ``SignalBlockEventType``) with a sequence number; a method answers
  only once the events it caused are queued to the subscriptions, and its outputs name the last
  sequence numbers, so a client knows when it has them all; the state variables follow at every
  safe point;
* its own watchdog: once a host has written ``Heartbeat/Counter``, the counter must change at
  least every ``watchdog_s`` seconds of wall time; when it stops, a running wind is held at its
  next safe point and the machine brought to its safe state (shaft stopped, both units OFF,
  brakes on), a ``watchdog`` machine event is emitted and ``Heartbeat/Tripped`` set. Commands are
  refused while the heartbeat stays lost; it clears when the heartbeat comes back;
* a hold (``RequestHold``) stops a running wind at its next safe point, at rest, emits a ``held``
  event with what it wound and has left, and waits for ``ResumeHold`` (go on with the turns left,
  or abort: Status 3); a lost heartbeat or an ``EmergencyStop`` answers it with abort;
* ``EmergencyStop`` acts at once, also while a command runs (at the twin's next safe point);
* the machine file it runs is served as ``MachineConfiguration/Toml`` with its SHA-256 as
  ``MachineConfiguration/Version``, so a host's dry run runs on the controller's machine.

Events are also kept in memory (:attr:`SoftPlc.events`) for tests and diagnostics.
"""

from __future__ import annotations

import asyncio
import json
import math
import queue
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from typing import Any

from asyncua import Server, ua

from fogwind import __version__, units
from fogwind.errors import FogwindError
from fogwind.machine.backend import CommandAborted, MachineFault
from fogwind.machine.events import make_event
from fogwind.opcua.address_space import VARIANT, WinderNodes, build, set_build_info
from fogwind.opcua.configuration import config_version
from fogwind.opcua.endpoint import PATH
from fogwind.opcua.arguments import check_arguments
from fogwind.opcua.model import (ABSENT, MODEL_VERSION, NAMESPACE_URI, ROOT, SEVERITY_SIGNALS,
                                 STATUS_ABORTED, STATUS_DONE, STATUS_FAULT, STATUS_REFUSED, VARIABLES, Method,
                                 analog_ranges, severity)
from fogwind.vocabulary import UNIT_NAMES

DEFAULT_PORT = 4840
WATCHDOG_POLL_S = 0.05
TYPES = {v.path: v.type for v in VARIABLES}


def parse_speed(text: str) -> float | None:
    """``--speed``: 1, 10, 100 or max (None: as fast as the twin computes)."""
    from fogwind.errors import InputError
    from fogwind.server.machine import SPEEDS   # the one home of the speed factors (fogwind serve's too)

    if text not in SPEEDS:
        raise InputError(f"--speed {text!r}: choose one of {', '.join(SPEEDS)}")
    return SPEEDS[text]


def decode_inputs(method: Method, values: list) -> dict[str, Any]:
    """The method's input values as the Backend method's keyword arguments (absent -> None)."""
    out: dict[str, Any] = {}
    for arg, value in zip(method.inputs, values):
        if arg.optional:
            absent = ABSENT[arg.type]
            if (isinstance(absent, float) and isinstance(value, float) and math.isnan(value)) or value == absent:
                value = None
        out[arg.name] = value
    return out


def signal_fields(sig: dict) -> dict[str, list]:
    """A twin signal block (user units) as the SignalBlockEventType's fields (SI)."""
    def lst(x):
        return [float(v) for v in x]

    out = {"SampleTime": lst(sig["t_s"]), "ShaftAngle": lst(sig["theta_rad"]),
           "ShaftSpeed": lst(units.dps_to_rads(sig["shaft_dps"]))}
    for u in UNIT_NAMES:
        out[f"LoadCell{u}"] = lst(units.gf_to_n(sig[f"load_cell_{u}_g"]))
        out[f"Tension{u}"] = lst(units.gf_to_n(sig[f"tension_{u}_g"]))
        out[f"Dancer{u}"] = lst(units.mm_to_m(sig[f"dancer_{u}_mm"]))
        out[f"SpoolSpeed{u}"] = lst(sig[f"spool_{u}_rads"])
    return out


def _json_default(obj: Any) -> Any:
    return obj.tolist() if hasattr(obj, "tolist") else str(obj)


class SoftPlc:
    """Serve the winder model on ``host:port`` with a fresh twin behind it.

    Parameters
    ----------
    host, port
        Where the endpoint ``opc.tcp://HOST:PORT/fogwind/`` listens.
    speed
        Machine seconds per wall-clock second (None: as fast as the twin computes).
    watchdog_s
        Heartbeat timeout [s of wall time].
    seed, block_s
        The twin's noise seed and block length [s] (None: its default).
    machine
        The machine file the twin runs (a ``--machine`` TOML; None: the shipped one).
    path
        The endpoint's path (``/fogwind/``; :data:`fogwind.opcua.endpoint.PATH`).
    security
        A :class:`~fogwind.opcua.security.SecurityFolder`: Basic256Sha256 SignAndEncrypt only, its
        users by password, no anonymous session (None: no security, loopback only).
    """

    def __init__(self, host: str = "127.0.0.1", port: int = DEFAULT_PORT, *, speed: float | None = 1.0,
                 watchdog_s: float = 2.0, seed: int = 0, block_s: float | None = None, security: Any = None,
                 machine: Any = None, path: str = PATH):
        from fogwind.machine.params import default_machine_path, machine_file_record

        self.machine_file = machine_file_record(machine if machine is not None else default_machine_path())
        self.path = path
        self.host, self.port, self.speed, self.watchdog_s = host, port, speed, watchdog_s
        self.security = security   # a SecurityFolder (fogwind.opcua.security), or None: no security
        self.seed, self.block_s = seed, block_s
        self.server: Server | None = None
        self.nodes: WinderNodes | None = None
        self.loop: asyncio.AbstractEventLoop | None = None
        self.worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="softplc-twin")
        self.queue: asyncio.Queue | None = None
        self.events: list[dict] = []
        self.event_seq = 0
        self.signal_seq = 0
        self.hold_requested = False
        self.held = False
        self._answers: queue.Queue = queue.Queue()   # ResumeHold's answers to a held wind
        self.estop_requested = False   # an EmergencyStop while a command runs: scheduled at its next safe point
        self.estop_scheduled = False
        self._last_load: dict[str, float] = {}
        self.tripped = False
        self.trip_handled = False   # the safe state reached since the watchdog last tripped
        self.busy = False
        self._lock = threading.Lock()
        self._t0 = 0.0
        self._wall0 = time.monotonic()
        self._tasks: list[asyncio.Task] = []

    # the twin's thread ------------------------------------------------------------------
    def _make_machine(self) -> None:
        from fogwind.machine.params import machine_params_of
        from fogwind.machine.twin import Twin
        from fogwind.program.machine_link import MachineLink

        self.twin = Twin(machine_params_of(self.machine_file), sink=self, signal_sink=self._signals, seed=self.seed,
                         **({"block_s": self.block_s} if self.block_s else {}))
        self.twin.safe_point = self._safe_point
        self.link = MachineLink(self.twin, power_on=False)
        self.link.on_hold = self._held

    def emit(self, event: dict) -> None:
        """The twin's event sink: number the event and queue it as a MachineEvent."""
        with self._lock:
            self.event_seq += 1
            seq, signal_seq = self.event_seq, self.signal_seq
        self.events.append(event)
        details = {k: v for k, v in event.items() if k not in ("time_s", "kind")}
        self._put(("event", {"Sequence": seq, "MachineTime": float(event["time_s"]), "Kind": str(event["kind"]),
                             "Details": json.dumps(details, default=_json_default), "SignalSequence": signal_seq}))

    def _signals(self, sig: dict) -> None:
        if len(sig["t_s"]):
            self._last_load = {u: float(units.gf_to_n(sig[f"load_cell_{u}_g"][-1])) for u in UNIT_NAMES}
        with self._lock:
            self.signal_seq += 1
            seq, event_seq = self.signal_seq, self.event_seq
        self._put(("signals", {"Sequence": seq, "EventSequence": event_seq, **signal_fields(sig)}))

    def _put(self, item: tuple) -> None:
        self.loop.call_soon_threadsafe(self.queue.put_nowait, item)

    def _safe_point(self) -> bool:
        if self.estop_requested and not self.estop_scheduled:
            self.twin.inject_fault("emergency_stop")
            self.estop_scheduled = True
        self._put(("status", self._status()))
        if self.speed is not None:
            target = self._wall0 + (self.twin.time_s - self._t0) / self.speed
            while not self.hold_requested and (left := target - time.monotonic()) > 0:
                time.sleep(min(left, WATCHDOG_POLL_S))
        return self.hold_requested

    def _held(self, done: dict) -> bool:
        """The twin's hold handler: the wind is held at rest; say so and wait for ResumeHold
        (a tripped watchdog or an emergency stop: abort)."""
        self.hold_requested = False
        while not self._answers.empty():
            self._answers.get_nowait()
        self.emit(make_event(self.twin.time_s, "held", **done))
        self.held = True
        self._put(("status", self._status()))
        try:
            while not (self.tripped or self.estop_requested):
                try:
                    proceed = self._answers.get(timeout=WATCHDOG_POLL_S)
                except queue.Empty:
                    continue
                self._t0, self._wall0 = self.twin.time_s, time.monotonic()   # pacing starts again from here
                return bool(proceed)
            return False
        finally:
            self.held = False
            self._put(("status", self._status()))

    def _status(self) -> dict[str, Any]:
        """The state variables' values (paths of :data:`~fogwind.opcua.model.VARIABLES`), SI."""
        st = self.twin.status()
        fault = st["fault"] or {}
        out: dict[str, Any] = {"MachineTime": float(st["time_s"]), "Powered": bool(st["powered"]),
                               "Fault": "" if not st["fault"] else str(fault.get("message") or fault),
                               "FaultKind": str(fault.get("kind") or ""), "FaultTarget": str(fault.get("target") or ""),
                               "EmergencyStop": bool(self.twin.estop), "Held": self.held,
                               "Heartbeat/Tripped": self.tripped,
                               "MachineryBuildingBlocks/MachineryItemState/CurrentState":
                                   "OutOfService" if self.tripped or st["fault"] else
                                   "Executing" if self.busy else "NotExecuting"}
        for n, ax in st["axes"].items():
            pos = ax["position"]
            base = f"Axes/{n.upper()}"
            out[f"{base}/Position"] = float(units.mm_to_m(pos) if n in ("x", "y", "z") else units.deg_to_rad(pos))
            out[f"{base}/Homed"], out[f"{base}/Enabled"] = bool(ax["homed"]), bool(ax["enabled"])
            out[f"{base}/Fault"] = bool(ax["faulted"])
        for n, u in st["units"].items():
            base = f"SupplyUnits/{n}"
            out[f"{base}/TensionState"] = str(u["state"])
            out[f"{base}/Tension"] = float(units.gf_to_n(u["tension_g"]))
            out[f"{base}/TensionSetpoint"] = float(units.gf_to_n(self.twin.units[n].set_tension_g))
            out[f"{base}/LoadCell"] = self._last_load.get(n, math.nan)
            out[f"{base}/DancerPosition"] = float(units.mm_to_m(u["dancer_mm"]))
            out[f"{base}/Brake"], out[f"{base}/Coupled"] = bool(u["brake"]), bool(u["coupled"])
            out[f"{base}/Clamp"] = int(u["clamp"] or 0)
            out[f"{base}/Channel"] = str(u["channel"])
        sh = st["shaft"]
        out["MainShaft/Angle"] = float(units.deg_to_rad(sh["theta_deg"]) % (2 * math.pi))
        out["MainShaft/Speed"] = float(units.dps_to_rads(sh["speed_dps"]))
        out["MainShaft/CoilBuild"] = float(units.mm_to_m(sh["coil_build_mm"]))
        out["MainShaft/HubRadius"] = float(units.mm_to_m(sh["hub_radius_mm"]))
        for i, c in st["clamps"].items():
            out[f"RideClamps/Clamp{i}/Closed"], out[f"RideClamps/Clamp{i}/Detected"] = bool(c["closed"]), bool(c["detected"])
            out[f"RideClamps/Clamp{i}/Unit"] = str(c["unit"] or "")
        out["Relays/Swapped"] = bool(st["relays_swapped"])
        return out

    def _execute(self, method: Method, kwargs: dict) -> list:
        """Run one command on the twin (the worker thread); the METHOD_OUTPUTS values."""
        self.busy, self.hold_requested = True, self.tripped
        self._t0, self._wall0 = self.twin.time_s, time.monotonic()
        status, message, data = STATUS_DONE, "", ""
        try:
            if self.tripped:
                status, message = STATUS_REFUSED, (f"{method.name}: refused: the controller's watchdog tripped "
                                                   "(heartbeat lost); the machine is in its safe state")
            elif method.backend is not None:
                getattr(self.link, method.backend)(**kwargs)
                if method.backend == "checkpoint":
                    data = json.dumps(self.link.snapshot, default=_json_default)
            elif method.name == "PowerOn":
                self.twin.power_on()
            elif method.name == "EmergencyStop":
                self.link.emergency_stop(scheduled=self.estop_scheduled)
            elif method.name == "ClearFaults":
                self.twin.clear_faults()
                self.estop_requested = self.estop_scheduled = False
            elif method.name == "Restore":
                snapshot = json.loads(kwargs["Snapshot"])
                self.twin.restore(snapshot)
                self.link.restore_parameters(snapshot)
        except CommandAborted as exc:
            status, message = STATUS_ABORTED, str(exc)
        except MachineFault as exc:
            status, message = STATUS_FAULT, str(exc)
        except FogwindError as exc:
            status, message = STATUS_REFUSED, str(exc)
        except Exception as exc:  # a defect of the controller: still a safe state and an answer
            self._safe_state(f"controller error: {exc}")
            status, message = STATUS_FAULT, f"controller error: {type(exc).__name__}: {exc}"
        if self.estop_requested and method.name != "ClearFaults":   # pressed while the command ran
            try:
                self.link.emergency_stop(scheduled=self.estop_scheduled)
            except MachineFault as exc:
                status, message = STATUS_FAULT, str(exc) if status != STATUS_FAULT else message
            self.estop_requested = self.estop_scheduled = False
        if self.tripped and status in (STATUS_DONE, STATUS_ABORTED):
            status, message = STATUS_FAULT, ("the controller's watchdog tripped (heartbeat lost): "
                                             "the machine was brought to its safe state")
        if self.tripped and not self.trip_handled:
            self._safe_state("watchdog")
            self._emit_watchdog()
        self.busy = False
        self._put(("status", self._status()))
        return [status, message, float(self.twin.time_s), self.event_seq, self.signal_seq, data]

    def _safe_state(self, reason: str) -> None:
        """Shaft stopped, both units OFF (brakes on); whatever refuses, the rest still runs."""
        try:
            self.link.safe_stop(reason)
        except FogwindError:
            for unit in UNIT_NAMES:
                try:
                    self.twin.set_tension_state(unit, "OFF")
                except FogwindError:
                    pass

    def _emit_watchdog(self) -> None:
        self.trip_handled = True
        units_now = self.twin.status()["units"]
        self.emit(make_event(self.twin.time_s, "watchdog", reason="heartbeat lost", timeout_s=self.watchdog_s,
                             states={u: s["state"] for u, s in units_now.items()}))

    def _watchdog_stop(self) -> None:
        """The watchdog tripped with no command running: the safe state now (a running command
        reaches it when it ends, held at its next safe point)."""
        if not self.busy and self.tripped and not self.trip_handled:
            self._safe_state("watchdog")
            self._emit_watchdog()
            self._put(("status", self._status()))

    # the server's loop ------------------------------------------------------------------
    async def _handle(self, method: Method, values: list) -> list:
        answer = [STATUS_DONE, "", float(self.twin.time_s), self.event_seq, self.signal_seq, ""]
        if method.name == "RequestHold":
            self.hold_requested = True
            return answer
        if method.name == "ResumeHold":
            if not self.held:
                return [STATUS_REFUSED, "ResumeHold: refused: no wind is held"] + answer[2:]
            self._answers.put(bool(values[0]))
            return answer
        if method.name == "EmergencyStop" and self.busy:   # the running command stops at its next safe point
            self.estop_requested = True
            return answer
        outputs = await self.loop.run_in_executor(self.worker, self._execute, method, decode_inputs(method, values))
        await self.queue.join()   # every event the command caused is with the subscriptions
        return outputs

    async def _pump(self) -> None:
        generators = {kind: await self._generators(etype) for kind, etype in
                      (("event", "MachineEventType"), ("signals", "SignalBlockEventType"))}
        written = self._written
        while True:
            kind, payload = await self.queue.get()
            try:
                if kind == "status":   # only what changed: each write notifies every subscriber
                    for path, value in payload.items():
                        if path in written and _same(written[path], value):
                            continue
                        await self.nodes.variables[path].write_value(ua.Variant(value, VARIANT[TYPES[path]]))
                        written[path] = value
                else:
                    level = severity(payload["Kind"]) if kind == "event" else SEVERITY_SIGNALS
                    for gen in generators[kind]:   # subscribed on Winder, and on the Server object
                        for name, value in payload.items():
                            setattr(gen.event, name, value)
                        gen.event.Message = ua.LocalizedText(payload.get("Kind", "signals"))
                        gen.event.Severity = level
                        await gen.trigger()
                    last = "Events/LastSequence" if kind == "event" else "Events/LastSignalSequence"
                    await self.nodes.variables[last].write_value(ua.Variant(int(payload["Sequence"]), ua.VariantType.UInt32))
            finally:
                self.queue.task_done()

    async def _generators(self, etype: str) -> list:
        """Event generators of ``etype`` on Winder and on the Server object (asyncua delivers an
        event only to the monitored items of its emitting node); both name Winder as the source."""
        out = []
        for emitter in (self.nodes.winder, self.server.nodes.server):
            gen = await self.server.get_event_generator(self.nodes.event_types[etype], emitter)
            gen.event.SourceNode, gen.event.SourceName = self.nodes.winder.nodeid, ROOT
            out.append(gen)
        return out

    async def _watchdog(self) -> None:
        node = self.nodes.variables["Heartbeat/Counter"]
        last, last_change, armed = await node.read_value(), time.monotonic(), False
        while True:
            await asyncio.sleep(WATCHDOG_POLL_S)
            value, now = await node.read_value(), time.monotonic()
            if value != last:
                last, last_change, armed = value, now, True
                if self.tripped:
                    self.tripped = False
                    await self.nodes.variables["Heartbeat/Tripped"].write_value(False)
                    self._written["Heartbeat/Tripped"] = False
            elif armed and not self.tripped and now - last_change > self.watchdog_s:
                self.tripped, self.hold_requested, self.trip_handled = True, True, False
                await self.nodes.variables["Heartbeat/Tripped"].write_value(True)
                self._written["Heartbeat/Tripped"] = True
                self.loop.run_in_executor(self.worker, self._watchdog_stop)

    async def start(self) -> None:
        """Build the twin and the server and start serving (returns once it listens)."""
        self.loop = asyncio.get_running_loop()
        self.queue = asyncio.Queue()
        self._written: dict[str, Any] = {}   # the state variables' values as last written (_pump)
        await self.loop.run_in_executor(self.worker, self._make_machine)
        if self.security is not None:
            from fogwind.opcua.security import PasswordUsers, secure_server

            server = Server(user_manager=PasswordUsers(self.security.users))
        else:
            server = Server()
        await server.init()
        server.set_endpoint(f"opc.tcp://{self.host}:{self.port}{self.path}")
        server.set_server_name("fogwind soft PLC")
        if self.security is not None:
            await secure_server(server, self.security)
        else:
            server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
        self.server = server
        await set_build_info(server, f"{NAMESPACE_URI}:softplc", "fogwind soft PLC")
        plant = self.twin.unit_model.plant
        self.nodes = await build(server, self._handle, checker=check_arguments,
                                 ranges=analog_ranges(self.twin.p, (plant.travel_min, plant.travel_max)))
        ident = {"Manufacturer": "fogwind", "Model": "fogwind soft PLC (digital twin)", "SerialNumber": "twin-0",
                 "ProductInstanceUri": f"{NAMESPACE_URI}:softplc", "SoftwareRevision": __version__,
                 "ModelVersion": MODEL_VERSION}
        for name, value in ident.items():
            await self.nodes.variables[f"Identification/{name}"].write_value(value)
        await self.nodes.variables["MachineryBuildingBlocks/MachineryOperationMode/CurrentState"].write_value("Processing")
        await self.nodes.variables["Heartbeat/Timeout"].write_value(float(self.watchdog_s))
        toml = self.machine_file["toml"]
        await self.nodes.variables["MachineConfiguration/Toml"].write_value(toml)
        await self.nodes.variables["MachineConfiguration/Version"].write_value(config_version(toml))
        await server.start()
        self._tasks = [asyncio.create_task(self._pump()), asyncio.create_task(self._watchdog())]
        self._put(("status", await self.loop.run_in_executor(self.worker, self._status)))

    async def stop(self) -> None:
        """Stop serving: the pump and watchdog tasks, the server, the twin's worker thread."""
        for task in self._tasks:
            task.cancel()
        if self.server is not None:
            await self.server.stop()
        self.worker.shutdown(wait=False, cancel_futures=True)

    async def serve_forever(self, ready: Any = None) -> None:
        """Start, call ``ready()`` (if given), then serve until cancelled."""
        await self.start()
        if ready is not None:
            ready()
        try:
            await asyncio.Event().wait()
        finally:
            await self.stop()


def _same(a: Any, b: Any) -> bool:
    """Equal values, NaN equal to NaN (a variable not yet known stays unwritten)."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return type(a) is type(b) and a == b

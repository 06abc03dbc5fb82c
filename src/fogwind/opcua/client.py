"""The hardware backend: an OPC UA client implementing :class:`fogwind.machine.backend.Backend`
against the winder's information model (:mod:`fogwind.opcua.model`).

Two sessions to the controller, as a supervising host needs: the *command* session calls the
``Commands`` methods (one at a time; a wind's call returns when the wind has ended), the *monitor*
session keeps the subscriptions (every ``MachineEventType`` and ``SignalBlockEventType`` event)
and writes ``Heartbeat/Counter`` every ``heartbeat_s``, so the link is watched while a long
command runs. The asyncua clients run on their own event loop in a background thread; the
Backend methods are ordinary blocking calls made from the interpreter's thread.

Events and signal blocks are handed to ``sink`` (``emit``, as the twin's event sink) and
``signal_sink`` (the twin's signal dict, user units, as the run folder's recorder takes it) in
the order the controller emitted them (each carries the other stream's sequence number), while a
command runs and completely before its call returns (its outputs name the last sequence numbers).
A gap (a lost event or block) is recorded as an ``opcua_lost`` event, never hidden.

The state variables (:data:`~fogwind.opcua.model.VARIABLES`) are kept by a data-change subscription
of the monitor session (:meth:`OpcuaBackend.state`: the last value of each, no round trip).

A pause holds a running wind at the controller (``RequestHold``): the controller's ``held`` event
comes back, the client asks its ``on_hold`` handler (the interpreter's, as on the twin) in the
caller's thread and answers ``ResumeHold`` (go on with the turns left, or abort).

How a call ends: Status 0 returns; 1 raises :class:`MachineRefusal` with the controller's message;
2 raises :class:`MachineFault`; 3 raises :class:`CommandAborted`. A lost link (the controller
gone, the connection dropped) raises :class:`MachineFault` saying so: the controller's watchdog
takes the machine to its safe state once the heartbeat stops.
"""

from __future__ import annotations

import asyncio
import inspect
import json
import logging
import queue
import threading
import time
from typing import Any, Callable
from urllib.parse import urlsplit

from fogwind import units
from fogwind.errors import InputError
from fogwind.machine.backend import Backend, CommandAborted, MachineFault, MachineRefusal
from fogwind.machine.events import make_event
from fogwind.opcua.arguments import CallRefused
from fogwind.opcua.endpoint import Endpoint, same_path
from fogwind.opcua.model import (ABSENT, MODEL_VERSION, NAMESPACE_URI, ROOT, STATUS_ABORTED, STATUS_DONE,
                                 STATUS_FAULT, STATUS_REFUSED, VARIABLES, Method, all_methods, method_by_backend_name)
from fogwind.vocabulary import UNIT_NAMES

COMMAND_TIMEOUT_S = 24 * 3600.0   # a command's call lasts as long as the command (the monitor watches the link)
POLL_S = 0.05
METHODS = {m.name: m for m in all_methods()}
SESSION_TIMEOUT_MS = 600_000   # what asyncua servers grant at most (asking more only logs a warning)


def encode_inputs(method: Method, kwargs: dict) -> list:
    """Keyword arguments of a Backend call as the method's input Variants (None -> the type's absent value)."""
    from asyncua import ua

    from fogwind.opcua.address_space import VARIANT

    out = []
    for arg in method.inputs:
        value = kwargs.get(arg.name)
        if value is None:
            value = ABSENT[arg.type]
        elif arg.type == "Double":
            value = float(value)
        elif arg.type == "Int32":
            value = int(value)
        out.append(ua.Variant(value, VARIANT[arg.type]))
    return out


def twin_signals(fields: dict) -> dict:
    """A SignalBlockEventType's fields (SI) as the twin's signal dict (user units, numpy arrays)."""
    import numpy as np

    def arr(name):
        return np.asarray(fields[name] or [], dtype=float)

    sig = {"t_s": arr("SampleTime"), "theta_rad": arr("ShaftAngle"), "shaft_dps": units.rads_to_dps(arr("ShaftSpeed"))}
    for u in UNIT_NAMES:
        sig[f"load_cell_{u}_g"] = units.n_to_gf(arr(f"LoadCell{u}"))
        sig[f"tension_{u}_g"] = units.n_to_gf(arr(f"Tension{u}"))
        sig[f"dancer_{u}_mm"] = units.m_to_mm(arr(f"Dancer{u}"))
        sig[f"spool_{u}_rads"] = arr(f"SpoolSpeed{u}")
    return sig


class _Stream:
    """Events and signal blocks as they arrive (the monitor's thread), merged back into emission order."""

    def __init__(self) -> None:
        self.inbox: queue.Queue = queue.Queue()
        self.arrived = threading.Event()   # set by each notification: the caller's thread wakes at once
        self.events: dict[int, dict] = {}
        self.blocks: dict[int, dict] = {}
        self.event_seq = 0      # the last one handed on
        self.signal_seq = 0
        self.paths: dict[Any, str] = {}    # state variable node id -> its path (the data-change subscription)
        self.values: dict[str, Any] = {}   # state variable path -> its last value

    def event_notification(self, event: Any) -> None:   # asyncua's subscription handler
        fields = event.get_event_props_as_fields_dict()
        values = {k: v.Value for k, v in fields.items()}
        self.inbox.put(("signals" if "SampleTime" in values else "event", values))
        self.arrived.set()

    def datachange_notification(self, node: Any, value: Any, data: Any) -> None:   # asyncua's, the state variables
        path = self.paths.get(node.nodeid)
        if path is not None:
            self.values[path] = value

    def status_change_notification(self, status: Any) -> None:
        pass

    def take(self) -> None:
        while True:
            try:
                kind, values = self.inbox.get_nowait()
            except queue.Empty:
                return
            seq = int(values["Sequence"])
            if seq > (self.signal_seq if kind == "signals" else self.event_seq):   # not from before this host
                (self.blocks if kind == "signals" else self.events)[seq] = values

    def start_after(self, event_seq: int, signal_seq: int) -> None:
        """This host's stream begins after these (what the controller emitted before it subscribed:
        another run's events, not lost ones)."""
        self.event_seq, self.signal_seq = max(self.event_seq, event_seq), max(self.signal_seq, signal_seq)
        self.events = {k: v for k, v in self.events.items() if k > self.event_seq}
        self.blocks = {k: v for k, v in self.blocks.items() if k > self.signal_seq}

    def ready(self) -> list[tuple[str, dict]]:
        """What can be handed on now, in emission order."""
        out = []
        while True:
            ev = self.events.get(self.event_seq + 1)
            bl = self.blocks.get(self.signal_seq + 1)
            if ev is not None and int(ev["SignalSequence"] or 0) <= self.signal_seq:
                self.event_seq += 1
                out.append(("event", self.events.pop(self.event_seq)))
            elif bl is not None and int(bl["EventSequence"] or 0) <= self.event_seq:
                self.signal_seq += 1
                out.append(("signals", self.blocks.pop(self.signal_seq)))
            else:
                return out


def _reason(exc: BaseException) -> str:
    """One line for a failed connection (asyncua's service errors name their status code)."""
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else "timed out"
    return f"{type(exc).__name__}: {text}"


def _quiet_library_logs() -> None:
    """asyncua logs a lost link as tracebacks; fogwind reports it once, in its own line. Without a
    logging set-up of the caller's (the CLI has none), its records below CRITICAL are dropped."""
    if not logging.getLogger().handlers:
        logging.getLogger("asyncua").setLevel(logging.CRITICAL)


class OpcuaBackend(Backend):
    """Implements :class:`fogwind.machine.backend.Backend` on an OPC UA controller serving the winder model.

    Parameters
    ----------
    endpoint
        The controller (``opcua://HOST:PORT``, :func:`fogwind.opcua.endpoint.parse_endpoint`).
    sink, signal_sink
        Receive the machine's events and signal blocks (as the twin's ``sink`` and ``signal_sink``).
    placed
        The run's placement: a ``layer`` command then winds the placement's turns of that layer
        (:func:`~fogwind.program.machine_link.placed_windings`), each sent as a ``WindLayer``
        with its own turns, pitch and start, as the twin's link winds them.
    security, password
        A :class:`~fogwind.opcua.security.SecurityFolder` and the password of ``endpoint.user``:
        Basic256Sha256 SignAndEncrypt with the folder's certificates (None: no security).
    hold_wanted
        Asked while a command runs; a true answer asks the controller to hold it (``RequestHold``).
    connect_timeout_s, heartbeat_s, drain_timeout_s
        Connecting, the heartbeat period, and how long a finished command waits for its last events [s].
    supervise
        False: a look at the controller only (the monitor session, its model checked, :meth:`read`);
        no command session, no subscriptions, no heartbeat (its watchdog is not armed by it).
    """

    def __init__(self, endpoint: Endpoint, *, sink: Any = None, signal_sink: Callable[[dict], None] | None = None,
                 placed: Any = None, security: Any = None, password: str | None = None, hold_wanted: Callable[[], bool] | None = None,
                 connect_timeout_s: float = 5.0, heartbeat_s: float = 0.5, drain_timeout_s: float = 30.0,
                 supervise: bool = True):
        self.supervise = supervise
        self.endpoint = endpoint
        self.security, self.password = security, password
        self.sink, self.signal_sink, self.hold_wanted = sink, signal_sink, hold_wanted
        self.connect_timeout_s, self.heartbeat_s, self.drain_timeout_s = connect_timeout_s, heartbeat_s, drain_timeout_s
        self.placed = placed  # the run's placement (program.wound_coil.PlacedTurns), or None
        self.on_hold = None   # the HoldHandler asked when the controller holds a wind (None: abort it)
        #: called in the caller's thread while a command runs, at every notification (at least every
        #: POLL_S): a host's supervision between the controller's safe points (the console's publish)
        self.safe_point: Callable[[], None] | None = None
        self._held: dict | None = None
        self.snapshot: dict | None = None
        self.last_fault: dict | None = None
        self.time_s = 0.0
        self.link_error: str | None = None
        self.stream = _Stream()
        _quiet_library_logs()
        self.methods = method_by_backend_name()
        self.loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self.loop.run_forever, name="opcua-client", daemon=True)
        self._thread.start()
        self._heartbeat_task = None
        try:
            self._run(self._connect(), connect_timeout_s * 3)
        except BaseException:
            self.close()
            raise

    # the client's loop ------------------------------------------------------------------
    def _run(self, coro: Any, timeout: float) -> Any:
        return asyncio.run_coroutine_threadsafe(coro, self.loop).result(timeout)

    async def _connect(self) -> None:
        from asyncua import Client, ua

        from fogwind.opcua.address_space import node_id

        where = f"--backend {self.endpoint}"
        self.monitor = Client(self.endpoint.url, timeout=self.connect_timeout_s)
        # the command session's requests wait behind a running command: no keep-alive probe on it
        # (asyncua's would time out during a long wind); the monitor session watches the link
        self.command = Client(self.endpoint.url, timeout=COMMAND_TIMEOUT_S, watchdog_intervall=COMMAND_TIMEOUT_S)

        async def lost(exc: Exception) -> None:
            self.link_error = self.link_error or f"{type(exc).__name__}: {exc}"

        self.monitor.connection_lost_callback = lost
        self.command.connection_lost_callback = lost
        for client in (self.monitor, self.command):
            client.session_timeout = SESSION_TIMEOUT_MS
        if self.security is not None:
            from fogwind.opcua.security import secure_client

            if not self.endpoint.user:
                raise InputError(f"{where}: a secured link needs a user: opcua://USER@HOST:PORT")
            for client in (self.monitor, self.command):
                await secure_client(client, self.security, self.endpoint.user, self.password or "")
        try:
            await asyncio.wait_for(self.monitor.connect(), self.connect_timeout_s)
        except Exception as exc:   # refused, unreachable, a certificate that does not match: one line
            hint = ("; the certificates of --opcua-security must be the controller's folder's (fogwind opcua-setup)"
                    if self.security is not None and not isinstance(exc, ua.UaStatusCodeError) else "")
            raise InputError(f"{where}: cannot connect to the controller ({_reason(exc)}){hint}") from None
        served = {urlsplit(e.EndpointUrl).path for e in await self.monitor.get_endpoints()}
        if not any(same_path(self.endpoint.path, p) for p in served):
            await self.monitor.disconnect()
            raise InputError(f"{where}: the controller serves no endpoint at path {self.endpoint.path} (it serves "
                             f"{', '.join(sorted(p or '/' for p in served))})")
        namespaces = await self.monitor.get_namespace_array()
        if NAMESPACE_URI not in namespaces:
            await self.monitor.disconnect()
            raise InputError(f"{where}: the server does not serve the fogwind winder model (no namespace {NAMESPACE_URI})")
        ns = namespaces.index(NAMESPACE_URI)
        self.ns = ns
        try:
            version = await self.monitor.get_node(node_id(ns, ROOT, "Identification", "ModelVersion")).read_value()
        except ua.UaError:
            version = None
        if version != MODEL_VERSION:
            await self.monitor.disconnect()
            raise InputError(f"{where}: the server's winder model is version {version!r}; this fogwind speaks "
                             f"version {MODEL_VERSION!r}")
        if not self.supervise:
            self.command = None
            return
        try:
            await asyncio.wait_for(self.command.connect(), self.connect_timeout_s)
        except Exception as exc:   # refused, unreachable, a certificate that does not match: one line
            await self.monitor.disconnect()
            raise InputError(f"{where}: cannot open the command session ({_reason(exc)})") from None
        self.commands = self.command.get_node(node_id(ns, ROOT, "Commands"))
        self.heartbeat = self.monitor.get_node(node_id(ns, ROOT, "Heartbeat", "Counter"))
        winder = self.monitor.get_node(node_id(ns, ROOT))
        params = ua.CreateSubscriptionParameters(RequestedPublishingInterval=20, RequestedLifetimeCount=10000,
                                                 RequestedMaxKeepAliveCount=100, MaxNotificationsPerPublish=0,
                                                 PublishingEnabled=True, Priority=0)
        self.subscription = await self.monitor.create_subscription(params, self.stream)
        for name in ("MachineEventType", "SignalBlockEventType"):
            etype = self.monitor.get_node(node_id(ns, name))
            await self.subscription.subscribe_events(winder, etype, queuesize=100000)
        state = [self.monitor.get_node(node_id(ns, ROOT, *v.path.split("/"))) for v in VARIABLES]
        self.stream.paths = {n.nodeid: v.path for n, v in zip(state, VARIABLES)}
        await self.subscription.subscribe_data_change(state, queuesize=1)
        # subscribed: everything the controller emits from now on reaches this host; what it
        # emitted before (an earlier run's events) is not this run's and is not a loss
        last = [await self.monitor.get_node(node_id(ns, ROOT, "Events", name)).read_value()
                for name in ("LastSequence", "LastSignalSequence")]
        self.stream.start_after(int(last[0] or 0), int(last[1] or 0))
        await self.heartbeat.write_value(ua.Variant(1, ua.VariantType.UInt32))
        self._heartbeat_task = asyncio.ensure_future(self._beat())
        # a watchdog tripped by a lost host clears once it sees this host's heartbeat: wait for it
        tripped = self.monitor.get_node(node_id(ns, ROOT, "Heartbeat", "Tripped"))
        deadline = time.monotonic() + self.connect_timeout_s + 4 * self.heartbeat_s
        while await tripped.read_value():
            if time.monotonic() > deadline:
                raise InputError(f"{where}: the controller's watchdog stays tripped although this host's "
                                 "heartbeat is written (Heartbeat/Counter)")
            await asyncio.sleep(POLL_S)

    async def _beat(self) -> None:
        from asyncua import ua

        count = 1
        while True:
            await asyncio.sleep(self.heartbeat_s)
            count = (count + 1) % 2**32
            try:
                await asyncio.wait_for(self.heartbeat.write_value(ua.Variant(count, ua.VariantType.UInt32)),
                                       max(2.0, 4 * self.heartbeat_s))
            except Exception as exc:   # any failure of the link: the run must know
                self.link_error = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
                return

    async def _call_async(self, name: str, inputs: list, on_monitor: bool = False) -> list:
        """A ``Commands`` method on the command session (or the monitor session: the command
        session waits for a running command); a Bad status raises CallRefused."""
        from fogwind.opcua.address_space import node_id
        from fogwind.opcua.arguments import call_method

        commands = self.monitor.get_node(node_id(self.ns, ROOT, "Commands")) if on_monitor else self.commands
        return await call_method(commands, node_id(self.ns, ROOT, "Commands", name), METHODS[name], inputs)

    def _monitor_call(self, name: str, *inputs: Any) -> Any:
        return self._call_async(name, list(inputs), on_monitor=True)

    # the caller's thread ------------------------------------------------------------------
    def _lost(self, name: str, reason: str) -> MachineFault:
        self.link_error = self.link_error or reason
        return MachineFault(f"{name}: the link to the controller at {self.endpoint} was lost ({self.link_error}); "
                            "its watchdog brings the machine to its safe state")

    def _hand_on(self) -> None:
        self.stream.take()
        for kind, values in self.stream.ready():
            if kind == "event":
                details = json.loads(values["Details"] or "{}")
                event = make_event(values["MachineTime"], values["Kind"], **details)
                self.time_s = max(self.time_s, event["time_s"])
                if event["kind"] == "fault":
                    self.last_fault = details
                if event["kind"] == "held":   # the controller's hold of a running wind: answered, not recorded
                    self._held = details
                    continue
                if self.sink is not None:
                    self.sink.emit(event)
            elif self.signal_sink is not None:
                self.signal_sink(twin_signals(values))

    def _drain(self, event_seq: int, signal_seq: int) -> None:
        """Hand on everything up to the given sequence numbers (waiting for it, with a deadline)."""
        deadline = time.monotonic() + self.drain_timeout_s
        while self.stream.event_seq < event_seq or self.stream.signal_seq < signal_seq:
            self._hand_on()
            if self.stream.event_seq >= event_seq and self.stream.signal_seq >= signal_seq:
                return
            if time.monotonic() > deadline or self.link_error:
                self._record_loss(event_seq, signal_seq)
                return
            self.stream.arrived.wait(POLL_S)
            self.stream.arrived.clear()

    def _record_loss(self, event_seq: int, signal_seq: int) -> None:
        """Some events or blocks never came: skip past them and say so in the event stream."""
        s = self.stream
        lost = {"events": [s.event_seq + 1, event_seq] if s.event_seq < event_seq else None,
                "signal_blocks": [s.signal_seq + 1, signal_seq] if s.signal_seq < signal_seq else None}
        s.event_seq, s.signal_seq = max(s.event_seq, event_seq), max(s.signal_seq, signal_seq)
        s.events = {k: v for k, v in s.events.items() if k > s.event_seq}
        s.blocks = {k: v for k, v in s.blocks.items() if k > s.signal_seq}
        if self.sink is not None:
            self.sink.emit(make_event(self.time_s, "opcua_lost", **lost))
        self._hand_on()

    def _answer_hold(self) -> None:
        """The controller holds the running wind: ask ``on_hold`` (the operator may take a while:
        the heartbeat goes on in the client's loop), then answer ``ResumeHold``."""
        from asyncua import ua

        done, self._held = self._held, None
        proceed = bool(self.on_hold(done)) if self.on_hold is not None else False
        if not self.link_error:
            self._run(self._monitor_call("ResumeHold", ua.Variant(proceed, ua.VariantType.Boolean)),
                      self.connect_timeout_s)

    def _call_named(self, name: str, inputs: list, on_monitor: bool = False) -> str:
        if self.link_error:
            raise self._lost(name, self.link_error)
        call = self._monitor_call(name, *inputs) if on_monitor else self._call_async(name, inputs)
        future = asyncio.run_coroutine_threadsafe(call, self.loop)
        hold_sent = False
        future.add_done_callback(lambda _: self.stream.arrived.set())
        while True:
            self.stream.arrived.wait(POLL_S)   # an event, a block or the answer wakes it
            self.stream.arrived.clear()
            if future.done():
                try:
                    outputs = future.result(0)
                    break
                except CallRefused as exc:   # the controller answered: a refusal, the link is fine
                    raise MachineRefusal(str(exc)) from None
                except Exception as exc:
                    raise self._lost(name, f"{type(exc).__name__}: {exc}") from None
            self._hand_on()
            if self.link_error:
                future.cancel()
                raise self._lost(name, self.link_error)
            if self._held is not None:
                self._answer_hold()
                hold_sent = False   # a later pause may hold it again
            if self.safe_point is not None:
                self.safe_point()
            if self.hold_wanted is not None and not hold_sent and self.hold_wanted():
                hold_sent = True
                asyncio.run_coroutine_threadsafe(self._monitor_call("RequestHold"), self.loop)
        status, message, machine_time, event_seq, signal_seq, data = outputs
        self._drain(int(event_seq), int(signal_seq))
        self.time_s = max(self.time_s, float(machine_time))
        if status == STATUS_REFUSED:
            raise MachineRefusal(message)
        if status == STATUS_FAULT:
            raise MachineFault(message)
        if status == STATUS_ABORTED:
            raise CommandAborted(message)
        if status != STATUS_DONE:
            raise MachineFault(f"{name}: the controller answered an unknown status {status}: {message}")
        return data

    def _call(self, backend_name: str, **kwargs: Any) -> str:
        method = self.methods[backend_name]
        return self._call_named(method.name, encode_inputs(method, kwargs))

    def read(self, path: str) -> Any:
        """One state variable's value (path under ``Winder``, as in :data:`~fogwind.opcua.model.VARIABLES`)."""
        from fogwind.opcua.address_space import node_id

        node = self.monitor.get_node(node_id(self.ns, ROOT, *path.split("/")))
        return self._run(node.read_value(), self.connect_timeout_s)

    def state(self) -> dict[str, Any]:
        """The state variables' last values by path (the data-change subscription; SI)."""
        return dict(self.stream.values)

    def poll(self) -> None:
        """Hand on what arrived while no command ran (an idle host: the watchdog's event, ...)."""
        self._hand_on()

    def emergency_stop(self) -> None:
        """``EmergencyStop`` on the monitor session (it acts at once, also while a command runs);
        raises :class:`MachineFault` once the controller has stopped an idle machine."""
        self._call_named("EmergencyStop", [], on_monitor=True)

    def request_emergency_stop(self) -> None:
        """``EmergencyStop`` sent on the monitor session without waiting for its answer (a host's
        supervision while a command runs: the command then ends with the fault)."""
        if not self.link_error:
            asyncio.run_coroutine_threadsafe(self._monitor_call("EmergencyStop"), self.loop)

    def clear_faults(self) -> None:
        """``ClearFaults``: the faults and the emergency stop cleared (refused while the shaft turns)."""
        self._call_named("ClearFaults", [])

    def power_on(self) -> None:
        """``PowerOn``: the machine's DIO start-up."""
        self._call_named("PowerOn", [])

    def machine_configuration(self) -> tuple[str, str]:
        """(machine file TOML, its version) as the controller serves them (``MachineConfiguration``)."""
        return (self.read("MachineConfiguration/Toml"), self.read("MachineConfiguration/Version"))

    def unit_states(self) -> dict[str, str]:
        """Both units' tension states as the controller serves them."""
        return {u: self.read(f"SupplyUnits/{u}/TensionState") for u in UNIT_NAMES}

    def close(self) -> None:
        """End both sessions and the client's thread (the controller's watchdog then stands guard)."""
        async def _close():
            if self._heartbeat_task is not None:
                self._heartbeat_task.cancel()
            for client in (getattr(self, "command", None), getattr(self, "monitor", None)):
                if client is not None:
                    try:
                        await asyncio.wait_for(client.disconnect(), 2.0)
                    except Exception:
                        pass

        if self.loop.is_running():
            try:
                self._run(_close(), 10.0)
            except Exception:
                pass
            self.loop.call_soon_threadsafe(self.loop.stop)
            self._thread.join(5.0)

    # the Backend ---------------------------------------------------------------------------
    def now(self) -> float:
        """Machine time of the last event, block or command end the controller reported [s]."""
        return float(self.time_s)

    def wind_layer(self, index, unit, configuration, direction, turns, radius, s_start, s_end, pitch, x_start=None):
        """The layer as the program gives it, or as the run's placement places it (one call per winding)."""
        from fogwind.program.machine_link import placed_windings

        layer = {"index": index, "unit": unit, "configuration": configuration, "s_start": s_start, "s_end": s_end}
        windings = placed_windings(self.placed, index, unit, pitch)
        if windings is None:
            self._call("wind_layer", **layer, direction=direction, turns=turns, radius=radius, pitch=pitch,
                       x_start=x_start)
            return
        for w_radius, w_turns, step, first_x in windings:
            self._call("wind_layer", **layer, direction=1 if step >= 0 else -1, turns=int(w_turns), radius=w_radius,
                       pitch=abs(step), x_start=first_x)

    def checkpoint(self, label):
        """The controller's snapshot (kept for the run folder's checkpoint event, which a resume restores)."""
        self.snapshot = json.loads(self._call("checkpoint", label=label) or "null")

    def start(self, snapshot: dict | None = None) -> None:
        """Before the first command: the machine's start-up (``PowerOn``, a fresh run), or back to
        a checkpoint's ``snapshot`` (``Restore``, a resumed run)."""
        if snapshot is None:
            self.power_on()
        else:
            self.restore(snapshot)

    def restore(self, snapshot: dict) -> None:
        """Put the controller back into a checkpointed state (a resumed run)."""
        from asyncua import ua

        self._call_named("Restore", [ua.Variant(json.dumps(snapshot), ua.VariantType.String)])



def open_controller(url: str, security: Any = None, **options: Any) -> OpcuaBackend:
    """The hardware backend on the controller ``url`` (``opcua://[USER@]HOST:PORT[/PATH]``), connected
    and its model checked (nothing moves); ``security``: a security folder path (fogwind
    opcua-setup; the password from ``FOGWIND_OPCUA_PASSWORD``); ``options``: :class:`OpcuaBackend`'s."""
    from fogwind.opcua.endpoint import parse_endpoint
    from fogwind.opcua.security import open_folder, password_from_env

    endpoint = parse_endpoint(url)
    files = open_folder(security, "--opcua-security") if security is not None else None
    password = password_from_env("--opcua-security") if files is not None else None
    return OpcuaBackend(endpoint, security=files, password=password, **options)


def _forward(name: str) -> Callable[..., None]:
    """The Backend method ``name`` as a call of its ``Commands`` method (arguments bound as the protocol names them)."""
    protocol = getattr(Backend, name)
    signature = inspect.signature(protocol)

    def call(self: OpcuaBackend, *args: Any, **kwargs: Any) -> None:
        bound = signature.bind(self, *args, **kwargs)
        bound.apply_defaults()
        self._call(name, **{k: v for k, v in bound.arguments.items() if k != "self"})

    call.__name__, call.__qualname__, call.__doc__ = name, f"OpcuaBackend.{name}", protocol.__doc__
    return call


for _name in method_by_backend_name():
    if _name not in vars(OpcuaBackend):
        setattr(OpcuaBackend, _name, _forward(_name))

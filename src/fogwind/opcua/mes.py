"""The factory view: ``fogwind serve --opcua PORT`` serves the machine's state, the current job and
the machine's life counters to factory systems (MES) over OPC UA.

One object ``WinderMES`` in namespace :data:`MES_NAMESPACE_URI` with the OPC 40001 (Machinery)
names where they fit (``Identification``, ``MachineryBuildingBlocks/MachineryItemState`` and
``MachineryOperationMode``, as plain variables: :data:`fogwind.opcua.model.MACHINERY_NOTE`), the
job being wound, its order, the order for the next job and the counters
(:mod:`fogwind.server.counters`). The values follow the server's published status
(:meth:`fogwind.server.machine.MachineService.snapshot`), polled every :data:`POLL_S`; there are
no methods.

Read-only unless configured: without ``--opcua-mes-write FILE`` every variable is read-only (its
AccessLevel has no write bit: a write is refused, whoever asks). The file (:func:`load_write_config`)
names the variables of :data:`MES_WRITABLE` the MES may write (the next job's order: nothing that
moves the machine); it needs ``--opcua-mes-security FOLDER`` (:mod:`fogwind.opcua.security`):
Basic256Sha256 SignAndEncrypt, user name and password, no anonymous session, so a write always
comes from an authenticated user. Without security anyone on the network may read, nobody writes.
"""

from __future__ import annotations

import asyncio
import logging
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Callable

from fogwind.errors import InputError
from fogwind.opcua.model import MACHINE_IDENTIFICATION, Variable
from fogwind.opcua.security import SecurityFolder, open_folder

log = logging.getLogger("fogwind.serve")

MES_NAMESPACE_URI = "urn:fogwind:mes"
MES_ROOT = "WinderMES"
MES_PATH = "/fogwind-mes/"
POLL_S = 0.5
MAX_ORDER_CHARS = 200   # the longest order number or note the MES may write

#: the server's machine state -> OPC 40001 MachineryItemState
ITEM_STATE = {"idle": "NotExecuting", "running": "Executing", "pausing": "Executing", "paused": "Executing",
              "stopping": "Executing", "fault": "OutOfService", "estop": "OutOfService"}

#: the variables a configuration may make writable -> the order field they set
#: (:data:`fogwind.server.jobs.ORDER_FIELDS`)
MES_WRITABLE = {"NextJob/OrderNumber": "order_number", "NextJob/OperatorNote": "operator_note"}

#: (path, type, unit, meaning) of the view's variables after its identification
_MES_ROWS: tuple[tuple[str, str, str, str], ...] = (
    ("MachineryBuildingBlocks/MachineryItemState/CurrentState", "String", "",
     "OPC 40001 MachineryItemState: NotExecuting (idle), Executing (a job runs, pauses or stops), "
     "OutOfService (a fault or the emergency stop holds the machine)"),
    ("MachineryBuildingBlocks/MachineryOperationMode/CurrentState", "String", "",
     "OPC 40001 MachineryOperationMode: Processing while a job runs, else None"),
    ("Machine/State", "String", "", "fogwind serve's machine state (idle, running, pausing, paused, "
     "stopping, fault, estop)"),
    ("Machine/MachineTime", "Double", "s", "the server's machine clock since it started [s]"),
    ("Job/Id", "String", "", "the job being wound (\"\": none)"),
    ("Job/Run", "String", "", "its run folder's name (the last run's when none runs; \"\": none yet)"),
    ("Job/Progress", "Double", "", "fraction of the run's turns wound, 0..1 (NaN: not known)"),
    ("Job/Layer", "Int32", "", "the layer being wound (0: none)"),
    ("Job/OrderNumber", "String", "", "the order number that run took from NextJob (\"\": none)"),
    ("Job/OperatorNote", "String", "", "the operator note that run took from NextJob (\"\": none)"),
    ("NextJob/OrderNumber", "String", "", "order or batch number for the next job to start: recorded "
     "in its run.json (parameters.order), then \"\" again; writable only if configured"),
    ("NextJob/OperatorNote", "String", "", "operator note for the next job to start, as "
     "NextJob/OrderNumber; writable only if configured"),
    ("Counters/CoilsWound", "UInt32", "", "runs that completed, over the machine's life (every "
     "server on this state folder: STATE/counters.json)"),
    ("Counters/CoilsAborted", "UInt32", "", "runs that ended without completing (aborted, fault, "
     "refusal, error), over the machine's life"),
    ("Counters/Faults", "UInt32", "", "machine faults reported, over the machine's life"),
    ("Counters/HoursRun", "Double", "h", "machine time run, over the machine's life [h]"))

MES_VARIABLES: tuple[Variable, ...] = tuple(
    [Variable(f"Identification/{n}", "String", "", f"OPC 40001 identification of the machine served (the twin, "
              f"or the controller's own): {n}") for n in MACHINE_IDENTIFICATION]
    + [Variable(*row) for row in _MES_ROWS])


def mes_values(status: dict) -> dict[str, Any]:
    """The MES variables' values (paths of :data:`MES_VARIABLES`) from the server's status object."""
    from fogwind import units

    machine, run = status.get("machine") or {}, status.get("run") or {}
    state = str(machine.get("state") or "idle")
    progress = run.get("progress")
    ident = machine.get("identification") or {}
    counters = machine.get("counters") or {}
    order, next_order = run.get("order") or {}, machine.get("next_order") or {}
    out = {f"Identification/{n}": str(ident.get(n) or "") for n in MACHINE_IDENTIFICATION}
    out.update({
        "MachineryBuildingBlocks/MachineryItemState/CurrentState": ITEM_STATE.get(state, "NotAvailable"),
        "MachineryBuildingBlocks/MachineryOperationMode/CurrentState": "Processing" if status.get("job") else "None",
        "Machine/State": state,
        "Machine/MachineTime": float(machine.get("time_s") or 0.0),
        "Job/Id": str(status.get("job") or ""),
        "Job/Run": str(run.get("id") or ""),
        "Job/Progress": float("nan") if progress is None else float(progress),
        "Job/Layer": int(run.get("layer") or 0),
        "Job/OrderNumber": str(order.get("order_number") or ""),
        "Job/OperatorNote": str(order.get("operator_note") or ""),
        "Counters/CoilsWound": int(counters.get("coils_wound") or 0),
        "Counters/CoilsAborted": int(counters.get("coils_aborted") or 0),
        "Counters/Faults": int(counters.get("faults") or 0),
        "Counters/HoursRun": units.s_to_h(float(counters.get("machine_time_s") or 0.0)),
    })
    out.update({path: str(next_order.get(field) or "") for path, field in MES_WRITABLE.items()})
    return out


def load_write_config(path: Path) -> tuple[str, ...]:
    """The variables ``--opcua-mes-write FILE`` makes writable: a TOML file with one key,
    ``writable = ["NextJob/OrderNumber", ...]`` (names of :data:`MES_WRITABLE`); anything else
    is an InputError naming the file and the key."""
    from fogwind.config import read_toml

    data = read_toml(path)
    extra = sorted(set(data) - {"writable"})
    if extra:
        raise InputError(f"{path}: {extra[0]}: unknown key (the file has one key, writable)")
    names = data.get("writable")
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        raise InputError(f"{path}: writable: give a list of variable names, e.g. writable = "
                         f"[\"NextJob/OrderNumber\"] (choices: {', '.join(MES_WRITABLE)})")
    for name in names:
        if name not in MES_WRITABLE:
            raise InputError(f"{path}: writable: {name!r} cannot be made writable (choices: "
                             f"{', '.join(MES_WRITABLE)}; nothing that moves the machine)")
    return tuple(dict.fromkeys(names))


@dataclass(frozen=True)
class MesConfig:
    """What ``fogwind serve --opcua PORT [--opcua-mes-write FILE] [--opcua-mes-security FOLDER]`` asks for."""

    port: int
    writable: tuple[str, ...] = ()        # paths of MES_WRITABLE the MES may write (): read-only
    security: SecurityFolder | None = None   # Basic256Sha256 SignAndEncrypt and users (None: anonymous read)

    @property
    def mode(self) -> str:
        """How the view is offered, for the server's start-up line."""
        access = f"writable: {', '.join(self.writable)}" if self.writable else "read-only"
        return f"{access}; " + ("Basic256Sha256 SignAndEncrypt, users of the security folder" if self.security
                                else "no security: anyone who reaches the port reads")


def mes_config(port: int | None, write_file: Path | None, security_folder: Path | None) -> MesConfig | None:
    """The MES view the options ask for (None: none); a wrong combination is an InputError naming
    the option: a write configuration needs security (no anonymous write, ever)."""
    if port is None:
        for option, value in (("--opcua-mes-write", write_file), ("--opcua-mes-security", security_folder)):
            if value is not None:
                raise InputError(f"{option}: needs --opcua PORT (the MES view it configures)")
        return None
    if not 1 <= port <= 65535:
        raise InputError(f"--opcua {port}: must lie in 1..65535")
    if write_file is not None and security_folder is None:
        raise InputError("--opcua-mes-write: needs --opcua-mes-security FOLDER (fogwind opcua-setup): the MES "
                         "may write only as an authenticated user, never anonymously")
    security = open_folder(security_folder, "--opcua-mes-security") if security_folder is not None else None
    return MesConfig(port, load_write_config(write_file) if write_file is not None else (), security)


class MesServer:
    """The MES view on ``host:port`` of the status ``snapshot()`` returns ((version, status)).

    Parameters
    ----------
    snapshot
        Returns ``(version, status)`` (:meth:`fogwind.server.machine.MachineService.snapshot`).
    host
        Where ``opc.tcp://HOST:PORT/fogwind-mes/`` listens (the port: ``config.port``).
    config
        The view asked for (:class:`MesConfig`): writable variables and security.
    on_order
        Called with ``{order field: value}`` when the MES writes a :data:`MES_WRITABLE` variable
        (:meth:`fogwind.server.job_control.JobControl.set_next_order`).
    """

    def __init__(self, snapshot: Callable[[], tuple[int, dict]], host: str, config: MesConfig,
                 on_order: Callable[[dict], None] | None = None):
        self.snapshot, self.host, self.config, self.on_order = snapshot, host, config, on_order
        self.port = config.port
        self.server: Any = None
        self.nodes: dict = {}
        self._writable_ids: dict = {}
        self._next_seen: dict | None = None   # the next job's order as the status last said
        self._task: asyncio.Task | None = None

    @property
    def url(self) -> str:
        """The endpoint URL."""
        return f"opc.tcp://{self.host}:{self.port}{MES_PATH}"

    async def start(self) -> None:
        """Build the view and start serving it (returns once it listens)."""
        from asyncua import Server, ua
        from asyncua.common.callback import CallbackType

        from fogwind.opcua.address_space import add_objects, set_build_info
        from fogwind.opcua.security import PasswordUsers, secure_server

        security = self.config.security
        server = Server(user_manager=PasswordUsers(security.users)) if security else Server()
        await server.init()
        server.set_endpoint(self.url)
        server.set_server_name("fogwind MES view")
        await set_build_info(server, f"{MES_NAMESPACE_URI}:view", "fogwind MES view")
        if security:
            await secure_server(server, security)
        else:
            server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
        ns = await server.register_namespace(MES_NAMESPACE_URI)
        variables = [replace(v, writable=v.path in self.config.writable) for v in MES_VARIABLES]
        _, self.nodes, _, _ = await add_objects(server, ns, MES_ROOT, "fogwind winder, factory view", variables)
        self._writable_ids = {self.nodes[p].nodeid: p for p in self.config.writable}
        if self._writable_ids:
            server.subscribe_server_callback(CallbackType.PreWrite, self._checking)
            server.subscribe_server_callback(CallbackType.PostWrite, self._written)
        self.server = server
        await self._write(self.snapshot()[1])
        await server.start()
        self._task = asyncio.create_task(self._follow())

    def _values_written(self, event: Any) -> list[tuple[str, Any, Any]]:
        """(path, value, status) of each external write to a writable variable in asyncua's ``event``."""
        if not event.is_external:   # this view's own writes (the status it follows)
            return []
        statuses = event.response_params or [None] * len(event.request_params.NodesToWrite)
        out = []
        for item, status in zip(event.request_params.NodesToWrite, statuses):
            path = self._writable_ids.get(item.NodeId)
            if path is not None:
                out.append((path, item.Value.Value.Value if item.Value and item.Value.Value else None, status))
        return out

    async def _checking(self, event: Any, _dispatcher: Any) -> None:
        """asyncua's PreWrite: a value for a writable variable must be text of at most
        :data:`MAX_ORDER_CHARS` (else the whole write is refused, BadOutOfRange)."""
        from asyncua import ua

        for path, value, _ in self._values_written(event):
            if not isinstance(value, str) or len(value) > MAX_ORDER_CHARS:
                log.warning("MES view: %s: %.40r refused (text of at most %d characters)", path, value,
                            MAX_ORDER_CHARS)
                raise ua.UaStatusCodeError(ua.StatusCodes.BadOutOfRange)

    async def _written(self, event: Any, _dispatcher: Any) -> None:
        """asyncua's PostWrite: an accepted value of a writable variable becomes the next job's order."""
        for path, value, status in self._values_written(event):
            if status is None or not status.is_good():
                continue
            log.info("MES view: %s set to %r by %s", path, value, getattr(event.user, "name", None) or "?")
            if self.on_order is not None:
                self.on_order({MES_WRITABLE[path]: value})

    async def _write(self, status: dict) -> None:
        from asyncua import ua

        from fogwind.opcua.address_space import VARIANT

        types = {v.path: v.type for v in MES_VARIABLES}
        next_order = (status.get("machine") or {}).get("next_order") or {}
        # the next job's order: written when the server changed it (a job took it), not over a fresh write
        skip = set(MES_WRITABLE) if next_order == self._next_seen else set()
        self._next_seen = dict(next_order)
        for path, value in mes_values(status).items():
            if path not in skip:
                await self.nodes[path].write_value(ua.Variant(value, VARIANT[types[path]]))

    async def _follow(self) -> None:
        seen = None
        while True:
            version, status = self.snapshot()
            if version != seen:
                seen = version
                await self._write(status)
            await asyncio.sleep(POLL_S)

    async def stop(self) -> None:
        """Stop following the status and serving."""
        if self._task is not None:
            self._task.cancel()
        if self.server is not None:
            await self.server.stop()

"""The factory view: ``fogwind serve --opcua PORT`` serves the machine's state, the current job and
counters to factory systems (MES) over OPC UA, read-only.

One object ``WinderMES`` in namespace :data:`MES_NAMESPACE_URI` with the OPC 40001 (Machinery)
names where they fit (``Identification``, ``MachineryBuildingBlocks/MachineryItemState`` and
``MachineryOperationMode``, as plain variables: :data:`fogwind.opcua.model.MACHINERY_NOTE`), the
job being wound and two counters. The values follow the server's published status
(:meth:`fogwind.server.machine.MachineService.snapshot`), polled every :data:`POLL_S`. Every
variable is read-only (its AccessLevel has no write bit): a write is refused by the server,
whoever asks; there are no methods.
"""

from __future__ import annotations

import asyncio
from typing import Any, Callable

from fogwind import __version__
from fogwind.opcua.model import Variable

MES_NAMESPACE_URI = "urn:fogwind:mes"
MES_ROOT = "WinderMES"
MES_PATH = "/fogwind-mes/"
POLL_S = 0.5

#: the server's machine state -> OPC 40001 MachineryItemState
ITEM_STATE = {"idle": "NotExecuting", "running": "Executing", "pausing": "Executing", "paused": "Executing",
              "stopping": "Executing", "fault": "OutOfService", "estop": "OutOfService"}

MES_VARIABLES: tuple[Variable, ...] = (
    Variable("Identification/Manufacturer", "String", "", "OPC 40001 identification: Manufacturer"),
    Variable("Identification/Model", "String", "", "OPC 40001 identification: Model"),
    Variable("Identification/SoftwareRevision", "String", "", "OPC 40001 identification: SoftwareRevision"),
    Variable("MachineryBuildingBlocks/MachineryItemState/CurrentState", "String", "",
             "OPC 40001 MachineryItemState: NotExecuting (idle), Executing (a job runs, pauses or stops), "
             "OutOfService (a fault or the emergency stop holds the machine)"),
    Variable("MachineryBuildingBlocks/MachineryOperationMode/CurrentState", "String", "",
             "OPC 40001 MachineryOperationMode: Processing while a job runs, else None"),
    Variable("Machine/State", "String", "", "fogwind serve's machine state (idle, running, pausing, paused, "
             "stopping, fault, estop)"),
    Variable("Machine/MachineTime", "Double", "s", "machine time of the server's twin [s]"),
    Variable("Job/Id", "String", "", "the job being wound (\"\": none)"),
    Variable("Job/Run", "String", "", "its run folder's name (\"\": none)"),
    Variable("Job/Progress", "Double", "", "fraction of the run's turns wound, 0..1 (NaN: not known)"),
    Variable("Job/Layer", "Int32", "", "the layer being wound (0: none)"),
    Variable("Counters/CoilsWound", "UInt32", "", "jobs of this server that completed"),
    Variable("Counters/HoursRun", "Double", "h", "machine time the server's twin has run [h]"),
)


def mes_values(status: dict) -> dict[str, Any]:
    """The MES variables' values (paths of :data:`MES_VARIABLES`) from the server's status object."""
    machine, run, jobs = status.get("machine") or {}, status.get("run") or {}, status.get("jobs") or {}
    state = str(machine.get("state") or "idle")
    progress = run.get("progress")
    return {
        "Identification/Manufacturer": "fogwind", "Identification/Model": "fogwind winder (digital twin)",
        "Identification/SoftwareRevision": __version__,
        "MachineryBuildingBlocks/MachineryItemState/CurrentState": ITEM_STATE.get(state, "NotAvailable"),
        "MachineryBuildingBlocks/MachineryOperationMode/CurrentState": "Processing" if status.get("job") else "None",
        "Machine/State": state,
        "Machine/MachineTime": float(machine.get("time_s") or 0.0),
        "Job/Id": str(status.get("job") or ""),
        "Job/Run": str(run.get("id") or ""),
        "Job/Progress": float("nan") if progress is None else float(progress),
        "Job/Layer": int(run.get("layer") or 0),
        "Counters/CoilsWound": sum(1 for j in jobs.get("list", []) if j.get("outcome") == "completed"),
        "Counters/HoursRun": float(machine.get("time_s") or 0.0) / 3600.0,
    }


class MesServer:
    """The read-only MES view on ``host:port`` of the status ``snapshot()`` returns ((version, status)).

    Parameters
    ----------
    snapshot
        Returns ``(version, status)`` (:meth:`fogwind.server.machine.MachineService.snapshot`).
    host, port
        Where ``opc.tcp://HOST:PORT/fogwind-mes/`` listens.
    """

    def __init__(self, snapshot: Callable[[], tuple[int, dict]], host: str, port: int):
        self.snapshot, self.host, self.port = snapshot, host, port
        self.server: Any = None
        self.nodes: dict = {}
        self._task: asyncio.Task | None = None

    @property
    def url(self) -> str:
        """The endpoint URL."""
        return f"opc.tcp://{self.host}:{self.port}{MES_PATH}"

    async def start(self) -> None:
        """Build the view and start serving it (returns once it listens)."""
        from asyncua import Server, ua

        from fogwind.opcua.address_space import add_objects

        server = Server()
        await server.init()
        server.set_endpoint(self.url)
        server.set_server_name("fogwind MES view")
        server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
        ns = await server.register_namespace(MES_NAMESPACE_URI)
        _, self.nodes, _ = await add_objects(server, ns, MES_ROOT, "fogwind winder, factory view (read-only)",
                                             MES_VARIABLES)
        self.server = server
        await self._write(self.snapshot()[1])
        await server.start()
        self._task = asyncio.create_task(self._follow())

    async def _write(self, status: dict) -> None:
        from asyncua import ua

        from fogwind.opcua.address_space import VARIANT

        types = {v.path: v.type for v in MES_VARIABLES}
        for path, value in mes_values(status).items():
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

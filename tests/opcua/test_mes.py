"""fogwind serve --opcua: the read-only MES view follows the machine, the job and the counters,
and refuses every write."""

from __future__ import annotations

import asyncio
import math

import pytest

from fogwind.opcua.mes import MES_NAMESPACE_URI, MES_VARIABLES, mes_values
from tests.opcua.conftest import SHORT, free_port, wait_for
from tests.server.harness import Server


def test_status_maps_to_machinery_names():
    idle = mes_values({"machine": {"state": "idle", "time_s": 7200.0}, "run": {}, "job": None,
                       "jobs": {"list": [{"outcome": "completed"}, {"outcome": "fault"}]}})
    assert idle["MachineryBuildingBlocks/MachineryItemState/CurrentState"] == "NotExecuting"
    assert idle["MachineryBuildingBlocks/MachineryOperationMode/CurrentState"] == "None"
    assert idle["Counters/CoilsWound"] == 1 and idle["Counters/HoursRun"] == 2.0 and math.isnan(idle["Job/Progress"])
    busy = mes_values({"machine": {"state": "running", "time_s": 1.0}, "run": {"id": "r", "progress": 0.5, "layer": 2},
                       "job": "j1", "jobs": {"list": []}})
    assert busy["MachineryBuildingBlocks/MachineryItemState/CurrentState"] == "Executing"
    assert (busy["Job/Id"], busy["Job/Run"], busy["Job/Progress"], busy["Job/Layer"]) == ("j1", "r", 0.5, 2)
    fault = mes_values({"machine": {"state": "estop"}, "run": {}, "job": None, "jobs": {}})
    assert fault["MachineryBuildingBlocks/MachineryItemState/CurrentState"] == "OutOfService"
    assert set(idle) == {v.path for v in MES_VARIABLES}


async def _read_all(port: int) -> dict:
    from asyncua import Client, ua

    async with Client(f"opc.tcp://127.0.0.1:{port}/fogwind-mes/", timeout=10) as client:
        ns = (await client.get_namespace_array()).index(MES_NAMESPACE_URI)
        out = {}
        for var in MES_VARIABLES:
            out[var.path] = await client.get_node(ua.NodeId("WinderMES." + var.path.replace("/", "."), ns)).read_value()
        return out


async def _try_write(port: int):
    from asyncua import Client, ua

    async with Client(f"opc.tcp://127.0.0.1:{port}/fogwind-mes/", timeout=10) as client:
        ns = (await client.get_namespace_array()).index(MES_NAMESPACE_URI)
        node = client.get_node(ua.NodeId("WinderMES.Counters.CoilsWound", ns))
        try:
            await node.write_value(ua.Variant(99, ua.VariantType.UInt32))
        except ua.UaStatusCodeError as exc:
            return exc
        return None


@pytest.mark.slow
def test_serve_opcua_follows_a_job_and_is_read_only(tmp_path):
    port = free_port()
    srv = Server(tmp_path / "state", speed="max", extra=("--opcua", str(port)))
    try:
        assert any("MES view" in line and str(port) in line for line in srv.lines)
        before = asyncio.run(asyncio.wait_for(_read_all(port), 60))
        assert before["Counters/CoilsWound"] == 0
        assert before["MachineryBuildingBlocks/MachineryItemState/CurrentState"] == "NotExecuting"
        job = srv.upload("short.wind", SHORT.read_text())
        srv.rpc("job.start", {"job": job["id"]})
        srv.wait("the job to end", lambda s: s["job"] is None and s["run"]["job"] == job["id"] and s["run"]["outcome"])
        # the view follows the server's status twice a second: wait for it to show the idle machine
        state = "MachineryBuildingBlocks/MachineryItemState/CurrentState"
        after = wait_for(lambda: (v := asyncio.run(asyncio.wait_for(_read_all(port), 60)))["Counters/CoilsWound"] == 1
                         and v[state] == "NotExecuting" and v, 60, "the MES view to count the coil, machine idle")
        assert after["Counters/HoursRun"] > 0 and after["Machine/MachineTime"] > 70.0
        assert after["Job/Id"] == "" and after["Job/Run"] != ""   # no job now; the last run's folder
        refused = asyncio.run(asyncio.wait_for(_try_write(port), 60))
        assert refused is not None, "a write to the MES view went through"
        assert asyncio.run(asyncio.wait_for(_read_all(port), 60))["Counters/CoilsWound"] == 1
    finally:
        srv.stop()

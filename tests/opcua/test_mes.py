"""fogwind serve --opcua: the MES view follows the machine, the job and the machine's life counters
(kept across restarts); it is read-only unless configured; with --opcua-mes-write and security the
MES writes the next job's order, which lands in that run's run.json; anonymous clients and wrong
passwords are refused."""

from __future__ import annotations

import asyncio
import json
import math
import os
import subprocess
import sys

import pytest

from fogwind import __version__
from fogwind.opcua.mes import MES_NAMESPACE_URI, MES_VARIABLES, MES_WRITABLE, load_write_config, mes_values
from fogwind.server.counters import COUNTERS_FILE
from tests.opcua.conftest import SHORT, free_port, wait_for
from tests.server.harness import ROOT, Server
from tests.hang_guard import HANG_GUARD_S

STATE = "MachineryBuildingBlocks/MachineryItemState/CurrentState"
REFUSALS = ("BadNotWritable", "BadUserAccessDenied")   # asyncua answers a read-only node with either


def _refused(exc) -> bool:
    return isinstance(exc, Exception) and any(code in type(exc).__name__ + str(exc) for code in REFUSALS)


def test_status_maps_to_machinery_names():
    counters = {"coils_wound": 3, "coils_aborted": 1, "faults": 2, "machine_time_s": 7200.0}
    ident = {"Manufacturer": "ACME", "Model": "W-1", "SerialNumber": "42", "ProductInstanceUri": "urn:acme:42",
             "SoftwareRevision": "7.1"}
    idle = mes_values({"machine": {"state": "idle", "time_s": 10.0, "counters": counters, "identification": ident,
                                   "next_order": {"order_number": "PO-1", "operator_note": ""}},
                       "run": {"order": {"order_number": "PO-0"}}, "job": None, "jobs": {}})
    assert idle[STATE] == "NotExecuting"
    assert idle["MachineryBuildingBlocks/MachineryOperationMode/CurrentState"] == "None"
    assert (idle["Counters/CoilsWound"], idle["Counters/CoilsAborted"], idle["Counters/Faults"]) == (3, 1, 2)
    assert idle["Counters/HoursRun"] == 2.0 and idle["Machine/MachineTime"] == 10.0 and math.isnan(idle["Job/Progress"])
    assert idle["Identification/Manufacturer"] == "ACME" and idle["Identification/ProductInstanceUri"] == "urn:acme:42"
    assert idle["NextJob/OrderNumber"] == "PO-1" and idle["NextJob/OperatorNote"] == ""
    assert idle["Job/OrderNumber"] == "PO-0" and idle["Job/OperatorNote"] == ""
    busy = mes_values({"machine": {"state": "running", "time_s": 1.0}, "run": {"id": "r", "progress": 0.5, "layer": 2},
                       "job": "j1", "jobs": {"list": []}})
    assert busy[STATE] == "Executing" and busy["Counters/CoilsWound"] == 0
    assert (busy["Job/Id"], busy["Job/Run"], busy["Job/Progress"], busy["Job/Layer"]) == ("j1", "r", 0.5, 2)
    fault = mes_values({"machine": {"state": "estop"}, "run": {}, "job": None, "jobs": {}})
    assert fault[STATE] == "OutOfService"
    assert set(idle) == {v.path for v in MES_VARIABLES}
    assert not any(v.writable for v in MES_VARIABLES)   # writable only when a configuration says so


def test_write_configuration_names_only_order_variables(tmp_path):
    good = tmp_path / "w.toml"
    good.write_text('writable = ["NextJob/OrderNumber", "NextJob/OrderNumber", "NextJob/OperatorNote"]\n')
    assert load_write_config(good) == ("NextJob/OrderNumber", "NextJob/OperatorNote")
    from fogwind.errors import InputError

    for text, words in (('writable = ["Counters/CoilsWound"]\n', ["writable", "Counters/CoilsWound", "choices"]),
                        ('writable = ["NextJob/OrderNumber"]\nspeed = 3\n', ["speed", "unknown key"]),
                        ('writable = "NextJob/OrderNumber"\n', ["writable", "list"]),
                        ("writable = [\n", ["TOML"])):
        good.write_text(text)
        with pytest.raises(InputError) as err:
            load_write_config(good)
        assert str(good) in str(err.value) and all(w in str(err.value) for w in words), str(err.value)


def _one_line(res, *words):
    lines = [line for line in res.err.splitlines() if line.strip()]
    assert res.code == 2 and len(lines) == 1 and "Traceback" not in res.err, res.err
    for w in words:
        assert w in lines[0], lines[0]


def test_a_write_configuration_needs_security_and_the_view(cli, tmp_path):
    conf = tmp_path / "w.toml"
    conf.write_text('writable = ["NextJob/OrderNumber"]\n')
    _one_line(cli("serve", "--state", tmp_path / "st", "--opcua", free_port(), "--opcua-mes-write", conf),
              "--opcua-mes-write", "--opcua-mes-security", "anonymous")
    _one_line(cli("serve", "--state", tmp_path / "st", "--opcua-mes-write", conf), "--opcua-mes-write", "--opcua PORT")
    _one_line(cli("serve", "--state", tmp_path / "st", "--opcua", free_port(), "--opcua-mes-security",
                  tmp_path / "none"), "--opcua-mes-security", "opcua-setup")
    conf.write_text('writable = ["Job/Id"]\n')
    _one_line(cli("serve", "--state", tmp_path / "st", "--opcua", free_port(), "--opcua-mes-write", conf,
                  "--opcua-mes-security", tmp_path / "none"), "--opcua-mes-security")


def test_a_damaged_counter_file_stops_serve_with_one_line(tmp_path):
    """A real fogwind serve on a state folder whose counters.json is damaged: exit 2, one line naming it."""
    state = tmp_path / "st"
    state.mkdir()
    (state / COUNTERS_FILE).write_text('{"format": "fogwind-counters", "coils_wound": 12, "coi')
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    res = subprocess.run([sys.executable, "-m", "fogwind", "serve", "--state", str(state), "--port", "0",
                          "--opcua", str(free_port())], cwd=tmp_path, env=env, capture_output=True, text=True,
                         timeout=HANG_GUARD_S, stdin=subprocess.DEVNULL)
    lines = [line for line in res.stderr.splitlines() if line.strip()]
    assert res.returncode == 2 and len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
    assert str(state / COUNTERS_FILE) in lines[0] and "cannot be read" in lines[0]
    assert "console:" not in res.stdout   # it never served
    assert (state / COUNTERS_FILE).read_text().endswith('"coi')   # left as it was


# ================================================================ a real fogwind serve --opcua
def _node_id(path: str, ns: int):
    from asyncua import ua

    return ua.NodeId("WinderMES." + path.replace("/", "."), ns)


async def _session(port: int, files=None, user: str = "mes", password: str = "s3cret"):
    from asyncua import Client

    from fogwind.opcua.security import secure_client

    client = Client(f"opc.tcp://127.0.0.1:{port}/fogwind-mes/", timeout=120)
    if files is not None:
        await secure_client(client, files, user, password)
    await client.connect()
    return client, (await client.get_namespace_array()).index(MES_NAMESPACE_URI)


async def _read_all(port: int, files=None) -> dict:
    """Every MES variable by path, and the server's BuildInfo as ``"BuildInfo"``."""
    from asyncua import ua

    client, ns = await _session(port, files)
    try:
        out = {v.path: await client.get_node(_node_id(v.path, ns)).read_value() for v in MES_VARIABLES}
        out["BuildInfo"] = await client.get_node(ua.ObjectIds.Server_ServerStatus_BuildInfo).read_value()
        return out
    finally:
        await client.disconnect()


async def _write(port: int, values: dict, files=None, user: str = "mes", password: str = "s3cret") -> dict:
    """Write each ``path: value``; returns ``path: None`` (written) or the exception (refused), or
    ``{"connect": exception}`` when no session could be opened."""
    from asyncua import ua

    try:
        client, ns = await _session(port, files, user, password)
    except Exception as exc:  # noqa: BLE001 - what refused it is the answer
        return {"connect": exc}
    out = {}
    try:
        for path, value in values.items():
            variant = ua.Variant(value, ua.VariantType.UInt32 if isinstance(value, int) else ua.VariantType.String)
            try:
                await client.get_node(_node_id(path, ns)).write_value(variant)
                out[path] = None
            except ua.UaStatusCodeError as exc:
                out[path] = exc
    finally:
        await client.disconnect()
    return out


def _run(coro):
    return asyncio.run(asyncio.wait_for(coro, HANG_GUARD_S))


def _wind_one(srv: Server) -> dict:
    job = srv.upload("short.wind", SHORT.read_text())
    srv.rpc("job.start", {"job": job["id"]})
    return srv.wait("the job to end", lambda s: s["job"] is None and s["run"]["job"] == job["id"]
                    and s["run"]["outcome"])


@pytest.mark.slow
def test_serve_opcua_is_read_only_and_counts_over_restarts(tmp_path):
    port = free_port()
    srv = Server(tmp_path / "state", speed="max", extra=("--opcua", str(port)))
    try:
        assert any("MES view" in line and "read-only" in line and str(port) in line for line in srv.lines)
        before = _run(_read_all(port))
        assert before["Counters/CoilsWound"] == 0 and before[STATE] == "NotExecuting"
        assert before["Identification/Model"] == "fogwind winder (digital twin)"
        assert before["Identification/SoftwareRevision"] == __version__
        build = before["BuildInfo"]
        assert (build.ManufacturerName, build.ProductName, build.SoftwareVersion) == (
            "fogwind", "fogwind MES view", __version__)
        assert _wind_one(srv)["run"]["outcome"] == "completed"
        # the view follows the server's status twice a second: wait for it to show the idle machine
        after = wait_for(lambda: (v := _run(_read_all(port)))["Counters/CoilsWound"] == 1
                         and v[STATE] == "NotExecuting" and v, HANG_GUARD_S, "the MES view to count the coil, machine idle")
        assert after["Counters/HoursRun"] > 70.0 / 3600 and after["Machine/MachineTime"] > 70.0
        assert after["Job/Id"] == "" and after["Job/Run"] != "" and after["Job/OrderNumber"] == ""
        # without --opcua-mes-write nothing is writable, the next job's order included
        refused = _run(_write(port, {"Counters/CoilsWound": 99, "NextJob/OrderNumber": "PO-1"}))
        assert all(_refused(exc) for exc in refused.values()), refused
        now = _run(_read_all(port))
        assert now["Counters/CoilsWound"] == 1 and now["NextJob/OrderNumber"] == ""
    finally:
        assert srv.stop() == 0
    saved = json.loads((tmp_path / "state" / COUNTERS_FILE).read_text())
    assert saved["coils_wound"] == 1 and saved["machine_time_s"] / 3600 >= after["Counters/HoursRun"]

    port = free_port()
    srv = Server(tmp_path / "state", speed="max", extra=("--opcua", str(port)))   # the same machine, restarted
    try:
        restarted = _run(_read_all(port))
        assert restarted["Counters/CoilsWound"] == 1, "the counter did not survive the restart"
        assert restarted["Counters/HoursRun"] >= after["Counters/HoursRun"]
        assert restarted["Machine/MachineTime"] < after["Machine/MachineTime"]   # this server's clock starts again
        assert _wind_one(srv)["run"]["outcome"] == "completed"
        second = wait_for(lambda: (v := _run(_read_all(port)))["Counters/CoilsWound"] == 2 and v, HANG_GUARD_S,
                          "the MES view to count the second coil")
        assert second["Counters/HoursRun"] > restarted["Counters/HoursRun"] + 70.0 / 3600 * 0.9
    finally:
        srv.stop()


@pytest.fixture(scope="module")
def mes_folder(tmp_path_factory):
    from fogwind.opcua.security import setup

    return setup(tmp_path_factory.mktemp("mes-security") / "sec", "mes", "s3cret")


@pytest.mark.slow
def test_secured_view_takes_the_next_jobs_order_from_an_authenticated_user(tmp_path, mes_folder):
    conf = tmp_path / "mes-write.toml"
    conf.write_text('writable = ["NextJob/OrderNumber", "NextJob/OperatorNote"]\n')
    port = free_port()
    srv = Server(tmp_path / "state", speed="max", extra=("--opcua", str(port), "--opcua-mes-write", str(conf),
                                                          "--opcua-mes-security", str(mes_folder.folder)))
    order = {"NextJob/OrderNumber": "PO-4711/3", "NextJob/OperatorNote": "fiber lot 22, spool B"}
    try:
        line = next(x for x in srv.lines if "MES view" in x)
        assert "Basic256Sha256" in line and "NextJob/OrderNumber" in line, line
        # no anonymous session: without security there is no endpoint, with the certificates but no user none either
        plain = _run(_write(port, order))
        assert set(plain) == {"connect"}, plain
        from asyncua import Client

        async def encrypted_anonymous():
            from asyncua import ua
            from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

            client = Client(f"opc.tcp://127.0.0.1:{port}/fogwind-mes/", timeout=120)
            client.application_uri = "urn:fogwind:host"
            await client.set_security(SecurityPolicyBasic256Sha256, str(mes_folder.client_cert),
                                      str(mes_folder.client_key), server_certificate=str(mes_folder.server_cert),
                                      mode=ua.MessageSecurityMode.SignAndEncrypt)
            try:
                await client.connect()
            except Exception as exc:  # noqa: BLE001
                return exc
            await client.disconnect()
            return None

        assert _run(encrypted_anonymous()) is not None, "an anonymous session was opened on the secured view"
        wrong = _run(_write(port, order, mes_folder, password="guess"))
        assert set(wrong) == {"connect"} and "BadUserAccessDenied" in str(wrong["connect"]), wrong
        assert _run(_read_all(port, mes_folder))["NextJob/OrderNumber"] == ""
        # the authenticated user: the listed variables only
        done = _run(_write(port, {**order, "Counters/CoilsWound": 5, "Job/OrderNumber": "x"}, mes_folder))
        assert done["NextJob/OrderNumber"] is None and done["NextJob/OperatorNote"] is None, done
        assert all(_refused(done[p]) for p in ("Counters/CoilsWound", "Job/OrderNumber")), done
        too_long = _run(_write(port, {"NextJob/OperatorNote": "x" * 201}, mes_folder))
        assert "BadOutOfRange" in type(too_long["NextJob/OperatorNote"]).__name__, too_long
        assert srv.status()["machine"]["next_order"] == {"order_number": "PO-4711/3",
                                                         "operator_note": "fiber lot 22, spool B"}
        st = _wind_one(srv)
        assert st["run"]["outcome"] == "completed"
        run_json = json.loads((tmp_path / "state" / "runs" / st["run"]["id"] / "run.json").read_text())
        assert run_json["parameters"]["order"] == {"order_number": "PO-4711/3",
                                                   "operator_note": "fiber lot 22, spool B"}
        report = (tmp_path / "state" / "runs" / st["run"]["id"] / "report.html").read_text()
        assert "PO-4711/3" in report and "fiber lot 22, spool B" in report
        view = wait_for(lambda: (v := _run(_read_all(port, mes_folder)))["NextJob/OrderNumber"] == ""
                        and v["Counters/CoilsWound"] == 1 and v, HANG_GUARD_S, "the view to show the order taken")
        assert view["Job/OrderNumber"] == "PO-4711/3" and view["NextJob/OperatorNote"] == ""
        # the job after it has no order of its own: the next one was emptied when the first took it
        st = _wind_one(srv)
        run_json = json.loads((tmp_path / "state" / "runs" / st["run"]["id"] / "run.json").read_text())
        assert "order" not in run_json["parameters"]
    finally:
        srv.stop()


def test_mes_writable_variables_are_order_fields():
    from fogwind.server.jobs import ORDER_FIELDS

    assert sorted(MES_WRITABLE.values()) == sorted(ORDER_FIELDS)
    assert set(MES_WRITABLE) <= {v.path for v in MES_VARIABLES}


@pytest.mark.slow
def test_on_a_controller_the_view_identifies_the_controller_and_counts_its_runs(tmp_path, plc_process):
    """fogwind serve --backend opcua://... --opcua: Identification is the controller's own (the soft PLC's)."""
    plc = plc_process(None, "--speed", "max")
    port = free_port()
    srv = Server(tmp_path / "state", speed="max", extra=("--backend", plc.url, "--opcua", str(port)))
    try:
        view = wait_for(lambda: (v := _run(_read_all(port)))["Identification/SerialNumber"] and v, HANG_GUARD_S,
                        "the view to show the controller's identification")
        assert view["Identification/Model"] == "fogwind soft PLC (digital twin)"
        assert view["Identification/SerialNumber"] == "twin-0"
        assert view["Identification/ProductInstanceUri"] == "urn:fogwind:winder:softplc"
        assert _wind_one(srv)["run"]["outcome"] == "completed"
        after = wait_for(lambda: (v := _run(_read_all(port)))["Counters/CoilsWound"] == 1 and v, HANG_GUARD_S,
                         "the view to count the controller's coil")
        assert after["Counters/HoursRun"] > 0 and after["Counters/CoilsAborted"] == 0
    finally:
        srv.stop()

"""Against an OPC UA stack fogwind did not write: node-opcua (tests/opcua/node, installed from its
lockfile by ``make test`` or here with ``npm ci``) as a client of the soft PLC, and the OPC
Foundation's UANodeSet.xsd (shipped in npm's node-opcua-nodesets) validating the shipped NodeSet2.

Skipped, saying why, only when Node.js or npm is not installed."""

from __future__ import annotations

import json
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from fogwind import __version__
from fogwind.opcua.model import MACHINERY_ITEM_STATES, MODEL_VERSION, all_methods, analog_ranges, severity, unece_unit_id
from fogwind.opcua.nodeset import SHIPPED
from tests.opcua.conftest import SHORT, PlcThread, free_port

NODE_DIR = Path(__file__).parent / "node"
XSD = NODE_DIR / "node_modules" / "node-opcua-nodesets" / "nodesets" / "UANodeSet.xsd"
HANG_GUARD_S = 300


@pytest.fixture(scope="module")
def node():
    """The node executable, with node-opcua installed from the lockfile (npm ci when missing)."""
    node, npm = shutil.which("node"), shutil.which("npm")
    if node is None or npm is None:
        pytest.skip("Node.js/npm not installed: the node-opcua interop tests need them (make test runs npm ci)")
    if not (NODE_DIR / "node_modules" / "node-opcua").is_dir():
        res = subprocess.run([npm, "ci", "--no-audit", "--no-fund"], cwd=NODE_DIR, capture_output=True, text=True,
                             timeout=HANG_GUARD_S * 3)
        assert res.returncode == 0, f"npm ci in {NODE_DIR} failed:\n{res.stdout[-2000:]}{res.stderr[-2000:]}"
    return node


def node_client(node: str, *args: str) -> list[dict]:
    """Run ``client.js`` with ``args``; its JSON lines."""
    res = subprocess.run([node, "client.js", *args], cwd=NODE_DIR, capture_output=True, text=True,
                         timeout=HANG_GUARD_S)
    assert res.returncode == 0, f"node-opcua client failed:\n{res.stderr[-3000:]}"
    return [json.loads(line) for line in res.stdout.splitlines() if line.startswith("{")]


@pytest.fixture(scope="module")
def steps(node):
    plc = PlcThread(speed=None).start()
    try:
        out = {s["step"]: s for s in node_client(node, "check", f"opc.tcp://127.0.0.1:{plc.port}/fogwind/")}
        yield out, plc
    finally:
        plc.stop()


def test_node_opcua_browses_to_the_winder_and_reads_identification_and_state(steps):
    out, plc = steps
    assert out["namespace"]["ok"]
    assert out["browse"]["winder"].endswith(";s=Winder")
    assert {"Identification", "MachineryBuildingBlocks", "Commands", "Axes", "SupplyUnits"} <= set(out["browse"]["children"])
    ident = out["identification"]
    assert ident["identification"]["ModelVersion"] == MODEL_VERSION
    assert ident["identification"]["Manufacturer"] == "fogwind"
    assert ident["identification"]["SoftwareRevision"] == __version__
    assert ident["item_state"] in MACHINERY_ITEM_STATES
    assert ident["build_info"] == {"productName": "fogwind soft PLC", "manufacturerName": "fogwind",
                                   "softwareVersion": __version__, "productUri": "urn:fogwind:winder:softplc"}


def test_node_opcua_reads_the_unit_and_range_of_an_analog_value(steps):
    out, plc = steps
    analog = out["analog"]
    assert analog["type_definition"] == ["ns=0;i=17570"]   # AnalogUnitRangeType
    assert analog["unit_id"] == unece_unit_id("2A") and analog["unit"] == "rad/s"
    assert analog["unit_namespace"] == "http://www.opcfoundation.org/UA/units/un/cefact"
    twin = plc.plc.twin
    expected = analog_ranges(twin.p, (twin.unit_model.plant.travel_min, twin.unit_model.plant.travel_max))
    assert tuple(analog["range"]) == expected["MainShaft/Speed"] and expected["MainShaft/Speed"][1] > 0


def test_node_opcua_reads_the_signature_and_calls_methods_with_arguments(steps):
    out, _ = steps
    method = next(m for m in all_methods() if m.name == "SetTensionSetpoint")
    assert out["signature"]["inputs"] == [{"name": a.name, "dataType": {"Double": "ns=0;i=11", "String": "ns=0;i=12"}[a.type],
                                           "description": a.description} for a in method.inputs]
    calls = out["calls"]["calls"]
    for name in ("PowerOn", "SetTensionSetpoint", "Dwell", "InjectFault"):
        assert calls[name]["status"] == "Good" and calls[name]["outputs"][0] == 0, (name, calls[name])
    assert calls["DwellFault"]["outputs"][0] == 2 and "axis_drive_fault" in calls["DwellFault"]["outputs"][1]
    assert (calls["DwellString"]["status"], calls["DwellString"]["inputArgumentResults"]) == (
        "BadInvalidArgument", ["BadTypeMismatch"])
    assert (calls["SetBrakeQ"]["status"], calls["SetBrakeQ"]["inputArgumentResults"]) == (
        "BadInvalidArgument", ["BadInvalidArgument", "Good"])
    assert calls["DwellNone"]["status"] == "BadArgumentsMissing"


def test_node_opcua_gets_every_event_from_the_server_object_with_its_severity(steps):
    out, plc = steps
    events = out["events"]["events"]
    machine = [e for e in events if e["EventType"].endswith(";s=MachineEventType")]
    assert [e["Sequence"] for e in machine] == list(range(1, out["events"]["last_sequence"] + 1))   # none lost
    assert [e["Kind"] for e in machine] == [e["kind"] for e in plc.plc.events]
    assert all(e["SourceName"] == "Winder" for e in events)
    by_kind = {e["Kind"]: e["Severity"] for e in machine}
    assert by_kind["fault"] == severity("fault") > by_kind["parameter"] == severity("parameter")
    assert any(e["EventType"].endswith(";s=SignalBlockEventType") and e["Severity"] == 1 for e in events)


def test_the_shipped_nodeset_validates_against_the_official_schema(node):
    import xmlschema

    schema = xmlschema.XMLSchema(str(XSD))
    errors = list(schema.iter_errors(str(SHIPPED)))
    assert errors == [], [str(e)[:300] for e in errors[:3]]


def test_the_schema_check_fails_on_a_broken_nodeset(node, tmp_path):
    import xmlschema

    tree = ET.parse(SHIPPED)
    ns = "{http://opcfoundation.org/UA/2011/03/UANodeSet.xsd}"
    del tree.getroot().find(f"{ns}UAVariable").attrib["BrowseName"]   # required by the schema
    broken = tmp_path / "broken.xml"
    tree.write(broken, encoding="utf-8", xml_declaration=True)
    assert list(xmlschema.XMLSchema(str(XSD)).iter_errors(str(broken)))


@pytest.fixture
def node_server(node):
    """A node-opcua server built from the shipped NodeSet2 (tests/opcua/node/server.js) on a free port:
    its ``url`` and ``loader_log`` (what it printed while loading the file)."""
    import os
    import signal
    import threading

    from fogwind.machine.params import default_machine_path

    port = free_port()
    proc = subprocess.Popen([node, "server.js", str(SHIPPED), str(default_machine_path()), str(port)], cwd=NODE_DIR,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log: list[str] = []
    listening = threading.Event()

    def read() -> None:   # node-opcua logs on stdout: drain it all, note "listening"
        for line in proc.stdout:
            log.append(line)
            if line.strip() == "listening":
                listening.set()

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    assert listening.wait(HANG_GUARD_S), f"the node-opcua server did not start: {''.join(log)[-3000:]}"
    server = type("NodeServer", (), {})()
    server.url, server.loader_log = f"opcua://127.0.0.1:{port}", list(log)
    try:
        yield server
    finally:
        os.kill(proc.pid, signal.SIGTERM)
        proc.wait(HANG_GUARD_S)
        reader.join(HANG_GUARD_S)


def test_node_opcua_loads_the_shipped_nodeset_without_a_complaint(node_server):
    complaints = [line for line in node_server.loader_log
                  if any(w in line for w in ("Warning", "ERROR", "failed", "cannot")) and "NODE-OPCUA-W27" not in line]
    assert complaints == [], "".join(complaints)[:3000]


def test_fogwind_winds_against_the_node_opcua_server(cli, tmp_path, node_server):
    """The shipped NodeSet2 in a foreign server, scripted from the model: the dry run takes the served
    machine file, every command is called with the file's signatures, every event comes back."""
    run = tmp_path / "run"
    res = cli("wind", SHORT, "--backend", node_server.url, "--out", run, "--unattended", "--json")
    assert res.code == 0, res.err
    assert json.loads(res.out)["outcome"] == "completed"
    events = [json.loads(line) for line in (run / "events.jsonl").read_text().splitlines()]
    called = [e["method"] for e in events if e["kind"] == "command"]
    assert called[0] == "PowerOn" and {"WindLayer", "Checkpoint", "SetTensionState"} <= set(called)
    assert not [e for e in events if e["kind"] == "opcua_lost"]   # every call's event, in sequence

"""The information model: the shipped NodeSet2 is the model's export, every Backend method is a
method of the served model with the protocol's arguments, and arguments survive the encoding."""

from __future__ import annotations

import asyncio
import inspect
import math
import xml.etree.ElementTree as ET

from hypothesis import given, strategies as st

from fogwind.machine.backend import Backend
from fogwind.opcua.client import encode_inputs
from fogwind.opcua.model import (METHOD_OUTPUTS, MODEL_VERSION, NAMESPACE_URI, PUBLICATION_DATE, UNECE_UNITS,
                                 UNECE_URI, VARIABLES, all_methods, backend_methods, pascal, unece_unit_id)
from fogwind.opcua.nodeset import SHIPPED, exported_text, shipped_ranges
from fogwind.opcua.softplc import decode_inputs
from tests.hang_guard import HANG_GUARD_S

NS = {"u": "http://opcfoundation.org/UA/2011/03/UANodeSet.xsd", "x": "http://opcfoundation.org/UA/2008/02/Types.xsd"}
DATATYPES = {"Double": "i=11", "Boolean": "i=1", "String": "i=12", "UInt32": "i=7", "Int32": "i=6"}


def _nodes():
    root = ET.parse(SHIPPED).getroot()
    return root, {n.get("NodeId").split(";s=", 1)[-1]: n for n in root if n.get("NodeId")}


def _refs(node):
    return [(r.get("ReferenceType"), r.get("IsForward") != "false", r.text) for r in node.find("u:References", NS)]


def _arguments(node):
    """An InputArguments/OutputArguments node's value: (name, data type, value rank, description)."""
    out = []
    for arg in node.find("u:Value", NS).iter(f"{{{NS['x']}}}Argument"):
        out.append((arg.findtext("x:Name", namespaces=NS), arg.findtext("x:DataType/x:Identifier", namespaces=NS),
                    arg.findtext("x:ValueRank", namespaces=NS), arg.findtext("x:Description/x:Text", namespaces=NS)))
    return out


def test_shipped_nodeset_is_the_models_export():
    assert SHIPPED.read_text(encoding="utf-8") == exported_text(), (
        "the shipped NodeSet2 differs from the model: .venv/bin/python -m fogwind.opcua.nodeset")


def test_nodeset_holds_every_variable_method_and_event_field():
    root = ET.parse(SHIPPED).getroot()
    assert [u.text for u in root.find("u:NamespaceUris", NS)] == [NAMESPACE_URI]
    variables = {v.get("NodeId").split(";s=", 1)[-1]: v for v in root.findall("u:UAVariable", NS)}
    for var in VARIABLES:
        node = variables.get("Winder." + var.path.replace("/", "."))
        assert node is not None, var.path
        assert node.get("DataType") == var.type, var.path
        assert (node.get("AccessLevel") == "3") == var.writable, var.path   # read/write only where the host writes
    methods = {m.get("BrowseName").split(":", 1)[1] for m in root.findall("u:UAMethod", NS)}
    assert methods == {m.name for m in all_methods()}
    for field in ("SignalBlockEventType.LoadCellA", "MachineEventType.Kind"):
        assert field in variables
    assert variables["SignalBlockEventType.LoadCellA"].get("ValueRank") == "1"   # an array of samples


def test_every_method_carries_its_signature_with_described_arguments():
    """The argument lists are values of the file (a server built from it can be called), under
    string node ids, every argument described with its unit; the outputs are METHOD_OUTPUTS."""
    _, nodes = _nodes()
    outputs = [(n, DATATYPES[t], "-1", d) for n, t, d in METHOD_OUTPUTS]
    for method in all_methods():
        mid = f"Winder.Commands.{method.name}"
        assert ("HasProperty", True, f"ns=1;s={mid}.OutputArguments") in _refs(nodes[mid])
        assert _arguments(nodes[f"{mid}.OutputArguments"]) == outputs, method.name
        if method.inputs:
            got = _arguments(nodes[f"{mid}.InputArguments"])
            assert got == [(a.name, DATATYPES[a.type], "-1", a.description) for a in method.inputs], method.name
            assert all(d and len(d) > 8 for *_, d in got), method.name
            assert ("HasModellingRule", True, "i=78") in _refs(nodes[f"{mid}.InputArguments"])
        else:
            assert f"{mid}.InputArguments" not in nodes
    dwell = _arguments(nodes["Winder.Commands.Dwell.InputArguments"])
    assert dwell == [("time", "i=11", "-1", "dwell time [s, >= 0]")]
    ride = _arguments(nodes["Winder.Commands.Clamp.InputArguments"])[1]
    assert ride[0] == "ride" and ride[3].startswith("optional: ")


def test_every_analog_value_has_its_unece_unit_and_range():
    _, nodes = _nodes()
    ranges = shipped_ranges()
    analog = [v for v in VARIABLES if v.analog]
    assert {v.path for v in analog} - set(ranges) == {"MachineTime", "Heartbeat/Timeout"}   # clocks: no range
    for var in VARIABLES:
        vid = "Winder." + var.path.replace("/", ".")
        typedef = dict((t, n) for t, fwd, n in _refs(nodes[vid]) if fwd)["HasTypeDefinition"]
        if not var.analog:
            assert typedef == "i=63" and f"{vid}.EngineeringUnits" not in nodes, var.path   # BaseDataVariableType
            continue
        assert typedef == ("i=17570" if var.path in ranges else "i=17497"), var.path   # AnalogUnit(Range)Type
        eu = nodes[f"{vid}.EngineeringUnits"].find("u:Value", NS)
        code, name = UNECE_UNITS[var.unit]
        assert eu.findtext(".//x:NamespaceUri", namespaces=NS) == UNECE_URI
        assert int(eu.findtext(".//x:UnitId", namespaces=NS)) == unece_unit_id(code), var.path
        assert eu.findtext(".//x:DisplayName/x:Text", namespaces=NS) == var.unit
        assert eu.findtext(".//x:Description/x:Text", namespaces=NS) == name
        if var.path in ranges:
            value = nodes[f"{vid}.EURange"].find("u:Value", NS)
            low, high = float(value.findtext(".//x:Low", namespaces=NS)), float(value.findtext(".//x:High", namespaces=NS))
            assert (low, high) == ranges[var.path] and low < high, var.path
    # the shipped machine file's travel and the thesis unit model's dancer stops, in SI
    assert ranges["Axes/X/Position"] == (-0.15, 0.15)
    assert ranges["SupplyUnits/A/DancerPosition"] == (-8e-3, 8e-3)
    assert math.isclose(ranges["MainShaft/Speed"][1], math.radians(300.0))


def test_unece_unit_ids_are_the_published_codes():
    """OPC UA's UNECE_to_OPCUA.csv: metre MTR 5067858, newton NEW 5129559, radian C81 4405297, second SEC
    5457219, hour HUR 4740434."""
    assert [unece_unit_id(c) for c in ("MTR", "NEW", "C81", "SEC", "HUR")] == [5067858, 5129559, 4405297, 5457219,
                                                                            4740434]


def test_the_file_names_its_model_namespace_and_notifiers():
    root, nodes = _nodes()
    model = root.find("u:Models/u:Model", NS)
    assert (model.get("ModelUri"), model.get("Version"), model.get("PublicationDate")) == (
        NAMESPACE_URI, MODEL_VERSION, PUBLICATION_DATE)
    assert model.find("u:RequiredModel", NS).get("ModelUri") == "http://opcfoundation.org/UA/"
    winder = nodes["Winder"]
    assert winder.get("EventNotifier") == "1"
    refs = _refs(winder)
    assert ("HasNotifier", False, "i=2253") in refs   # from the Server object
    assert {n for t, _, n in refs if t == "GeneratesEvent"} == {"ns=1;s=MachineEventType", "ns=1;s=SignalBlockEventType"}
    for fid in ("MachineEventType.Kind", "SignalBlockEventType.LoadCellA"):
        assert ("HasModellingRule", True, "i=78") in _refs(nodes[fid])   # Mandatory
    meta = {k.split(".", 1)[1]: nodes[k].find("u:Value", NS)[0].text for k in nodes if k.startswith("NamespaceMetadata.")
            and k.count(".") == 1 and nodes[k].find("u:Value", NS) is not None and len(nodes[k].find("u:Value", NS))}
    assert meta["NamespaceUri"] == NAMESPACE_URI and meta["NamespaceVersion"] == MODEL_VERSION
    assert meta["NamespacePublicationDate"] == PUBLICATION_DATE
    assert nodes["NamespaceMetadata"].get("ParentNodeId") == "i=11715"   # Server/Namespaces
    assert all(n.get("NodeId").startswith("ns=1;s=") for n in root if n.get("NodeId"))   # string ids, every one


def test_every_backend_method_is_served_with_the_protocols_arguments(plc):
    """Browse the soft PLC's Commands: each Backend method (but now) is there, named in PascalCase,
    its InputArguments the protocol's parameters in order."""
    from asyncua import Client

    protocol = {n: [p for p in inspect.signature(f).parameters if p != "self"]
                for n, f in inspect.getmembers(Backend, inspect.isfunction) if not n.startswith("_") and n != "now"}

    async def browse():
        async with Client(f"opc.tcp://127.0.0.1:{plc.port}/fogwind/", timeout=120) as client:
            ns = (await client.get_namespace_array()).index(NAMESPACE_URI)
            commands = await client.nodes.objects.get_child([f"{ns}:Winder", f"{ns}:Commands"])
            out = {}
            for method in await commands.get_children():
                name = (await method.read_browse_name()).Name
                args = []
                for prop in await method.get_properties():
                    if (await prop.read_browse_name()).Name == "InputArguments":
                        args = [a.Name for a in await prop.read_value()]
                out[name] = args
            return out

    served = asyncio.run(asyncio.wait_for(browse(), HANG_GUARD_S))
    assert set(protocol) == {m.backend for m in backend_methods()}
    for name, params in protocol.items():
        assert served[pascal(name)] == params, name
    assert {"PowerOn", "Restore", "RequestHold"} <= set(served)


def _values(method):
    """Hypothesis: keyword arguments for ``method``, each optional one sometimes absent."""
    draw = {"Double": st.floats(-1e3, 1e3, allow_nan=False),
            "Int32": st.integers(1, 1000), "String": st.text("ABxyz_", min_size=1, max_size=8), "Boolean": st.booleans()}
    fields = {a.name: (st.none() | draw[a.type]) if a.optional else draw[a.type] for a in method.inputs}
    return st.fixed_dictionaries(fields)


@given(st.sampled_from(backend_methods()).flatmap(lambda m: st.tuples(st.just(m), _values(m))))
def test_arguments_survive_the_encoding(case):
    method, kwargs = case
    decoded = decode_inputs(method, [v.Value for v in encode_inputs(method, kwargs)])
    for name, value in kwargs.items():
        got = decoded[name]
        if isinstance(value, float):
            assert math.isclose(got, value), name
        else:
            assert got == value, name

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
from fogwind.opcua.model import NAMESPACE_URI, VARIABLES, all_methods, backend_methods, pascal
from fogwind.opcua.nodeset import SHIPPED, exported_text
from fogwind.opcua.softplc import decode_inputs
from tests.hang_guard import HANG_GUARD_S

NS = {"u": "http://opcfoundation.org/UA/2011/03/UANodeSet.xsd"}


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

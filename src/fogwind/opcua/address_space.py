"""The information model (:mod:`fogwind.opcua.model`) built into an asyncua server's address space.

Node ids are strings, stable across builds and versions of this code: ``ns=<fogwind>;s=Winder.<path
with dots>`` for objects and variables, ``Winder.Commands.<Method>`` for methods, ``<EventType>`` and
``<EventType>.<Field>`` for the event types. A real controller implementing the model uses the same
browse names (a client browses by name, not by id).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Awaitable, Callable

from asyncua import Server, ua
from asyncua.common.node import Node

from fogwind.opcua.model import (EVENT_TYPES, METHOD_OUTPUTS, NAMESPACE_URI, ROOT, VARIABLES, Method, all_methods)

VARIANT = {"Double": ua.VariantType.Double, "Boolean": ua.VariantType.Boolean, "String": ua.VariantType.String,
           "UInt32": ua.VariantType.UInt32, "Int32": ua.VariantType.Int32}
DATATYPE = {"Double": ua.ObjectIds.Double, "Boolean": ua.ObjectIds.Boolean, "String": ua.ObjectIds.String,
            "UInt32": ua.ObjectIds.UInt32, "Int32": ua.ObjectIds.Int32}
INITIAL = {"Double": 0.0, "Boolean": False, "String": "", "UInt32": 0, "Int32": 0}

#: a method's implementation: (method, input values in the model's order) -> output values (METHOD_OUTPUTS)
Handler = Callable[[Method, list], Awaitable[list]]


@dataclass
class WinderNodes:
    """The built model's nodes: namespace index, the Winder object, variables by path, methods, event types."""

    ns: int
    winder: Node
    variables: dict[str, Node] = field(default_factory=dict)
    methods: dict[str, Node] = field(default_factory=dict)
    event_types: dict[str, Node] = field(default_factory=dict)


def node_id(ns: int, *parts: str) -> ua.NodeId:
    """The string node id ``ns=<ns>;s=<parts joined by dots>`` (``node_id(ns, "Winder", "Axes", "X")``)."""
    return ua.NodeId(".".join(parts), ns)


def _argument(name: str, type_name: str, description: str) -> ua.Argument:
    arg = ua.Argument()
    arg.Name = name
    arg.DataType = ua.NodeId(DATATYPE[type_name])
    arg.ValueRank = -1
    arg.ArrayDimensions = []
    arg.Description = ua.LocalizedText(description)
    return arg


async def add_objects(server: Server, ns: int, root: str, description: str, variables: Any) -> tuple:
    """Add object ``root`` under Objects with ``variables`` (:class:`~fogwind.opcua.model.Variable`)
    in folders by their paths; returns the root node, the variable nodes by path and a function
    giving (creating) the folder object of a path."""
    objects = server.nodes.objects
    top = await objects.add_object(node_id(ns, root), ua.QualifiedName(root, ns))
    await top.write_attribute(ua.AttributeIds.Description, ua.DataValue(ua.Variant(ua.LocalizedText(description))))
    folders: dict[str, Node] = {"": top}

    async def folder(path: str) -> Node:
        if path in folders:
            return folders[path]
        parent_path, _, name = path.rpartition("/")
        parent = await folder(parent_path)
        folders[path] = await parent.add_object(node_id(ns, root, *path.split("/")), ua.QualifiedName(name, ns))
        return folders[path]

    nodes = {}
    for var in variables:
        parent_path, _, name = var.path.rpartition("/")
        parent = await folder(parent_path)
        node = await parent.add_variable(node_id(ns, root, *var.path.split("/")), ua.QualifiedName(name, ns),
                                         ua.Variant(INITIAL[var.type], VARIANT[var.type]))
        desc = var.description + (f" (unit: {var.unit})" if var.unit else "")
        await node.write_attribute(ua.AttributeIds.Description, ua.DataValue(ua.Variant(ua.LocalizedText(desc))))
        if var.writable:
            await node.set_writable()
        nodes[var.path] = node
    return top, nodes, folder


async def build(server: Server, handler: Handler | None = None) -> WinderNodes:
    """Add the winder model to ``server``; ``handler`` answers the methods (None: the model only,
    for the NodeSet export: a call then answers BadNotImplemented)."""
    ns = await server.register_namespace(NAMESPACE_URI)
    winder, variables, folder = await add_objects(server, ns, ROOT, "fiber-optic-gyroscope coil winder", VARIABLES)
    nodes = WinderNodes(ns, winder, variables)

    commands = await folder("Commands")
    outputs = [_argument(n, t, d) for n, t, d in METHOD_OUTPUTS]
    for method in all_methods():
        inputs = [_argument(a.name, a.type, "optional: " if a.optional else "") for a in method.inputs]
        node = await commands.add_method(node_id(ns, ROOT, "Commands", method.name), ua.QualifiedName(method.name, ns),
                                         _callback(method, handler), inputs, outputs)
        await node.write_attribute(ua.AttributeIds.Description,
                                   ua.DataValue(ua.Variant(ua.LocalizedText(method.description.split("\n\n")[0]))))
        nodes.methods[method.name] = node

    base = server.get_node(ua.ObjectIds.BaseEventType)
    for name, fields, meaning in EVENT_TYPES:
        etype = await base.add_object_type(node_id(ns, name), ua.QualifiedName(name, ns))
        await etype.write_attribute(ua.AttributeIds.Description, ua.DataValue(ua.Variant(ua.LocalizedText(meaning))))
        for fname, ftype, array, unit, desc in fields:
            value = ua.Variant([] if array else INITIAL[ftype], VARIANT[ftype])
            prop = await etype.add_property(node_id(ns, name, fname), ua.QualifiedName(fname, ns), value)
            if array:
                await prop.write_attribute(ua.AttributeIds.ValueRank, ua.DataValue(ua.Variant(1, ua.VariantType.Int32)))
            text = desc + (f" (unit: {unit})" if unit else "")
            await prop.write_attribute(ua.AttributeIds.Description, ua.DataValue(ua.Variant(ua.LocalizedText(text))))
        nodes.event_types[name] = etype
    return nodes


def _callback(method: Method, handler: Handler | None) -> Callable[..., Any]:
    async def call(parent: Any, *inputs: ua.Variant) -> list[ua.Variant]:
        if handler is None:
            raise ua.UaStatusCodeError(ua.StatusCodes.BadNotImplemented)
        if len(inputs) != len(method.inputs):
            raise ua.UaStatusCodeError(ua.StatusCodes.BadArgumentsMissing)
        values = await handler(method, [v.Value for v in inputs])
        return [ua.Variant(v, VARIANT[t]) for v, (_, t, _) in zip(values, METHOD_OUTPUTS)]

    return call

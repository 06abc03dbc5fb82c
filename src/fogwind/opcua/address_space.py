"""The information model (:mod:`fogwind.opcua.model`) built into an asyncua server's address space.

Node ids are strings, stable across builds and versions of this code: ``ns=<fogwind>;s=Winder.<path
with dots>`` for objects and variables, ``Winder.Commands.<Method>`` for methods and
``Winder.Commands.<Method>.InputArguments`` (``OutputArguments``) for their signatures,
``<variable>.EURange`` and ``<variable>.EngineeringUnits`` for an analog value's properties,
``<EventType>`` and ``<EventType>.<Field>`` for the event types, ``NamespaceMetadata`` (under
``Server/Namespaces``) for the namespace's metadata. A real controller implementing the model uses
the same browse names (a client browses by name, not by id).

``Winder`` is an event notifier, referenced from the Server object by HasNotifier (a subtype of
HasEventSource), so a client subscribes to the machine's events on the Server object or on
``Winder``; it references both event types by GeneratesEvent.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Awaitable, Callable

from asyncua import Server, ua
from asyncua.common.node import Node

from fogwind.opcua.model import (EVENT_TYPES, METHOD_OUTPUTS, MODEL_VERSION, NAMESPACE_URI, PUBLICATION_DATE, ROOT,
                                 UNECE_UNITS, UNECE_URI, VARIABLES, Method, all_methods, unece_unit_id)

VARIANT = {"Double": ua.VariantType.Double, "Boolean": ua.VariantType.Boolean, "String": ua.VariantType.String,
           "UInt32": ua.VariantType.UInt32, "Int32": ua.VariantType.Int32}
DATATYPE = {"Double": ua.ObjectIds.Double, "Boolean": ua.ObjectIds.Boolean, "String": ua.ObjectIds.String,
            "UInt32": ua.ObjectIds.UInt32, "Int32": ua.ObjectIds.Int32}
#: browse names the OPC UA base model defines (namespace 0), as children of this model's nodes
STANDARD_NAMES = ("InputArguments", "OutputArguments", "EURange", "EngineeringUnits")
INITIAL = {"Double": 0.0, "Boolean": False, "String": "", "UInt32": 0, "Int32": 0}

#: a method's implementation: (method, input values in the model's order) -> output values (METHOD_OUTPUTS)
Handler = Callable[[Method, list], Awaitable[list]]
#: a method's argument check: (method, input Variants) -> None (fine) or the call's refusal
Checker = Callable[[Method, list], "ua.CallMethodResult | None"]


@dataclass
class WinderNodes:
    """The built model's nodes: namespace index, the Winder object, variables by path, methods,
    event types, the analog values' EURange properties by path."""

    ns: int
    winder: Node
    variables: dict[str, Node] = field(default_factory=dict)
    methods: dict[str, Node] = field(default_factory=dict)
    event_types: dict[str, Node] = field(default_factory=dict)
    ranges: dict[str, Node] = field(default_factory=dict)


def node_id(ns: int, *parts: str) -> ua.NodeId:
    """The string node id ``ns=<ns>;s=<parts joined by dots>`` (``node_id(ns, "Winder", "Axes", "X")``)."""
    return ua.NodeId(".".join(parts), ns)


def _text(text: str) -> ua.LocalizedText:
    return ua.LocalizedText(text, "en")


def argument(name: str, type_name: str, description: str) -> ua.Argument:
    """One entry of an InputArguments or OutputArguments list (a scalar of ``type_name``)."""
    arg = ua.Argument()
    arg.Name = name
    arg.DataType = ua.NodeId(DATATYPE[type_name])
    arg.ValueRank = -1
    arg.ArrayDimensions = []
    arg.Description = _text(description)
    return arg


async def add_variable(parent: Node, nid: ua.NodeId, name: str, value: ua.Variant, datatype: int, *,
                       description: str = "", type_definition: int = ua.ObjectIds.BaseDataVariableType,
                       is_property: bool = False, value_rank: int = -1) -> Node:
    """Add a variable (or a property) with the given type definition, data type and description."""
    item = ua.AddNodesItem()
    item.RequestedNewNodeId = nid
    item.BrowseName = ua.QualifiedName(name, 0 if name in STANDARD_NAMES else nid.NamespaceIndex)
    item.NodeClass = ua.NodeClass.Variable
    item.ParentNodeId = parent.nodeid
    item.ReferenceTypeId = ua.NodeId(ua.ObjectIds.HasProperty if is_property else ua.ObjectIds.HasComponent)
    item.TypeDefinition = ua.NodeId(ua.ObjectIds.PropertyType if is_property else type_definition)
    attrs = ua.VariableAttributes()
    attrs.DisplayName, attrs.Description = _text(name), _text(description)
    attrs.DataType, attrs.Value, attrs.ValueRank = ua.NodeId(datatype), value, value_rank
    attrs.ArrayDimensions = [0] if value_rank == 1 else None
    attrs.AccessLevel = attrs.UserAccessLevel = ua.AccessLevel.CurrentRead.mask
    attrs.WriteMask = attrs.UserWriteMask = 0
    item.NodeAttributes = attrs
    result = (await parent.session.add_nodes([item]))[0]
    result.StatusCode.check()
    return Node(parent.session, result.AddedNodeId)


def eu_information(unit: str) -> ua.EUInformation:
    """The EUInformation of an SI unit of the model (UNECE code, :data:`~fogwind.opcua.model.UNECE_UNITS`)."""
    code, name = UNECE_UNITS[unit]
    return ua.EUInformation(NamespaceUri=UNECE_URI, UnitId=unece_unit_id(code), DisplayName=_text(unit),
                            Description=_text(name))


def eu_range(low: float, high: float) -> ua.Variant:
    """An EURange property's value."""
    return ua.Variant(ua.Range(Low=float(low), High=float(high)), ua.VariantType.ExtensionObject)


async def add_objects(server: Server, ns: int, root: str, description: str, variables: Any,
                      ranges: dict[str, tuple[float, float]] | None = None) -> tuple:
    """Add object ``root`` under Objects with ``variables`` (:class:`~fogwind.opcua.model.Variable`)
    in folders by their paths; an analog value (with a unit) gets its EngineeringUnits and, when
    ``ranges`` has its path, its EURange. Returns the root node, the variable nodes by path, the
    EURange nodes by path and a function giving (creating) the folder object of a path."""
    objects = server.nodes.objects
    top = await objects.add_object(node_id(ns, root), ua.QualifiedName(root, ns))
    await top.write_attribute(ua.AttributeIds.Description, ua.DataValue(ua.Variant(_text(description))))
    folders: dict[str, Node] = {"": top}

    async def folder(path: str) -> Node:
        if path in folders:
            return folders[path]
        parent_path, _, name = path.rpartition("/")
        parent = await folder(parent_path)
        folders[path] = await parent.add_object(node_id(ns, root, *path.split("/")), ua.QualifiedName(name, ns))
        return folders[path]

    nodes, range_nodes = {}, {}
    ranges = ranges or {}
    for var in variables:
        parent_path, _, name = var.path.rpartition("/")
        parent = await folder(parent_path)
        nid = node_id(ns, root, *var.path.split("/"))
        typedef = (ua.ObjectIds.BaseDataVariableType if not var.analog else
                   ua.ObjectIds.AnalogUnitRangeType if var.path in ranges else ua.ObjectIds.AnalogUnitType)
        node = await add_variable(parent, nid, name, ua.Variant(INITIAL[var.type], VARIANT[var.type]),
                                  DATATYPE[var.type], description=var.description, type_definition=typedef)
        if var.analog:
            await add_variable(node, ua.NodeId(nid.Identifier + ".EngineeringUnits", ns), "EngineeringUnits",
                               ua.Variant(eu_information(var.unit), ua.VariantType.ExtensionObject),
                               ua.ObjectIds.EUInformation, is_property=True, description="unit (UNECE code)")
        if var.path in ranges:
            range_nodes[var.path] = await add_variable(
                node, ua.NodeId(nid.Identifier + ".EURange", ns), "EURange", eu_range(*ranges[var.path]),
                ua.ObjectIds.Range, is_property=True, description="the range the value is expected in [its unit]")
        if var.writable:
            await node.set_writable()
        nodes[var.path] = node
    return top, nodes, range_nodes, folder


async def set_build_info(server: Server, product_uri: str, product_name: str) -> None:
    """The server's BuildInfo: fogwind, its version (BuildDate: the model's publication date, the
    package carries no build time)."""
    from datetime import datetime

    from fogwind import __version__

    await server.set_build_info(product_uri, "fogwind", product_name, __version__, __version__,
                                datetime.fromisoformat(PUBLICATION_DATE))


async def add_namespace_metadata(server: Server, ns: int) -> Node:
    """The namespace's NamespaceMetadataType object under ``Server/Namespaces`` (URI, version,
    publication date, static string node ids)."""
    from datetime import datetime

    namespaces = server.get_node(ua.ObjectIds.Server_Namespaces)
    meta = await namespaces.add_object(node_id(ns, "NamespaceMetadata"), ua.QualifiedName(NAMESPACE_URI, ns),
                                       objecttype=ua.ObjectIds.NamespaceMetadataType, instantiate_optional=False)
    values = {"NamespaceUri": ua.Variant(NAMESPACE_URI, ua.VariantType.String),
              "NamespaceVersion": ua.Variant(MODEL_VERSION, ua.VariantType.String),
              "NamespacePublicationDate": ua.Variant(datetime.fromisoformat(PUBLICATION_DATE), ua.VariantType.DateTime),
              "IsNamespaceSubset": ua.Variant(False, ua.VariantType.Boolean),
              "StaticNodeIdTypes": ua.Variant([ua.IdType.String], ua.VariantType.Int32),
              "StaticNumericNodeIdRange": ua.Variant([], ua.VariantType.String),
              "StaticStringNodeIdPattern": ua.Variant(".+", ua.VariantType.String)}
    for child in await meta.get_children():
        name = (await child.read_browse_name()).Name
        if name in values:
            await child.write_value(values[name])
    return meta


async def _add_methods(commands: Node, ns: int, handler: Handler | None, checker: Checker | None,
                       nodes: WinderNodes) -> None:
    outputs = [argument(n, t, d) for n, t, d in METHOD_OUTPUTS]
    arguments = ua.ObjectIds.Argument
    for method in all_methods():
        nid = node_id(ns, ROOT, "Commands", method.name)
        node = await commands.add_method(nid, ua.QualifiedName(method.name, ns), _callback(method, handler, checker),
                                         [], [])
        await node.write_attribute(ua.AttributeIds.Description,
                                   ua.DataValue(ua.Variant(_text(method.description.split("\n\n")[0]))))
        signature = [("OutputArguments", outputs)]
        if method.inputs:
            signature.insert(0, ("InputArguments", [argument(a.name, a.type, a.description) for a in method.inputs]))
        for prop_name, args in signature:
            prop = await add_variable(node, ua.NodeId(f"{nid.Identifier}.{prop_name}", ns), prop_name,
                                      ua.Variant(args, ua.VariantType.ExtensionObject), arguments, is_property=True,
                                      value_rank=1)
            await prop.set_modelling_rule(True)
        nodes.methods[method.name] = node


async def _add_event_types(server: Server, ns: int, nodes: WinderNodes) -> None:
    base = server.get_node(ua.ObjectIds.BaseEventType)
    for name, fields, meaning in EVENT_TYPES:
        etype = await base.add_object_type(node_id(ns, name), ua.QualifiedName(name, ns))
        await etype.write_attribute(ua.AttributeIds.Description, ua.DataValue(ua.Variant(_text(meaning))))
        for fname, ftype, array, unit, desc in fields:
            value = ua.Variant([] if array else INITIAL[ftype], VARIANT[ftype])
            text = desc + (f" (unit: {unit})" if unit else "")
            prop = await add_variable(etype, node_id(ns, name, fname), fname, value, DATATYPE[ftype], description=text,
                                      is_property=True, value_rank=1 if array else -1)
            await prop.set_modelling_rule(True)   # Mandatory: every event of the type carries it
        nodes.event_types[name] = etype
        await nodes.winder.add_reference(etype.nodeid, ua.ObjectIds.GeneratesEvent, forward=True, bidirectional=False)


async def build(server: Server, handler: Handler | None = None, *, checker: Checker | None = None,
                ranges: dict[str, tuple[float, float]] | None = None) -> WinderNodes:
    """Add the winder model to ``server``; ``handler`` answers the methods (None: the model only,
    for the NodeSet export: a call then answers BadNotImplemented) once ``checker`` (None: no
    check) has passed their arguments; ``ranges``: the analog values' EURange by path
    (:func:`~fogwind.opcua.model.analog_ranges`)."""
    ns = await server.register_namespace(NAMESPACE_URI)
    winder, variables, range_nodes, folder = await add_objects(server, ns, ROOT, "fiber-optic-gyroscope coil winder",
                                                               VARIABLES, ranges)
    nodes = WinderNodes(ns, winder, variables, ranges=range_nodes)
    await variables["Identification/ModelVersion"].write_value(MODEL_VERSION)   # the file says which model it is
    await _add_methods(await folder("Commands"), ns, handler, checker, nodes)
    await winder.set_event_notifier([ua.EventNotifier.SubscribeToEvents])
    await server.nodes.server.add_reference(winder.nodeid, ua.ObjectIds.HasNotifier, forward=True, bidirectional=True)
    await _add_event_types(server, ns, nodes)
    await add_namespace_metadata(server, ns)
    return nodes


def _callback(method: Method, handler: Handler | None, checker: Checker | None) -> Callable[..., Any]:
    async def call(parent: Any, *inputs: ua.Variant) -> Any:
        refusal = checker(method, list(inputs)) if checker is not None else None
        if refusal is not None:
            return refusal
        if handler is None:
            return ua.StatusCode(ua.StatusCodes.BadNotImplemented)
        values = await handler(method, [v.Value for v in inputs])
        return [ua.Variant(v, VARIANT[t]) for v, (_, t, _) in zip(values, METHOD_OUTPUTS)]

    return call

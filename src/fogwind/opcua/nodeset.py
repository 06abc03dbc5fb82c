"""The information model as a NodeSet2 XML file (asyncua's XmlExporter), shipped in ``data/``.

An integrator imports :data:`SHIPPED` into the PLC's OPC UA server (TwinCAT, CODESYS, S7-1500
and B&R tools all import NodeSet2). The file carries the values (the methods' argument lists,
the analog values' units and ranges of the shipped machine file), a ``<Models>`` element naming
the model's URI, version and publication date and the OPC UA base model it requires, and the
namespace's NamespaceMetadata. ``tests/opcua/test_model.py`` fails when the shipped file
differs from what :func:`export` writes from the model; regenerate it with
``.venv/bin/python -m fogwind.opcua.nodeset``.
"""

from __future__ import annotations

import asyncio
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from fogwind.opcua.model import MODEL_VERSION, NAMESPACE_URI, PUBLICATION_DATE

SHIPPED = Path(__file__).parent / "data" / "fogwind-winder.NodeSet2.xml"
UA_NAMESPACE = "http://opcfoundation.org/UA/"
NODESET_XMLNS = "http://opcfoundation.org/UA/2011/03/UANodeSet.xsd"


def shipped_ranges() -> dict[str, tuple[float, float]]:
    """The analog values' EURange for the shipped machine file and the default unit model."""
    from fogwind.machine.params import load_machine_params
    from fogwind.opcua.model import analog_ranges
    from fogwind.tension.unit_model import load_unit_model

    plant = load_unit_model().plant
    return analog_ranges(load_machine_params(), (plant.travel_min, plant.travel_max))


async def base_model(server) -> tuple[str, str]:
    """(version, publication date) of the OPC UA base model the server runs (its NamespaceMetadata)."""
    from asyncua import ua

    version = await server.get_node(ua.ObjectIds.OPCUANamespaceMetadata_NamespaceVersion).read_value()
    date = await server.get_node(ua.ObjectIds.OPCUANamespaceMetadata_NamespacePublicationDate).read_value()
    return str(version), date.strftime("%Y-%m-%dT%H:%M:%SZ")


def add_models(root: ET.Element, required: tuple[str, str]) -> None:
    """Insert the ``<Models>`` element (after ``NamespaceUris``, as UANodeSet.xsd orders them)."""
    models = ET.Element("Models")
    model = ET.SubElement(models, "Model", {"ModelUri": NAMESPACE_URI, "Version": MODEL_VERSION,
                                            "PublicationDate": PUBLICATION_DATE})
    ET.SubElement(model, "RequiredModel", {"ModelUri": UA_NAMESPACE, "Version": required[0],
                                           "PublicationDate": required[1]})
    position = next(i for i, child in enumerate(root) if child.tag == "NamespaceUris") + 1
    root.insert(position, models)


#: an ExtensionObject's TypeId in XML is its DefaultXml encoding (Part 6, 5.3.1.16), not the data
#: type asyncua writes: Argument, Range, EUInformation
XML_ENCODINGS = {"i=296": "i=297", "i=884": "i=885", "i=887": "i=888"}
#: data types that are Strings on the wire (Part 3: NumericRange is a String)
STRING_TYPES = ("String", "NumericRange")
UAX = "uax:"   # asyncua names the elements with the prefix


def fix_values(root: ET.Element) -> None:
    """Make asyncua's values what Part 6 says: ExtensionObject TypeIds by their XML encoding,
    DateTimes as xsd:dateTime (``2026-12-25T00:00:00Z``)."""
    from datetime import datetime

    for ident in root.iter(f"{UAX}TypeId"):
        node = ident.find(f"{UAX}Identifier")
        if node is not None and node.text in XML_ENCODINGS:
            node.text = XML_ENCODINGS[node.text]
    for stamp in root.iter(f"{UAX}DateTime"):
        stamp.text = datetime.fromisoformat(stamp.text).strftime("%Y-%m-%dT%H:%M:%SZ")
    for variable in root:   # asyncua lists an enum's or a String subtype's values as ExtensionObjects
        for listed in variable.iter(f"{UAX}ListOfExtensionObject"):
            kinds = {child.tag for child in listed}
            if kinds and kinds != {f"{UAX}ExtensionObject"}:
                listed.tag = f"{UAX}ListOf" + kinds.pop()[len(UAX):]
            elif not kinds and variable.get("DataType") in STRING_TYPES:
                listed.tag = f"{UAX}ListOfString"


async def _export(path: Path) -> None:
    from asyncua import Server
    from asyncua.common.xmlexporter import XmlExporter

    from fogwind.opcua.address_space import build

    server = Server()
    await server.init()
    nodes = await build(server, ranges=shipped_ranges())
    exporter = XmlExporter(server, export_values=True)
    ours = [server.get_node(n) for n in await _nodes_of(server, nodes.ns)]
    await exporter.build_etree(ours)
    add_models(exporter.etree.getroot(), await base_model(server))
    fix_values(exporter.etree.getroot())
    await exporter.write_xml(str(path))


async def _nodes_of(server, ns: int) -> list:
    """The node ids of namespace ``ns``, sorted (the file's order does not depend on the build's)."""
    ids = [nid for nid in server.iserver.aspace.keys() if nid.NamespaceIndex == ns]
    return sorted(ids, key=lambda nid: str(nid.Identifier))


def export(path: Path) -> Path:
    """Write the model's NodeSet2 XML to ``path`` (no server is started)."""
    import logging

    logging.getLogger("asyncua.common.xmlexporter").setLevel(logging.ERROR)   # "values are limited": checked here
    asyncio.run(_export(path))
    return path


def exported_text() -> str:
    """The NodeSet2 XML the model exports now."""
    with tempfile.TemporaryDirectory() as tmp:
        return export(Path(tmp) / "model.xml").read_text(encoding="utf-8")


if __name__ == "__main__":
    SHIPPED.parent.mkdir(exist_ok=True)
    export(SHIPPED)
    print(SHIPPED)

"""The information model as a NodeSet2 XML file (asyncua's XmlExporter), shipped in ``data/``.

An integrator imports :data:`SHIPPED` into the PLC's OPC UA server (TwinCAT, CODESYS, S7-1500
and B&R tools all import NodeSet2). ``tests/opcua/test_model.py`` fails when the shipped file
differs from what :func:`export` writes from the model; regenerate it with
``.venv/bin/python -m fogwind.opcua.nodeset``.
"""

from __future__ import annotations

import asyncio
import tempfile
from pathlib import Path

SHIPPED = Path(__file__).parent / "data" / "fogwind-winder.NodeSet2.xml"


async def _export(path: Path) -> None:
    from asyncua import Server

    from fogwind.opcua.address_space import build

    server = Server()
    await server.init()
    nodes = await build(server)
    await server.export_xml_by_ns(str(path), [nodes.ns])


def export(path: Path) -> Path:
    """Write the model's NodeSet2 XML to ``path`` (no server is started)."""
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

"""``opcua://HOST:PORT`` addresses (the ``--backend`` option) and the OPC UA endpoint they name."""

from __future__ import annotations

from dataclasses import dataclass
from urllib.parse import urlsplit

from fogwind.errors import InputError

SCHEME = "opcua://"
PATH = "/fogwind/"


@dataclass(frozen=True)
class Endpoint:
    """A controller's address; ``user``: the user name of a secured link (``opcua://USER@HOST:PORT``)."""

    host: str
    port: int
    user: str | None = None

    @property
    def url(self) -> str:
        """The OPC UA endpoint URL (``opc.tcp://HOST:PORT/fogwind/``)."""
        return f"opc.tcp://{self.host}:{self.port}{PATH}"

    def __str__(self) -> str:
        return f"{SCHEME}{self.user + '@' if self.user else ''}{self.host}:{self.port}"


def is_opcua(backend: str | None) -> bool:
    """True for a ``--backend`` value naming an OPC UA controller."""
    return bool(backend) and backend.startswith(SCHEME)


def parse_endpoint(text: str, option: str = "--backend") -> Endpoint:
    """``opcua://[USER@]HOST:PORT`` -> Endpoint; anything else is an InputError naming ``option``."""
    if not is_opcua(text):
        raise InputError(f"{option} {text!r}: expected opcua://HOST:PORT")
    try:
        parts = urlsplit(text)
        port = parts.port
    except ValueError as exc:
        raise InputError(f"{option} {text!r}: {exc}") from None
    if not parts.hostname or port is None or parts.path not in ("", "/") or parts.query or parts.password:
        raise InputError(f"{option} {text!r}: expected opcua://HOST:PORT or opcua://USER@HOST:PORT (no password: "
                         "it goes in FOGWIND_OPCUA_PASSWORD)")
    return Endpoint(parts.hostname, port, parts.username or None)

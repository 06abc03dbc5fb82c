"""``opcua://[USER@]HOST:PORT[/PATH]`` addresses (the ``--backend`` option) and the OPC UA endpoint they
name: ``opc.tcp://HOST:PORT/PATH`` (the path :data:`PATH` when none is given)."""

from __future__ import annotations

from dataclasses import dataclass
from urllib.parse import urlsplit

from fogwind.errors import InputError

SCHEME = "opcua://"
PATH = "/fogwind/"


@dataclass(frozen=True)
class Endpoint:
    """A controller's address; ``user``: the user name of a secured link (``opcua://USER@HOST:PORT``);
    ``path``: the endpoint's path (``/fogwind/``, with its slashes)."""

    host: str
    port: int
    user: str | None = None
    path: str = PATH

    @property
    def url(self) -> str:
        """The OPC UA endpoint URL (``opc.tcp://HOST:PORT/fogwind/``)."""
        return f"opc.tcp://{self.host}:{self.port}{self.path}"

    def __str__(self) -> str:
        tail = "" if self.path == PATH else self.path
        return f"{SCHEME}{self.user + '@' if self.user else ''}{self.host}:{self.port}{tail}"


def normal_path(path: str) -> str:
    """An endpoint path as served: ``/`` or empty -> :data:`PATH`; otherwise with a leading and a
    trailing slash (``fogwind`` and ``/fogwind`` name ``/fogwind/``)."""
    path = path.strip("/")
    return f"/{path}/" if path else PATH


def same_path(a: str, b: str) -> bool:
    """Two endpoint paths naming the same endpoint (slashes at either end do not count)."""
    return a.strip("/") == b.strip("/")


def is_opcua(backend: str | None) -> bool:
    """True for a ``--backend`` value naming an OPC UA controller."""
    return bool(backend) and backend.startswith(SCHEME)


def parse_endpoint(text: str, option: str = "--backend") -> Endpoint:
    """``opcua://[USER@]HOST:PORT[/PATH]`` -> Endpoint; anything else is an InputError naming ``option``."""
    if not is_opcua(text):
        raise InputError(f"{option} {text!r}: expected opcua://HOST:PORT[/PATH]")
    try:
        parts = urlsplit(text)
        port = parts.port
    except ValueError as exc:
        raise InputError(f"{option} {text!r}: {exc}") from None
    if (not parts.hostname or port is None or parts.query or parts.fragment or parts.password
            or any(c.isspace() for c in parts.path)):
        raise InputError(f"{option} {text!r}: expected opcua://HOST:PORT[/PATH] or opcua://USER@HOST:PORT[/PATH] "
                         "(no password: it goes in FOGWIND_OPCUA_PASSWORD)")
    return Endpoint(parts.hostname, port, parts.username or None, normal_path(parts.path))

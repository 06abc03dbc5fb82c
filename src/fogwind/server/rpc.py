"""JSON-RPC 2.0 framing: parse a request (or a batch), check it, call the method, answer.

Nothing in a request is ever evaluated: the text is parsed as JSON (``NaN`` and
``Infinity`` refused), the method is looked up in a fixed table (:mod:`.methods`), and the
params are validated by the method's pydantic model (named params only, no extra keys,
strict types). Every problem is a JSON-RPC error whose message names the field; the
server answers every request and never dies of one.

Error codes (``error.code``; ``error.data`` carries ``field`` and details):

======  ====================  ===========================================================
code    name                  meaning
======  ====================  ===========================================================
-32700  parse_error           not JSON (or nested too deeply)
-32600  invalid_request       not a JSON-RPC 2.0 request object (field named)
-32601  method_not_found      no such method
-32602  invalid_params        a param is missing, unknown, of the wrong type or out of range
-32603  internal_error        a bug (logged by the server); the request did nothing more
-32001  unauthorized          no valid token: no role (``auth.login``)
-32002  forbidden             the role may not call this method (``data.needs``)
-32010  refused               the machine refused the command (an interlock); nothing moved
-32011  wrong_state           not now (no job running, a job is running, not paused, ...)
-32012  program_errors        the program has errors (``data.errors``: file, line, col, message)
-32013  not_found             no such job or run
-32014  too_large             the request is over the size limit
-32015  fault                 a fault stopped the command; the machine is in its safe state
-32016  needs_websocket       subscriptions need the websocket
-32017  busy                  too many requests of this websocket in flight (``machine.estop`` never is)
======  ====================  ===========================================================
"""

from __future__ import annotations

import asyncio
import json
import logging
from dataclasses import dataclass, field
from typing import Any, Awaitable, Callable

from pydantic import BaseModel, ValidationError

log = logging.getLogger("fogwind.serve")
audit = logging.getLogger("fogwind.serve.audit")

CODES = {"parse_error": -32700, "invalid_request": -32600, "method_not_found": -32601, "invalid_params": -32602,
         "internal_error": -32603, "unauthorized": -32001, "forbidden": -32002, "refused": -32010,
         "wrong_state": -32011, "program_errors": -32012, "not_found": -32013, "too_large": -32014,
         "fault": -32015, "needs_websocket": -32016, "busy": -32017}
MAX_REQUEST_BYTES = 2 << 20     # a program of up to 1 MiB fits, with its JSON escaping
MAX_BATCH = 50


class RpcError(Exception):
    """A JSON-RPC error: ``code`` is a name of :data:`CODES`."""

    def __init__(self, code: str, message: str, data: dict | None = None):
        self.code, self.message, self.data = code, message, data or {}
        super().__init__(message)

    def to_json(self) -> dict:
        out = {"code": CODES[self.code], "message": self.message}
        if self.data:
            out["data"] = self.data
        return out


@dataclass
class Method:
    """One API method: the role it needs (None: anyone), its params model, its handler."""

    name: str
    role: str | None
    params: type[BaseModel]
    handler: Callable[..., Awaitable[Any]]
    doc: str = ""
    motion: bool = False          # moves the machine or changes a run: refusals are audited
    websocket_only: bool = False


@dataclass(eq=False)
class Connection:
    """Who is calling: their role and token, and (on a websocket) how to send them notifications."""

    role: str | None = None
    token: str | None = None
    peer: str = "?"
    transport: str = "http"
    send: Callable[[str], Awaitable[None]] | None = None
    subscriptions: dict = field(default_factory=dict)


def _no_constants(name: str) -> None:
    raise ValueError(f"{name} is not a JSON number")


def _loads(text: str | bytes) -> Any:
    return json.loads(text, parse_constant=_no_constants)


def error_response(req_id: Any, exc: RpcError) -> dict:
    """The JSON-RPC error response to request ``req_id`` for ``exc``."""
    return {"jsonrpc": "2.0", "id": req_id, "error": exc.to_json()}


def field_errors(exc: ValidationError, prefix: str = "params") -> RpcError:
    """A pydantic validation error as invalid_params, naming each field (``params.tension_g: ...``)."""
    errors = [{"field": ".".join([prefix, *(str(p) for p in e["loc"])]), "message": e["msg"]} for e in exc.errors()]
    first = errors[0]
    more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
    return RpcError("invalid_params", f"{first['field']}: {first['message']}{more}",
                    {"field": first["field"], "errors": errors})


def parse(raw: str | bytes) -> tuple[Any, dict | None]:
    """``(message, None)``, or ``(None, the error response)`` when ``raw`` is over the size limit
    or not JSON (nested too deeply for the parser included)."""
    if len(raw) > MAX_REQUEST_BYTES:
        return None, error_response(None, RpcError("too_large", f"request of {len(raw)} bytes is over the "
                                                                f"{MAX_REQUEST_BYTES}-byte limit",
                                                   {"field": "request", "limit_bytes": MAX_REQUEST_BYTES}))
    try:
        return _loads(raw), None
    except UnicodeDecodeError:
        return None, error_response(None, RpcError("parse_error", "parse error: the request is not UTF-8 text",
                                                   {"field": "request"}))
    except RecursionError:
        return None, error_response(None, RpcError("parse_error", "parse error: the request is nested too deeply",
                                                   {"field": "request"}))
    except ValueError as exc:
        where = f" at line {exc.lineno} column {exc.colno}" if isinstance(exc, json.JSONDecodeError) else ""
        text = exc.msg if isinstance(exc, json.JSONDecodeError) else str(exc)
        return None, error_response(None, RpcError("parse_error", f"parse error: {text}{where}", {"field": "request"}))


def calls(msg: Any, name: str) -> bool:
    """The parsed message ``msg`` (a request or a batch) calls method ``name``."""
    items = msg if isinstance(msg, list) else [msg]
    return any(isinstance(m, dict) and m.get("method") == name for m in items)


def busy_response(msg: Any, limit: int) -> dict:
    """The error for a message that came while ``limit`` requests of its connection were being answered."""
    req_id = msg.get("id") if isinstance(msg, dict) and isinstance(msg.get("id"), (str, int)) else None
    return error_response(req_id, RpcError("busy", f"request: {limit} requests of this connection are being "
                                                   "answered; send it again when one has been",
                                           {"field": "request", "limit": limit}))


async def handle(raw: str | bytes, conn: Connection, methods: dict[str, Method], context: Any) -> Any:
    """The response to one message: a dict, a list (batch), or None (only notifications)."""
    msg, error = parse(raw)
    if error is not None:
        return error
    return await answer(msg, conn, methods, context)


async def answer(msg: Any, conn: Connection, methods: dict[str, Method], context: Any) -> Any:
    """The response to one parsed message (:func:`parse`): a dict, a list (batch), or None.
    A batch's requests are answered concurrently (an emergency stop in it waits for none of
    the others), their responses in the batch's order."""
    if isinstance(msg, list):
        if not msg:
            return error_response(None, RpcError("invalid_request", "request: an empty batch", {"field": "request"}))
        if len(msg) > MAX_BATCH:
            return error_response(None, RpcError("too_large", f"request: a batch of {len(msg)} is over {MAX_BATCH}",
                                                 {"field": "request", "limit": MAX_BATCH}))
        out = [r for r in await asyncio.gather(*(handle_one(m, conn, methods, context) for m in msg))
               if r is not None]
        return out or None
    return await handle_one(msg, conn, methods, context)


async def handle_one(msg: Any, conn: Connection, methods: dict[str, Method], context: Any) -> dict | None:
    """Answer one JSON-RPC message ``msg`` from ``conn`` (None for a notification)."""
    if not isinstance(msg, dict):
        return error_response(None, RpcError("invalid_request", "request: must be a JSON object",
                                             {"field": "request"}))
    req_id = msg.get("id")
    if "id" in msg and not (req_id is None or isinstance(req_id, (str, int)) and not isinstance(req_id, bool)):
        return error_response(None, RpcError("invalid_request", "id: must be a string, an integer or null",
                                             {"field": "id"}))
    notification = "id" not in msg
    try:
        if msg.get("jsonrpc") != "2.0":
            raise RpcError("invalid_request", 'jsonrpc: must be "2.0"', {"field": "jsonrpc"})
        name = msg.get("method")
        if not isinstance(name, str):
            raise RpcError("invalid_request", "method: must be a string", {"field": "method"})
        unknown = sorted(set(msg) - {"jsonrpc", "method", "params", "id"})
        if unknown:
            raise RpcError("invalid_request", f"{unknown[0]}: not a member of a JSON-RPC request",
                           {"field": unknown[0]})
        method = methods.get(name)
        if method is None:
            raise RpcError("method_not_found", f"method: no method {name!r} (server.info lists them)",
                           {"field": "method"})
        params = msg.get("params", {})
        if not isinstance(params, dict):
            raise RpcError("invalid_params", "params: must be an object of named params", {"field": "params"})
        from fogwind.server.auth import allows

        if not allows(conn.role, method.role):
            if method.motion or method.role in ("operator", "engineer"):
                audit.warning("refused %s from %s: role %s, needs %s", name, conn.peer, conn.role, method.role)
            if conn.role is None:
                raise RpcError("unauthorized", f"{name}: no valid token, so no role; log in with the link "
                                               "`fogwind serve` printed (or auth.login)", {"needs": method.role})
            raise RpcError("forbidden", f"{name}: needs the {method.role} role (this token is {conn.role})",
                           {"needs": method.role, "role": conn.role})
        if method.websocket_only and conn.send is None:
            raise RpcError("needs_websocket", f"{name}: needs the websocket (/websocket), not HTTP POST")
        try:
            p = method.params.model_validate(params)
        except ValidationError as exc:
            raise field_errors(exc) from None
        if method.motion:
            audit.info("%s from %s (%s): %s", name, conn.peer, conn.role, audit_params(p))
        result = await method.handler(context, conn, p)
    except RpcError as exc:
        if method_is_motion(methods, msg) and exc.code in ("refused", "wrong_state", "fault", "forbidden"):
            audit.warning("%s from %s refused: %s", msg.get("method"), conn.peer, exc.message)
        return None if notification else error_response(req_id, exc)
    except Exception:  # noqa: BLE001 - the server never dies of a request
        log.error("internal error in %s:", msg.get("method"), exc_info=True)
        exc = RpcError("internal_error", f"{msg.get('method')}: internal error (logged by the server)")
        return None if notification else error_response(req_id, exc)
    return None if notification else {"jsonrpc": "2.0", "id": req_id, "result": result}


AUDIT_TEXT_CHARS = 120   # a longer string param (a program's text) is logged as its size and first line


def audit_params(p: BaseModel) -> str:
    """A method's params for the audit log, on one short line: long texts as their size and first line."""
    out = {}
    for k, v in p.model_dump().items():
        if isinstance(v, str) and (len(v) > AUDIT_TEXT_CHARS or "\n" in v):
            first = v.split("\n", 1)[0][:60]
            v = f"<{len(v)} chars, {v.count(chr(10)) + 1} lines: {first!r}...>"
        out[k] = v
    return json.dumps(out, separators=(",", ":"), default=str)


def method_is_motion(methods: dict[str, Method], msg: dict) -> bool:
    """The message calls a method that moves the machine."""
    m = methods.get(msg.get("method")) if isinstance(msg.get("method"), str) else None
    return bool(m and m.motion)

"""The HTTP side of ``fogwind serve`` (aiohttp): the console, the API, the run files.

Routes:

- ``GET /``: the console (``static/index.html``); ``/?token=LOGIN`` exchanges a one-time
  login token for a session cookie and redirects to ``/``;
- ``GET /static/...``: the console's files (Chart.js vendored: no network needed);
- ``GET /websocket``: JSON-RPC 2.0 over a websocket (notifications: ``status.update``);
  the Origin must be this server's own (or ``--allow-origin``);
- ``POST /jsonrpc``: the same methods over HTTP (``Content-Type: application/json``);
- ``GET /runs/RUN/FILE``: a run folder's report and pictures (viewer role).

The token comes from the ``Authorization: Bearer TOKEN`` header or the session cookie;
on a websocket ``auth.login`` can also give one.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import os
import signal
import sys
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from aiohttp import WSCloseCode, WSMsgType, web

from fogwind.errors import InputError
from fogwind.server import rpc
from fogwind.outputs import write_text
from fogwind.server.auth import COOKIE, SERVER_FILE, Tokens, allows, origin_allowed
from fogwind.server.broadcast import Broadcaster
from fogwind.server.machine import MachineService, twin_block_s
from fogwind.server.served_machine import open_machine
from fogwind.server.methods import METHODS

log = logging.getLogger("fogwind.serve")
RUN_FILES = {".html": "text/html", ".png": "image/png", ".json": "application/json", ".svg": "image/svg+xml"}
WS_MAX_MSG = 8 << 20   # larger than the request limit, so an oversized request gets its JSON-RPC error
WS_IN_FLIGHT = 8       # requests of one websocket answered at once (machine.estop is never refused for it)


@dataclass
class ServerConfig:
    """What ``fogwind serve`` was asked for."""

    state_dir: Path
    host: str = "127.0.0.1"
    port: int = 8765
    speed: str = "1"
    seed: int = 0
    login_role: str = "operator"
    allow_origins: tuple[str, ...] = ()
    programs: list[Path] = field(default_factory=list)
    mes: Any = None                 # the MES view over OPC UA (fogwind.opcua.mes.MesConfig), or None
    backend: str | None = None      # the machine: None, the twin; opcua://HOST:PORT[/PATH], a controller
    opcua_security: Path | None = None   # the controller's security folder (fogwind opcua-setup), or None
    coil_db: Any = None             # the coil database every job's run is recorded in (fogwind.coildb.location.DbTarget)


def refuse_bad_options(speed: str, login_role: str, port: int, backend: str, programs: list[Path]) -> None:
    """``fogwind serve``'s options checked before anything starts: one InputError naming the option."""
    from fogwind.server.auth import ROLES
    from fogwind.server.machine import SPEEDS

    if speed not in SPEEDS:
        raise InputError(f"--speed {speed!r}: choose 1, 10, 100 or max")
    if login_role not in ROLES:
        raise InputError(f"--login-role {login_role!r}: choose one of {', '.join(ROLES)}")
    if not 0 <= port <= 65535:
        raise InputError(f"--port {port}: must lie in 0..65535")
    if backend != "twin":
        from fogwind.opcua.endpoint import parse_endpoint

        parse_endpoint(backend)   # a malformed address: one line naming --backend
    for p in programs:
        if not p.is_file():
            raise InputError(f"{p}: file not found")


class Context:
    """What every handler reaches: the machine service, the tokens, the broadcaster."""

    def __init__(self, config: ServerConfig):
        self.config = config
        self.tokens = Tokens(config.state_dir)
        self.broadcaster: Broadcaster | None = None
        machine = open_machine(config.backend, config.seed, twin_block_s(config.speed), config.opcua_security)
        self.service = MachineService(config.state_dir, config.speed, machine,
                                      notify=lambda: self.broadcaster and self.broadcaster.changed())
        if config.coil_db is not None:
            from fogwind.coildb.recording import CoilRecorder

            self.service.coil_recorder = CoilRecorder(config.coil_db, warn=logging.getLogger("fogwind.serve").warning)
        self.broadcaster = Broadcaster(self.service)
        self.base_url = ""
        self.connections: set[rpc.Connection] = set()

    def login_url(self, token: str) -> str:
        """The console's address with ``token`` to log in with."""
        return f"{self.base_url}/?token={token}"


def _token_of(request: web.Request) -> str | None:
    auth = request.headers.get("Authorization", "")
    if auth.startswith("Bearer "):
        return auth[7:].strip() or None
    return request.cookies.get(COOKIE)


def _peer(request: web.Request) -> str:
    return request.remote or "?"


def _static_text(name: str) -> bytes:
    return resources.files("fogwind.server").joinpath("static", name).read_bytes()


async def index(request: web.Request) -> web.StreamResponse:
    """``GET /``: the console page (a ``?token=`` logs in and sets the session cookie)."""
    ctx: Context = request.app["ctx"]
    token = request.query.get("token")
    if token:
        got = ctx.tokens.login(token)
        if got is None:
            return web.Response(status=403, content_type="text/html",
                                text="<p>This login link is not valid (it is good once). Ask the person running "
                                     "<code>fogwind serve</code> for a new one (auth.issue).</p>")
        session, _ = got
        resp = web.HTTPFound("/")
        resp.set_cookie(COOKIE, session, httponly=True, samesite="Strict", max_age=30 * 86400)
        raise resp
    return web.Response(body=_static_text("index.html"), content_type="text/html",
                        headers={"Cache-Control": "no-store"})


async def jsonrpc_post(request: web.Request) -> web.Response:
    """``POST /rpc``: one JSON-RPC request or a batch."""
    ctx: Context = request.app["ctx"]
    if not origin_allowed(request.headers.get("Origin"), request.host, ctx.config.allow_origins):
        return web.json_response(rpc.error_response(None, rpc.RpcError("forbidden", "Origin: not this server's")),
                                 status=403)
    if request.content_type != "application/json":
        err = rpc.RpcError("invalid_request", "Content-Type: must be application/json", {"field": "Content-Type"})
        return web.json_response(rpc.error_response(None, err), status=415)
    chunks, size = [], 0
    async for chunk in request.content.iter_chunked(1 << 16):
        chunks.append(chunk)
        size += len(chunk)
        if size > rpc.MAX_REQUEST_BYTES:
            break
    body = b"".join(chunks)
    if size > rpc.MAX_REQUEST_BYTES:
        err = rpc.RpcError("too_large", f"request: over the {rpc.MAX_REQUEST_BYTES}-byte limit",
                           {"field": "request", "limit_bytes": rpc.MAX_REQUEST_BYTES})
        return web.json_response(rpc.error_response(None, err), status=413)
    token = _token_of(request)
    conn = rpc.Connection(role=ctx.tokens.role_of(token), token=token, peer=_peer(request), transport="http")
    out = await rpc.handle(body, conn, METHODS, ctx)
    if out is None:
        return web.Response(status=204)
    return web.json_response(out, dumps=_dumps)


class _RpcWebSocket(web.WebSocketResponse):
    """The server's websocket: a frame over :data:`WS_MAX_MSG` gets the JSON-RPC ``too_large``
    error before the connection closes (aiohttp closes it with 1009 on reading such a frame)."""

    async def close(self, *, code: int = WSCloseCode.OK, message: bytes = b"", drain: bool = True) -> bool:
        if code == WSCloseCode.MESSAGE_TOO_BIG and not self.closed:
            err = rpc.RpcError("too_large", f"request: a websocket frame over the {WS_MAX_MSG}-byte limit; "
                                            "the connection closes", {"field": "request", "limit_bytes": WS_MAX_MSG})
            with contextlib.suppress(ConnectionError, RuntimeError):
                await self.send_str(_dumps(rpc.error_response(None, err)))
            message = message or b"request over the size limit"
        return await super().close(code=code, message=message, drain=drain)


async def websocket(request: web.Request) -> web.StreamResponse:
    """``GET /ws``: the JSON-RPC websocket (requests, subscriptions).

    The connection reads its next message while its requests are answered: each request is a
    task of its own (at most :data:`WS_IN_FLIGHT` at once; one more gets ``busy``), its
    response sent when it is ready (matched by its id). ``machine.estop`` is answered as it is
    read, before the next message, and is never refused for being one too many."""
    ctx: Context = request.app["ctx"]
    origin = request.headers.get("Origin")
    if not origin_allowed(origin, request.host, ctx.config.allow_origins):
        log.warning("websocket from %s refused: Origin %r is not this server's", _peer(request), origin)
        return web.Response(status=403, text=f"Origin {origin!r} is not this server's\n")
    ws = _RpcWebSocket(max_msg_size=WS_MAX_MSG, heartbeat=20.0, compress=False)   # loopback or LAN: no deflate
    await ws.prepare(request)
    token = _token_of(request)

    async def send(text: str) -> None:
        await ws.send_str(text)

    async def reply(message: Any) -> None:
        out = await rpc.answer(message, conn, METHODS, ctx)
        if out is not None and not ws.closed:
            with contextlib.suppress(ConnectionError, RuntimeError):
                await ws.send_str(_dumps(out))

    conn = rpc.Connection(role=ctx.tokens.role_of(token), token=token, peer=_peer(request), transport="websocket",
                          send=send)
    ctx.connections.add(conn)
    in_flight: set[asyncio.Task] = set()
    try:
        async for msg in ws:
            if msg.type not in (WSMsgType.TEXT, WSMsgType.BINARY):
                break
            message, error = rpc.parse(msg.data)
            if error is not None:
                await ws.send_str(_dumps(error))
            elif rpc.calls(message, "machine.estop") and isinstance(message, dict):
                await reply(message)   # at once, whatever else this connection has in flight
            elif len(in_flight) >= WS_IN_FLIGHT and not rpc.calls(message, "machine.estop"):
                await ws.send_str(_dumps(rpc.busy_response(message, WS_IN_FLIGHT)))
            else:   # (a batch with an emergency stop in it, too: its requests are answered concurrently)
                task = asyncio.ensure_future(reply(message))
                in_flight.add(task)
                task.add_done_callback(in_flight.discard)
    except (ConnectionError, asyncio.CancelledError):
        pass
    finally:
        for task in list(in_flight):
            task.cancel()
        ctx.broadcaster.drop(conn)
        ctx.connections.discard(conn)
    return ws


async def run_file(request: web.Request) -> web.StreamResponse:
    """``GET /runs/{run}/{file}``: a file of a run folder (a report, the summary)."""
    ctx: Context = request.app["ctx"]
    if not allows(ctx.tokens.role_of(_token_of(request)), "viewer"):
        return web.Response(status=401, text="log in first (the link `fogwind serve` printed)\n")
    run, name = request.match_info["run"], request.match_info["file"]
    runs = ctx.service.runs_dir.resolve()
    path = (runs / run / name).resolve()
    if path.parent.parent != runs or path.suffix not in RUN_FILES or not path.is_file():
        return web.Response(status=404, text="no such run file\n")
    return web.FileResponse(path, headers={"Content-Type": RUN_FILES[path.suffix], "Cache-Control": "no-store"})


def _dumps(obj: Any) -> str:
    return json.dumps(obj, separators=(",", ":"), allow_nan=False, default=_default)


def _default(obj: Any):
    import numpy as np

    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"{type(obj).__name__} is not JSON")


def make_app(ctx: Context) -> web.Application:
    """The aiohttp application of the machine server on ``ctx``."""
    app = web.Application()
    app["ctx"] = ctx
    static = resources.files("fogwind.server").joinpath("static")
    app.router.add_get("/", index)
    app.router.add_post("/jsonrpc", jsonrpc_post)
    app.router.add_get("/websocket", websocket)
    app.router.add_get("/runs/{run}/{file}", run_file)
    app.router.add_static("/static/", Path(str(static)), show_index=False)
    return app


def listen_warning(host: str) -> str | None:
    """The warning for an address other than this machine's own loopback (None for 127.0.0.1)."""
    if host in ("127.0.0.1", "localhost", "::1"):
        return None
    return (f"warning: listening on {host}, not only on this machine: anyone who can reach it and has a token "
            "can drive the machine, and the traffic is not encrypted")


def _say(text: str) -> None:
    print(f"fogwind serve: {text}", flush=True)


async def serve(config: ServerConfig) -> int:
    """Run the server until SIGINT or SIGTERM; then stop cleanly. Returns the exit code."""
    from fogwind.server.runs import finish_completed

    config.state_dir.mkdir(parents=True, exist_ok=True)
    ctx = Context(config)
    loop = asyncio.get_running_loop()
    ctx.broadcaster.bind(loop)
    for name in finish_completed(ctx.service.runs_dir):
        _say(f"run {name} had completed before the server stopped; wrote its summary and report")
    await loop.run_in_executor(None, ctx.service.start)
    runner = web.AppRunner(make_app(ctx), handle_signals=False, access_log=None)
    await runner.setup()
    site = web.TCPSite(runner, config.host, config.port)
    await site.start()
    port = site._server.sockets[0].getsockname()[1]   # the port really bound (--port 0: a free one)
    shown = f"[{config.host}]" if ":" in config.host else config.host
    ctx.base_url = f"http://{shown}:{port}"
    warning = listen_warning(config.host)
    if warning:
        _say(warning)
    if ctx.service.machine.paced_here:
        speed = "as fast as it runs" if config.speed == "max" else f"at {config.speed}x real time"
        _say(f"machine twin {speed}; state in {config.state_dir} (runs in {ctx.service.runs_dir})")
    else:
        _say(f"machine: {ctx.service.machine_name} (in its own time); state in {config.state_dir} "
             f"(runs in {ctx.service.runs_dir})")
    for path in config.programs:
        job = ctx.service.upload(path.name, path.read_text(encoding="utf-8"))
        _say(f"job {job.id}: {path.name} uploaded (check it, then start it, in the console)")
    for row in ctx.service.resumable:
        where = (f"resume it from checkpoint {row['checkpoint']!r} (t = {row['t_s']:.1f} s) in the console, or "
                 f"runs.resume {{\"run\": \"{row['id']}\"}}" if row["checkpoint"] else f"it cannot resume: {row['problem']}")
        _say(f"run {row['id']} was cut short (the server was killed): {where}")
    mes = None
    if config.mes is not None:
        from fogwind.opcua.mes import MesServer

        mes = MesServer(ctx.service.snapshot, config.host, config.mes, ctx.service.set_next_order)
        try:
            await mes.start()
        except OSError as exc:
            await runner.cleanup()
            raise InputError(f"--opcua {config.mes.port}: cannot listen ({exc.strerror or exc})") from None
        _say(f"MES view (OPC UA, {config.mes.mode}): {mes.url}")
    write_text(config.state_dir / SERVER_FILE, json.dumps({"url": ctx.base_url, "pid": os.getpid()}))
    token = ctx.tokens.issue_login(config.login_role)
    _say(f"console: {ctx.login_url(token)}  (one-time login link, role {config.login_role}; another: "
         f"fogwind serve --state {config.state_dir} --login-link ROLE)")
    _say("API: JSON-RPC 2.0 at /websocket and POST /jsonrpc; Ctrl-C stops")
    stop = asyncio.Event()
    got: list[str] = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, lambda name=sig.name: (got.append(name), stop.set()))
    await stop.wait()
    signalled = time.monotonic()
    _say(f"{got[0] if got else 'stop'}: stopping; a running job is aborted at its next safe point and its run "
         "folder closed")

    def step(text: str) -> None:
        _say(f"{text} ({time.monotonic() - signalled:.1f} s after the signal)")

    done = await loop.run_in_executor(None, lambda: ctx.service.shutdown(say=step))
    _say(f"{done}; the machine is in its safe state")
    for conn in list(ctx.connections):
        ctx.broadcaster.drop(conn)
    if mes is not None:
        await mes.stop()
    await runner.cleanup()
    (config.state_dir / SERVER_FILE).unlink(missing_ok=True)
    _say("stopped")
    sys.stdout.flush()
    return 0

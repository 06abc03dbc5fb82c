"""CLI: ``fogwind serve``: the machine server and its browser console."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from fogwind.coildb.location import SERVE_DB_HELP
from fogwind.errors import InputError


def serve(
    programs: Optional[list[Path]] = typer.Argument(None, help="Programs to upload as jobs at start."),
    host: str = typer.Option("127.0.0.1", "--host", help="Address to listen on (another than 127.0.0.1 warns)."),
    port: int = typer.Option(8765, "--port", help="Port (0: a free one; the login link says which)."),
    speed: str = typer.Option("1", "--speed", help="Machine time per wall time: 1, 10, 100 or max."),
    state: Path = typer.Option(Path("serve"), "--state", help="Folder for runs/, programs/ and sessions."),
    login_role: str = typer.Option("operator", "--login-role", help="Role of the printed login link: "
                                   "viewer, operator or engineer."),
    allow_origin: list[str] = typer.Option([], "--allow-origin", help="Another page origin allowed on the "
                                           "websocket (scheme://host:port)."),
    seed: int = typer.Option(0, "--seed", help="The twin's noise seed."),
    opcua: Optional[int] = typer.Option(None, "--opcua", help="Also serve an OPC UA view for factory systems "
                                        "(MES) on this port: machine state, current job, life counters; read-only "
                                        "unless --opcua-mes-write."),
    opcua_mes_write: Optional[Path] = typer.Option(None, "--opcua-mes-write", help="TOML file naming the MES "
                                                   "view's variables the MES may write (writable = [...]: the next "
                                                   "job's order); needs --opcua-mes-security."),
    opcua_mes_security: Optional[Path] = typer.Option(None, "--opcua-mes-security", help="Security folder of "
                                                      "fogwind opcua-setup for the MES view: Basic256Sha256 "
                                                      "SignAndEncrypt, its users only (no anonymous session)."),
    backend: str = typer.Option("twin", "--backend", help="The machine: twin, or a controller serving the "
                                "winder model at opcua://[USER@]HOST:PORT[/PATH] (the soft PLC: fogwind softplc)."),
    opcua_security: Optional[Path] = typer.Option(None, "--opcua-security", help="Security folder of fogwind "
                                                  "opcua-setup for a secured controller (password: "
                                                  "FOGWIND_OPCUA_PASSWORD)."),
    db: Optional[str] = typer.Option(None, "--db", help=SERVE_DB_HELP),
    login_link: Optional[str] = typer.Option(None, "--login-link", help="Start nothing: print a new one-time "
                                             "login link of this role (viewer, operator, engineer) for the "
                                             "server running on --state."),
):
    """Serve the machine: JSON-RPC API (/websocket, POST /jsonrpc) and the operator console (/).

    Prints a one-time login link; SIGINT or SIGTERM stops cleanly (the running job aborted
    at its next safe point, its run folder closed, the machine in its safe state). With
    --login-link ROLE it starts nothing: it prints a new one-time link for the server running
    on --state.
    """
    import asyncio
    import logging

    from fogwind.server.auth import issue_link

    if login_link is not None:
        typer.echo(f"console: {issue_link(state, login_link)}  (one-time login link, role {login_link}; an hour)")
        raise typer.Exit(0)

    from fogwind.server.app import refuse_bad_options

    refuse_bad_options(speed, login_role, port, backend, list(programs or []))
    from fogwind.opcua.mes import mes_config

    mes = mes_config(opcua, opcua_mes_write, opcua_mes_security)
    from fogwind.outputs import folder_target
    from fogwind.server.app import ServerConfig, serve as run

    from fogwind.coildb.location import resolve

    folder_target(state, "--state")
    coil_db = resolve(db, state=state)   # a bad --db: one line before the server starts
    logging.basicConfig(level=logging.INFO, format="fogwind serve: %(levelname)s %(name)s: %(message)s")
    logging.getLogger("aiohttp").setLevel(logging.WARNING)
    logging.getLogger("asyncua").setLevel(logging.ERROR)   # the MES view's library (fogwind serve --opcua)
    config = ServerConfig(state, host, port, speed, seed, login_role, tuple(allow_origin), list(programs or []),
                          mes, None if backend == "twin" else backend, opcua_security, coil_db)
    try:
        code = asyncio.run(run(config))
    except OSError as exc:
        raise InputError(f"--host {host} --port {port}: cannot listen ({exc.strerror or exc})") from None
    raise typer.Exit(code)


def register(app: typer.Typer) -> None:
    """Add ``fogwind serve`` to the root CLI."""
    app.command("serve")(serve)

"""CLI: ``fogwind softplc``: the winder's OPC UA model served on 127.0.0.1 with the twin behind it."""

from __future__ import annotations

import typer

from pathlib import Path
from typing import Optional

from fogwind.errors import InputError


def softplc(
    host: str = typer.Option("127.0.0.1", "--host", help="Address to listen on (loopback only)."),
    port: int = typer.Option(4840, "--port", help="TCP port of the OPC UA endpoint opc.tcp://HOST:PORT/PATH."),
    path: str = typer.Option("/fogwind/", "--path", help="Path of the endpoint (a host names it: "
                             "opcua://HOST:PORT/PATH)."),
    machine: Optional[Path] = typer.Option(None, "--machine", help="Machine parameter TOML the twin runs (served "
                                           "as MachineConfiguration; default: the shipped one)."),
    speed: str = typer.Option("1", "--speed", help="Machine time per wall time: 1, 10, 100 or max."),
    watchdog: float = typer.Option(2.0, "--watchdog", help="Heartbeat timeout, s: once a host writes "
                                   "Heartbeat/Counter, a pause longer than this brings the machine to its safe state."),
    seed: int = typer.Option(0, "--seed", help="The twin's noise seed."),
    security: Optional[Path] = typer.Option(None, "--security", help="Security folder of fogwind opcua-setup: "
                                            "Basic256Sha256 SignAndEncrypt only, its users by password, no "
                                            "anonymous session (default: no security)."),
):
    """Serve the winder's OPC UA information model with the digital twin behind it (a soft PLC).

    fogwind drives it with `fogwind wind PROGRAM --backend opcua://HOST:PORT`. Prints one line when
    it listens; SIGINT or SIGTERM stops it.
    """
    import logging
    import math

    from fogwind.machine.params import machine_file_record
    from fogwind.opcua.endpoint import SCHEME, normal_path, parse_endpoint
    from fogwind.opcua.softplc import SoftPlc, parse_speed

    factor = parse_speed(speed)
    endpoint = parse_endpoint(f"{SCHEME}{host}:{port}{normal_path(path)}", "--path")
    if machine is not None:
        machine_file_record(machine)   # a missing file, bad TOML or a bad key: one line naming it
    if not 1 <= port <= 65535:
        raise InputError(f"--port {port}: must lie in 1..65535")
    if host not in ("127.0.0.1", "localhost", "::1"):
        raise InputError(f"--host {host}: the soft PLC serves loopback only (127.0.0.1) until it has security")
    if not (math.isfinite(watchdog) and watchdog > 0):
        raise InputError(f"--watchdog {watchdog}: must be a positive number of seconds")
    logging.basicConfig(level=logging.WARNING, format="fogwind softplc: %(levelname)s %(name)s: %(message)s")
    logging.getLogger("asyncua").setLevel(logging.ERROR)
    from fogwind.opcua.security import open_folder

    files = open_folder(security, "--security") if security is not None else None
    plc = SoftPlc(host, port, speed=factor, watchdog_s=watchdog, seed=seed, security=files, machine=machine,
                  path=endpoint.path)
    _serve_until_signal(plc, f"fogwind softplc: serving the winder model on {endpoint.url} "
                             f"(speed {speed}, watchdog {watchdog:g} s, "
                             f"{'Basic256Sha256 SignAndEncrypt' if files else 'no security'}); "
                             f"fogwind wind PROGRAM --backend opcua://{'USER@' if files else ''}{host}:{port}"
                             f"{'' if endpoint.path == '/fogwind/' else endpoint.path}",
                        f"--host {host} --port {port}", security if files is not None else None)


def _serve_until_signal(plc, listening: str, where: str, security: Optional[Path]) -> None:
    """Serve ``plc`` until SIGINT or SIGTERM, printing ``listening`` once it listens; a port
    that cannot be opened (or, with ``security``, a certificate that does not load) is one
    line naming ``where`` (or the folder)."""
    import asyncio
    import signal

    async def main() -> None:
        task = asyncio.current_task()
        loop = asyncio.get_running_loop()
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.add_signal_handler(sig, task.cancel)
        await plc.serve_forever(lambda: typer.echo(listening, err=False))

    try:
        asyncio.run(main())
    except asyncio.CancelledError:
        pass
    except OSError as exc:
        raise InputError(f"{where}: cannot listen ({exc.strerror or exc})") from None
    except ValueError as exc:   # a certificate or key of the security folder that does not load
        if security is None:
            raise
        raise InputError(f"--security {security}: {str(exc).splitlines()[0]}") from None


def opcua_setup(
    folder: Path = typer.Argument(..., help="The security folder to write (certificates, keys, users.json)."),
    user: str = typer.Option(..., "--user", help="User name to add (its password: FOGWIND_OPCUA_PASSWORD)."),
):
    """Write an OPC UA security folder: the soft PLC's and fogwind's certificates and keys, and a user.

    Use it with `fogwind softplc --security FOLDER` and
    `fogwind wind ... --backend opcua://USER@HOST:PORT --opcua-security FOLDER`.
    """
    from fogwind.opcua.security import password_from_env, setup

    if not user or any(c in user for c in "@:/ "):
        raise InputError(f"--user {user!r}: a user name without @, :, / or spaces")
    if folder.exists() and not folder.is_dir():
        raise InputError(f"{folder}: exists and is not a folder")
    files = setup(folder, user, password_from_env("--user"))
    typer.echo(f"fogwind opcua-setup: wrote {files.server_cert}, {files.client_cert} (and their keys) and "
               f"{files.users} (user {user})")


def register(app: typer.Typer) -> None:
    """Add ``fogwind softplc`` and ``fogwind opcua-setup`` to the root CLI."""
    app.command("softplc")(softplc)
    app.command("opcua-setup")(opcua_setup)

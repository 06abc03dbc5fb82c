"""Bad input on the hardware path: one line naming the option, exit 2, no traceback, no run folder."""

from __future__ import annotations

import asyncio
import threading

import pytest

from tests.opcua.conftest import SHORT, free_port


def _one_line(res, *words):
    assert res.code == 2, (res.code, res.err)
    lines = [line for line in res.err.splitlines() if line.strip()]
    assert len(lines) == 1 and "Traceback" not in res.err, res.err
    for w in words:
        assert w in lines[0], lines[0]


@pytest.mark.parametrize("url, words", [
    ("opcua://127.0.0.1", ("--backend", "HOST:PORT")),
    ("opcua://127.0.0.1:notaport", ("--backend",)),
    ("opcua://127.0.0.1:4840/path?x=1", ("--backend", "HOST:PORT[/PATH]")),
    ("opcuax://127.0.0.1:4840", ("--backend", "opcua://HOST:PORT")),
])
def test_a_malformed_address(cli, tmp_path, url, words):
    res = cli("wind", SHORT, "--backend", url, "--out", tmp_path / "run", "--no-dry-run", "--unattended")
    _one_line(res, *words)
    assert not (tmp_path / "run").exists()


def test_an_unreachable_controller(cli, tmp_path):
    url = f"opcua://127.0.0.1:{free_port()}"   # nobody listens there
    res = cli("wind", SHORT, "--backend", url, "--out", tmp_path / "run", "--no-dry-run", "--unattended")
    _one_line(res, "--backend", url, "cannot connect")
    assert not (tmp_path / "run" / "events.jsonl").exists()


def test_a_server_without_the_winder_model(cli, tmp_path):
    """An OPC UA server that serves something else: refused by name, nothing moves."""
    from asyncua import Server

    port = free_port()
    loop = asyncio.new_event_loop()
    ready, stop = threading.Event(), None

    async def serve():
        nonlocal stop
        stop = asyncio.Event()
        server = Server()
        await server.init()
        server.set_endpoint(f"opc.tcp://127.0.0.1:{port}/fogwind/")
        await server.register_namespace("urn:somebody:else")
        async with server:
            ready.set()
            await stop.wait()

    thread = threading.Thread(target=lambda: loop.run_until_complete(serve()), daemon=True)
    thread.start()
    try:
        assert ready.wait(30)
        res = cli("wind", SHORT, "--backend", f"opcua://127.0.0.1:{port}", "--out", tmp_path / "run",
                  "--no-dry-run", "--unattended")
        _one_line(res, "--backend", "does not serve the fogwind winder model")
    finally:
        loop.call_soon_threadsafe(stop.set)
        thread.join(30)


def test_an_endpoint_path_the_controller_does_not_serve(cli, tmp_path, plc):
    res = cli("wind", SHORT, "--backend", f"{plc.url}/elsewhere", "--out", tmp_path / "run", "--no-dry-run",
              "--unattended")
    _one_line(res, "--backend", "no endpoint at path /elsewhere/", "/fogwind/")
    assert not (tmp_path / "run" / "events.jsonl").exists()


def test_a_soft_plc_on_another_path_is_reached_there(cli, tmp_path):
    from tests.opcua.conftest import PlcThread

    plc = PlcThread(speed=None, path="/line2/winder/").start()
    try:
        res = cli("wind", SHORT, "--backend", f"{plc.url}/line2/winder", "--out", tmp_path / "ok", "--no-dry-run",
                  "--unattended")
        assert res.code == 0, res.err
        res = cli("wind", SHORT, "--backend", plc.url, "--out", tmp_path / "run", "--no-dry-run", "--unattended")
        _one_line(res, "no endpoint at path /fogwind/", "/line2/winder/")
    finally:
        plc.stop()


def test_a_server_with_another_model_version(cli, tmp_path, plc):
    node = plc.plc.nodes.variables["Identification/ModelVersion"]
    asyncio.run_coroutine_threadsafe(node.write_value("0"), plc.loop).result(10)
    res = cli("wind", SHORT, "--backend", plc.url, "--out", tmp_path / "run", "--no-dry-run", "--unattended")
    _one_line(res, "--backend", "version '0'")


@pytest.mark.parametrize("args, words", [
    (("--speed", "7"), ("--speed",)),
    (("--port", "0"), ("--port",)),
    (("--host", "0.0.0.0"), ("--host", "loopback")),
    (("--watchdog", "0"), ("--watchdog",)),
])
def test_softplc_options(cli, args, words):
    _one_line(cli("softplc", *args), *words)


def test_fault_option_needs_the_twin(cli, tmp_path, plc):
    res = cli("wind", SHORT, "--backend", plc.url, "--fault", "load_cell_stuck@5", "--out", tmp_path / "run",
              "--no-dry-run", "--unattended")
    _one_line(res, "--fault")

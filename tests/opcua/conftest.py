"""Soft PLCs on 127.0.0.1 for the OPC UA tests: in this process (a thread with its own event loop)
or as a ``fogwind softplc`` process (to kill it); every wait has a deadline."""

from __future__ import annotations

import asyncio
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("asyncua")

from fogwind.opcua.softplc import SoftPlc  # noqa: E402
from tests.hang_guard import HANG_GUARD_S

START_S = HANG_GUARD_S   # hang guard for a soft PLC to listen (the twin's first build compiles)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class PlcThread:
    """A :class:`SoftPlc` served from a thread of this process."""

    def __init__(self, port: int | None = None, plc_class: type = SoftPlc, **options):
        self.port = port or free_port()
        self.plc = plc_class("127.0.0.1", self.port, **options)
        self.url = f"opcua://127.0.0.1:{self.port}"
        self.loop = asyncio.new_event_loop()
        self.task = None
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        asyncio.set_event_loop(self.loop)
        self.task = self.loop.create_task(self.plc.serve_forever(self._ready.set))
        try:
            self.loop.run_until_complete(self.task)
        except (asyncio.CancelledError, Exception):
            pass

    def start(self) -> "PlcThread":
        self._ready = threading.Event()
        self.thread.start()
        assert self._ready.wait(START_S), "the soft PLC did not start listening"
        return self

    def on_twin(self, fn):
        """Run ``fn()`` in the PLC's twin thread (between commands) and return its result."""
        return self.plc.worker.submit(fn).result(30)

    def stop(self) -> None:
        if self.task is not None:
            self.loop.call_soon_threadsafe(self.task.cancel)
        self.thread.join(30)


@pytest.fixture
def plc():
    """A soft PLC at full speed (no pacing) on a free loopback port."""
    p = PlcThread(speed=None).start()
    yield p
    p.stop()


class PlcProcess:
    """``fogwind softplc`` as a child process (it can be killed)."""

    def __init__(self, port: int, *args: str):
        self.port = port
        self.url = f"opcua://127.0.0.1:{port}"
        self.proc = subprocess.Popen([sys.executable, "-m", "fogwind", "softplc", "--port", str(port), *args],
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        deadline = time.monotonic() + START_S
        line = ""
        while time.monotonic() < deadline and "serving" not in line:
            line = self.proc.stdout.readline()
            if not line and self.proc.poll() is not None:
                break
        assert "serving" in line, f"fogwind softplc did not start: {line!r}"

    def kill(self) -> None:
        if self.proc.poll() is None:
            os.kill(self.proc.pid, signal.SIGKILL)
        self.proc.wait(30)


@pytest.fixture
def plc_process():
    started = []

    def start(port: int | None = None, *args: str) -> PlcProcess:
        p = PlcProcess(port or free_port(), *args)
        started.append(p)
        return p

    yield start
    for p in started:
        p.kill()


def wait_for(predicate, timeout_s: float, what: str):
    """Poll ``predicate()`` until it is truthy (returned) or the deadline passes (the test fails)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


DATA = Path(__file__).parents[1]
SHORT = DATA / "server" / "data" / "short.wind"
SMALL_SPEC = DATA / "program" / "data" / "small_quadrupole.toml"

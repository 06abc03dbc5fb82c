"""A real ``fogwind serve`` on 127.0.0.1 for the tests, and JSON-RPC clients for it.

:class:`Server` starts the server as a subprocess (``--port 0``: the printed login link
says the port), logs in with the one-time token, and talks to it by HTTP POST
(:meth:`Server.rpc`) or over the websocket (:class:`Ws`, asyncio). Waits poll the status;
they are bounded (a generous deadline, then the test fails with what it saw), and no test
asserts how long anything took.
"""

from __future__ import annotations

import asyncio
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path
from typing import Any, Callable

import aiohttp
from tests.hang_guard import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[2]
SHORT = Path(__file__).parent / "data" / "short.wind"
DEADLINE_S = HANG_GUARD_S


class RpcFailed(AssertionError):
    def __init__(self, error: dict):
        self.error = error
        super().__init__(f"{error.get('code')}: {error.get('message')}")


class Server:
    """One ``fogwind serve`` process (see module docstring)."""

    def __init__(self, state: Path, speed: str = "max", programs: tuple[Path, ...] = (), port: int = 0,
                 login_role: str = "engineer", cwd: Path | None = None, extra: tuple[str, ...] = ()):
        self.state, self.speed = state, speed
        env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "PYTHONUNBUFFERED": "1"}
        cmd = [sys.executable, "-m", "fogwind", "serve", "--port", str(port), "--speed", speed,
               "--state", str(state), "--login-role", login_role, *extra, *map(str, programs)]
        self.proc = subprocess.Popen(cmd, cwd=cwd or state.parent, env=env, stdin=subprocess.DEVNULL,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.lines: list[str] = []
        self.err: list[str] = []
        self._readers = [threading.Thread(target=self._read, args=(self.proc.stdout, self.lines), daemon=True),
                         threading.Thread(target=self._read, args=(self.proc.stderr, self.err), daemon=True)]
        for t in self._readers:
            t.start()
        line = self.wait_line("console: ", 120)
        m = re.search(r"(http://127\.0\.0\.1:(\d+))/\?token=(\S+)", line)
        assert m, line
        self.base, self.port, self.login_token = m.group(1), int(m.group(2)), m.group(3)
        self.token = self.rpc("auth.login", {"token": self.login_token}, token=None)["session"]

    @staticmethod
    def _read(stream, into: list[str]) -> None:
        for line in stream:
            into.append(line.rstrip("\n"))

    def wait_line(self, text: str, timeout: float = HANG_GUARD_S) -> str:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for line in self.lines + self.err:
                if text in line:
                    return line
            if self.proc.poll() is not None and not any(text in x for x in self.lines):
                time.sleep(0.2)
                raise AssertionError(f"the server exited ({self.proc.returncode}) before printing {text!r}:\n"
                                     + "\n".join(self.lines + self.err))
            time.sleep(0.05)
        raise AssertionError(f"no {text!r} from the server within {timeout} s:\n" + "\n".join(self.lines + self.err))

    # ---- HTTP ----------------------------------------------------------------
    def post(self, body: bytes | str, token: str | None = "default", headers: dict | None = None) -> tuple[int, Any]:
        tok = self.token if token == "default" else token
        data = body.encode() if isinstance(body, str) else body
        h = {"Content-Type": "application/json", **({"Authorization": f"Bearer {tok}"} if tok else {}), **(headers or {})}
        req = urllib.request.Request(self.base + "/jsonrpc", data=data, headers=h)
        try:
            with urllib.request.urlopen(req, timeout=HANG_GUARD_S) as r:
                raw = r.read()
                return r.status, json.loads(raw) if raw else None
        except urllib.error.HTTPError as e:
            raw = e.read()
            return e.code, json.loads(raw) if raw.startswith(b"{") or raw.startswith(b"[") else raw.decode()

    def call(self, method: str, params: dict | None = None, token: str | None = "default") -> dict:
        """The full JSON-RPC response."""
        _, out = self.post(json.dumps({"jsonrpc": "2.0", "id": 1, "method": method, "params": params or {}}), token)
        return out

    def rpc(self, method: str, params: dict | None = None, token: str | None = "default") -> Any:
        """The result; RpcFailed for an error."""
        out = self.call(method, params, token)
        if "error" in out:
            raise RpcFailed(out["error"])
        return out["result"]

    def status(self, *fields: str) -> dict:
        return self.rpc("status.query", {"fields": list(fields)} if fields else {})["status"]

    def wait(self, what: str, pred: Callable[[dict], bool], timeout: float = DEADLINE_S, every: float = 0.05) -> dict:
        deadline = time.monotonic() + timeout
        st = {}
        while time.monotonic() < deadline:
            st = self.status()
            if pred(st):
                return st
            time.sleep(every)
        raise AssertionError(f"waited {timeout} s for {what}; last status: machine={st.get('machine')}, "
                             f"run={st.get('run')}, interpreter={st.get('interpreter')}")

    def wait_idle(self, timeout: float = DEADLINE_S) -> dict:
        return self.wait("the job to end", lambda s: s["job"] is None and not s["jobs"]["queued"]
                         and s["machine"]["state"] in ("idle", "fault", "estop"), timeout)

    def upload(self, name: str, text: str, spec: Path | None = None, check: bool = True) -> dict:
        params = {"name": name, "text": text, "check": check}
        if spec is not None:
            params.update(spec_name=spec.name, spec_text=spec.read_text())
        return self.rpc("job.upload", params)

    # ---- ending ---------------------------------------------------------------
    def stop(self, sig: int = signal.SIGTERM, timeout: float = HANG_GUARD_S) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        try:
            return self.proc.wait(timeout)
        finally:
            for t in self._readers:
                t.join(5)

    def kill(self) -> None:
        self.proc.kill()
        self.proc.wait(30)


class Ws:
    """An asyncio websocket client of the server's JSON-RPC API."""

    def __init__(self, server: Server, token: str | None = "default", origin: str | None = None):
        self.server, self.token, self.origin = server, server.token if token == "default" else token, origin
        self.updates: list[dict] = []
        self._pending: dict[int, asyncio.Future] = {}
        self._ids = 0

    async def __aenter__(self) -> "Ws":
        self.session = aiohttp.ClientSession()
        headers = {"Authorization": f"Bearer {self.token}"} if self.token else {}
        self.ws = await self.session.ws_connect(self.server.base.replace("http", "ws") + "/websocket",
                                                headers=headers, origin=self.origin, max_msg_size=16 << 20)
        self._reader = asyncio.ensure_future(self._read())
        return self

    async def __aexit__(self, *exc) -> None:
        self._reader.cancel()
        await self.ws.close()
        await self.session.close()

    async def _read(self) -> None:
        async for msg in self.ws:
            data = json.loads(msg.data)
            for item in data if isinstance(data, list) else [data]:
                if item.get("method") == "status.update":
                    self.updates.append({**item["params"], "_received": time.monotonic()})
                elif item.get("id") in self._pending:
                    self._pending.pop(item["id"]).set_result(item)

    async def send_raw(self, text: str, expect_reply: bool = True, timeout: float = HANG_GUARD_S) -> Any:
        """Send any text; the next reply with no id match is not waited for - this waits for id None."""
        fut = asyncio.get_running_loop().create_future()
        self._pending[None] = fut
        await self.ws.send_str(text)
        if not expect_reply:
            return None
        return await asyncio.wait_for(fut, timeout)

    async def call(self, method: str, params: dict | None = None, timeout: float = HANG_GUARD_S) -> dict:
        self._ids += 1
        fut = asyncio.get_running_loop().create_future()
        self._pending[self._ids] = fut
        await self.ws.send_str(json.dumps({"jsonrpc": "2.0", "id": self._ids, "method": method,
                                           "params": params or {}}))
        return await asyncio.wait_for(fut, timeout)

    async def rpc(self, method: str, params: dict | None = None) -> Any:
        out = await self.call(method, params)
        if "error" in out:
            raise RpcFailed(out["error"])
        return out["result"]


def short_program(tmp: Path) -> tuple[str, None]:
    """``data/short.wind`` (two layers of half A, 8 and 7 turns, checkpoints, no swap), written to
    ``tmp/short.wind``; no coil spec (the machine winds the program's turns)."""
    text = SHORT.read_text()
    (tmp / "short.wind").write_text(text)
    return text, None


def run(coro):
    return asyncio.run(coro)

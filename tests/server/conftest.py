"""Fixtures of the server tests: real servers on 127.0.0.1, a short program."""

from __future__ import annotations

import pytest

from tests.server.harness import Server, short_program


@pytest.fixture(scope="module")
def short(tmp_path_factory):
    """(program text, None) of the short program (two layers of half A, no swap, no coil spec)."""
    return short_program(tmp_path_factory.mktemp("short"))


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """A server at --speed max shared by a module's tests (each test leaves it idle)."""
    srv = Server(tmp_path_factory.mktemp("srv") / "state", speed="max")
    yield srv
    srv.stop()


@pytest.fixture
def make_server(tmp_path):
    """``make_server(speed=..., state=..., ...)``: a server of the test's own, stopped after it."""
    made: list[Server] = []

    def make(**kw) -> Server:
        kw.setdefault("state", tmp_path / "state")
        srv = Server(**kw)
        made.append(srv)
        return srv

    yield make
    for srv in made:
        if srv.proc.poll() is None:
            srv.stop()

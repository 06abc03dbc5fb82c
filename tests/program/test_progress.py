"""The wind's progress: a live bar with layer, turn and ETA on a terminal, nothing in a pipe."""

from __future__ import annotations

import os
import pty
import re
import select
import subprocess
import sys
import time
from pathlib import Path

import pytest
from tests.hang_guard import HANG_GUARD_S

pytest.importorskip("fogwind.machine.twin")

FOGWIND = str(Path(sys.executable).parent / "fogwind")


def _read_pty(fd: int, proc: subprocess.Popen, limit_s: float = HANG_GUARD_S) -> str:
    out, end = b"", time.monotonic() + limit_s
    while time.monotonic() < end:
        ready, _, _ = select.select([fd], [], [], 0.2)
        if ready:
            try:
                chunk = os.read(fd, 65536)
            except OSError:   # the child closed the terminal
                break
            if not chunk:
                break
            out += chunk
        elif proc.poll() is not None:
            break
    proc.wait(timeout=HANG_GUARD_S)
    return out.decode("utf-8", "replace")


def test_a_wind_on_a_terminal_shows_layer_turn_and_eta(small):
    """On a terminal (a pseudo-terminal here) the bar names the layer and turn and shows an
    ETA (h:mm:ss) while it winds; the summary follows."""
    leader, follower = pty.openpty()
    env = dict(os.environ, COLUMNS="120", TERM="xterm")
    proc = subprocess.Popen([FOGWIND, "wind", small, "--out", "run"], stdin=follower, stdout=follower,
                            stderr=follower, env=env, close_fds=True)
    os.close(follower)
    try:
        text = _read_pty(leader, proc)
    finally:
        os.close(leader)
    assert proc.returncode == 0, text
    plain = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", text)
    assert re.search(r"layer [1-4], turn \d+/\d+ .* \d+/30 turns \d:\d\d:\d\d", plain), plain[-2000:]
    assert "small.wind: completed, 47/47 commands" in plain


def test_a_wind_in_a_pipe_prints_only_its_results(cli, small):
    proc = subprocess.run([FOGWIND, "wind", small, "--out", "run"], capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == "" and proc.stdout.startswith("small.wind: completed, 47/47 commands")
    assert "turns 0:" not in proc.stdout

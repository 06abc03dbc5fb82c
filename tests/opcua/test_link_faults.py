"""Faults of the link, on loopback: the soft PLC killed mid-wind, the connection dropped (a proxy
that goes quiet) and restored. The machine ends in its safe state, fogwind says what happened in
one line with a non-zero exit, the run folder keeps what it had, and ``--resume`` goes on."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from tests.opcua.conftest import SHORT, PlcThread, free_port, wait_for
from tests.hang_guard import HANG_GUARD_S

RUN_S = HANG_GUARD_S   # hang guard of one `fogwind wind` child


def _events(run: Path) -> list[dict]:
    path = run / "events.jsonl"
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def _checkpointed(run: Path, label: str) -> bool:
    return any(e["kind"] == "program.checkpoint" and e.get("label") == label for e in _events(run))


def _wind(*args: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "fogwind", "wind", *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _assert_one_line(err: str, *words: str) -> None:
    lines = [line for line in err.splitlines() if line.strip()]
    assert "Traceback" not in err, err
    fault = [line for line in lines if all(w in line for w in words)]
    assert len(fault) == 1, err


@pytest.mark.slow
def test_soft_plc_killed_mid_wind_then_resumed_on_a_new_one(tmp_path, plc_process):
    port = free_port()
    plc = plc_process(port, "--speed", "10")
    run = tmp_path / "run"
    wind = _wind(SHORT, "--backend", plc.url, "--out", run, "--no-dry-run", "--unattended")
    wait_for(lambda: _checkpointed(run, "layer 1") or wind.poll() is not None, RUN_S, "layer 1's checkpoint")
    assert wind.poll() is None, "the run ended before the controller could be killed"
    plc.kill()
    _, err = wind.communicate(timeout=RUN_S)
    assert wind.returncode not in (0, None)
    _assert_one_line(err, "link to the controller", "was lost")
    meta = json.loads((run / "run.json").read_text())
    assert meta["outcome"]["status"] == "fault"
    kept = _events(run)
    assert _checkpointed(run, "layer 1") and any(e["kind"] == "wind" for e in kept)

    plc_process(port, "--speed", "max")   # the controller is back (a fresh one: the resume restores its state)
    resumed = _wind("--resume", run, "--backend", plc.url, "--unattended")
    out, err = resumed.communicate(timeout=RUN_S)
    assert resumed.returncode == 0, err
    assert "completed" in out
    after = _events(run)
    assert after[:len(kept)] == kept   # nothing the first run wrote is lost
    assert any(e["kind"] == "program.resume" for e in after) and _checkpointed(run, "layer 2")
    assert json.loads((run / "run.json").read_text())["outcome"]["status"] == "completed"


def _wind_cut_after_layer_1(cli, plc: PlcThread, url: str, run: Path, cut) -> None:
    """Wind SHORT through ``url``, calling ``cut()`` once layer 1 is checkpointed: the wind must
    end in one line naming the lost link, and the controller's watchdog must bring the machine
    to its safe state (shaft stopped, both units OFF with their brakes on)."""
    cutter = threading.Thread(target=lambda: (wait_for(lambda: _checkpointed(run, "layer 1"), RUN_S,
                                                       "layer 1's checkpoint"), cut()), daemon=True)
    cutter.start()
    res = cli("wind", SHORT, "--backend", url, "--out", run, "--no-dry-run", "--unattended")
    cutter.join(5)
    assert res.code not in (0, None)
    _assert_one_line(res.err, "link to the controller", "was lost")
    wait_for(lambda: plc.plc.trip_handled, HANG_GUARD_S, "the watchdog's safe state")
    status = plc.on_twin(plc.plc.twin.status)
    assert status["shaft"]["speed_dps"] == 0.0
    assert {u: (s["state"], s["brake"]) for u, s in status["units"].items()} == {"A": ("OFF", True),
                                                                                "B": ("OFF", True)}


class QuietProxy:
    """A TCP proxy on 127.0.0.1 that can go quiet (holds every byte, closes nothing: a pulled
    cable) and come back (the quiet connections are closed, new ones pass). ``delay_s``: latency
    added to every chunk in both directions; :meth:`go_stale` holds only what the controller
    sends (its data goes stale at the host while the host's requests still reach it)."""

    def __init__(self, target_port: int, delay_s: float = 0.0):
        self.target = target_port
        self.delay_s = delay_s
        self.stale = threading.Event()
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.port = self.listener.getsockname()[1]
        self.quiet = threading.Event()
        self.sockets: list[socket.socket] = []
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self) -> None:
        while True:
            try:
                client, _ = self.listener.accept()
            except OSError:
                return
            upstream = socket.create_connection(("127.0.0.1", self.target), timeout=120)
            upstream.settimeout(None)
            self.sockets += [client, upstream]
            for src, dst, down in ((client, upstream, False), (upstream, client, True)):
                threading.Thread(target=self._pump, args=(src, dst, down), daemon=True).start()

    def _pump(self, src: socket.socket, dst: socket.socket, down: bool) -> None:
        try:
            while data := src.recv(65536):
                if self.delay_s:
                    time.sleep(self.delay_s)
                while self.quiet.is_set() or (down and self.stale.is_set()):
                    time.sleep(0.02)
                    if src not in self.sockets:
                        return
                dst.sendall(data)
        except OSError:
            pass

    def go_stale(self) -> None:
        self.stale.set()

    def go_quiet(self) -> None:
        self.quiet.set()

    def come_back(self) -> None:
        old, self.sockets = self.sockets, []
        for s in old:
            try:
                s.close()
            except OSError:
                pass
        self.quiet.clear()
        self.stale.clear()

    def close(self) -> None:
        self.listener.close()
        self.come_back()


@pytest.mark.slow
def test_connection_dropped_watchdog_brings_the_machine_safe_and_resume_goes_on(cli, tmp_path):
    plc = PlcThread(speed=10.0, watchdog_s=1.0).start()
    proxy = QuietProxy(plc.port)
    try:
        url = f"opcua://127.0.0.1:{proxy.port}"
        run = tmp_path / "run"
        _wind_cut_after_layer_1(cli, plc, url, run, proxy.go_quiet)
        assert any(e["kind"] == "watchdog" for e in plc.plc.events)
        kept = _events(run)
        assert json.loads((run / "run.json").read_text())["outcome"]["status"] == "fault"

        proxy.come_back()
        res = cli("wind", "--resume", run, "--backend", url, "--unattended")
        assert res.code == 0, res.err
        after = _events(run)
        assert after[:len(kept)] == kept
        assert _checkpointed(run, "layer 2")
        # the heartbeat came back: a tripped controller refuses every command (softplc: "refused: the
        # controller's watchdog tripped"), so the resumed wind's completion proves the trip cleared. Its
        # `tripped` flag is not read here: once the resumed wind ends and the host leaves, the armed
        # watchdog trips again after watchdog_s (1 s), which a loaded machine reaches before this line.
        assert not any(e["kind"] == "program.refused" for e in after[len(kept):])
    finally:
        proxy.close()
        plc.stop()


@pytest.mark.slow
def test_sigterm_holds_the_running_wind_on_the_controller_and_leaves_it_safe(tmp_path):
    """An abort (SIGTERM) during a wind: RequestHold on the monitor session, the controller holds the
    wind at its next safe point, fogwind brings the machine to its safe state and closes the run folder."""
    import signal

    plc = PlcThread(speed=10.0).start()
    try:
        run = tmp_path / "run"
        wind = _wind(SHORT, "--backend", plc.url, "--out", run, "--no-dry-run", "--unattended")
        wait_for(lambda: any(e["kind"] == "program.command" and e.get("command") == "layer" for e in _events(run))
                 or wind.poll() is not None, RUN_S, "layer 1's command")
        assert wind.poll() is None
        wind.send_signal(signal.SIGTERM)
        _, err = wind.communicate(timeout=RUN_S)
        assert wind.returncode not in (0, None) and "Traceback" not in err, err
        assert json.loads((run / "run.json").read_text())["outcome"]["status"] == "aborted"
        status = plc.on_twin(plc.plc.twin.status)
        assert status["shaft"]["speed_dps"] == 0.0
        assert {u: s["state"] for u, s in status["units"].items()} == {"A": "OFF", "B": "OFF"}
        kinds = [e["kind"] for e in _events(run)]
        assert "program.abort" in kinds and "checkpoint" not in kinds   # held inside layer 1, before its checkpoint
    finally:
        plc.stop()


@pytest.mark.slow
def test_latency_on_the_link_changes_nothing_the_run_records(cli, tmp_path):
    """40 ms added to every chunk each way (an 80 ms round trip, the heartbeat every 0.5 s): the
    wind completes with the same event sequence as over a direct link to a fresh controller; a
    second run on the same controller records no loss of the first run's events (it starts
    after the controller's Events/LastSequence)."""
    fresh = PlcThread(speed=10.0, watchdog_s=2.0).start()
    plc = PlcThread(speed=10.0, watchdog_s=2.0).start()
    proxy = QuietProxy(plc.port, delay_s=0.04)
    try:
        direct = cli("wind", SHORT, "--backend", fresh.url, "--out", tmp_path / "direct", "--no-dry-run", "--unattended")
        slow = cli("wind", SHORT, "--backend", f"opcua://127.0.0.1:{proxy.port}", "--out", tmp_path / "slow",
                   "--no-dry-run", "--unattended")
        assert direct.code == 0 and slow.code == 0, (direct.err, slow.err)
        kinds = {name: [(e["kind"], e.get("unit"), e.get("new")) for e in _events(tmp_path / name)
                        if not e["kind"].startswith("program.")] for name in ("direct", "slow")}
        assert kinds["slow"] == kinds["direct"] and len(kinds["direct"]) > 10
        again = cli("wind", SHORT, "--backend", plc.url, "--out", tmp_path / "again", "--no-dry-run", "--unattended")
        assert again.code == 0, again.err
        assert not any(e["kind"] == "opcua_lost" for e in _events(tmp_path / "again"))
        assert not plc.plc.tripped
    finally:
        proxy.close()
        plc.stop()
        fresh.stop()


@pytest.mark.slow
def test_stale_data_from_the_controller_stops_the_heartbeat_and_the_watchdog_makes_it_safe(cli, tmp_path):
    """A half-open link: the host's requests still reach the controller but nothing comes back
    (its status and signals go stale at the host). The host stops its heartbeat when a beat
    goes unanswered, so the controller's watchdog takes the machine to its safe state and the
    wind ends in one line; the run folder keeps what it had."""
    plc = PlcThread(speed=10.0, watchdog_s=1.0).start()
    proxy = QuietProxy(plc.port)
    try:
        run = tmp_path / "run"
        _wind_cut_after_layer_1(cli, plc, f"opcua://127.0.0.1:{proxy.port}", run, proxy.go_stale)
        assert _checkpointed(run, "layer 1")
        assert json.loads((run / "run.json").read_text())["outcome"]["status"] == "fault"
    finally:
        proxy.close()
        plc.stop()

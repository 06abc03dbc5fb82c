"""The emergency stop is never queued: with the strategic quadrupole's long check in flight on
the same websocket, ``machine.estop`` stops the winding machine before the check answers.

The test proves the order of events, not a time: the stop's answer, then the machine's state
``estop`` with the shaft at rest, all while the upload's check has not answered yet (its
answer comes after). The latency itself is a benchmark (``benchmarks/estop_latency.py``).
Also here: a deeply nested request and an oversized websocket frame get their JSON-RPC errors,
and after an emergency stop no job starts until the axes are homed."""

from __future__ import annotations

import asyncio
import json

import pytest

from tests.server.harness import ROOT, Server, Ws, run

pytest.importorskip("aiohttp")

QUADRUPOLE = ROOT / "examples" / "strategic_quadrupole.wind"
QUADRUPOLE_SPEC = ROOT / "examples" / "strategic_quadrupole.toml"
HANG_GUARD_S = 900.0


def quadrupole_upload(name: str = "quadrupole.wind") -> dict:
    """``job.upload`` params of the strategic quadrupole (its check: tens of seconds of CPU),
    its coil spec uploaded beside it."""
    text = QUADRUPOLE.read_text().replace(f"# coil spec: examples/{QUADRUPOLE_SPEC.name}",
                                          f"# coil spec: {QUADRUPOLE_SPEC.name}")
    return {"name": name, "text": text, "spec_name": QUADRUPOLE_SPEC.name, "spec_text": QUADRUPOLE_SPEC.read_text()}


def start_winding(srv: Server, text: str) -> dict:
    """Upload and start ``text``; the status once its first layer turns."""
    job = srv.upload("short.wind", text)
    srv.rpc("job.start", {"job": job["id"]})
    return srv.wait("winding", lambda s: s["run"]["layer"] == 1 and (s["run"]["layer_turns_done"] or 0) > 0.2
                    and s["machine"]["shaft"]["speed_dps"] > 10)


async def _stopped(ws: Ws) -> dict:
    """Poll the status on ``ws`` until the machine is e-stopped with the shaft at rest."""
    while True:
        st = (await ws.rpc("status.query", {"fields": ["machine"]}))["status"]["machine"]
        if st["state"] == "estop" and st["shaft"]["speed_dps"] == 0.0:
            return st
        await asyncio.sleep(0.02)


def test_the_estop_stops_the_machine_while_a_long_check_runs_on_the_same_websocket(make_server, short):
    srv = make_server(speed="1")
    start_winding(srv, short[0])
    events: list[str] = []

    async def scenario():
        async with Ws(srv) as ws:
            upload = asyncio.ensure_future(ws.call("job.upload", quadrupole_upload(), timeout=HANG_GUARD_S))
            upload.add_done_callback(lambda _: events.append("check answered"))
            # the check is in flight: the same connection still answers (the status shows the job checking)
            while True:
                jobs = (await ws.rpc("status.query", {"fields": ["jobs"]}))["status"]["jobs"]["list"]
                assert not upload.done(), "the upload was answered before the status asked after it"
                if any(j["name"] == "quadrupole.wind" and j["state"] == "checking" for j in jobs):
                    break
                await asyncio.sleep(0.02)
            events.append("check in flight")
            assert await ws.rpc("machine.estop") == {"accepted": True}
            events.append("estop answered")
            machine = await asyncio.wait_for(_stopped(ws), HANG_GUARD_S)
            events.append("machine stopped")
            assert machine["fault"]["kind"] == "emergency_stop"
            out = await upload
            return machine, out

    machine, out = run(scenario())
    assert events == ["check in flight", "estop answered", "machine stopped", "check answered"]
    assert out["result"]["check"]["ok"] is True and out["result"]["state"] == "checked"   # the check did finish
    st = srv.wait_idle()
    assert st["run"]["outcome"] == "fault" and {u["state"] for u in st["units"].values()} == {"OFF"}
    assert not any(a["enabled"] for a in st["axes"].values())


def test_deeply_nested_json_is_a_parse_error_and_an_oversized_frame_gets_its_error_before_the_close(server):
    deep = "[" * 100000
    code, out = server.post(deep)
    assert code == 200 and out["error"]["code"] == -32700 and "nested too deeply" in out["error"]["message"]
    assert out["error"]["data"]["field"] == "request"

    async def scenario():
        async with Ws(server) as ws:
            err = (await ws.send_raw(deep))["error"]
            assert err["code"] == -32700 and "nested too deeply" in err["message"]
            assert (await ws.rpc("server.info"))["role"] == "engineer"   # the connection goes on
        async with Ws(server) as ws:
            got: list = []
            ws._reader.cancel()
            try:   # the server may close before the whole frame is sent
                await ws.ws.send_str(json.dumps({"jsonrpc": "2.0", "id": 1, "method": "job.upload",
                                                 "params": {"name": "x.wind", "text": "#" * (9 << 20)}}))
            except ConnectionError:
                pass
            async for msg in ws.ws:
                got.append(msg)
            return got, ws.ws.closed

    got, closed = run(scenario())
    texts = [json.loads(m.data) for m in got if isinstance(m.data, str)]
    assert texts and texts[0]["error"]["code"] == -32014 and texts[0]["error"]["data"]["field"] == "request"
    assert "over the 8388608-byte limit" in texts[0]["error"]["message"]
    assert closed   # (1009 from the server; the client may see the reset of its unfinished send first)
    assert server.rpc("server.info")["version"]   # and the server lives on


def test_after_an_emergency_stop_start_is_refused_until_the_axes_are_homed(make_server, short):
    srv = make_server(speed="max")
    job = srv.upload("short.wind", short[0])
    assert srv.status("machine")["machine"]["homing_required"] is None
    assert srv.rpc("machine.estop") == {"accepted": True}
    st = srv.wait("the e-stop", lambda s: s["machine"]["state"] == "estop")
    assert "must be homed after the emergency stop" in st["machine"]["homing_required"]
    for cleared in (False, True):          # refused while e-stopped, and still after the faults are cleared
        err = srv.call("job.start", {"job": job["id"]})["error"]
        assert err["code"] == -32010 and err["data"] == {"needs": "machine.home"}, err
        assert "the axes must be homed after the emergency stop" in err["message"] and job["id"] in err["message"]
        if not cleared:
            assert srv.rpc("machine.clear_faults") == {"cleared": True}
    assert srv.status("jobs")["jobs"]["queued"] == []          # nothing was queued
    srv.rpc("machine.home")
    assert srv.status("machine")["machine"]["homing_required"] is None
    srv.rpc("job.start", {"job": job["id"]})
    st = srv.wait_idle()
    assert st["run"]["outcome"] == "completed"

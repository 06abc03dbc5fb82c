"""The machine server's API against a real ``fogwind serve`` on 127.0.0.1: roles, bad
requests, subscriptions, a run with pause within a layer, step, run-to, abort, the
emergency stop, manual commands with the programs' interlocks and messages, and the
CLI and the server agreeing on the same run."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.server.harness import ROOT, RpcFailed, Server, Ws, run
from tests.hang_guard import HANG_GUARD_S

pytest.importorskip("aiohttp")


def _error(out: dict) -> dict:
    assert "error" in out, out
    return out["error"]


# ================================================================ roles
def test_no_token_has_no_role_and_each_role_gets_what_it_may(server):
    assert _error(server.call("status.query", token=None))["code"] == -32001
    assert _error(server.call("status.query", token="not-a-real-token-at-all"))["code"] == -32001
    info = server.rpc("server.info", token=None)
    assert info["role"] is None and {"name": "machine.estop", "role": "operator"}.items() <= \
        next(m for m in info["methods"] if m["name"] == "machine.estop").items()
    # the login token was good once
    again = _error(server.call("auth.login", {"token": server.login_token}, token=None))
    assert again["code"] == -32001 and again["data"]["field"] == "params.token"
    viewer = server.rpc("auth.login", {"token": server.rpc("auth.issue", {"role": "viewer"})["token"]}, token=None)
    assert viewer["role"] == "viewer"
    assert server.rpc("status.query", token=viewer["session"])["status"]["machine"]["state"]
    refused = _error(server.call("machine.home", {}, token=viewer["session"]))
    assert refused["code"] == -32002 and refused["data"] == {"needs": "operator", "role": "viewer"}
    assert "needs the operator role" in refused["message"]
    assert _error(server.call("auth.issue", {"role": "engineer"}, token=viewer["session"]))["code"] == -32002
    operator = server.rpc("auth.login", {"token": server.rpc("auth.issue", {"role": "operator"})["token"]}, token=None)
    gains = _error(server.call("machine.set_gains", {"unit": "A", "kp": 1.0}, token=operator["session"]))
    assert gains["code"] == -32002 and gains["data"]["needs"] == "engineer"
    mdi = _error(server.call("machine.command", {"line": "gains unit=A kp=1"}, token=operator["session"]))
    assert mdi["code"] == -32002 and "gains: needs the engineer role" in mdi["message"]
    server.wait_line("refused machine.home", 10)   # a motion command without the role is logged


# ================================================================ bad requests
@pytest.mark.parametrize("body, code, field, words", [
    ("{not json", -32700, "request", "parse error"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "status.query", "params": {"x": NaN}}', -32700, "request", "NaN"),
    ("[]", -32600, "request", "empty batch"),
    ('"hello"', -32600, "request", "must be a JSON object"),
    ('{"id": 1, "method": "status.query"}', -32600, "jsonrpc", "2.0"),
    ('{"jsonrpc": "2.0", "id": 1, "method": 7}', -32600, "method", "string"),
    ('{"jsonrpc": "2.0", "id": {"a": 1}, "method": "server.info"}', -32600, "id", "id"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "no.such"}', -32601, "method", "no method 'no.such'"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "__import__(\'os\').system"}', -32601, "method", "no method"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "machine.set_tension", "params": [1, 2]}', -32602, "params", "named"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "machine.set_tension", "params": {"unit": "A", "tension_g": "6"}}',
     -32602, "params.tension_g", "valid number"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "machine.set_tension", "params": {"unit": "C", "tension_g": 6}}',
     -32602, "params.unit", "'A' or 'B'"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "machine.home", "params": {"axes": "all", "speed": 9}}',
     -32602, "params.speed", "Extra inputs"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "machine.jog", "params": {"axis": "a", "distance_mm": 1}}',
     -32602, "params.angle_deg", "jogs by angle_deg"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "status.query", "params": {"fields": ["nothing"]}}',
     -32602, "params.fields", "names no status object"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "job.pause"}', -32011, None, "no job is running"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "job.resume"}', -32011, None, "no job is running"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "job.start", "params": {"job": "nope"}}', -32013, None, "no such job"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "runs.get", "params": {"run": "../../etc"}}', -32013, "params.run", "run"),
    ('{"jsonrpc": "2.0", "id": 1, "method": "job.upload", "params": {"name": "../x", "text": "home"}}',
     -32602, "params.name", "no path"),
])
def test_a_bad_request_gets_an_error_naming_the_field(server, body, code, field, words):
    status, out = server.post(body)
    err = _error(out)
    assert err["code"] == code and words in err["message"], err
    if field:
        assert err["data"]["field"] == field
    assert server.rpc("server.info")["version"]   # and the server lives on


def test_huge_payloads_wrong_content_and_batches(server):
    huge = json.dumps({"jsonrpc": "2.0", "id": 1, "method": "job.upload",
                       "params": {"name": "big.wind", "text": "# " + "x" * (3 << 20)}})
    code, out = server.post(huge)
    assert code == 413 and _error(out)["code"] == -32014 and _error(out)["data"]["field"] == "request"
    code, out = server.post("{}", headers={"Content-Type": "text/plain"})
    assert code == 415 and _error(out)["data"]["field"] == "Content-Type"
    batch = json.dumps([{"jsonrpc": "2.0", "id": 1, "method": "server.info"},
                        {"jsonrpc": "2.0", "method": "server.info"},                 # a notification: no answer
                        {"jsonrpc": "2.0", "id": 3, "method": "machine.home", "params": {"axes": 5}}])
    _, out = server.post(batch)
    assert [r["id"] for r in out] == [1, 3] and "result" in out[0] and out[1]["error"]["data"]["field"] == "params.axes"

    async def over_websocket():
        async with Ws(server) as ws:
            err = (await ws.send_raw(huge))["error"]
            assert err["code"] == -32014
            err = (await ws.send_raw("{oops"))["error"]
            assert err["code"] == -32700
            assert (await ws.rpc("server.info"))["role"] == "engineer"   # the same connection goes on
    run(over_websocket())


def test_a_program_with_errors_is_refused_with_file_line_col(server):
    job = server.upload("bad.wind", "home\nspeed 9000 dps\nbogus 1\n")
    assert job["state"] == "invalid" and job["check"]["ok"] is False and job["check"]["stage"] == "static"
    errors = job["check"]["errors"]
    assert [(e["file"], e["line"]) for e in errors] == [("bad.wind", 2), ("bad.wind", 3)]
    assert all(e["col"] >= 1 and e["message"] for e in errors)
    err = _error(server.call("job.start", {"job": job["id"]}))
    assert err["code"] == -32012 and err["data"]["errors"][0]["line"] == 2
    py = server.upload("py.wind", "__import__('os').system('touch /tmp/pwned')\n")
    assert py["check"]["ok"] is False and not Path("/tmp/pwned").exists()   # parsed, never evaluated
    refused = server.upload("refused.wind", "move x=10 mm\n")   # static ok, the dry run refuses (not homed)
    assert refused["check"]["stage"] == "dry_run" and refused["check"]["ok"] is False
    assert "refused" in refused["check"]["errors"][0]["message"]


def test_the_websocket_checks_its_origin(server):
    async def attempt(origin):
        try:
            async with Ws(server, origin=origin) as ws:
                return (await ws.rpc("server.info"))["role"]
        except Exception as exc:  # the handshake refused
            return f"refused: {getattr(exc, 'status', exc)}"
    assert run(attempt("http://evil.example")) == "refused: 403"
    assert run(attempt(server.base)) == "engineer"
    assert run(attempt(None)) == "engineer"                      # not a browser: no Origin
    code, out = server.post('{"jsonrpc": "2.0", "id": 1, "method": "server.info"}',
                            headers={"Origin": "http://evil.example"})
    assert code == 403


# ================================================================ manual commands
def test_manual_commands_meet_the_programs_interlocks_and_messages(server, tmp_path):
    server.wait_idle()
    err = _error(server.call("machine.tension_state", {"unit": "B", "state": "ACTIVE"}))
    assert err["code"] == -32010
    # the same command in a program, on `fogwind wind`: the same refusal, word for word
    (tmp_path / "p.wind").write_text("tension unit=B state=ACTIVE\n")
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    res = subprocess.run([sys.executable, "-m", "fogwind", "wind", "p.wind", "--no-dry-run", "--unattended",
                          "--out", "run"], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert res.returncode == 2
    cli_line = next(l for l in res.stderr.splitlines() if l.startswith("p.wind:1:1: "))
    assert err["message"].removeprefix("<manual>:1:1: ") == cli_line.removeprefix("p.wind:1:1: ")
    assert err["data"]["diagnostic"]["message"].startswith("tension: refused: ")
    assert server.rpc("machine.home", {"axes": "all"})["outcome"] == "completed"
    x0 = server.status("axes")["axes"]["x"]["position"]
    server.rpc("machine.jog", {"axis": "x", "distance_mm": 2.5})
    assert server.status("axes")["axes"]["x"]["position"] == pytest.approx(x0 + 2.5, abs=1e-3)
    assert server.rpc("machine.set_tension", {"unit": "A", "tension_g": 7.5})["outcome"] == "completed"
    assert server.status("units")["units"]["A"]["set_tension_g"] == 7.5
    low = _error(server.call("machine.set_tension", {"unit": "A", "tension_g": 0.1}))
    assert low["code"] == -32012 and "below the minimum 0.5 g" in low["message"]   # the command's own range check


# ================================================================ a run
def test_subscriptions_send_changed_fields_and_a_run_ends_in_a_complete_folder(server, short):
    """A whole run at --speed max seen through a subscription: each update names only fields that
    changed; applying them to the first status gives the status the server reports at the end."""
    text, spec = short
    job = server.upload("short.wind", text, spec)
    assert job["check"] == {"ok": True, "stage": "dry_run", "steps": 16, "errors": [], "more_errors": 0}

    async def watch():
        async with Ws(server) as ws:
            sub = await ws.rpc("status.subscribe", {"rate_hz": 10, "history": True})
            state = _flat(sub["status"])
            await ws.rpc("job.start", {"job": job["id"]})
            deadline = time.monotonic() + HANG_GUARD_S
            seen_running = False
            while time.monotonic() < deadline:
                await _sleep(0.05)
                while ws.updates:
                    upd = ws.updates.pop(0)
                    for k, v in _flat(upd["changes"]).items():
                        assert state.get(k) != v, f"{k} sent unchanged ({v!r})"
                        if v is None:
                            state.pop(k, None)
                        else:
                            state[k] = v
                    seen_running |= state.get("machine.state") == "running"
                if seen_running and state.get("job") is None and state.get("run.outcome"):
                    break
            final = (await ws.rpc("status.query"))["status"]
            return state, _flat(final), seen_running
    state, final, seen_running = run(watch())
    assert seen_running and state["run.outcome"] == "completed"
    steady = [k for k in final if not k.startswith(("machine.time_s", "machine.log", "machine.message",
                                                    "server.published_unix"))]
    assert {k: state.get(k) for k in steady} == {k: final[k] for k in steady}
    result = server.rpc("job.get", {"job": job["id"]})["result"]
    assert result["outcome"] == "completed" and result["completed"] == 16
    assert [r["layer"] for r in result["tension_by_layer"]] == [1, 2]
    got = server.rpc("runs.get", {"run": result["run"].split("/")[-1]})
    assert got["outcome"] == "completed" and got["summary"]["coil"]["layers_wound"] == [1, 2]
    code, _ = _get(server, got["report_url"])
    assert code == 200
    assert _get(server, got["report_url"], token=None)[0] == 401


def test_the_history_holds_the_displayed_signals_at_display_rate(server):
    server.wait_idle()
    hist = server.rpc("history.query", {"max_points": 20000})
    t = hist["t_s"]
    assert hist["rate_hz"] == 10.0 and len(t) > 500         # the short run: 73 s of machine time
    cells = [math.floor(x * 10.0 + 1e-9) for x in t]
    steps = [b - a for a, b in zip(cells, cells[1:])]
    assert min(steps) >= 1                                       # at most one sample per 0.1 s of machine time
    assert sum(1 for d in steps if d == 1) > 0.9 * len(steps)   # and while the machine ran, one in each
    for name in ("tension_A_g", "tension_B_g", "set_A_g", "dancer_A_mm", "shaft_dps"):
        assert len(hist[name]) == len(t)
    assert max(v for v in hist["shaft_dps"] if v is not None) > 50.0   # it wound
    late = server.rpc("history.query", {"since_t_s": t[-1] - 10.0})
    assert late["t_s"][0] >= t[-1] - 10.0 and len(late["t_s"]) <= 101


def test_the_cli_and_the_server_wind_the_same(server, short, tmp_path):
    """`fogwind wind --json` and a server job (same program, same seed) report the same run."""
    server.wait_idle()
    text, spec = short
    (tmp_path / "short.wind").write_text(text)
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    res = subprocess.run([sys.executable, "-m", "fogwind", "wind", "short.wind", "--out", "run", "--json",
                          "--unattended"], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    cli = json.loads(res.stdout)
    job = server.upload("short.wind", text, spec)
    server.rpc("job.start", {"job": job["id"]})
    server.wait("the job to end", lambda s: s["job"] is None and s["run"]["job"] == job["id"] and s["run"]["outcome"])
    srv = server.rpc("job.get", {"job": job["id"]})["result"]
    for key in ("outcome", "completed", "total", "errors", "machine_time_s", "tension_by_layer", "faults", "breaks"):
        assert srv[key] == cli[key], key
    assert srv["coil"] == cli["coil"]


def test_jobs_wait_in_the_queue_and_run_in_order(server, short):
    server.wait_idle()
    text, spec = short
    first, second = (server.upload(f"q{k}.wind", text, spec) for k in (1, 2))
    server.rpc("job.start", {"job": first["id"]})
    queued = server.rpc("job.start", {"job": second["id"]})
    assert queued["state"] in ("queued", "running")
    again = server.call("job.start", {"job": second["id"]})
    assert _error(again)["code"] == -32011 and "already" in again["error"]["message"]
    server.wait("both jobs", lambda s: all(j["state"] == "done" for j in s["jobs"]["list"]
                                           if j["id"] in (first["id"], second["id"])) and s["job"] is None)
    runs = {r["id"]: r for r in server.rpc("runs.list")["runs"]}
    done = [server.rpc("job.get", {"job": j["id"]}) for j in (first, second)]
    assert [d["outcome"] for d in done] == ["completed", "completed"] and done[0]["run"] != done[1]["run"]
    assert runs[done[0]["run"]]["created_utc"] <= runs[done[1]["run"]]["created_utc"]


# ================================================================ run control (paced)
def test_pause_within_a_layer_step_run_to_resume_and_abort(make_server, short):
    srv = make_server(speed="10")
    text, spec = short
    job = srv.upload("short.wind", text, spec)
    srv.rpc("job.start", {"job": job["id"]})
    st = srv.wait("layer 1 winding", lambda s: s["run"]["layer"] == 1 and (s["run"]["layer_turns_done"] or 0) > 0.5)
    srv.rpc("job.pause")
    st = srv.wait("the pause", lambda s: s["machine"]["state"] == "paused")
    assert st["interpreter"]["command"] == "layer" and st["interpreter"]["reason"] == "paused"
    assert 0.5 < st["run"]["layer_turns_done"] < st["run"]["layer_turns"] == 8     # held within the layer
    assert st["machine"]["shaft"]["speed_dps"] == 0.0 and st["units"]["A"]["state"] == "ACTIVE"
    layer_line = st["interpreter"]["main_line"]
    assert text.splitlines()[layer_line - 1].startswith("layer index=1")
    with pytest.raises(RpcFailed) as again:
        srv.rpc("job.pause")
    assert again.value.error["code"] == -32011
    # step: the rest of the layer, then wait before the next command (single mode)
    srv.rpc("job.step")
    st = srv.wait("the step", lambda s: s["machine"]["state"] == "paused" and s["interpreter"]["step"] > st["interpreter"]["step"])
    assert st["interpreter"]["mode"] == "single" and st["interpreter"]["command"] == "checkpoint"
    assert st["interpreter"]["main_line"] == layer_line + 1
    # run to layer 2's line (the checkpoint first), then resume and abort
    layer2 = next(i for i, l in enumerate(text.splitlines(), start=1) if l.startswith("layer index=2"))
    bad = srv.call("job.run_to", {"line": 2})
    assert bad["error"]["code"] == -32602 and "is a comment" in bad["error"]["message"]
    srv.rpc("job.run_to", {"line": layer2})
    st = srv.wait("run to layer 2", lambda s: s["machine"]["state"] == "paused" and s["interpreter"]["main_line"] == layer2
                  and s["interpreter"]["command"] == "layer")
    assert st["interpreter"]["reason"] == f"reached line {layer2}"
    srv.rpc("job.resume")
    srv.wait("running again", lambda s: s["machine"]["state"] == "running" and s["interpreter"]["mode"] == "automatic")
    srv.rpc("job.abort")
    st = srv.wait_idle()
    assert st["run"]["outcome"] == "aborted" and st["units"]["A"]["state"] == "OFF" and st["units"]["B"]["state"] == "OFF"
    got = srv.rpc("runs.get", {"run": st["run"]["id"]})
    assert got["outcome"] == "aborted" and got["report"] is True
    assert got["summary"]["coil"]["layers_wound"] == [1]


def test_the_emergency_stop_is_always_accepted(make_server, short):
    srv = make_server(speed="10")
    assert srv.rpc("machine.estop") == {"accepted": True}          # idle
    st = srv.wait("the e-stop", lambda s: s["machine"]["state"] == "estop")
    fault = st["machine"]["fault"]
    assert fault["kind"] == "emergency_stop" and "emergency stop was pressed" in fault["what_happened"]
    assert "home" in fault["what_to_do"] and not any(a["enabled"] for a in st["axes"].values())
    assert srv.rpc("machine.estop") == {"accepted": True}          # again, while stopped
    refused = srv.call("machine.home", {})["error"]
    assert refused["code"] == -32010 and "emergency stop active (clear faults first)" in refused["message"]
    assert srv.rpc("machine.clear_faults") == {"cleared": True}
    assert srv.status("machine")["machine"]["state"] == "idle"
    srv.rpc("machine.home")   # the stop took the axes' home: no job starts before they are homed
    text, spec = short
    job = srv.upload("short.wind", text, spec)
    srv.rpc("job.start", {"job": job["id"]})
    srv.wait("winding", lambda s: s["run"]["layer"] == 1 and (s["run"]["layer_turns_done"] or 0) > 0.2)
    assert _error(srv.call("machine.home", {}))["code"] == -32011   # no manual commands while a job runs
    assert srv.rpc("machine.estop") == {"accepted": True}          # while winding
    st = srv.wait_idle()
    assert st["machine"]["state"] == "estop" and st["run"]["outcome"] == "fault"
    assert st["machine"]["shaft"]["speed_dps"] == 0.0 and {u["state"] for u in st["units"].values()} == {"OFF"}
    result = srv.rpc("job.get", {"job": job["id"]})["result"]
    (fault,) = result["faults"]
    assert fault["kind"] == "emergency_stop" and fault["within_bound"] and fault["safe_state"]["brakes_on"]
    # and while paused: it stops the run there
    srv.rpc("machine.clear_faults")
    srv.rpc("machine.home")
    job = srv.upload("short.wind", text, spec)
    srv.rpc("job.start", {"job": job["id"], "mode": "single"})
    srv.wait("the first question", lambda s: s["machine"]["state"] == "paused")
    srv.rpc("machine.estop")
    st = srv.wait_idle()
    assert st["machine"]["state"] == "estop" and st["run"]["outcome"] == "fault"
    # the machine's life counters: two runs ended without a coil, three emergency stops
    assert st["machine"]["counters"] | {"machine_time_s": 0} == {"coils_wound": 0, "coils_aborted": 2, "faults": 3,
                                                                 "machine_time_s": 0}


# ================================================================ stopping, killing, resuming
def test_sigterm_stops_cleanly_with_the_run_folder_closed(make_server, short):
    srv = make_server(speed="1")
    text, spec = short
    job = srv.upload("short.wind", text, spec)
    srv.rpc("job.start", {"job": job["id"]})
    st = srv.wait("winding", lambda s: s["run"]["layer"] == 1 and (s["run"]["layer_turns_done"] or 0) > 0.2
                  and s["machine"]["shaft"]["speed_dps"] > 10)
    run_id = st["run"]["id"]
    assert srv.stop(signal.SIGTERM) == 0
    lines = [l.removeprefix("fogwind serve: ") for l in srv.lines]
    start = next(i for i, l in enumerate(lines) if l.startswith("SIGTERM: stopping"))
    steps = lines[start:]
    # each step as it happened, in order: the abort asked for, the machine held and safe (before the
    # report is written), the run folder closed, the machine's safe state, the end
    want = [f"aborting job {job['id']} (short.wind) at its next safe point",
            f"job {job['id']}: aborted at machine time", "writing run ",
            f"run {run_id} closed: outcome aborted, report.html written",
            "the machine is in its safe state: shaft at 0 dps, unit A OFF, unit B OFF",
            f"aborted job {job['id']} (short.wind); run folder {run_id} closed; the machine is in its safe state",
            "stopped"]
    at = [next(i for i, l in enumerate(steps) if w in l) for w in want]
    assert at == sorted(at), steps
    held = steps[at[1]]
    assert "shaft at 0 dps" in held and "unit A OFF" in held and "s after the signal)" in held, held
    assert steps[-1] == "stopped" and "Traceback" not in "\n".join(srv.err)
    folder = srv.state / "runs" / run_id
    meta = json.loads((folder / "run.json").read_text())
    assert meta["outcome"]["status"] == "aborted" and (folder / "report.html").is_file()
    assert (folder / "summary.json").is_file()


def test_a_killed_server_offers_to_resume_and_the_old_session_still_works(make_server, short):
    srv = make_server(speed="10")
    text, spec = short
    job = srv.upload("short.wind", text, spec)
    srv.rpc("job.start", {"job": job["id"]})
    srv.wait("the first checkpoint", lambda s: s["run"]["last_checkpoint"] == "layer 1", every=0.02)
    run_id = srv.status("run")["run"]["id"]
    session = srv.token
    srv.kill()                                                          # SIGKILL mid-wind
    meta = json.loads((srv.state / "runs" / run_id / "run.json").read_text())
    assert meta["outcome"] is None
    again = make_server(speed="max", state=srv.state)
    out = "\n".join(again.lines)
    assert f"run {run_id} was cut short" in out and "resume it from checkpoint 'layer 1'" in out
    st = again.status()
    (offer,) = st["resumable"]
    assert offer["id"] == run_id and offer["checkpoint"] == "layer 1"
    assert again.rpc("status.query", {"fields": ["machine"]}, token=session)   # the console's cookie goes on working
    resumed = again.rpc("runs.resume", {"run": run_id})
    assert resumed["resume_of"].endswith(run_id)
    st = again.wait("the resumed run's start", lambda s: s["run"]["job"] == resumed["id"], every=0.01)
    assert st["resumable"] == []                                        # no offer to resume the run going on
    st = again.wait("the resumed run", lambda s: s["job"] is None and s["run"]["job"] == resumed["id"] and s["run"]["outcome"])
    assert st["run"]["outcome"] == "completed" and st["resumable"] == []
    # its progress counts the whole coil: layer 1 (wound before the kill) and layer 2
    assert st["run"]["turns_total"] == 15 and st["run"]["progress"] == 1.0 and st["run"]["turns"] == 15.0
    result = again.rpc("job.get", {"job": resumed["id"]})["result"]
    assert result["outcome"] == "completed" and result["coil"]["layers_wound"] == [1, 2]
    (brk,) = result["breaks"]
    assert brk["checkpoint"] == "layer 1" and brk["previous_outcome"] == "killed"


# ================================================================ helpers
def _flat(obj, prefix=""):
    from fogwind.server.status import flatten

    return flatten(obj, prefix)


async def _sleep(s):
    import asyncio

    await asyncio.sleep(s)


def _get(server: Server, path: str, token: str | None = "default"):
    import urllib.error
    import urllib.request

    tok = server.token if token == "default" else token
    req = urllib.request.Request(server.base + path, headers={"Authorization": f"Bearer {tok}"} if tok else {})
    try:
        with urllib.request.urlopen(req, timeout=HANG_GUARD_S) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


def test_gains_are_accepted_by_the_command_line_the_api_and_fogwind_check(server, tmp_path, capsys):
    from fogwind.cli import main

    assert server.rpc("machine.command", {"line": "gains unit=A kp=2"})["outcome"] == "completed"
    assert server.rpc("machine.set_gains", {"unit": "B", "kp": 2.0, "ki": 0.5})["outcome"] == "completed"
    bad = server.call("machine.command", {"line": "gains unit=A kp=-1"})["error"]
    assert bad["code"] in (-32010, -32012) and "kp" in bad["message"]      # a bad value is still refused
    program = tmp_path / "gains.wind"
    program.write_text("gains unit=A kp=2 ki=0.5\n")
    assert main(["check", str(program)]) == 0, capsys.readouterr()


def test_small_defects_login_coil_counting_spec_lookup_and_the_audit_line(server, make_server):
    short_bad = server.call("auth.login", {"token": "abc"}, token=None)["error"]
    assert short_bad["code"] == -32001 and short_bad["data"]["field"] == "params.token"
    # a program that winds no layer is no coil
    before = server.status("machine")["machine"]["counters"]
    job = server.upload("nolayers.wind", "home\ntension unit=A state=OFF\n")
    server.rpc("job.start", {"job": job["id"]})
    st = server.wait_idle()
    assert st["run"]["outcome"] == "completed"
    after = st["machine"]["counters"]
    assert (after["coils_wound"], after["coils_aborted"]) == (before["coils_wound"], before["coils_aborted"])
    # the audit line of an upload names it, not its whole text
    long_text = "home\n" + "".join(f"# comment line {k}\n" for k in range(200))
    server.upload("long.wind", long_text)
    (line,) = [l for l in server.err + server.lines if "job.upload from" in l and "long.wind" in l]
    assert "comment line 199" not in line and "lines: 'home'" in line and len(line) < 400, line
    # a '# coil spec:' file that is not beside the program is an error naming the line, even when the
    # server's working directory has a file of that path
    srv = make_server(speed="max", cwd=ROOT)
    text = (ROOT / "examples" / "strategic_quadrupole.wind").read_text().replace(
        "# coil spec: strategic_quadrupole.toml", "# coil spec: examples/strategic_quadrupole.toml")
    assert (ROOT / "examples" / "strategic_quadrupole.toml").is_file()
    got = srv.upload("quad.wind", text, check=True)
    assert got["check"]["ok"] is False and got["state"] == "invalid"
    (err,) = got["check"]["errors"]
    assert "quad.wind:7:" in err["message"] and "examples/strategic_quadrupole.toml" in err["message"] \
        and "not there" in err["message"]


def test_a_new_login_link_from_the_command_line_without_a_restart(make_server, tmp_path):
    srv = make_server(speed="max")
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}

    def link(state, role):
        return subprocess.run([sys.executable, "-m", "fogwind", "serve", "--state", str(state), "--login-link", role],
                              capture_output=True, text=True, env=env, timeout=120)

    out = link(srv.state, "viewer")
    assert out.returncode == 0, out.stderr
    url = out.stdout.split()[1]
    assert url.startswith(srv.base + "/?token=") and "role viewer" in out.stdout
    token = url.split("token=", 1)[1]
    got = srv.rpc("auth.login", {"token": token}, token=None)
    assert got["role"] == "viewer" and srv.rpc("status.query", token=got["session"])["status"]["machine"]["state"]
    again = srv.call("auth.login", {"token": token}, token=None)["error"]      # good once
    assert again["code"] == -32001
    assert link(srv.state, "boss").returncode == 2
    none = link(tmp_path / "nothing-here", "operator")
    assert none.returncode == 2 and "no fogwind serve is running on it" in none.stderr and "Traceback" not in none.stderr
    assert srv.stop() == 0 and not (srv.state / "server.json").exists()


def test_a_fault_injected_at_idle_strikes_and_says_so(server):
    out = server.call("machine.command", {"line": "fault kind=fiber_break"})
    err = out["error"]
    assert err["code"] == -32015 and err["data"]["fault"]["kind"] == "fiber_break", out
    st = server.status("machine")["machine"]
    assert st["state"] == "fault" and st["fault"]["kind"] == "fiber_break" and "fiber broke" in st["fault"]["what_happened"]
    assert server.rpc("machine.clear_faults") == {"cleared": True}
    assert server.status("machine")["machine"]["state"] == "idle"

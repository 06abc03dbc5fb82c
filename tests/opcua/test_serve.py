"""``fogwind serve --backend opcua://...``: the console operates a controller (a ``fogwind softplc``
process on 127.0.0.1) instead of its own twin. A real server on loopback, driven through its JSON-RPC
API as the console drives it: jobs run to the end with the twin-backed server's event sequence,
manual commands, the emergency stop, pause within a layer over OPC UA, and the soft PLC killed
mid-run: a fault with advice, the server alive, the run resumed once the controller is back."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.opcua.conftest import free_port
from tests.opcua.test_wind import STAT_KEYS, TOLERANCE, _sequence
from tests.server.harness import RpcFailed, Server, short_program
from tests.hang_guard import HANG_GUARD_S

DEADLINE_S = HANG_GUARD_S


@pytest.fixture
def make_server(tmp_path):
    made: list[Server] = []

    def make(name: str, *extra: str, speed: str = "max") -> Server:
        srv = Server(tmp_path / name / "state", speed=speed, extra=extra)
        made.append(srv)
        return srv

    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    yield make
    for srv in made:
        if srv.proc.poll() is None:
            srv.stop()


def _run_to_end(srv: Server, text: str) -> tuple[dict, Path]:
    job = srv.upload("short.wind", text)
    srv.rpc("job.start", {"job": job["id"]})
    srv.wait("the job to end", lambda s: s["job"] is None and s["run"]["job"] == job["id"] and s["run"]["outcome"],
             DEADLINE_S)
    result = srv.rpc("job.get", {"job": job["id"]})["result"]
    return result, Path(result["run"])


def test_a_job_on_the_controller_runs_as_on_the_twin(make_server, plc_process, tmp_path):
    text, _ = short_program(tmp_path)
    plc = plc_process(None, "--speed", "max")
    twin_srv = make_server("a")
    hard_srv = make_server("b", "--backend", plc.url)
    assert any(f"machine: controller {plc.url}" in line for line in hard_srv.lines)
    st = hard_srv.status()
    assert st["machine"]["state"] == "idle" and st["machine"]["powered"] is True   # the controller's state
    assert st["server"]["speed"] == "controller"

    a, run_a = _run_to_end(twin_srv, text)
    b, run_b = _run_to_end(hard_srv, text)
    assert (a["outcome"], a["completed"], a["total"]) == (b["outcome"], b["completed"], b["total"]) == \
        ("completed", a["total"], a["total"])
    assert _sequence(run_a) == _sequence(run_b)
    assert json.loads((run_b / "run.json").read_text())["parameters"]["backend"] == plc.url
    for ra, rb in zip(a["tension_by_layer"], b["tension_by_layer"], strict=True):
        assert (ra["layer"], ra["unit"]) == (rb["layer"], rb["unit"])
        for key in STAT_KEYS:
            assert abs(rb[key] - ra[key]) <= TOLERANCE * abs(ra[key]), (ra["layer"], key, ra[key], rb[key])
    st = hard_srv.status()
    assert st["run"]["turns"] == pytest.approx(15, abs=0.05) and st["run"]["progress"] == 1.0
    assert st["units"]["A"]["state"] == "OFF"
    hist = hard_srv.rpc("history.query", {})
    assert len(hist["t_s"]) > 10   # the controller's signal blocks reached the console's history

    # manual commands go to the controller, refused there with the twin's message
    out = hard_srv.rpc("machine.command", {"line": "tension unit=A state=PASSIVE"})
    assert out["outcome"] == "completed"
    hard_srv.wait("A passive", lambda s: s["units"]["A"]["state"] == "PASSIVE", 30)
    refused = hard_srv.call("machine.command", {"line": "tension unit=B state=RIDE_ACTIVE"})["error"]
    twin_refused = twin_srv.call("machine.command", {"line": "tension unit=B state=RIDE_ACTIVE"})["error"]
    assert refused["code"] == twin_refused["code"] == -32010
    assert refused["message"] == twin_refused["message"]

    # the emergency stop, idle, on the controller; cleared there
    assert hard_srv.rpc("machine.estop") == {"accepted": True}
    st = hard_srv.wait("the e-stop", lambda s: s["machine"]["state"] == "estop", DEADLINE_S)
    assert st["machine"]["fault"]["kind"] == "emergency_stop"
    assert {u["state"] for u in st["units"].values()} == {"OFF"}
    assert hard_srv.rpc("machine.clear_faults") == {"cleared": True}
    hard_srv.wait("idle again", lambda s: s["machine"]["state"] == "idle", 30)


def _winding_layer_1(make_server, plc_process, tmp_path, turns: float):
    """A server on a soft PLC at 10x real time, its job winding layer 1 past ``turns``: (server, job)."""
    text, _ = short_program(tmp_path)
    plc = plc_process(None, "--speed", "10")
    srv = make_server("a", "--backend", plc.url)
    job = srv.upload("short.wind", text)
    srv.rpc("job.start", {"job": job["id"]})
    srv.wait("layer 1 winding", lambda s: s["run"]["layer"] == 1 and (s["run"]["layer_turns_done"] or 0) > turns,
             DEADLINE_S)
    return srv, job


def test_pause_within_a_layer_and_resume_on_the_controller(make_server, plc_process, tmp_path):
    srv, job = _winding_layer_1(make_server, plc_process, tmp_path, 0.5)
    srv.rpc("job.pause")
    st = srv.wait("the pause", lambda s: s["machine"]["state"] == "paused", DEADLINE_S)
    assert st["interpreter"]["command"] == "layer" and st["interpreter"]["reason"] == "paused"
    assert 0.5 < st["run"]["layer_turns_done"] < st["run"]["layer_turns"] == 8     # held within the layer
    st = srv.wait("the shaft at rest", lambda s: s["machine"]["shaft"]["speed_dps"] == 0.0, 30)
    assert st["units"]["A"]["state"] == "ACTIVE"
    srv.rpc("job.resume")
    st = srv.wait("the job to end", lambda s: s["job"] is None and s["run"]["outcome"], DEADLINE_S)
    assert st["run"]["outcome"] == "completed"
    result = srv.rpc("job.get", {"job": job["id"]})["result"]
    events = [json.loads(line) for line in (Path(result["run"]) / "events.jsonl").read_text().splitlines()]
    kinds = [e["kind"] for e in events]
    assert "program.pause" in kinds and "program.resume" in kinds
    assert kinds.index("program.pause") < kinds.index("program.resume") < kinds.index("checkpoint")
    assert st["run"]["turns"] == pytest.approx(15, abs=0.05)   # the held layer wound its turns left, no more


@pytest.mark.slow
def test_the_soft_plc_killed_mid_run_then_back_the_run_resumes(make_server, plc_process, tmp_path):
    text, _ = short_program(tmp_path)
    port = free_port()
    plc = plc_process(port, "--speed", "10")
    srv = make_server("a", "--backend", plc.url)
    job = srv.upload("short.wind", text)
    srv.rpc("job.start", {"job": job["id"]})
    srv.wait("layer 1's checkpoint, then layer 2 winding", lambda s: s["run"]["last_checkpoint"] == "layer 1"
             and s["run"]["layer"] == 2, DEADLINE_S)
    plc.kill()
    st = srv.wait("the fault", lambda s: s["job"] is None and s["run"]["outcome"], DEADLINE_S)
    assert st["run"]["outcome"] == "fault" and st["machine"]["state"] == "fault"
    fault = st["machine"]["fault"]
    assert fault["kind"] == "link_lost"
    assert "watchdog" in fault["what_happened"] and "resume" in fault["what_to_do"].lower()
    assert srv.proc.poll() is None   # the server lives on
    with pytest.raises(RpcFailed) as refused:
        srv.rpc("machine.command", {"line": "home"})
    assert "link to the controller" in refused.value.error["message"]

    plc_process(port, "--speed", "max")   # a fresh controller on the same address
    srv.wait("connected again", lambda s: s["machine"]["state"] == "idle", DEADLINE_S)
    run_id = st["run"]["id"]
    resumed = srv.rpc("runs.resume", {"run": run_id})
    st = srv.wait("the resumed run", lambda s: s["job"] is None and s["run"]["job"] == resumed["id"]
                  and s["run"]["outcome"], DEADLINE_S)
    assert st["run"]["outcome"] == "completed"
    got = srv.rpc("runs.get", {"run": run_id})
    assert got["outcome"] == "completed" and got["summary"]["coil"]["layers_wound"] == [1, 2]


def test_the_emergency_stop_while_the_controller_winds(make_server, plc_process, tmp_path):
    srv, job = _winding_layer_1(make_server, plc_process, tmp_path, 0.2)
    assert srv.rpc("machine.estop") == {"accepted": True}
    st = srv.wait_idle(DEADLINE_S)
    assert st["machine"]["state"] == "estop" and st["run"]["outcome"] == "fault"
    st = srv.wait("the controller's safe state", lambda s: s["machine"]["shaft"]["speed_dps"] == 0.0
                  and {u["state"] for u in s["units"].values()} == {"OFF"}, 30)
    assert not any(a["enabled"] for a in st["axes"].values())
    result = srv.rpc("job.get", {"job": job["id"]})["result"]
    (fault,) = result["faults"]
    assert fault["kind"] == "emergency_stop" and fault["safe_state"]["brakes_on"]
    assert st["run"]["turns"] < 8   # stopped within layer 1


def test_a_jobs_check_on_the_controller_uses_its_machine_configuration(make_server, plc_process, tmp_path):
    from tests.opcua.test_configuration import SPEED_REFUSAL, _slow_machine

    text, _ = short_program(tmp_path)
    plc = plc_process(None, "--speed", "max", "--machine", str(_slow_machine(tmp_path)))
    srv = make_server("a", "--backend", plc.url)
    job = srv.upload("short.wind", text)
    assert job["check"]["ok"] is False
    assert [f"{e['line']}:{e['col']}: {e['message']}" for e in job["check"]["errors"]] == [SPEED_REFUSAL]
    refused = srv.call("job.start", {"job": job["id"]})["error"]
    assert "has errors; nothing was started" in refused["message"]

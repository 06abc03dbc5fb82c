"""The emergency stop's latency with a long program check in flight on the same websocket.

Starts a real ``fogwind serve --speed 1`` (real time) on 127.0.0.1 and prints (no figure is
asserted). Each try: ``tests/server/data/short.wind`` winds (its first layer turning); on ONE
websocket the strategic quadrupole (``examples/strategic_quadrupole.wind``, its coil spec
beside it) is uploaded with its check in flight (the job's state ``checking``: tens of seconds
of CPU in the check's worker process); then ``machine.estop`` is sent on that same websocket
and timed from its send (wall clock, loopback) to

- its answer (``{"accepted": true}``);
- the first ``status.update`` (a subscription of that websocket at 20 Hz) with
  ``machine.state == "estop"`` (the machine has carried the stop out: both units OFF, the
  shaft braking);
- the first update with the shaft at rest too (``machine.shaft.speed_dps == 0``). The twin's
  own braking from 90 dps (``fault.safe_s - fault.t_s``, machine time) is printed beside it:
  the twin computes a stop ahead of the wall clock, so this is when the twin has stopped,
  not when a real shaft would be at rest.

A try counts only if the upload was still unanswered when the machine had stopped (the check
was really in flight); the check runs on across tries (one upload keeps the check worker busy
for several tries; another is sent when it answers). The peers from the same run: the same
stop with no check in flight (``--baseline`` tries). Medians and worst cases are printed; the
issue's target is under 0.2 s to the machine's state and shaft stopped.

    python benchmarks/estop_latency.py [--tries 20] [--baseline 5]
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.server.harness import SHORT, Server, Ws  # noqa: E402
from tests.server.test_estop import quadrupole_upload  # noqa: E402

DEADLINE_S = 600.0


async def _status(ws: Ws, *fields: str) -> dict:
    return (await ws.rpc("status.query", {"fields": list(fields)}))["status"]


async def _winding(ws: Ws, job: str) -> None:
    """Clear the last stop (and home), start the short wind (job ``job``, checked once), return
    once its first layer turns."""
    st = await _status(ws, "machine")
    if st["machine"]["state"] in ("estop", "fault"):
        await ws.rpc("machine.clear_faults")
        await ws.rpc("machine.home")   # the axes lost their home with the stop: no job starts before
    await ws.rpc("job.start", {"job": job})
    while True:
        st = await _status(ws, "run", "machine")
        if st["run"]["layer"] == 1 and (st["run"]["layer_turns_done"] or 0) > 0.3 \
                and st["machine"]["shaft"]["speed_dps"] > 30:
            return
        await asyncio.sleep(0.05)


async def _one_stop(ws: Ws, job: str) -> dict:
    """One stop of the winding machine: the three latencies [s]."""
    await _winding(ws, job)
    ws.updates.clear()
    sent = time.monotonic()
    answer = await ws.call("machine.estop")
    answered = time.monotonic()
    assert answer.get("result") == {"accepted": True}, answer

    state_at = rest_at = None
    end = time.monotonic() + DEADLINE_S
    while rest_at is None and time.monotonic() < end:
        speed, state = None, None
        for u in ws.updates:
            machine = u.get("changes", {}).get("machine", {})
            state = machine.get("state", state)
            speed = machine.get("shaft", {}).get("speed_dps", speed)
            if state == "estop" and state_at is None:
                state_at = u["_received"]
            if state_at is not None and speed == 0.0 and rest_at is None:
                rest_at = u["_received"]
        await asyncio.sleep(0.01)
    if rest_at is None:
        raise SystemExit("estop_latency: the machine did not come to rest")
    fault = (await _status(ws, "machine"))["machine"]["fault"] or {}
    braking = (fault["safe_s"] - fault["t_s"]) if fault.get("safe_s") is not None and fault.get("t_s") is not None \
        else float("nan")
    # the run ends with the fault (its folder closed) before the next try
    while (await _status(ws, "job"))["job"] is not None:
        await asyncio.sleep(0.05)
    return {"answer": answered - sent, "state": state_at - sent, "rest": rest_at - sent, "braking": braking}


async def bench(tries: int, baseline: int) -> None:
    state = Path(tempfile.mkdtemp(prefix="estop-bench-")) / "state"
    srv = Server(state, speed="1")
    job_text = SHORT.read_text()
    loaded: list[dict] = []
    idle: list[dict] = []
    checks = 0
    try:
        async with Ws(srv) as ws:
            await ws.rpc("status.subscribe", {"fields": ["machine.state", "machine.shaft.speed_dps"], "rate_hz": 20})
            job = (await ws.rpc("job.upload", {"name": "short.wind", "text": job_text}))["id"]
            for _ in range(baseline):
                idle.append(await _one_stop(ws, job))
            upload = None
            while len(loaded) < tries:
                if upload is None or upload.done():
                    checks += 1
                    upload = asyncio.ensure_future(ws.call("job.upload", quadrupole_upload(f"q{checks}.wind"),
                                                           timeout=DEADLINE_S))
                    name = f"q{checks}.wind"
                    while True:
                        jobs = (await _status(ws, "jobs"))["jobs"]["list"]
                        if any(j["name"] == name and j["state"] == "checking" for j in jobs):
                            break
                        await asyncio.sleep(0.02)
                got = await _one_stop(ws, job)
                if not upload.done():   # the check was in flight from before the stop until after it
                    loaded.append(got)
                    print(f"  try {len(loaded):2d} (check {checks}): answer {got['answer'] * 1e3:6.1f} ms, "
                          f"state estop {got['state'] * 1e3:6.1f} ms, shaft at rest {got['rest'] * 1e3:6.1f} ms "
                          f"(braking {got['braking'] * 1e3:5.1f} ms)", flush=True)
            if upload is not None:
                await upload
    finally:
        srv.stop()

    def line(name: str, rows: list[dict]) -> str:
        parts = []
        for key in ("answer", "state", "rest", "braking"):
            xs = [r[key] * 1e3 for r in rows]
            parts.append(f"{key} median {statistics.median(xs):6.1f} ms, worst {max(xs):6.1f} ms")
        return f"{name:<28} ({len(rows):2d} tries): " + "; ".join(parts)

    print("E-STOP latency, fogwind serve --speed 1, from machine.estop sent on the websocket to: its answer; the "
          "first status.update with machine.state estop; the first with the shaft at rest too "
          "(subscription at 20 Hz: up to 50 ms of that is the update's period); braking: the twin's own time "
          "from the stop's detection to its safe state (fault t_s to safe_s, machine time: the twin computes a "
          "stop ahead of the wall clock, so 'rest' is when the twin has computed it, not a real shaft's)")
    if idle:
        print(line("no check in flight", idle))
    print(line("quadrupole check in flight", loaded))
    print(f"({checks} quadrupole checks were uploaded on the same websocket; each was in flight through its tries)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tries", type=int, default=20, help="stops with a check in flight")
    ap.add_argument("--baseline", type=int, default=5, help="stops with no check in flight (the peers)")
    args = ap.parse_args()
    asyncio.run(bench(args.tries, args.baseline))


if __name__ == "__main__":
    main()

"""Load on the machine server: does serving 20 clients slow the machine, and how fresh is their status?

Starts real ``fogwind serve`` processes on 127.0.0.1 and prints (no figure is asserted):

1. **Progress per CPU-second at --speed max.** The example 1 km quadrupole's first
   ``--layers`` layers of half A (no swap) run to the program's last line (``job.start
   run_to``: it stops there, the layers wound, before the summary), once with one observer (a websocket
   subscribed to three fields) and once with ``--clients`` more websocket clients, each
   subscribed to everything (every status field and the history, ``--rate-hz`` updates a
   second: 10, the console's and the API's default; at most 20). Progress = machine seconds wound per CPU second of the server
   process (user + system, from psutil) between the job's start and its stop at the line;
   the drop is how much the clients cost (the issue's target: at most 10 %). A first run
   (not counted) warms up; the runs alternate; the medians are printed, and every run
   (the machine is shared: expect several percent of noise).
2. **Status latency at --speed 1.** While ``tests/server/data/short.wind`` winds in real time with the
   same clients subscribed: each time the interpreter starts a command the status gets
   ``interpreter.started_unix`` (the wall time of that change); latency = its arrival at a
   client minus that (same clock, loopback), over every client and command. Also the age
   of every update's status (``server.published_unix``, when the machine thread published
   it) on arrival. Also the round trip of a manual command (``machine.set_tension`` on the
   idle machine, one every 0.2 s: longer than a subscription's period) to the update that
   shows it. Median, 95th percentile and maximum
   (the issue's target: a status change reaches a client within 100 ms).

Bounded: a fixed number of clients, runs stopped at a line or after ``--latency-s``
seconds, every wait with a deadline; loopback only.

    python benchmarks/serve_load.py [--clients 20] [--rate-hz 10] [--layers 3] [--repeat 1] [--latency-s 15]
"""

from __future__ import annotations

import argparse
import asyncio
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.server.harness import Server, Ws, short_program  # noqa: E402

EXAMPLE = ROOT / "examples" / "strategic_quadrupole.wind"
DEADLINE_S = 600.0


def progress_program(layers: int) -> str:
    """The example 1 km quadrupole's set-up and its first ``layers`` layers of half A (100 and 99
    turns at 34 dps, radii growing), each with its checkpoint, no swap; then unit A to OFF.
    No coil spec: the machine winds the program's turns."""
    lines = EXAMPLE.read_text().splitlines()
    head = [l for l in lines[:lines.index("call start active=A") + 1] if not l.startswith("# coil spec:")]
    body = []
    for i, line in enumerate(lines):
        if line.startswith("layer ") and " unit=A " in line and len(body) < 2 * layers:
            body += [line, lines[i + 1]]          # the layer and its checkpoint
    return "\n".join(head + body + ["tension unit=A state=OFF", ""])


def _cpu_s(pid: int) -> float:
    import psutil

    t = psutil.Process(pid).cpu_times()
    return t.user + t.system


RATE_HZ = 10.0   # the clients' update rate (--rate-hz; the console's, and the API's default)


async def _subscribed(server: Server, n: int, everything: bool) -> list[Ws]:
    clients = []
    for _ in range(n):
        ws = Ws(server)
        await ws.__aenter__()
        params = {"rate_hz": RATE_HZ, "history": True} if everything else \
            {"rate_hz": 2, "fields": ["machine.state", "run.machine_time_s", "server.published_unix"]}
        await ws.rpc("status.subscribe", params)
        clients.append(ws)
    return clients


async def _close(clients: list[Ws]) -> None:
    for ws in clients:
        await ws.__aexit__(None, None, None)


async def _progress_run(server: Server, job: str, line: int, clients: int) -> dict:
    """Machine seconds per server CPU second from the job's start to its stop at ``line``."""
    observer = (await _subscribed(server, 1, everything=False))[0]
    crowd = await _subscribed(server, clients, everything=True)
    cpu0, wall0 = _cpu_s(server.proc.pid), time.monotonic()
    try:
        await observer.rpc("job.start", {"job": job, "run_to": str(line)})
        deadline, started = time.monotonic() + DEADLINE_S, False
        while time.monotonic() < deadline:
            st = (await observer.rpc("status.query", {"fields": ["machine.state", "run", "job"]}))["status"]
            started |= st.get("job") == job
            if started and st["machine"]["state"] == "paused":
                break
            if started and st.get("job") is None:
                raise SystemExit(f"the run ended ({st['run']['outcome']}) before its line {line}")
            await asyncio.sleep(0.05)
        else:
            raise SystemExit("the run did not reach its line in time")
    except BaseException:
        await _close(crowd + [observer])
        raise
    cpu1, wall1 = _cpu_s(server.proc.pid), time.monotonic()
    machine_s = st["run"]["machine_time_s"]   # the run's own machine time (each job starts at 0)
    updates = sum(len(ws.updates) for ws in crowd)
    await observer.rpc("job.abort")
    while (await observer.rpc("status.query", {"fields": ["job"]}))["status"].get("job") is not None:
        await asyncio.sleep(0.1)
    await _close(crowd + [observer])
    return {"machine_s": machine_s, "cpu_s": cpu1 - cpu0, "wall_s": wall1 - wall0,
            "per_cpu_s": machine_s / (cpu1 - cpu0), "updates": updates}


def progress(clients: int, layers: int, repeat: int) -> dict:
    text = progress_program(layers)
    stop = len(text.splitlines())   # the last line (unit A to OFF): the run stops before it, its layers wound
    rows: dict[str, list[dict]] = {"alone": [], "clients": []}
    with tempfile.TemporaryDirectory() as tmp:
        server = Server(Path(tmp) / "state", speed="max")
        try:
            job = server.upload("progress.wind", text)
            assert job["check"]["ok"], job["check"]
            asyncio.run(_progress_run(server, job["id"], stop, 0))   # warm-up, not counted
            for _ in range(repeat):
                for name, n in (("alone", 0), ("clients", clients)):
                    rows[name].append(asyncio.run(_progress_run(server, job["id"], stop, n)))
        finally:
            server.stop()
    med = {k: statistics.median(r["per_cpu_s"] for r in v) for k, v in rows.items()}
    return {"layers": layers, "stop_line": stop, "rows": rows, "per_cpu_s": med,
            "drop_pct": 100.0 * (1.0 - med["clients"] / med["alone"])}


async def _latency_run(server: Server, clients: int, seconds: float, job: str) -> dict:
    crowd = await _subscribed(server, clients, everything=True)
    # the round trip of a manual command on the idle machine, seen by a subscriber
    trips = []
    watcher = crowd[0]
    for k in range(10):
        value = 6.0 + 0.5 * (k % 2)
        await asyncio.sleep(0.2)   # longer than a subscription's period: an isolated change, not the rate limit
        watcher.updates.clear()
        t0 = time.monotonic()
        await watcher.rpc("machine.set_tension", {"unit": "B", "tension_g": value})
        while time.monotonic() - t0 < 10:
            hit = [u for u in watcher.updates
                   if (u["changes"].get("units", {}).get("B", {}) or {}).get("set_tension_g") == value]
            if hit:
                trips.append(hit[0]["_received"] - t0)
                break
            await asyncio.sleep(0.001)
    for ws in crowd:
        ws.updates.clear()
    await watcher.rpc("job.start", {"job": job})
    start = time.time()
    lat = []
    offset = time.time() - time.monotonic()   # the updates' arrival times are monotonic
    while time.time() - start < seconds:
        await asyncio.sleep(0.5)
    steps = []
    for ws in crowd:
        for u in ws.updates:
            pub = (u["changes"].get("server") or {}).get("published_unix")
            if pub is not None:
                lat.append(u["_received"] + offset - pub)
            began = (u["changes"].get("interpreter") or {}).get("started_unix")
            if began is not None:
                steps.append(u["_received"] + offset - began)
    await watcher.rpc("job.abort")
    await _close(crowd)
    return {"publish_to_client_s": lat, "command_round_trip_s": trips, "step_change_s": steps}


def latency(clients: int, seconds: float) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        text, spec = short_program(Path(tmp))
        server = Server(Path(tmp) / "state", speed="1")
        try:
            job = server.upload("short.wind", text, spec)
            out = asyncio.run(_latency_run(server, clients, seconds, job["id"]))
            server.wait_idle(120)
        finally:
            server.stop()
    return out


def _stats(values: list[float]) -> str:
    if not values:
        return "none measured"
    v = sorted(values)
    p95 = v[min(len(v) - 1, int(round(0.95 * (len(v) - 1))))]
    return (f"median {statistics.median(v) * 1e3:.1f} ms, p95 {p95 * 1e3:.1f} ms, max {v[-1] * 1e3:.1f} ms "
            f"(n = {len(v)})")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, default=20)
    ap.add_argument("--layers", type=int, default=3, help="wind the 1 km quadrupole's first N layers of half A")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--latency-s", type=float, default=15.0, help="seconds of the real-time wind to watch")
    ap.add_argument("--rate-hz", type=float, default=10.0, help="the clients' update rate (at most 20)")
    args = ap.parse_args()
    global RATE_HZ
    RATE_HZ = args.rate_hz
    if not 1 <= args.clients <= 100 or not 1 <= args.layers <= 17 or not 1 <= args.repeat <= 5 \
            or not 0 < args.rate_hz <= 20:
        raise SystemExit("--clients 1..100, --layers 1..17, --repeat 1..5, --rate-hz (0, 20]")
    p = progress(args.clients, args.layers, args.repeat)
    print(f"progress at --speed max, the 1 km quadrupole's first {args.layers} layers of half A "
          f"(to line {p['stop_line']}), median of {args.repeat}:")
    for name, label in (("alone", "1 observer"),
                        ("clients", f"1 observer + {args.clients} clients (everything, {RATE_HZ:g} Hz)")):
        runs = ", ".join(f"{r['per_cpu_s']:.0f} ({r['machine_s']:.0f} machine s in {r['cpu_s']:.1f} CPU s, "
                         f"{r['wall_s']:.1f} s wall, {r['updates']} updates to the clients)" for r in p["rows"][name])
        print(f"  {label}: {p['per_cpu_s'][name]:.0f} machine s per CPU s; runs: {runs}")
    print(f"  drop with the clients: {p['drop_pct']:.1f} % (target: at most 10 %)")
    lat = latency(args.clients, args.latency_s)
    print(f"status latency at --speed 1 with {args.clients} clients subscribed to everything:")
    print(f"  a command starts (interpreter.started_unix) -> received by a client: {_stats(lat['step_change_s'])}")
    print(f"  the status in an update was published -> received: {_stats(lat['publish_to_client_s'])}")
    print(f"  manual command sent -> its update received: {_stats(lat['command_round_trip_s'])}")
    print(f"  (target: a status change reaches a client within 100 ms); load average {os.getloadavg()[0]:.1f} "
          f"on {os.cpu_count()} CPUs")
    return 0


if __name__ == "__main__":
    sys.exit(main())

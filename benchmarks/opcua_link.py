"""The OPC UA link on loopback: command round trip, event latency, and the signal rate recorded without loss.

Starts a soft PLC (:class:`fogwind.opcua.softplc.SoftPlc`) in this process on a free 127.0.0.1 port
and drives it with the hardware backend (:class:`fogwind.opcua.client.OpcuaBackend`):

* round trip: ``--calls`` parameter commands (``SetWindingSpeed``: no machine time passes),
  median and 95th percentile wall time per call;
* event latency: a ``tests/server/data/short.wind`` run at ``--latency-speed``, the wall time from
  the PLC emitting each machine event to the backend handing it to its sink (median, 95th, max);
* pause within a wind: the same program at ``--latency-speed``, held in layer 1 (``RequestHold``),
  the wall time until the controller's ``held`` event reaches the host (the wind stops at its next
  safe point first), and from ``ResumeHold`` to the next signal block (winding again);
* signal rate: the same program at each speed of ``--speeds`` (machine time per wall time,
  ``max``: unpaced), the 500 Hz samples the backend handed on per wall-clock second, and whether
  any event or signal block was lost (sequence gaps: ``opcua_lost`` events).

Printed, never asserted. ``--json`` prints the figures as JSON.

    .venv/bin/python benchmarks/opcua_link.py [--calls 200] [--speeds 10,100,max] [--json]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import socket
import statistics
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHORT = ROOT / "tests" / "server" / "data" / "short.wind"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _percentile(values: list[float], q: float) -> float:
    values = sorted(values)
    return values[min(len(values) - 1, int(round(q * (len(values) - 1))))]


def _serve(speed: float | None):
    """A soft PLC in a thread; it stamps each machine event with the wall time it emitted it."""
    from fogwind.opcua.softplc import SoftPlc

    class StampingPlc(SoftPlc):
        def emit(self, event: dict) -> None:
            super().emit(event)
            self.stamps[self.event_seq] = time.monotonic()

    plc = StampingPlc("127.0.0.1", _free_port(), speed=speed)
    plc.stamps = {}
    loop = asyncio.new_event_loop()
    ready = threading.Event()
    holder = {}

    def run():
        asyncio.set_event_loop(loop)
        holder["task"] = loop.create_task(plc.serve_forever(ready.set))
        try:
            loop.run_until_complete(holder["task"])
        except BaseException:
            pass

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    if not ready.wait(120):
        sys.exit("the soft PLC did not start")

    def stop():
        loop.call_soon_threadsafe(holder["task"].cancel)
        thread.join(30)

    return plc, stop


class _Sink:
    def __init__(self):
        self.arrivals: list[tuple[float, dict]] = []
        self.samples = 0
        self.lost = []

    def emit(self, event: dict) -> None:
        self.arrivals.append((time.monotonic(), event))
        if event["kind"] == "opcua_lost":
            self.lost.append(event)

    def signals(self, block: dict) -> None:
        self.samples += len(block["t_s"])


def _wind(speed: float | None, hold_after_s: float | None = None):
    """Wind the short program through a fresh soft PLC; (sink, plc, wall seconds, hold times):
    ``hold_after_s``: wall seconds into layer 1's wind when it is held once, then resumed at once."""
    from fogwind.opcua.client import OpcuaBackend
    from fogwind.opcua.endpoint import Endpoint
    from fogwind.program.checker import check_program
    from fogwind.program.interpreter import Interpreter

    plc, stop = _serve(speed)
    sink = _Sink()
    try:
        backend = OpcuaBackend(Endpoint("127.0.0.1", plc.port))
        backend.sink, backend.signal_sink = sink, sink.signals
        hold = {}

        def signals(block: dict) -> None:
            sink.signals(block)
            if "resumed" in hold and "winding" not in hold:
                hold["winding"] = time.monotonic()

        def wanted() -> bool:
            started = next((t for t, e in sink.arrivals if e["kind"] == "wind"), None) if hold_after_s else None
            if started is None or "asked" in hold or time.monotonic() - started < hold_after_s:
                return False
            hold["asked"] = time.monotonic()
            return True

        def on_hold(done: dict) -> bool:
            hold["held"] = time.monotonic()
            hold["resumed"] = time.monotonic()
            return True

        backend.signal_sink, backend.hold_wanted, backend.on_hold = signals, wanted, on_hold
        backend.start()
        t0 = time.monotonic()
        result = Interpreter(check_program(SHORT), backend).run()
        wall = time.monotonic() - t0
        backend.close()
        if result.outcome != "completed":
            sys.exit(f"the benchmark run ended {result.outcome}: {result.diagnostics}")
        return sink, plc, wall, hold
    finally:
        stop()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=200)
    ap.add_argument("--latency-speed", default="10")
    ap.add_argument("--speeds", default="10,100,max")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    import logging

    logging.basicConfig(level=logging.ERROR)   # asyncua's notes on the unsecured loopback endpoint
    from fogwind.opcua.client import OpcuaBackend
    from fogwind.opcua.endpoint import Endpoint
    from fogwind.server.machine import SPEEDS

    figures: dict = {}
    plc, stop = _serve(None)
    try:
        backend = OpcuaBackend(Endpoint("127.0.0.1", plc.port))
        backend.start()
        times = []
        for _ in range(args.calls):
            t = time.perf_counter()
            backend.set_winding_speed(1.5)
            times.append((time.perf_counter() - t) * 1e3)
        backend.close()
    finally:
        stop()
    figures["round_trip_ms"] = {"calls": args.calls, "median": statistics.median(times),
                                "p95": _percentile(times, 0.95)}

    sink, plc, _, _ = _wind(SPEEDS[args.latency_speed])
    seqs = sorted(plc.stamps)
    delays = [(arr - plc.stamps[seq]) * 1e3 for seq, (arr, _) in zip(seqs, sink.arrivals) if seq in plc.stamps]
    figures["event_latency_ms"] = {"speed": args.latency_speed, "events": len(delays),
                                   "median": statistics.median(delays), "p95": _percentile(delays, 0.95),
                                   "max": max(delays)}
    _, _, _, hold = _wind(SPEEDS[args.latency_speed], hold_after_s=1.0)
    if "held" not in hold:
        sys.exit("the benchmark's pause did not hold the wind")
    figures["pause_ms"] = {"speed": args.latency_speed, "held": (hold["held"] - hold["asked"]) * 1e3,
                           "winding_again": (hold["winding"] - hold["resumed"]) * 1e3}
    rates = []
    for name in args.speeds.split(","):
        sink, plc, wall, _ = _wind(SPEEDS[name])
        rates.append({"speed": name, "wall_s": wall, "samples": sink.samples, "samples_per_s": sink.samples / wall,
                      "blocks_emitted": plc.signal_seq, "lost": len(sink.lost)})
    figures["signal_rate"] = rates
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    rt, lat = figures["round_trip_ms"], figures["event_latency_ms"]
    print(f"command round trip ({rt['calls']} SetWindingSpeed calls): median {rt['median']:.2f} ms, "
          f"p95 {rt['p95']:.2f} ms")
    print(f"event latency at speed {lat['speed']} ({lat['events']} events, PLC emit -> run sink): median "
          f"{lat['median']:.1f} ms, p95 {lat['p95']:.1f} ms, max {lat['max']:.1f} ms")
    pause = figures["pause_ms"]
    print(f"pause within a wind at speed {pause['speed']}: RequestHold -> held event at the host "
          f"{pause['held']:.1f} ms, ResumeHold -> next signal block {pause['winding_again']:.1f} ms")
    for r in rates:
        print(f"signals at speed {r['speed']:>3}: {r['samples']} samples in {r['wall_s']:.1f} s wall = "
              f"{r['samples_per_s']:.0f} samples/s recorded ({r['blocks_emitted']} blocks), lost: {r['lost']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

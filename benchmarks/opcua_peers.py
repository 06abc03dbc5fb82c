"""The soft PLC's OPC UA link through two client stacks: asyncua (fogwind's own) and node-opcua.

One soft PLC (:class:`fogwind.opcua.softplc.SoftPlc`, unpaced) on a free 127.0.0.1 port, stamping
each machine event with the wall time it emitted it. Each peer opens one session, subscribes to
the machine's events on the Server object (publishing interval 20 ms, as fogwind's client), then
calls ``SetTensionSetpoint`` ``--calls`` times, each call waiting for the ``parameter`` event it
caused:

* round trip: wall time of the call (request to answer), per call;
* event latency: the PLC emitting the event to the peer receiving it (both clocks
  CLOCK_MONOTONIC: Python's ``time.monotonic`` and Node's ``process.hrtime``).

The peers alternate ``--rounds`` times on the same PLC. Printed as medians (and 95th
percentiles) with node-opcua's over asyncua's as ratios; never asserted. Needs node-opcua in
``tests/opcua/node`` (``make node-opcua``).

    .venv/bin/python benchmarks/opcua_peers.py [--calls 200] [--rounds 2] [--json]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from opcua_link import _percentile, _serve  # noqa: E402  (the stamping soft PLC of the link benchmark)

NODE_DIR = Path(__file__).resolve().parents[1] / "tests" / "opcua" / "node"


async def _asyncua_peer(url: str, calls: int) -> tuple[list[float], dict[int, float]]:
    from asyncua import Client, ua

    from fogwind.opcua.model import NAMESPACE_URI

    arrivals: dict[int, float] = {}
    arrived = asyncio.Event()

    class Handler:
        def event_notification(self, event):
            if getattr(event, "Kind", None) == "parameter":
                arrivals[int(event.Sequence)] = time.monotonic()
                arrived.set()

    async with Client(url, timeout=30) as client:
        ns = (await client.get_namespace_array()).index(NAMESPACE_URI)
        params = ua.CreateSubscriptionParameters(RequestedPublishingInterval=20, RequestedLifetimeCount=10000,
                                                 RequestedMaxKeepAliveCount=100, MaxNotificationsPerPublish=0,
                                                 PublishingEnabled=True, Priority=0)
        sub = await client.create_subscription(params, Handler())
        await sub.subscribe_events(client.nodes.server, client.get_node(ua.NodeId("MachineEventType", ns)),
                                   queuesize=100000)
        commands = client.get_node(ua.NodeId("Winder.Commands", ns))
        method = ua.NodeId("Winder.Commands.SetTensionSetpoint", ns)
        trips = []
        for i in range(calls):
            t = time.perf_counter()
            out = await commands.call_method(method, ua.Variant("A", ua.VariantType.String),
                                             ua.Variant(0.0588 + 1e-4 * (i % 2), ua.VariantType.Double))
            trips.append((time.perf_counter() - t) * 1e3)
            while int(out[3]) not in arrivals:
                arrived.clear()
                await asyncio.wait_for(arrived.wait(), 60)
        await sub.delete()
    return trips, arrivals


def _node_peer(node: str, url: str, calls: int) -> tuple[list[float], dict[int, float]]:
    res = subprocess.run([node, "client.js", "bench", url, str(calls)], cwd=NODE_DIR, capture_output=True,
                         text=True, timeout=600)
    if res.returncode != 0:
        sys.exit(f"node-opcua client failed: {res.stderr[-2000:]}")
    data = json.loads(res.stdout.strip().splitlines()[-1])
    return data["round_trip_ms"], {int(k): int(v) / 1e9 for k, v in data["arrivals_ns"].items()}


def _figures(trips: list[float], delays: list[float]) -> dict:
    return {"calls": len(trips), "round_trip_median_ms": statistics.median(trips),
            "round_trip_p95_ms": _percentile(trips, 0.95), "event_latency_median_ms": statistics.median(delays),
            "event_latency_p95_ms": _percentile(delays, 0.95)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    import logging

    logging.basicConfig(level=logging.ERROR)
    logging.getLogger("asyncua.server.uaprocessor").setLevel(logging.CRITICAL)   # a closed session's late publish
    node = shutil.which("node")
    if node is None or not (NODE_DIR / "node_modules" / "node-opcua").is_dir():
        sys.exit("node-opcua is not installed in tests/opcua/node: make node-opcua")
    plc, stop = _serve(None)
    url = f"opc.tcp://127.0.0.1:{plc.port}/fogwind/"
    samples = {"asyncua": ([], []), "node-opcua": ([], [])}
    try:
        per_round = max(1, args.calls // args.rounds)
        for _ in range(args.rounds):
            for peer in samples:
                trips, arrivals = (asyncio.run(_asyncua_peer(url, per_round)) if peer == "asyncua"
                                   else _node_peer(node, url, per_round))
                samples[peer][0].extend(trips)
                samples[peer][1].extend((t - plc.stamps[seq]) * 1e3 for seq, t in arrivals.items())
    finally:
        stop()
    figures = {peer: _figures(*data) for peer, data in samples.items()}
    a, n = figures["asyncua"], figures["node-opcua"]
    figures["ratio_node_over_asyncua"] = {k: n[k] / a[k] for k in a if k != "calls"}
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    print(f"SetTensionSetpoint on the soft PLC, {a['calls']} calls per peer in {args.rounds} alternating rounds; "
          "events subscribed on the Server object (publishing interval 20 ms)")
    print(f"{'peer':<12}{'round trip median':>20}{'p95':>10}{'event latency median':>24}{'p95':>10}")
    for peer, f in figures.items():
        if peer.startswith("ratio"):
            continue
        print(f"{peer:<12}{f['round_trip_median_ms']:>17.2f} ms{f['round_trip_p95_ms']:>7.2f} ms"
              f"{f['event_latency_median_ms']:>21.2f} ms{f['event_latency_p95_ms']:>7.2f} ms")
    r = figures["ratio_node_over_asyncua"]
    print(f"{'node/asyncua':<12}{r['round_trip_median_ms']:>19.2f}x{r['round_trip_p95_ms']:>9.2f}x"
          f"{r['event_latency_median_ms']:>23.2f}x{r['event_latency_p95_ms']:>9.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Yield engine scaling: fast-path coils per second in one process and on a 2-worker LocalCluster.

Winds the same ``--runs`` coils (default 24 of the 1 km example quadrupole,
examples/strategic_quadrupole.toml) once in this process and once on a
``dask.distributed.LocalCluster`` of ``--workers`` single-threaded worker processes on
127.0.0.1, and prints the coils per second of each, the speed-up and the scaling
efficiency (speed-up / workers), with the cluster's start-up counted and not (each of its
workers first winds one coil: imports and the compiled kernels' caches). The rows of both runs are checked to be identical (the engine's contract).
Nothing here is asserted: the machine has 2 cores shared with other work, so the
figures vary from run to run.

    .venv/bin/python benchmarks/yield_scaling.py [--spec SPEC] [--runs 24] [--workers 2] [--json]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from fogwind.coil.spec import load_spec
from fogwind.production.design import design_of
from fogwind.production.engine import dask_client, run_task
from fogwind.production.fast_wind import FastPath
from fogwind.production.study import study_tasks
from fogwind.production.variation import load_variation

ROOT = Path(__file__).resolve().parents[1]


def timed_task(task):
    """``(row, wall_s, cpu_s)`` of one coil where it runs: the wall and the CPU time its
    process spent on it (a wall well above the CPU time means the core was shared)."""
    w0, c0 = time.perf_counter(), time.process_time()
    row = run_task(task)
    return row, time.perf_counter() - w0, time.process_time() - c0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spec", type=Path, default=ROOT / "examples" / "strategic_quadrupole.toml")
    ap.add_argument("--runs", type=int, default=24)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    spec = load_spec(args.spec)
    design = design_of(spec)
    tasks = study_tasks([design], args.runs, 1, load_variation(), FastPath())
    run_task(tasks[0])   # warm-up: imports, the kernels' compiled caches
    t0 = time.perf_counter()
    serial_timed = [timed_task(t) for t in tasks]
    t_serial = time.perf_counter() - t0
    serial = [r for r, _, _ in serial_timed]

    t0 = time.perf_counter()
    with dask_client(args.workers) as client:
        t_start = time.perf_counter() - t0
        client.run(timed_task, tasks[0])   # one coil on every worker first (imports, the kernels' caches)
        t1 = time.perf_counter()
        cluster_timed = client.gather(client.map(timed_task, tasks, pure=False))
        t_cluster = time.perf_counter() - t1
    cluster_rows = [r for r, _, _ in cluster_timed]
    t_total = time.perf_counter() - t0
    rate_1, rate_n = args.runs / t_serial, args.runs / t_cluster
    payload = {"spec": str(args.spec), "turns": serial[0]["turns"], "layers": serial[0]["layers"], "runs": args.runs,
               "workers": args.workers, "one_process_s": t_serial, "one_process_coils_per_s": rate_1,
               "cluster_s": t_cluster, "cluster_coils_per_s": rate_n, "speedup": rate_n / rate_1,
               "efficiency": rate_n / rate_1 / args.workers, "cluster_start_s": t_start,
               "cluster_with_start_coils_per_s": args.runs / t_total,
               "identical_rows": serial == cluster_rows,
               "one_process_coil_wall_s": sum(w for _, w, _ in serial_timed) / args.runs,
               "one_process_coil_cpu_s": sum(c for _, _, c in serial_timed) / args.runs,
               "worker_coil_wall_s": sum(w for _, w, _ in cluster_timed) / args.runs,
               "worker_coil_cpu_s": sum(c for _, _, c in cluster_timed) / args.runs}
    if args.json:
        print(json.dumps(payload, indent=2))
        return
    print(f"yield engine on {args.spec.name} ({payload['turns']} turns, {payload['layers']} layers), {args.runs} coils:")
    print(f"  one process:            {t_serial:7.2f} s  {rate_1:6.2f} coils/s")
    print(f"  LocalCluster x{args.workers} (warm):  {t_cluster:7.2f} s  {rate_n:6.2f} coils/s   "
          f"speed-up {payload['speedup']:.2f}, efficiency {100 * payload['efficiency']:.0f} %")
    print(f"  with its start-up ({t_start:.1f} s) and warm-up: {args.runs / t_total:.2f} coils/s")
    print(f"  per coil, wall / CPU: one process {payload['one_process_coil_wall_s']:.3f} / "
          f"{payload['one_process_coil_cpu_s']:.3f} s, on a worker {payload['worker_coil_wall_s']:.3f} / "
          f"{payload['worker_coil_cpu_s']:.3f} s (wall above CPU: the core was shared with other work)")
    print(f"  rows identical to the one-process run: {payload['identical_rows']}")


if __name__ == "__main__":
    main()

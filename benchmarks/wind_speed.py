"""Wind the example 1 km quadrupole on the twin, run folder included; print the wall time.

Figures (medians over --repeat runs): the full wind with its run folder (signals at
500 Hz, every event); its peers on the same program in the same process: the same
wind without a run folder, the dry run `fogwind check` does (twin with the
equilibrium tension model, no run folder), and the static check alone. Target (issue 5): the whole coil in under 60 s, logging included.

    python benchmarks/wind_speed.py [--repeat N] [--json]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "examples" / "strategic_quadrupole.toml"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    from fogwind.cli_support import to_json_text
    from fogwind.coil.plan import build_plan
    from fogwind.coil.spec import load_spec
    from fogwind.program.backends import open_backend
    from fogwind.program.checker import check_text
    from fogwind.program.compile import compile_plan
    from fogwind.program.interpreter import Interpreter
    from fogwind.program.run import Session, execute

    text = compile_plan(build_plan(load_spec(SPEC)))
    times: dict[str, list[float]] = {"static_check_s": [], "dry_run_s": [], "wind_no_run_folder_s": [],
                                     "wind_with_run_folder_s": []}
    machine_s = rows = 0.0
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        checked = check_text(text, "strategic_quadrupole.wind")
        times["static_check_s"].append(time.perf_counter() - t0)
        assert checked.ok
        t0 = time.perf_counter()
        dry = Interpreter(checked, open_backend("twin", dry_run=True), continue_on_refusal=True).run()
        times["dry_run_s"].append(time.perf_counter() - t0)
        assert dry.outcome == "completed", dry.diagnostics[:1]
        t0 = time.perf_counter()
        bare, _ = execute(checked, Session("twin"))
        times["wind_no_run_folder_s"].append(time.perf_counter() - t0)
        assert bare.outcome == "completed", bare.diagnostics[:1]
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            result, machine = execute(checked, Session("twin", out=Path(tmp) / "run"))
            times["wind_with_run_folder_s"].append(time.perf_counter() - t0)
            assert result.outcome == "completed", result.diagnostics[:1]
            from fogwind.runlog import RunReader

            rows = len(RunReader(Path(tmp) / "run").read_signals(["t_s"])["t_s"])
        machine_s = machine.now()
    out = {k: statistics.median(v) for k, v in times.items()}
    out.update(machine_time_s=machine_s, signal_rows=int(rows), commands=len(checked.steps),
               layers=sum(1 for s in checked.steps if s.name == "layer"), repeat=args.repeat,
               target_s=60.0, speedup_vs_machine=machine_s / out["wind_with_run_folder_s"],
               load_average_1min=os.getloadavg()[0], cpus=os.cpu_count())
    if args.json:
        print(to_json_text(out))
    else:
        print(f"1 km quadrupole: {out['layers']} layers, {out['commands']} commands, "
              f"{machine_s / 3600:.2f} h of machine time, {rows} signal rows")
        print(f"  wind on the twin + run folder: {out['wind_with_run_folder_s']:.1f} s (target < 60 s), "
              f"{out['speedup_vs_machine']:.0f}x real time")
        print(f"  (load average {out['load_average_1min']:.1f} on {out['cpus']} CPUs: other work slows every figure)")
        print(f"  peers: the same wind without run folder {out['wind_no_run_folder_s']:.1f} s, "
              f"dry run {out['dry_run_s']:.1f} s, static check {out['static_check_s'] * 1e3:.0f} ms "
              f"(medians of {args.repeat})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""How long ``fogwind reproduce control`` and its parts take: one run per controller (10 s
of machine time at 1 kHz on the kernel; the learning controller steps the kernel in 10 ms
blocks), the whole comparison, the linear analysis and the tuning identification.

Prints wall times (never asserted anywhere). ``--json`` prints them as JSON.

    .venv/bin/python benchmarks/control_speed.py [--json]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    from fogwind import units
    from fogwind.tension.autotune import TwinExcitation, identify
    from fogwind.tension.control_comparison import compare_controllers, controller_scenario, controllers_of
    from fogwind.tension.loop_design import analyse
    from fogwind.tension.simulate import run_scenario
    from fogwind.tension.unit_model import load_unit_model

    figures = {}
    for ctrl, entry in controllers_of("thesis").items():
        sc = controller_scenario("slow_zone", entry)
        run_scenario(sc, seed_offset=5)            # compile / warm caches
        t0 = time.perf_counter()
        for s in range(5, 10):
            run_scenario(sc, seed_offset=s)
        figures[f"run_{ctrl}_s"] = (time.perf_counter() - t0) / 5
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        compare_controllers(Path(tmp), workers=0)
        figures["reproduce_control_100_draws_in_process_s"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        compare_controllers(Path(tmp), workers=2)
        figures["reproduce_control_100_draws_2_workers_s"] = time.perf_counter() - t0
    m = load_unit_model().with_controller("fogwind_ff")
    t0 = time.perf_counter()
    analyse(m.plant, m.controller)
    figures["loop_analysis_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    identify(TwinExcitation(m), m, units.gf_to_n(6.0))
    figures["identification_s"] = time.perf_counter() - t0
    if args.json:
        print(json.dumps(figures, indent=2))
    else:
        for k, v in figures.items():
            print(f"{k:<32} {v:8.3f} s")


if __name__ == "__main__":
    main()

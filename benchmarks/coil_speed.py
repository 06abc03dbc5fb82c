"""Speed of the coil pipeline: plan + thermal comparison + placement of a 5 km coil.

Target (issue 3): under 2 s on this machine for the 5 km quadrupole (about 18 000
turns). Prints the median of several repeats for each stage and for the whole
pipeline, with the 1 km example and the fixed-pitch placement measured in the same
run as peers. ``--json`` prints the figures as JSON.

    .venv/bin/python benchmarks/coil_speed.py [--repeats 5] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

from fogwind.coil.placement import wind
from fogwind.coil.plan import build_plan
from fogwind.coil.profile import DiameterProfile
from fogwind.coil.spec import load_spec
from fogwind.coil.thermal import thermal_report

ROOT = Path(__file__).resolve().parents[1]
COILS = {
    "5km": ROOT / "examples" / "strategic_5km_quadrupole.toml",
    "1km": ROOT / "examples" / "strategic_quadrupole.toml",
}
TARGET_S = 2.0


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def measure(path: Path, repeats: int) -> dict:
    spec = load_spec(path)
    stages = {"plan": [], "thermal_compare": [], "profile": [], "place_adaptive": [], "place_fixed": [], "pipeline": []}
    facts = {}
    for _ in range(repeats):
        t_plan, plan = _timed(lambda: build_plan(spec))
        t_thermal, _ = _timed(lambda: thermal_report(spec, compare=True))
        t_profile, profile = _timed(lambda: DiameterProfile.from_spec(spec))
        t_adaptive, adaptive = _timed(lambda: wind(spec, plan, "adaptive", profile))
        t_fixed, fixed = _timed(lambda: wind(spec, plan, "fixed", profile))
        stages["plan"].append(t_plan)
        stages["thermal_compare"].append(t_thermal)
        stages["profile"].append(t_profile)
        stages["place_adaptive"].append(t_adaptive)
        stages["place_fixed"].append(t_fixed)
        stages["pipeline"].append(t_plan + t_thermal + t_profile + t_adaptive)
        facts = {"fiber_length_m": spec.fiber.length_m, "layers": len(plan.layers), "turns": plan.total_turns,
                 "adaptive_defects": adaptive.defect_count, "fixed_defects": fixed.defect_count}
    return {**facts, "median_s": {k: statistics.median(v) for k, v in stages.items()},
            "max_s": {k: max(v) for k, v in stages.items()}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    # warm-up (imports, caches) so the first repeat is not an outlier
    warm = load_spec(COILS["1km"])
    wind(warm, build_plan(warm), "adaptive")
    results = {name: measure(path, args.repeats) for name, path in COILS.items()}
    big = results["5km"]["median_s"]["pipeline"]
    payload = {"target_s": TARGET_S, "repeats": args.repeats, "meets_target": big < TARGET_S, "coils": results}
    if args.json:
        print(json.dumps(payload, indent=2))
        return
    print(f"coil pipeline speed, median of {args.repeats} (pipeline = plan + thermal --compare + profile + adaptive placement)")
    for name, r in results.items():
        print(f"  {name}: {r['turns']} turns in {r['layers']} layers; defects adaptive {r['adaptive_defects']}, fixed {r['fixed_defects']}")
        for stage, t in r["median_s"].items():
            print(f"      {stage:16s} {t * 1e3:9.1f} ms  (max {r['max_s'][stage] * 1e3:.1f} ms)")
    print(f"  5 km pipeline {big:.3f} s: {'meets' if big < TARGET_S else 'MISSES'} the {TARGET_S:g} s target")


if __name__ == "__main__":
    main()

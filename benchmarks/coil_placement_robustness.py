"""How often each pitch strategy winds without defects: the examples over seeds, and
random small coils.

Not a speed benchmark: it prints defect figures that the README quotes. For each
example coil and seed 1..N it winds the plan with both strategies on a +-10 % profile;
then it draws random coils (5-60 turns per layer of 200 um fiber, flange margin
0-0.84 d, every pattern, correlation length 0.5-100 m) and counts the coils each
strategy winds with at least one defect. ``--json`` prints the figures as JSON.

    .venv/bin/python benchmarks/coil_placement_robustness.py [--seeds 8] [--random 150] [--json]
"""

from __future__ import annotations

import argparse
import json
import random
from pathlib import Path

from fogwind.coil.placement import wind
from fogwind.coil.plan import build_plan
from fogwind.coil.spec import load_spec, spec_from_dict
from fogwind.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ("strategic_quadrupole", "tactical_quadrupole", "strategic_5km_quadrupole")
PATTERNS = ("quadrupole", "dipole", "orthocyclic", "helical", "octupole", "reverse-octupole")


def examples(seeds: int) -> dict:
    out = {}
    for name in EXAMPLES:
        spec = load_spec(ROOT / "examples" / f"{name}.toml")
        rows = []
        for seed in range(1, seeds + 1):
            s = spec.with_placement(seed=seed)
            plan = build_plan(s)
            rows.append({"seed": seed, **{k: wind(s, plan, k).defect_count for k in ("adaptive", "fixed")}})
        out[name] = rows
    return out


def random_coils(count: int, seed: int) -> dict:
    rng = random.Random(seed)
    wound = 0
    with_defects = {"adaptive": 0, "fixed": 0}
    failures = []
    for i in range(count):
        n = rng.randint(5, 60)
        margin = rng.uniform(0.0, 0.84)
        data = {
            "fiber": {"diameter_um": 200.0, "length_m": rng.uniform(4, 30) * n * 0.1 + 1.5, "lead_length_m": 0.5,
                      "diameter_tolerance_pct": 10.0},
            "mandrel": {"inner_diameter_mm": 30.0, "width_mm": (n + margin) * 0.2, "flange_height_mm": 20.0},
            "winding": {"pattern": rng.choice(PATTERNS)},
            "placement": {"seed": i, "correlation_length_m": rng.choice([0.5, 2.0, 5.0, 20.0, 100.0])},
        }
        try:
            spec = spec_from_dict(data, f"random-{i}")
            plan = build_plan(spec)
        except InputError:
            continue  # too short for one period of its pattern
        wound += 1
        for strategy in with_defects:
            result = wind(spec, plan, strategy)
            if result.defect_count:
                with_defects[strategy] += 1
                if strategy == "adaptive":
                    failures.append({"coil": i, "turns_per_layer": n, "margin_d": round(margin, 3),
                                     "pattern": data["winding"]["pattern"], "defects": result.defects_by_kind()})
    return {"coils": wound, "with_defects": with_defects, "adaptive_failures": failures}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--random", type=int, default=150)
    ap.add_argument("--random-seed", type=int, default=7)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    payload = {"examples": examples(args.seeds), "random": random_coils(args.random, args.random_seed)}
    if args.json:
        print(json.dumps(payload, indent=2))
        return
    print("defects per wind, +-10 % diameter variation (adaptive / fixed pitch)")
    for name, rows in payload["examples"].items():
        cells = "  ".join(f"{r['adaptive']}/{r['fixed']}" for r in rows)
        print(f"  {name:26s} seeds 1..{args.seeds}: {cells}")
    r = payload["random"]
    print(f"  random coils: {r['coils']} wound; with at least one defect: adaptive {r['with_defects']['adaptive']}, "
          f"fixed {r['with_defects']['fixed']}")
    for f in r["adaptive_failures"]:
        print(f"      adaptive failed: {f}")


if __name__ == "__main__":
    main()

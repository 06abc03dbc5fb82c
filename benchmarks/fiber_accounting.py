"""Fiber accounting of wind plans: how much of the fiber each pattern winds, and where s runs.

Not a speed benchmark: it prints accounting figures (docs/guides/coil-plan.md quotes
them). For every pattern (single-ended, dipole, quadrupole, octupole, reverse octupole
and two custom layer strings) it plans a sweep of coils (drawn with a fixed seed: fiber
diameter 135-250 um, length 100-3000 m, 15-190 turns per layer, mandrel diameter
30-100 mm, leads 0.5-2 m, flanges high enough for the fiber) and the shipped examples,
and prints per pattern:

* ``worst_error_pct``: the largest |sum of the plan's turn lengths - (length - 2 leads)|,
  % of (length - 2 leads);
* ``worst_s_offset_m``: the largest distance of the wound fiber's s range (first and
  last turn's fiber ends) from -Lw/2 .. +Lw/2, Lw the wound fiber (turns + climbs);
* ``worst_half_mismatch_m``: the largest difference of the two halves' wound fiber;
* ``worst_left_off_m`` (``left m``): the most fiber beyond the minimum leads that the plan
  does not wind on one spool (left on the spools), and ``refused``: coils the planner refused.

It reads only the plan's layers and turn arrays, so it measures any version of the
planner. Then (``--placement``) it winds the tactical and strategic examples with adaptive
pitch on a +-0/5/10 % diameter profile and prints planned vs placed turns, the layers the
camera gave fewer turns than planned, the rest layers, and the fiber placed vs the budget.

    .venv/bin/python benchmarks/fiber_accounting.py [--coils 120] [--placement] [--json]
"""

from __future__ import annotations

import argparse
import json
import math
import random
from pathlib import Path

import numpy as np

from fogwind.coil.plan import build_plan
from fogwind.coil.spec import load_spec, spec_from_dict
from fogwind.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ("strategic_quadrupole", "tactical_quadrupole", "strategic_5km_quadrupole")
PATTERNS = ("orthocyclic", "helical", "dipole", "quadrupole", "octupole", "reverse-octupole", "ABABBABA", "AABB")


def random_coil(rng: random.Random) -> dict:
    """A coil spec table drawn from the sweep's ranges (flanges high enough for its fiber)."""
    d_um = rng.uniform(135.0, 250.0)
    turns = rng.randint(15, 190)
    margin = rng.uniform(0.0, 0.9)
    width_mm = (turns + margin) * d_um * 1e-3
    inner_mm = rng.uniform(30.0, 100.0)
    length = rng.uniform(100.0, 3000.0)
    # winding height for this length at the helical (loosest) packing, plus two periods of 16 layers
    layers = length / (turns * math.pi * (inner_mm * 1e-3)) + 34
    return {
        "name": "sweep",
        "fiber": {"diameter_um": round(d_um, 1), "length_m": round(length, 1),
                  "lead_length_m": round(rng.uniform(0.5, 2.0), 2), "diameter_tolerance_pct": 10.0},
        "mandrel": {"inner_diameter_mm": round(inner_mm, 2), "width_mm": round(width_mm, 4),
                    "flange_height_mm": round(layers * d_um * 1e-3 * 1.2, 2)},
    }


def accounting(plan, spec) -> dict:
    """The plan's fiber accounting, from its layers and turns only (any planner version)."""
    length, lead = spec.fiber.length_m, spec.fiber.lead_length_m
    budget = length - 2 * lead
    turns_m = float(np.sum(plan.turns.length_m))
    halves = sorted({seg.half for seg in plan.layers})
    wound = {}
    for h in halves:
        segs = [seg for seg in plan.layers if seg.half == h]
        ends = [segs[0].s_start_m, segs[-1].s_end_m]
        wound[h] = abs(ends[1] - ends[0]) if plan.single_ended else abs(ends[1])
    wound_total = sum(wound.values())
    s_lo = min(min(seg.s_start_m, seg.s_end_m) for seg in plan.layers)
    s_hi = max(max(seg.s_start_m, seg.s_end_m) for seg in plan.layers)
    share = length if plan.single_ended else length / 2
    per_lead = 2 * lead if plan.single_ended else lead
    return {
        "error_pct": 100.0 * (turns_m - budget) / budget,
        "s_offset_m": max(abs(s_lo + wound_total / 2), abs(s_hi - wound_total / 2)),
        "s_range_m": (s_lo, s_hi),
        "wound_m": wound_total,
        "half_mismatch_m": 0.0 if plan.single_ended else abs(wound["A"] - wound["B"]),
        "left_off_m": max(share - per_lead - w for w in wound.values()),
        "layers": len(plan.layers),
    }


def sweep(n: int, seed: int = 7) -> dict:
    rng = random.Random(seed)
    tables = [random_coil(rng) for _ in range(n)]
    out = {}
    for pattern in PATTERNS:
        rows, refused, reasons = [], 0, {}
        specs = [load_spec(ROOT / "examples" / f"{e}.toml").with_pattern(pattern) for e in EXAMPLES]
        for t in tables:
            try:
                specs.append(spec_from_dict({**t, "winding": {"pattern": pattern}}, "sweep.toml"))
            except InputError:
                refused += 1
        good = []
        for spec in specs:
            try:
                rows.append(accounting(build_plan(spec), spec))
                good.append(spec)
            except InputError as exc:
                refused += 1
                key = str(exc).split(": ")[1]
                reasons[key] = reasons.get(key, 0) + 1
        worst = max(rows, key=lambda r: abs(r["error_pct"]))
        out[pattern] = {
            "coils": len(rows), "refused": refused, "refused_by_key": reasons,
            "worst_error_pct": worst["error_pct"],
            "mean_abs_error_pct": float(np.mean([abs(r["error_pct"]) for r in rows])),
            "worst_s_offset_m": max(r["s_offset_m"] for r in rows),
            "worst_half_mismatch_m": max(r["half_mismatch_m"] for r in rows),
            "worst_left_off_m": max(r["left_off_m"] for r in rows),
            "examples": {e: accounting(build_plan(s), s) for e, s in zip(EXAMPLES, specs[:3])},
        }
    return out


def placement(tolerances=(0.0, 5.0, 10.0)) -> list[dict]:
    """Adaptive pitch on the examples (and the 5 km coil) at each diameter tolerance."""
    from fogwind.coil.placement import wind
    from fogwind.coil.profile import DiameterProfile

    rows = []
    for e in ("tactical_quadrupole", "strategic_quadrupole"):
        base = load_spec(ROOT / "examples" / f"{e}.toml")
        plan = build_plan(base)
        for tol in tolerances:
            profile = DiameterProfile.from_spec(base, tolerance=tol / 100.0)
            r = wind(base, plan, "adaptive", profile)
            budget = base.fiber.length_m - 2 * base.fiber.lead_length_m
            fewer = sum(1 for a, b in zip(r.layer_turns, r.plan_layer_turns) if a < b)
            rows.append({
                "coil": e, "tolerance_pct": tol, "plan_turns": int(sum(r.plan_layer_turns)),
                "placed_turns": int(r.x_m.size), "layers_with_fewer_turns": fewer,
                "rest_layers": len(getattr(r, "rest_layers", [])),
                "fiber_used_m": r.fiber_used_m, "budget_m": budget,
                "unwound_m": budget - sum(r.fiber_used_m.values()),
                "short_defects": r.defects_by_kind()["short"],
            })
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--coils", type=int, default=120)
    ap.add_argument("--placement", action="store_true")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    result = {"plans": sweep(a.coils)}
    if a.placement:
        result["placement"] = placement()
    if a.json:
        print(json.dumps(result, indent=1))
        return
    print(f"{'pattern':18s} {'coils':>5s} {'refused':>7s} {'worst err %':>11s} {'mean |err| %':>12s} "
          f"{'s offset m':>10s} {'half diff m':>11s} {'left m':>10s}")
    for p, r in result["plans"].items():
        print(f"{p:18s} {r['coils']:5d} {r['refused']:7d} {r['worst_error_pct']:11.3f} {r['mean_abs_error_pct']:12.3f} "
              f"{r['worst_s_offset_m']:10.3f} {r['worst_half_mismatch_m']:11.3f} {r['worst_left_off_m']:10.3f}")
    print("examples (error %, s range m, wound m, left m):")
    for p, r in result["plans"].items():
        for e, x in r["examples"].items():
            print(f"  {p:18s} {e:26s} {x['error_pct']:8.3f}  [{x['s_range_m'][0]:+9.3f}, {x['s_range_m'][1]:+9.3f}]"
                  f"  {x['wound_m']:8.2f}  {x['left_off_m']:7.2f}")
    for p, r in result["plans"].items():
        if r["refused_by_key"]:
            print(f"  refused ({p}): {r['refused_by_key']}")
    for row in result.get("placement", []):
        print(f"placement {row['coil']:22s} +-{row['tolerance_pct']:4.1f} %: {row['placed_turns']} turns for "
              f"{row['plan_turns']} planned ({row['layers_with_fewer_turns']} layers with fewer than planned, "
              f"{row['rest_layers']} rest layers), fiber used "
              f"{ {k: round(v, 2) for k, v in row['fiber_used_m'].items()} } m of a {row['budget_m']:g} m budget: "
              f"{row['unwound_m']:.2f} m unwound, {row['short_defects']} short")


if __name__ == "__main__":
    main()

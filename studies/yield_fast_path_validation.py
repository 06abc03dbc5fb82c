"""The yield fast path against full winds on the twin, layer by layer (docs/guides/yield.md).

Winds the small quadrupole (tests/program/data/small_quadrupole.toml) in full on the twin
with three twin seeds and on the fast path with three noise seeds (same coil, same
placement, nominal unit model), and prints per layer the raw and 50 ms averaged load-cell
std of both, their ratio, and the placement of both. ``--json`` prints it as JSON.

    .venv/bin/python studies/yield_fast_path_validation.py [--spec SPEC] [--seeds 3] [--window-turns 3] [--brief] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

from fogwind.production.fast_wind import FastPath
from fogwind.production.validation import compare_with_full_wind

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spec", type=Path, default=ROOT / "tests" / "program" / "data" / "small_quadrupole.toml")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--window-turns", type=float, default=3.0)
    ap.add_argument("--brief", action="store_true", help="only the ratios over all layers, not each layer")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    seeds = tuple(range(args.seeds))
    out = compare_with_full_wind(args.spec, seeds, seeds, FastPath(window_turns=args.window_turns))
    if args.json:
        print(json.dumps(out, indent=2))
        return
    p = out["placement"]
    print(f"{out['spec']}: {args.seeds} full winds vs {args.seeds} fast-path windows of {out['window_turns']:g} turns "
          f"({out['design']['speed_dps']:g} dps, slow zone {out['design']['slow_speed_dps']:g} dps, "
          f"{out['design']['tension_g']:g} g)")
    print(f"placement: full wind {p['full']['turns']} turns, {p['full']['defects']} defects; "
          f"fast path {p['fast']['turns']} turns, {p['fast']['defects']} defects")
    if not args.brief:
        print("layer unit  raw std full / fast [g] (mean of seeds)   ratio   50 ms std full / fast [g]   ratio")
    for r in ([] if args.brief else out["layers"]):
        mean = lambda v: sum(v) / len(v)  # noqa: E731
        print(f"{r['layer']:>5} {r['unit']:>4}  {mean(r['full_std_g']):.3f} / {mean(r['fast_std_g']):.3f}"
              f"{'':>24}{r['std_g_ratio']:.3f}   {mean(r['full_avg_std_g']):.3f} / {mean(r['fast_avg_std_g']):.3f}"
              f"{'':>13}{r['avg_std_g_ratio']:.3f}")
    if len(out["layers"]) > 1:
        raw = [r["std_g_ratio"] for r in out["layers"]]
        avg = [r["avg_std_g_ratio"] for r in out["layers"]]
        print(f"over {len(raw)} layers, ratio fast / full: raw std {statistics.mean(raw):.3f} (sd {statistics.pstdev(raw):.3f}), "
              f"50 ms std {statistics.mean(avg):.3f} (sd {statistics.pstdev(avg):.3f})")


if __name__ == "__main__":
    main()

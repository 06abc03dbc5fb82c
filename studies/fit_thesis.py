"""Fit the thesis supply-unit model's free parameters to the thesis's figures (a study).

Uses only fogwind's public API: the shipped chapter-4 and section-4.3 scenarios, run on
the unit model ``tension/models/thesis.toml`` with the candidate values set by
``Scenario.with_values``, on noise seeds 0-4 (the hold-out seeds 5-24 are never used
here; ``fogwind reproduce ... --json`` reports them).

Fitted parameters (FIT_KEYS) and fitted targets (FIT_TARGETS) are listed below; every
other figure the reproductions print is a prediction of this fit. The objective is the
sum of squared log-errors to the fitted targets, plus penalties for the thesis's chapter-4
orderings and for a model that misbehaves (a constant-speed run that does not settle, a
dancer that reaches the spring probe, fiber that goes near slack).

    .venv/bin/python studies/fit_thesis.py --generations 40 [--workers 2] [--out studies/fit.json]

Prints the best point as it improves (with an ETA) and writes it as JSON; copy the values
into the model file by hand (the model file is the product's; a study never writes it).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from functools import lru_cache

import numpy as np

from fogwind import units
from fogwind.analysis.averaging import block_means
from fogwind.tension.simulate import load_scenario, run_scenario

FIT_SEEDS = (0, 1, 2, 3, 4)
#: searched parameters: (dotted key, low, high, log scale)
FIT_KEYS = (
    ("controller.loop1.kp", 0.05, 30.0, True),
    ("controller.loop1.ki", 0.05, 50.0, True),
    ("controller.loop1.kd", 0.002, 1.0, True),
    ("controller.loop2.kp", 0.03, 10.0, True),
    ("controller.loop2.ki", 0.1, 100.0, True),
    ("controller.loop2.kd", 0.001, 1.0, True),
    ("controller.loop2.filter_hz", 20.0, 450.0, True),
    ("plant.coulomb_friction_N", 0.005, 0.08, True),
    ("noise.bandwidth_hz", 10.0, 490.0, True),
    ("profile.winding_radius_m", 0.010, 0.050, False),   # the thesis cases' coil (the thesis gives none)
)
#: solved for each candidate so its section-4.3 target is met exactly (1-D each):
#: key -> (case, measure index, thesis value, probe values)
SOLVED_KEYS = {   # (issue 20: the painted line is the shaft mode now; the unbalance is assumed)
    "disturbances.shaft_mode.rms_urad": ("pid_constant", 0, 1.53, (100.0, 500.0)),
}
CH4 = ("constant", "constant_noise", "slowzone_friction", "slowzone_friction_noise", "slowzone_feedforward",
       "constant_feedforward")
CH4_TARGETS = {"constant": 0.14, "constant_noise": 0.19, "slowzone_friction": 0.46,
               "slowzone_friction_noise": 0.32, "slowzone_feedforward": 0.24}
S43 = ("pid_constant", "pid_slowzone", "ff_constant", "ff_slowzone")
#: section-4.3 figures fitted through the searched parameters: (case, measure index) -> thesis value
S43_TARGETS = {("pid_constant", 1): 0.37, ("pid_slowzone", 1): 0.49}
FIT_TARGETS = ([f"chapter4 {k}" for k in CH4_TARGETS]
               + ["section4.3 pid_constant raw", "section4.3 ff_constant avg", "section4.3 pid_constant avg",
                  "section4.3 pid_slowzone avg", "chapter4 orderings (4)"])
BLOCK = 25  # 50 ms at 500 Hz
#: the largest dancer excursion a case may reach: 1 mm short of the spring probe [mm]
PROBE_CLEAR_MM = -1e3 * load_scenario("constant").plant.probe_position - 1.0


@lru_cache(maxsize=None)
def _base(name: str):
    return load_scenario(name)


def _run(name: str, values: dict[str, float], seeds, sanity: dict) -> tuple[float, float, float] | None:
    """(true std, raw std, avg std) of the load cell / true tension, mean over seeds (None: diverged)."""
    sc = _base(name).with_values(values, "fit")
    random = sc.noise.enabled or sc.disturbances.enabled
    rows = []
    for s in (seeds if random else (0,)):
        r = run_scenario(sc, raise_on_divergence=False, seed_offset=s)
        if r.diverged_at_s is not None:
            return None
        true = units.n_to_gf(r.signals["tension_N"])
        meas = units.n_to_gf(r.signals["tension_meas_N"])
        sanity["dancer_mm"] = max(sanity.get("dancer_mm", 0.0), r.metrics["dancer_peak_mm"])
        sanity["t_min"] = min(sanity.get("t_min", math.inf), float(true[int(2.0 * 500):].min()))
        if name == "constant":
            sanity["tail"] = float(true[-1000:].std())
        rows.append((float(true.std()), float(meas.std()), float(block_means(meas, BLOCK).std())))
    return tuple(float(v) for v in np.mean(rows, axis=0))


def _solve(values: dict[str, float], key: str, seeds, sanity: dict) -> tuple[float, bool, tuple]:
    """The value of ``key`` that meets its target: two probes with the figure's square taken
    as linear in the value's square (an additive, independent source), then one secant
    step on the figure itself; (value, reachable, the figures at that value)."""
    case, i, target, (p1, p2) = SOLVED_KEYS[key]
    f1 = _run(case, {**values, key: p1}, seeds, sanity)
    f2 = _run(case, {**values, key: p2}, seeds, sanity)
    if f1 is None or f2 is None:
        return math.nan, False, ()
    y1, y2 = f1[i + 1] ** 2, f2[i + 1] ** 2
    slope = (y2 - y1) / (p2 * p2 - p1 * p1)
    if slope <= 0:
        return p1, False, f1
    v2 = (target * target - (y1 - slope * p1 * p1)) / slope
    if v2 < 0:
        return 0.0, False, f1 if p1 == 0.0 else f2
    v = math.sqrt(v2)
    f3 = _run(case, {**values, key: v}, seeds, sanity)
    if f3 is None:
        return math.nan, False, ()
    near, fn = (p1, f1) if abs(p1 - v) < abs(p2 - v) else (p2, f2)
    if abs(f3[i + 1] - fn[i + 1]) > 1e-9 and v != near:
        v_new = v + (target - f3[i + 1]) * (v - near) / (f3[i + 1] - fn[i + 1])
        if 0.0 <= v_new <= 2.0 * max(p1, p2):
            f4 = _run(case, {**values, key: v_new}, seeds, sanity)
            if f4 is not None:
                return v_new, True, f4
    return v, True, f3


def figures(values: dict[str, float], seeds=FIT_SEEDS, full: bool = False) -> dict:
    """The fit's figures at ``values``: chapter 4 the true tension's std per case; the
    solved section-4.3 parameters and the (raw, avg) load-cell std of the cases they were
    solved on (``full``: of all four winding cases); the sanity figures (constant case's
    last 2 s std, largest dancer excursion, lowest true tension once winding). Mean over
    ``seeds`` where a case is random; {} if a run diverged."""
    out: dict = {}
    sanity: dict = {}
    values = dict(values)
    for name in CH4:
        r = _run(name, values, seeds, sanity)
        if r is None:
            return {}
        out[name] = r[0]
    out["unreachable"] = []
    for key, (case, _, _, _) in SOLVED_KEYS.items():
        v, ok, fig = _solve(values, key, seeds, sanity)
        if not math.isfinite(v):
            return {}
        values[key] = v
        out[case] = (fig[1], fig[2])
        if not ok:
            out["unreachable"].append(key)
    out["solved"] = {k: values[k] for k in SOLVED_KEYS}
    for name in S43:
        if name in out or not (full or any(c == name for c, _ in S43_TARGETS)):
            continue
        r = _run(name, values, seeds, sanity)
        if r is None:
            return {}
        out[name] = (r[1], r[2])
    out.update({"tail": sanity.get("tail", 0.0), "dancer_mm": sanity.get("dancer_mm", 0.0),
                "t_min": sanity.get("t_min", math.inf)})
    return out


def objective(f: dict) -> float:
    if not f:
        return 100.0
    err = sum(math.log(f[k] / v) ** 2 for k, v in CH4_TARGETS.items())
    err += sum(math.log(f[case][i] / target) ** 2 for case, i, target, _ in SOLVED_KEYS.values())
    err += sum(math.log(f[case][i] / target) ** 2 for (case, i), target in S43_TARGETS.items())
    pen = 10.0 * max(0.0, f["constant"] - 0.95 * f["constant_noise"])
    pen += 10.0 * max(0.0, f["slowzone_friction_noise"] - 0.9 * f["slowzone_friction"])
    pen += 10.0 * max(0.0, f["slowzone_feedforward"] - 0.9 * f["slowzone_friction_noise"])
    pen += 10.0 * max(0.0, f["constant_feedforward"] - f["constant_noise"])
    pen += 20.0 * max(0.0, f["tail"] - 0.01)             # the constant case settles
    pen += 1.0 * max(0.0, f["dancer_mm"] - PROBE_CLEAR_MM)   # the dancer stays clear of the spring probe
    pen += 2.0 * max(0.0, 2.5 - f["t_min"])              # no near-slack fiber while winding at 6 g
    return err + pen


def point(x: np.ndarray) -> dict[str, float]:
    return {k: float(10 ** v if log else v) for (k, _, _, log), v in zip(FIT_KEYS, x)}


def score(x: np.ndarray) -> float:
    return objective(figures(point(x)))


def main() -> None:
    from scipy.optimize import differential_evolution

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--generations", type=int, default=40)
    ap.add_argument("--popsize", type=int, default=8)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default="studies/fit.json")
    ap.add_argument("--start", help="JSON file of a previous fit: its values join the first generation")
    ap.add_argument("--polish", type=int, default=0, metavar="N",
                    help="after the search (or from --start with --generations 0), N Nelder-Mead evaluations")
    args = ap.parse_args()
    bounds = [(math.log10(lo), math.log10(hi)) if log else (lo, hi) for _, lo, hi, log in FIT_KEYS]
    t0 = time.time()
    best = {"f": math.inf}

    def report(xk, convergence=0.0):
        gen = report.gen = getattr(report, "gen", 0) + 1
        f = score(xk)
        elapsed = time.time() - t0
        eta = elapsed / gen * (args.generations - gen)
        if f < best["f"]:
            figs = figures(point(xk), full=True)
            best.update(f=f, x={**point(xk), **figs.get("solved", {})})
            with open(args.out, "w") as fh:
                json.dump({"objective": f, "values": best["x"], "figures": figs}, fh, indent=1)
        print(f"gen {gen}/{args.generations} best {best['f']:.4f} elapsed {elapsed:.0f} s eta {eta:.0f} s",
              file=sys.stderr, flush=True)

    x0 = None
    if args.start:
        start = json.loads(open(args.start).read())["values"]
        x0 = [math.log10(start[k]) if log else start[k] for k, _, _, log in FIT_KEYS]
        x0 = [min(max(v, lo), hi) for v, (lo, hi) in zip(x0, bounds)]
    if args.generations > 0:
        res = differential_evolution(score, bounds, maxiter=args.generations, popsize=args.popsize, seed=args.seed,
                                     tol=1e-8, polish=False, workers=args.workers, updating="deferred",
                                     callback=report, x0=x0)
        x, fun = res.x, float(res.fun)
    else:
        x, fun = np.asarray(x0, float), score(np.asarray(x0, float))
    if args.polish:
        from scipy.optimize import minimize

        evals = {"n": 0}

        def bounded(v):
            evals["n"] += 1
            if evals["n"] % 10 == 0:
                print(f"polish {evals['n']}/{args.polish} best {best['f']:.4f}", file=sys.stderr, flush=True)
            inside = all(lo <= vi <= hi for vi, (lo, hi) in zip(v, bounds))
            f = score(v) if inside else 100.0
            if f < best["f"]:
                figs = figures(point(v), full=True)
                best.update(f=f, x={**point(v), **figs.get("solved", {})})
                with open(args.out, "w") as fh:
                    json.dump({"objective": f, "values": best["x"], "figures": figs}, fh, indent=1)
            return f

        res = minimize(bounded, x, method="Nelder-Mead", options={"maxfev": args.polish, "xatol": 1e-3, "fatol": 1e-4,
                                                                     "initial_simplex": None})
        if res.fun < fun:
            x, fun = res.x, float(res.fun)
    figs = figures(point(x), full=True)
    print(json.dumps({"objective": fun, "values": {**point(x), **figs.get("solved", {})}, "figures": figs},
                     indent=1))


if __name__ == "__main__":
    main()

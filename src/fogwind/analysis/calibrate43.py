"""How the fitted values of ``sensors.toml`` were found: a seeded random search.

``python -m fogwind.analysis.calibrate43 [--evals N] [--seed S]`` mutates, around the best
point so far, the section-4.3 parameters the thesis does not give (:data:`SPACE`: the
fiber-transmitted shaft vibration level and resonance Q, the ride-clamp unbalance, the
theta servo bandwidth, the feedforward potentiometer gain, and the machine's loop gains,
which are then written to ``sensors.toml`` ``[experiment.gains]``),
runs the four winding cases on the twin for each of :data:`SEEDS` and minimises the
squared log-error of the seed-mean figures to the thesis's five winding figures, plus
:data:`PENALTY` per thesis conclusion that does not hold, :data:`SEED_PENALTY` per
conclusion and seed that does not, and 0.1 per single-seed figure outside the +-25 %
tolerance. The supply-unit plant, friction, limits and filters stay
the tension area's. A resonance calibration (broadband shaft excitation) is searched
with the shaft's free frequency re-placed at every point so the closed-loop resonance
stays at 59.62 Hz (:data:`SPACE_RESONANCE`). It prints the best parameters and their figures; the shipped values
are these rounded to 3 digits (``--evals 150 --seed 7``, started from the round-1 values
with the unbalance at 0.7 N m, its phase at 180 deg and the feedforward gain at 1.2, the
region a phase scan showed both averaged-std conclusions holding in).
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from fogwind.analysis.averaging import block_means

SPACE = {  # (section, key): (low, high, how it is mutated: "log", "lin" or "wrap" (an angle))
    ("winding", "vibration_std_g"): (0.05, 2.5, "log"),
    ("winding", "resonance_q"): (1.0, 30.0, "log"),
    ("theta_axis", "unbalance_Nm"): (0.001, 2.0, "log"),
    ("theta_axis", "servo_bandwidth_hz"): (1.0, 30.0, "log"),
    ("theta_axis", "feedforward_gain"): (0.3, 1.5, "lin"),
    ("theta_axis", "unbalance_phase_deg"): (0.0, 360.0, "wrap"),
    ("gains", "loop1_kp"): (0.05, 5.0, "log"),
    ("gains", "loop1_ki"): (0.1, 50.0, "log"),
    ("gains", "loop1_kd"): (1e-3, 0.3, "log"),
    ("gains", "loop2_kp"): (0.2, 10.0, "log"),
    ("gains", "loop2_ki"): (0.5, 100.0, "log"),
    ("gains", "loop2_kd"): (1e-4, 0.5, "log"),
}


#: mechanism A's parameters (``[fiber_path]``, ``[shaft_mode]``), searched when the
#: calibration has the section; ranges are the physically plausible ones
#: (fiber: a tight glass fiber's E A / L is ~2000 N/m, in series with the guide wheel
#: and load-cell compliance; motor share of the axis inertia; shaft torsion 40-200 Hz)
SPACE_MECHANISM_A = {
    ("fiber_path", "stiffness_Npm"): (200.0, 3000.0, "log"),
    ("shaft_mode", "motor_inertia_kgm2"): (0.003, 0.015, "log"),
    ("shaft_mode", "mode_hz"): (40.0, 200.0, "log"),
    ("shaft_mode", "damping_ratio"): (0.01, 0.3, "log"),
    ("shaft_mode", "torque_std_Nm"): (0.01, 3.0, "log"),
    ("shaft_mode", "excitation_q"): (1.0, 30.0, "log"),
}


#: a resonance calibration (``[shaft_mode]`` with broadband excitation, no
#: ``excitation_q``): the servo's damping is searched too, the shaft's free frequency is
#: not (it is placed so the closed-loop resonance stays at ``excitation_hz``: see
#: :func:`fogwind.analysis.mechanism_a.place_resonance`), and a point whose resonance is
#: damped more than :data:`MAX_RESONANCE_DAMPING` is rejected
SPACE_RESONANCE = {("theta_axis", "servo_damping_ratio"): (1.0, 8.0, "log")}
MAX_RESONANCE_DAMPING = 0.1


def is_resonance(cal) -> bool:
    """Whether ``cal``'s 59.62 Hz line is a closed-loop shaft resonance under broadband excitation."""
    return cal.shaft_mode is not None and cal.shaft_mode.excitation_q is None


def search_space(cal) -> dict:
    """:data:`SPACE`, plus :data:`SPACE_MECHANISM_A` for the sections ``cal`` has (for a
    resonance calibration, :data:`SPACE_RESONANCE` instead of the placed or absent keys)."""
    space = dict(SPACE)
    space.update({k: v for k, v in SPACE_MECHANISM_A.items() if getattr(cal, k[0]) is not None})
    if is_resonance(cal):
        for key in ("mode_hz", "excitation_q"):
            space.pop(("shaft_mode", key))
        space.update(SPACE_RESONANCE)
    return space


def admissible(cal) -> bool:
    """Place a resonance calibration's shaft mode (in place); False when it cannot be put
    at ``excitation_hz`` or is damped more than :data:`MAX_RESONANCE_DAMPING`. Other
    calibrations are always admissible."""
    if not is_resonance(cal):
        return True
    from fogwind.analysis.mechanism_a import closed_loop_modes, place_resonance

    try:
        place_resonance(cal, cal.shaft_mode.excitation_hz)
    except ValueError:
        return False
    return closed_loop_modes(cal)[0][1] <= MAX_RESONANCE_DAMPING


PENALTY = 0.2  # per thesis conclusion that does not hold (with the reproduce margin)
SEED_PENALTY = 0.05  # per conclusion and single seed that does not hold (the tests want 4 of 5)
SEEDS = (0, 1, 2, 3, 4)  # noise realisations: averaged, and each must stay within tolerance


def figures(cal, seeds=SEEDS, per_seed: list | None = None,
            gains: dict[str, float] | None = None) -> dict[str, tuple[float, float]]:
    """(raw std, 50 ms averaged std) in g of the four winding cases, mean over seeds
    (``per_seed``, if given, receives each seed's figures; ``gains``: loop gains instead
    of the machine's, keys of :data:`fogwind.analysis.experiments43.GAIN_KEYS`)."""
    from fogwind.analysis.experiments43 import WIND_CASES, run_case

    m = int(round(cal.daq.block_s * cal.daq.sample_rate_hz))
    out = {}
    for name in WIND_CASES:
        vals = []
        for s in seeds:
            r = run_case(name, cal, seed_offset=s, gains=gains)
            if r.notes:
                return {}
            vals.append((float(r.tension_g.std()), float(block_means(r.tension_g, m).std())))
        out[name] = tuple(float(np.mean(v)) for v in zip(*vals))
        if per_seed is not None:
            per_seed.append((name, vals))
    return out


def outside_tolerance(per_seed: list) -> int:
    """How many single-seed figures miss the thesis's by more than the tolerance."""
    from fogwind.analysis.reproduce import THESIS, TOLERANCE

    bad = 0
    for name, vals in per_seed:
        for raw, avg in vals:
            for ours, target in zip((raw, avg), THESIS[name]):
                bad += target is not None and abs(ours / target - 1) > TOLERANCE
    return bad


def objective(f: dict, per_seed: list | None = None) -> float:
    from fogwind.analysis.reproduce import THESIS, conclusions

    if not f:
        return math.inf
    err = 0.0
    for name, (raw, avg) in f.items():
        t_raw, t_avg = THESIS[name]
        if t_raw is not None:
            err += math.log(raw / t_raw) ** 2
        if t_avg is not None:
            err += math.log(avg / t_avg) ** 2
    err += sum(PENALTY for c in conclusions(f) if not c["holds"])
    if per_seed is not None:
        err += 0.1 * outside_tolerance(per_seed)
        err += SEED_PENALTY * sum(not c["holds"] for fs in seed_figures(per_seed) for c in conclusions(fs))
    return err


def seed_figures(per_seed: list) -> list[dict[str, tuple[float, float]]]:
    """The figures of each noise seed separately (from ``figures(per_seed=...)``)."""
    n = len(per_seed[0][1]) if per_seed else 0
    return [{name: vals[i] for name, vals in per_seed} for i in range(n)]


def _get(point, sec: str, key: str) -> float:
    cal, gains = point
    return gains[key] if sec == "gains" else getattr(getattr(cal, sec), key)


def _set(point, sec: str, key: str, value: float) -> None:
    cal, gains = point
    if sec == "gains":
        gains[key] = value
    else:
        setattr(getattr(cal, sec), key, value)


def search(evals: int, seed: int, progress=None, *, step_log: float = 0.4, step_lin: float = 0.15,
           mutate: float = 0.5):
    """Random search from the shipped calibration and its gains; returns
    ``(score, (calibration, gains))``. ``progress(i, best_score)`` is called per evaluation.
    Each step mutates a parameter with probability ``mutate``: by a normal step of
    ``step_log`` in log, or of ``step_lin`` times its range (linear and angles)."""
    from fogwind.analysis.experiments43 import machine_gains
    from fogwind.analysis.sensors import load_calibration

    rng = np.random.default_rng(seed)
    base = load_calibration().model_copy(deep=True)  # placing a resonance edits it
    space = search_space(base)

    def score_of(point):
        if not admissible(point[0]):
            return math.inf
        ps: list = []
        return objective(figures(point[0], per_seed=ps, gains=point[1]), ps)

    start = (base, machine_gains(base))
    best = (score_of(start), start)
    for i in range(evals):
        point = (best[1][0].model_copy(deep=True), dict(best[1][1]))
        for (sec, key), (lo, hi, how) in space.items():
            if rng.random() < mutate:  # mutate some of the parameters around the best
                cur = _get(point, sec, key)
                if how == "log":
                    v = math.exp(np.clip(math.log(cur) + rng.normal(0, step_log), math.log(lo), math.log(hi)))
                elif how == "wrap":
                    v = float(lo + (cur - lo + rng.normal(0, step_lin * (hi - lo))) % (hi - lo))
                else:
                    v = float(np.clip(cur + rng.normal(0, step_lin * (hi - lo)), lo, hi))
                _set(point, sec, key, v)
        score = score_of(point)
        if score < best[0]:
            best = (score, point)
        if progress is not None:
            progress(i, best[0])
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--evals", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--step-log", type=float, default=0.4, help="normal step of log-scaled parameters")
    ap.add_argument("--step-lin", type=float, default=0.15, help="normal step of the others, times their range")
    ap.add_argument("--mutate", type=float, default=0.5, help="probability that a parameter moves in a step")
    args = ap.parse_args()
    from rich.progress import Progress

    with Progress() as bar:
        task = bar.add_task("calibrate43", total=args.evals)
        score, point = search(args.evals, args.seed, step_log=args.step_log, step_lin=args.step_lin,
                              mutate=args.mutate,
                              progress=lambda i, b: bar.update(task, completed=i + 1, description=f"best {b:.3f}"))
    print(f"objective {score:.4f}")
    keys = list(search_space(point[0])) + ([("shaft_mode", "mode_hz")] if is_resonance(point[0]) else [])
    for (sec, key) in keys:
        where = "sensors.toml [experiment.gains]" if sec == "gains" else f"sensors.toml [{sec}]"
        print(f"{where} {key} = {_get(point, sec, key):.4g}")
    for name, (raw, avg) in figures(point[0], gains=point[1]).items():
        print(f"{name:14s} raw {raw:.3f} g  avg {avg:.3f} g")


if __name__ == "__main__":
    main()

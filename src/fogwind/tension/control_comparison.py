"""``fogwind reproduce control``: fogwind's tension controllers against the thesis's, side by side.

Every controller runs the same two section-4.3 conditions on the one supply-unit model in
its machine profile (every measured disturbance on, 90 dps, 6 g, 10 s at 500 Hz):
``constant_speed`` (scenario ``pid_constant``, thesis Fig. 4.19) and ``slow_zone``
(``pid_slowzone``, Fig. 4.20). Controllers (:data:`CONTROLLERS`): the thesis's PID, the
thesis's PID with its analog feedforward from the theta motor command, and fogwind's named
controller sets of the model file (``[controllers.NAME]``).

Figures, as the thesis gives them: ``raw_std_g`` (the load-cell record's std) and
``avg_std_g`` (std of its 50 ms block means), plus the same two of the true tension
(``true_*``: what the coil gets; the twin knows it, a machine does not). Each on the
hold-out noise seeds (never used to fit the model nor to design a controller): mean and
worst. Robustness: each controller, designed for the nominal unit, runs on
:data:`N_PLANTS` plants with every parameter of :data:`PERTURBED` drawn uniformly within
+-20 % (seeded), each on one hold-out seed; a plant counts as stable when the run does not
diverge and ends settled (:func:`settled`). ``measurement_floor``: the same figures of the
load-cell disturbance alone (a perfectly constant tension read by that load cell), which
no controller can go below.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from fogwind import units
from fogwind.cli_support import ensure_dir, to_json_text
from fogwind.outputs import write_text
from fogwind.tension.validation import load_fit_record, seed_sets

#: controller id -> (what it is, the model's controller set or None for the base [controller],
#: feedforward on); each set's feedforward source is the set's own (``feedforward.source``)
CONTROLLERS: dict[str, tuple[str, str | None, bool]] = {
    "thesis_pid": ("the thesis's PID, gains fitted to its machine (Figs 4.19, 4.20)", None, False),
    "thesis_analog_ff": ("the thesis's PID + its analog feedforward from the theta motor command (Figs 4.22, 4.23)",
                         "thesis_analog_ff", True),
    "fogwind_notch": ("fogwind: retuned loops, notch on the 59.62 Hz shaft line", "fogwind_notch", False),
    "fogwind_ff": ("fogwind: + software feedforward from the theta command", "fogwind_ff", True),
    "fogwind_learning": ("fogwind: + learning control of the once-per-rev error", "fogwind_learning", True),
}
#: condition id -> (scenario, what it is)
CONDITIONS: dict[str, tuple[str, str]] = {
    "constant_speed": ("pid_constant", "winding at 90 dps constant speed (thesis Fig. 4.19)"),
    "slow_zone": ("pid_slowzone", "winding with the 60 dps slow zone once per revolution (thesis Fig. 4.20)"),
}
#: the thesis's machine (section 4.3, PID) and the issue's goal, per condition [g]
THESIS = {"constant_speed": {"raw_std_g": 1.53, "avg_std_g": 0.37}, "slow_zone": {"raw_std_g": None, "avg_std_g": 0.49}}
GOAL = {"constant_speed": {"raw_std_g": 0.8, "avg_std_g": 0.15}, "slow_zone": {"raw_std_g": None, "avg_std_g": 0.2}}
#: the plant parameters perturbed (every dynamic one; the travel limits, end stops and probe are geometry)
PERTURBED = ("J_s", "J_d", "M_d", "B_rs", "B_rd", "B_ld", "r_s", "r_d", "k1", "k2", "c1", "c2", "arm_length",
             "coulomb_friction_N")
PERTURBATION = 0.2
N_PLANTS = 60
PLANT_SEED = 14
BLOCK_S = 0.05
#: a run ends settled when its last SETTLE_WINDOW_S of true tension stay within this of the set point
SETTLE_WINDOW_S = 2.0
SETTLED_BAND_G = 1.0


def _block_std(g: np.ndarray, m: int) -> float:
    nb = g.size // m
    return float(g[:nb * m].reshape(nb, m).mean(axis=1).std()) if nb else 0.0


def figures(res, record_rate_hz: float) -> dict[str, float]:
    """raw/avg std [g] of a run's load-cell record and of its true tension."""
    m = max(1, int(round(BLOCK_S * record_rate_hz)))
    meas = units.n_to_gf(res.signals["tension_meas_N"])
    true = units.n_to_gf(res.signals["tension_N"])
    return {"raw_std_g": float(meas.std()), "avg_std_g": _block_std(meas, m),
            "true_raw_std_g": float(true.std()), "true_avg_std_g": _block_std(true, m)}


def settled(res, set_g: float) -> bool:
    """The run did not diverge and its last :data:`SETTLE_WINDOW_S` of true tension stay
    within :data:`SETTLED_BAND_G` of the set point (mean and every sample)."""
    if res.diverged_at_s is not None:
        return False
    true = units.n_to_gf(res.signals["tension_N"])
    tail = true[res.t >= res.t[-1] - SETTLE_WINDOW_S]
    return bool(tail.size and np.all(np.isfinite(tail)) and np.max(np.abs(tail - set_g)) <= SETTLED_BAND_G)


def _feedforward_source(controller: str) -> str | None:
    """The feedforward source ``controller`` runs (None: its feedforward is off)."""
    if not CONTROLLERS[controller][2]:
        return None
    return controller_scenario("constant_speed", controller).controller.feedforward.source


def controller_scenario(condition: str, controller: str):
    """The scenario of ``condition`` run by ``controller`` (ids of :data:`CONDITIONS`, :data:`CONTROLLERS`)."""
    from fogwind.tension.simulate import load_scenario
    from fogwind.tension.unit_model import load_unit_model

    scenario, _ = CONDITIONS[condition]
    _, cset, ff_on = CONTROLLERS[controller]
    sc = load_scenario(scenario)
    cfg = sc.controller
    if cset is not None:
        cfg = load_unit_model(sc.model, sc.model_profile).with_controller(cset).controller
    return sc.model_copy(update={"controller": cfg, "feedforward": ff_on, "name": f"{controller}_{condition}"})


def perturbed_plants(nominal, n: int = N_PLANTS, seed: int = PLANT_SEED, relative: float = PERTURBATION):
    """``n`` copies of ``nominal`` (PlantParams) with each :data:`PERTURBED` parameter
    scaled by a factor drawn uniformly in ``[1 - relative, 1 + relative]`` (seeded)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        f = rng.uniform(1.0 - relative, 1.0 + relative, len(PERTURBED))
        out.append((nominal.model_copy(update={k: getattr(nominal, k) * float(x) for k, x in zip(PERTURBED, f)}),
                    {k: round(float(x), 4) for k, x in zip(PERTURBED, f)}))
    return out


def on_plant(sc, plant, seed_offset: int):
    """Kernel inputs running ``sc``'s controller, designed for its nominal plant, on ``plant``:
    the feedforward (signal and torque per acceleration) stays the nominal design's, the
    plant, its exact-step tables and the initial rest state are ``plant``'s."""
    from fogwind.tension import kernel as K
    from fogwind.tension.simulate import kernel_inputs

    k = kernel_inputs(sc, seed_offset=seed_offset)
    eff = plant if sc.friction else plant.model_copy(update={"coulomb_friction_N": 0.0})
    c = K.controller_array(sc.controller, eff, daq_lsb_N=sc.sensors.daq_lsb_N(), daq_range_N=sc.sensors.daq_range_N(),
                           encoder_lsb_m=sc.sensors.encoder_lsb_m(eff.arm_length), decimation=sc.decimation)
    c[K.C_FF_TORQUE] = k.c[K.C_FF_TORQUE]
    x0 = K.initial_state(eff, sc.tension, 0.0, gain1=sc.controller.gain1)
    return dataclasses.replace(k, x0=x0, p=eff.to_array(), c=c)


def measurement_floor(sc, seeds: list[int]) -> dict[str, float]:
    """Mean raw/avg std [g] over ``seeds`` of the load-cell disturbance alone at the record
    rate (what a perfectly held tension would read): no controller goes below it."""
    from fogwind.tension.simulate import kernel_inputs

    m = max(1, int(round(BLOCK_S * sc.record_rate)))
    raw, avg = [], []
    for s in seeds:
        g = units.n_to_gf(kernel_inputs(sc, seed_offset=s).noise[::sc.decimation])
        raw.append(float(g.std()))
        avg.append(_block_std(g, m))
    return {"raw_std_g": float(np.mean(raw)), "avg_std_g": float(np.mean(avg))}


def _stats(rows: list[dict[str, float]]) -> dict[str, dict[str, float]]:
    return {k: {"mean": float(np.mean([r[k] for r in rows])), "worst": float(np.max([r[k] for r in rows]))}
            for k in rows[0]}


def _meets(condition: str, hold: dict, robust: dict, prefix: str = "") -> bool:
    """The goal on the hold-out means and every perturbed plant stable; ``prefix = "true_"``:
    judged on the true tension instead of the load-cell record."""
    ok = robust["stable"] == robust["plants"]
    for k, lim in GOAL[condition].items():
        if lim is not None:
            ok = ok and hold[prefix + k]["mean"] <= lim
    return bool(ok)


@dataclass
class ControlComparison:
    """The comparison table (see the module docstring) and where its report went."""

    rows: list[dict[str, Any]]
    floors: dict[str, dict[str, float]]
    holdout: list[int]
    report: Path

    def to_json(self) -> dict[str, Any]:
        return {
            "controllers": [{"id": k, "description": d, "controller_set": s, "feedforward": f,
                             "feedforward_source": _feedforward_source(k)} for k, (d, s, f) in CONTROLLERS.items()],
            "conditions": [{"id": k, "scenario": s, "description": d} for k, (s, d) in CONDITIONS.items()],
            "holdout_seeds": self.holdout, "thesis": THESIS, "goal": GOAL,
            "perturbation": {"relative": PERTURBATION, "parameters": list(PERTURBED), "plants": N_PLANTS,
                             "seed": PLANT_SEED, "settled_band_g": SETTLED_BAND_G, "settle_window_s": SETTLE_WINDOW_S},
            "measurement_floor": self.floors,
            "results": self.rows,
            "report": str(self.report),
        }

    def render_text(self) -> str:
        n = self.rows[0]["perturbed"]["plants"] if self.rows else 0
        lines = ["tension control on the twin (machine disturbances on, 90 dps, 6 g): load-cell std, hold-out seeds "
                 f"{self.holdout[0]}-{self.holdout[-1]} mean (worst), and over {n} plants perturbed +-20 %",
                 f"{'controller':<18}{'condition':<16}{'raw [g]':>16}{'avg [g]':>16}{'true raw [g]':>14}"
                 f"{'stable':>9}{'worst avg':>11}  goal"]
        for r in self.rows:
            h, p = r["holdout"], r["perturbed"]
            lines.append(f"{r['controller']:<18}{r['condition']:<16}"
                         f"{h['raw_std_g']['mean']:>8.3f} ({h['raw_std_g']['worst']:.3f})"
                         f"{h['avg_std_g']['mean']:>8.3f} ({h['avg_std_g']['worst']:.3f})"
                         f"{h['true_raw_std_g']['mean']:>14.3f}{p['stable']:>5}/{p['plants']:<3}"
                         f"{_fmt(p['worst_avg_std_g']):>11}  {'met' if r['meets_goal'] else 'not met'}"
                         f"{' (true tension: met)' if r['meets_goal_true_tension'] and not r['meets_goal'] else ''}")
        for c, f in self.floors.items():
            lines.append(f"measurement floor, {c}: raw {f['raw_std_g']:.3f} g, avg {f['avg_std_g']:.3f} g "
                         "(the load-cell disturbance alone)")
        lines.append(f"report: {self.report}")
        return "\n".join(lines)


def _fmt(v):
    return "-" if v is None else f"{v:.3f}"


def compare_controllers(out: Path, *, controllers=None, conditions=None, n_plants: int = N_PLANTS,
                        holdout: list[int] | None = None, progress=None) -> ControlComparison:
    """Run every controller on every condition, on the hold-out seeds and the perturbed
    plants; write ``out/report.md`` and ``out/control.json``. ``progress()`` after each run."""
    from fogwind.tension.simulate import run_scenario

    out = ensure_dir(out)
    hold = holdout if holdout is not None else seed_sets(load_fit_record())[1]
    rows, floors = [], {}
    for cond in conditions or CONDITIONS:
        for ctrl in controllers or CONTROLLERS:
            sc = controller_scenario(cond, ctrl)
            set_g = units.n_to_gf(sc.tension)
            if cond not in floors:
                floors[cond] = measurement_floor(sc, hold)
            per_seed, unsettled = [], []
            for s in hold:
                res = run_scenario(sc, raise_on_divergence=False, seed_offset=s)
                if not settled(res, set_g):
                    unsettled.append(s)
                per_seed.append(figures(res, sc.record_rate) if res.diverged_at_s is None else
                                {k: math.inf for k in ("raw_std_g", "avg_std_g", "true_raw_std_g", "true_avg_std_g")})
                if progress is not None:
                    progress()
            stable, worst, worst_plant = 0, None, None
            plants = perturbed_plants(sc.plant, n_plants)
            for i, (plant, factors) in enumerate(plants):
                seed = hold[i % len(hold)]
                res = run_scenario(sc, raise_on_divergence=False, seed_offset=seed, inputs=on_plant(sc, plant, seed))
                ok = settled(res, set_g)
                stable += ok
                if res.diverged_at_s is None:
                    f = figures(res, sc.record_rate)
                    if worst is None or f["avg_std_g"] > worst["avg_std_g"]:
                        worst, worst_plant = f, {"index": i, "seed": seed, "factors": factors}
                if progress is not None:
                    progress()
            robust = {"plants": len(plants), "stable": int(stable),
                      "worst_raw_std_g": None if worst is None else worst["raw_std_g"],
                      "worst_avg_std_g": None if worst is None else worst["avg_std_g"],
                      "worst_true_raw_std_g": None if worst is None else worst["true_raw_std_g"],
                      "worst_plant": worst_plant}
            hstats = _stats(per_seed)
            rows.append({"controller": ctrl, "condition": cond, "holdout": hstats, "holdout_unsettled_seeds": unsettled,
                         "perturbed": robust, "meets_goal": _meets(cond, hstats, robust),
                         "meets_goal_true_tension": _meets(cond, hstats, robust, "true_")})
    report = out / "report.md"
    result = ControlComparison(rows, floors, list(hold), report)
    write_text(report, _markdown(result))
    write_text(out / "control.json", to_json_text(result.to_json()) + "\n")
    return result


def reproduce_control(out: Path) -> ControlComparison:
    """``fogwind reproduce control``: :func:`compare_controllers` with a progress bar."""
    from rich.console import Console
    from rich.progress import Progress

    hold = seed_sets(load_fit_record())[1]
    total = len(CONTROLLERS) * len(CONDITIONS) * (len(hold) + N_PLANTS)
    console = Console(stderr=True)   # stdout stays the result; no bar off a terminal
    with Progress(console=console, transient=True, disable=not console.is_terminal) as bar:
        task = bar.add_task("controllers x conditions x (hold-out seeds + perturbed plants)", total=total)
        return compare_controllers(out, progress=lambda: bar.advance(task))


def _markdown(res: ControlComparison) -> str:
    lines = ["# Tension control: fogwind's controllers against the thesis's, on the twin", "",
             "The one supply-unit model in its machine profile (every section-4.3 disturbance on), 90 dps, 6 g, "
             f"10 s at 500 Hz. Hold-out noise seeds {res.holdout[0]}-{res.holdout[-1]} (never fitted, never tuned on): "
             f"mean (worst). Robustness: {res.rows[0]['perturbed']['plants'] if res.rows else 0} plants with {', '.join(PERTURBED)} each within +-20 % "
             f"(seed {PLANT_SEED}); stable = no divergence and the last {SETTLE_WINDOW_S:g} s within "
             f"{SETTLED_BAND_G:g} g of the set point.", "",
             "| controller | condition | raw std [g] | avg std [g] | true raw [g] | true avg [g] | stable plants | "
             "worst avg over plants [g] | goal (load cell) | goal (true tension) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in res.rows:
        h, p = r["holdout"], r["perturbed"]
        cell = lambda k: f"{h[k]['mean']:.3f} ({h[k]['worst']:.3f})"  # noqa: E731
        lines.append(f"| {r['controller']} | {r['condition']} | {cell('raw_std_g')} | {cell('avg_std_g')} | "
                     f"{cell('true_raw_std_g')} | {cell('true_avg_std_g')} | {p['stable']}/{p['plants']} | "
                     f"{_fmt(p['worst_avg_std_g'])} | {'met' if r['meets_goal'] else 'not met'} | "
                     f"{'met' if r['meets_goal_true_tension'] else 'not met'} |")
    lines += ["", "Measurement floor (the load-cell disturbance alone, mean over the hold-out seeds):", ""]
    for c, f in res.floors.items():
        lines.append(f"- {c}: raw {f['raw_std_g']:.3f} g, averaged {f['avg_std_g']:.3f} g")
    return "\n".join(lines) + "\n"

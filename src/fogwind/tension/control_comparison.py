"""``fogwind reproduce control``: every controller set of the model against the thesis's PID,
over the model's uncertainty.

Controllers (:func:`controllers_of`): the unit model's own registry, its base
``[controller]`` (``thesis_pid``, the thesis's PID) and every ``[controllers.NAME]`` of the
model file, in file order: a set added to the model file is compared without another
edit. A set runs with its feedforward switched on when it names a machine feedforward
source (``theta_command``, the thesis's analog circuit, or ``theta_reference``, fogwind's
software feedforward); ``profile`` (the chapter-4 simulation's) stays off, as on the thesis's
machine.

Conditions (:data:`CONDITIONS`): the two section-4.3 ones, 90 dps, 6 g, 10 s at 500 Hz on
the model's machine profile: ``constant_speed`` (scenario ``pid_constant``, Fig. 4.19) and
``slow_zone`` (``pid_slowzone``, Fig. 4.20).

Machines (:func:`fogwind.tension.unit_model.model_machine_draws`): ``draws`` machine draws
(default 100): the posterior's (a seeded subsample), or without a posterior file the
``[priors]`` sampled (labelled *prior predictive*), or without either the nominal model; and
beside each, the model file's ``[uncertainty]`` spreads the posterior does not cover (the
shaft line's frequency and damping, friction, unbalance, the coil's radius). Draw ``i``
runs on the hold-out noise seed ``holdout[i % len]`` (seeds never used to fit the model
nor to design a controller). Every controller runs every draw: the comparison is paired.

A controller is designed for the nominal model and runs unchanged on a drawn machine: its
loops, its feedforward torque per acceleration and its software feedforward's trajectory
are the nominal design's (built on the draw's coil radius, which the program gives the
machine); the machine's physics and what it measures (the plant, the disturbances, the
theta motor's command the analog feedforward reads) are the draw's. A posterior column of
``controller.*`` is the thesis's own controller, whose gains the thesis never published
(they are calibrated): it applies to the sets that keep the thesis's loops (set no
``loop1.*``/``loop2.*`` key of their own: ``thesis_pid``, ``thesis_analog_ff``), except a key
the set sets itself. A set with loops of its own runs the values its file gives (what a
machine running it would load), whatever the thesis's machine ran.

Figures per run (grams, :mod:`fogwind.tension.control_draws`): ``raw_std_g`` (the
load-cell record's std), ``avg_std_g`` (std of its 50 ms block means), and the same two of
the coil-side tension (``coil_*``, what the coil receives, ``coil_tension_N``). Each row
gives per figure the median and the 90 % interval over draws, ``beats_thesis_fraction``
(paired, against ``thesis_pid``) and ``beats_thesis`` (that fraction at least 95 %), and
the goal's share of draws on the load cell and on the coil (met in at least 95 %; a draw
counts only when its run ends settled). The rule: :mod:`fogwind.tension.control_claims`.
``measurement_floor``: the load-cell disturbance alone (a perfectly held tension as that
load cell reads it).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from fogwind.cli_support import ensure_dir, to_json_text
from fogwind.outputs import write_text
from fogwind.tension import control_claims as claims
from fogwind.tension.control_claims import CONDITIONS, GOAL, THESIS, THESIS_CONTROLLER
from fogwind.tension.control_draws import (FIGURES, SETTLE_WINDOW_S, SETTLED_BAND_G, Case, DrawRunner, check_draws,
                                           run_draws)
from fogwind.tension.validation import load_fit_record, seed_sets

#: the feedforward sources a set runs switched on (the machine's; ``profile`` is chapter 4's)
MACHINE_FEEDFORWARD = ("theta_command", "theta_reference")
DEFAULT_DRAWS = 100
DRAW_SEED = 20


# --- the controllers: the model file's registry -----------------------------------------------

@dataclass(frozen=True)
class Controller:
    """One controller set of the model: its name, its own keys (dotted, below ``controller.``,
    as the file sets them over the base), whether its feedforward runs, and a description."""

    name: str
    own_keys: frozenset[str]
    feedforward: bool
    description: str

    @property
    def thesis_loops(self) -> bool:
        """The set keeps the thesis's loops (no ``loop1.*``/``loop2.*`` key of its own): the
        calibrated ``controller.*`` columns of a draw apply to it."""
        return not any(k.startswith(("loop1.", "loop2.")) for k in self.own_keys)


def _leaf_keys(table: dict, prefix: str = "") -> list[str]:
    out = []
    for k, v in table.items():
        out.extend(_leaf_keys(v, f"{prefix}{k}.") if isinstance(v, dict) else [f"{prefix}{k}"])
    return out


def _describe(name: str, cfg, own: frozenset[str], feedforward: bool) -> str:
    if name == THESIS_CONTROLLER:
        return "the model's base [controller]: the thesis's PID, its gains fitted to the thesis's machine"
    loop2 = cfg.loop2
    parts = [f"loop 2 kp {loop2.kp:g}" + (f", notch {loop2.notch_hz:g} Hz" if loop2.notch_hz else "")]
    parts.append(f"feedforward {cfg.feedforward.source}" if feedforward else "no feedforward")
    if cfg.learning.enabled:
        parts.append("learning control")
    return f"[controllers.{name}] over the base ({len(own)} keys): " + "; ".join(parts)


def controllers_of(model: str | Path) -> dict[str, Controller]:
    """Every controller set of ``model`` (shipped name or path): the base ``[controller]``
    (:data:`THESIS_CONTROLLER`) and each ``[controllers.NAME]``, in file order."""
    from fogwind.config import read_toml
    from fogwind.tension.controller_sets import BASE_CONTROLLER
    from fogwind.tension.unit_model import load_unit_model, model_path

    um = load_unit_model(model)
    raw = read_toml(model_path(model)).get("controllers", {})
    out = {BASE_CONTROLLER: Controller(BASE_CONTROLLER, frozenset(), False, "")}
    for name, cfg in um.controllers.items():
        out[name] = Controller(name, frozenset(_leaf_keys(raw.get(name, {}))),
                               cfg.feedforward.source in MACHINE_FEEDFORWARD, "")
    return {n: Controller(n, c.own_keys, c.feedforward, _describe(n, um.with_controller(n).controller, c.own_keys,
                                                                  c.feedforward)) for n, c in out.items()}


def controller_scenario(condition: str, controller: Controller, model: str | Path | None = None):
    """The nominal scenario of ``condition`` run by ``controller`` on ``model`` (default the
    conditions' own model)."""
    from fogwind.tension.simulate import load_scenario
    from fogwind.tension.unit_model import load_unit_model

    scenario, _ = CONDITIONS[condition]
    sc = load_scenario(scenario)
    um = load_unit_model(model if model is not None else sc.model, sc.model_profile).with_controller(controller.name)
    return sc.model_copy(update={"model": str(model if model is not None else sc.model), "plant": um.plant,
                                 "controller": um.controller, "sensors": um.sensors, "noise": um.noise,
                                 "disturbances": um.disturbances, "feedforward": controller.feedforward,
                                 "controller_set": controller.name, "name": f"{controller.name}_{condition}"})


# --- the table --------------------------------------------------------------------------------

def _goal_fraction(condition: str, runs: list[dict], prefix: str) -> float:
    ok = np.array([r["settled"] for r in runs], dtype=bool)
    for k, lim in GOAL[condition].items():
        if lim is not None:
            ok &= np.array([r[prefix + k] <= lim for r in runs], dtype=bool)
    return float(ok.mean()) if ok.size else 0.0


def row_of(condition: str, controller: str, runs: list[dict], thesis_runs: list[dict] | None) -> dict[str, Any]:
    """One row of the table from the runs of ``controller`` over the draws (and, paired,
    those of :data:`THESIS_CONTROLLER`; None for the thesis's own row)."""
    median, interval, beats = {}, {}, None
    for f in FIGURES:
        median[f], interval[f] = claims.summary([r[f] for r in runs])
    if thesis_runs is not None:
        beats = {f: claims.beats_fraction([r[f] for r in runs], [r[f] for r in thesis_runs]) for f in FIGURES}
    goal, goal_coil = _goal_fraction(condition, runs, ""), _goal_fraction(condition, runs, "coil_")
    return {"controller": controller, "condition": condition, "draws": len(runs),
            **{f: median[f] for f in FIGURES}, "median": median, "interval_90": {f: list(v) for f, v in interval.items()},
            "beats_thesis_fraction": beats,
            "beats_thesis": None if beats is None else {f: claims.holds(v) for f, v in beats.items()},
            "settled_draws": int(sum(r["settled"] for r in runs)),
            "goal_fraction": goal, "meets_goal": claims.holds(goal),
            "goal_fraction_coil": goal_coil, "meets_goal_coil": claims.holds(goal_coil)}


@dataclass
class ControlComparison:
    """The comparison table (see the module docstring) and where its report went."""

    rows: list[dict[str, Any]]
    floors: dict[str, dict[str, Any]]
    controllers: dict[str, Controller]
    machines: dict[str, Any]
    holdout: list[int]
    report: Path
    plot: Path | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "controllers": [{"id": c.name, "description": c.description, "feedforward": c.feedforward,
                             "own_keys": sorted(c.own_keys)} for c in self.controllers.values()],
            "conditions": [{"id": k, "scenario": s, "description": d} for k, (s, d) in CONDITIONS.items()],
            "machine_draws": self.machines, "holdout_seeds": self.holdout,
            "rule": {"claim_fraction": claims.CLAIM_FRACTION, "interval": claims.INTERVAL,
                     "compared_with": THESIS_CONTROLLER, "paired": True, "settled_band_g": SETTLED_BAND_G,
                     "settle_window_s": SETTLE_WINDOW_S},
            "thesis": THESIS, "goal": GOAL, "measurement_floor": self.floors, "results": self.rows,
            "report": str(self.report), "plot": None if self.plot is None else str(self.plot),
        }

    def render_text(self) -> str:
        m = self.machines
        lines = [f"tension control on the twin (90 dps, 6 g) over {m['draws']} machine draws ({m['source']}: "
                 f"{Path(m['file']).name}; + {len(m['extra'])} spreads of [uncertainty]), hold-out seeds: "
                 "median [90 % interval]",
                 f"{'controller':<18}{'condition':<16}{'avg [g]':>22}{'raw [g]':>22}{'coil avg [g]':>22}"
                 f"{'beats avg':>10}  goal (load cell / coil)"]
        if m["source"] != "posterior":
            lines.insert(1, f"no posterior file beside the model: the calibrated parameters are {m['source']} "
                         "(see docs/guides/control.md)")
        for r in self.rows:
            cell = lambda f: f"{_fmt(r['median'][f])} [{_fmt(r['interval_90'][f][0])}, {_fmt(r['interval_90'][f][1])}]"  # noqa: E731
            beats = "-" if r["beats_thesis_fraction"] is None else f"{100 * r['beats_thesis_fraction']['avg_std_g']:.0f} %"
            lines.append(f"{r['controller']:<18}{r['condition']:<16}{cell('avg_std_g'):>22}{cell('raw_std_g'):>22}"
                         f"{cell('coil_avg_std_g'):>22}{beats:>10}  {100 * r['goal_fraction']:.0f} % / "
                         f"{100 * r['goal_fraction_coil']:.0f} %: {_verdict(r)}")
        for c, f in self.floors.items():
            lines.append(f"measurement floor, {c}: raw {_fmt(f['median']['raw_std_g'])} g, avg "
                         f"{_fmt(f['median']['avg_std_g'])} g (median; the load-cell disturbance alone)")
        lines.append(f"a claim holds in at least {100 * claims.CLAIM_FRACTION:.0f} % of draws; report: {self.report}")
        return "\n".join(lines)


def _verdict(row: dict) -> str:
    if row["meets_goal"]:
        return "met"
    return "met on the coil" if row["meets_goal_coil"] else "not met"


def _fmt(v):
    return "-" if v is None else ("inf" if v == float("inf") else f"{v:.3f}")


def compare_controllers(out: Path, *, model: str | Path | None = None, draws: int = DEFAULT_DRAWS,
                        seed: int = DRAW_SEED, conditions=None, controllers=None, holdout: list[int] | None = None,
                        workers: int = 0, progress=None, machines=None) -> ControlComparison:
    """Run every controller set of ``model`` (default the conditions' model) on every
    condition over ``draws`` machine draws; write ``out/report.md``, ``out/control.json`` and
    ``out/intervals.png``. ``machines``: the draws to use instead of the model's
    (:class:`~fogwind.tension.uncertainty.MachineDraws`); ``progress()`` after each draw."""
    from fogwind.tension.control_report import markdown, plot_intervals
    from fogwind.tension.simulate import load_scenario
    from fogwind.tension.unit_model import model_machine_draws

    out = ensure_dir(out)
    conds = list(conditions or CONDITIONS)
    model = model if model is not None else load_scenario(CONDITIONS[conds[0]][0]).model
    ctrls = controllers_of(model)
    names = [n for n in (controllers or ctrls) if n in ctrls]
    if THESIS_CONTROLLER not in names:
        names.insert(0, THESIS_CONTROLLER)
    machines = machines if machines is not None else model_machine_draws(model, draws, seed)
    cases = [Case(c, ctrls[n], controller_scenario(c, ctrls[n], model)) for c in conds for n in names]
    check_draws(cases[0], machines)
    hold = list(holdout) if holdout is not None else seed_sets(load_fit_record())[1]
    results = run_draws(DrawRunner(cases, machines, hold), workers, progress)
    rows = []
    for c in conds:
        thesis = [r["runs"][(c, THESIS_CONTROLLER)] for r in results]
        for n in names:
            runs = [r["runs"][(c, n)] for r in results]
            rows.append(row_of(c, n, runs, None if n == THESIS_CONTROLLER else thesis))
    floors = {c: {"median": {k: claims.summary([r["floors"][c][k] for r in results])[0] for k in ("raw_std_g", "avg_std_g")},
                  "interval_90": {k: list(claims.summary([r["floors"][c][k] for r in results])[1])
                                  for k in ("raw_std_g", "avg_std_g")}} for c in conds}
    result = ControlComparison(rows, floors, {n: ctrls[n] for n in names}, machines.describe(), hold,
                               out / "report.md", out / "intervals.png")
    plot_intervals(result, result.plot)
    write_text(result.report, markdown(result))
    write_text(out / "control.json", to_json_text(result.to_json()) + "\n")
    return result


def reproduce_control(out: Path, draws: int = DEFAULT_DRAWS, workers: int = 2) -> ControlComparison:
    """``fogwind reproduce control``: :func:`compare_controllers` with a progress bar (ETA)
    on a terminal, on a pool of ``workers`` processes."""
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    console = Console(stderr=True)   # stdout stays the result; no bar off a terminal
    with Progress(TextColumn("machine draws"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                  console=console, transient=True, disable=not console.is_terminal) as bar:
        task = bar.add_task("draws", total=draws)
        return compare_controllers(out, draws=draws, workers=workers, progress=lambda: bar.advance(task))

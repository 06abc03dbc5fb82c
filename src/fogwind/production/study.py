"""A study: coils of one or more designs on the engine, judged against limits, written out.

``fogwind yield`` is a study of one design, ``fogwind sweep`` one of several design points;
both run :func:`run_study`. Every design winds the same coils (run ``k`` of every design
has the same draw: common random numbers, so a difference between two design points is
the design's, not the luck of the draw).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

from fogwind.production.engine import CoilTask, run_tasks
from fogwind.production.fast_wind import LEFT_OUT, Design, FastPath, shupe_as_wound
from fogwind.production.limits import YieldLimits
from fogwind.production.variation import Variation, draw

MAX_RUNS = 100_000   # coils per design at most (a table of a few hundred MB)


def study_tasks(designs: list[Design], runs: int, seed: int, variation: Variation, fast: FastPath,
                machines=None) -> list[CoilTask]:
    """``runs`` coils of every design, design by design (task index = design x runs + run);
    with ``machines`` (:class:`~fogwind.tension.uncertainty.MachineDraws`) the same coils on
    each machine draw (task index = (design x machines + machine) x runs + run)."""
    from fogwind.production.machines import on_machine

    draws = [draw(variation, seed, run) for run in range(runs)]
    if machines is None:
        return [CoilTask(j * runs + k, d, draws[k], fast) for j, d in enumerate(designs) for k in range(runs)]
    tasks, n = [], len(machines)
    for j, d in enumerate(designs):
        for m in range(n):
            dm = on_machine(d, machines.draw(m), f"machine draw {m} ({machines.origin})")
            tasks += [CoilTask((j * n + m) * runs + k, dm, draws[k], fast, m) for k in range(runs)]
    return tasks


def plan_shupe(design: Design) -> dict[str, float]:
    """The Shupe figures of the design's plan (its nominal turns), beside which the wound
    coils' spread is read (the same fields and units as the table's ``shupe_*`` columns)."""
    from fogwind.coil.plan import build_plan

    plan = build_plan(design.spec)
    return shupe_as_wound(design.spec, plan, plan.turns)


def run_study(command: str, designs: list[Design], *, runs: int, seed: int, variation: Variation, fast: FastPath,
              limits: YieldLimits, out: Path, context: dict[str, Any], workers: int = 2,
              scheduler: str | None = None, progress: Callable[[int, int], None] | None = None,
              machines=None) -> dict[str, Any]:
    """Run the study, write ``out/`` (:mod:`fogwind.production.results`) and return its summary
    (with ``files``: the paths written). ``machines``: the machine draws to wind every coil
    on (:mod:`fogwind.production.machines`; None: the nominal model)."""
    from fogwind.outputs import write_text
    from fogwind.production import results as R
    from fogwind.production.machines import machines_summary

    tasks = study_tasks(designs, runs, seed, variation, fast, machines)
    rows = run_tasks(tasks, workers=workers, scheduler=scheduler, progress=progress)
    for row in rows:
        row.update(limits.check(row))
    parameters = designs[0].parameters if designs else {}
    table = R.table_of(rows, parameters, limits)
    listed = [{"design": d.label, "parameters": d.parameters,
               "winding": {"speed_dps": d.speed_dps, "slow_speed_dps": d.slow_speed_dps,
                           "jog_zone_deg": d.jog_zone_deg, "accel_dps2": d.accel_dps2, "tension_g": d.tension_g,
                           "layer_tensions_g": {str(k): v for k, v in d.layer_tensions_g.items()},
                           "pattern": d.spec.winding.pattern, "feedforward": d.feedforward,
                           "gains_A": d.unit_models["A"].gains(), "gains_B": d.unit_models["B"].gains()},
               "plan_shupe_dph": plan_shupe(d)}
              for d in designs]
    summary = R.summarize(rows, limits, listed, {"command": command, **context, "runs_per_design": runs,
                                                 "machine_draws": len(machines) if machines is not None else 0,
                                                 "seed": seed, "window_turns": fast.window_turns,
                                                 "tension_layers": fast.tension_layers or "all",
                                                 "where": scheduler or (f"LocalCluster, {workers} workers on 127.0.0.1"
                                                                        if workers else "in-process")})
    if machines is not None:
        for g in summary["designs"]:
            g["machines"] = machines_summary([r for r in rows if r["design"] == g["design"]], machines.describe(),
                                             bool(limits.given()))
    files = {"table": str(R.write_table(table, out / R.PARQUET_FILE))}
    plot = out / R.PLOT_FILE
    if command == "sweep":
        R.plot_sweep(summary, limits, plot)
    else:
        R.plot_yield(rows, limits, summary, plot)
    files["plot"] = str(plot)
    files["report"] = str(write_text(out / R.REPORT_FILE, R.report_html(summary, R.PLOT_FILE, "\n".join(LEFT_OUT)),
                                     "--out"))
    summary["files"] = {**files, "summary": str(out / R.SUMMARY_FILE)}
    from fogwind.cli_support import to_json_text

    write_text(out / R.SUMMARY_FILE, to_json_text(summary) + "\n", "--out")
    return summary

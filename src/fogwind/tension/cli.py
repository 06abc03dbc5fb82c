"""``fogwind tension model|loops|tune|batch|simulate``: the tension-control commands.

``fogwind simulate`` is a hidden alias of ``fogwind tension simulate`` (the same function),
kept for scripts written before the command moved into the group.
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

TENSION_HELP = "Tension-control tools."


def model_cmd(
    name: str = typer.Argument("thesis", help="Shipped model name or a model TOML file."),
    profile: Optional[str] = typer.Option("machine", "--profile", help="Profile to apply (e.g. machine, "
                                          "idealized); 'none' for the base tables."),
    json_output: bool = typer.Option(False, "--json", help="Print the resolved model as JSON."),
):
    """Show the supply-unit model that a model file and profile resolve to (SI, validated)."""
    from fogwind.cli_support import print_json
    from fogwind.tension.unit_model import load_unit_model, model_path

    prof = None if profile in (None, "none") else profile
    model = load_unit_model(name, prof)
    data = {"model": str(model_path(name)), "profile": prof, **model.model_dump()}
    if json_output:
        print_json(data)
        return
    typer.echo(f"{data['model']} [{prof or 'base'}]")
    for table in ("plant", "controller", "sensors", "noise", "disturbances"):
        typer.echo(f"[{table}]")
        _echo_table(data[table], "  ")


def loops_cmd(
    name: str = typer.Argument("thesis", help="Shipped model name or a model TOML file."),
    controller: Optional[str] = typer.Option(None, "--controller", help="A named controller set of the model "
                                             "([controllers.NAME]); default its base [controller]."),
    json_output: bool = typer.Option(False, "--json", help="Print the analysis as JSON."),
):
    """Linear analysis of the two loops (python-control): closed-loop stability, each loop's
    margins and crossover. Unstable gains: one line naming the loop's key, exit 2."""
    from fogwind.cli_support import print_json
    from fogwind.errors import InputError
    from fogwind.tension.loop_design import check_stable
    from fogwind.tension.unit_model import load_unit_model, model_path

    model = load_unit_model(name, "machine" if name == "thesis" else None)
    try:
        model = model.with_controller(controller)
    except ValueError as exc:
        raise InputError(f"--controller: {exc}") from None
    table = "controller" if controller is None else f"controllers.{controller}"
    a = check_stable(model.plant, model.controller, str(model_path(name)), table)
    if json_output:
        print_json({"model": str(model_path(name)), "controller": controller, **a.to_json()})
        return
    typer.echo(f"{model_path(name)} [{table}]: closed loop stable (largest pole |z| = {a.pole_radius:.6f})")
    for loop, m in (("loop1", a.loop1), ("loop2", a.loop2)):
        j = m.to_json()
        typer.echo(f"  {loop}: crossover {j['crossover_hz']} Hz, phase margin {j['phase_margin_deg']} deg, "
                   f"gain margin {j['gain_margin_db']} dB, modulus margin {j['modulus_margin']}")


def tune_cmd(
    machine: Optional[Path] = typer.Option(None, "--machine", help="Machine parameter TOML (default: the shipped one)."),
    out: Path = typer.Option(..., "--out", help="Machine file to write: --machine with the unit's tuned gains."),
    unit: str = typer.Option("A", "--unit", help="Supply unit to tune: A or B."),
    controller: Optional[str] = typer.Option(None, "--controller", help="The unit model's controller set to tune "
                                             "(default: the unit's own, else the model's base)."),
    excitation_g: float = typer.Option(4.0, "--excitation-g", help="Multisine rms on the dancer force [g]."),
    min_modulus_margin: float = typer.Option(0.4, "--min-modulus-margin", help="Design: min |1 + L| (0-1)."),
    min_gain_margin_db: float = typer.Option(6.0, "--min-gain-margin-db", help="Design: gain margin [dB]."),
    seed: int = typer.Option(0, "--seed", help="Noise seed of the identification run."),
    json_output: bool = typer.Option(False, "--json", help="Print the design as JSON."),
):
    """Tune a unit's tension loop on the twin: identify its response (dancer-force multisine,
    load cell, loop 1 closed), design loop 2 with python-control on it (margins), write the
    gains into a copy of the machine file."""
    from fogwind.cli_support import print_json
    from fogwind.tension.tune_machine import tune_machine_file

    tuned = tune_machine_file(machine, out, unit, controller, excitation_g=excitation_g,
                              min_modulus_margin=min_modulus_margin, min_gain_margin_db=min_gain_margin_db, seed=seed)
    if json_output:
        print_json(tuned.payload)
        return
    res, im = tuned.result, tuned.result.identified
    typer.echo(f"unit {unit} ({tuned.controller or 'base controller'}): loop2_kp = {res.gains['loop2_kp']:.4g}, "
               f"loop2_ki = {res.gains['loop2_ki']:.4g}; identified: crossover {im['crossover_hz']} Hz, "
               f"phase margin {im['phase_margin_deg']} deg, gain margin {im['gain_margin_db']} dB, "
               f"modulus margin {im['modulus_margin']}")
    typer.echo(f"written: {out}")


def batch_cmd(
    grid_file: Path = typer.Argument(..., help="Grid TOML: scenario = NAME, \\[grid] dotted keys -> values."),
    out: Optional[Path] = typer.Option(None, "--out", help="Report folder (default reports/batch/NAME)."),
    json_output: bool = typer.Option(False, "--json", help="Print the summary and the best points as JSON."),
    top: int = typer.Option(10, "--top", min=0, help="Grid points listed (best std first)."),
    progress: bool = typer.Option(True, "--progress/--no-progress", help="Progress bar with ETA."),
):
    """Run one scenario at every point of a gain grid, both cores; rank by tension std."""
    from fogwind.cli_support import print_json
    from fogwind.tension.batch_grid import run_grid_file

    run = run_grid_file(grid_file, out, top=top, progress=progress)
    if json_output:
        print_json(run.payload)
        return
    r = run.result
    typer.echo(f"{run.scenario}: {r.n_scenarios} grid points x {r.duration_s:g} s in "
               f"{r.wall_s:.2f} s wall, {r.n_diverged} diverged")
    for row in run.top:
        keys = ", ".join(f"{k}={row[k]:.6g}" for k in run.axes)
        typer.echo(f"  std {row['std_g']:.4f} g  peak {row['peak_deviation_g']:.3f} g  {keys}")
    typer.echo(f"report: {run.folder}")


def simulate(
    scenario: str = typer.Argument(..., help="Shipped scenario name (e.g. slowzone_friction_noise) or a TOML file."),
    out: Optional[Path] = typer.Option(None, "--out", help="Report folder (default reports/simulate/NAME)."),
    json_output: bool = typer.Option(False, "--json", help="Print the metrics as JSON."),
):
    """Simulate one supply unit under tension control; write plots and metrics."""
    from fogwind.cli_support import print_json
    from fogwind.tension.scenario_run import simulate_to_folder

    run = simulate_to_folder(scenario, out)
    if json_output:
        print_json(run.payload)
        return
    name, m = run.scenario.name, run.result.metrics
    if run.scenario.fiber:
        typer.echo(f"{name}: mean {m['mean_g']:.3f} g, std {m['std_g']:.3f} g, "
                   f"peak deviation {m['peak_deviation_g']:.3f} g, settling {m['settling_time_s']:.2f} s")
    typer.echo(f"{name}: load cell std {m['std_measured_g']:.3f} g raw, "
               f"{m['avg_std_measured_g']:.3f} g over 50 ms averages")
    typer.echo(f"report: {run.folder}")


def _echo_table(d: dict, indent: str) -> None:
    for k, v in d.items():
        if isinstance(v, dict):
            typer.echo(f"{indent}{k}:")
            _echo_table(v, indent + "  ")
        else:
            typer.echo(f"{indent}{k} = {v}")


def register(app: typer.Typer) -> None:
    """Add ``fogwind tension ...`` (and the hidden ``fogwind simulate`` alias) to the root CLI."""
    from fogwind.cli_support import add_group

    add_group(app, "tension", TENSION_HELP, {"model": model_cmd, "loops": loops_cmd, "tune": tune_cmd,
                                             "batch": batch_cmd, "simulate": simulate})
    app.command("simulate", hidden=True)(simulate)

"""``fogwind simulate SCENARIO``: run a shipped or user tension scenario, write its report;
``fogwind tension model``: show the supply-unit model a profile resolves to."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer


def register(app: typer.Typer) -> None:
    """Add the tension commands to the root CLI."""
    from fogwind.cli_support import command_group

    group = command_group(app, "tension", "Tension-control tools.")

    @group.command("model")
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

    @group.command("loops")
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

    @group.command("tune")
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
        import tomli_w

        from fogwind import units
        from fogwind.cli_support import print_json
        from fogwind.config import read_toml
        from fogwind.errors import InputError
        from fogwind.machine.params import UNIT_NAMES, default_machine_path, load_machine_params
        from fogwind.outputs import file_target, write_text
        from fogwind.tension.autotune import TwinExcitation, tune
        from fogwind.tension.unit_model import load_unit_model

        if unit not in UNIT_NAMES:
            raise InputError(f"tension tune: --unit must be A or B (got {unit!r})")
        for opt, v, lo, hi in (("--excitation-g", excitation_g, 0.0, 20.0), ("--min-modulus-margin", min_modulus_margin, 0.0, 1.0)):
            if not lo < v <= hi:
                raise InputError(f"tension tune: {opt} must be in ({lo:g}, {hi:g}] (got {v:g})")
        file_target(out, "--out", suffixes=(".toml",))
        src = Path(machine) if machine is not None else default_machine_path()
        params = load_machine_params(src)
        cset = controller if controller is not None else params.units[unit].controller
        try:
            model = load_unit_model().with_controller(cset).with_gains(params.units[unit].gains())
        except ValueError as exc:
            raise InputError(f"{src}: units.{unit}.controller: {exc}") from None
        tension_N = units.gf_to_n(params.tension.set_tension_g)
        try:
            res = tune(model, TwinExcitation(model, tension_N=tension_N, seed_offset=seed), tension_N,
                       excitation_g=excitation_g, min_modulus_margin=min_modulus_margin,
                       min_gain_margin_db=min_gain_margin_db)
        except ValueError as exc:
            raise InputError(f"tension tune: {exc}") from None
        data = read_toml(src)
        data["units"][unit].update({k: round(float(v), 6) for k, v in res.gains.items()})
        if cset is not None:
            data["units"][unit]["controller"] = cset
        write_text(out, tomli_w.dumps(data))
        load_machine_params(out)   # what was written reads back as a machine file
        payload = {"machine": str(src), "out": str(out), "unit": unit, "controller": cset, **res.to_json()}
        if json_output:
            print_json(payload)
            return
        im = res.identified
        typer.echo(f"unit {unit} ({cset or 'base controller'}): loop2_kp = {res.gains['loop2_kp']:.4g}, "
                   f"loop2_ki = {res.gains['loop2_ki']:.4g}; identified: crossover {im['crossover_hz']} Hz, "
                   f"phase margin {im['phase_margin_deg']} deg, gain margin {im['gain_margin_db']} dB, "
                   f"modulus margin {im['modulus_margin']}")
        typer.echo(f"written: {out}")

    @app.command()
    def simulate(
        scenario: str = typer.Argument(..., help="Shipped scenario name (e.g. slowzone_friction_noise) or a TOML file."),
        out: Optional[Path] = typer.Option(None, "--out", help="Report folder (default reports/simulate/NAME)."),
        json_output: bool = typer.Option(False, "--json", help="Print the metrics as JSON."),
    ):
        """Simulate one supply unit under tension control; write plots and metrics."""
        from fogwind.cli_support import print_json, to_json_text
        from fogwind.outputs import folder_target, write_text
        from fogwind.tension.simulate import load_scenario, plot_result, run_scenario

        sc = load_scenario(scenario)
        folder = folder_target(out or Path("reports") / "simulate" / sc.name)
        res = run_scenario(sc)
        files = plot_result(res, folder)
        payload = res.to_json()
        payload["figures"] = [str(f) for f in files]
        write_text(folder / "metrics.json", to_json_text(payload) + "\n")
        if json_output:
            print_json(payload)
        else:
            m = res.metrics
            if sc.fiber:
                typer.echo(f"{sc.name}: mean {m['mean_g']:.3f} g, std {m['std_g']:.3f} g, "
                           f"peak deviation {m['peak_deviation_g']:.3f} g, settling {m['settling_time_s']:.2f} s")
            typer.echo(f"{sc.name}: load cell std {m['std_measured_g']:.3f} g raw, "
                       f"{m['avg_std_measured_g']:.3f} g over 50 ms averages")
            typer.echo(f"report: {folder}")


def _echo_table(d: dict, indent: str) -> None:
    for k, v in d.items():
        if isinstance(v, dict):
            typer.echo(f"{indent}{k}:")
            _echo_table(v, indent + "  ")
        else:
            typer.echo(f"{indent}{k} = {v}")

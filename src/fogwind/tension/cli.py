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

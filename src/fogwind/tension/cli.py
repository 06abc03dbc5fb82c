"""``fogwind simulate SCENARIO``: run a shipped or user tension scenario, write its report."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer


def register(app: typer.Typer) -> None:
    """Add the tension commands to the root CLI."""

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
            typer.echo(f"{sc.name}: mean {m['mean_g']:.3f} g, std {m['std_g']:.3f} g, "
                       f"peak deviation {m['peak_deviation_g']:.3f} g, settling {m['settling_time_s']:.2f} s")
            typer.echo(f"report: {folder}")

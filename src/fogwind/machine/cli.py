"""``fogwind calibrate ride``: the open-loop ride calibration of thesis 3.5."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

CALIBRATE_HELP = "Machine calibrations on the digital twin."


def calibrate_ride_cmd(
    unit: str = typer.Option("A", "--unit", help="Supply unit to calibrate: A or B."),
    channel: Optional[str] = typer.Option(None, "--channel", help="Control channel it is wired to (default: its own)."),
    machine: Optional[Path] = typer.Option(None, "--machine", help="Machine parameter TOML (default: the shipped one)."),
    seed: Optional[int] = typer.Option(None, "--seed", help="Noise seed (default: ride_calibration.seed)."),
    plant: str = typer.Option("kernel", "--plant", help="kernel (the twin's tension kernel, with the dancer's "
                                                        "coulomb friction) or equilibrium (the twin's "
                                                        "friction-free dry-run model)."),
    approach: Optional[str] = typer.Option(None, "--approach", help="How each trial applies its command: ramp "
                                           "(one-sided decelerating ramp from above) or step (the OFF bias, then "
                                           "the command). Default: [ride_calibration] approach."),
    plot: Optional[Path] = typer.Option(None, "--plot", help="Write the repeatability/accuracy/residual figure (PNG)."),
    json_output: bool = typer.Option(False, "--json", help="Print the report as JSON."),
):
    """Fit dancer-motor command against load-cell tension (unit stationary, on the twin's
    tension physics, every command applied by the same approach), then report
    open-loop repeatability and accuracy over set points 1 g apart, and the ride
    load-cell residuals after eq. 4 and eq. 5."""
    from fogwind.errors import InputError
    from fogwind.machine.params import load_machine_params
    from fogwind.vocabulary import UNIT_NAMES
    from fogwind.machine.ride_approach import APPROACH_KINDS
    from fogwind.machine.ride_calibration import PLANTS, calibrate_ride

    for name, value in (("--unit", unit), ("--channel", channel)):
        if value is not None and value not in UNIT_NAMES:
            raise InputError(f"calibrate ride: {name} must be A or B (got {value!r})")
    if plant not in PLANTS:
        raise InputError(f"calibrate ride: --plant must be {' or '.join(PLANTS)} (got {plant!r})")
    if approach is not None and approach not in APPROACH_KINDS:
        raise InputError(f"calibrate ride: --approach must be {' or '.join(APPROACH_KINDS)} (got {approach!r})")
    if plot is not None:
        from fogwind.outputs import file_target

        file_target(plot, "--plot", suffixes=(".png", ".svg", ".pdf"))
    params = load_machine_params(machine)
    report = calibrate_ride(params, unit, channel, seed=seed, plant=plant, approach=approach)
    if plot is not None:
        from fogwind.machine.plots import plot_ride_calibration

        plot_ride_calibration(report, params, plot)
    if json_output:
        from fogwind.cli_support import print_json

        payload = report.to_json()
        if plot is not None:
            payload["plot"] = str(plot)
        print_json(payload)
    else:
        typer.echo(report.render_text())
        if plot is not None:
            typer.echo(f"  figure: {plot}")


def register(app: typer.Typer) -> None:
    """Add ``fogwind calibrate ...`` to the root CLI."""
    from fogwind.cli_support import add_group

    add_group(app, "calibrate", CALIBRATE_HELP, {"ride": calibrate_ride_cmd})

"""``fogwind coil design|plan|thermal|render|place SPEC``: the coil commands.

Each takes a coil TOML file, ``--pattern P`` to override its pattern, and ``--json``
where it has numbers. Heavy imports (scipy, matplotlib) happen inside the commands.
"""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

COIL_HELP = "Coil design: geometry, patterns, wind plan, Shupe sensitivity, placement, cross-sections."

PATTERN_HELP = ("Override the spec's pattern: helical, orthocyclic, dipole, quadrupole, octupole "
                "(reverse-quadrupole pairs), reverse-octupole, or a layer string such as ABBABAAB.")
SpecArg = typer.Argument(..., help="Coil spec TOML file (see examples/).")


def _spec(path: Path, pattern: Optional[str]):
    from fogwind.coil.spec import load_spec

    return load_spec(path).with_pattern(pattern, keep_layers=False) if pattern else load_spec(path)


class _layer_progress:
    """A rich progress bar with ETA over layers, on a terminal only (never mixed into --json)."""

    def __init__(self, total: int, enabled: bool = True):
        import sys

        self.total = total
        self.enabled = enabled and sys.stderr.isatty()

    def __enter__(self):
        if not self.enabled:
            return lambda: None
        from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

        self._progress = Progress(TextColumn("placing layers"), BarColumn(), TimeRemainingColumn(), transient=True)
        self._progress.start()
        task = self._progress.add_task("place", total=self.total)
        return lambda: self._progress.advance(task)

    def __exit__(self, *exc):
        if self.enabled:
            self._progress.stop()
        return False


def _emit(payload, json_output: bool, text: str) -> None:
    from fogwind.cli_support import print_json

    if json_output:
        print_json(payload)
    else:
        typer.echo(text)


def design(
    spec: Path = SpecArg,
    pattern: Optional[str] = typer.Option(None, "--pattern", help=PATTERN_HELP),
    json_output: bool = typer.Option(False, "--json", help="Print the design as JSON (keys in README, section coil)."),
):
    """Geometry, fiber accounting, Sagnac figures and the placement verdict of a coil."""
    from fogwind.coil.design import design as run

    result = run(_spec(spec, pattern))
    _emit(result.to_json(), json_output, result.render_text())


def plan(
    spec: Path = SpecArg,
    pattern: Optional[str] = typer.Option(None, "--pattern", help=PATTERN_HELP),
    json_output: bool = typer.Option(False, "--json", help='Print {"fiber_length_m", "layers": [...], "fiber": {...}}.'),
    turns: bool = typer.Option(False, "--turns", help='With --json, also "turns": [{"layer", "x_m", "r_m", "s_m"}].'),
):
    """The wind plan: layer segments (half, configuration, direction), swaps, crossovers."""
    from fogwind.coil.plan import build_plan

    p = build_plan(_spec(spec, pattern))
    lines = [f"{len(p.layers)} layers, {p.total_turns} turns, layer string {p.layer_string}"]
    for seg in p.layers:
        lines.append(
            f"  layer {seg.index:3d}  {seg.half}  config {seg.configuration}  {seg.direction}  {seg.turns:4d} turns  "
            f"r {seg.radius_m * 1e3:8.4f} mm  s {seg.s_start_m:+10.3f} .. {seg.s_end_m:+10.3f} m"
        )
    lines.append(f"  swaps: {len(p.swaps)}; crossovers: " + ", ".join(
        f"layer {c.layer} ({c.half} at {c.flange} over {len(c.over_layers)})" for c in p.crossovers[:6])
        + (" ..." if len(p.crossovers) > 6 else ""))
    account = p.fiber_account()
    lines.append(f"  fiber: {account.describe()} ({account.turns_vs_budget_pct:+.3f} % turns vs length - 2 leads)")
    lines.append("  free fiber at the ends: " + ", ".join(f"{k} {v:.3f} m" for k, v in p.leads_m().items()))
    _emit(p.to_json(turns=turns), json_output, "\n".join(lines))


def thermal(
    spec: Path = SpecArg,
    pattern: Optional[str] = typer.Option(None, "--pattern", help=PATTERN_HELP),
    compare: bool = typer.Option(False, "--compare", help="Also the single-ended coil, dipole, quadrupole, octupole, reverse octupole."),
    rate: float = typer.Option(1.0, "--rate", help="Field amplitude, K/min (results scale linearly)."),
    field: List[str] = typer.Option([], "--field", help="Extra field dT/dt(r, x) in K/s as an expression in r, x, r_in, r_out, W (m)."),
    plot: Optional[Path] = typer.Option(None, "--plot", help="Also write a bar chart (.png/.svg) of the rate errors."),
    json_output: bool = typer.Option(False, "--json", help="Print the rate errors as JSON."),
):
    """Shupe rate error (deg/h) per unit temperature-rate field, turn by turn."""
    from fogwind.coil.fields import expression_field
    from fogwind.coil.thermal import thermal_report
    from fogwind.errors import InputError

    if rate <= 0:
        raise InputError(f"--rate: must be > 0 K/min (got {rate:g})")
    user = {}
    for i, expr in enumerate(field, start=1):
        expression_field(expr, _dummy_extent(), f"--field {i}")  # validate before any work
        user[f"user{i}"] = lambda ext, e=expr, i=i: expression_field(e, ext, f"--field {i}")
    if plot is not None:
        from fogwind.outputs import file_target

        file_target(plot, "--plot", suffixes=(".png", ".svg"))
    report = thermal_report(_spec(spec, pattern), compare=compare, rate_k_per_min=rate, user_fields=user)
    if plot is not None:
        report.plot(plot)
    _emit(report.to_json(), json_output, report.render_text())


def _dummy_extent():
    from fogwind.coil.fields import WindingExtent

    return WindingExtent(0.01, 0.02, 0.01)


def place(
    spec: Path = SpecArg,
    pattern: Optional[str] = typer.Option(None, "--pattern", help=PATTERN_HELP),
    strategy: str = typer.Option("both", "--strategy", help="adaptive, fixed or both."),
    variation: Optional[float] = typer.Option(None, "--variation", help="Diameter variation +-%, overrides fiber.diameter_tolerance_pct."),
    seed: Optional[int] = typer.Option(None, "--seed", help="Profile and camera seed, overrides placement.seed."),
    correlation_length: Optional[float] = typer.Option(None, "--correlation-length", help="Profile correlation length, m."),
    json_output: bool = typer.Option(False, "--json", help="Print the placement results as JSON."),
):
    """Wind the plan turn by turn on fiber with a random diameter profile; count and locate defects."""
    from fogwind.coil.placement_comparison import compare_strategies, strategy_names, with_profile_options
    from fogwind.coil.plan import build_plan

    names = strategy_names(strategy, variation)
    s = with_profile_options(_spec(spec, pattern), seed, correlation_length)
    p = build_plan(s)
    with _layer_progress(len(p.layers) * len(names), enabled=not json_output) as advance:
        comparison = compare_strategies(s, names, variation, p, progress=lambda done, total: advance())
    payload = comparison.to_json()
    lines = [f"+-{payload['variation_pct']:g} % diameter variation, correlation length {s.placement.correlation_length_m:g} m, seed {s.placement.seed}"]
    for n, r in comparison.results.items():
        kinds = ", ".join(f"{k} {v}" for k, v in r.defects_by_kind().items())
        rest = f" + {len(r.rest_layers)} rest layers" if r.rest_layers else ""
        lines.append(f"  {n:8s}: {r.defect_count} defects ({kinds}); {r.x_m.size} turns (plan {sum(r.plan_layer_turns)}){rest}")
        lines.append(f"            {r.account.describe()}")
        for d in r.defects[:5]:
            lines.append(f"      layer {d.layer} turn {d.turn}: {d.kind} at x = {d.x_m * 1e3:.3f} mm, s = {d.s_m:+.2f} m")
    _emit(payload, json_output, "\n".join(lines))


def render(
    spec: Path = SpecArg,
    pattern: Optional[str] = typer.Option(None, "--pattern", help=PATTERN_HELP),
    out: List[Path] = typer.Option([Path("cross_section.svg")], "--out", help="Output .svg or .png (repeat for both)."),
    color: str = typer.Option("half", "--color", help="half (two shades), shupe (weight 2 s l) or defects (placement)."),
    number: str = typer.Option("none", "--number", help="none or midpoint (turns from the fiber midpoint)."),
    layers: Optional[str] = typer.Option(None, "--layers", help="Window of layers FIRST:LAST (1-based)."),
    turns: Optional[str] = typer.Option(None, "--turns", help="Window of axial turn positions FIRST:LAST (1-based from flange 0)."),
    strategy: str = typer.Option("fixed", "--strategy", help="Placement strategy drawn with --color defects."),
    json_output: bool = typer.Option(False, "--json", help='Print {"files", "turns_drawn", "numbers_drawn", "colour"}.'),
):
    """Cross-section picture (thesis Fig. 1.7) as SVG and/or PNG."""
    from fogwind.coil.plan import build_plan
    from fogwind.coil.render import Window, parse_range, render_cross_section
    from fogwind.errors import InputError
    from fogwind.outputs import file_target

    for target in out:
        file_target(target, "--out", suffixes=(".svg", ".png"))
    s = _spec(spec, pattern)
    p = build_plan(s)
    placement = None
    if color == "defects":
        from fogwind.coil.placement import wind

        if strategy not in ("fixed", "adaptive"):
            raise InputError(f"--strategy: use fixed or adaptive (got {strategy!r})")
        placement = wind(s, p, strategy)
    window = Window(parse_range(layers, "--layers"), parse_range(turns, "--turns"))
    info = render_cross_section(s, p, out, color, number, window, placement)
    _emit(info, json_output, "wrote " + ", ".join(info["files"]) + f" ({info['turns_drawn']} turns)")


def register(app: typer.Typer) -> None:
    """Add the ``coil`` command group to the root CLI."""
    from fogwind.cli_support import add_group

    add_group(app, "coil", COIL_HELP, {"design": design, "plan": plan, "thermal": thermal, "place": place,
                                       "render": render})

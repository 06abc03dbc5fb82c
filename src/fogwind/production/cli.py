"""CLI: ``fogwind yield SPEC`` and ``fogwind sweep SPEC --set KEY=V1,V2``.

Both wind coils of a design on the fast path (:mod:`fogwind.production.fast_wind`) on
dask.distributed (:mod:`fogwind.production.engine`), judge them against the limits given
and write ``coils.parquet``, ``summary.json``, ``summary.png`` and ``report.html`` to the
output folder. Exit codes: 0 done; 2 bad input (one line naming the option, file or key).
"""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer

from fogwind.coildb.location import DB_HELP
from fogwind.production.study_plan import DEFAULT_SWEEP_RUNS, DEFAULT_YIELD_RUNS


class _Progress:
    """A rich progress bar over the coils with ETA, on stderr, live on a terminal only
    (never in a pipe), gone when the study ends (the summary replaces it)."""

    def __init__(self, total: int, what: str):
        from rich.console import Console
        from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

        console = Console(stderr=True)
        self.bar = Progress(TextColumn("{task.description}"), BarColumn(),
                            TextColumn("{task.completed:.0f}/{task.total:.0f} coils"), TimeRemainingColumn(),
                            console=console, transient=True, disable=not console.is_terminal)
        self.task = self.bar.add_task(what, total=total)

    def __enter__(self):
        self.bar.__enter__()
        return self

    def __exit__(self, *exc):
        return self.bar.__exit__(*exc)

    def __call__(self, done: int, total: int) -> None:
        self.bar.update(self.task, completed=done, total=total)


def _print_text(summary: dict) -> None:
    from fogwind.production.results import failures_text

    for g in summary["designs"]:
        head = f"{g['design']}: " if g["design"] else ""
        d = g["distributions"]
        y = g["yield"]
        if y is not None:
            typer.echo(f"{head}yield {100 * y['yield']:.1f} % ({y['passed']}/{y['runs']} coils; 95 % interval "
                       f"{100 * y['ci_low']:.1f}-{100 * y['ci_high']:.1f} %); failures: {failures_text(g['failures'])}; "
                       f"diverged {g['diverged']}")
        else:
            typer.echo(f"{head}{g['runs']} coils (no limits given: no yield)")

        def q(metric: str, fmt: str = ".3g") -> str:
            m = d[metric]
            return "-" if m["median"] is None else f"{m['median']:{fmt}} [{m['p5']:{fmt}}, {m['p95']:{fmt}}]"

        typer.echo(f"  median [5 %, 95 %]: defects {q('defects')}, worst-layer std {q('std_g_max')} g raw / "
                   f"{q('avg_std_g_max')} g over 50 ms, worst |Shupe| {q('shupe_worst_dph')} deg/h per K/min")
        if "machines" in g:
            _print_machines(g["machines"])
    f = summary["files"]
    typer.echo(f"table {f['table']}; plot {f['plot']}; report {f['report']}")


def _print_machines(m: dict) -> None:
    typer.echo(f"  on {m['draws']} machine draws ({m['source']}: {Path(m['file']).name}; + {len(m['extra'])} "
               "[uncertainty] spreads)")
    y = m.get("yield_by_machine")
    if y is not None:
        typer.echo(f"  yield by machine: median {100 * y['median']:.1f} %, 90 % of machines "
                   f"{100 * y['interval_90'][0]:.1f}-{100 * y['interval_90'][1]:.1f} %")
    for metric, split in m["split"].items():
        if split is not None and split["dominates"] is not None:
            typer.echo(f"  {metric}: variance {split['epistemic_var']:.3g} over machines, {split['aleatory_var']:.3g} "
                       f"over coils: {split['dominates']} dominates")


def _run(plan, json_output: bool, db: Optional[str]) -> None:
    """Run a planned study with a progress bar (recorded in the coil database ``db``); print its summary."""
    from fogwind.coildb.recording import coil_recorder

    coils = coil_recorder(db)   # a bad --db is refused before the study
    with _Progress(plan.coils, plan.command) as progress:
        summary = plan.run(progress)
    coils.record_yield(summary, Path(summary["files"]["summary"]).parent)
    if json_output:
        from fogwind.cli_support import print_json

        print_json(summary)
    else:
        _print_text(summary)


_SPEC = typer.Argument(..., help="Coil spec (.toml).")
_MACHINE = typer.Option(None, "--machine", help="Machine parameter TOML (default: the shipped one): its units' gains.")
_MODEL = typer.Option("thesis", "--model", help="Supply-unit model: shipped name or TOML path.")
_PROFILE = typer.Option("machine", "--model-profile", help="The model's profile.")
_SEED = typer.Option(1, "--seed", help="Seed of the study: coil k draws from (seed, k).")
_VARIATION = typer.Option(None, "--variation", help="Tolerances TOML (default: production/variation.toml).")
_LIMITS = typer.Option(None, "--limits", help="Limits TOML ([limits] max_defects, max_std_g, max_avg_std_g, max_shupe_dph).")
_MAX_DEFECTS = typer.Option(None, "--max-defects", help="A coil passes with at most this many placement defects.")
_MAX_STD = typer.Option(None, "--max-std-g", help="... with its worst layer's raw load-cell std at most this [g].")
_MAX_AVG = typer.Option(None, "--max-avg-std-g", help="... with its worst layer's 50 ms averaged std at most this [g].")
_MAX_SHUPE = typer.Option(None, "--max-shupe", help="... with its worst |Shupe| at most this [deg/h per 1 K/min].")
_WINDOW = typer.Option(3.0, "--window-turns", help="Turns of each layer the tension window simulates.")
_LAYERS = typer.Option(0, "--tension-layers", help="Layers whose tension is simulated: 0 every layer, K spread evenly.")
_WORKERS = typer.Option(2, "--workers", help="Local dask workers (processes on 127.0.0.1); 0: in this process.")
_SCHEDULER = typer.Option(None, "--scheduler", help="Address of an existing dask scheduler (tcp://HOST:PORT).")
_OUT = typer.Option(None, "--out", help="Output folder (default reports/COMMAND-SPEC).")
_DB = typer.Option(None, "--db", help=DB_HELP)
_JSON = typer.Option(False, "--json", help="Print the summary: {command, spec, machine, model, seed, runs_per_design, "
                     "where, limits, designs: [{design, parameters, winding, runs, yield, failures, distributions, "
                     "per_layer, defects_by_kind, ...}], files}.")


def yield_command(
    spec: Path = _SPEC, machine: Optional[Path] = _MACHINE, model: str = _MODEL, model_profile: str = _PROFILE,
    runs: int = typer.Option(DEFAULT_YIELD_RUNS, "--runs", help="Coils to wind."), seed: int = _SEED,
    variation: Optional[Path] = _VARIATION, limits: Optional[Path] = _LIMITS,
    max_defects: Optional[int] = _MAX_DEFECTS, max_std_g: Optional[float] = _MAX_STD,
    max_avg_std_g: Optional[float] = _MAX_AVG, max_shupe: Optional[float] = _MAX_SHUPE,
    speed: Optional[float] = typer.Option(None, "--speed", help="Winding speed, dps (default as `fogwind program`)."),
    slow_speed: Optional[float] = typer.Option(None, "--slow-speed", help="Slow-zone speed, dps (default 60)."),
    tension: Optional[float] = typer.Option(None, "--tension", help="Tension set point, g (default: the spec's)."),
    window_turns: float = _WINDOW, tension_layers: int = _LAYERS, workers: int = _WORKERS,
    scheduler: Optional[str] = _SCHEDULER, out: Optional[Path] = _OUT, json_output: bool = _JSON,
    machine_draws: int = typer.Option(0, "--machine-draws", help="Machines drawn from the model's posterior and "
                                      "[uncertainty] (epistemic): the same --runs coils wound on each; 0: the "
                                      "nominal model only."),
    db: Optional[str] = _DB,
):
    """How many coils of this design, wound on this machine, meet spec: coil-to-coil variation on the fast path."""
    from fogwind.production.study_plan import StudyOptions, plan_yield

    options = StudyOptions(spec, machine, model, model_profile, runs, seed, variation, limits,
                           {"max_defects": max_defects, "max_std_g": max_std_g, "max_avg_std_g": max_avg_std_g,
                            "max_shupe_dph": max_shupe}, window_turns, tension_layers, workers, scheduler, out,
                           machine_draws)
    _run(plan_yield(options, speed_dps=speed, slow_speed_dps=slow_speed, tension_g=tension), json_output, db)


def sweep_command(
    spec: Path = _SPEC,
    set_: list[str] = typer.Option([], "--set", help="A design axis KEY=V1,V2,... (repeat for a grid): tension_g, "
                                   "speed_dps, slow_speed_dps, jog_zone_deg, pattern, loop1_kp ... loop2_kd."),
    machine: Optional[Path] = _MACHINE, model: str = _MODEL, model_profile: str = _PROFILE,
    runs: int = typer.Option(DEFAULT_SWEEP_RUNS, "--runs", help="Coils per design point."), seed: int = _SEED,
    variation: Optional[Path] = _VARIATION, limits: Optional[Path] = _LIMITS,
    max_defects: Optional[int] = _MAX_DEFECTS, max_std_g: Optional[float] = _MAX_STD,
    max_avg_std_g: Optional[float] = _MAX_AVG, max_shupe: Optional[float] = _MAX_SHUPE,
    window_turns: float = _WINDOW, tension_layers: int = _LAYERS, workers: int = _WORKERS,
    scheduler: Optional[str] = _SCHEDULER, out: Optional[Path] = _OUT, json_output: bool = _JSON,
    db: Optional[str] = _DB,
):
    """Design questions on the yield engine: the same coils wound at every point of a grid of design values."""
    from fogwind.production.study_plan import StudyOptions, plan_sweep

    options = StudyOptions(spec, machine, model, model_profile, runs, seed, variation, limits,
                           {"max_defects": max_defects, "max_std_g": max_std_g, "max_avg_std_g": max_avg_std_g,
                            "max_shupe_dph": max_shupe}, window_turns, tension_layers, workers, scheduler, out)
    _run(plan_sweep(options, set_), json_output, db)


def register(app: typer.Typer) -> None:
    """Add ``yield`` and ``sweep`` to the root CLI."""
    app.command("yield")(yield_command)
    app.command("sweep")(sweep_command)

"""CLI of the analysis area: ``fogwind report``."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from fogwind.coildb.location import DB_HELP


def _progress_analyze(record, options, quiet: bool):
    from fogwind.analysis.analyze import analyze

    total = getattr(record, "estimated_samples", lambda: 0)()
    if quiet or total < 2_000_000:
        return analyze(record, options)
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    with Progress(TextColumn("analysing"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"),
                  TimeRemainingColumn(), console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("analyse", total=total)
        return analyze(record, options, progress=lambda n: bar.update(task, completed=min(n, total)))


def report(
    source: Path = typer.Argument(..., help="A run folder or a DAQ CSV export."),
    out: Optional[Path] = typer.Option(None, "--out", help="Report folder (default reports/<name>)."),
    json_output: bool = typer.Option(False, "--json", help="Print the analysis as JSON."),
    column: Optional[List[str]] = typer.Option(None, "--column", help="Tension column (repeat for two channels)."),
    time_column: Optional[str] = typer.Option(None, "--time-column", help="Time column in s."),
    rate: Optional[float] = typer.Option(None, "--rate", help="Sample rate in Hz (needed without a time column)."),
    counts: bool = typer.Option(False, "--counts", help="Tension columns hold raw ADC counts."),
    gain: Optional[float] = typer.Option(None, "--gain", help="Counts calibration: g per count."),
    offset: Optional[float] = typer.Option(None, "--offset", help="Counts calibration: counts at 0 g."),
    signed: Optional[bool] = typer.Option(None, "--signed/--unsigned", help="Counts are two's complement (default: guess)."),
    set_point: Optional[float] = typer.Option(None, "--set-point", help="Tension set point in g."),
    band: float = typer.Option(1.0, "--band", help="Excursion band: +- this many g around the set point."),
    block_ms: float = typer.Option(50.0, "--block-ms", help="Averaging block length in ms."),
    no_html: bool = typer.Option(False, "--no-html", help="Skip the HTML report (numbers only)."),
    db: Optional[str] = typer.Option(None, "--db", help=DB_HELP),
):
    """Analyse a tension record (run folder or DAQ CSV) and write an HTML report (recorded in the coil database)."""
    from fogwind.analysis.record_report import report_record
    from fogwind.coildb.recording import coil_recorder

    coils = coil_recorder(db)   # a bad --db is refused before the analysis

    rep = report_record(source, out, columns=column, time_column=time_column, rate_hz=rate, counts=counts,
                        gain_g_per_count=gain, offset_counts=offset, signed_counts=signed, set_point_g=set_point,
                        band_g=band, block_ms=block_ms, html=not no_html,
                        analyze=lambda record, options: _progress_analyze(record, options, quiet=json_output))
    coils.record_report(source, rep.out, rep.payload)
    if json_output:
        from fogwind.cli_support import print_json

        print_json(rep.payload)
        return
    _print_analysis(rep)


def _print_analysis(rep) -> None:
    """The text summary of a record's analysis: notes, each channel's figures, the coil, the report,
    and a run folder's splices and verdict last."""
    from fogwind.analysis.report import winding_headline

    analysis = rep.analysis
    for note in analysis.info.notes:
        typer.echo(f"note: {note}")
    if analysis.truncated:
        typer.echo("note: run folder is truncated; analysed up to where it ends")
    for ch in analysis.channels:
        r, a = ch.raw, ch.averaged
        peaks = ", ".join(f"{p['freq_hz']:.2f} Hz" for p in (ch.hires or {}).get("peaks", [])[:4])
        typer.echo(f"{ch.name} (all phases): n={r['n']} mean={r['mean_g']:.3f} g raw std={r['std_g']:.3f} g "
                   f"avg std={a['std_g']:.3f} g excursions raw={ch.excursions_raw['count']} "
                   f"avg={ch.excursions_averaged['count']} peaks: {peaks or '-'}")
    for name, layers, mean, raw, raw_worst, avg, avg_worst in winding_headline(analysis):
        avg_text = "-" if avg == "" else f"{avg:.3f} g (worst {avg_worst:.3f} g)"
        typer.echo(f"{name} while winding ({layers} layers, as fogwind wind): mean={mean:.3f} g raw std={raw:.3f} g "
                   f"(worst {raw_worst:.3f} g) avg std={avg_text}")
    if analysis.cross_section is not None:
        from fogwind.program.wound_coil import describe

        cs = analysis.cross_section
        typer.echo(f"coil: {describe(cs)}" + (f"; cross-section {Path(rep.out) / cs['cross_section']}"
                                             if cs["cross_section"] else ""))
    if rep.out is not None:
        typer.echo(f"report: {rep.payload['report_html']}")
    if rep.payload.get("verdict"):
        from fogwind.program.verdict import verdict_lines

        for line in verdict_lines(rep.payload):
            typer.echo(line)


def register(app: typer.Typer) -> None:
    """Add ``fogwind report`` to the root CLI."""
    app.command("report")(report)

"""CLI of the analysis area: ``fogwind report``."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer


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
):
    """Analyse a tension record (run folder or DAQ CSV) and write an HTML report."""
    from fogwind.analysis.analyze import AnalysisOptions
    from fogwind.analysis.record_files import open_record
    from fogwind.errors import InputError

    from fogwind import limits

    for option, value in (("--rate", rate), ("--gain", gain), ("--offset", offset), ("--set-point", set_point),
                          ("--band", band), ("--block-ms", block_ms)):
        if value is not None:
            limits.check_finite(value, option)
    if set_point is not None:
        limits.check("tension_value_g", set_point, "--set-point")
    if rate is not None and not rate > 0:
        raise InputError(f"--rate: sample rate must be > 0 (got {rate:g})")
    if not band > 0:
        raise InputError(f"--band: must be > 0 g (got {band:g})")
    if not block_ms > 0:
        raise InputError(f"--block-ms: must be > 0 (got {block_ms:g})")
    csv_opts = dict(columns=column or None, time_column=time_column, sample_rate_hz=rate,
                    counts=True if counts else None, gain_g_per_count=gain, offset_counts=offset,
                    signed_counts=signed, set_point_g=set_point)
    if not no_html:
        from fogwind.outputs import folder_target

        out = folder_target(out or Path("reports") / (source.name or "record").replace(".csv", ""))
    record = open_record(source, **csv_opts)
    options = AnalysisOptions.with_calibration_lines(set_point_g=set_point, band_g=band, block_s=block_ms / 1e3)
    analysis = _progress_analyze(record, options, quiet=json_output)
    payload = analysis.to_json()
    if not no_html:
        from fogwind.analysis.report import write_report

        page = write_report(analysis, out)
        payload["report_html"] = str(page)
        payload["cross_section"] = analysis.cross_section
    if json_output:
        from fogwind.cli_support import print_json

        print_json(payload)
        return
    for note in analysis.info.notes:
        typer.echo(f"note: {note}")
    if analysis.truncated:
        typer.echo("note: run folder is truncated; analysed up to where it ends")
    for ch in analysis.channels:
        r, a = ch.raw, ch.averaged
        peaks = ", ".join(f"{p['freq_hz']:.2f} Hz" for p in (ch.hires or {}).get("peaks", [])[:4])
        typer.echo(f"{ch.name}: n={r['n']} mean={r['mean_g']:.3f} g raw std={r['std_g']:.3f} g "
                   f"avg std={a['std_g']:.3f} g excursions raw={ch.excursions_raw['count']} "
                   f"avg={ch.excursions_averaged['count']} peaks: {peaks or '-'}")
    if analysis.cross_section is not None:
        from fogwind.program.wound_coil import describe

        cs = analysis.cross_section
        typer.echo(f"coil: {describe(cs)}" + (f"; cross-section {Path(out) / cs['cross_section']}"
                                             if cs["cross_section"] else ""))
    if not no_html:
        typer.echo(f"report: {payload['report_html']}")


def register(app: typer.Typer) -> None:
    app.command(name="report")(report)

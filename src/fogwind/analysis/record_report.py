"""A tension record analysed and reported (``fogwind report SOURCE``).

:func:`report_record` checks the options, opens a run folder or a DAQ CSV export
(:func:`fogwind.analysis.record_files.open_record`), analyses it
(:func:`fogwind.analysis.analyze.analyze`, labelling the machine's known lines), writes the
HTML report (:func:`fogwind.analysis.report.write_report`) unless ``html`` is False, and
returns the analysis with its ``--json`` payload; a run folder's carries the wind's ``verdict``
and ``splices`` (:func:`fogwind.program.summary.folder_summary`), which its report opens with.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

from fogwind.errors import InputError


@dataclass(frozen=True)
class RecordReport:
    """An analysed record: the :class:`~fogwind.analysis.analyze.RecordAnalysis`, the
    ``--json`` payload (with ``report_html`` and ``cross_section`` when the report was
    written) and the report folder (None without the HTML report)."""

    analysis: Any
    payload: dict
    out: Optional[Path]


def check_options(rate: Optional[float], gain: Optional[float], offset: Optional[float],
                  set_point: Optional[float], band: float, block_ms: float) -> None:
    """Refuse an option ``fogwind report`` cannot use (one line naming it): ``rate`` [Hz] > 0,
    ``set_point`` [gram-force] within the tension values, ``band`` [gram-force] > 0,
    ``block_ms`` [ms] > 0, each finite."""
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


def report_record(source: Path, out: Optional[Path] = None, *, columns: Optional[list[str]] = None,
                  time_column: Optional[str] = None, rate_hz: Optional[float] = None, counts: bool = False,
                  gain_g_per_count: Optional[float] = None, offset_counts: Optional[float] = None,
                  signed_counts: Optional[bool] = None, set_point_g: Optional[float] = None, band_g: float = 1.0,
                  block_ms: float = 50.0, html: bool = True,
                  analyze: Optional[Callable[[Any, Any], Any]] = None) -> RecordReport:
    """Analyse ``source`` (a run folder or a DAQ CSV; the CSV options as
    :class:`~fogwind.analysis.daq_csv.DaqCsvRecord` takes them) and, with ``html``, write its
    report to ``out`` (default ``reports/NAME``). ``band_g``: the excursion band around the set
    point [gram-force]; ``block_ms``: the averaging block [ms]. ``analyze(record, options)``
    runs the analysis (default :func:`fogwind.analysis.analyze.analyze`; the CLI passes one
    with a progress bar)."""
    from fogwind.analysis.analyze import AnalysisOptions
    from fogwind.analysis.analyze import analyze as analyze_record
    from fogwind.analysis.record_files import open_record

    check_options(rate_hz, gain_g_per_count, offset_counts, set_point_g, band_g, block_ms)
    csv_opts = dict(columns=columns or None, time_column=time_column, sample_rate_hz=rate_hz,
                    counts=True if counts else None, gain_g_per_count=gain_g_per_count, offset_counts=offset_counts,
                    signed_counts=signed_counts, set_point_g=set_point_g)
    if html:
        from fogwind.outputs import folder_target

        out = folder_target(out or Path("reports") / (source.name or "record").replace(".csv", ""))
    record = open_record(source, **csv_opts)
    options = AnalysisOptions.with_calibration_lines(set_point_g=set_point_g, band_g=band_g, block_s=block_ms / 1e3)
    analysis = (analyze or analyze_record)(record, options)
    payload = analysis.to_json()
    summary = None
    if analysis.info.kind == "run":   # a wound coil: its verdict, the wind's (fogwind.program.verdict)
        from fogwind.program.summary import folder_summary

        summary = folder_summary(source)
        payload["verdict"], payload["splices"] = summary["verdict"], summary["splices"]
    if html:
        from fogwind.analysis.report import write_report

        payload["report_html"] = str(write_report(analysis, out, summary=summary))
        payload["cross_section"] = analysis.cross_section
    return RecordReport(analysis, payload, out if html else None)

"""``fogwind report``: an HTML page (figures embedded as PNG) and the numbers as JSON."""

from __future__ import annotations

import html
from pathlib import Path

from fogwind.analysis.analyze import RecordAnalysis, count_labels
from fogwind.cli_support import ensure_dir, html_table, to_json_text


CSS = """body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222}
table{border-collapse:collapse;margin:0.5em 0;font-size:0.9em}td,th{border:1px solid #ccc;padding:2px 6px}
.warn{background:#fff3cd;padding:0.5em;border:1px solid #e0c060}img{max-width:100%}"""


PHASES_NOTE = ("whole record: every sample of the channel, every phase (stopped, accelerating, winding, "
               "jog zone, swaps)")
WINDING_NOTE = ("while winding: the unit paying out a layer while it winds it (turns counting), layer by layer: the "
                "samples and figures fogwind wind prints (fogwind.runlog.layer_stats.winding_mask)")


def winding_headline(a: RecordAnalysis) -> list[list]:
    """Per channel, its per-layer figures while winding summed up: ``[channel, layers, mean of the
    layers' means, mean and worst layer raw std, mean and worst layer 50 ms std]`` [g]."""
    rows = []
    for ch in a.channels:
        layers = [v for k, v in ch.per_layer.items() if int(k) > 0] if ch.per_layer else []
        if not layers:
            continue
        raw = [v["std_g"] for v in layers]
        avg = [v["avg_std_g"] for v in layers if v.get("avg_std_g") is not None]
        rows.append([ch.name, len(layers), sum(v["mean_g"] for v in layers) / len(layers), sum(raw) / len(raw),
                     max(raw), sum(avg) / len(avg) if avg else "", max(avg) if avg else ""])
    return rows


def spectral_peaks(ch) -> list[list]:
    """``[Hz, spectrum, amplitude g, label]`` of a channel's peaks, the high-resolution spectrum's
    and the Welch PSD's, by frequency."""
    rows = [[p["freq_hz"], spectrum, p["amplitude_g"], p.get("label", "")]
            for spectrum, source in (("high-resolution", ch.hires), ("Welch (whole record)", ch.welch))
            for p in (source or {}).get("peaks", [])]
    return sorted(rows, key=lambda r: r[0])


def render_html(a: RecordAnalysis, title: str | None = None, cross_section_png: Path | None = None,
                summary: dict | None = None) -> str:
    """The report page of one analysis (``cross_section_png``: the wound coil's drawing, embedded;
    ``summary``: a run folder's wind summary, whose verdict opens the page)."""
    from fogwind.analysis import figures as F

    title = title or f"Tension record {a.info.source}"
    parts = [f"<html><head><meta charset='utf-8'><title>{html.escape(title)}</title><style>{CSS}</style></head><body>",
             f"<h1>{html.escape(title)}</h1>"]
    if summary is not None:
        from fogwind.program.wind_report import verdict_html

        parts.append(verdict_html(summary.get("verdict"), summary.get("splices") or []))
    parts += [
             f"<p>{a.samples} samples at {a.info.sample_rate_hz:g} Hz ({a.duration_s:.2f} s); set point "
             f"{a.set_point_g:g} g ({html.escape(a.set_point_source)}); excursion band ±{a.options.band_g:g} g; "
             f"averages over {a.options.block_s * 1e3:g} ms.</p>"]
    notes = list(a.info.notes)
    tm = a.timing
    if not tm["uniform"]:
        notes.append(f"non-uniform sampling: {tm['irregular_intervals']} irregular intervals, {tm['gaps']} gaps "
                     f"({tm['missing_samples']} missing samples), {tm['backward_steps']} backward steps")
    for ch in a.channels:
        q = ch.quality
        if q["nan"]["samples"] or q["saturated"]["samples"]:
            notes.append(f"{ch.name}: {q['nan']['samples']} NaN samples in {q['nan']['count']} runs, "
                         f"{q['saturated']['samples']} saturated samples in {q['saturated']['count']} runs "
                         "(excluded from statistics, averages and spectra)")
    if notes:
        parts.append("<div class='warn'><b>Record notes</b><ul>" + "".join(f"<li>{html.escape(n)}</li>" for n in notes)
                     + "</ul></div>")
    rows = []
    for ch in a.channels:
        r, v = ch.raw, ch.averaged
        rows.append([ch.name, r["n"], r["mean_g"], r["std_g"], r["percentiles_g"]["p1"], r["percentiles_g"]["p99"],
                     v["std_g"], ch.excursions_raw["count"], ch.excursions_raw["duration_s"],
                     ch.excursions_averaged["count"]])
    parts.append(f"<h2>Statistics</h2><p>{html.escape(PHASES_NOTE)}.</p>" + html_table(
        ["channel", "samples", "mean g", "std g (raw)", "p1 g", "p99 g", "std g (50 ms avg)", "excursions raw",
         "outside s", "excursions avg"], rows))
    winding = winding_headline(a)
    if winding:
        parts.append(f"<p>{html.escape(WINDING_NOTE)}.</p>" + html_table(
            ["channel", "layers", "mean g", "raw std g (layer mean)", "raw std g (worst layer)",
             "50 ms std g (layer mean)", "50 ms std g (worst layer)"], winding))
    for ch in a.channels:
        if ch.raw["n"] == 0:
            continue
        parts.append(f"<h2>{html.escape(ch.name)}</h2>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.two_panel(ch, a.set_point_g, a.options.band_g, ch.name))}'>")
        if a.duration_s > a.options.plot_s * 1.5:
            parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.whole_record(ch, a.set_point_g, a.options.band_g, ch.name))}'>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.spectra(ch, ch.name))}'>")
        peaks = spectral_peaks(ch)
        if peaks:
            parts.append("<h3>Spectral peaks</h3><p>Lines of the high-resolution spectrum (the first clean "
                         f"{a.options.hires_s:g} s) and humps of the whole record's Welch PSD (a broad resonance "
                         "such as the main shaft's 59.6 Hz stands out only there), each labelled with the "
                         "machine's known line it matches.</p>"
                         + html_table(["Hz", "spectrum", "amplitude g", "label"], peaks))
        if ch.events:
            counts = ", ".join(f"{k} {v}" for k, v in sorted(count_labels(ch.events).items()))
            parts.append(f"<details><summary>Events ({len(ch.events)}: {html.escape(counts)})</summary>" + html_table(
                ["t s", "kind", "label", "peak g", "duration s", "matched by", "shaft deg (mod 360)"],
                [[e.t_s, e.kind, e.label, e.peak_g, e.duration_s, e.matched_by,
                  "" if e.shaft_orientation_deg is None else e.shaft_orientation_deg] for e in ch.events])
                + "</details>")
        if ch.per_phase:
            parts.append("<h3>Per phase</h3>" + html_table(
                ["phase", "samples", "mean g", "std g"], [[k, v["n"], v["mean_g"], v["std_g"]] for k, v in ch.per_phase.items()]))
    if any(ch.per_layer for ch in a.channels):
        parts.append("<h2>Per layer</h2>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.per_layer(a))}'>")
        rows = [[ch.name, k, v["n"], v["mean_g"], v["std_g"], "" if v.get("avg_std_g") is None else v["avg_std_g"],
                 v["min_g"], v["max_g"]] for ch in a.channels for k, v in ch.per_layer.items()]
        parts.append(f"<p>{html.escape(WINDING_NOTE)}.</p>" + html_table(
            ["unit", "layer", "samples", "mean g", "std g raw", "std g 50 ms", "min g", "max g"], rows))
    if a.state_timeline:
        parts.append("<h2>State timeline</h2>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.state_timeline(a))}'>")
    if a.cross_section is not None:
        from fogwind.program.wound_coil import to_html

        parts.append(to_html(a.cross_section, cross_section_png and
                             f"data:image/png;base64,{_file_base64(cross_section_png)}"))
    if a.logged_events:
        parts.append("<h2>Logged events</h2>" + html_table(["kind", "count"], [[k, v] for k, v in sorted(a.logged_events.items())]))
    parts.append("</body></html>")
    return "\n".join(parts)


def _file_base64(path: str | Path) -> str:
    import base64

    return base64.b64encode(Path(path).read_bytes()).decode("ascii")


def write_report(a: RecordAnalysis, out: str | Path, title: str | None = None, summary: dict | None = None) -> Path:
    """Write ``report.html`` and ``report.json`` into ``out``; return the HTML path (``summary``:
    a run folder's wind summary: its verdict opens the page).

    A run folder also gets the coil it wound (:func:`fogwind.program.wound_coil.of_run_folder`,
    the same as ``fogwind wind`` reports), recorded in ``a.cross_section``, its drawing in
    ``out/cross_section.png`` when its run.json has the coil spec and a layer was completed.
    """
    out = ensure_dir(out)
    png = None
    if a.info.kind == "run":
        from fogwind.program.wound_coil import of_run_folder
        from fogwind.runlog import RunReader

        a.cross_section = of_run_folder(RunReader(a.info.source), out, notes=a.info.notes)
        png = out / a.cross_section["cross_section"] if a.cross_section["cross_section"] else None
    from fogwind.outputs import write_text

    page = out / "report.html"
    write_text(page, render_html(a, title, png, summary))
    write_text(out / "report.json", to_json_text(a.to_json()))
    return page

"""``fogwind report``: an HTML page (figures embedded as PNG) and the numbers as JSON."""

from __future__ import annotations

import html
from pathlib import Path

from fogwind.analysis.analyze import RecordAnalysis
from fogwind.cli_support import ensure_dir, to_json_text


def _table(rows: list[list], header: list[str]) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{_fmt(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return html.escape(str(v))


CSS = """body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222}
table{border-collapse:collapse;margin:0.5em 0;font-size:0.9em}td,th{border:1px solid #ccc;padding:2px 6px}
.warn{background:#fff3cd;padding:0.5em;border:1px solid #e0c060}img{max-width:100%}"""


def render_html(a: RecordAnalysis, title: str | None = None) -> str:
    """The report page of one analysis."""
    from fogwind.analysis import figures as F

    title = title or f"Tension record {a.info.source}"
    parts = [f"<html><head><meta charset='utf-8'><title>{html.escape(title)}</title><style>{CSS}</style></head><body>",
             f"<h1>{html.escape(title)}</h1>",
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
    parts.append("<h2>Statistics</h2>" + _table(rows, ["channel", "samples", "mean g", "std g (raw)", "p1 g", "p99 g",
                                                        "std g (50 ms avg)", "excursions raw", "outside s",
                                                        "excursions avg"]))
    for ch in a.channels:
        if ch.raw["n"] == 0:
            continue
        parts.append(f"<h2>{html.escape(ch.name)}</h2>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.two_panel(ch, a.set_point_g, a.options.band_g, ch.name))}'>")
        if a.duration_s > a.options.plot_s * 1.5:
            parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.whole_record(ch, a.set_point_g, a.options.band_g, ch.name))}'>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.spectra(ch, ch.name))}'>")
        if ch.hires:
            parts.append("<h3>Spectral peaks</h3>" + _table(
                [[p["freq_hz"], p["amplitude_g"], p["label"]] for p in ch.hires["peaks"]], ["Hz", "amplitude g", "label"]))
        if ch.events:
            parts.append("<h3>Events</h3>" + _table(
                [[e.t_s, e.kind, e.label, e.peak_g, e.duration_s, e.matched_by,
                  "" if e.shaft_orientation_deg is None else e.shaft_orientation_deg] for e in ch.events[:50]],
                ["t s", "kind", "label", "peak g", "duration s", "matched by", "shaft deg (mod 360)"]))
        if ch.per_phase:
            parts.append("<h3>Per phase</h3>" + _table(
                [[k, v["n"], v["mean_g"], v["std_g"]] for k, v in ch.per_phase.items()], ["phase", "samples", "mean g", "std g"]))
    if any(ch.per_layer for ch in a.channels):
        parts.append("<h2>Per layer</h2>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.per_layer(a))}'>")
        rows = [[ch.name, k, v["n"], v["mean_g"], v["std_g"], v["min_g"], v["max_g"]]
                for ch in a.channels for k, v in ch.per_layer.items()]
        parts.append(_table(rows, ["unit", "layer", "samples", "mean g", "std g", "min g", "max g"]))
    if a.state_timeline:
        parts.append("<h2>State timeline</h2>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.state_timeline(a))}'>")
    cs = a.cross_section
    if cs is not None:
        parts.append("<h2>Cross-section</h2>")
        if "error" in cs:
            parts.append(f"<div class='warn'>no cross-section: {html.escape(cs['error'])}</div>")
        else:
            parts.append(f"<p>{html.escape(cs['coil'])} ({html.escape(cs['pattern'])}): layers 1-{cs['layers_drawn']} of "
                         f"{cs['layers_planned']} planned, {cs['turns_drawn']} turns, as planned.</p>"
                         f"<img src='data:image/png;base64,{_file_base64(cs['file'])}'>")
    if a.logged_events:
        parts.append("<h2>Logged events</h2>" + _table([[k, v] for k, v in sorted(a.logged_events.items())], ["kind", "count"]))
    parts.append("</body></html>")
    return "\n".join(parts)


def _file_base64(path: str) -> str:
    import base64

    return base64.b64encode(Path(path).read_bytes()).decode("ascii")


def write_report(a: RecordAnalysis, out: str | Path, title: str | None = None) -> Path:
    """Write ``report.html`` and ``report.json`` into ``out``; return the HTML path.

    A run folder with a coil spec in run.json also gets ``out/cross_section.png``
    (:mod:`fogwind.analysis.cross_section`), recorded in ``a.cross_section``.
    """
    out = ensure_dir(out)
    if a.info.kind == "run":
        from fogwind.analysis.cross_section import draw_run_cross_section

        a.cross_section = draw_run_cross_section(a.info.spec, [d["layer"] for d in a.layers], out)
    page = out / "report.html"
    page.write_text(render_html(a, title), encoding="utf-8")
    (out / "report.json").write_text(to_json_text(a.to_json()), encoding="utf-8")
    return page

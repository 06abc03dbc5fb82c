"""The report of a wind, written into its run folder: ``report.html`` (self-contained) and ``tension_by_layer.png``.

Made from ``summary.json`` (:mod:`.summary`), in the order an engineer decides from it:

1. the **verdict** (PASS or FAIL against the coil spec's ``[acceptance]``, each failed limit
   with where: :mod:`.verdict`) and the splices;
2. the coil's **identity**: coil serial (the order's, else the run folder's name), order,
   operator, machine, program hash, date;
3. the **layers**: per layer planned and wound turns, radius, fiber length, the paying
   unit's tension while it winds the layer (mean, raw and 50 ms std, lowest 50 ms average),
   defects, duration;
4. the whole record as an interactive chart (zoom and pan: :mod:`.record_chart`), the
   tension per layer (plot), and the faults, breaks and state transitions in collapsible
   tables; the wound coil on the placement model (:func:`fogwind.program.wound_coil.to_html`)
   with its cross-section, layer numbers on it.

Every image is embedded (``data:`` URIs) and the chart library inlined: the page opens
from a file, copied anywhere, with no request.
"""

from __future__ import annotations

import base64
import hashlib
import html
import json
from collections import Counter
from pathlib import Path

from fogwind.cli_support import html_table
from fogwind.outputs import write_text
from fogwind.runlog.layer_stats import paying_rows
from fogwind.runlog.layer_stats import set_point_g
from fogwind.program.wound_coil import to_html as coil_html

REPORT_FILE = "report.html"
TENSION_PLOT = "tension_by_layer.png"
CSS = ("body{font-family:sans-serif;margin:2em;max-width:1300px}table{border-collapse:collapse;margin:0.4em 0}"
       "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}img{max-width:100%}"
       ".verdict{padding:0.6em 1em;border-radius:4px;font-size:1.1em}.pass{background:#d8f0d8;border:1px solid #6a6}"
       ".fail{background:#f8d8d8;border:1px solid #c66}details{margin:0.5em 0}summary{cursor:pointer;font-weight:bold}")


def plot_tension_by_layer(rows: list[dict], out: Path, set_point_g: float | None = None) -> None:
    """Mean +- std (bar) and min..max (line) of each layer's paying unit while winding [g]."""
    from fogwind.cli_support import use_agg
    from fogwind.outputs import save_figure

    use_agg()
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10, 4))
    for unit, colour in (("A", "tab:blue"), ("B", "tab:orange")):
        sel = [r for r in rows if r["unit"] == unit]
        if not sel:
            continue
        x = [r["layer"] for r in sel]
        ax.vlines(x, [r["min_g"] for r in sel], [r["max_g"] for r in sel], colors=colour, alpha=0.4)
        ax.errorbar(x, [r["mean_g"] for r in sel], yerr=[r["std_g"] for r in sel], fmt="o", color=colour,
                    capsize=3, label=f"unit {unit} pays out: mean +- std (line: min..max)")
    layer_sp = sorted({(r["layer"], r["set_point_g"]) for r in rows if r.get("set_point_g") is not None})
    if len({g for _, g in layer_sp}) > 1:   # a tension profile: the set point of each layer
        ax.step([k for k, _ in layer_sp], [g for _, g in layer_sp], where="mid", color="k", linewidth=0.8,
                linestyle="--", label="set point of the layer (tension profile)")
    elif set_point_g is not None:
        ax.axhline(set_point_g, color="k", linewidth=0.8, linestyle="--", label=f"set point {set_point_g:g} g")
    ax.set_xlabel("layer")
    ax.set_ylabel("load-cell tension while winding (g)")
    ax.set_title("tension of each layer's paying unit (500 Hz load cell)")
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    save_figure(fig, out, dpi=120)
    plt.close(fig)


def _safe_state_text(safe: dict | None) -> str:
    if not safe:
        return "not logged"
    units_off = ", ".join(f"{u} {s}" for u, s in sorted((safe.get("units") or {}).items()))
    brakes = "brakes on" if safe.get("brakes_on") else "brakes NOT all on"
    return f"shaft {safe.get('shaft_dps', 0):g} dps, {units_off}, {brakes}"


def finish_run_folder(folder: str | Path) -> tuple[dict, Path]:
    """Write a run folder's ``summary.json`` and ``report.html`` (what ``fogwind wind`` does
    after a run, and ``--resume`` does for a run killed between its last command and them)."""
    from fogwind.program.summary import write_summary

    summary = write_summary(folder)
    return summary, write_wind_report(folder, summary)


def _data_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


def verdict_html(verdict: dict | None, splices: list[dict]) -> str:
    """The verdict box: PASS or FAIL against the class, each failed limit with where; the splices."""
    from fogwind.program.verdict import splice_text

    if not verdict:
        return "<p>No verdict (the summary has none).</p>"
    ok = verdict["passed"]
    against = f"the {verdict['coil_class']} class" if verdict.get("coil_class") else "the limits given"
    parts = [f"<div class='verdict {'pass' if ok else 'fail'}' id='verdict'><b>Verdict: {verdict['verdict']}</b> "
             f"against {html.escape(against)} ({len(verdict['limits'])} limits"
             + (f"; not judged: {html.escape(', '.join(verdict['not_judged']))}" if verdict["not_judged"] else "")
             + ")"]
    if verdict["failures"]:
        parts.append("<ul>" + "".join(f"<li><b>{html.escape(f['limit'])}</b>: {html.escape(f['text'])}</li>"
                                      for f in verdict["failures"]) + "</ul>")
    parts.append("</div>")
    if splices:
        parts.append("<h3>Splices</h3><ul>" + "".join(f"<li>{html.escape(splice_text(x))}</li>" for x in splices)
                     + "</ul>")
    limits = verdict["limits"]
    if limits:
        from fogwind.coil.acceptance import LIMITS

        parts.append("<details><summary>Limits judged</summary>" + html_table(
            ["limit", "bound", "unit", "bounds"],
            [[k, v, LIMITS[k].unit if k in LIMITS else "", LIMITS[k].figure if k in LIMITS else ""]
             for k, v in limits.items()]) + "</details>")
    return "".join(parts)


def identity(folder: Path, meta: dict) -> dict:
    """The coil's identity: ``{"coil serial", "order", "operator note", "operator", "machine", "program", "program sha256",
    "coil spec", "date (UTC)", "software"}`` from run.json (a missing field reads "not recorded")."""
    params = meta.get("parameters") or {}
    order = params.get("order") or {}
    machine_file = params.get("machine_file")
    if machine_file:
        digest = hashlib.sha256(str(machine_file.get("toml", "")).encode()).hexdigest()[:12]
        machine = f"{params.get('backend', 'twin')}: {machine_file.get('path')} (sha256 {digest})"
    else:
        machine = f"{params.get('backend', 'twin')}: the shipped machine file"
    program = meta.get("program") or {}
    spec = meta.get("spec") or {}
    missing = "not recorded"
    return {"coil serial": order.get("serial") or folder.resolve().name,
            "order": order.get("order_number") or missing,
            "operator note": order.get("operator_note") or missing,
            "operator": params.get("operator") or order.get("operator") or missing,
            "machine": machine, "program": program.get("path") or missing,
            "program sha256": program.get("sha256") or missing,
            "coil spec": spec.get("path") if isinstance(spec, dict) and spec.get("path") else missing,
            "date (UTC)": meta.get("created_utc") or missing, "software": f"fogwind {meta.get('software_version')}"}


def layer_table(summary: dict) -> tuple[list[str], list[list]]:
    """(header, rows) of the per-layer table: the placement's layers (planned and wound turns,
    radius, fiber length, defects) beside the paying unit's tension while winding each
    (:func:`fogwind.runlog.layer_stats.paying_rows`: mean, raw and 50 ms std, lowest 50 ms average, duration)."""
    coil = summary.get("coil") or {}
    paying = {r["layer"]: r for r in paying_rows(summary)}
    defects = Counter(d["layer"] for d in coil.get("defects") or [])
    placed = coil.get("layers") or []
    header = ["layer", "unit", "turns wound", "turns planned", "radius mm", "fiber m", "set point g", "mean g", "std g raw",
              "std g 50 ms", "lowest 50 ms g", "slack s", "defects", "duration s"]
    rows = []
    seen = set()
    for pl in placed:
        r = paying.get(pl["index"]) if pl["after_index"] is None else None
        seen.add(pl["index"] if pl["after_index"] is None else None)
        rows.append(_layer_row(pl["level"] if pl["after_index"] is None else f"{pl['level']} (rest)",
                               pl["half"], pl, r, defects.get(pl["level"], 0)))
    for layer, r in paying.items():   # no placement (no spec), or a layer the placement did not draw
        if layer not in seen:
            rows.append(_layer_row(layer, r["unit"], None, r, ""))
    return header, rows


def _layer_row(label, unit, pl: dict | None, r: dict | None, defects) -> list:
    def f(v, fmt):
        return "" if v is None else format(v, fmt)

    duration = (r["t_end_s"] - r["t_start_s"]) if r and r.get("t_end_s") is not None and r.get("t_start_s") is not None \
        else None
    return [label, unit, pl["turns"] if pl else "", (pl["planned_turns"] or "") if pl else "",
            f(pl and pl["radius_m"] * 1e3, ".3f"), f(pl and pl.get("length_m"), ".2f"),
            f(r and r.get("set_point_g"), "g"), f(r and r["mean_g"], ".3f"), f(r and r["std_g"], ".3f"), f(r and r["avg_std_g"], ".3f"),
            f(r and r.get("min_avg_g"), ".2f"), f(r and r.get("slack_s"), ".2f"), defects, f(duration, ".1f")]


def _details(title: str, body: str, count: int | None = None) -> str:
    n = f" ({count})" if count is not None else ""
    return f"<details><summary>{html.escape(title)}{n}</summary>{body}</details>"


def write_wind_report(folder: str | Path, summary: dict) -> Path:
    """Write ``report.html`` (and the tension plot) into the run folder; returns the report path."""
    from fogwind.program.record_chart import chart_html, record_series

    folder = Path(folder)
    meta = json.loads((folder / "run.json").read_text())
    outcome = meta.get("outcome") or {}
    paying = paying_rows(summary)
    set_point = set_point_g(meta.get("parameters") or {})
    coil = summary["coil"]
    parts = [f"<h1>Wind of {html.escape(str((meta.get('program') or {}).get('path')))}</h1>",
             verdict_html(summary.get("verdict"), summary.get("splices") or []),
             "<h2>Coil</h2>", html_table(["", ""], [[k, v] for k, v in identity(folder, meta).items()]),
             f"<p>Outcome: <b>{html.escape(str(outcome.get('status')))}</b> "
             f"({outcome.get('completed')}/{outcome.get('total')} commands), machine time "
             f"{(outcome.get('t_end_s') or 0.0) / 3600:.2f} h, {outcome.get('rows')} signal rows at "
             f"{meta.get('sample_rate_hz'):g} Hz.</p>"]
    if coil.get("turns") is not None:
        parts.append(f"<p>{coil['turns']} turns wound (plan {coil['plan_turns']}) in {len(coil['layers_wound'])} "
                     f"of {coil['layers_planned']} layers; by layer:</p>")
    header, rows = layer_table(summary)
    parts.append("<h2>Layers</h2><p>Tension: the load cell of the unit paying out the layer while it winds "
                 "it (turns counting; the same samples as <code>fogwind wind</code> prints and "
                 "<code>fogwind report</code>'s per-layer table).</p>" + html_table(header, rows))
    if outcome.get("rows"):
        layer_starts = [(r["layer"], r["t_start_s"]) for r in paying if r.get("t_start_s") is not None]
        parts.append(chart_html(record_series(folder), layer_starts, set_point))
    if paying:
        plot_tension_by_layer(paying, folder / TENSION_PLOT, set_point)
        parts.append(f'<h2>Tension while winding, by layer</h2><img alt="tension by layer" '
                     f'src="{_data_uri(folder / TENSION_PLOT)}" width="900">')
    fault_rows = summary.get("faults") or []
    parts.append(_details("Faults", html_table(
        ["kind", "target", "detected at t (s)", "command", "safe state reached", "time to safe (s)", "message"],
        [[f["kind"], f["target"] or "", f"{f['t_s']:.3f}" if f["t_s"] is not None else "",
          f["command"] or "", _safe_state_text(f["safe_state"]),
          f"{f['time_to_safe_s']:.3f}" if f["time_to_safe_s"] is not None else "",
          f["message"]] for f in fault_rows]) if fault_rows else "<p>none</p>", len(fault_rows)))
    parts.append(_details("Breaks (resumed runs)", html_table(
        ["went on at t (s)", "from checkpoint", "previous outcome", "message"],
        [[f"{b['t_s']:.3f}", b["checkpoint"], b["previous_outcome"], b["message"]] for b in summary["breaks"]])
        if summary["breaks"] else "<p>none</p>", len(summary["breaks"])))
    counts = Counter((s["unit"], s["to"]) for s in summary["states"])
    parts.append(_details("Tension-state transitions", html_table(
        ["unit", "to state", "times"], [[u, st, n] for (u, st), n in sorted(counts.items())]),
        len(summary["states"])))
    image = folder / coil["cross_section"] if coil.get("cross_section") else None
    parts.append(coil_html(coil, _data_uri(image) if image and image.is_file() else None))
    path = folder / REPORT_FILE
    write_text(path, f"<!doctype html><html><head><meta charset='utf-8'><title>fogwind wind</title>"
                     f"<style>{CSS}</style></head><body>{''.join(parts)}</body></html>\n")
    return path

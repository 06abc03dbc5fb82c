"""The report of a wind, written into its run folder: ``report.html`` and ``tension_by_layer.png``.

Made from ``summary.json`` (:mod:`.summary`): the outcome, each layer's paying unit
while it winds the layer (load-cell tension mean, std, min, max in gram-force,
plotted layer by layer), the breaks (faults, kills) and the checkpoint each resume
went on from, the tension-state timeline (transitions per unit and state), and the
wound coil on the placement model (:func:`fogwind.program.wound_coil.to_html`: defects
by kind, the first defects, the cross-section ``cross_section.png``).
"""

from __future__ import annotations

import html
import json
from collections import Counter
from pathlib import Path

from fogwind.cli_support import html_table
from fogwind.outputs import write_text
from fogwind.program.summary import paying_rows
from fogwind.runlog.layer_stats import set_point_g
from fogwind.program.wound_coil import to_html as coil_html

REPORT_FILE = "report.html"
TENSION_PLOT = "tension_by_layer.png"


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


def write_wind_report(folder: str | Path, summary: dict) -> Path:
    """Write ``report.html`` (and the tension plot) into the run folder; returns the report path."""
    folder = Path(folder)
    meta = json.loads((folder / "run.json").read_text())
    outcome = meta.get("outcome") or {}
    paying = paying_rows(summary)
    set_point = set_point_g(meta.get("parameters") or {})
    parts = [f"<h1>Wind of {html.escape(str((meta.get('program') or {}).get('path')))}</h1>",
             f"<p>Outcome: <b>{html.escape(str(outcome.get('status')))}</b> "
             f"({outcome.get('completed')}/{outcome.get('total')} commands), machine time "
             f"{(outcome.get('t_end_s') or 0.0) / 3600:.2f} h, {outcome.get('rows')} signal rows at "
             f"{meta.get('sample_rate_hz'):g} Hz; fogwind {html.escape(str(meta.get('software_version')))}.</p>"]
    order = (meta.get("parameters") or {}).get("order")
    if order:   # the factory's order (fogwind serve --opcua-mes-write)
        parts.append(f"<p>Order: <b>{html.escape(str(order.get('order_number') or '-'))}</b>; operator note: "
                     f"{html.escape(str(order.get('operator_note') or '-'))}</p>")
    if paying:
        plot_tension_by_layer(paying, folder / TENSION_PLOT, set_point)
        parts.append(f'<h2>Tension while winding</h2><img src="{TENSION_PLOT}" width="900">')
        parts.append(html_table(["layer", "unit", "set point g", "mean g", "std g", "min g", "max g", "samples"],
                            [[r["layer"], r["unit"], "" if r.get("set_point_g") is None else f"{r['set_point_g']:g}",
                              f"{r['mean_g']:.3f}", f"{r['std_g']:.3f}", f"{r['min_g']:.2f}",
                              f"{r['max_g']:.2f}", r["n"]] for r in paying]))
    parts.append("<h2>Faults</h2>")
    fault_rows = summary.get("faults") or []
    parts.append(html_table(["kind", "target", "detected at t (s)", "command", "safe state reached",
                             "time to safe (s)", "message"],
                            [[f["kind"], f["target"] or "", f"{f['t_s']:.3f}" if f["t_s"] is not None else "",
                              f["command"] or "", _safe_state_text(f["safe_state"]),
                              f"{f['time_to_safe_s']:.3f}" if f["time_to_safe_s"] is not None else "",
                              f["message"]] for f in fault_rows]) if fault_rows else "<p>none</p>")
    parts.append("<h2>Breaks</h2>")
    parts.append(html_table(["went on at t (s)", "from checkpoint", "previous outcome", "message"],
                        [[f"{b['t_s']:.3f}", b["checkpoint"], b["previous_outcome"], b["message"]]
                         for b in summary["breaks"]]) if summary["breaks"] else "<p>none</p>")
    counts = Counter((s["unit"], s["to"]) for s in summary["states"])
    parts.append("<h2>Tension-state transitions</h2>")
    parts.append(html_table(["unit", "to state", "times"], [[u, st, n] for (u, st), n in sorted(counts.items())]))
    coil = summary["coil"]
    parts.append(coil_html(coil, coil.get("cross_section")))
    style = "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}" \
            "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}</style>"
    path = folder / REPORT_FILE
    write_text(path, f"<!doctype html><html><head><meta charset='utf-8'><title>fogwind wind</title>{style}</head>"
                    f"<body>{''.join(parts)}</body></html>\n")
    return path

"""The report of ``fogwind reproduce control``: a markdown table and a dot-and-interval chart.

``report.md`` states each claim as the rule allows it (:mod:`fogwind.tension.control_claims`:
in at least 95 % of the machine draws, paired against the thesis's PID); ``intervals.png``
shows, per condition and figure, each controller's median (dot) and 90 % interval (bar)
over the draws, with the thesis's measured figure and the goal as lines.
"""

from __future__ import annotations

from pathlib import Path

from fogwind.outputs import save_figure
from fogwind.tension import control_claims as claims

#: (figure key, axis title) of the chart's columns
PANELS = (("avg_std_g", "load cell, 50 ms averaged std [g]"), ("raw_std_g", "load cell, raw std [g]"),
          ("coil_avg_std_g", "coil side, 50 ms averaged std [g]"), ("coil_raw_std_g", "coil side, raw std [g]"))


def _f(v) -> str:
    return "-" if v is None else ("inf" if v == float("inf") else f"{v:.3f}")


def _cell(row: dict, fig: str) -> str:
    lo, hi = row["interval_90"][fig]
    return f"{_f(row['median'][fig])} [{_f(lo)}, {_f(hi)}]"


def _beats(row: dict, fig: str) -> str:
    b = row["beats_thesis_fraction"]
    if b is None:
        return "-"
    return f"{100 * b[fig]:.0f} %" + (" **yes**" if row["beats_thesis"][fig] else " no")


def markdown(res) -> str:
    """``report.md`` of a :class:`~fogwind.tension.control_comparison.ControlComparison`."""
    from fogwind.tension.control_claims import CONDITIONS, GOAL, THESIS, THESIS_CONTROLLER

    m = res.machines
    pct = f"{100 * claims.CLAIM_FRACTION:.0f} %"
    lines = ["# Tension control: every controller set against the thesis's PID, over the model's uncertainty", "",
             f"The one supply-unit model in its machine profile, 90 dps, 6 g, 10 s at 500 Hz, on {m['draws']} machine "
             f"draws: the calibrated parameters from **{m['source']}** (`{m['file']}`), and beside them the model "
             "file's `[uncertainty]` spreads:", ""]
    lines += [f"- `{e['key']}`: {e['prior']} ({e['source']})" for e in m["extra"]]
    if m["covered_by_calibration"]:
        lines.append(f"- carried by the calibration instead: {', '.join(m['covered_by_calibration'])}")
    if m["source"] != "posterior":
        lines += ["", "**No posterior file beside the model.** "
                  + ("The `[priors]` were sampled instead: these are prior-predictive intervals, wider than the "
                     "posterior's, not the calibrated model's." if m["source"] == "prior predictive" else
                     "The model has neither a posterior nor priors: its calibrated parameters stay at their nominal "
                     "values and only the `[uncertainty]` spreads vary.")]
    lines += ["", f"Draw *i* runs on hold-out noise seed {res.holdout[0]}-{res.holdout[-1]} (cycled), every controller "
              f"on the same draw. Each cell: median [90 % interval] over the draws. *Beats* is the share of draws in "
              f"which the controller's figure is below `{THESIS_CONTROLLER}`'s on the same draw; a controller beats the "
              f"thesis only where that share is at least {pct}. The goal (averaged <= 0.15 g at constant speed, <= 0.2 g "
              f"in the slow zone, raw <= 0.8 g at constant speed, the run settled) is met when it holds in at least "
              f"{pct} of the draws.", "", "![medians and 90 % intervals](intervals.png)", ""]
    for cond, (scenario, what) in CONDITIONS.items():
        rows = [r for r in res.rows if r["condition"] == cond]
        if not rows:
            continue
        t = THESIS[cond]
        lines += [f"## {cond}: {what}", "",
                  f"Thesis (its machine, PID): raw {_f(t['raw_std_g'])} g, averaged {_f(t['avg_std_g'])} g. Goal: "
                  f"averaged <= {_f(GOAL[cond]['avg_std_g'])} g, raw <= {_f(GOAL[cond]['raw_std_g'])} g.", "",
                  "| controller | avg [g] | raw [g] | coil avg [g] | coil raw [g] | beats avg | beats coil avg | "
                  "settled | goal, load cell | goal, coil |", "|---|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            lines.append(f"| {r['controller']} | {_cell(r, 'avg_std_g')} | {_cell(r, 'raw_std_g')} | "
                         f"{_cell(r, 'coil_avg_std_g')} | {_cell(r, 'coil_raw_std_g')} | {_beats(r, 'avg_std_g')} | "
                         f"{_beats(r, 'coil_avg_std_g')} | {r['settled_draws']}/{r['draws']} | "
                         f"{100 * r['goal_fraction']:.0f} % {'met' if r['meets_goal'] else 'not met'} | "
                         f"{100 * r['goal_fraction_coil']:.0f} % {'met' if r['meets_goal_coil'] else 'not met'} |")
        f = res.floors[cond]
        lines += ["", f"Measurement floor (the load-cell disturbance alone): raw {_f(f['median']['raw_std_g'])} g "
                  f"[{_f(f['interval_90']['raw_std_g'][0])}, {_f(f['interval_90']['raw_std_g'][1])}], averaged "
                  f"{_f(f['median']['avg_std_g'])} g [{_f(f['interval_90']['avg_std_g'][0])}, "
                  f"{_f(f['interval_90']['avg_std_g'][1])}].", ""]
    lines += ["## Controllers", ""] + [f"- `{c.name}`: {c.description}" for c in res.controllers.values()]
    return "\n".join(lines) + "\n"


def plot_intervals(res, path: Path) -> Path:
    """``intervals.png``: per condition (rows) and figure (columns, :data:`PANELS`), each
    controller's median (dot) and 90 % interval (bar); the thesis's figure dashed, the goal dotted."""
    import math

    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    from fogwind.cli_support import use_agg
    from fogwind.tension.control_claims import GOAL, THESIS

    use_agg()
    conds = list(dict.fromkeys(r["condition"] for r in res.rows))
    names = list(dict.fromkeys(r["controller"] for r in res.rows))
    fig, axes = plt.subplots(len(conds), len(PANELS), figsize=(3.6 * len(PANELS), 0.45 * len(names) * len(conds) + 1.6),
                             squeeze=False, sharey=True, sharex="col")
    for i, cond in enumerate(conds):
        by = {r["controller"]: r for r in res.rows if r["condition"] == cond}
        for j, (key, title) in enumerate(PANELS):
            ax = axes[i][j]
            for y, name in enumerate(names):
                r = by[name]
                med, (lo, hi) = r["median"][key], r["interval_90"][key]
                finite = [v for v in (lo, med, hi) if v is not None and math.isfinite(v)]
                if not finite:
                    ax.text(0.02, y, "diverged", va="center", transform=ax.get_yaxis_transform(), fontsize=7)
                    continue
                ax.plot([min(finite), max(finite)], [y, y], color="tab:blue", lw=2.5, alpha=0.6)
                if med is not None and math.isfinite(med):
                    ax.plot([med], [y], "o", color="tab:blue", ms=5)
            base = key.removeprefix("coil_")
            if THESIS[cond].get(base) is not None and base == key:   # the thesis measured the load cell only
                ax.axvline(THESIS[cond][base], color="k", ls="--", lw=0.8, label="thesis (its machine)")
            if GOAL[cond].get(base) is not None:
                ax.axvline(GOAL[cond][base], color="tab:green", ls=":", lw=1.2, label="goal")
            ax.set_yticks(range(len(names)), names)
            ax.set_xscale("log")
            ax.xaxis.set_major_locator(LogLocator(base=10.0, subs=(1.0, 2.0, 5.0)))
            ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
            ax.xaxis.set_minor_formatter(NullFormatter())
            ax.grid(True, axis="x", which="both", lw=0.3)
            if i == 0:
                ax.set_title(title, fontsize=9)
            if j == 0:
                ax.set_ylabel(cond)
    axes[0][0].invert_yaxis()
    handles, labels = axes[0][0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="upper right", fontsize=8)
    fig.suptitle(f"median (dot) and 90 % interval over {res.machines['draws']} machine draws "
                 f"({res.machines['source']})", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return path

"""What a yield study or a sweep writes: the Parquet table, the summary, the plot, the HTML report.

Files in the output folder:

- ``coils.parquet``: one row per coil, columns :data:`BASE_SCHEMA` (and a sweep's design
  columns after ``design``), the per-layer tension as list columns (``layer_level``,
  ``layer_std_g`` ...), the pass flags of the limits given;
- ``summary.json``: :func:`summarize` (per design: yield with its 95 % interval,
  distributions, per-layer tension std, failures per limit);
- ``summary.png``: distributions (yield) or the metrics by design point (sweep);
- ``report.html``: the summary as tables, the plot, the limits, the fast path's scope.
"""

from __future__ import annotations

import html
import math
from pathlib import Path
from typing import Any

import numpy as np

from fogwind.coil.acceptance import LIMITS
from fogwind.coil.placement import DEFECT_KINDS
from fogwind.production.limits import LIMIT_COLUMNS, YieldLimits, yield_of
from fogwind.production.variation import VARIED_PLANT

PARQUET_FILE = "coils.parquet"
SUMMARY_FILE = "summary.json"
PLOT_FILE = "summary.png"
REPORT_FILE = "report.html"
#: the metrics whose distribution the summary gives
METRICS = ("defects", "std_g_max", "std_g_mean", "avg_std_g_max", "avg_std_g_mean", "shupe_radial_dph",
           "shupe_axial_dph", "shupe_one_sided_dph", "shupe_worst_dph", "turns")
QUANTILES = (0.05, 0.5, 0.95)


def _base_schema():
    import pyarrow as pa

    f64, i64, lf, li = pa.float64(), pa.int64(), pa.list_(pa.float64()), pa.list_(pa.int64())
    fields = [("task", i64), ("machine_draw", i64), ("design", pa.string()), ("run", i64), ("seed", i64), ("fiber_seed", i64),
              ("camera_seed", i64), ("noise_seed", i64), ("unbalance_factor", f64), ("unbalance_phase_shift_deg", f64),
              *[(f"plant_{n}_factor", f64) for n in VARIED_PLANT],
              ("turns", i64), ("plan_turns", i64), ("layers", i64), ("defects", i64),
              *[(f"defects_{k}", i64) for k in DEFECT_KINDS],
              ("diameter_min_um", f64), ("diameter_max_um", f64),
              ("shupe_radial_dph", f64), ("shupe_axial_dph", f64), ("shupe_one_sided_dph", f64),
              ("shupe_worst_dph", f64),
              ("layer_level", li), ("layer_std_g", lf), ("layer_avg_std_g", lf), ("layer_mean_g", lf),
              ("layer_true_std_g", lf), ("diverged", pa.bool_()),
              ("std_g_max", f64), ("std_g_mean", f64), ("avg_std_g_max", f64), ("avg_std_g_mean", f64)]
    return pa.schema(fields)


def schema(parameters: dict[str, Any] | None = None, limits: YieldLimits | None = None):
    """The table's schema: the base columns, a sweep's design ``parameters`` (float, or string
    for a pattern) after ``design``, then ``pass_<limit>`` per given limit and ``passed``."""
    import pyarrow as pa

    base = _base_schema()
    fields = list(base)
    at = base.get_field_index("design") + 1
    for name, value in (parameters or {}).items():
        fields.insert(at, pa.field(name, pa.string() if isinstance(value, str) else pa.float64()))
        at += 1
    for name in (limits.given() if limits is not None else {}):
        fields.append(pa.field(f"pass_{name}", pa.bool_()))
    fields.append(pa.field("passed", pa.bool_()))
    return pa.schema(fields)


def table_of(rows: list[dict], parameters: dict[str, Any] | None, limits: YieldLimits):
    """The rows as a pyarrow Table of :func:`schema` (a column the schema lacks is an error)."""
    import pyarrow as pa

    sch = schema(parameters, limits)
    extra = sorted(set().union(*(r.keys() for r in rows)) - set(sch.names)) if rows else []
    if extra:
        raise ValueError(f"rows carry columns the schema lacks: {extra}")
    return pa.Table.from_pylist(rows, schema=sch)


def write_table(table, path: Path, option: str = "--out") -> Path:
    """``table`` to Parquet at ``path``, atomically."""
    import pyarrow.parquet as pq

    from fogwind.outputs import atomic

    with atomic(path, option) as tmp:
        pq.write_table(table, tmp)
    return path


def _finite(values) -> np.ndarray:
    arr = np.asarray([np.nan if v is None else v for v in values], dtype=float)
    return arr[np.isfinite(arr)]


def distribution(values) -> dict[str, float | None]:
    """``{"min", "p5", "median", "p95", "max", "mean", "n"}`` of the finite values (None when none)."""
    arr = _finite(values)
    if arr.size == 0:
        return {"min": None, "p5": None, "median": None, "p95": None, "max": None, "mean": None, "n": 0}
    q = np.quantile(arr, QUANTILES)
    return {"min": float(arr.min()), "p5": float(q[0]), "median": float(q[1]), "p95": float(q[2]),
            "max": float(arr.max()), "mean": float(arr.mean()), "n": int(arr.size)}


def per_layer(rows: list[dict]) -> list[dict]:
    """Per layer number: the median and 95th percentile over coils of its raw and 50 ms std [g]."""
    by: dict[int, tuple[list, list]] = {}
    for r in rows:
        for level, s, a in zip(r["layer_level"], r["layer_std_g"], r["layer_avg_std_g"]):
            by.setdefault(int(level), ([], []))
            by[level][0].append(s)
            by[level][1].append(a)
    out = []
    for level in sorted(by):
        s, a = _finite(by[level][0]), _finite(by[level][1])
        out.append({"layer": level, "coils": len(by[level][0]),
                    "std_g_median": float(np.median(s)) if s.size else None,
                    "std_g_p95": float(np.quantile(s, 0.95)) if s.size else None,
                    "avg_std_g_median": float(np.median(a)) if a.size else None,
                    "avg_std_g_p95": float(np.quantile(a, 0.95)) if a.size else None})
    return out


MAX_FAILED_LISTED = 50   # coils listed per limit (all are counted in ``failures``)


def failed_coils(rows: list[dict], limits: YieldLimits) -> dict[str, list[dict]]:
    """Per given limit (and ``diverged``), the coils that failed it: ``{"run", "value"}`` each (the
    row's figure the limit bounds, in its unit), at most :data:`MAX_FAILED_LISTED`, by run."""
    out: dict[str, list[dict]] = {}
    for name in limits.given():
        column = LIMIT_COLUMNS[name][0]
        failed = [{"run": int(r["run"]), "value": r[column]} for r in rows if not r[f"pass_{name}"]]
        out[name] = failed[:MAX_FAILED_LISTED]
    out["diverged"] = [{"run": int(r["run"]), "value": True} for r in rows if r["diverged"]][:MAX_FAILED_LISTED]
    return out


def failures_text(failures: dict[str, int]) -> str:
    """``"max_std_g 3, max_shupe_dph 6"``: coils failing each limit."""
    return ", ".join(f"{name} {n}" for name, n in failures.items()) or "none"


def summarize_group(rows: list[dict], limits: YieldLimits) -> dict[str, Any]:
    """One design's summary: yield, failures per limit (counts and which coils), distributions,
    per-layer tension, defects by kind."""
    given = limits.given()
    out: dict[str, Any] = {"runs": len(rows), "diverged": int(sum(r["diverged"] for r in rows))}
    out["yield"] = yield_of([r["passed"] for r in rows]) if given else None
    out["failures"] = {name: int(sum(not r[f"pass_{name}"] for r in rows)) for name in given}
    out["failed_coils"] = failed_coils(rows, limits)
    out["distributions"] = {m: distribution([r[m] for r in rows]) for m in METRICS}
    out["defects_by_kind"] = {k: int(sum(r[f"defects_{k}"] for r in rows)) for k in DEFECT_KINDS}
    out["coils_with_defects"] = int(sum(r["defects"] > 0 for r in rows))
    out["per_layer"] = per_layer(rows)
    return out


def summarize(rows: list[dict], limits: YieldLimits, designs: list[dict], context: dict) -> dict[str, Any]:
    """The study's summary: ``context`` (spec, machine, settings), the limits, and per design
    (in ``designs`` order: ``{"design", "parameters", ...}``) its :func:`summarize_group`."""
    groups = []
    for d in designs:
        group = [r for r in rows if r["design"] == d["design"]]
        groups.append({**d, **summarize_group(group, limits)})
    return {**context, "limits": limits.given(), "designs": groups}


# --- plot ----------------------------------------------------------------------------------------

def limit_label(name: str, value: float) -> str:
    """``"limit max_std_g = 1.7 g"``: a limit with its unit, for a legend."""
    from fogwind.coil.acceptance import LIMITS

    unit = LIMITS[name].unit
    return f"limit {name} = {value:g}" + (f" {unit}" if unit else "")


def _limit_line(ax, limits: YieldLimits, name: str, vertical: bool = True) -> None:
    value = limits.given().get(name)
    if value is not None:
        (ax.axvline if vertical else ax.axhline)(value, color="tab:red", ls="--", lw=1, label=limit_label(name, value))
        ax.legend(fontsize=7)


def _integer_ticks(axis) -> None:
    from matplotlib.ticker import MaxNLocator

    axis.set_major_locator(MaxNLocator(integer=True))


def plot_yield(rows: list[dict], limits: YieldLimits, summary: dict, path: Path) -> Path:
    """Four histograms over the coils (defects, worst raw std, worst 50 ms std, worst |Shupe|),
    the limits as dashed lines, the yield in the title."""
    from fogwind.cli_support import use_agg

    use_agg()
    import matplotlib.pyplot as plt

    from fogwind.outputs import save_figure

    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    panels = (("defects", "max_defects", "placement defects per coil"),
              ("std_g_max", "max_std_g", "worst layer's raw load-cell std [g]"),
              ("avg_std_g_max", "max_avg_std_g", "worst layer's 50 ms averaged std [g]"),
              ("shupe_worst_dph", "max_shupe_dph", "worst |Shupe| [deg/h per 1 K/min]"))
    for ax, (column, limit, label) in zip(axes.flat, panels):
        values = _finite([r[column] for r in rows])
        if column == "defects" and values.size:
            ax.hist(values, bins=np.arange(values.min() - 0.5, values.max() + 1.5), color="tab:blue")
        elif values.size:
            ax.hist(values, bins=min(30, max(5, values.size // 3)), color="tab:blue")
        ax.set_xlabel(label, fontsize=9)
        ax.set_ylabel("coils", fontsize=9)
        _integer_ticks(ax.yaxis)
        if column == "defects":
            _integer_ticks(ax.xaxis)
        _limit_line(ax, limits, limit)
    group = summary["designs"][0]
    y = group["yield"]
    title = f"{summary['spec_name']}: {len(rows)} coils on the fast path"
    if y is not None:
        title += f"; yield {100 * y['yield']:.1f} % (95 % CI {100 * y['ci_low']:.1f}-{100 * y['ci_high']:.1f} %)"
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, "--out", dpi=110)
    plt.close(fig)
    return path


def sweep_axes(summary: dict) -> dict[str, list]:
    """The sweep's axes: parameter -> its values in grid order (from the design points)."""
    axes: dict[str, list] = {}
    for g in summary["designs"]:
        for k, v in (g.get("parameters") or {}).items():
            if v not in axes.setdefault(k, []):
                axes[k].append(v)
    return axes


def plot_sweep(summary: dict, limits: YieldLimits, path: Path) -> Path:
    """A sweep's plot: a 2-D grid of design points as heat maps (:func:`plot_sweep_grid`), any
    other as the metrics by point (:func:`plot_sweep_points`)."""
    axes = sweep_axes(summary)
    if len(axes) == 2 and all(len(v) > 1 for v in axes.values()) \
            and len(summary["designs"]) == math.prod(len(v) for v in axes.values()):
        return plot_sweep_grid(summary, limits, axes, path)
    return plot_sweep_points(summary, limits, path)


def plot_sweep_grid(summary: dict, limits: YieldLimits, axes: dict[str, list], path: Path) -> Path:
    """A 2-D sweep drawn as its grid: one heat map per metric (the yield with limits, the median
    worst raw and 50 ms std, defects, |Shupe|), the value written in each cell."""
    from fogwind.cli_support import use_agg

    use_agg()
    import matplotlib.pyplot as plt

    from fogwind.outputs import save_figure

    (ky, vy), (kx, vx) = axes.items()
    panels = [("std_g_max", "median worst layer raw std [g]"), ("avg_std_g_max", "median worst layer 50 ms std [g]"),
              ("defects", "median placement defects"), ("shupe_worst_dph", "median worst |Shupe| [deg/h per K/min]")]
    if limits.given():
        panels.insert(0, ("yield", "yield [%]"))
    cell = {(g["parameters"][ky], g["parameters"][kx]): g for g in summary["designs"]}
    cols = 2
    rows = (len(panels) + 1) // 2
    fig, grid = plt.subplots(rows, cols, figsize=(5.5 * cols, 0.5 * len(vy) * rows + 2.2 * rows), squeeze=False)
    for ax, (metric, title) in zip(grid.flat, panels):
        z = np.full((len(vy), len(vx)), np.nan)
        for i, y in enumerate(vy):
            for j, x in enumerate(vx):
                g = cell.get((y, x))
                if g is None:
                    continue
                if metric == "yield":
                    z[i, j] = 100 * g["yield"]["yield"] if g["yield"] and g["yield"]["yield"] is not None else np.nan
                else:
                    m = g["distributions"][metric]["median"]
                    z[i, j] = np.nan if m is None else m
        image = ax.imshow(z, origin="lower", aspect="auto", cmap="viridis_r" if metric != "yield" else "viridis")
        for i in range(len(vy)):
            for j in range(len(vx)):
                if np.isfinite(z[i, j]):
                    ax.text(j, i, f"{z[i, j]:.3g}", ha="center", va="center", fontsize=8, color="k",
                            bbox={"facecolor": "w", "alpha": 0.7, "linewidth": 0})
        ax.set_xticks(range(len(vx)), [f"{v:g}" if isinstance(v, float) else str(v) for v in vx], fontsize=8)
        ax.set_yticks(range(len(vy)), [f"{v:g}" if isinstance(v, float) else str(v) for v in vy], fontsize=8)
        ax.set_xlabel(kx, fontsize=8)
        ax.set_ylabel(ky, fontsize=8)
        ax.set_title(title, fontsize=9)
        bar = fig.colorbar(image, ax=ax)
        if metric == "defects":
            _integer_ticks(bar.ax.yaxis)
    for ax in list(grid.flat)[len(panels):]:
        ax.axis("off")
    fig.suptitle(f"{summary['spec_name']}: sweep over {ky} x {kx}, {summary['runs_per_design']} coils per point",
                 fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, "--out", dpi=110)
    plt.close(fig)
    return path


def plot_sweep_points(summary: dict, limits: YieldLimits, path: Path) -> Path:
    """Per design point: median and 5-95 % band of the worst raw and 50 ms std, defects, |Shupe|,
    and (with limits) the yield."""
    from fogwind.cli_support import use_agg

    use_agg()
    import matplotlib.pyplot as plt

    from fogwind.outputs import save_figure

    groups = summary["designs"]
    labels = [g["design"] for g in groups]
    x = np.arange(len(groups))
    panels = [("std_g_max", "worst layer raw std [g]", "max_std_g"),
              ("avg_std_g_max", "worst layer 50 ms std [g]", "max_avg_std_g"),
              ("defects", "placement defects", "max_defects"),
              ("shupe_worst_dph", "worst |Shupe| [deg/h per K/min]", "max_shupe_dph")]
    has_yield = bool(limits.given())
    fig, axes = plt.subplots(len(panels) + has_yield, 1, figsize=(max(6, 1.1 * len(groups) + 3), 2.2 * (len(panels) + has_yield)),
                             sharex=True)
    for ax, (metric, label, limit) in zip(axes, panels):
        med = [g["distributions"][metric]["median"] for g in groups]
        lo = [g["distributions"][metric]["p5"] for g in groups]
        hi = [g["distributions"][metric]["p95"] for g in groups]
        med_a = np.array([np.nan if v is None else v for v in med])
        err = np.array([[m - (l if l is not None else m), (h if h is not None else m) - m]
                        for m, l, h in zip(med_a, lo, hi)]).T
        ax.errorbar(x, med_a, yerr=err, fmt="o", capsize=3)
        ax.set_ylabel(label, fontsize=8)
        if metric == "defects":
            _integer_ticks(ax.yaxis)
        _limit_line(ax, limits, limit, vertical=False)
    if has_yield:
        ax = axes[-1]
        ys = [100 * g["yield"]["yield"] for g in groups]
        lo = [100 * (g["yield"]["yield"] - g["yield"]["ci_low"]) for g in groups]
        hi = [100 * (g["yield"]["ci_high"] - g["yield"]["yield"]) for g in groups]
        ax.bar(x, ys, yerr=[lo, hi], capsize=3, color="tab:green")
        ax.set_ylabel("yield [%]", fontsize=8)
        ax.set_ylim(0, 105)
    axes[-1].set_xticks(x)
    axes[-1].set_xticklabels(labels, rotation=30, ha="right", fontsize=8)
    fig.suptitle(f"{summary['spec_name']}: sweep, {summary['runs_per_design']} coils per design point "
                 "(median, 5-95 %)", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path, "--out", dpi=110)
    plt.close(fig)
    return path


# --- HTML ------------------------------------------------------------------------------------------

def _fmt(v: Any) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return "nan" if math.isnan(v) else f"{v:.4g}"
    return str(v)


def _context_value(v: Any) -> str:
    """A context value for the table: a number or text as it is, a table as ``key: value`` pairs."""
    if isinstance(v, dict):
        return "; ".join(f"{k}: {_context_value(x)}" for k, x in v.items())
    if isinstance(v, (list, tuple)):
        return ", ".join(_context_value(x) for x in v)
    return _fmt(v)


def failures_html(group: dict, limits: dict) -> str:
    """Which coils failed which limit: per limit, how many and the coils (run number and value, unit)."""
    from fogwind.cli_support import html_table

    rows = []
    listed = group.get("failed_coils") or {}
    for name, count in group["failures"].items():
        unit = LIMITS[name].unit
        coils = ", ".join(f"run {c['run']} ({_fmt(c['value'])}{' ' + unit if unit else ''})" for c in listed.get(name, []))
        more = count - len(listed.get(name, []))
        rows.append([name, f"{_fmt(limits.get(name))} {unit}".strip(), count,
                     (coils or "-") + (f" and {more} more" if more > 0 else "")])
    if group.get("diverged"):
        rows.append(["diverged", "", group["diverged"], ", ".join(f"run {c['run']}" for c in listed.get("diverged", []))])
    return "<h3>Coils that failed</h3>" + html_table(["limit", "bound", "coils failing", "which coils"], rows)


def _machines_html(m: dict) -> str:
    """The machine draws' section of a design (``--machine-draws``): the yield per machine and
    the epistemic/aleatory split of each figure."""
    from fogwind.cli_support import html_table

    head = (f"<h3>On {m['draws']} machine draws ({html.escape(m['source'])}: {html.escape(m['file'])})</h3>")
    y = m.get("yield_by_machine")
    text = "" if y is None else (f"<p>Yield by machine: median {100 * y['median']:.1f} %, 90 % of machines "
                                 f"{100 * y['interval_90'][0]:.1f}-{100 * y['interval_90'][1]:.1f} %.</p>")
    rows = [[k, _fmt(v["epistemic_var"]), _fmt(v["aleatory_var"]), str(v["dominates"])]
            for k, v in m["split"].items() if v is not None]
    return head + text + html_table(["figure", "variance over machines", "variance over coils", "dominates"], rows)


def report_html(summary: dict, plot_file: str, scope: str) -> str:
    """The report page: context, limits, per design its yield and distributions, per-layer
    tension, the plot, and what the fast path leaves out (``scope``)."""
    from fogwind.cli_support import html_table

    esc = html.escape
    title = f"fogwind {summary['command']}: {summary['spec_name']}"
    parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>{esc(title)}</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}table{border-collapse:collapse;"
             "margin:0.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px;overflow-wrap:anywhere}"
             "img{max-width:100%}details{margin:0.4em 0}summary{cursor:pointer}</style></head><body>",
             f"<h1>{esc(title)}</h1>",
             html_table(["key", "value"], [[k, _context_value(v)] for k, v in summary.items()
                                           if k not in ("designs", "limits", "files")]),
             "<h2>Limits</h2>",
             html_table(["limit", "value", "unit", "bounds"], [[k, _fmt(v), LIMITS[k].unit, LIMIT_COLUMNS[k][1]]
                                                              for k, v in summary["limits"].items()])
             if summary["limits"] else "<p>No limits given: distributions only, no yield.</p>",
             f'<img src="{esc(plot_file)}" width="1000">']
    for g in summary["designs"]:
        head = f"Design {g['design']}" if g["design"] else "Coils"
        parts.append(f"<h2>{esc(head)}</h2>")
        if g.get("plan_shupe_dph"):
            parts.append("<p>Shupe of the plan's own turns [deg/h per 1 K/min]: "
                         f"{esc(', '.join(f'{k} {v:+.4g}' for k, v in g['plan_shupe_dph'].items()))}</p>")
        if g.get("parameters"):
            parts.append(f"<p>{esc(', '.join(f'{k} = {v}' for k, v in g['parameters'].items()))}</p>")
        y = g["yield"]
        if y is not None:
            parts.append(f"<p><b>Yield {100 * y['yield']:.1f} %</b> ({y['passed']} of {y['runs']} coils; "
                         f"{100 * y['confidence']:.0f} % interval {100 * y['ci_low']:.1f}-{100 * y['ci_high']:.1f} %); "
                         f"diverged: {g['diverged']}.</p>")
            parts.append(failures_html(g, summary["limits"]))
        parts.append(html_table(["metric", "min", "p5", "median", "p95", "max", "mean"],
                                [[m, *(_fmt(d[k]) for k in ("min", "p5", "median", "p95", "max", "mean"))]
                                 for m, d in g["distributions"].items()]))
        if g.get("machines"):
            parts.append(_machines_html(g["machines"]))
        kinds = ", ".join(f"{k} {n}" for k, n in g["defects_by_kind"].items())
        parts.append(f"<p>Defects by kind (all coils): {esc(kinds)}; coils with a defect: {g['coils_with_defects']}.</p>")
        parts.append("<h3>Tension by layer (over the coils)</h3>")
        parts.append(html_table(["layer", "coils", "raw std median [g]", "raw std p95 [g]", "50 ms std median [g]",
                                 "50 ms std p95 [g]"],
                                [[p["layer"], p["coils"], _fmt(p["std_g_median"]), _fmt(p["std_g_p95"]),
                                  _fmt(p["avg_std_g_median"]), _fmt(p["avg_std_g_p95"])] for p in g["per_layer"]]))
    parts.append("<h2>What the fast path leaves out</h2><ul>"
                 + "".join(f"<li>{esc(item)}</li>" for item in scope.split("\n") if item.strip()) + "</ul></body></html>")
    return "".join(parts)

"""Statistical process control of the coils: an individuals / moving-range chart per machine.

For one per-coil figure (say the worst layer's 50 ms std) of the coils a machine wound, in the
order they were wound: the individuals chart's centre line is the mean of the values, its
limits ``mean +- E2 * MRbar``, where ``MRbar`` is the mean moving range of two successive
coils and ``E2 = 3 / d2`` (``sigma = MRbar / d2`` estimates the process's short-term standard
deviation); the moving-range chart's centre line is ``MRbar``, its upper limit ``D4 * MRbar``
and its lower ``D3 * MRbar = 0``. The constants are the standard ones for moving ranges of
two (Montgomery, *Introduction to Statistical Quality Control*, Appendix VI: d2 = 1.128,
D3 = 0, D4 = 3.267). The limits come from the data shown (a phase-I chart); a coil outside
them is flagged. :func:`plot` draws every machine's pair of charts into one PNG.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fogwind.coildb.schema import FIGURES
from fogwind.errors import InputError

#: the constants of a moving range of two observations (Montgomery, Appendix VI)
D2 = 1.128
D3 = 0.0
D4 = 3.267
E2 = 3.0 / D2
#: the unit of each figure a chart may plot (for its axis)
FIGURE_UNITS = {"mean_g": "g", "std_g_max": "g", "avg_std_g_max": "g", "min_g": "g", "defects": "count",
                "turns": "count", "wound_m": "m", "machine_time_s": "s"}
FIGURE_MEANING = {"mean_g": "mean load-cell tension while winding", "std_g_max": "worst layer's raw std",
                  "avg_std_g_max": "worst layer's 50 ms averaged std", "min_g": "lowest tension while winding",
                  "defects": "placement defects", "turns": "turns wound", "wound_m": "fiber wound",
                  "machine_time_s": "machine time of the run"}


@dataclass
class ControlChart:
    """One machine's individuals and moving-range chart of ``figure`` (units :data:`FIGURE_UNITS`)."""

    machine: str
    figure: str
    ids: list[int]
    times: list
    values: list[float]
    center: float
    sigma: float | None = None          # MRbar / d2; None with a single coil
    ucl: float | None = None
    lcl: float | None = None
    moving_ranges: list[float] = field(default_factory=list)   # |x_i - x_(i-1)|, one fewer than values
    mr_center: float | None = None
    mr_ucl: float | None = None
    outside: list[bool] = field(default_factory=list)   # each value outside [lcl, ucl]
    mr_outside: list[bool] = field(default_factory=list)   # each moving range above mr_ucl

    def flagged(self) -> list[int]:
        """The ids of the coils outside the individuals limits."""
        return [i for i, out in zip(self.ids, self.outside) if out]

    def to_json(self) -> dict:
        """The chart as JSON (times ISO 8601)."""
        return {"machine": self.machine, "figure": self.figure, "unit": FIGURE_UNITS[self.figure], "n": len(self.values),
                "center": self.center, "sigma": self.sigma, "ucl": self.ucl, "lcl": self.lcl,
                "mr_center": self.mr_center, "mr_ucl": self.mr_ucl, "flagged": self.flagged(),
                "points": [{"id": i, "started_utc": t.isoformat(), "value": v, "outside": o}
                           for i, t, v, o in zip(self.ids, self.times, self.values, self.outside)]}


def control_chart(values: list[float], machine: str = "", figure: str = "mean_g", ids: list[int] | None = None,
                  times: list | None = None) -> ControlChart:
    """The individuals / moving-range chart of ``values`` (in the order they were made)."""
    x = np.asarray(values, dtype=float)
    ids = list(ids if ids is not None else range(1, len(x) + 1))
    times = list(times if times is not None else [None] * len(x))
    chart = ControlChart(machine, figure, ids, times, x.tolist(), float(x.mean()))
    if len(x) < 2:
        chart.outside = [False] * len(x)
        return chart
    mr = np.abs(np.diff(x))
    mr_bar = float(mr.mean())
    chart.sigma = mr_bar / D2
    chart.ucl, chart.lcl = chart.center + E2 * mr_bar, chart.center - E2 * mr_bar
    chart.moving_ranges, chart.mr_center, chart.mr_ucl = mr.tolist(), mr_bar, D4 * mr_bar
    chart.outside = [bool(v > chart.ucl or v < chart.lcl) for v in x]
    chart.mr_outside = [bool(r > chart.mr_ucl) for r in mr]
    return chart


def charts(rows: list[dict], figure: str) -> list[ControlChart]:
    """One chart per machine of ``figure`` over ``rows`` (oldest first; a row without the figure left out)."""
    if figure not in FIGURES:
        raise InputError(f"--figure {figure!r}: choose one of {', '.join(FIGURES)}")
    by_machine: dict[str, list[dict]] = {}
    for row in rows:
        if row.get(figure) is not None:
            by_machine.setdefault(row["machine"], []).append(row)
    return [control_chart([r[figure] for r in rs], machine, figure, [r["id"] for r in rs], [r["started_utc"] for r in rs])
            for machine, rs in sorted(by_machine.items())]


def render(chart_list: list[ControlChart]) -> str:
    """A line per machine: coils, centre line, limits, sigma, the flagged coils' ids."""
    if not chart_list:
        return "no coil carries that figure (with these filters)"
    lines = []
    for c in chart_list:
        unit = FIGURE_UNITS[c.figure]
        if c.ucl is None:
            lines.append(f"{c.machine}: 1 coil, {c.figure} {c.center:.4g} {unit} (limits need 2 coils or more)")
            continue
        flagged = ", ".join(str(i) for i in c.flagged()) or "none"
        lines.append(f"{c.machine}: {len(c.values)} coils, {c.figure} centre {c.center:.4g} {unit}, limits "
                     f"[{c.lcl:.4g}, {c.ucl:.4g}] {unit} (sigma {c.sigma:.3g}, MRbar {c.mr_center:.3g}, MR limit "
                     f"{c.mr_ucl:.3g}); outside the limits: {flagged}")
    return "\n".join(lines)


def plot(chart_list: list[ControlChart], out: Path) -> Path:
    """Every machine's individuals chart (above) and moving-range chart (below), into the PNG ``out``."""
    from fogwind.cli_support import use_agg
    from fogwind.outputs import save_figure

    if not chart_list:
        raise InputError("coils spc: no coil carries that figure (with these filters): nothing to chart")
    use_agg()
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2 * len(chart_list), 1, figsize=(12, 4.2 * len(chart_list)), squeeze=False)
    for k, c in enumerate(chart_list):
        _individuals(axes[2 * k][0], c)
        _moving_ranges(axes[2 * k + 1][0], c)
    fig.tight_layout()
    save_figure(fig, out, "--out", dpi=110)
    plt.close(fig)
    return out


def _individuals(ax, c: ControlChart) -> None:
    unit = FIGURE_UNITS[c.figure]
    x = list(range(1, len(c.values) + 1))
    ax.plot(x, c.values, "-o", color="tab:blue", markersize=4, label=f"coil's {c.figure}")
    bad = [(xi, v) for xi, v, o in zip(x, c.values, c.outside) if o]
    if bad:
        ax.plot(*zip(*bad), "o", color="tab:red", markersize=8, label="outside the limits")
    ax.axhline(c.center, color="k", linewidth=1, label=f"centre {c.center:.4g} {unit}")
    if c.ucl is not None:
        ax.axhline(c.ucl, color="tab:red", linestyle="--", linewidth=1,
                   label=f"UCL {c.ucl:.4g} {unit} (mean + 2.66 MRbar)")
        ax.axhline(c.lcl, color="tab:red", linestyle=":", linewidth=1, label=f"LCL {c.lcl:.4g} {unit}")
    ax.set_title(f"{c.machine}: individuals chart of {FIGURE_MEANING[c.figure]}")
    ax.set_ylabel(f"{c.figure} ({unit})")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    _coil_ticks(ax, c, x)


def _moving_ranges(ax, c: ControlChart) -> None:
    unit = FIGURE_UNITS[c.figure]
    x = list(range(2, len(c.values) + 1))
    if c.moving_ranges:
        ax.plot(x, c.moving_ranges, "-o", color="tab:green", markersize=4, label="moving range of 2 coils")
        bad = [(xi, r) for xi, r, o in zip(x, c.moving_ranges, c.mr_outside) if o]
        if bad:
            ax.plot(*zip(*bad), "o", color="tab:red", markersize=8, label="above the limit")
        ax.axhline(c.mr_center, color="k", linewidth=1, label=f"MRbar {c.mr_center:.3g} {unit}")
        ax.axhline(c.mr_ucl, color="tab:red", linestyle="--", linewidth=1,
                   label=f"UCL {c.mr_ucl:.3g} {unit} (3.267 MRbar)")
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title(f"{c.machine}: moving-range chart")
    ax.set_ylabel(f"moving range ({unit})")
    _coil_ticks(ax, c, list(range(1, len(c.values) + 1)))


def _coil_ticks(ax, c: ControlChart, x: list[int]) -> None:
    """Integer ticks: each coil by its id and date (at most 12 labelled)."""
    step = max(1, len(x) // 12)
    ax.set_xticks(x[::step])
    ax.set_xticklabels([f"{i}\n{t:%m-%d}" if t is not None else str(i)
                        for i, t in zip(c.ids[::step], c.times[::step])], fontsize=7)
    ax.set_xlim(0.5, len(c.values) + 0.5)
    ax.set_xlabel("coil (id, date UTC), in the order wound")


#: the fields of each coil the console's coil table shows
CONSOLE_FIELDS = ("id", "started_utc", "machine", "coil", "order_number", "fiber_lot", "operator", "outcome",
                  "turns", "defects", "mean_g", "avg_std_g_max", "verdict")


def console_view(target, figure: str = "avg_std_g_max", limit: int = 50) -> dict:
    """What the console's coil section shows (API ``coils.spc``): the newest ``limit`` winds of the
    database ``target`` (:class:`~fogwind.coildb.location.DbTarget`) and each machine's control chart
    of ``figure`` over them: ``{"db", "figure", "unit", "coils": [...], "charts": [...]}``."""
    from fogwind.coildb.query import Filters, jsonable, select
    from fogwind.coildb.store import CoilStore

    store = CoilStore.open(target)
    try:
        rows = select(store, Filters(), limit)
    finally:
        store.close()
    return {"db": target.shown(), "figure": figure, "unit": FIGURE_UNITS.get(figure),
            "coils": [{k: v for k, v in jsonable(r).items() if k in CONSOLE_FIELDS} for r in reversed(rows)],
            "charts": [c.to_json() for c in charts(rows, figure)]}

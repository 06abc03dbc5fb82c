"""``fogwind reproduce section4.3``: the thesis's experiments (section 4.3) on the twin.

Each case is run (:mod:`fogwind.analysis.experiments43`) and its record analysed like
any record (:func:`fogwind.analysis.analyze.analyze`): raw std at 500 Hz, std of the
50 ms averages, spectral peaks, excursions and events. The table compares every figure
the thesis gives (target: within +-25 %), the lines at 17.03 Hz and 59.62 Hz (within
0.05 Hz) and the thesis's conclusions.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

#: The thesis's figures, section 4.3: (raw std at 500 Hz, std of the 50 ms averages) in g;
#: None where the thesis gives no number.
THESIS: dict[str, tuple[float | None, float | None]] = {
    "noise_rest": (0.07, None),  # Fig. 4.16
    "noise_spinning": (0.1544, None),  # Fig. 4.17
    "pid_constant": (1.53, 0.37),  # Fig. 4.19 (avg) and 4.3.3 (raw, "compared to 1.53 grams for PID")
    "pid_slowzone": (None, 0.49),  # Fig. 4.20
    "ff_constant": (1.24, 0.45),  # Fig. 4.22
    "ff_slowzone": (None, None),  # Fig. 4.23: "both reduced compared to PID control"
}
TABLE_CASES = tuple(THESIS)
THESIS_LINES_HZ = (17.03, 59.62)
TOLERANCE = 0.25
PEAK_TOLERANCE_HZ = 0.05


#: a conclusion "a < b" holds only if a is below b by more than this fraction of b
#: (differences of a percent are within what another noise seed changes)
MARGIN = 0.03


def _less(a: float, b: float) -> bool:
    return a < b * (1.0 - MARGIN)


def conclusions(fig: dict[str, tuple[float, float]]) -> list[dict]:
    """The thesis's conclusions on (raw, avg) std per winding case, each with ``holds``."""
    pc, ps, fc, fs = (fig[k] for k in ("pid_constant", "pid_slowzone", "ff_constant", "ff_slowzone"))
    items = [
        ("feedforward lowers the raw std at constant speed (thesis 1.24 vs 1.53 g)", fc[0], pc[0]),
        ("feedforward raises the averaged std at constant speed (thesis 0.45 vs 0.37 g)", pc[1], fc[1]),
        ("in the slow zone feedforward beats PID on the raw std", fs[0], ps[0]),
        ("in the slow zone feedforward beats PID on the averaged std", fs[1], ps[1]),
        ("the slow zone raises PID's averaged std (thesis 0.49 vs 0.37 g)", pc[1], ps[1]),
    ]
    return [{"text": f"{text}: {a:.3f} < {b:.3f} g", "holds": _less(a, b)} for text, a, b in items]


def _within(value: float, target: float | None) -> bool | None:
    return None if target is None else abs(value / target - 1.0) <= TOLERANCE


@dataclass
class Section43Result:
    cases: list[dict]
    checks: list[dict]
    conclusions: list[dict]
    report: Path | None = None
    extra_cases: list[dict] = field(default_factory=list)
    fiber_speed_response: list[dict] = field(default_factory=list)
    mechanism_a: dict | None = None  # what the stiff-fiber mechanism asks of the machine

    @property
    def ok(self) -> bool:
        figs = all(c[k] is not False for c in self.cases for k in ("raw_within_25pct", "avg_within_25pct"))
        return figs and all(c["holds"] for c in self.conclusions + self.checks)

    def to_json(self) -> dict:
        return {"cases": self.cases, "extra_cases": self.extra_cases, "checks": self.checks,
                "conclusions": self.conclusions, "all_hold": self.ok,
                "fiber_speed_response": self.fiber_speed_response, "mechanism_a": self.mechanism_a,
                "report_html": None if self.report is None else str(self.report)}

    def render_text(self) -> str:
        def f(v):
            return "   -  " if v is None else f"{v:6.3f}"

        lines = ["section 4.3 on the twin (std in g; thesis vs fogwind; target +-25 %)",
                 f"{'case':15s} {'thesis raw':>10s} {'raw':>7s} {'thesis avg':>10s} {'avg':>7s}"]
        for c in self.cases:
            lines.append(f"{c['name']:15s} {f(c['thesis_raw_std_g']):>10s} {f(c['raw_std_g']):>7s} "
                         f"{f(c['thesis_avg_std_g']):>10s} {f(c['avg_std_g']):>7s}")
        for c in self.checks + self.conclusions:
            lines.append(f"[{'ok' if c['holds'] else 'FAIL'}] {c['text']}")
        if self.report:
            lines.append(f"report: {self.report}")
        return "\n".join(lines)


def _analyse(rec, cal):
    from fogwind.analysis.analyze import AnalysisOptions, analyze
    from fogwind.analysis.records import ArrayRecord

    ar = ArrayRecord(rec.t_s, {"tension_g": rec.tension_g}, sample_rate_hz=cal.daq.sample_rate_hz,
                     source=f"twin:{rec.name}", set_point_g=rec.set_point_g, aux={"shaft_deg": rec.shaft_deg},
                     parameters={"jog_zone_deg": [cal.experiment.jog_start_deg,
                                                  cal.experiment.jog_start_deg + cal.experiment.jog_zone_deg]})
    return analyze(ar, AnalysisOptions.with_calibration_lines(block_s=cal.daq.block_s))


def reproduce_section43(out: Path, *, cal=None, write_report: bool = True) -> Section43Result:
    """Run every case, compare with the thesis, write ``out/report.html`` (and ``.json``)."""
    from rich.console import Console
    from rich.progress import Progress

    from fogwind.analysis.experiments43 import CASES, run_case
    from fogwind.analysis.sensors import load_calibration

    cal = cal or load_calibration()
    analyses = {}
    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("section 4.3 cases", total=len(CASES))
        for name in CASES:
            analyses[name] = (_analyse(run_case(name, cal), cal), name)
            bar.advance(task)
    rows, extra = [], []
    figs = {}
    for name, (a, _) in analyses.items():
        ch = a.channels[0]
        raw, avg = ch.raw["std_g"], ch.averaged["std_g"]
        figs[name] = (raw, avg)
        t_raw, t_avg = THESIS.get(name, (None, None))
        row = {"name": name, "thesis_raw_std_g": t_raw, "raw_std_g": raw, "thesis_avg_std_g": t_avg,
               "avg_std_g": avg, "raw_within_25pct": _within(raw, t_raw), "avg_within_25pct": _within(avg, t_avg),
               "peaks_hz": [p["freq_hz"] for p in (ch.hires or {}).get("peaks", [])],
               "excursions_raw": ch.excursions_raw["count"]}
        (rows if name in THESIS else extra).append(row)
    checks = []
    rest = analyses["noise_rest"][0].channels[0]
    for f0 in THESIS_LINES_HZ:
        found = [p["freq_hz"] for p in rest.hires["peaks"] if abs(p["freq_hz"] - f0) <= PEAK_TOLERANCE_HZ] if rest.hires else []
        checks.append({"text": f"noise at rest: a spectral peak at {f0} Hz within {PEAK_TOLERANCE_HZ} Hz "
                               f"(found {', '.join(f'{v:.3f}' for v in found) or 'none'})", "holds": bool(found)})
    jog = analyses["noise_jog"][0].channels[0]
    n_jogs = len(analyses["noise_jog"][0].channels[0].events)
    checks.append({"text": f"noise with jog: the jogs break the +-1 g lines ({jog.excursions_raw['count']} "
                           f"excursions, {n_jogs} bursts found)", "holds": jog.excursions_raw["count"] >= 2})
    spin = analyses["noise_spinning"][0].channels[0]
    checks.append({"text": "noise spinning: no excursion beyond +-1 g without the jog",
                   "holds": spin.excursions_raw["count"] == 0})
    from fogwind.analysis.fiber_response import fiber_speed_response

    from fogwind.analysis.mechanism_a import plausibility

    result = Section43Result(rows, checks, conclusions(figs), extra_cases=extra,
                             fiber_speed_response=fiber_speed_response(cal=cal),
                             mechanism_a=plausibility(cal) if cal.shaft_mode is not None else None)
    if write_report:
        result.report = _write_report(out, analyses, result, cal)
    return result


def _write_report(out: Path, analyses, result: Section43Result, cal) -> Path:
    import html

    from fogwind.analysis import figures as F
    from fogwind.cli_support import ensure_dir, to_json_text
    from fogwind.outputs import write_text

    out = ensure_dir(out)
    parts = ["<html><head><meta charset='utf-8'><title>fogwind: thesis section 4.3 on the twin</title>"
             "<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:2px 6px}.bad{color:#b00}</style></head><body>",
             "<h1>Thesis section 4.3 on the twin</h1>",
             "<p>Each experiment of the thesis (500 Hz for 10 s, 50 ms averages, 90 dps, slow zone 60 dps, 6 g) "
             "run on the twin with the calibration <code>src/fogwind/analysis/sensors.toml</code>. "
             "Thesis figures beside fogwind's; target within ±25 %.</p>",
             "<pre>" + html.escape(result.render_text()) + "</pre>"]
    parts.append("<h2>What the supply unit can follow</h2><p>Tension amplitude per fiber-speed amplitude "
                 "(a disturbance of the product fiber's speed), PID alone and with the ideal feedforward (the exact "
                 "fiber acceleration); coulomb friction off, no noise. <code>fogwind.analysis.fiber_response</code>.</p>"
                 "<table><tr><th>Hz</th><th>PID g per mm/s</th><th>ideal FF g per mm/s</th><th>FF / PID</th>"
                 "<th>fiber speed for 1 g, mm/s</th></tr>"
                 + "".join(f"<tr><td>{r['freq_hz']:g}</td><td>{r['pid_g_per_mmps']:.4f}</td><td>{r['ff_g_per_mmps']:.4f}"
                           f"</td><td>{r['ff_over_pid']:.2f}</td><td>{r['speed_for_1g_mmps']:.0f}</td></tr>"
                           for r in result.fiber_speed_response) + "</table>")
    if result.mechanism_a:
        parts.append("<h2>Mechanism A: what the stiff fiber path asks of the machine</h2><p>Constant speed, 90 dps; "
                     "line = 50-70 Hz content; <code>fogwind.analysis.mechanism_a</code>.</p><table>"
                     + "".join(f"<tr><td>{html.escape(k)}</td><td>{v:.4g}</td></tr>" for k, v in result.mechanism_a.items())
                     + "</table>")
    for name, (a, _) in analyses.items():
        ch = a.channels[0]
        t_raw, t_avg = THESIS.get(name, (None, None))
        parts.append(f"<h2>{html.escape(name)}</h2>")
        fig = F.two_panel(ch, a.set_point_g, 1.0, f"{name} (twin)", thesis={"raw": t_raw, "avg": t_avg})
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(fig)}'>")
        parts.append(f"<img src='data:image/png;base64,{F.to_png_base64(F.spectra(ch, name))}'>")
    parts.append("</body></html>")
    page = out / "report.html"
    write_text(page, "\n".join(parts))
    write_text(out / "report.json", to_json_text(result.to_json()))
    return page

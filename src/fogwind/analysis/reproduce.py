"""``fogwind reproduce section4.3``: the thesis's experiments (section 4.3) on the twin.

Each case (:mod:`fogwind.analysis.section43_cases`) runs on the one supply-unit model in its
machine profile, and its record is analysed like any record
(:func:`fogwind.analysis.analyze.analyze`): raw std at 500 Hz, std of the 50 ms averages,
spectral peaks, excursions and events. Every figure the thesis gives is run on the shipped
noise seed, the fit's seeds and the hold-out seeds and labelled input / fitted / predicted
(:mod:`fogwind.tension.validation`); a thesis conclusion counts as reproduced where it
holds on enough hold-out seeds. The report has the table and each case's plots.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from fogwind.analysis.averaging import block_means
from fogwind.analysis.section43_cases import BLOCK_S, CASES, DAQ_RATE_HZ, WIND_CASES, CaseRecord, run_case
from fogwind.tension.validation import ConclusionCheck, FigureCheck, load_fit_record, seed_sets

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
#: the thesis's conclusions: id -> (text, (case a, measure), (case b, measure)): a below b
CONCLUSIONS: dict[str, tuple[str, tuple[str, int], tuple[str, int]]] = {
    "ff_lowers_raw_constant": ("feedforward lowers the raw std at constant speed (thesis 1.24 vs 1.53 g)",
                               ("ff_constant", 0), ("pid_constant", 0)),
    "ff_raises_avg_constant": ("feedforward raises the averaged std at constant speed (thesis 0.45 vs 0.37 g)",
                               ("pid_constant", 1), ("ff_constant", 1)),
    "ff_beats_pid_raw_slowzone": ("in the slow zone feedforward beats PID on the raw std",
                                  ("ff_slowzone", 0), ("pid_slowzone", 0)),
    "ff_beats_pid_avg_slowzone": ("in the slow zone feedforward beats PID on the averaged std",
                                  ("ff_slowzone", 1), ("pid_slowzone", 1)),
    "slowzone_raises_pid_avg": ("the slow zone raises PID's averaged std (thesis 0.49 vs 0.37 g)",
                                ("pid_constant", 1), ("pid_slowzone", 1)),
}


def record_figures(rec: CaseRecord) -> tuple[float, float]:
    """(raw std, std of the 50 ms block means) of a case's load-cell record [g]."""
    m = int(round(BLOCK_S * DAQ_RATE_HZ))
    return float(rec.tension_g.std()), float(block_means(rec.tension_g, m).std())


def case_figures(seed_offset: int = 0, values: dict[str, float] | None = None,
                 cases=TABLE_CASES) -> dict[str, tuple[float, float]]:
    """(raw, avg) std [g] of each case for one noise realisation (``values``: model keys set)."""
    return {name: record_figures(run_case(name, seed_offset=seed_offset, values=values)) for name in cases}


def conclusions_hold(fig: dict[str, tuple[float, float]]) -> dict[str, bool]:
    """Whether each thesis conclusion (:data:`CONCLUSIONS`) holds on the figures ``fig`` (case -> (raw,
    avg) std [g])."""
    return {key: fig[a][i] < fig[b][j] for key, (_, (a, i), (b, j)) in CONCLUSIONS.items()}


@dataclass
class Section43Result:
    cases: list[dict]
    checks: list[dict]
    figures_checked: list[FigureCheck]
    conclusions: list[ConclusionCheck]
    report: Path | None = None
    extra_cases: list[dict] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """Every figure within tolerance on the shipped seed, every check holding, every conclusion
        reproduced."""
        figs = all(f.to_json()["within_tolerance"] is not False for f in self.figures_checked)
        return figs and all(c["holds"] for c in self.checks) and all(c.reproduced for c in self.conclusions)

    def to_json(self) -> dict:
        fit, hold = seed_sets(load_fit_record())
        return {"cases": self.cases, "extra_cases": self.extra_cases, "checks": self.checks,
                "figures": [f.to_json() for f in self.figures_checked],
                "conclusions": [c.to_json() for c in self.conclusions], "all_hold": self.ok,
                "fit_seeds": fit, "holdout_seeds": hold,
                "report_html": None if self.report is None else str(self.report)}

    def render_text(self) -> str:
        def f(v):
            return "   -  " if v is None else f"{v:6.3f}"

        lines = ["section 4.3 on the twin (std in g; thesis vs fogwind on the shipped seed; target +-25 %)",
                 f"{'case':15s} {'thesis raw':>10s} {'raw':>7s} {'thesis avg':>10s} {'avg':>7s}"]
        for c in self.cases:
            lines.append(f"{c['name']:15s} {f(c['thesis_raw_std_g']):>10s} {f(c['raw_std_g']):>7s} "
                         f"{f(c['thesis_avg_std_g']):>10s} {f(c['avg_std_g']):>7s}")
        for fc in self.figures_checked:
            j = fc.to_json()
            lines.append(f"{fc.id}: thesis {fc.thesis:g}, hold-out mean {j['holdout_mean']:.3f} "
                         f"({j['holdout_within_tolerance']}/{j['holdout_n']} seeds within 25 %; {fc.kind})")
        for c in self.checks:
            lines.append(f"[{'ok' if c['holds'] else 'FAIL'}] {c['text']}")
        for c in self.conclusions:
            j = c.to_json()
            lines.append(f"{'reproduced' if c.reproduced else 'NOT reproduced'} ({j['holds_holdout_seeds']}/"
                         f"{j['holdout_n']} hold-out seeds, {c.kind}): {c.text}")
        if self.report:
            lines.append(f"report: {self.report}")
        return "\n".join(lines)


def _analyse(rec: CaseRecord):
    from fogwind.analysis.analyze import AnalysisOptions, analyze
    from fogwind.analysis.records import ArrayRecord

    ar = ArrayRecord(rec.t_s, {"tension_g": rec.tension_g}, sample_rate_hz=DAQ_RATE_HZ,
                     source=f"twin:{rec.name}", set_point_g=rec.set_point_g, aux={"shaft_deg": rec.shaft_deg},
                     parameters={"jog_zone_deg": list(rec.jog_zone_deg)})
    return analyze(ar, AnalysisOptions.with_calibration_lines(block_s=BLOCK_S))


def _seed_rows(seeds, advance) -> list[dict[str, tuple[float, float]]]:
    rows = []
    for s in seeds:
        rows.append(case_figures(s, cases=tuple(c for c in TABLE_CASES if c in WIND_CASES or THESIS[c][0])))
        advance()
    return rows


def reproduce_section43(out: Path, *, write_report: bool = True) -> Section43Result:
    """Run every case on every seed, compare with the thesis, write ``out/report.html`` (and ``.json``)."""
    from rich.console import Console
    from rich.progress import Progress

    rec_fit = load_fit_record()
    fit, hold = seed_sets(rec_fit)
    analyses = {}
    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("section 4.3 cases x noise seeds", total=len(CASES) + len(fit) + len(hold))
        for name in CASES:
            analyses[name] = _analyse(run_case(name))
            bar.advance(task)
        fit_rows = _seed_rows(fit, lambda: bar.advance(task))
        hold_rows = _seed_rows(hold, lambda: bar.advance(task))
    rows, extra = [], []
    shipped = {}
    for name, a in analyses.items():
        ch = a.channels[0]
        raw, avg = ch.raw["std_g"], ch.averaged["std_g"]
        shipped[name] = (raw, avg)
        t_raw, t_avg = THESIS.get(name, (None, None))
        row = {"name": name, "thesis_raw_std_g": t_raw, "raw_std_g": raw, "thesis_avg_std_g": t_avg,
               "avg_std_g": avg, "peaks_hz": [p["freq_hz"] for p in (ch.hires or {}).get("peaks", [])],
               "excursions_raw": ch.excursions_raw["count"]}
        (rows if name in THESIS else extra).append(row)
    figs = []
    for name, targets in THESIS.items():
        for i, (measure, target) in enumerate(zip(("raw", "avg"), targets)):
            if target is None:
                continue
            fid = f"section4.3.{name}.{measure}"
            figs.append(FigureCheck(fid, target, shipped[name][i], [r[name][i] for r in fit_rows],
                                    [r[name][i] for r in hold_rows], rec_fit.kind(fid)))
    checks = []
    rest = analyses["noise_rest"].channels[0]
    for f0 in THESIS_LINES_HZ:
        found = [p["freq_hz"] for p in rest.hires["peaks"] if abs(p["freq_hz"] - f0) <= PEAK_TOLERANCE_HZ] if rest.hires else []
        checks.append({"id": "section4.3.lines", "kind": rec_fit.kind("section4.3.lines"),
                       "text": f"noise at rest: a spectral peak at {f0} Hz within {PEAK_TOLERANCE_HZ} Hz "
                               f"(found {', '.join(f'{v:.3f}' for v in found) or 'none'})", "holds": bool(found)})
    jog = analyses["noise_jog"].channels[0]
    checks.append({"id": "section4.3.jog_breaks_1g", "kind": rec_fit.kind("section4.3.jog_breaks_1g"),
                   "text": f"noise with jog: the jogs break the +-1 g lines ({jog.excursions_raw['count']} "
                           f"excursions, {len(jog.events)} bursts found)", "holds": jog.excursions_raw["count"] >= 2})
    spin = analyses["noise_spinning"].channels[0]
    checks.append({"id": "section4.3.jog_breaks_1g", "kind": rec_fit.kind("section4.3.jog_breaks_1g"),
                   "text": "noise spinning: no excursion beyond +-1 g without the jog",
                   "holds": spin.excursions_raw["count"] == 0})
    concl = []
    held = conclusions_hold(shipped)
    fit_held = [conclusions_hold(r) for r in fit_rows]
    hold_held = [conclusions_hold(r) for r in hold_rows]
    for key, (text, _, _) in CONCLUSIONS.items():
        cid = f"section4.3.conclusion.{key}"
        concl.append(ConclusionCheck(cid, text, rec_fit.kind(cid), held[key], [h[key] for h in fit_held],
                                     [h[key] for h in hold_held], rec_fit.holdout_needed))
    result = Section43Result(rows, checks, figs, concl, extra_cases=extra)
    if write_report:
        result.report = _write_report(out, analyses, result)
    return result


def _write_report(out: Path, analyses, result: Section43Result) -> Path:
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
             "run on the twin: the supply-unit model <code>tension/models/thesis.toml</code> in its machine "
             "profile, the same model and gains as the chapter-4 reproduction and <code>fogwind wind</code>. "
             "Thesis figures beside fogwind's; target within ±25 %.</p>",
             "<pre>" + html.escape(result.render_text()) + "</pre>"]
    for name, a in analyses.items():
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


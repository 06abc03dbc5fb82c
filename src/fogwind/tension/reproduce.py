"""``fogwind reproduce chapter4``: the thesis's tension simulations (4.1.3, 4.2.3) on fogwind.

Runs the six shipped chapter-4 scenarios (conditions ``tension/conditions/chapter4.toml``:
the one supply-unit model ``tension/models/thesis.toml`` in its idealized profile, none of
the machine's measured disturbances) and compares each tension std with the thesis's
figure and the thesis's orderings. Every figure is run on the shipped noise seed, on the
fit's seeds and on the hold-out seeds, and labelled input / fitted / predicted from the
model's fit record (:mod:`fogwind.tension.validation`); ``report.md`` gets the table and
the figures.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fogwind.cli_support import ensure_dir, to_json_text
from fogwind.outputs import save_figure, write_text
from fogwind.tension.validation import ConclusionCheck, FigureCheck, load_fit_record, seed_sets

# name -> (thesis std [g] or None, thesis figure)
THESIS_CASES: dict[str, tuple[float | None, str]] = {
    "constant": (0.14, "Fig. 4.4"),
    "constant_noise": (0.19, "Fig. 4.6"),
    "slowzone_friction": (0.46, "Figs 4.7, 4.9"),
    "slowzone_friction_noise": (0.32, "Figs 4.8, 4.10"),
    "slowzone_feedforward": (0.24, "Fig. 4.15"),
    "constant_feedforward": (None, "Fig. 4.13 vs 4.14 (\"slight improvement\")"),
}
# what the thesis says about each case (sections 4.1.3, 4.2.3), shown beside our figure
THESIS_NOTES: dict[str, str] = {
    "constant": "Only fluctuation at the start: the supply spool cannot accelerate in time, fiber "
                "pulls up on the dancer and the tension rises slightly; std 0.14 g.",
    "constant_noise": "Noise in the tension feedback makes the dancer position fluctuate and with it "
                      "the tension; std rises from 0.14 to 0.19 g.",
    "slowzone_friction": "Coulomb friction holds the dancer until the applied force exceeds it; slower "
                         "response, std 0.46 g. Friction appears as square waves while the dancer "
                         "moves (Fig. 4.9).",
    "slowzone_friction_noise": "Adding noise improves the response (dither): std falls from 0.46 to "
                               "0.32 g; the friction square waves fluctuate faster (Fig. 4.10).",
    "slowzone_feedforward": "Feedforward of the product-spool acceleration reduces the slow-zone "
                            "std from 0.32 g (PID) to 0.24 g; not dramatic, friction and noise remain.",
    "constant_feedforward": "At constant speed feedforward gives only a slight improvement over PID "
                            "(Fig. 4.13 vs 4.14): the accelerations are infrequent.",
}
TOLERANCE = 0.25
#: the thesis's orderings: id -> (text, (a, b)): the std of case a below that of case b
#: (``feedforward_no_worse_constant``: a <= b)
ORDERINGS: dict[str, tuple[str, tuple[str, str]]] = {
    "noise_raises_std": ("without friction, noise raises the std (Fig. 4.4 vs 4.6)", ("constant", "constant_noise")),
    "noise_dithers_friction": ("with friction, noise lowers the std: dither (Fig. 4.7 vs 4.8)",
                               ("slowzone_friction_noise", "slowzone_friction")),
    "feedforward_beats_pid_slowzone": ("in the slow zone feedforward beats PID (Fig. 4.8 vs 4.15)",
                                       ("slowzone_feedforward", "slowzone_friction_noise")),
    "feedforward_no_worse_constant": ("at constant speed feedforward is no worse than PID (Fig. 4.13 vs 4.14)",
                                      ("constant_feedforward", "constant_noise")),
}


def orderings(std: dict[str, float]) -> dict[str, bool]:
    """The thesis's qualitative findings, as checks on the case stds."""
    out = {}
    for key, (_, (a, b)) in ORDERINGS.items():
        out[key] = std[a] <= std[b] if key == "feedforward_no_worse_constant" else std[a] < std[b]
    return out


@dataclass
class Chapter4Result:
    """Case table and orderings of the chapter-4 reproduction, with their seed statistics."""

    cases: list[dict[str, Any]]
    figures_checked: list[FigureCheck]
    conclusions: list[ConclusionCheck]
    report: Path
    figures: list[Path] = field(default_factory=list)

    @property
    def orderings(self) -> dict[str, bool]:
        """Each chapter-4 ordering -> whether it holds on the shipped seed."""
        return {c.id.removeprefix("chapter4.ordering."): c.shipped for c in self.conclusions}

    def to_json(self) -> dict[str, Any]:
        rec = load_fit_record()
        fit, hold = seed_sets(rec)
        return {
            "cases": self.cases,
            "orderings": self.orderings,
            "all_within_tolerance": all(c["within_tolerance"] is not False for c in self.cases),
            "tolerance": TOLERANCE,
            "figures": [f.to_json() for f in self.figures_checked],
            "conclusions": [c.to_json() for c in self.conclusions],
            "all_reproduced": all(c.reproduced for c in self.conclusions),
            "fit_seeds": fit, "holdout_seeds": hold,
            "report": str(self.report),
        }

    def render_text(self) -> str:
        lines = ["chapter 4 tension simulations (thesis vs fogwind, std of tension over 10 s)",
                 f"{'case':<26}{'thesis [g]':>11}{'fogwind [g]':>13}{'hold-out mean':>15}  kind"]
        for c, f in zip(self.cases, self.figures_checked):
            th = "-" if c["thesis_std_g"] is None else f"{c['thesis_std_g']:.2f}"
            lines.append(f"{c['name']:<26}{th:>11}{c['std_g']:>13.3f}{f.to_json()['holdout_mean']:>15.3f}  {f.kind}")
        for c in self.conclusions:
            j = c.to_json()
            lines.append(f"{'reproduced' if c.reproduced else 'NOT reproduced'} ({j['holds_holdout_seeds']}/"
                         f"{j['holdout_n']} hold-out seeds, {c.kind}): {c.text}")
        lines.append(f"report: {self.report}")
        return "\n".join(lines)


def run_cases(seed_offset: int = 0) -> dict[str, Any]:
    """Simulate the six cases with noise realisation ``seed_offset``; name -> SimulationResult."""
    from fogwind.tension.simulate import load_scenario, run_scenario

    return {name: run_scenario(load_scenario(name), seed_offset=seed_offset) for name in THESIS_CASES}


def case_stds(seed_offset: int = 0) -> dict[str, float]:
    """The six cases' std [g] for one noise realisation."""
    return {name: r.metrics["std_g"] for name, r in run_cases(seed_offset).items()}


def seed_table(seeds: list[int], progress=None) -> list[dict[str, float]]:
    """:func:`case_stds` for each seed (``progress()`` called after each)."""
    rows = []
    for s in seeds:
        rows.append(case_stds(s))
        if progress is not None:
            progress()
    return rows


def checks(shipped: dict[str, float], fit_rows: list[dict[str, float]],
           hold_rows: list[dict[str, float]]) -> tuple[list[FigureCheck], list[ConclusionCheck]]:
    """Figure and conclusion checks from the per-seed case stds."""
    rec = load_fit_record()
    figs = [FigureCheck(f"chapter4.{name}", thesis, shipped[name], [r[name] for r in fit_rows],
                        [r[name] for r in hold_rows], rec.kind(f"chapter4.{name}"))
            for name, (thesis, _) in THESIS_CASES.items()]
    concl = []
    for key, (text, _) in ORDERINGS.items():
        cid = f"chapter4.ordering.{key}"
        concl.append(ConclusionCheck(cid, text, rec.kind(cid), orderings(shipped)[key],
                                     [orderings(r)[key] for r in fit_rows], [orderings(r)[key] for r in hold_rows],
                                     rec.holdout_needed))
    return figs, concl


def _comparison_plot(cases: list[dict[str, Any]], path: Path) -> None:
    from fogwind.cli_support import use_agg

    use_agg()
    import matplotlib.pyplot as plt
    import numpy as np

    names = [c["name"] for c in cases]
    th = [c["thesis_std_g"] if c["thesis_std_g"] is not None else np.nan for c in cases]
    fw = [c["std_g"] for c in cases]
    x = np.arange(len(names))
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.bar(x - 0.2, th, 0.4, label="thesis (Simulink)")
    ax.bar(x + 0.2, fw, 0.4, label="fogwind")
    ax.set_xticks(x, names, rotation=25, ha="right")
    ax.set_ylabel("tension std [g]")
    ax.legend()
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)


def reproduce_chapter4(out: Path) -> Chapter4Result:
    """Run the chapter-4 cases on every seed, write ``out/report.md`` + figures, return the table."""
    from rich.progress import Progress

    from fogwind.tension.simulate import plot_result

    out = ensure_dir(out)
    fit, hold = seed_sets(load_fit_record())
    with Progress(transient=True) as bar:
        task = bar.add_task("chapter 4 cases x noise seeds", total=1 + len(fit) + len(hold))
        results = run_cases()
        bar.advance(task)
        fit_rows = seed_table(fit, lambda: bar.advance(task))
        hold_rows = seed_table(hold, lambda: bar.advance(task))
    cases = []
    shipped = {}
    figures: list[Path] = []
    for name, (thesis, fig) in THESIS_CASES.items():
        res = results[name]
        s = res.metrics["std_g"]
        shipped[name] = s
        within = None if thesis is None else abs(s - thesis) <= TOLERANCE * thesis
        cases.append({"name": name, "thesis_std_g": thesis, "std_g": round(s, 4), "thesis_figure": fig,
                      "within_tolerance": within, "peak_deviation_g": round(res.metrics["peak_deviation_g"], 4),
                      "settling_time_s": round(res.metrics["settling_time_s"], 3)})
        figures += plot_result(res, out, title=f"{name} (thesis {fig})")
    figs, concl = checks(shipped, fit_rows, hold_rows)
    comparison = out / "std_thesis_vs_fogwind.png"
    _comparison_plot(cases, comparison)
    figures.insert(0, comparison)
    report = out / "report.md"
    result = Chapter4Result(cases, figs, concl, report, figures)
    write_text(report, _markdown(result))
    write_text(out / "cases.json", to_json_text(result.to_json()) + "\n")
    return result


def _markdown(res: Chapter4Result) -> str:
    rec = load_fit_record()
    lines = [
        "# Thesis chapter 4 tension simulations, reproduced by fogwind",
        "",
        "Thesis: sections 4.1.3 and 4.2.3 (Simulink model of the active-dancer supply unit).",
        "fogwind: the supply-unit model `tension/models/thesis.toml` in its idealized profile (none of the",
        "machine's measured disturbances), the same model and gains the machine twin winds with, stepped by",
        "the compiled kernel at 1 kHz. Std: whole 10 s record of the true load-cell tension at 500 Hz,",
        f"start-up transient included. Hold-out: noise seeds {rec.holdout_seeds[0]}-{rec.holdout_seeds[1]}, never fitted.",
        "",
        "| case | thesis figure | thesis std [g] | fogwind std [g] | hold-out mean [g] | kind | peak dev. [g] |",
        "|---|---|---|---|---|---|---|",
    ]
    for c, f in zip(res.cases, res.figures_checked):
        th = "-" if c["thesis_std_g"] is None else f"{c['thesis_std_g']:.2f}"
        lines.append(f"| {c['name']} | {c['thesis_figure']} | {th} | {c['std_g']:.3f} | "
                     f"{f.to_json()['holdout_mean']:.3f} | {f.kind} | {c['peak_deviation_g']:.3f} |")
    lines += ["", "## Orderings the thesis reports", ""]
    for c in res.conclusions:
        j = c.to_json()
        lines.append(f"- {c.text}: {'reproduced' if c.reproduced else '**not reproduced**'} "
                     f"({j['holds_holdout_seeds']} of {j['holdout_n']} hold-out seeds; {c.kind})")
    lines += ["", "## Cases: the thesis's description beside fogwind's figures", "",
              f"![std comparison]({res.figures[0].name})", ""]
    for c in res.cases:
        lines += [f"### {c['name']} ({c['thesis_figure']})", "",
                  f"Thesis: {THESIS_NOTES[c['name']]}", "",
                  f"fogwind: std {c['std_g']:.3f} g, peak deviation {c['peak_deviation_g']:.3f} g.", ""]
        for f in res.figures[1:]:
            if f.stem in (f"{c['name']}_tension", f"{c['name']}_friction"):
                lines += [f"![{f.stem}]({f.name})", ""]
    return "\n".join(lines) + "\n"

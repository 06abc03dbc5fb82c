"""``fogwind reproduce chapter4``: the thesis's tension simulations (4.1.3, 4.2.3) on fogwind.

Runs the six shipped chapter-4 scenarios with the one calibration
``tension/calibration/chapter4.toml`` (one set of gains, one set of the parameters the
thesis does not give), compares each tension std with the thesis's figure, checks the
thesis's orderings, repeats the noisy cases over several noise seeds (how much of the
agreement is luck), and writes ``report.md`` with the figures into the report folder.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from fogwind.cli_support import ensure_dir, to_json_text
from fogwind.outputs import save_figure, write_text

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
ROBUSTNESS_SEEDS = (1, 2, 3, 4, 5)


def orderings(std: dict[str, float]) -> dict[str, bool]:
    """The thesis's qualitative findings, as checks on the case stds."""
    return {
        "noise_raises_std_without_friction": std["constant_noise"] > std["constant"],
        "noise_lowers_std_with_friction_dither": std["slowzone_friction_noise"] < std["slowzone_friction"],
        "feedforward_beats_pid_in_slow_zone": std["slowzone_feedforward"] < std["slowzone_friction_noise"],
        "feedforward_no_worse_at_constant_speed": std["constant_feedforward"] <= std["constant_noise"],
    }


@dataclass
class Chapter4Result:
    """Case table, orderings and robustness of the chapter-4 reproduction."""

    cases: list[dict[str, Any]]
    orderings: dict[str, bool]
    robustness: dict[str, list[float]]
    report: Path
    figures: list[Path] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return {
            "cases": self.cases,
            "orderings": self.orderings,
            "all_within_tolerance": all(c["within_tolerance"] is not False for c in self.cases),
            "tolerance": TOLERANCE,
            "robustness_std_g_by_seed": {"seeds": list(ROBUSTNESS_SEEDS), **self.robustness},
            "orderings_hold_for_all_seeds": self.orderings_all_seeds(),
            "report": str(self.report),
        }

    def orderings_all_seeds(self) -> bool:
        """True when the four orderings hold for every robustness seed."""
        for i in range(len(ROBUSTNESS_SEEDS)):
            if not all(orderings({name: vals[i] for name, vals in self.robustness.items()}).values()):
                return False
        return True

    def render_text(self) -> str:
        lines = ["chapter 4 tension simulations (thesis vs fogwind, std of tension over 10 s)",
                 f"{'case':<26}{'thesis [g]':>11}{'fogwind [g]':>13}  within 25 %"]
        for c in self.cases:
            th = "-" if c["thesis_std_g"] is None else f"{c['thesis_std_g']:.2f}"
            ok = "-" if c["within_tolerance"] is None else ("yes" if c["within_tolerance"] else "NO")
            lines.append(f"{c['name']:<26}{th:>11}{c['std_g']:>13.3f}  {ok}")
        for name, ok in self.orderings.items():
            lines.append(f"{'holds' if ok else 'FAILS'}: {name}")
        lines.append(f"orderings hold for noise seeds {list(ROBUSTNESS_SEEDS)}: {'yes' if self.orderings_all_seeds() else 'NO'}")
        lines.append(f"report: {self.report}")
        return "\n".join(lines)


def run_cases(seed: int | None = None) -> dict[str, Any]:
    """Simulate the six cases (optionally with another noise seed); name -> SimulationResult."""
    from fogwind.tension.simulate import load_scenario, run_scenario

    results = {}
    for name in THESIS_CASES:
        sc = load_scenario(name)
        if seed is not None:
            sc = sc.model_copy(update={"noise": sc.noise.model_copy(update={"seed": seed})})
        results[name] = run_scenario(sc)
    return results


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
    """Run the chapter-4 cases, write ``out/report.md`` + figures, return the table."""
    from rich.progress import Progress

    from fogwind.tension.simulate import calibration_path, plot_result

    out = ensure_dir(out)
    with Progress(transient=True) as bar:
        task = bar.add_task("chapter 4 cases", total=1 + len(ROBUSTNESS_SEEDS))
        results = run_cases()
        bar.advance(task)
        robustness: dict[str, list[float]] = {name: [] for name in THESIS_CASES}
        for seed in ROBUSTNESS_SEEDS:
            for name, res in run_cases(seed).items():
                robustness[name].append(round(res.metrics["std_g"], 4))
            bar.advance(task)
    cases = []
    std = {}
    figures: list[Path] = []
    for name, (thesis, fig) in THESIS_CASES.items():
        res = results[name]
        s = res.metrics["std_g"]
        std[name] = s
        within = None if thesis is None else abs(s - thesis) <= TOLERANCE * thesis
        cases.append({"name": name, "thesis_std_g": thesis, "std_g": round(s, 4), "thesis_figure": fig,
                      "within_tolerance": within, "peak_deviation_g": round(res.metrics["peak_deviation_g"], 4),
                      "settling_time_s": round(res.metrics["settling_time_s"], 3)})
        figures += plot_result(res, out, title=f"{name} (thesis {fig})")
    order = orderings(std)
    comparison = out / "std_thesis_vs_fogwind.png"
    _comparison_plot(cases, comparison)
    figures.insert(0, comparison)
    report = out / "report.md"
    result = Chapter4Result(cases, order, robustness, report, figures)
    write_text(report, _markdown(result, calibration_path("chapter4")))
    write_text(out / "cases.json", to_json_text(result.to_json()) + "\n")
    return result


def _markdown(res: Chapter4Result, calibration: Path) -> str:
    lines = [
        "# Thesis chapter 4 tension simulations, reproduced by fogwind",
        "",
        "Thesis: sections 4.1.3 and 4.2.3 (Simulink model of the active-dancer supply unit).",
        "fogwind: the 5th-order plant of `fogwind.tension.plant` (+ dancer position), both PID loops,",
        "feedforward, load-cell noise and 16-bit quantization, stepped by the compiled kernel at 1 kHz.",
        f"One calibration for every case: `{calibration.name}` (shipped in `fogwind/tension/calibration/`).",
        "Std: whole 10 s record of the plant's load-cell tension at 500 Hz, start-up transient included.",
        "",
        "| case | thesis figure | thesis std [g] | fogwind std [g] | within +-25 % | peak dev. [g] | settling [s] |",
        "|---|---|---|---|---|---|---|",
    ]
    for c in res.cases:
        th = "-" if c["thesis_std_g"] is None else f"{c['thesis_std_g']:.2f}"
        ok = "-" if c["within_tolerance"] is None else ("yes" if c["within_tolerance"] else "**no**")
        lines.append(f"| {c['name']} | {c['thesis_figure']} | {th} | {c['std_g']:.3f} | {ok} | "
                     f"{c['peak_deviation_g']:.3f} | {c['settling_time_s']:.2f} |")
    lines += ["", "## Orderings the thesis reports", ""]
    for name, ok in res.orderings.items():
        lines.append(f"- {name.replace('_', ' ')}: {'holds' if ok else '**fails**'}")
    lines += ["", f"## Robustness: std [g] with noise seeds {list(ROBUSTNESS_SEEDS)}", "",
              "| case | " + " | ".join(f"seed {s}" for s in ROBUSTNESS_SEEDS) + " |",
              "|---|" + "---|" * len(ROBUSTNESS_SEEDS)]
    for name, vals in res.robustness.items():
        lines.append(f"| {name} | " + " | ".join(f"{v:.3f}" for v in vals) + " |")
    lines += ["", f"The four orderings hold for every seed: {'yes' if res.orderings_all_seeds() else '**no**'}."]
    lines += ["", "## Known difference", "",
              "The thesis reports that with noise the dancer command (Fig. 4.10) is smoother than "
              "without it. In fogwind the dither acts through loop 2's filtered derivative, which "
              "passes the load-cell noise to the dancer command, so the command is noisier with "
              "noise while the friction force switches at high frequency as in Fig. 4.10.", ""]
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

"""One tension scenario run to its report folder (``fogwind tension simulate SCENARIO``).

:func:`simulate_to_folder` loads a shipped or user scenario
(:func:`fogwind.tension.simulate.load_scenario`), runs it
(:func:`~fogwind.tension.simulate.run_scenario`), and writes its figures
(:func:`~fogwind.tension.simulate.plot_result`) and ``metrics.json`` (the ``--json``
payload: the result's metrics in g and s, and the figure paths) to the folder.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class ScenarioRun:
    """A scenario run and reported: the scenario, its result, the folder and ``metrics.json``'s payload."""

    scenario: object
    result: object
    folder: Path
    payload: dict


def simulate_to_folder(scenario: str | Path, out: Path | None = None) -> ScenarioRun:
    """Run ``scenario`` (shipped name or TOML path) and write its report to ``out``
    (default ``reports/simulate/NAME``; a folder that cannot be written is refused before the run)."""
    from fogwind.cli_support import to_json_text
    from fogwind.outputs import folder_target, write_text
    from fogwind.tension.simulate import load_scenario, plot_result, run_scenario

    sc = load_scenario(scenario)
    folder = folder_target(out or Path("reports") / "simulate" / sc.name)
    res = run_scenario(sc)
    files = plot_result(res, folder)
    payload = res.to_json()
    payload["figures"] = [str(f) for f in files]
    write_text(folder / "metrics.json", to_json_text(payload) + "\n")
    return ScenarioRun(sc, res, folder, payload)

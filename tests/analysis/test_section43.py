"""The section-4.3 table as a test: the thesis's experiments on the twin."""

from __future__ import annotations

import math

import pytest

from fogwind.analysis.reproduce import THESIS, TOLERANCE


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    from fogwind.analysis.reproduce import reproduce_section43

    out = tmp_path_factory.mktemp("sec43")
    return reproduce_section43(out)


def test_json_table_names_and_keys(table):
    d = table.to_json()
    assert [c["name"] for c in d["cases"]] == ["noise_rest", "noise_spinning", "pid_constant", "pid_slowzone",
                                              "ff_constant", "ff_slowzone"]
    for c in d["cases"]:
        assert {"name", "thesis_raw_std_g", "raw_std_g", "thesis_avg_std_g", "avg_std_g"} <= set(c)
        assert (c["thesis_raw_std_g"], c["thesis_avg_std_g"]) == THESIS[c["name"]]
    assert table.report.is_file() and table.report.read_text().count("data:image/png") == 14


FIGURES = [(name, i) for name, vals in THESIS.items() for i, v in enumerate(vals) if v is not None]


@pytest.mark.parametrize("name,which", FIGURES, ids=[f"{n}-{'raw' if i == 0 else 'avg'}" for n, i in FIGURES])
def test_thesis_figure_within_25_percent(table, name, which):
    row = next(c for c in table.cases if c["name"] == name)
    ours = row["raw_std_g"] if which == 0 else row["avg_std_g"]
    thesis = THESIS[name][which]
    assert abs(ours / thesis - 1) <= TOLERANCE, (name, ours, thesis)


def test_lines_jogs_and_quiet_spinning(table):
    for check in table.checks:
        assert check["holds"], check["text"]


WINDING_MMPS = 1e3 * math.radians(90.0) * 0.0127  # 19.9 mm/s at 90 dps on the 1 in mandrel


def test_only_a_stiff_fiber_path_lets_the_feedforward_reach_the_shaft_vibration():
    """Why the calibration has mechanism A's stiff fiber path. With the thesis's soft
    springs (12.57 N/m, a bending-stiffness lump) 1 g at the main-shaft resonance would
    need the product fiber to swing at more than 10x the winding speed, and even the ideal
    feedforward (the exact fiber acceleration) leaves all of it; with the calibration's
    tight-fiber stiffness a few mm/s make 1 g and the ideal feedforward removes most."""
    from fogwind.analysis.fiber_response import fiber_speed_response
    from fogwind.analysis.sensors import load_calibration

    (soft,) = fiber_speed_response((59.62,), fiber_stiffness_Npm=12.57)
    (stiff,) = fiber_speed_response((59.62,))
    assert load_calibration().fiber_path.stiffness_Npm > 1000.0
    assert soft["speed_for_1g_mmps"] > 10 * WINDING_MMPS
    assert soft["ff_over_pid"] > 0.9
    assert stiff["speed_for_1g_mmps"] < soft["speed_for_1g_mmps"] / 10
    assert stiff["ff_over_pid"] < 0.5


# A conclusion counts as reproduced only if it holds (by the reproduce margin) for at
# least 4 of 5 noise seeds, not by one seed's luck.
@pytest.fixture(scope="module")
def seeded_conclusions():
    from fogwind.analysis.calibrate43 import figures
    from fogwind.analysis.reproduce import conclusions
    from fogwind.analysis.sensors import load_calibration

    cal = load_calibration()
    return [conclusions(figures(cal, seeds=(s,))) for s in range(5)]


@pytest.mark.parametrize("index", range(5))
def test_thesis_conclusion_holds_for_most_seeds(seeded_conclusions, index):
    held = sum(run[index]["holds"] for run in seeded_conclusions)
    assert held >= 4, seeded_conclusions[0][index]["text"]


def test_cli_json(cli, tmp_path):
    res = cli("reproduce", "section4.3", "--out", tmp_path / "r", "--json")
    assert res.code == 0, res.err
    assert len(res.json()["cases"]) == 6

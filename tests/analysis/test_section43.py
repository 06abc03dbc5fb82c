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


# A conclusion counts as reproduced only if it holds (by the reproduce margin) for at
# least 4 of 5 noise seeds, not by one seed's luck. Those the twin does not reproduce
# (see the README) are strict xfails, so a recalibration that makes one hold turns its
# xfail into a failure and this list must be updated.
KNOWN_NOT_REPRODUCED = {
    0: "the raw std is >20 Hz content the supply unit cannot follow (test_supply_unit_cannot_follow_the_shaft_"
       "vibration): no feedforward through the supply spool lowers it",
    2: "same: the slow zone changes the averaged std, not the >20 Hz content that dominates the raw std",
}


def test_supply_unit_cannot_follow_the_shaft_vibration():
    """Why conclusions 0 and 2 stay xfails. A fiber-speed (F_p) disturbance at the
    main-shaft resonance is not what makes the 1.5 g of raw tension: with the thesis's
    fiber stiffness (12.57 N/m) it would need the product fiber to move back and forth
    at more than 10x the winding speed; and even the ideal feedforward (the exact fiber
    acceleration, more than the theta command can carry) does not reduce it there. Only
    near the pulley mode (about 16 Hz) can the supply side follow, in part."""
    from fogwind.analysis.fiber_response import fiber_speed_response

    rows = {r["freq_hz"]: r for r in fiber_speed_response((16.0, 59.62))}
    winding_mmps = 1e3 * math.radians(90.0) * 0.0127  # 19.9 mm/s at 90 dps on the 1 in mandrel
    shaft = rows[59.62]
    assert shaft["speed_for_1g_mmps"] > 10 * winding_mmps
    assert shaft["ff_over_pid"] > 0.9  # the feedforward does not cancel it
    assert rows[16.0]["ff_over_pid"] < 0.85  # but near the pulley mode it does, in part


def test_a_stiff_fiber_path_would_let_the_feedforward_reach_the_shaft_vibration():
    """The what-if of the README: with a tight fiber's stiffness instead of the thesis's
    bending-stiffness lump, a small shaft motion makes grams and the supply side follows."""
    from fogwind.analysis.fiber_response import fiber_speed_response

    (soft,) = fiber_speed_response((59.62,))
    (stiff,) = fiber_speed_response((59.62,), fiber_stiffness_Npm=2000.0)
    assert stiff["speed_for_1g_mmps"] < soft["speed_for_1g_mmps"] / 10
    assert stiff["ff_over_pid"] < 0.5


@pytest.fixture(scope="module")
def seeded_conclusions():
    from fogwind.analysis.calibrate43 import figures
    from fogwind.analysis.reproduce import conclusions
    from fogwind.analysis.sensors import load_calibration

    cal = load_calibration()
    return [conclusions(figures(cal, seeds=(s,))) for s in range(5)]


@pytest.mark.parametrize("index", range(5))
def test_thesis_conclusion_holds_for_most_seeds(seeded_conclusions, index, request):
    if index in KNOWN_NOT_REPRODUCED:
        request.applymarker(pytest.mark.xfail(strict=True, reason=KNOWN_NOT_REPRODUCED[index]))
    held = sum(run[index]["holds"] for run in seeded_conclusions)
    assert held >= 4, seeded_conclusions[0][index]["text"]


def test_cli_json(cli, tmp_path):
    res = cli("reproduce", "section4.3", "--out", tmp_path / "r", "--json")
    assert res.code == 0, res.err
    assert len(res.json()["cases"]) == 6

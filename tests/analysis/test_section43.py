"""The section-4.3 table as a test: the thesis's experiments on the twin."""

from __future__ import annotations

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
    0: "feedforward cannot lower the >20 Hz shaft vibration that dominates the raw std",
    2: "same: the raw std is the vibration, which no spool motion changes",
    3: "the unbalance sinusoid the feedforward injects outweighs what it removes at the slow zone",
}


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

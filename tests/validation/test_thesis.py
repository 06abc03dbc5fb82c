"""The thesis reproductions on the one model: what they claim, and the page that reports them.

What is asserted is what must hold by construction: every figure and conclusion is
classified; the fitted parameters are fewer than the fitted targets; inputs agree with
the thesis. The model is judged by its calibration's held-out conditions
(tests/validation/test_validation_page.py, docs/validation/thesis.md), not by reseeded
noise here.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from fogwind.tension.validation import load_fit_record

ROOT = Path(__file__).resolve().parents[2]
#: both reproductions on every seed (about 15 s): run by `make studies`, and by `make test` too
pytestmark = pytest.mark.slow


def _all(ch4, s43):
    c, s = ch4.to_json(), s43.to_json()
    return c["figures"] + s["figures"], c["conclusions"] + s["conclusions"]


def test_every_figure_and_conclusion_is_classified_and_counted(chapter4, section43):
    figures, conclusions = _all(chapter4, section43)
    rec = load_fit_record()
    ids = {f["id"] for f in figures} | {c["id"] for c in conclusions}
    ids |= {c["id"] for c in section43.checks}
    assert ids == set(rec.figures), "the fit record and the reproductions name different figures"
    fitted_targets = sum(f["kind"] == "fitted" for f in figures) + sum(c["kind"] == "fitted" for c in conclusions)
    assert len(rec.parameters) < fitted_targets
    assert all(f["holdout_n"] == 20 for f in figures)


def test_inputs_agree_by_construction(chapter4, section43):
    figures, _ = _all(chapter4, section43)
    for f in figures:
        if f["kind"] == "input":
            assert f["holdout_mean"] == pytest.approx(f["thesis"], rel=0.05), f["id"]
    assert all(c["holds"] for c in section43.checks)   # the lines, the jogs (inputs)


def test_a_conclusion_is_reproduced_only_on_enough_holdout_seeds(chapter4, section43):
    _, conclusions = _all(chapter4, section43)
    need = load_fit_record().holdout_needed
    for c in conclusions:
        assert c["reproduced"] == (c["holds_holdout_seeds"] >= need)
        assert c["holdout_n"] == 20 and c["fit_seeds_n"] == 5


def test_reports_are_written(chapter4, section43):
    assert chapter4.report.is_file() and "| constant | Fig. 4.4 | 0.14 |" in chapter4.report.read_text()
    assert section43.report.is_file() and section43.report.read_text().count("data:image/png") == 14


def test_cli_json_keys(cli, tmp_path):
    res = cli("reproduce", "section4.3", "--out", tmp_path / "r", "--json")
    assert res.code == 0, res.err
    d = res.json()
    assert [c["name"] for c in d["cases"]] == ["noise_rest", "noise_spinning", "pid_constant", "pid_slowzone",
                                              "ff_constant", "ff_slowzone"]
    assert {"figures", "conclusions", "checks", "fit_seeds", "holdout_seeds", "all_hold"} <= set(d)

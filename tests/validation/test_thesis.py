"""The thesis reproductions on the one model: what they claim, and the page that reports them.

What is asserted is what the fit record claims and what must hold by construction:
every figure and conclusion is classified; the fitted parameters are fewer than the
fitted targets; inputs agree with the thesis by construction; fitted targets agree on
the hold-out seeds (a fit that only holds on its own seeds would fail here). Predicted
figures are evidence and are reported, pass or fail, on the validation page; the test
there is that the committed page is exactly what the reproductions give now.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from fogwind.tension.validation import TOLERANCE, load_fit_record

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


def _fitted_misses(figures, conclusions):
    return ({f["id"] for f in figures if f["kind"] == "fitted" and not f["within_tolerance"]}
            | {c["id"] for c in conclusions if c["kind"] == "fitted" and not c["reproduced"]})


def test_the_fit_record_names_exactly_the_fitted_targets_the_fit_missed(chapter4, section43):
    """A fitted target off by more than the tolerance on the hold-out seeds is a miss of the
    fit; the record lists every one (reported as not reproduced) and no other."""
    figures, conclusions = _all(chapter4, section43)
    missed = _fitted_misses(figures, conclusions)
    listed = set(load_fit_record().missed)
    assert missed - listed == set(), f"fitted targets off by more than {TOLERANCE:.0%}, not in the record's missed"
    assert listed - missed == set(), "the record's missed lists targets the reproductions now reach"


def test_fitted_figures_are_no_better_on_the_fit_seeds_than_on_the_holdout(chapter4, section43):
    """A fit that only holds on its own noise seeds would fail here: each fitted figure's
    hold-out mean within 10 % of its fit-seed mean, each fitted conclusion holding on a
    hold-out share at most 25 points below its fit-seed share."""
    figures, conclusions = _all(chapter4, section43)
    for f in figures:
        if f["kind"] == "fitted":
            assert f["holdout_mean"] == pytest.approx(f["fit_seeds_mean"], rel=0.10), f["id"]
    for c in conclusions:
        if c["kind"] == "fitted":
            assert c["holds_holdout_seeds"] / c["holdout_n"] >= c["holds_fit_seeds"] / c["fit_seeds_n"] - 0.25, c["id"]


def test_a_conclusion_is_reproduced_only_on_enough_holdout_seeds(chapter4, section43):
    _, conclusions = _all(chapter4, section43)
    need = load_fit_record().holdout_needed
    for c in conclusions:
        assert c["reproduced"] == (c["holds_holdout_seeds"] >= need)
        assert c["holdout_n"] == 20 and c["fit_seeds_n"] == 5


def test_the_committed_validation_page_is_what_the_reproductions_give(chapter4, section43):
    import importlib.util

    spec = importlib.util.spec_from_file_location("gen_validation", ROOT / "tools" / "gen_validation.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    fresh = gen.render(chapter4.to_json(), section43.to_json())
    page = (ROOT / "docs" / "validation" / "thesis.md").read_text(encoding="utf-8")
    assert page == fresh, "docs/validation/thesis.md is stale: regenerate it with `python tools/gen_validation.py`"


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

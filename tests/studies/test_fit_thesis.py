"""The fit study (studies/fit_thesis.py) against the product it fits.

The study measures the figures the reproductions report (the same runs through the public
API, to the last bit), names exactly the parameters and seeds the product's fit record
names, and runs end to end from its command line.
"""

from __future__ import annotations

import importlib.util
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fogwind.analysis.reproduce import case_figures
from fogwind.tension.reproduce import case_stds
from fogwind.tension.validation import load_fit_record
from tests.hang_guard import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "studies" / "fit_thesis.py"


@pytest.fixture(scope="module")
def study():
    spec = importlib.util.spec_from_file_location("fit_thesis", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_study_fits_the_parameters_and_seeds_the_fit_record_names(study):
    rec = load_fit_record()
    assert {k for k, *_ in study.FIT_KEYS} | set(study.SOLVED_KEYS) == set(rec.parameters)
    assert list(study.FIT_SEEDS) == rec.fit_seeds


def test_the_study_measures_what_the_chapter4_reproduction_reports(study):
    rows = [case_stds(s) for s in study.FIT_SEEDS]
    for name in study.CH4:
        true_std, _, _ = study._run(name, {}, study.FIT_SEEDS, {})
        assert true_std == pytest.approx(np.mean([r[name] for r in rows]), rel=1e-12), name


def test_the_study_measures_what_the_section43_reproduction_reports(study):
    rows = [case_figures(s, cases=study.S43) for s in study.FIT_SEEDS]
    for name in study.S43:
        _, raw, avg = study._run(name, {}, study.FIT_SEEDS, {})
        assert (raw, avg) == pytest.approx(tuple(np.mean([r[name] for r in rows], axis=0)), rel=1e-12), name


@pytest.mark.slow
def test_the_study_runs_from_its_command_line(tmp_path, study):
    """One generation of a population of one per parameter: the JSON it writes holds every
    parameter, and its objective is the study's objective of the figures at those values."""
    out = tmp_path / "fit.json"
    res = subprocess.run([sys.executable, str(SCRIPT), "--generations", "1", "--popsize", "1", "--workers", "1",
                          "--out", str(out)], capture_output=True, text=True, timeout=HANG_GUARD_S, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    final = json.loads(res.stdout)
    assert set(final["values"]) == {k for k, *_ in study.FIT_KEYS} | set(study.SOLVED_KEYS)
    assert math.isfinite(final["objective"]) and final["objective"] < 100.0   # 100: a diverged candidate
    searched = {k: final["values"][k] for k, *_ in study.FIT_KEYS}
    assert study.objective(study.figures(searched)) == pytest.approx(final["objective"], rel=1e-9)
    assert json.loads(out.read_text())["objective"] <= final["objective"] + 1e-12

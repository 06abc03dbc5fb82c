"""The calibration study (studies/calibrate_thesis.py) from its command line, reduced.

A tiny main calibration, a tiny leave-one-out table for one condition, in this process:
the files it writes are the formats the product reads (the posterior through
fogwind.tension.uncertainty, the predictive through fogwind.tension.predictive), and the
validation built from them holds every feedforward condition as a held-out prediction.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from fogwind.tension.predictive import read_predictive, validation
from fogwind.tension.uncertainty import read_posterior
from fogwind.tension.unit_model import model_priors

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "studies" / "calibrate_thesis.py"


@pytest.mark.slow
def test_the_study_runs_from_its_command_line(tmp_path):
    out = tmp_path / "cal"
    res = subprocess.run([sys.executable, str(SCRIPT), "--population", "6", "--generations", "1", "--draws", "6",
                          "--loco-table", "6", "--loco-keep", "2", "--loco", "pid_slowzone", "--workers", "0",
                          "--out", str(out)], capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 0, res.stderr
    assert "main: generation 1/1" in res.stderr and "ETA" in res.stderr
    post = read_posterior(out / "posterior.csv")
    assert post.keys == list(model_priors()) and len(post) == 6
    pred = read_predictive(out / "predictive.csv")
    assert set(pred.calibrations) >= {"main", "loco:pid_slowzone"}
    assert len(pred.calibrations["main"]["ff_constant.raw"]) == 6
    record = json.loads((out / "calibration.json").read_text())
    assert record["main"]["generations"][0]["accepted"] == 6
    # the product reads what the study wrote
    model = tmp_path / "thesis.toml"
    shutil.copyfile(ROOT / "src" / "fogwind" / "tension" / "models" / "thesis.toml", model)
    shutil.copyfile(out / "posterior.csv", tmp_path / "thesis_posterior.csv")
    shutil.copyfile(out / "predictive.csv", tmp_path / "thesis_predictive.csv")
    v = validation(model).to_json()
    assert {p["condition"] for p in v["predictions"] if p["name"].startswith("loco:")} >= {"pid_slowzone"}
    names = [p["name"] for p in v["parameters"]]
    solved = [p["name"] for p in v["parameters"] if p["source"].startswith("solved one-to-one")]
    # calibrated, solved against a thesis figure, and the analog gain commissioned per draw
    assert names == [*model_priors(), *solved, "controller.feedforward.analog_gain"] and len(solved) == 2


def test_bad_options_are_one_message():
    res = subprocess.run([sys.executable, str(SCRIPT), "--population", "1", "--workers", "0", "--out", "/tmp/x"],
                         capture_output=True, text=True, cwd=ROOT)
    assert res.returncode == 2 and "--population 1" in res.stderr and "Traceback" not in res.stderr

"""The shipped calibration: its posterior, the model's values, `reproduce validation` and the page.

Nothing is simulated here: the calibration's predictions ship beside the model
(``thesis_predictive.csv``), so these checks read them (``studies/calibrate_thesis.py --ship``
recomputes them; tests/validation/test_calibration.py runs the machinery itself).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

from fogwind.tension.calibration import MIN_DRAWS
from fogwind.tension.calibration_targets import thesis_targets
from fogwind.tension.predictive import LOCO_PREFIX, model_value, validation
from fogwind.tension.unit_model import model_posterior, model_priors

ROOT = Path(__file__).resolve().parents[2]


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_shipped_posterior_holds_every_prior_and_enough_draws():
    priors = model_priors()
    post = model_posterior()
    assert post is not None and len(post) >= MIN_DRAWS
    assert post.keys == list(priors)
    for i in range(len(post)):
        d = post.draw(i)
        assert all(priors[k].contains(v) for k, v in d.items())
    for key in ("calibration", "conditions", "population", "final_epsilon", "date", "fogwind"):
        assert post.provenance.get(key), key


def test_the_model_values_are_the_posterior_medians():
    rounded = _tool("apply_posterior").rounded
    for key, med in model_posterior().median().items():
        assert model_value(key) == rounded(med), key


def test_the_validation_counts_what_it_lists():
    r = validation()
    j = r.to_json()
    assert j["counts"] == {"parameters": len(j["parameters"]), "targets_consumed": len(j["targets"]),
                           "predictions": len(j["predictions"]),
                           "predictions_reproduced": sum(p["reproduced"] for p in j["predictions"])}
    # a parameter solved one-to-one consumes its target: both are counted
    solved = [p for p in j["parameters"] if p["source"].startswith("solved one-to-one")]
    assert solved and all(any(t["consumed_by"] == f"solved: {p['name']}" for t in j["targets"]) for p in solved)
    t = thesis_targets()
    predict = set(t.condition_names("predict"))
    held = [p for p in j["predictions"] if not p["name"].startswith(LOCO_PREFIX)]
    # every feedforward figure is a held-out prediction, and nothing the main calibration consumed is one
    assert {p["name"] for p in held if p["kind"] == "figure"} == {f.id for f in t.figures if f.condition in predict}
    assert not {p["name"] for p in held} & {x["name"] for x in j["targets"]}
    for p in j["predictions"]:
        if p["kind"] == "figure" and p["reproduced"]:
            lo, hi = p["interval_90"]
            assert lo <= p["thesis"] <= hi and hi - lo <= 0.5 * p["thesis"]
        if p["kind"] == "conclusion":
            assert p["reproduced"] == (p["holds_fraction"] >= 0.9)
    loco = {p["condition"] for p in j["predictions"] if p["name"].startswith(LOCO_PREFIX)}
    assert loco >= {"constant", "pid_slowzone", "ff_constant", "slowzone_feedforward"}


def test_reproduce_validation_json_has_exactly_the_issue_s_keys(cli, tmp_path):
    res = cli("reproduce", "validation", "--out", tmp_path / "v", "--json")
    assert res.code == 0, res.err
    d = res.json()
    assert list(d) == ["parameters", "targets", "predictions", "counts"]
    assert all(list(p) == ["name", "source", "prior", "median", "interval_90"] for p in d["parameters"])
    assert all(list(p) == ["name", "kind", "condition", "thesis", "median", "interval_90", "holds_fraction",
                           "reproduced"] for p in d["predictions"])
    assert list(d["counts"]) == ["parameters", "targets_consumed", "predictions", "predictions_reproduced"]
    assert cli("reproduce", "validation", "--out", tmp_path / "v2", "--json").json() == d   # deterministic


def test_the_committed_validation_page_is_what_the_calibration_gives():
    import json

    gen = _tool("gen_validation")
    data, provenance, coil = gen.current()
    fresh = gen.render(data, provenance, json.loads(gen.BEFORE.read_text()), coil)
    page = (ROOT / "docs" / "validation" / "thesis.md").read_text(encoding="utf-8")
    assert page == fresh, "docs/validation/thesis.md is stale: regenerate it with `python tools/gen_validation.py`"


def test_no_calibration_results_is_one_message(tmp_path):
    import shutil

    from fogwind.errors import InputError

    model = tmp_path / "thesis.toml"
    shutil.copyfile(ROOT / "src" / "fogwind" / "tension" / "models" / "thesis.toml", model)
    with pytest.raises(InputError, match="no calibration results"):
        validation(model)

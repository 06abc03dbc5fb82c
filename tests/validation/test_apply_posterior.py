"""tools/apply_posterior.py: the posterior medians written into the model's values, comments kept."""

from __future__ import annotations

import importlib.util
import shutil
from pathlib import Path

import numpy as np
import pytest

from fogwind.tension.uncertainty import Posterior, posterior_path, write_posterior

ROOT = Path(__file__).resolve().parents[2]
TENSION = ROOT / "src" / "fogwind" / "tension"


@pytest.fixture(scope="module")
def tool():
    spec = importlib.util.spec_from_file_location("apply_posterior", ROOT / "tools" / "apply_posterior.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture
def tree(tmp_path):
    (tmp_path / "models").mkdir()
    shutil.copytree(TENSION / "conditions", tmp_path / "conditions")
    model = tmp_path / "models" / "thesis.toml"
    shutil.copyfile(TENSION / "models" / "thesis.toml", model)
    return model


def _changed_lines(before: str, after: str) -> list[tuple[str, str]]:
    a, b = before.splitlines(), after.splitlines()
    assert len(a) == len(b)
    return [(x, y) for x, y in zip(a, b) if x != y]


def test_the_medians_replace_the_values_and_nothing_else(tool, tree):
    keys = ["plant.coulomb_friction_N", "controller.loop2.kp", "profile.winding_radius_m"]
    draws = np.array([[0.01, 2.0, 0.030], [0.03, 4.0, 0.034], [0.02, 3.0, 0.032]])
    write_posterior(posterior_path(tree), Posterior(keys, draws))
    before = tree.read_text()
    cond_before = {p.name: p.read_text() for p in (tree.parent.parent / "conditions").glob("*.toml")}
    changed = tool.apply(tree)
    lines = _changed_lines(before, tree.read_text())
    assert [y.split("#")[0].split("=")[1].strip() for _, y in lines] == ["0.02", "3.0"]
    for x, y in lines:     # the comment after the value is kept
        assert x.partition("#")[2] == y.partition("#")[2]
    assert changed[0] == tree
    for name, text in cond_before.items():    # the coil radius in both conditions files that set it
        new = (tree.parent.parent / "conditions" / name).read_text()
        diff = _changed_lines(text, new)
        assert [y.split("#")[0].split("=")[1].strip() for _, y in diff] == ["0.032"], name
        assert diff[0][0].partition("#")[2] == diff[0][1].partition("#")[2]


def test_a_key_the_model_does_not_hold_is_refused(tool, tree):
    write_posterior(posterior_path(tree), Posterior(["plant.no_such_key"], np.array([[1.0]])))
    before = tree.read_text()
    with pytest.raises(KeyError, match="plant.no_such_key"):
        tool.apply(tree)
    assert tree.read_text() == before


def test_values_are_rounded_to_four_digits(tool):
    assert tool.rounded(0.0241234567) == 0.02412
    assert tool.rounded(1234567.0) == 1235000.0

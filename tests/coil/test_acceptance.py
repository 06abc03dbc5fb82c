"""Acceptance of a coil: the shipped class defaults, a spec's [acceptance] table, the verdict on each limit."""

from __future__ import annotations

import math

import pytest

from fogwind.coil.acceptance import (CLASS_SOURCES, COIL_CLASSES, LIMITS, AcceptanceLimits, CoilFigures,
                                     LayerFigures, Where, class_limits, figures_of_row, judge, verdict_lines)
from fogwind.coil.spec import spec_from_dict
from fogwind.errors import InputError

SPEC = {"name": "c", "fiber": {"diameter_um": 165, "length_m": 60},
        "mandrel": {"inner_diameter_mm": 40, "width_mm": 8, "flange_height_mm": 4}, "winding": {"tension_g": 6}}
ALL = AcceptanceLimits(max_defects=0, max_std_g=2.0, max_avg_std_g=0.5, min_tension_g=3.0, max_slack_s=0.5,
                       max_shupe_dph=1.0, min_fiber_left_m=0.0, max_splices=0)


def good() -> CoilFigures:
    """A coil that meets every limit of ALL, each figure measured."""
    layers = [LayerFigures(k, std_g=1.5, avg_std_g=0.36, min_avg_g=5.0, min_where=Where(k, 3, 10.0 * k, "A"),
                           slack_s=0.0, where=Where(k, None, 10.0 * k, "A")) for k in (1, 2, 3)]
    return CoilFigures(complete=True, defects=0, layers=layers, shupe_dph={"radial": 0.3, "axial": -0.05},
                       fiber_left_m={"A": 0.1, "B": 0.06}, splices=[])


def test_every_class_ships_every_limit_with_its_source():
    for name, values in COIL_CLASSES.items():
        limits = class_limits(name, 6.0)
        assert set(limits.given()) == set(LIMITS), name
        assert limits.min_tension_g == pytest.approx(values["min_tension_fraction"] * 6.0, abs=1e-3)
    assert set(CLASS_SOURCES) == set(LIMITS)
    # stricter classes are stricter on every limit
    t, n, s = (class_limits(c, 6.0) for c in ("tactical", "navigation", "strategic"))
    for name, d in LIMITS.items():
        a, b, c = getattr(t, name), getattr(n, name), getattr(s, name)
        assert (a >= b >= c) if d.sense == "max" else (a <= b <= c), name


def test_a_spec_names_its_class_and_overrides_a_limit():
    assert spec_from_dict(SPEC).acceptance_limits() == class_limits("tactical", 6.0)   # the default class
    spec = spec_from_dict({**SPEC, "acceptance": {"coil_class": "strategic", "max_defects": 3}})
    limits = spec.acceptance_limits()
    assert limits.max_defects == 3 and limits.max_shupe_dph == 0.01 and limits.min_tension_g == 5.0
    spec = spec_from_dict({**SPEC, "winding": {"tension_g": 12}, "acceptance": {"coil_class": "navigation"}})
    assert spec.acceptance_limits().min_tension_g == 8.0   # 2/3 of the set tension


@pytest.mark.parametrize("table, key", [({"coil_class": "military"}, "acceptance.coil_class"),
                                        ({"max_std": 1.0}, "acceptance.max_std"),
                                        ({"max_avg_std_g": -1}, "acceptance.max_avg_std_g")])
def test_a_bad_acceptance_key_is_one_line_naming_it(table, key):
    with pytest.raises(InputError, match=key.replace(".", r"\.")):
        spec_from_dict({**SPEC, "acceptance": table}, "coil.toml")


def test_a_good_coil_passes_every_limit():
    v = judge(good(), ALL, "tactical")
    assert v.passed and not v.failures and not v.not_judged
    assert verdict_lines(v.to_json()) == ["verdict: PASS against the tactical class (8 limits)"]


def _fail_one(name: str) -> CoilFigures:
    """good() with one figure over exactly limit ``name``."""
    fig = good()
    if name == "max_defects":
        fig.defects, fig.defect_where = 2, [Where(2, 17), Where(3, 4)]
    elif name in ("max_std_g", "max_avg_std_g"):
        attr = {"max_std_g": "std_g", "max_avg_std_g": "avg_std_g"}[name]
        bad = LayerFigures(**{**good().layers[1].__dict__, attr: 9.0})
        fig.layers[1] = bad
    elif name in ("min_tension_g", "max_slack_s"):
        fig.layers[2] = LayerFigures(3, std_g=1.5, avg_std_g=0.36, min_avg_g=1.2, min_where=Where(3, 12, 812.4, "A"),
                                     slack_s=0.8, slack_where=Where(3, 11, 810.0, "A"), where=Where(3, None, 30.0, "A"))
    elif name == "max_shupe_dph":
        fig.shupe_dph = {"radial": 0.3, "axial": -1.7}
    elif name == "min_fiber_left_m":
        fig.fiber_left_m = {"A": 0.1, "B": -0.4}
    elif name == "max_splices":
        fig.splices = [{"where": Where(3, 45, 600.0, "B"), "lost_m": 0.0}]
    return fig


@pytest.mark.parametrize("name, where", [
    ("max_defects", "layer 2 turn 17"), ("max_std_g", "layer 2 (unit A) at t=20.0 s"),
    ("max_avg_std_g", "layer 2 (unit A) at t=20.0 s"), ("min_tension_g", "layer 3 turn 11 (unit A) at t=810.0 s"),
    ("max_shupe_dph", "axial field"), ("min_fiber_left_m", "spool B"), ("max_splices", "layer 3 turn 45 (unit B) at t=600.0 s")])
def test_a_coil_over_one_limit_fails_that_limit_alone_and_says_where(name, where):
    v = judge(_fail_one(name), ALL, "tactical")
    assert not v.passed
    assert [f.limit for f in v.failures] == [name if name != "max_slack_s" else "min_tension_g"]
    assert where in v.failures[0].text
    lines = verdict_lines(v.to_json())
    assert lines[0].startswith("verdict: FAIL") and lines[1].startswith(f"  failed {v.failures[0].limit}: ")


def test_slack_within_the_time_allowed_passes():
    fig = _fail_one("min_tension_g")   # 0.8 s below 3 g
    assert judge(fig, ALL.model_copy(update={"max_slack_s": 1.0})).passed
    assert not judge(fig, ALL.model_copy(update={"max_slack_s": None})).passed   # min_tension_g alone: no slack


def test_an_incomplete_or_diverged_coil_fails_and_unmeasured_limits_are_not_passed_silently():
    fig = good()
    fig.complete, fig.incomplete_why, fig.incomplete_where = False, "the run ended fault", Where(4, None, 912.0)
    v = judge(fig, ALL)
    assert [f.limit for f in v.failures] == ["complete"] and "layer 4 at t=912.0 s" in v.failures[0].text
    assert [f.limit for f in judge(CoilFigures(complete=True, diverged=True), AcceptanceLimits()).failures] == ["diverged"]
    v = judge(CoilFigures(complete=True, layers=good().layers), ALL)   # no spec: no placement, no Shupe
    assert v.passed and set(v.not_judged) == {"max_defects", "max_shupe_dph", "min_fiber_left_m", "max_splices"}


def test_a_yield_row_is_judged_by_the_same_verdict():
    row = {"defects": 0, "layer_level": [1, 2], "layer_std_g": [1.5, 1.6], "layer_avg_std_g": [0.3, 0.6],
           "shupe_radial_dph": 0.1, "shupe_axial_dph": 0.0, "shupe_one_sided_dph": 0.0, "diverged": False}
    v = judge(figures_of_row(row), AcceptanceLimits(max_avg_std_g=0.5, max_defects=0))
    assert [f.limit for f in v.failures] == ["max_avg_std_g"] and "layer 2" in v.failures[0].text
    row["layer_avg_std_g"] = [0.3, math.nan]   # a diverged window's figure fails, never passes
    assert not judge(figures_of_row(row), AcceptanceLimits(max_avg_std_g=0.5)).passed

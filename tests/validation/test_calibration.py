"""The calibration machinery end to end (a reduced ABC-SMC), and the rules it is judged by.

Recovery: figures simulated by the model at known parameter values are calibrated on two
cheap chapter-4 conditions; the truth lies in the posterior's 90 % interval, loop 2's gain
(which the constant case pins) is narrower than its prior, and the synthetic figures lie in the posterior-predictive
90 % intervals. Must-fail: a target the model cannot reach (a figure no calibrated parameter
moves, set far from what the model gives) leaves a posterior that does not reproduce it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fogwind.errors import InputError
from fogwind.tension.calibration import (
    ParameterSpace, Settings, calibrate, cluster, from_history, parameter_free, predictive, prior_draws, reject,
)
from fogwind.tension.calibration_targets import (
    Conclusion, Distance, distance_for, simulate_conditions, thesis_targets,
)
from fogwind.tension.predictive import (
    PredictiveDraws, conclusion_row, figure_row, read_predictive, write_predictive,
)
from fogwind.tension.uncertainty import Prior

TRUTH = {"plant.coulomb_friction_N": 0.03, "controller.loop2.kp": 2.0}
PRIORS = {"plant.coulomb_friction_N": Prior(dist="loguniform", low=0.01, high=0.08, unit="N", source="test"),
          "controller.loop2.kp": Prior(dist="loguniform", low=0.5, high=8.0, source="test")}
CHEAP = ["constant", "slowzone_friction"]          # no noise: each a deterministic run
FIGS = ("chapter4.constant", "chapter4.slowzone_friction")


def _problem(observed: dict[str, float], figure_ids=FIGS):
    targets = thesis_targets().with_observed(observed)
    figs = tuple(f for f in targets.figures if f.id in figure_ids)
    return targets, Distance(figs, (), sanity=False)


@pytest.mark.slow
def test_a_reduced_calibration_on_dask_recovers_known_parameters():
    synth = simulate_conditions(TRUTH, CHEAP, seed_offset=0)
    observed = {"chapter4.constant": synth["constant.true"], "chapter4.slowzone_friction": synth["slowzone_friction.true"]}
    targets, dist = _problem(observed)
    settings = Settings(population=40, generations=3, workers=1, batch_size=4, seed=3)
    with cluster(settings) as client:
        assert client is not None   # the dask sampler, on a local cluster
        run = calibrate(PRIORS, targets, dist, CHEAP, settings, client=client, draws=40)
        stats = predictive(run.posterior, CHEAP, targets, client=client)
    assert len(run.generations) == 3 and run.generations[2]["epsilon"] < run.generations[0]["epsilon"]
    # every dask task proposes its own particles (a proposal whose generator travelled pickled to
    # the tasks gave each the same draw: a posterior of a few repeated points)
    assert len(np.unique(run.posterior.draws, axis=0)) >= 15
    iv = run.posterior.interval(0.9)
    for key, true in TRUTH.items():
        lo, hi = iv[key]
        assert lo <= true <= hi, (key, lo, hi)
    lo, hi = iv["controller.loop2.kp"]       # the constant case's transient pins loop 2's gain: it learnt
    prior = PRIORS["controller.loop2.kp"]
    assert math.log(hi / lo) < 0.7 * math.log(prior.high / prior.low), (lo, hi)
    for f in dist.figures:        # the synthetic figure inside the posterior-predictive 90 % interval
        lo, hi = figure_row(f, stats)["interval_90"]
        assert lo <= f.thesis <= hi, (f.id, lo, f.thesis, hi)


def test_a_target_the_model_cannot_reach_is_not_reproduced(tmp_path):
    """Friction is off in the constant-speed case: no friction value moves its 0.09 g; asked
    for 0.5 g the calibration cannot get there, and the judge says so."""
    priors = {"plant.coulomb_friction_N": PRIORS["plant.coulomb_friction_N"]}
    targets, dist = _problem({"chapter4.constant": 0.5}, ("chapter4.constant",))
    settings = Settings(population=12, generations=2, workers=0, seed=2, history_dir=tmp_path)
    run = calibrate(priors, targets, dist, ["constant"], settings, draws=12)
    # the history pyabc kept gives the same posterior back (a run stopped by hand keeps its work)
    again = from_history(tmp_path / "abc_main.db", priors, dist, ["constant"], draws=12, seed=2)
    np.testing.assert_allclose(again.posterior.draws, run.posterior.draws, rtol=1e-12)
    assert [g["epsilon"] for g in again.generations] == pytest.approx([g["epsilon"] for g in run.generations])
    stats = predictive(run.posterior, ["constant"], targets)
    row = figure_row(dist.figures[0], stats)
    assert not row["reproduced"]
    assert row["interval_90"][1] < 0.25 and row["holds_fraction"] == 0.0
    assert run.generations[-1]["epsilon"] > 5.0    # ln(0.5/0.09)/ln(1.25): far, and stays far


def test_parameter_free_finds_the_conditions_no_parameter_moves():
    targets = thesis_targets()
    free = parameter_free(PRIORS, ["noise_rest", "constant"], targets)
    assert free == ["noise_rest"]


def test_rejection_keeps_the_nearest_draws():
    targets, dist = _problem({"chapter4.constant": 0.1}, ("chapter4.constant",))
    table = prior_draws(PRIORS, 6, seed=0)
    stats = {"constant.true": np.array([0.1, 0.3, 0.11, 0.5, 0.09, 0.2])}
    rej = reject(table, stats, dist, 3, "loco:x")
    np.testing.assert_array_equal(rej.posterior.draws, table.draws[[0, 2, 4]])
    assert rej.epsilon == pytest.approx(abs(math.log(0.09 / 0.1)) / math.log(1.25))


# ------------------------------------------------------------------ the distance and the judge
def test_the_distance_weights_each_figure_by_its_tolerance():
    targets, dist = _problem({"chapter4.constant": 0.2, "chapter4.slowzone_friction": 0.4})
    at = {"constant.true": 0.2 * 1.25, "slowzone_friction.true": 0.4}
    assert dist(at) == pytest.approx(1.0)                 # one figure off by its tolerance: 1
    at["slowzone_friction.true"] = 0.4 / 1.25
    assert dist(at) == pytest.approx(math.sqrt(2.0))
    assert dist({"constant.true": math.nan, "slowzone_friction.true": 0.4}) == math.inf
    assert dist({"constant.true": 0.2, "slowzone_friction.true": 0.4, "sanity.diverged": 1.0}) == math.inf


def test_an_ordering_costs_only_the_wrong_way():
    c = Conclusion("x", "a below b", ("a", "true"), ("b", "true"))
    d = Distance((), (c,), sanity=False)
    assert d({"a.true": 1.0, "b.true": 2.0}) == 0.0
    assert d({"a.true": 1.1, "b.true": 1.0}) == pytest.approx(1.0)


def test_the_thesis_distance_uses_only_the_fit_conditions_figures():
    t = thesis_targets()
    d = distance_for(t)
    assert {f.condition for f in d.figures} <= set(t.condition_names("fit"))
    assert all(f.solved_by is None for f in d.figures)
    assert not {n for c in d.conclusions for n in c.conditions()} & set(t.condition_names("predict"))
    # leave-one-out over all conditions: the left-out one's figures and orderings are gone, the rest stay
    lo = distance_for(t, exclude=frozenset({"pid_slowzone"}), roles=("fit", "predict"))
    assert "section4.3.pid_slowzone.avg" not in {f.id for f in lo.figures}
    assert "section4.3.ff_constant.raw" in {f.id for f in lo.figures}
    assert all("pid_slowzone" not in c.conditions() for c in lo.conclusions)


def test_the_thesis_roles_hold_out_every_feedforward_condition():
    t = thesis_targets()
    assert set(t.condition_names("predict")) == {"constant_feedforward", "slowzone_feedforward", "ff_constant",
                                                 "ff_slowzone"}
    ids = {f.id for f in t.figures} | {c.id for c in t.conclusions}
    for needed in ("section4.3.conclusion.slowzone_raises_pid_avg", "section4.3.conclusion.ff_lowers_raw_constant",
                   "section4.3.conclusion.ff_raises_avg_constant", "section4.3.conclusion.ff_beats_pid_raw_slowzone",
                   "section4.3.conclusion.ff_beats_pid_avg_slowzone", "chapter4.ordering.noise_dithers_friction",
                   "chapter4.ordering.feedforward_no_worse_constant", "section4.3.ff_constant.raw"):
        assert needed in ids


def test_a_figure_needs_the_thesis_inside_a_narrow_interval():
    f = thesis_targets().figures[0]          # chapter4.constant, 0.14 g
    rng = np.random.default_rng(0)
    narrow = {f.key: 0.14 * (1 + 0.05 * rng.standard_normal(400))}
    wide = {f.key: 0.14 * np.exp(0.5 * rng.standard_normal(400))}        # holds 0.14, and almost anything
    off = {f.key: 0.30 * (1 + 0.05 * rng.standard_normal(400))}
    assert figure_row(f, narrow)["reproduced"]
    assert not figure_row(f, wide)["reproduced"]
    assert not figure_row(f, off)["reproduced"]
    diverged = {f.key: np.where(np.arange(400) < 40, np.nan, narrow[f.key])}   # 10 % diverged draws
    assert not figure_row(f, diverged)["reproduced"] and figure_row(f, diverged)["interval_90"][1] is None


def test_a_conclusion_needs_ninety_percent_of_draws():
    c = Conclusion("x", "a below b", ("a", "raw"), ("b", "raw"))
    a = np.r_[np.full(89, 1.0), np.full(11, 3.0)]
    assert not conclusion_row(c, {"a.raw": a, "b.raw": np.full(100, 2.0)}, {})["reproduced"]
    a[89] = 1.0
    row = conclusion_row(c, {"a.raw": a, "b.raw": np.full(100, 2.0)}, {})
    assert row["reproduced"] and row["holds_fraction"] == 0.9


# ------------------------------------------------------------------ the files
def test_the_predictive_file_round_trips(tmp_path):
    d = PredictiveDraws({"main": {"a.raw": np.array([1.0, 2.0, math.nan]), "b.avg": np.array([0.1, 0.2, 0.3])},
                         "loco:a": {"a.raw": np.array([1.5]), "b.avg": np.array([0.25])}}, {"calibration": "test"})
    p = tmp_path / "m_predictive.csv"
    write_predictive(p, d)
    back = read_predictive(p)
    assert back.provenance == {"calibration": "test"}
    np.testing.assert_array_equal(back.calibrations["main"]["a.raw"], d.calibrations["main"]["a.raw"])
    np.testing.assert_array_equal(back.calibrations["loco:a"]["b.avg"], [0.25])


@pytest.mark.parametrize("text, message", [
    ("draw,calibration,a\n", "line 1: expected the header"),
    ("calibration,draw,a\nmain,0\n", "line 2: 2 fields"),
    ("# x: y\ncalibration,draw,a\nmain,0,zz\n", "line 3: not a number"),
    ("calibration,draw,a\n", "no draws"),
])
def test_a_malformed_predictive_file_is_one_message(tmp_path, text, message):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(InputError, match=message):
        read_predictive(p)


def test_the_parameter_space_maps_priors_both_ways():
    space = ParameterSpace({**PRIORS, "profile.winding_radius_m": Prior(dist="uniform", low=0.01, high=0.05,
                                                                         source="t")})
    values = {"plant.coulomb_friction_N": 0.02, "controller.loop2.kp": 3.0, "profile.winding_radius_m": 0.03}
    assert space.values(space.internal(values)) == pytest.approx(values)
    prior = space.pyabc_prior()
    for _ in range(20):
        v = space.values(prior.rvs())
        assert all(PRIORS[k].contains(v[k]) for k in PRIORS)
    with pytest.raises(InputError, match="no \\[priors\\]"):
        ParameterSpace({})

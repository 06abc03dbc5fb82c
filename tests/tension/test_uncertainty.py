"""The priors table and the posterior file: round trip, sampling, and bad input."""

import numpy as np
import pytest

from fogwind.errors import InputError
from fogwind.tension.uncertainty import Posterior, Prior, parse_priors, read_posterior, write_posterior


def test_posterior_round_trips_with_its_provenance(tmp_path):
    draws = np.random.default_rng(1).normal(size=(7, 2))
    path = tmp_path / "m_posterior.csv"
    write_posterior(path, Posterior(["plant.k1", "controller.loop2.kp"], draws, {"population": "7"}))
    back = read_posterior(path)
    assert back.keys == ["plant.k1", "controller.loop2.kp"]
    assert np.array_equal(back.draws, draws)
    assert back.provenance == {"population": "7"}
    assert back.median()["plant.k1"] == pytest.approx(float(np.median(draws[:, 0])))
    lo, hi = back.interval(0.9)["controller.loop2.kp"]
    assert lo < np.median(draws[:, 1]) < hi
    assert len(back.subsample(3)) == 3 and len(back.subsample(30)) == 7


@pytest.mark.parametrize("text, where", [
    ("a.b,c.d\n1,2\n3\n", "line 3"),
    ("a.b\nx\n", "line 2: not a number"),
    ("a.b\n", "no draws"),
    ("", "no header"),
])
def test_a_malformed_posterior_is_one_line_naming_the_file(tmp_path, text, where):
    path = tmp_path / "bad_posterior.csv"
    path.write_text(text)
    with pytest.raises(InputError, match=where) as err:
        read_posterior(path)
    assert str(path) in str(err.value)


@pytest.mark.parametrize("dist, kw", [("uniform", {"low": 1, "high": 3}), ("loguniform", {"low": 0.01, "high": 1}),
                                      ("normal", {"mean": 2, "std": 0.5, "low": 1.5}),
                                      ("lognormal", {"mean": 2, "std": 0.3, "high": 2.5})])
def test_prior_draws_lie_in_its_support(dist, kw):
    prior = Prior(dist=dist, source="assumed", **kw)
    x = prior.sample(np.random.default_rng(0), 500)
    assert x.shape == (500,) and all(prior.contains(v) for v in x)


def test_a_prior_without_its_bounds_or_source_is_refused():
    with pytest.raises(InputError, match=r'priors\."plant.k1"'):
        parse_priors({"plant.k1": {"dist": "uniform", "low": 2, "high": 1, "source": "x"}}, "m.toml")
    with pytest.raises(InputError, match="source"):
        parse_priors({"plant.k1": {"dist": "normal", "mean": 1, "std": 1}}, "m.toml")
    with pytest.raises(InputError, match="priors.k1"):
        parse_priors({"k1": {"dist": "normal", "mean": 1, "std": 1, "source": "x"}}, "m.toml")

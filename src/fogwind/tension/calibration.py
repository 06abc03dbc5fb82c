"""Calibrate a supply-unit model by likelihood-free inference: ABC-SMC (pyabc) on dask.

The parameters are the model file's ``[priors]`` (:mod:`fogwind.tension.uncertainty`); the
data are the thesis's figures and orderings of the calibration's conditions
(:mod:`fogwind.tension.calibration_targets`); the distance weights each figure by its
tolerance. pyabc's ABC-SMC runs its populations on a ``dask.distributed`` cluster
(:class:`pyabc.sampler.DaskDistributedSampler`, the cluster of
:func:`fogwind.production.engine.dask_client`: a local one of ``workers`` processes on
127.0.0.1, or an existing one at ``scheduler``); ``workers=0`` runs in this process.

Each particle is one run of every calibration condition on its own noise realisation, so
the posterior carries the noise as well as the parameters. The priors are sampled as
standard-normal latents (:class:`ParameterSpace`) and each generation is proposed from one
Gaussian fitted to the last (:func:`gaussian_proposal`), which keeps the importance weights
even on many parameters. The final weighted population
is resampled into equally weighted draws (:class:`fogwind.tension.uncertainty.Posterior`);
:func:`predictive` runs every condition once per draw, on fresh noise: the posterior
predictive the validation judges (:mod:`fogwind.tension.predictive`).

pyabc keeps its history in an SQLite file: in ``history_dir`` (a temporary folder when
None), never in the package. Progress: one line per generation (epsilon, acceptance rate,
elapsed, ETA) through ``progress``.
"""

from __future__ import annotations

import logging
import math
import re
import tempfile
import time
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator

import numpy as np

from fogwind.errors import InputError
from fogwind.tension.calibration_targets import Distance, TargetSet, run_seed, simulate_conditions
from fogwind.tension.uncertainty import Posterior, Prior

#: draws a shipped posterior holds at least (issue 20)
MIN_DRAWS = 200


@dataclass(frozen=True)
class Settings:
    """How big a calibration is and where it runs.

    Attributes
    ----------
    population : int
        Particles per ABC-SMC generation.
    generations : int
        Generations (populations) to run; fewer if ``min_acceptance`` stops it first.
    workers : int
        Local dask worker processes (0: in this process, pyabc's single-core sampler).
    scheduler : str or None
        An existing dask scheduler (``tcp://HOST:PORT``); ``workers`` is then unused.
    batch_size : int
        Particles a dask task simulates (amortises the task overhead).
    min_acceptance : float
        Stop when a generation accepts fewer than this share of its simulations.
    seed : int
        Seed of pyabc's proposals (numpy's global generator) and of the resampling.
    max_wall_s : float or None
        Stop before a generation that would end after this wall time [s] (projected from
        the last generation's, grown by its share of the acceptance drop); None: no limit.
    history_dir : Path or None
        Folder of pyabc's SQLite history (None: a temporary folder, removed after).
    proposal : str
        ``gaussian`` (:func:`gaussian_proposal`, importance-weighted) or ``prior``
        (:func:`prior_proposal`: sequential rejection, equal weights).
    """

    population: int = 300
    generations: int = 8
    workers: int = 2
    scheduler: str | None = None
    batch_size: int = 8
    min_acceptance: float = 0.01
    seed: int = 1
    max_wall_s: float | None = None
    history_dir: Path | None = None
    proposal: str = "gaussian"

    def check(self) -> None:
        """One InputError naming the option when a setting is impossible."""
        if self.population < 2:
            raise InputError(f"--population {self.population}: needs at least 2 particles")
        if self.generations < 1:
            raise InputError(f"--generations {self.generations}: needs at least 1")
        if self.workers < 0:
            raise InputError(f"--workers {self.workers}: must be 0 (in this process) or more")
        if self.proposal not in ("prior", "gaussian"):
            raise InputError(f"--proposal {self.proposal}: choose prior or gaussian")


class ParameterSpace:
    """The priors in pyabc's coordinates: each parameter as a standard normal latent ``z``
    (``value = F^-1(Phi(z))``, ``F`` its prior's distribution function), so the prior pyabc
    sees is N(0, I) and its Gaussian proposals weigh particles evenly (a uniform box prior in
    many dimensions against a Gaussian kernel leaves a few particles with all the weight);
    parameters named ``p0, p1, ...`` (pyabc's names), mapped back to dotted keys."""

    def __init__(self, priors: dict[str, Prior]):
        if not priors:
            raise InputError("calibration: the model file has no [priors] table (nothing to calibrate)")
        self.priors = dict(priors)
        self.keys = list(priors)
        self.names = [f"p{i}" for i in range(len(self.keys))]
        self._dists = {key: self._scipy(p) for key, p in self.priors.items()}

    @staticmethod
    def _scipy(p: Prior):
        """The prior as a frozen scipy distribution of the value (log of it for log priors)."""
        from scipy import stats

        lo, hi = p.bounds()
        log = p.dist in ("loguniform", "lognormal")
        if p.dist in ("uniform", "loguniform"):
            a, b = (math.log(lo), math.log(hi)) if log else (lo, hi)
            return stats.uniform(a, b - a), log
        loc = math.log(p.mean) if log else p.mean
        tlo = -math.inf if not math.isfinite(lo) or (log and lo <= 0) else (math.log(lo) if log else lo)
        thi = math.inf if not math.isfinite(hi) else (math.log(hi) if log else hi)
        return stats.truncnorm((tlo - loc) / p.std, (thi - loc) / p.std, loc=loc, scale=p.std), log

    def pyabc_prior(self):
        """The prior as a ``pyabc.Distribution`` over :attr:`names`: independent N(0, 1) latents."""
        import pyabc

        return pyabc.Distribution(**{name: pyabc.RV("norm", 0.0, 1.0) for name in self.names})

    def values(self, par) -> dict[str, float]:
        """pyabc parameters (latents) -> ``{dotted key: value}`` in each key's unit."""
        from scipy.special import ndtr

        out = {}
        for name, key in zip(self.names, self.keys):
            dist, log = self._dists[key]
            u = min(max(float(ndtr(par[name])), 1e-12), 1.0 - 1e-12)
            x = float(dist.ppf(u))
            out[key] = math.exp(x) if log else x
        return out

    def internal(self, values: dict[str, float]) -> dict[str, float]:
        """``{dotted key: value}`` -> pyabc parameters (the inverse of :meth:`values`)."""
        from scipy.special import ndtri

        out = {}
        for name, key in zip(self.names, self.keys):
            dist, log = self._dists[key]
            out[name] = float(ndtri(dist.cdf(math.log(values[key]) if log else values[key])))
        return out


#: the proposal's covariance inflation over the population's (coverage of the posterior's tails)
GAUSSIAN_INFLATION = 1.2
#: the proposal's least variance per latent (the prior's is 1)
PROPOSAL_VARIANCE_FLOOR = 1e-3


def gaussian_proposal(inflation: float = GAUSSIAN_INFLATION):
    """pyabc's proposal between generations: ONE Gaussian fitted to the weighted population
    (mean and covariance, the covariance times ``inflation``), not a kernel per particle.

    In many dimensions a kernel mixture of a hundred particles is lumpy, and the importance
    weights (prior over proposal) leave a few particles with all of the weight (the
    effective sample size fell to 1-5 of 100 in three generations on the thesis's 20
    parameters). A single Gaussian over the latent N(0, I) prior matches it in every
    direction the data leave uninformed, so the weights stay even there; it covers the
    whole space, so the importance sampling stays exact."""
    from pyabc import Parameter
    from pyabc.transition import Transition

    class GaussianProposal(Transition):
        """One inflated Gaussian fitted to the weighted population (see :func:`gaussian_proposal`)."""

        def fit(self, X, w) -> None:
            from scipy import stats

            x = X.values
            w = np.asarray(w, float) / np.sum(w)
            mean = w @ x
            cov = np.atleast_2d(np.cov(x.T, aweights=w, ddof=0)) * inflation
            # a floor on each latent's variance (the prior's is 1): a direction the population has
            # collapsed onto (repeated particles) keeps a density off it, never a zero to divide by
            cov = cov + PROPOSAL_VARIANCE_FLOOR * np.eye(cov.shape[0])
            self.normal = stats.multivariate_normal(mean=mean, cov=cov)

        def rvs_single(self):
            # numpy's global generator, as pyabc's own transitions: the frozen distribution's own
            # generator travels pickled to every dask task and would give each task the same draw
            x = np.random.multivariate_normal(self.normal.mean, self.normal.cov)
            return Parameter(dict(zip(self.X.columns, np.atleast_1d(x))))

        def pdf(self, x):
            if hasattr(x, "keys") and not hasattr(x, "columns"):
                return float(self.normal.pdf(np.array([x[k] for k in self.X.columns])))
            return np.atleast_1d(self.normal.pdf(x[self.X.columns].to_numpy()))

    return GaussianProposal()


def prior_proposal():
    """pyabc's proposal drawing every generation from the prior itself (the latents' N(0, I)):
    each generation is ABC rejection at its epsilon, the weights stay equal (prior over
    proposal is 1) and the last population is the rejection posterior at the last epsilon.
    On many parameters an importance-weighted proposal (a kernel mixture, or one Gaussian)
    left one particle with all of the weight as the population concentrated (ESS 1 of 100
    on the thesis's 20 parameters); this one cannot."""
    from pyabc import Parameter
    from pyabc.transition import Transition

    class PriorProposal(Transition):
        """Independent draws from the N(0, I) latent prior (see :func:`prior_proposal`)."""

        def fit(self, X, w) -> None:
            self.dim = X.shape[1]

        def rvs_single(self):
            return Parameter(dict(zip(self.X.columns, np.random.standard_normal(len(self.X.columns)))))

        def pdf(self, x):
            from scipy import stats

            if hasattr(x, "keys") and not hasattr(x, "columns"):
                return float(np.prod(stats.norm.pdf([x[k] for k in self.X.columns])))
            return np.prod(stats.norm.pdf(x[self.X.columns].to_numpy()), axis=1)

    return PriorProposal()


PROPOSALS = {"prior": prior_proposal, "gaussian": gaussian_proposal}


@dataclass
class ConditionsModel:
    """pyabc's model: a particle's parameters -> the summary statistics of ``names``
    (picklable: it runs on the dask workers)."""

    space: ParameterSpace
    names: list[str]
    targets: TargetSet

    def __call__(self, par) -> dict[str, float]:
        """The statistics of one particle (a fresh noise realisation per particle)."""
        return simulate_conditions(self.space.values(par), self.names, self.targets)


@dataclass
class CalibrationRun:
    """What one ABC-SMC calibration gave.

    Attributes
    ----------
    label : str
        Which calibration (``main``, ``loco:<condition>``).
    posterior : Posterior
        Equally weighted draws (dotted keys, each key's unit).
    generations : list of dict
        Per generation: ``t``, ``epsilon``, ``accepted``, ``simulations``, ``acceptance``, ``ess``
        (effective sample size of its weights), ``wall_s``.
    wall_s : float
        Wall time of the calibration [s].
    conditions : list of str
        The conditions it ran.
    figures : list of str
        The figure ids its distance used.
    """

    label: str
    posterior: Posterior
    generations: list[dict]
    wall_s: float
    conditions: list[str]
    figures: list[str] = field(default_factory=list)

    @property
    def simulations(self) -> int:
        """Particles simulated over all generations."""
        return int(sum(g["simulations"] for g in self.generations))


def progress_line(label: str, gen: dict, done: int, total: int, elapsed: float) -> str:
    """One progress line: generation, epsilon, acceptance rate, elapsed and ETA (the remaining
    generations at the last one's pace, an underestimate as the acceptance falls)."""
    eta = gen["wall_s"] * (total - done)
    return (f"{label}: generation {done}/{total}  epsilon {gen['epsilon']:.3g}  acceptance "
            f"{gen['acceptance']:.3f} ({gen['accepted']}/{gen['simulations']})  ESS {gen['ess']:.0f}  "
            f"elapsed {elapsed:.0f} s  ETA {eta:.0f} s")


@contextmanager
def cluster(settings: Settings) -> Iterator[object | None]:
    """The dask client the settings ask for (None for ``workers=0`` without a scheduler)."""
    if settings.workers == 0 and settings.scheduler is None:
        yield None
        return
    import warnings

    from fogwind.production.engine import dask_client

    with warnings.catch_warnings():
        # a local cluster's scheduler finding another cluster's dashboard port taken says so; it has none
        warnings.filterwarnings("ignore", message="Port .* is already in use")
        with dask_client(settings.workers, settings.scheduler) as client:
            yield client


def _sampler(client, settings: Settings):
    from pyabc.sampler import DaskDistributedSampler, SingleCoreSampler

    if client is None:
        return SingleCoreSampler()
    return DaskDistributedSampler(client, batch_size=settings.batch_size)


def _resample(df, weights: np.ndarray, n: int, seed: int) -> np.ndarray:
    """Systematic resampling of a weighted population into ``n`` equally weighted rows."""
    w = np.asarray(weights, float)
    w = w / w.sum()
    u = (np.random.default_rng(seed).random() + np.arange(n)) / n
    idx = np.minimum(np.searchsorted(np.cumsum(w), u), len(w) - 1)
    return df.iloc[idx]


def calibrate(priors: dict[str, Prior], targets: TargetSet, distance: Distance, conditions: list[str],
              settings: Settings, *, client=None, label: str = "main", draws: int | None = None,
              progress: Callable[[str], None] | None = None) -> CalibrationRun:
    """Run ABC-SMC and return its resampled posterior.

    Parameters
    ----------
    priors : the calibrated parameters' priors (dotted key -> Prior).
    targets : the conditions' table (:func:`fogwind.tension.calibration_targets.thesis_targets`).
    distance : the distance the particles are accepted by.
    conditions : the conditions each particle runs (those the distance reads, and ``constant``
        for the sanity terms when it is a calibration condition).
    settings : population, generations, sampler (see :class:`Settings`).
    client : a ``distributed.Client`` (None: pyabc's single-core sampler in this process).
    label : the calibration's name in progress lines and records.
    draws : equally weighted draws to resample (default: the population, at least 1).
    progress : called with one line per generation (None: silent).
    """
    import pyabc

    settings.check()
    logging.getLogger("ABC").setLevel(logging.WARNING)
    space = ParameterSpace(priors)
    np.random.seed(settings.seed)
    abc = pyabc.ABCSMC(ConditionsModel(space, conditions, targets), space.pyabc_prior(), distance,
                       population_size=settings.population, sampler=_sampler(client, settings),
                       transitions=PROPOSALS[settings.proposal]())
    tmp = tempfile.TemporaryDirectory(prefix="fogwind-abc-") if settings.history_dir is None else nullcontext(None)
    with tmp as tmpdir:
        folder = Path(tmpdir) if tmpdir is not None else Path(settings.history_dir)
        folder.mkdir(parents=True, exist_ok=True)
        db = folder / f"abc_{re.sub(r'[^A-Za-z0-9_.-]+', '_', label)}.db"
        if db.exists():
            db.unlink()
        t0 = time.perf_counter()
        abc.new(f"sqlite:///{db}", {f.key: f.thesis for f in distance.figures})
        t = abc.initialize_components_before_run(minimum_epsilon=0.0, max_nr_populations=settings.generations,
                                                 min_acceptance_rate=settings.min_acceptance,
                                                 max_total_nr_simulations=np.inf, max_walltime=None,
                                                 min_eps_diff=0.0)
        gens: list[dict] = []
        while True:
            g0 = time.perf_counter()
            eps = float(abc.eps(t))
            ret = abc.run_generation(t=t)
            if not ret["successful"]:
                break
            pops = abc.history.get_all_populations()
            row = pops[pops["t"] == t].iloc[0]
            _, weights = abc.history.get_distribution(t=t)
            weights = np.asarray(weights, float) / np.sum(weights)
            gen = {"t": int(t), "epsilon": eps, "accepted": int(row["particles"]),
                   "simulations": int(row["samples"]), "acceptance": float(ret["acceptance_rate"]),
                   "ess": float(1.0 / np.sum(weights ** 2)), "wall_s": time.perf_counter() - g0}
            gens.append(gen)
            if progress is not None:
                progress(progress_line(label, gen, len(gens), settings.generations, time.perf_counter() - t0))
            if abc.check_terminate(t=t, acceptance_rate=ret["acceptance_rate"]):
                break
            if settings.max_wall_s is not None:
                grow = gens[-2]["simulations"] / gens[-1]["simulations"] if len(gens) > 1 else 1.0
                projected = gen["wall_s"] / min(1.0, grow)
                if time.perf_counter() - t0 + projected > settings.max_wall_s:
                    if progress is not None:
                        progress(f"{label}: stopping after generation {len(gens)}: the next (about {projected:.0f} s) "
                                 f"would end past the {settings.max_wall_s:.0f} s budget")
                    break
            t += 1
        df, w = abc.history.get_distribution()
        wall = time.perf_counter() - t0
    n = max(1, draws if draws is not None else settings.population)
    rows = _resample(df, w, n, settings.seed)
    values = np.array([[space.values(r)[k] for k in space.keys] for _, r in rows.iterrows()], float)
    provenance = {"calibration": f"ABC-SMC (pyabc {pyabc.__version__}), {label}, {settings.proposal} proposal",
                  "conditions": ", ".join(conditions),
                  "figures": ", ".join(f.id for f in distance.figures),
                  "orderings": ", ".join(c.id for c in distance.conclusions),
                  "population": str(settings.population), "generations": str(len(gens)),
                  "final_epsilon": f"{gens[-1]['epsilon']:.4g}" if gens else "nan",
                  "simulations": str(sum(g["simulations"] for g in gens)), "wall_s": f"{wall:.0f}"}
    return CalibrationRun(label, Posterior(space.keys, values, provenance), gens, wall, list(conditions),
                          [f.id for f in distance.figures])


def from_history(db: Path, priors: dict[str, Prior], distance: Distance, conditions: list[str], *,
                 label: str = "main", draws: int = MIN_DRAWS, seed: int = 1) -> CalibrationRun:
    """The calibration a pyabc history holds (its last complete generation), resampled as
    :func:`calibrate` does: a run stopped by hand, or one whose generations outran their
    budget, keeps what it had found. ``priors``, ``distance`` and ``conditions`` must be the
    run's own (the history stores latents ``p0, p1, ...`` in the priors' order)."""
    import pyabc

    path = Path(db)
    if not path.is_file():
        raise InputError(f"--from-history {path}: no such file")
    space = ParameterSpace(priors)
    history = pyabc.History(f"sqlite:///{path}")
    pops = history.get_all_populations()
    gens = []
    for _, row in pops[pops["t"] >= 0].iterrows():
        _, w = history.get_distribution(t=int(row["t"]))
        w = np.asarray(w, float) / np.sum(w)
        gens.append({"t": int(row["t"]), "epsilon": float(row["epsilon"]), "accepted": int(row["particles"]),
                     "simulations": int(row["samples"]), "acceptance": float(row["particles"] / row["samples"]),
                     "ess": float(1.0 / np.sum(w ** 2)), "wall_s": float(row["wall_time"])})
    if not gens:
        raise InputError(f"--from-history {path}: the history holds no complete generation")
    df, w = history.get_distribution()
    if sorted(df.columns) != sorted(space.names):
        raise InputError(f"--from-history {path}: its parameters ({len(df.columns)}) are not the model's priors "
                         f"({len(space.names)})")
    rows = _resample(df, w, draws, seed)
    values = np.array([[space.values(r)[k] for k in space.keys] for _, r in rows.iterrows()], float)
    wall = float(sum(g["wall_s"] for g in gens))
    provenance = {"calibration": f"ABC-SMC (pyabc {pyabc.__version__}), {label}, from its history {path.name}",
                  "conditions": ", ".join(conditions), "figures": ", ".join(f.id for f in distance.figures),
                  "orderings": ", ".join(c.id for c in distance.conclusions),
                  "population": str(gens[-1]["accepted"]), "generations": str(len(gens)),
                  "final_epsilon": f"{gens[-1]['epsilon']:.4g}", "final_ess": f"{gens[-1]['ess']:.0f}",
                  "simulations": str(sum(g["simulations"] for g in gens)), "wall_s": f"{wall:.0f}"}
    return CalibrationRun(label, Posterior(space.keys, values, provenance), gens, wall, list(conditions),
                          [f.id for f in distance.figures])


def _draw_stats(job: tuple) -> dict[str, float]:
    values, names, targets, i, salt, analog_gain = job
    return simulate_conditions(values, names, targets, seed_offset=run_seed({**values, f"draw {salt}": float(i)}),
                               analog_gain=analog_gain)


def predictive(posterior: Posterior, conditions: list[str], targets: TargetSet, *, client=None, salt: str = "",
               analog_gain: float | str | None = None,
               progress: Callable[[int, int], None] | None = None) -> dict[str, np.ndarray]:
    """The posterior predictive: every condition of ``conditions`` run once per draw, each
    draw on its own noise realisation (``salt`` makes another set); statistic key ->
    per-draw values (NaN: diverged). ``analog_gain``: the analog feedforward's potentiometer
    (a number, ``"tune"``: commissioned per draw, or None: the model's; see
    :func:`fogwind.tension.calibration_targets.simulate_conditions`)."""
    jobs = [(posterior.draw(i), list(conditions), targets, i, salt, analog_gain) for i in range(len(posterior))]
    if client is None:
        rows = []
        for k, job in enumerate(jobs, start=1):
            rows.append(_draw_stats(job))
            if progress is not None:
                progress(k, len(jobs))
    else:
        from distributed import as_completed

        futures = client.map(_draw_stats, jobs, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        rows = [None] * len(jobs)
        for k, fut in enumerate(as_completed(futures), start=1):
            rows[index[fut.key]] = fut.result()
            if progress is not None:
                progress(k, len(jobs))
    keys = list(rows[0])
    return {k: np.array([r[k] for r in rows], float) for k in keys}


def prior_draws(priors: dict[str, Prior], n: int, seed: int) -> Posterior:
    """``n`` independent draws of the priors (a reference table's parameters)."""
    rng = np.random.default_rng(seed)
    keys = list(priors)
    return Posterior(keys, np.column_stack([priors[k].sample(rng, n) for k in keys]),
                     {"calibration": f"{n} prior draws, seed {seed}"})


def parameter_free(priors: dict[str, Prior], conditions: list[str], targets: TargetSet, seed: int = 0) -> list[str]:
    """The conditions no calibrated parameter changes: their statistics are bit-identical at
    two different prior draws on the same noise (the noise records without fiber, today).
    A calibration need not run them per particle; their figures are inputs or predictions."""
    a, b = (prior_draws(priors, 2, seed).draw(i) for i in (0, 1))
    free = []
    for name in conditions:
        sa = simulate_conditions(a, [name], targets, seed_offset=SEED_PROBE)
        sb = simulate_conditions(b, [name], targets, seed_offset=SEED_PROBE)
        keys = targets.condition(name).keys()
        if all(sa[k] == sb[k] for k in keys):
            free.append(name)
    return free


#: the noise realisation :func:`parameter_free` compares on
SEED_PROBE = 7


@dataclass
class RejectionRun:
    """A leave-one-condition-out calibration by ABC rejection on a shared reference table.

    Attributes
    ----------
    label : str
        ``loco:<condition>``.
    posterior : Posterior
        The accepted draws (equally weighted).
    epsilon : float
        The largest accepted distance.
    figures : list of str
        The figure ids the distance used.
    """

    label: str
    posterior: Posterior
    epsilon: float
    figures: list[str]


def reject(table: Posterior, stats: dict[str, np.ndarray], distance: Distance, keep: int, label: str) -> RejectionRun:
    """ABC rejection: the ``keep`` draws of ``table`` (with their statistics ``stats``) nearest
    by ``distance``."""
    n = len(table)
    d = np.array([distance({k: float(v[i]) for k, v in stats.items()}) for i in range(n)])
    order = np.argsort(d, kind="stable")[:max(1, min(keep, n))]
    post = Posterior(table.keys, table.draws[order], {"calibration": f"ABC rejection, {len(order)} of {n} prior draws"})
    return RejectionRun(label, post, float(d[order[-1]]), [f.id for f in distance.figures])

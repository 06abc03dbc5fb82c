"""A unit model's uncertainty: the priors of its calibrated parameters and its posterior draws.

This module is the one home of both file formats; the calibration (which writes the
posterior), the validation page, ``reproduce control`` and ``yield`` (which draw machines
from it) all read and write through it.

Priors live in the model file's ``[priors]`` table, one entry per calibrated parameter,
keyed by the dotted key :meth:`fogwind.tension.simulate.Scenario.with_values` takes
(tables ``plant``, ``controller``, ``noise``, ``sensors``, ``disturbances``, ``profile``)::

    [priors."plant.coulomb_friction_N"]
    dist = "loguniform"     # uniform | loguniform (low, high) | normal | lognormal (mean, std)
    low = 0.005
    high = 0.08
    unit = "N"
    source = "assumed: brush friction of a small DC motor, 0.5-8 gf at the dancer"

For ``lognormal``, ``mean`` is the median and ``std`` the standard deviation of the
natural log. ``normal`` and ``lognormal`` may carry ``low``/``high`` as hard bounds
(truncation).

The posterior is a CSV file beside the model file, ``<model>_posterior.csv``: ``#``
comment lines on top (``# key: value``, the calibration's provenance: conditions fitted,
population, generations, final epsilon, date, fogwind version), then a header row of dotted
keys and one row per draw. Draws are equally weighted (the calibration resamples its
weighted population before writing), so a median or an interval is taken over rows.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from fogwind.config import StrictModel
from fogwind.errors import InputError

DISTRIBUTIONS = ("uniform", "loguniform", "normal", "lognormal")
POSTERIOR_SUFFIX = "_posterior.csv"


class Prior(StrictModel):
    """One calibrated parameter's prior: its distribution, unit and where it comes from."""

    dist: Literal["uniform", "loguniform", "normal", "lognormal"] = Field(
        description="uniform / loguniform on [low, high]; normal / lognormal with mean and std")
    low: float | None = Field(None, description="lower bound (uniform, loguniform; a truncation otherwise)")
    high: float | None = Field(None, description="upper bound (uniform, loguniform; a truncation otherwise)")
    mean: float | None = Field(None, description="normal: mean; lognormal: median")
    std: float | None = Field(None, gt=0, description="normal: std; lognormal: std of the natural log")
    unit: str = Field("", description="the parameter's unit (SI as in the model's table)")
    source: str = Field(min_length=1, description="where the prior comes from: thesis line, physics, or 'assumed: ...'")

    @model_validator(mode="after")
    def _complete(self) -> "Prior":
        if self.dist in ("uniform", "loguniform"):
            if self.low is None or self.high is None or not self.low < self.high:
                raise ValueError(f"{self.dist} needs low < high")
            if self.dist == "loguniform" and self.low <= 0:
                raise ValueError("loguniform needs low > 0")
        else:
            if self.mean is None or self.std is None:
                raise ValueError(f"{self.dist} needs mean and std")
            if self.dist == "lognormal" and self.mean <= 0:
                raise ValueError("lognormal needs mean (the median) > 0")
        return self

    def bounds(self) -> tuple[float, float]:
        """The support [low, high] (infinite where the prior has no bound)."""
        return (-math.inf if self.low is None else self.low, math.inf if self.high is None else self.high)

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """``n`` independent draws (truncated distributions by rejection)."""
        out = np.empty(0)
        lo, hi = self.bounds()
        while out.size < n:
            if self.dist == "uniform":
                x = rng.uniform(lo, hi, n)
            elif self.dist == "loguniform":
                x = np.exp(rng.uniform(math.log(lo), math.log(hi), n))
            elif self.dist == "normal":
                x = rng.normal(self.mean, self.std, n)
            else:
                x = np.exp(rng.normal(math.log(self.mean), self.std, n))
            out = np.concatenate([out, x[(x >= lo) & (x <= hi)]])
        return out[:n]

    def contains(self, value: float) -> bool:
        """Whether ``value`` lies in the prior's support."""
        lo, hi = self.bounds()
        return lo <= value <= hi and (self.dist not in ("loguniform", "lognormal") or value > 0)

    def describe(self) -> str:
        """A short text: ``loguniform [0.005, 0.08] N``."""
        if self.dist in ("uniform", "loguniform"):
            text = f"{self.dist} [{self.low:g}, {self.high:g}]"
        else:
            text = f"{self.dist} {self.mean:g} +- {self.std:g}"
        return f"{text} {self.unit}".rstrip()


def parse_priors(table: object, source: str, name: str = "priors") -> dict[str, Prior]:
    """The ``[priors]`` table of a model file (``source`` names it in messages; ``name``: the
    table's name, ``uncertainty`` for :func:`parse_uncertainty`)."""
    from fogwind.config import validate

    if not isinstance(table, dict):
        raise InputError(f"{source}: {name}: must be a table of [{name}.\"table.key\"] entries")
    priors = {}
    for key, entry in table.items():
        if "." not in key or not isinstance(entry, dict):
            raise InputError(f"{source}: {name}.{key}: expected [{name}.\"table.key\"] with dist, bounds and source")
        priors[key] = validate(Prior, entry, f"{source}: {name}.\"{key}\"")
    return priors


@dataclass
class Posterior:
    """Equally weighted posterior draws of a model's calibrated parameters.

    Attributes
    ----------
    keys : list of str
        The dotted keys (columns).
    draws : numpy.ndarray
        Shape ``(n_draws, len(keys))``, in each key's unit.
    provenance : dict of str to str
        The calibration's header lines (``# key: value``).
    """

    keys: list[str]
    draws: np.ndarray
    provenance: dict[str, str] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.draws.shape[0])

    def draw(self, i: int) -> dict[str, float]:
        """Draw ``i`` as ``{dotted key: value}`` (what ``Scenario.with_values`` takes)."""
        return {k: float(v) for k, v in zip(self.keys, self.draws[i])}

    def median(self) -> dict[str, float]:
        """The per-parameter posterior median."""
        return {k: float(v) for k, v in zip(self.keys, np.median(self.draws, axis=0))}

    def interval(self, level: float = 0.9) -> dict[str, tuple[float, float]]:
        """The central ``level`` interval of each parameter (equal tails)."""
        lo, hi = np.quantile(self.draws, [(1 - level) / 2, (1 + level) / 2], axis=0)
        return {k: (float(a), float(b)) for k, a, b in zip(self.keys, lo, hi)}

    def subsample(self, n: int, seed: int = 0) -> "Posterior":
        """``n`` draws without replacement (all of them when ``n >= len(self)``), reproducibly."""
        if n >= len(self):
            return self
        idx = np.sort(np.random.default_rng(seed).choice(len(self), size=n, replace=False))
        return Posterior(self.keys, self.draws[idx], dict(self.provenance))


def posterior_path(model_file: Path) -> Path:
    """Where a model file's posterior lives: ``<stem>_posterior.csv`` beside it."""
    return model_file.with_name(model_file.stem + POSTERIOR_SUFFIX)


def write_provenance_csv(path: Path, provenance: dict[str, str], rows) -> None:
    """Write ``# key: value`` provenance lines, then ``rows`` (header first) as CSV: the layout
    of the posterior file and of the calibration's predictive file."""
    buf = io.StringIO()
    for k, v in provenance.items():
        buf.write(f"# {k}: {v}\n")
    csv.writer(buf, lineterminator="\n").writerows(rows)
    Path(path).write_text(buf.getvalue(), encoding="utf-8")


def read_provenance_csv(path: Path) -> tuple[dict[str, str], list[list[str]], int]:
    """(provenance, CSV rows, index of the header line) of a file :func:`write_provenance_csv`
    wrote; an unreadable file is one InputError naming it."""
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc.__class__.__name__}") from None
    provenance, first = {}, len(lines)
    for i, line in enumerate(lines):
        if not line.startswith("#"):
            first = i
            break
        k, _, v = line[1:].partition(":")
        provenance[k.strip()] = v.strip()
    return provenance, list(csv.reader(lines[first:])), first


def write_posterior(path: Path, posterior: Posterior) -> None:
    """Write ``posterior`` as the CSV format above (provenance lines first)."""
    write_provenance_csv(path, posterior.provenance,
                         [posterior.keys, *([repr(float(x)) for x in row] for row in posterior.draws)])


def read_posterior(path: Path) -> Posterior:
    """Read a posterior CSV; a malformed file is one InputError naming the file and line."""
    path = Path(path)
    provenance, rows, first = read_provenance_csv(path)
    if not rows or not rows[0]:
        raise InputError(f"{path}: no header row of parameter keys")
    keys = rows[0]
    values = []
    for n, row in enumerate(rows[1:], start=first + 2):
        if len(row) != len(keys):
            raise InputError(f"{path}: line {n}: {len(row)} values, the header has {len(keys)} keys")
        try:
            values.append([float(x) for x in row])
        except ValueError:
            raise InputError(f"{path}: line {n}: not a number") from None
    if not values:
        raise InputError(f"{path}: no draws")
    draws = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(draws)):
        raise InputError(f"{path}: a draw is not finite")
    return Posterior(keys, draws, provenance)


def load_posterior(model_file: Path) -> Posterior | None:
    """The posterior beside ``model_file`` (None when the model has none)."""
    path = posterior_path(model_file)
    return read_posterior(path) if path.is_file() else None


# --- the machines a conclusion must hold across --------------------------------------------

#: where a set of machine draws took its calibrated parameters from
DRAW_SOURCES = ("posterior", "prior predictive", "nominal")


def parse_uncertainty(table: object, source: str) -> dict[str, Prior]:
    """The ``[uncertainty]`` table of a model file: the spreads the posterior does not cover,
    each entry as in ``[priors]`` (dotted key, distribution, unit, source)."""
    return parse_priors(table, source, "uncertainty")


@dataclass
class MachineDraws:
    """The machines a study runs: one row of values per draw, dotted keys as
    ``Scenario.with_values`` takes them.

    Attributes
    ----------
    draws : Posterior
        The values: the calibrated parameters (``source``) then the extra spreads.
    source : str
        One of :data:`DRAW_SOURCES`: the posterior file's draws, the ``[priors]`` sampled
        (no posterior file: a prior-predictive study), or neither (the nominal model with
        the extra spreads only).
    origin : str
        The file the calibrated columns came from (the posterior or the model file).
    extra : dict of str to Prior
        The ``[uncertainty]`` entries drawn beside them.
    covered : list of str
        ``[uncertainty]`` keys the posterior (or the priors) already carry: taken from there.
    seed : int
        The seed of the subsample and of every sampled column.
    model_file : str
        The model file (its ``[uncertainty]`` table named in messages).
    """

    draws: Posterior
    source: str
    origin: str
    extra: dict[str, Prior]
    covered: list[str]
    seed: int
    model_file: str = ""

    def __len__(self) -> int:
        return len(self.draws)

    def draw(self, i: int) -> dict[str, float]:
        """Draw ``i`` as ``{dotted key: value}``."""
        return self.draws.draw(i)

    def calibrated_keys(self) -> list[str]:
        """The keys that came from the posterior or the priors."""
        return [k for k in self.draws.keys if k not in self.extra]

    def parts(self, i: int = 0) -> list[tuple[dict[str, float], str]]:
        """Draw ``i`` split by where its columns come from: ``[(calibrated values, the
        posterior or priors file), (extra values, "<model> [uncertainty]")]``, so that a key a
        model cannot take is named with the file that holds it."""
        values = self.draw(i)
        return [({k: v for k, v in values.items() if k not in self.extra}, self.origin),
                ({k: v for k, v in values.items() if k in self.extra}, f"{self.model_file} [uncertainty]")]

    def describe(self) -> dict:
        """A JSON-ready account: source, file, draws, seed, the keys and the extra spreads."""
        return {"source": self.source, "file": self.origin, "draws": len(self), "seed": self.seed,
                "calibrated_keys": self.calibrated_keys(),
                "extra": [{"key": k, "prior": p.describe(), "source": p.source} for k, p in self.extra.items()],
                "covered_by_calibration": list(self.covered)}


def _stream(seed: int, key: str) -> np.random.Generator:
    """A generator of its own per (seed, key): adding or removing a key moves no other column."""
    import zlib

    return np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(zlib.crc32(key.encode()),)))


def machine_draws(model_file: Path, n: int, seed: int, *, priors: dict[str, Prior],
                  uncertainty: dict[str, Prior]) -> MachineDraws:
    """``n`` machines of the model at ``model_file``: its posterior's draws (a seeded
    subsample; all of them when it has fewer than ``n``), else ``n`` draws of its
    ``priors`` (labelled prior predictive), else none; and beside them each ``uncertainty``
    entry the former do not carry, drawn ``n`` times (seeded per key)."""
    if n < 1:
        raise InputError(f"--draws {n}: must be 1 or more")
    posterior = load_posterior(model_file)
    if posterior is not None:
        base, source, origin = posterior.subsample(n, seed), "posterior", str(posterior_path(model_file))
    elif priors:
        cols = [priors[k].sample(_stream(seed, k), n) for k in priors]
        base = Posterior(list(priors), np.column_stack(cols), {})
        source, origin = "prior predictive", f"{model_file} [priors]"
    else:
        base, source, origin = Posterior([], np.empty((n, 0)), {}), "nominal", str(model_file)
    m = len(base)
    extra = {k: p for k, p in uncertainty.items() if k not in base.keys}
    covered = [k for k in uncertainty if k in base.keys]
    cols = [base.draws] + [p.sample(_stream(seed, k), m)[:, None] for k, p in extra.items()]
    draws = Posterior([*base.keys, *extra], np.hstack(cols) if cols else np.empty((m, 0)), dict(base.provenance))
    return MachineDraws(draws, source, origin, extra, covered, int(seed), str(model_file))

"""What a reproduced figure is worth: input, fitted or predicted, and how it holds on hold-out seeds.

The fit of the thesis model (``tension/models/thesis_fit.toml``, written beside the fit
study, removed: the model is now calibrated by ``studies/calibrate_thesis.py`` and judged
by :mod:`fogwind.tension.predictive` on held-out conditions) names its fitted parameters, the thesis figures it was
fitted to and the noise seeds it saw. Every figure the reproductions print has an id
(``chapter4.constant``, ``section4.3.pid_constant.avg``, ...) and one kind:

``input``      set from a thesis measurement;
``fitted``     a target of the fit (agreement by construction);
``predicted``  used by no fit.

A figure is judged on the hold-out seeds (never fitted): its mean there within
:data:`TOLERANCE` of the thesis's. A thesis conclusion (an ordering of two figures) counts
as reproduced only where it holds on at least ``holdout_needed`` of the hold-out seeds.
A fitted target the fit did not reach is listed in the record's ``missed`` (and reported
as not reproduced): the record has to say which, and the tests hold it to it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field

from fogwind.config import StrictModel, read_toml, validate

TOLERANCE = 0.25
KINDS = ("input", "fitted", "predicted")


class FitRecord(StrictModel):
    """The content of a model's ``*_fit.toml``."""

    fit_seeds: list[int] = Field(min_length=1)
    holdout_seeds: tuple[int, int] = Field(description="first and last hold-out seed offset")
    holdout_needed: int = Field(gt=0)
    parameters: dict[str, str]
    figures: dict[str, Literal["input", "fitted", "predicted"]]
    missed: list[str] = Field(default_factory=list,
                              description="fitted targets the fit did not reach on the hold-out seeds")

    @property
    def holdout(self) -> list[int]:
        """The hold-out seed offsets, first to last."""
        return list(range(self.holdout_seeds[0], self.holdout_seeds[1] + 1))

    def kind(self, figure_id: str) -> str:
        """The figure's kind; a figure the record does not list is ``predicted`` only if no
        fit could have seen it, so an unlisted id is an error."""
        if figure_id not in self.figures:
            raise KeyError(f"figure {figure_id!r} is not classified in the fit record")
        return self.figures[figure_id]

    def counts(self) -> dict[str, int]:
        """Fitted parameters against fitted targets (and the other kinds)."""
        out = {"fitted_parameters": len(self.parameters)}
        for k in KINDS:
            out[f"{k}_figures"] = sum(v == k for v in self.figures.values())
        return out


def fitted_values(record: FitRecord, model: str = "thesis", conditions: str = "chapter4") -> dict[str, float]:
    """The value each fitted parameter has now: ``profile.*`` keys from the thesis cases'
    ``conditions`` file, the others from the unit model ``model`` (its machine profile)."""
    from fogwind.config import read_toml
    from fogwind.tension.simulate import conditions_path
    from fogwind.tension.unit_model import load_unit_model

    tables = {"profile": read_toml(conditions_path(conditions)).get("profile", {})}
    tables.update(load_unit_model(model).model_dump())
    out = {}
    for key in record.parameters:
        node = tables
        for part in key.split("."):
            node = node[part]
        out[key] = float(node)
    return out


def fit_record_path(model: str = "thesis") -> Path:
    """The fit record of the unit model ``model`` (``tension/models/<model>_fit.toml``)."""
    return Path(str(resources.files("fogwind.tension") / "models" / f"{model}_fit.toml"))


@lru_cache(maxsize=4)
def load_fit_record(model: str = "thesis") -> FitRecord:
    path = fit_record_path(model)
    return validate(FitRecord, read_toml(path), str(path))


@dataclass
class FigureCheck:
    """One reproduced figure: the thesis's value, ours on the shipped seed (0), on the fit
    seeds and on the hold-out seeds."""

    id: str
    thesis: float | None
    value: float
    fit_seed_values: list[float]
    holdout_values: list[float]
    kind: str

    def to_json(self) -> dict:
        h = np.asarray(self.holdout_values, float)
        within = None if self.thesis is None else [bool(abs(v / self.thesis - 1.0) <= TOLERANCE) for v in h]
        mean = float(h.mean()) if h.size else float("nan")
        return {"id": self.id, "kind": self.kind, "thesis": self.thesis, "value": self.value,
                "fit_seeds_mean": float(np.mean(self.fit_seed_values)) if self.fit_seed_values else None,
                "holdout_mean": mean, "holdout_min": float(h.min()) if h.size else None,
                "holdout_max": float(h.max()) if h.size else None,
                "holdout_within_tolerance": None if within is None else int(sum(within)),
                "holdout_n": int(h.size),
                "within_tolerance": None if self.thesis is None else bool(abs(mean / self.thesis - 1.0) <= TOLERANCE)}


@dataclass
class ConclusionCheck:
    """A thesis conclusion ``a < b`` per seed: on the shipped seed, the fit seeds and the
    hold-out seeds; reproduced where it holds on enough hold-out seeds."""

    id: str
    text: str
    kind: str
    shipped: bool
    fit_seed_holds: list[bool]
    holdout_holds: list[bool]
    needed: int

    @property
    def reproduced(self) -> bool:
        """It holds on at least ``needed`` of the hold-out seeds."""
        return sum(self.holdout_holds) >= self.needed

    def to_json(self) -> dict:
        return {"id": self.id, "text": self.text, "kind": self.kind, "holds_shipped_seed": self.shipped,
                "holds_fit_seeds": int(sum(self.fit_seed_holds)), "fit_seeds_n": len(self.fit_seed_holds),
                "holds_holdout_seeds": int(sum(self.holdout_holds)), "holdout_n": len(self.holdout_holds),
                "holdout_needed": self.needed, "reproduced": self.reproduced}


def seed_sets(record: FitRecord) -> tuple[list[int], list[int]]:
    """(fit seeds, hold-out seeds) as seed offsets."""
    return list(record.fit_seeds), record.holdout

"""The calibration's predictions and what they reproduce: ``fogwind reproduce validation``.

The calibration (``studies/calibrate_thesis.py``, :mod:`fogwind.tension.calibration`)
ships beside the model file ``tension/models/<model>.toml``:

* ``<model>_posterior.csv``: the posterior draws (:mod:`fogwind.tension.uncertainty`);
* ``<model>_predictive.csv``: per calibration and per draw, the summary statistics of every
  condition (:mod:`fogwind.tension.calibration_targets`) run at that draw on fresh noise.
  ``#`` provenance lines on top (``# key: value``), then a header ``calibration,draw,<keys>``
  and one row per draw. Calibrations: ``main`` (fitted on the ``fit`` conditions) and
  ``loco:<condition>`` (fitted on every other condition: the leave-one-condition-out table).

This module judges them, fast and deterministically (nothing is simulated here):

* a **figure** is reproduced when the thesis value lies in the posterior-predictive 90 %
  interval and that interval is no wider than +-25 % of the thesis value (width <= 0.5 x
  thesis);
* a **conclusion** (an ordering) is reproduced when it holds in at least 90 % of the draws.

Predictions are the ``predict`` conditions' figures and every conclusion that compares one
(from ``main``), and every figure and conclusion from the calibration that left its condition
out (names ``loco:<id>``). Targets are what the main calibration consumed: its figures and
orderings, and the figures a model input was solved one-to-one against.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from fogwind.errors import InputError
from fogwind.tension.calibration_targets import (
    ANALOG_GAIN_KEY, ANALOG_TUNING_CONDITION, CONCLUSION_SHARE, MISSING_MECHANISM, TOLERANCE, Conclusion, Figure,
    TargetSet, thesis_targets,
)
from fogwind.tension.uncertainty import read_provenance_csv, write_provenance_csv

PREDICTIVE_SUFFIX = "_predictive.csv"
MAIN = "main"
LOCO_PREFIX = "loco:"


def predictive_path(model_file: Path) -> Path:
    """Where a model file's predictive draws live: ``<stem>_predictive.csv`` beside it."""
    return model_file.with_name(model_file.stem + PREDICTIVE_SUFFIX)


@dataclass
class PredictiveDraws:
    """Per calibration, the per-draw summary statistics of every condition.

    Attributes
    ----------
    calibrations : dict
        Calibration label (``main``, ``loco:<condition>``) -> statistic key -> per-draw values [g]
        (NaN where the run diverged).
    provenance : dict of str to str
        The calibration's header lines (``# key: value``).
    """

    calibrations: dict[str, dict[str, np.ndarray]]
    provenance: dict[str, str] = field(default_factory=dict)


def write_predictive(path: Path, draws: PredictiveDraws) -> None:
    """Write ``draws`` in the CSV format above (values to 6 significant digits)."""
    keys = sorted({k for stats in draws.calibrations.values() for k in stats})
    rows = [["calibration", "draw", *keys]]
    for label, stats in draws.calibrations.items():
        n = len(next(iter(stats.values())))
        rows += [[label, i, *(f"{float(stats[k][i]):.6g}" if k in stats else "nan" for k in keys)] for i in range(n)]
    write_provenance_csv(path, draws.provenance, rows)


def read_predictive(path: Path) -> PredictiveDraws:
    """Read a predictive CSV; a malformed file is one InputError naming the file and line."""
    path = Path(path)
    provenance, rows, first = read_provenance_csv(path)
    if not rows or rows[0][:2] != ["calibration", "draw"]:
        raise InputError(f"{path}: line {first + 1}: expected the header calibration,draw,<statistic keys>")
    keys = rows[0][2:]
    acc: dict[str, list[list[float]]] = {}
    for n, row in enumerate(rows[1:], start=first + 2):
        if len(row) != len(keys) + 2:
            raise InputError(f"{path}: line {n}: {len(row)} fields, the header has {len(keys) + 2}")
        try:
            acc.setdefault(row[0], []).append([float(x) for x in row[2:]])
        except ValueError:
            raise InputError(f"{path}: line {n}: not a number") from None
    if not acc:
        raise InputError(f"{path}: no draws")
    cal = {label: {k: np.asarray(vals, float)[:, j] for j, k in enumerate(keys)} for label, vals in acc.items()}
    return PredictiveDraws(cal, provenance)


# ------------------------------------------------------------------ judging
def _quantiles(x: np.ndarray) -> tuple[float, float, float]:
    """(5 %, median, 95 %) with a diverged draw (NaN) counted as infinitely large."""
    x = np.where(np.isfinite(x), x, np.inf)
    lo, med, hi = np.quantile(x, [0.05, 0.5, 0.95], method="inverted_cdf")
    return float(lo), float(med), float(hi)


def _sig(v: float) -> float:
    """``v`` to 6 significant digits (parameters span 1e-6 to 1e4 in their units)."""
    return float(f"{v:.6g}")


def _num(v: float) -> float | None:
    return None if not math.isfinite(v) else round(v, 5)


def figure_row(fig: Figure, stats: dict[str, np.ndarray], name: str | None = None) -> dict[str, Any]:
    """One figure judged on per-draw statistics: median, 90 % interval, the share of draws within
    the tolerance of the thesis, and whether it is reproduced (thesis inside the interval, the
    interval no wider than +-TOLERANCE of the thesis)."""
    x = stats[fig.key]
    lo, med, hi = _quantiles(x)
    inside = lo <= fig.thesis <= hi
    narrow = (hi - lo) <= 2.0 * TOLERANCE * fig.thesis
    share = float(np.mean(np.abs(np.where(np.isfinite(x), x, np.inf) / fig.thesis - 1.0) <= TOLERANCE))
    return {"name": name or fig.id, "kind": "figure", "condition": fig.condition, "thesis": fig.thesis,
            "median": _num(med), "interval_90": [_num(lo), _num(hi)], "holds_fraction": round(share, 4),
            "reproduced": bool(inside and narrow)}


def conclusion_row(c: Conclusion, stats: dict[str, np.ndarray], figures: dict[str, Figure],
                   name: str | None = None, condition: str | None = None) -> dict[str, Any]:
    """One ordering judged on per-draw statistics: the ratio a / b (median, 90 % interval, the
    thesis's where it gives both numbers), the share of draws it holds in, reproduced at
    :data:`CONCLUSION_SHARE`."""
    a, b = c.values(stats)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.broadcast_to(a / b, np.broadcast(a, b).shape).astype(float)
    lo, med, hi = _quantiles(ratio)
    share = float(np.mean(c.holds(stats)))
    ratio_thesis = c.thesis_ratio(figures)
    return {"name": name or c.id, "kind": "conclusion", "condition": condition or ", ".join(sorted(c.conditions())),
            "thesis": None if ratio_thesis is None else round(ratio_thesis, 4), "median": _num(med),
            "interval_90": [_num(lo), _num(hi)], "holds_fraction": round(share, 4),
            "reproduced": bool(share >= CONCLUSION_SHARE)}


def main_predictions(targets: TargetSet, stats: dict[str, np.ndarray]) -> list[dict[str, Any]]:
    """The main calibration's predictions: the ``predict`` conditions' figures and the
    conclusions comparing a ``predict`` condition."""
    figs = {f.id: f for f in targets.figures}
    predict = set(targets.condition_names("predict"))
    rows = [figure_row(f, stats) for f in targets.figures if f.condition in predict]
    rows += [conclusion_row(c, stats, figs) for c in targets.conclusions if c.conditions() & predict]
    return rows


def loco_predictions(targets: TargetSet, draws: dict[str, dict[str, np.ndarray]]) -> list[dict[str, Any]]:
    """The leave-one-condition-out rows: each figure from the calibration that left its condition
    out, each conclusion once per condition it compares, from the calibration without that one
    (figures consumed by a solved input are not predictions and are skipped)."""
    figs = {f.id: f for f in targets.figures}
    rows = []
    for cond in targets.condition_names():
        stats = draws.get(LOCO_PREFIX + cond)
        if stats is None:
            continue
        rows += [figure_row(f, stats, LOCO_PREFIX + f.id) for f in targets.figures
                 if f.condition == cond and f.solved_by is None]
        rows += [conclusion_row(c, stats, figs, LOCO_PREFIX + c.id, cond) for c in targets.conclusions
                 if cond in c.conditions()]
    return rows


def target_rows(targets: TargetSet, stats: dict[str, np.ndarray], free: frozenset[str] = frozenset()) -> list[dict[str, Any]]:
    """What the main calibration consumed, judged on its own posterior predictive (agreement
    here is by construction, not evidence): its figures and orderings, and the figures a model
    input was solved against (``consumed_by`` names the solve). ``free``: conditions no
    calibrated parameter changes (the calibration left them out; their figures are consumed
    only where an input was solved against them)."""
    rows = []
    for f in targets.figures:
        if targets.role(f.condition) != "fit" or (f.condition in free and f.solved_by is None):
            continue
        row = figure_row(f, stats)
        row["tolerance"] = f.tolerance
        row["consumed_by"] = "calibration" if f.solved_by is None else f"solved: {f.solved_by}"
        rows.append(row)
    figs = {f.id: f for f in targets.figures}
    for c in targets.calibration_conclusions(exclude=free):
        row = conclusion_row(c, stats, figs)
        row["tolerance"] = None
        row["consumed_by"] = "calibration"
        rows.append(row)
    return rows


def model_value(key: str, model: str | Path = "thesis") -> float:
    """The value a dotted key has in the shipped model (``profile.*`` from the chapter-4 conditions)."""
    from fogwind.config import read_toml
    from fogwind.tension.simulate import conditions_path
    from fogwind.tension.unit_model import load_unit_model

    tables = {"profile": read_toml(conditions_path("chapter4")).get("profile", {})}
    tables.update(load_unit_model(model).model_dump())
    node: Any = tables
    for part in key.split("."):
        node = node[part]
    return float(node)


def parameter_rows(model: str | Path = "thesis", main: dict[str, np.ndarray] | None = None) -> list[dict[str, Any]]:
    """Each calibrated parameter (prior, source, posterior median and 90 % interval), each
    input solved one-to-one against a thesis figure (its value; no prior), and the analog
    feedforward's gain as commissioned per draw (``main``: the main predictive's statistics)."""
    from fogwind.tension.unit_model import model_posterior, model_priors

    priors = model_priors(model)
    post = model_posterior(model)
    if post is None:
        raise InputError(f"model {model}: no posterior beside it (run studies/calibrate_thesis.py --ship)")
    med, iv = post.median(), post.interval(0.9)
    rows = []
    for key, p in priors.items():
        if key not in med:
            raise InputError(f"model {model}: [priors] {key} is not in the shipped posterior (re-run the calibration)")
        rows.append({"name": key, "source": p.source, "prior": p.describe(), "median": _sig(med[key]),
                     "interval_90": [_sig(iv[key][0]), _sig(iv[key][1])]})
    for f in thesis_targets().figures:
        if f.solved_by is not None:
            v = model_value(f.solved_by, model)
            rows.append({"name": f.solved_by, "source": f"solved one-to-one against {f.id} ({f.source})",
                         "prior": None, "median": v, "interval_90": [v, v]})
    gains = None if main is None else main.get("commissioning.analog_gain")
    if gains is not None and np.isfinite(gains).any():
        lo, med, hi = np.quantile(gains[np.isfinite(gains)], [0.05, 0.5, 0.95])
        rows.append({"name": ANALOG_GAIN_KEY,
                     "source": "commissioned per posterior draw by the thesis's rule (4.3.3: the potentiometer set "
                               f"for the least tension transients, on {ANALOG_TUNING_CONDITION}); fitted to nothing",
                     "prior": None, "median": round(float(med), 4),
                     "interval_90": [round(float(lo), 4), round(float(hi), 4)]})
    return rows


def coil_rows(targets: TargetSet, stats: dict[str, np.ndarray]) -> list[dict[str, Any]]:
    """Per condition with a coil-side measure: what the load cell reads beside what the coil
    receives (raw and 50 ms averaged std [g]), as posterior-predictive (median, 5 %, 95 %)."""
    rows = []
    for c in targets.conditions:
        if "coil" not in c.measures:
            continue
        row: dict[str, Any] = {"condition": c.name, "role": c.role}
        for m in ("raw", "avg", "coil", "coil_avg"):
            lo, med, hi = _quantiles(stats[f"{c.name}.{m}"])
            row[m] = [_num(med), _num(lo), _num(hi)]
        rows.append(row)
    return rows


@dataclass
class ValidationResult:
    """The validation table: parameters, consumed targets, predictions and their counts
    (``coil``: the load cell beside the coil, :func:`coil_rows`; not in the JSON)."""

    parameters: list[dict[str, Any]]
    targets: list[dict[str, Any]]
    predictions: list[dict[str, Any]]
    provenance: dict[str, str]
    report: Path | None = None
    coil: list[dict[str, Any]] = field(default_factory=list)

    @property
    def counts(self) -> dict[str, int]:
        """Parameters (calibrated and solved), targets consumed, predictions, predictions reproduced."""
        return {"parameters": len(self.parameters), "targets_consumed": len(self.targets),
                "predictions": len(self.predictions),
                "predictions_reproduced": sum(1 for p in self.predictions if p["reproduced"])}

    def not_reproduced(self) -> list[dict[str, Any]]:
        """The predictions not reproduced, each with the missing mechanism when one is named."""
        out = []
        for p in self.predictions:
            if not p["reproduced"]:
                base = p["name"].removeprefix(LOCO_PREFIX)
                out.append({**p, "missing_mechanism": MISSING_MECHANISM.get(base)})
        return out

    def to_json(self) -> dict[str, Any]:
        return {"parameters": self.parameters, "targets": self.targets, "predictions": self.predictions,
                "counts": self.counts}

    def render_text(self) -> str:
        c = self.counts
        lines = [f"validation of the calibrated model ({self.provenance.get('calibration', 'calibration')})",
                 f"parameters {c['parameters']}, targets consumed {c['targets_consumed']}, "
                 f"predictions {c['predictions']}, reproduced {c['predictions_reproduced']}",
                 f"{'prediction':<58}{'thesis':>8}{'median':>9}{'90 % interval':>20}{'holds':>7}  reproduced"]
        for p in self.predictions:
            th = "-" if p["thesis"] is None else f"{p['thesis']:.3g}"
            lo, hi = p["interval_90"]
            iv = f"[{'-' if lo is None else f'{lo:.3g}'}, {'-' if hi is None else f'{hi:.3g}'}]"
            med = "-" if p["median"] is None else f"{p['median']:.3g}"
            lines.append(f"{p['name']:<58}{th:>8}{med:>9}{iv:>20}{p['holds_fraction']:>7.2f}  "
                         f"{'yes' if p['reproduced'] else 'NO'}")
        if self.report is not None:
            lines.append(f"report: {self.report}")
        return "\n".join(lines)


def validation(model: str | Path = "thesis") -> ValidationResult:
    """The validation table of the shipped calibration of ``model`` (a shipped name or a model
    file: reads the posterior and predictive files beside it; an InputError when there are none)."""
    from fogwind.tension.unit_model import model_path

    path = predictive_path(model_path(model))
    if not path.is_file():
        raise InputError(f"{path}: no calibration results (run studies/calibrate_thesis.py --ship)")
    draws = read_predictive(path)
    if MAIN not in draws.calibrations:
        raise InputError(f"{path}: no '{MAIN}' calibration rows")
    targets = thesis_targets()
    main = draws.calibrations[MAIN]
    try:
        free = frozenset(json.loads(draws.provenance.get("parameter_free", "[]")))
    except ValueError:
        raise InputError(f"{path}: parameter_free: not a JSON list") from None
    return ValidationResult(parameter_rows(model, main), target_rows(targets, main, free),
                            main_predictions(targets, main) + loco_predictions(targets, draws.calibrations),
                            draws.provenance, coil=coil_rows(targets, main))


def reproduce_validation(out: Path) -> ValidationResult:
    """``fogwind reproduce validation``: the table above, written to ``out/validation.json``."""
    from fogwind.cli_support import ensure_dir, to_json_text
    from fogwind.outputs import write_text

    result = validation()
    out = ensure_dir(out)
    result.report = out / "validation.json"
    write_text(result.report, to_json_text({**result.to_json(), "provenance": result.provenance,
                                            "coil": result.coil}) + "\n")
    return result


def provenance_json(value: Any) -> str:
    """A provenance value as one line of JSON (tables in the predictive file's header)."""
    return json.dumps(value, separators=(",", ":"))

"""Acceptance limits of a coil and the yield of a study against them.

A coil passes when it meets every limit the user gave and its tension loops did not
diverge (the verdict of :func:`fogwind.coil.acceptance.judge`, the same ``fogwind wind`` gives): at most ``max_defects`` placement defects, a per-layer load-cell std (raw,
500 Hz) of at most ``max_std_g`` on its worst layer, a 50 ms averaged std of at most
``max_avg_std_g`` on its worst layer, a Shupe rate error of at most ``max_shupe_dph``
(deg/h per 1 K/min, the worst of the built-in fields) on its as-wound turns.

Limits come from options (``--max-defects`` ...) and/or a TOML file (``[limits]`` with the
same names; an option overrides the file's value). With no limit at all the study reports
distributions only, and no yield.

The yield is the fraction of coils that pass, with its exact (Clopper-Pearson) 95 %
interval (:func:`scipy.stats.binomtest`).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from pydantic import model_validator

from fogwind.coil.acceptance import FAST_PATH_LIMITS, AcceptanceLimits
from fogwind.config import read_toml, validate
from fogwind.errors import InputError

CONFIDENCE = 0.95
#: limit -> (row column it bounds, what it is): the fast path's limits of :data:`fogwind.coil.acceptance.LIMITS`
LIMIT_COLUMNS = {
    "max_defects": ("defects", "placement defects"),
    "max_std_g": ("std_g_max", "worst layer's raw load-cell std [g]"),
    "max_avg_std_g": ("avg_std_g_max", "worst layer's 50 ms averaged std [g]"),
    "max_shupe_dph": ("shupe_worst_dph", "worst |Shupe rate error| [deg/h per 1 K/min]"),
}
assert set(LIMIT_COLUMNS) == set(FAST_PATH_LIMITS)


class YieldLimits(AcceptanceLimits):
    """The acceptance limits (:class:`fogwind.coil.acceptance.AcceptanceLimits`, the one
    definition ``fogwind wind`` judges a coil with) that the fast path measures; the others
    (slack, fiber left, splices: a full wind's) are refused, naming the limit."""

    @model_validator(mode="after")
    def _fast_path_only(self) -> "YieldLimits":
        other = [k for k in self.given() if k not in FAST_PATH_LIMITS]
        if other:
            raise ValueError(f"{other[0]}: the fast path does not measure it (a full wind does: fogwind wind); "
                             f"yield limits: {', '.join(FAST_PATH_LIMITS)}")
        return self


def load_limits(path: Path | None, options: dict[str, Any]) -> YieldLimits:
    """The limits of file ``path`` (``[limits]`` table) with ``options`` (None: not given) over them.
    Errors name the file and key, or the option."""
    data: dict[str, Any] = {}
    if path is not None:
        table = read_toml(path)
        unknown = sorted(set(table) - {"limits"})
        if unknown:
            raise InputError(f"{path}: {unknown[0]}: unknown table (a limits file has one [limits] table)")
        limits = table.get("limits", {})
        if not isinstance(limits, dict):
            raise InputError(f"{path}: limits: must be a table")
        data = dict(validate(YieldLimits, limits, f"{path} [limits]").given())
    for name, value in options.items():
        if value is None:
            continue
        option = "--" + name.replace("_", "-").replace("-dph", "")
        if not (isinstance(value, (int, float)) and math.isfinite(value)) or value < 0 or (value == 0 and name != "max_defects"):
            raise InputError(f"{option} {value}: must be a number {'>= 0' if name == 'max_defects' else '> 0'}")
        data[name] = value
    return YieldLimits(**data)


def yield_of(passed: list[bool]) -> dict[str, Any]:
    """``{"passed", "runs", "yield", "ci_low", "ci_high", "confidence"}`` of pass flags."""
    from scipy.stats import binomtest

    n, k = len(passed), int(sum(passed))
    if n == 0:
        return {"passed": 0, "runs": 0, "yield": None, "ci_low": None, "ci_high": None, "confidence": CONFIDENCE}
    ci = binomtest(k, n).proportion_ci(confidence_level=CONFIDENCE, method="exact")
    return {"passed": k, "runs": n, "yield": k / n, "ci_low": float(ci.low), "ci_high": float(ci.high),
            "confidence": CONFIDENCE}

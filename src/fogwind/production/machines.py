"""The machine a yield study winds on, drawn from the model's uncertainty (epistemic), beside
the coil-to-coil variation (aleatory, :mod:`fogwind.production.variation`).

With ``--machine-draws M`` a study winds its ``runs`` coils (the same coil draws) on each of
``M`` machines of the unit model (:func:`fogwind.tension.unit_model.model_machine_draws`:
the posterior's draws, else the ``[priors]`` labelled prior predictive, plus the model
file's ``[uncertainty]`` spreads): a crossed two-level design, coil ``k`` on machine ``m``.
A machine draw sets the physics of both supply units (the tables ``plant``, ``noise``,
``sensors``, ``disturbances``); the units' gains stay the machine file's and the coil's
radii, speeds and tensions the design's (a draw's ``controller.*`` and ``profile.*``
columns are not used here).

:func:`variance_split` splits a per-coil figure's variance over the ``M x runs`` table:

* **epistemic** (the machine): the variance over machines of the same coil, averaged over
  the coils;
* **aleatory** (the coil): the variance over coils on the same machine, averaged over the
  machines;

and says which dominates. Each share includes the interaction of the two (a coil that is
bad only on some machines); their sum is about the total variance.
"""

from __future__ import annotations

import dataclasses
import warnings
from typing import Any

import numpy as np

#: the unit-model tables a machine draw sets in a yield study
MACHINE_TABLES = ("plant", "noise", "sensors", "disturbances")
#: the per-coil figures the split is given for (and ``passed`` when limits are given)
SPLIT_METRICS = ("std_g_max", "avg_std_g_max", "std_g_mean", "avg_std_g_mean")


def machine_values(values: dict[str, float], source: str) -> dict[str, float]:
    """The columns of a machine draw a yield study applies (:data:`MACHINE_TABLES`); a column
    of no scenario table at all is one InputError naming ``source`` and the key."""
    from fogwind.errors import InputError
    from fogwind.tension.simulate import VALUE_TABLES

    for k in values:
        if k.partition(".")[0] not in VALUE_TABLES:
            raise InputError(f"{source}: {k}: only keys inside {', '.join(VALUE_TABLES)} can be set")
    return {k: v for k, v in values.items() if k.partition(".")[0] in MACHINE_TABLES}


def on_machine(design, values: dict[str, float], source: str):
    """``design`` (:class:`~fogwind.production.fast_wind.Design`) with each unit's model on
    the machine draw ``values``; a key a model cannot take is one InputError naming ``source``."""
    mine = machine_values(values, source)
    units = {u: m.with_values(mine, source) for u, m in design.unit_models.items()}
    return dataclasses.replace(design, unit_models=units)


def check_machines(design, machines) -> None:
    """Refuse machine draws ``design`` cannot take before anything runs (one InputError naming
    the posterior, priors or ``[uncertainty]`` file and the key)."""
    for values, source in machines.parts(0):
        on_machine(design, values, source)


def variance_split(rows: list[dict], metric: str) -> dict[str, Any] | None:
    """The epistemic/aleatory split of ``metric`` over rows with ``machine_draw`` and ``run``
    (None with fewer than two machines or two coils, or no finite value). ``passed`` (bool)
    is taken as 0/1."""
    machines = sorted({int(r["machine_draw"]) for r in rows})
    runs = sorted({int(r["run"]) for r in rows})
    if len(machines) < 2 or len(runs) < 2:
        return None
    table = np.full((len(machines), len(runs)), np.nan)
    mi, ri = {m: i for i, m in enumerate(machines)}, {k: i for i, k in enumerate(runs)}
    for r in rows:
        v = r[metric]
        table[mi[int(r["machine_draw"])], ri[int(r["run"])]] = float(v) if v is not None else np.nan
    if not np.isfinite(table).any():
        return None
    with warnings.catch_warnings():   # an all-NaN column (a coil diverged on every machine) is skipped
        warnings.simplefilter("ignore", RuntimeWarning)
        epistemic = float(np.nanmean(np.nanvar(table, axis=0, ddof=1)))
        aleatory = float(np.nanmean(np.nanvar(table, axis=1, ddof=1)))
    total = epistemic + aleatory
    return {"epistemic_var": epistemic, "aleatory_var": aleatory,
            "epistemic_share": epistemic / total if total > 0 else None,
            "dominates": None if total <= 0 else ("epistemic (the machine)" if epistemic > aleatory
                                                   else "aleatory (coil to coil)")}


def machines_summary(rows: list[dict], described: dict[str, Any], given_limits: bool) -> dict[str, Any]:
    """A design's ``machines`` block: the draws' account, the yield per machine (median and
    90 % interval over machines, with limits) and the split of each figure."""
    from fogwind.tension import control_claims as claims

    out: dict[str, Any] = {**described}
    if given_limits:
        by: dict[int, list[bool]] = {}
        for r in rows:
            by.setdefault(int(r["machine_draw"]), []).append(bool(r["passed"]))
        per = [float(np.mean(by[m])) for m in sorted(by)]
        med, (lo, hi) = claims.summary(per)
        out["yield_by_machine"] = {"median": med, "interval_90": [lo, hi], "values": per}
    metrics = (*SPLIT_METRICS, "passed") if given_limits else SPLIT_METRICS
    out["split"] = {m: variance_split(rows, m) for m in metrics}
    return out

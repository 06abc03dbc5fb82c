"""One machine draw of ``fogwind reproduce control``: every controller on every condition, and
the figures of each run (:mod:`fogwind.tension.control_comparison` makes the table).

A controller runs on a draw as its nominal design (see :func:`draw_scenarios`,
:func:`run_case`); :class:`DrawRunner` runs one draw's cases and :func:`run_draws` all the
draws, in this process or on a process pool (each draw depends only on its index, so both
give the same figures). Figures in grams.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from fogwind import units

#: the figures of a run: the load cell's and the coil side's
FIGURES = ("raw_std_g", "avg_std_g", "coil_raw_std_g", "coil_avg_std_g")
BLOCK_S = 0.05
#: a run ends settled when its last SETTLE_WINDOW_S of coil-side tension stay within this of the set point
SETTLE_WINDOW_S = 2.0
SETTLED_BAND_G = 1.0

#: the record's coil-side channel (the tension of the segment at the product spool), where the
#: model has one; a model without it has one fiber tension, ``tension_N``, which the coil receives
COIL_SIGNAL = "tension_coil_N"


def coil_tension_N(res) -> np.ndarray:
    """The coil-side tension of a run [N]: what the coil receives (:data:`COIL_SIGNAL`, else
    the model's one fiber tension ``tension_N``). The one accessor of that channel."""
    return res.signals[COIL_SIGNAL] if COIL_SIGNAL in res.signals else res.signals["tension_N"]


def _block_std(g: np.ndarray, m: int) -> float:
    nb = g.size // m
    return float(g[:nb * m].reshape(nb, m).mean(axis=1).std()) if nb else 0.0


def figures(res, record_rate_hz: float) -> dict[str, float]:
    """:data:`FIGURES` of a run [g]: raw and 50 ms averaged std of the load-cell record and
    of the coil-side tension (``inf`` each when the run diverged)."""
    if res.diverged_at_s is not None:
        return {k: float("inf") for k in FIGURES}
    m = max(1, int(round(BLOCK_S * record_rate_hz)))
    meas = units.n_to_gf(res.signals["tension_meas_N"])
    coil = units.n_to_gf(coil_tension_N(res))
    return {"raw_std_g": float(meas.std()), "avg_std_g": _block_std(meas, m),
            "coil_raw_std_g": float(coil.std()), "coil_avg_std_g": _block_std(coil, m)}


def settled(res, set_g: float) -> bool:
    """The run did not diverge and over its last :data:`SETTLE_WINDOW_S` every 50 ms mean of
    the coil-side tension stays within :data:`SETTLED_BAND_G` of the set point (the means:
    a drift or a limit cycle of the loops fails, a line far above the loops' band such as
    the shaft's 59.62 Hz does not)."""
    if res.diverged_at_s is not None:
        return False
    g = units.n_to_gf(coil_tension_N(res))
    tail = g[res.t >= res.t[-1] - SETTLE_WINDOW_S]
    m = max(1, int(round(BLOCK_S * res.scenario.record_rate)))
    nb = tail.size // m
    if nb == 0 or not np.all(np.isfinite(tail)):
        return False
    means = tail[:nb * m].reshape(nb, m).mean(axis=1)
    return bool(np.max(np.abs(means - set_g)) <= SETTLED_BAND_G)


# --- one machine draw ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Case:
    """One controller on one condition: its nominal scenario and the set's own keys."""

    condition: str
    controller: Controller
    scenario: Any


def draw_scenarios(case: Case, values: dict[str, float], source: str = "machine draw"):
    """``(design, machine)``: the scenarios of ``case`` on a draw's ``values`` (dotted keys).
    ``design``: the nominal model with only what the machine is told (``profile.*``) and the
    calibrated ``controller.*`` keys that apply to the set (:attr:`Controller.thesis_loops`,
    not a key it sets itself); ``machine``: those and every other value."""
    c = case.controller

    def applies(key: str) -> bool:
        return not key.startswith("controller.") or (c.thesis_loops and key[len("controller."):] not in c.own_keys)

    mine = {k: v for k, v in values.items() if applies(k)}
    told = {k: v for k, v in mine.items() if k.startswith(("profile.", "controller."))}
    return case.scenario.with_values(told, source), case.scenario.with_values(mine, source)


def run_case(case: Case, values: dict[str, float], seed: int):
    """Run ``case`` on one machine draw with noise seed ``seed``: ``(result, kernel inputs)``
    (the controller is the nominal design, see the module docstring)."""
    import dataclasses

    from fogwind.tension import kernel as K
    from fogwind.tension.simulate import kernel_inputs, run_scenario, shaft_inputs

    design, machine = draw_scenarios(case, values)
    k = kernel_inputs(machine, seed_offset=seed)
    if machine.feedforward:
        d = kernel_inputs(design, shared=k)
        c = k.c.copy()
        c[K.C_FF_TORQUE] = d.c[K.C_FF_TORQUE]
        ff = k.ff if machine.controller.feedforward.source == "theta_command" else \
            shaft_inputs(design, seed_offset=seed).ff
        k = dataclasses.replace(k, c=c, ff=ff)
    return run_scenario(machine, raise_on_divergence=False, seed_offset=seed, inputs=k), k


def floor_of(sc, k) -> dict[str, float]:
    """Raw and averaged std [g] of the load-cell disturbance alone (``k.noise`` at the record rate)."""
    g = units.n_to_gf(k.noise[::sc.decimation])
    return {"raw_std_g": float(g.std()), "avg_std_g": _block_std(g, max(1, int(round(BLOCK_S * sc.record_rate))))}


@dataclass
class DrawRunner:
    """Runs every case on machine draw ``i`` (picklable: a worker process gets one)."""

    cases: list[Case]
    draws: Any            # MachineDraws
    seeds: list[int]

    def __call__(self, i: int) -> dict[str, Any]:
        values, seed = self.draws.draw(i), self.seeds[i % len(self.seeds)]
        runs, floors = {}, {}
        for case in self.cases:
            res, k = run_case(case, values, seed)
            sc = res.scenario
            runs[(case.condition, case.controller.name)] = {**figures(res, sc.record_rate),
                                                             "settled": settled(res, units.n_to_gf(sc.tension))}
            floors.setdefault(case.condition, floor_of(sc, k))
        return {"draw": i, "seed": seed, "runs": runs, "floors": floors}


_RUNNER: DrawRunner | None = None


def _init_worker(runner: DrawRunner) -> None:
    global _RUNNER
    _RUNNER = runner


def _run_in_worker(i: int) -> dict[str, Any]:
    assert _RUNNER is not None
    return _RUNNER(i)


def run_draws(runner: DrawRunner, workers: int = 0, progress=None) -> list[dict[str, Any]]:
    """Every draw's runs, in draw order: in this process (``workers`` 0 or 1) or on a pool
    of ``workers`` processes (each draw depends only on its index: the same results)."""
    n = len(runner.draws)
    if workers <= 1 or n < 2:
        out = []
        for i in range(n):
            out.append(runner(i))
            if progress is not None:
                progress()
        return out
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    results: dict[int, dict] = {}
    with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                             initializer=_init_worker, initargs=(runner,)) as pool:
        for r in pool.map(_run_in_worker, range(n), chunksize=max(1, n // (8 * workers))):
            results[r["draw"]] = r
            if progress is not None:
                progress()
    return [results[i] for i in range(n)]


def check_draws(case: Case, machines) -> None:
    """Refuse draws a scenario cannot take before anything runs: one InputError naming the
    file (the posterior, or the model file's ``[priors]``/``[uncertainty]``) and the key."""
    for values, source in machines.parts(0):
        case.scenario.with_values(values, source)

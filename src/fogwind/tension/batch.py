"""Many closed-loop scenarios in one call, in parallel across cores (gain tuning).

Each scenario is one call sequence of the compiled stepping kernel
(:func:`fogwind.tension.kernel.step_closed_loop`) with its own plant parameters,
controller array and initial state; all scenarios share the per-step inputs (product
fiber speed, feedforward signal, load-cell noise: common random numbers, so gain sets
are compared on the same disturbance). Scenarios are shared out in chunks to worker
processes forked after the kernel is compiled (one per CPU); inside a scenario the
kernel runs in blocks of ``block_steps`` steps whose rows are folded into streaming
metrics, so no full record is ever held (memory O(workers x block)). Processes rather
than a numba ``prange`` loop: a compiled caller of the kernel re-links and re-optimizes
the whole kernel (measured: 8-11 s more cold compile), the forked workers reuse the
parent's compiled code.

Metrics (per scenario), the definitions of :func:`fogwind.tension.simulate.tension_metrics`
computed on the same record (the kernel's output rows, one every ``c[C_DECIM]`` steps), from
the true load-cell tension ``T`` with ``d = T - T_set``:

``mean_g``, ``std_g``
    mean and standard deviation of ``T`` over the whole record [gram-force].
``peak_deviation_g``
    ``max |d|`` [gram-force].
``settling_time_s``
    time from the start of motion until ``|d|`` last exceeds the band (0 if never) [s].
``diverged_at_s``
    time the kernel reported divergence (unstable gains), NaN if it did not; the other
    metrics of a diverged scenario are NaN.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numba import njit

from fogwind import units
from fogwind.tension import kernel as kn
from fogwind.tension.simulate import KernelInputs, kernel_inputs

METRIC_NAMES = ("mean_g", "std_g", "peak_deviation_g", "settling_time_s", "diverged_at_s")
M_MEAN, M_STD, M_PEAK, M_SETTLE, M_DIVERGED = range(5)
N_METRICS = 5

#: Scenarios per work item: the progress bar advances between items.
DEFAULT_CHUNK = 100


@njit(cache=True)
def fold_rows(out, rows, t_set, band, motion_start, acc):
    """Fold kernel output rows into ``acc = [n, sum d, sum d^2, max |d|, t_last_out]``.

    ``d = T - t_set`` for the true load-cell tension ``T = out[:, O_TTRUE]`` [N];
    ``t_last_out`` is the time of the last row at or after ``motion_start`` with
    ``|d| > band`` (start it at ``-inf``). Streaming: call once per kernel block.
    """
    for r in range(rows):
        d = out[r, kn.O_TTRUE] - t_set
        acc[0] += 1.0
        acc[1] += d
        acc[2] += d * d
        a = abs(d)
        if a > acc[3]:
            acc[3] = a
        t = out[r, kn.O_T]
        if a > band and t >= motion_start:
            acc[4] = t


def new_accumulator() -> np.ndarray:
    """Empty accumulator for :func:`fold_rows`."""
    return np.array([0.0, 0.0, 0.0, 0.0, -np.inf])


def metrics_from_accumulator(acc: np.ndarray, t_set: float, motion_start: float,
                             diverged_at: float = np.nan) -> np.ndarray:
    """The ``METRIC_NAMES`` row from a :func:`fold_rows` accumulator."""
    res = np.full(N_METRICS, np.nan)
    res[M_DIVERGED] = diverged_at
    if np.isnan(diverged_at) and acc[0] > 0:
        mean_d = acc[1] / acc[0]
        res[M_MEAN] = units.n_to_gf(t_set + mean_d)
        res[M_STD] = units.n_to_gf(np.sqrt(max(acc[2] / acc[0] - mean_d * mean_d, 0.0)))
        res[M_PEAK] = units.n_to_gf(acc[3])
        res[M_SETTLE] = acc[4] - motion_start if acc[4] >= motion_start else 0.0
    return res


# The arrays of the batch being run: set before the worker processes are forked, so the
# workers read them (copy-on-write) instead of receiving them through pipes.
_JOB: dict = {}


def _run_range(a: int, b: int) -> tuple[int, np.ndarray]:
    """Scenarios ``a:b`` of the current job, one after the other; their metrics rows."""
    j = _JOB
    n, block = j["f_p"].shape[0], j["block"]
    metrics = np.empty((b - a, N_METRICS))
    for i in range(a, b):
        x = j["x0"][i].copy()
        p, c = j["p"][i], j["c"][i]
        out = np.empty((block // max(1, int(c[kn.C_DECIM])) + 1, kn.N_OUT))
        acc = new_accumulator()
        diverged = np.nan
        for k0 in range(0, n, block):
            k1 = min(k0 + block, n)
            rows, div = kn.step_closed_loop(x, p, c, j["flags"], j["f_p"][k0:k1], j["ff"][k0:k1],
                                            j["noise"][k0:k1], out)
            fold_rows(out, rows, j["t_set"], j["band"], j["motion_start"], acc)
            if div >= 0:
                diverged = (k0 + div + 1) * float(c[kn.C_DT])
                break
        metrics[i - a] = metrics_from_accumulator(acc, j["t_set"], j["motion_start"], diverged)
    return a, metrics


def _run_chunk(bounds: tuple[int, int]) -> tuple[int, np.ndarray]:
    return _run_range(*bounds)


@dataclass
class BatchResult:
    """Per-scenario metrics of a batch (rows in the order the scenarios were given)."""

    metrics: np.ndarray  # (m, N_METRICS), columns METRIC_NAMES
    labels: list[dict] = field(default_factory=list)  # per scenario: the values that vary
    duration_s: float = 0.0
    wall_s: float = 0.0

    def column(self, name: str) -> np.ndarray:
        """The metric ``name`` (:data:`METRIC_NAMES`) of every scenario, in its unit."""
        return self.metrics[:, METRIC_NAMES.index(name)]

    @property
    def n_scenarios(self) -> int:
        """Number of scenarios run."""
        return self.metrics.shape[0]

    @property
    def n_diverged(self) -> int:
        """Number of scenarios that diverged."""
        return int(np.count_nonzero(~np.isnan(self.column("diverged_at_s"))))

    def best(self, key: str = "std_g") -> int:
        """Index of the stable scenario with the smallest ``key`` (-1 if none is stable)."""
        v = self.column(key)
        ok = ~np.isnan(v)
        return int(np.flatnonzero(ok)[np.argmin(v[ok])]) if ok.any() else -1

    def to_json(self) -> dict:
        rows = []
        for i in range(self.n_scenarios):
            row = dict(self.labels[i]) if i < len(self.labels) else {}
            row.update({k: float(self.metrics[i, j]) for j, k in enumerate(METRIC_NAMES)})
            rows.append(row)
        b = self.best()
        return {
            "n_scenarios": self.n_scenarios,
            "duration_s": self.duration_s,
            "wall_s": self.wall_s,
            "n_diverged": self.n_diverged,
            "best": rows[b] if b >= 0 else None,
            "scenarios": rows,
        }


def _own(a) -> np.ndarray:
    """A writable C-contiguous float64 copy. The kernel is compiled for writable arrays:
    a read-only one (e.g. a broadcast view) would make numba compile it all over again."""
    return np.array(a, dtype=np.float64, order="C", copy=True)


def _rows(a, m: int, width: int, name: str) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    if a.ndim == 1:
        a = np.broadcast_to(a, (m, a.shape[0]))
    if a.shape != (m, width):
        raise ValueError(f"{name}: expected shape ({width},) or ({m}, {width}), got {a.shape}")
    return _own(a)


def run_batch(
    x0: np.ndarray,
    p: np.ndarray,
    c: np.ndarray,
    flags: np.ndarray,
    f_p: np.ndarray,
    ff: np.ndarray,
    noise: np.ndarray,
    *,
    tension_set_N: float,
    band_N: float = units.gf_to_n(0.5),
    motion_start_s: float = 0.0,
    block_steps: int = 10_000,
    chunk: int = DEFAULT_CHUNK,
    workers: int | None = None,
    progress: bool = False,
    labels: list[dict] | None = None,
) -> BatchResult:
    """Run ``m`` scenarios of ``len(f_p)`` control steps, in parallel worker processes.

    Parameters
    ----------
    x0 : (N_KSTATE,) or (m, N_KSTATE) initial kernel states (:func:`kernel.initial_state`).
    p : (N_PARAMS,) or (m, N_PARAMS) plant parameter arrays.
    c : (N_CTRL,) or (m, N_CTRL) controller arrays (:func:`kernel.controller_array`).
      ``m`` is the largest first dimension among ``x0, p, c``.
    flags : (N_FLAGS,) settings shared by all scenarios (:func:`kernel.settings_array`).
    f_p, ff, noise : (n,) shared per-step inputs [m/s], [m/s^2], [N].
    tension_set_N : set tension the deviations are taken from [N].
    band_N : settling band half-width [N] (default 0.5 g).
    motion_start_s : start of the product-spool motion, origin of the settling time [s].
    block_steps : kernel steps per call inside a scenario (output buffer size).
    chunk : scenarios per work item (granularity of the progress bar).
    workers : worker processes (default: one per CPU; 1 runs in this process).
    progress : show a rich progress bar with ETA.
    labels : per-scenario dicts copied into :meth:`BatchResult.to_json`.

    Notes
    -----
    The kernel is compiled (or loaded from numba's cache) in this process before the
    workers are forked, so they start without compiling. Results do not depend on
    ``workers``, ``chunk`` or ``block_steps``.
    """
    import multiprocessing as mp
    import os
    import time

    arrays = [np.asarray(a) for a in (x0, p, c)]
    m = max(a.shape[0] if a.ndim == 2 else 1 for a in arrays)
    job = {
        "x0": _rows(x0, m, kn.N_KSTATE, "x0"), "p": _rows(p, m, np.asarray(p).shape[-1], "p"),
        "c": _rows(c, m, kn.N_CTRL, "c"), "flags": _own(flags),
        "block": max(1, int(block_steps)), "t_set": float(tension_set_N), "band": float(band_N),
        "motion_start": float(motion_start_s),
    }
    for name, a in (("f_p", f_p), ("ff", ff), ("noise", noise)):
        job[name] = _own(a)
    n = job["f_p"].shape[0]
    if job["ff"].shape != (n,) or job["noise"].shape != (n,):
        raise ValueError("f_p, ff and noise must have the same length")
    chunk = max(1, int(chunk))
    bounds = [(a, min(a + chunk, m)) for a in range(0, m, chunk)]
    workers = max(1, min(workers or os.cpu_count() or 1, len(bounds)))
    metrics = np.empty((m, N_METRICS))
    t0 = time.perf_counter()
    _JOB.clear()
    _JOB.update(job)
    try:
        _run_range(0, 1) if m else None  # compile / load the kernel before forking
        # fork before the progress bar starts its refresh thread (no threads across fork)
        pool = mp.get_context("fork").Pool(workers) if workers > 1 else None
        bar = task = None
        try:
            results = pool.imap_unordered(_run_chunk, bounds) if pool is not None else map(_run_chunk, bounds)
            if progress:
                from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

                bar = Progress(TextColumn("batch"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                               transient=True)
                bar.start()
                task = bar.add_task("batch", total=m)
            for a, rows in results:
                metrics[a:a + len(rows)] = rows
                if bar is not None:
                    bar.update(task, advance=len(rows))
            if pool is not None:
                pool.close()
        except BaseException:
            if pool is not None:
                pool.terminate()  # Ctrl-C or a failure: stop the workers at once
            raise
        finally:
            if bar is not None:
                bar.stop()
            if pool is not None:
                pool.join()
    finally:
        _JOB.clear()
    dt = float(job["c"][0, kn.C_DT])
    return BatchResult(metrics, labels or [], duration_s=n * dt, wall_s=time.perf_counter() - t0)


# --- scenarios and gain grids (plain Python) --------------------------------------------------

#: Dotted keys a grid may vary: they change the plant or the controller, not the shared
#: per-step inputs (profile, noise, sample rate, feedforward source).
GRID_KEYS_ALLOWED = ("controller.loop1.", "controller.loop2.", "controller.gain1",
                     "controller.feedforward.gain", "plant.")


def expand_grid(axes: dict[str, list[float]]) -> list[dict[str, float]]:
    """All combinations of the axis values (floats), the last axis varying fastest."""
    import itertools

    keys = list(axes)
    values = [[float(v) for v in axes[k]] for k in keys]
    return [dict(zip(keys, combo)) for combo in itertools.product(*values)]


def _check_axes(axes: dict[str, list[float]], source: str) -> None:
    from fogwind.errors import InputError

    if not axes:
        raise InputError(f"{source}: [grid] is empty: give at least one key = [values]")
    for key, values in axes.items():
        if not key.startswith(GRID_KEYS_ALLOWED) or key.endswith("."):
            raise InputError(f"{source}: grid.{key}: only plant and loop-gain keys can vary "
                             f"(keys starting with {', '.join(GRID_KEYS_ALLOWED)})")
        if len(values) == 0:
            raise InputError(f"{source}: grid.{key}: no values")


def grid_scenarios(base, axes: dict[str, list[float]], source: str = "grid"):
    """Validate every grid point of ``axes`` over the scenario ``base``.

    Returns ``(labels, x0, p, c, shared)``: one row of ``x0, p, c`` per grid point and the
    shared :class:`KernelInputs`. A key that does not exist or a value the plant or
    controller model rejects raises ``InputError`` naming ``source`` and the key.
    """
    _check_axes(axes, source)
    labels = expand_grid(axes)
    shared = kernel_inputs(base)
    m = len(labels)
    x0 = np.empty((m, kn.N_KSTATE))
    p = np.empty((m, shared.p.shape[0]))
    c = np.empty((m, kn.N_CTRL))
    for i, label in enumerate(labels):
        k = kernel_inputs(base.with_values(label, f"{source}: grid point {label}"), shared=shared)
        x0[i], p[i], c[i] = k.x0, k.p, k.c
    return labels, x0, p, c, shared


def run_grid(base, axes: dict[str, list[float]], *, source: str = "grid", progress: bool = False,
             block_steps: int = 10_000, workers: int | None = None) -> BatchResult:
    """Run the scenario ``base`` (a :class:`~fogwind.tension.simulate.Scenario`) at every
    grid point of ``axes`` (dotted key -> values); returns the per-point metrics."""
    labels, x0, p, c, shared = grid_scenarios(base, axes, source)
    return run_batch(x0, p, c, shared.flags, shared.f_p, shared.ff, shared.noise,
                     tension_set_N=shared.tension_N, band_N=shared.band_N,
                     motion_start_s=shared.motion_start_s, block_steps=block_steps,
                     workers=workers, progress=progress, labels=labels)

"""A batch grid file (``fogwind tension batch GRID.toml``): its model, its run and its report.

The grid file names a scenario (shipped name or path, relative to the grid file) and the
values of each dotted key to vary::

    scenario = "slowzone_friction_noise"
    [grid]
    "controller.loop1.kp" = [0.4, 0.68, 1.0]
    "controller.loop2.kp" = { start = 1.0, stop = 4.0, num = 7 }

Every combination is run (the last key varying fastest) by
:func:`fogwind.tension.batch.run_grid`. :func:`run_grid_file` writes ``batch.csv`` (one row
per grid point), ``batch.json`` and ``batch.png`` (tension std over the grid) to the
report folder.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Union

from pydantic import Field

from fogwind.config import StrictModel


class Linspace(StrictModel):
    """``num`` evenly spaced values from ``start`` to ``stop`` (both included)."""

    start: float
    stop: float
    num: int = Field(..., ge=1, le=100_000)

    def values(self) -> list[float]:
        """The ``num`` values from ``start`` to ``stop``, both included."""
        import numpy as np

        return [float(v) for v in np.linspace(self.start, self.stop, self.num)]


class GridSpec(StrictModel):
    """A batch: one scenario, a grid of plant/controller values."""

    scenario: str = Field(..., description="shipped scenario name or TOML path (relative to this file)")
    grid: dict[str, Union[list[float], Linspace]] = Field(..., description="dotted key -> values")
    block_steps: int = Field(10_000, ge=1, description="kernel steps per call inside a scenario")

    def axes(self) -> dict[str, list[float]]:
        """Dotted key -> its values, each axis of the grid."""
        return {k: (v.values() if isinstance(v, Linspace) else [float(x) for x in v]) for k, v in self.grid.items()}


def load_grid(path: Path):
    """Read and validate a grid file; returns ``(spec, scenario)``."""
    from fogwind.config import read_toml, validate
    from fogwind.errors import InputError
    from fogwind.tension.simulate import load_scenario, shipped_scenarios

    if not path.is_file():
        raise InputError(f"{path}: no such grid file")
    spec = validate(GridSpec, read_toml(path), str(path))
    name = spec.scenario
    if name not in shipped_scenarios():
        candidate = Path(name)
        name = str(candidate if candidate.is_absolute() else path.parent / candidate)
    return spec, load_scenario(name)


def write_report(result, axes: dict[str, list[float]], folder: Path, title: str) -> list[Path]:
    """``batch.csv``, ``batch.json`` and ``batch.png`` (std_g over the grid) in ``folder``."""
    import csv

    import numpy as np

    from fogwind.cli_support import to_json_text, use_agg
    from fogwind.outputs import atomic, save_figure, write_text
    from fogwind.tension.batch import METRIC_NAMES

    keys = list(axes)
    csv_path = folder / "batch.csv"
    with atomic(csv_path) as tmp, tmp.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(keys + list(METRIC_NAMES))
        for label, row in zip(result.labels, result.metrics):
            w.writerow([label[k] for k in keys] + [f"{v:.6g}" for v in row])
    json_path = folder / "batch.json"
    write_text(json_path, to_json_text(result.to_json()) + "\n")

    use_agg()
    import matplotlib.pyplot as plt

    std = result.column("std_g")
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    if len(keys) == 2:
        a, b = (np.asarray(axes[k]) for k in keys)
        from matplotlib.colors import LogNorm

        finite = std[np.isfinite(std) & (std > 0)]
        norm = LogNorm(vmin=finite.min(), vmax=finite.max()) if finite.size else None
        img = ax.pcolormesh(b, a, std.reshape(len(a), len(b)), shading="nearest", cmap="viridis", norm=norm)
        fig.colorbar(img, ax=ax, label="tension std [g], log scale (blank: diverged)")
        best = result.best()
        if best >= 0:
            ax.plot(result.labels[best][keys[1]], result.labels[best][keys[0]], "r*", ms=12, label="lowest std")
            ax.legend(loc="upper left", fontsize=8)
        ax.set_xlabel(keys[1])
        ax.set_ylabel(keys[0])
    elif len(keys) == 1:
        ax.semilogy(axes[keys[0]], std, "o-", ms=3)
        ax.set_xlabel(keys[0])
        ax.set_ylabel("tension std [g]")
    else:
        ax.plot(np.sort(std[~np.isnan(std)]), lw=1)
        ax.set_xlabel("grid points, sorted")
        ax.set_ylabel("tension std [g]")
    ax.set_title(f"{title}: {result.n_scenarios} points, {result.n_diverged} diverged")
    fig.tight_layout()
    png = folder / "batch.png"
    save_figure(fig, png, dpi=110)
    plt.close(fig)
    return [csv_path, json_path, png]


@dataclass(frozen=True)
class GridRun:
    """A grid file's batch, run and reported: the :class:`~fogwind.tension.batch.BatchResult`,
    the varied keys, the ``top`` rows (best tension std first, stable points only) and the
    ``--json`` payload."""

    scenario: str
    result: object
    axes: dict
    top: list
    folder: Path
    payload: dict


def run_grid_file(grid_file: Path, out: Path | None = None, *, top: int = 10, progress: bool = False) -> GridRun:
    """Run the batch of ``grid_file`` (:func:`load_grid`), write its report to ``out``
    (default ``reports/batch/STEM``; :func:`write_report`) and rank the points by tension
    std [g] (diverged points last; ``top`` of them kept)."""
    import numpy as np

    from fogwind.outputs import folder_target
    from fogwind.tension.batch import run_grid

    spec, sc = load_grid(grid_file)
    folder = folder_target(out or Path("reports") / "batch" / grid_file.stem)
    axes = spec.axes()
    result = run_grid(sc, axes, source=str(grid_file), progress=progress, block_steps=spec.block_steps)
    files = write_report(result, axes, folder, sc.name)
    order = np.argsort(np.nan_to_num(result.column("std_g"), nan=np.inf), kind="stable")[:top]
    data = result.to_json()
    rows = data["scenarios"]
    payload = {k: v for k, v in data.items() if k != "scenarios"}
    payload.update({"scenario": sc.name, "top": [rows[i] for i in order], "report": str(folder),
                    "files": [str(f) for f in files]})
    stable = [rows[i] for i in order if rows[i]["std_g"] is not None and not np.isnan(rows[i]["std_g"])]
    return GridRun(sc.name, result, axes, stable, folder, payload)

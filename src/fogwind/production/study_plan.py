"""A yield study or a design sweep, planned from its options (``fogwind yield``, ``fogwind sweep``).

:func:`plan_yield` and :func:`plan_sweep` check the options, read the coil spec, the
tolerances (:func:`fogwind.production.variation.load_variation`) and the limits
(:func:`fogwind.production.limits.load_limits`), claim the output folder and build the
designs (:func:`fogwind.production.design.design_of`; a sweep's one per grid point,
:func:`fogwind.production.sweep.point_design`). :meth:`StudyPlan.run` runs the study on the
fast path (:func:`fogwind.production.study.run_study`) and returns its summary.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

from fogwind.errors import InputError

DEFAULT_YIELD_RUNS = 100
DEFAULT_SWEEP_RUNS = 20
MAX_SWEEP_COILS = 1_000_000   # coils of a whole sweep at most


@dataclass(frozen=True)
class StudyOptions:
    """What every study takes: the coil spec file, the machine file (None: the shipped one),
    the unit model and its profile, the tolerances file (None: the shipped one), the limits
    (a file and/or the ``--max-*`` options), coils per design, the seed, the fast path's
    tension window [turns] and simulated layers (0: every one), the dask workers or scheduler,
    the output folder (None: ``reports/COMMAND-SPEC``), and the machine draws every coil is
    wound on (0: the nominal model; :mod:`fogwind.production.machines`)."""

    spec: Path
    machine: Optional[Path] = None
    model: str = "thesis"
    model_profile: str = "machine"
    runs: int = DEFAULT_YIELD_RUNS
    seed: int = 1
    variation: Optional[Path] = None
    limits: Optional[Path] = None
    limit_options: Optional[dict] = None
    window_turns: float = 3.0
    tension_layers: int = 0
    workers: int = 2
    scheduler: Optional[str] = None
    out: Optional[Path] = None
    machine_draws: int = 0


@dataclass(frozen=True)
class StudyPlan:
    """A study ready to run: its command, designs and inputs (see :func:`plan_yield`)."""

    command: str
    designs: list
    options: StudyOptions
    coil: Any
    tolerances: Any
    limits: Any
    folder: Path
    machines: Any = None

    @property
    def coils(self) -> int:
        """Coils the study winds (runs x designs x machine draws)."""
        return self.options.runs * len(self.designs) * (len(self.machines) if self.machines is not None else 1)

    def run(self, progress: Optional[Callable[[int, int], None]] = None) -> dict:
        """Run the study, write its folder; the summary (``progress(done, total)`` per coil)."""
        from fogwind.production.fast_wind import FastPath
        from fogwind.production.study import run_study

        o = self.options
        fast = FastPath(window_turns=o.window_turns, tension_layers=o.tension_layers)
        context = {"spec": str(o.spec), "spec_name": self.coil.name, "machine": str(o.machine) if o.machine else "shipped",
                   "model": o.model, "model_profile": o.model_profile,
                   "variation": str(o.variation) if o.variation else "shipped"}
        return run_study(self.command, self.designs, runs=o.runs, seed=o.seed, variation=self.tolerances, fast=fast,
                         limits=self.limits, out=self.folder, context=context, workers=o.workers,
                         scheduler=o.scheduler, progress=progress, machines=self.machines)


def check_counts(runs: int, window_turns: float, tension_layers: int, seed: int, machine_draws: int = 0) -> None:
    """Refuse counts a study cannot take (one line naming the option)."""
    from fogwind.production.study import MAX_RUNS

    if not 1 <= runs <= MAX_RUNS:
        raise InputError(f"--runs {runs}: must lie in 1..{MAX_RUNS}")
    if not 0 <= machine_draws <= MAX_RUNS // runs:
        raise InputError(f"--machine-draws {machine_draws}: must lie in 0..{MAX_RUNS // runs} "
                         f"(runs x machine draws at most {MAX_RUNS})")
    if not (math.isfinite(window_turns) and 0 < window_turns <= 1000):
        raise InputError(f"--window-turns {window_turns}: must lie in (0, 1000] turns")
    if tension_layers < 0:
        raise InputError(f"--tension-layers {tension_layers}: must be 0 (every layer) or more")
    if not 0 <= seed < 2**63:
        raise InputError(f"--seed {seed}: must lie in 0..{2**63 - 1} (it is a column of the table)")


def _inputs(o: StudyOptions, command: str):
    """(coil spec, tolerances, limits, output folder), the options checked first."""
    from fogwind.coil.spec import load_spec
    from fogwind.outputs import folder_target
    from fogwind.production.limits import load_limits
    from fogwind.production.variation import load_variation

    check_counts(o.runs, o.window_turns, o.tension_layers, o.seed, o.machine_draws)
    if o.machine is not None and not o.machine.is_file():
        raise InputError(f"--machine {o.machine}: file not found")
    coil = load_spec(o.spec)
    tolerances = load_variation(o.variation)
    limits = load_limits(o.limits, o.limit_options or {})
    folder = folder_target(o.out or Path("reports") / f"{command}-{o.spec.stem}")
    return coil, tolerances, limits, folder


def plan_yield(o: StudyOptions, *, speed_dps: Optional[float] = None, slow_speed_dps: Optional[float] = None,
               tension_g: Optional[float] = None) -> StudyPlan:
    """``fogwind yield``: one design (the speeds [deg/s] and tension [gram-force] as
    ``fogwind program`` would choose them, or these), ``o.runs`` coils of it (on each of
    ``o.machine_draws`` machines of the model's uncertainty, when given)."""
    from fogwind.production.design import design_of

    coil, tolerances, limits, folder = _inputs(o, "yield")
    design = design_of(coil, machine_path=o.machine, model=o.model, model_profile=o.model_profile,
                       speed_dps=speed_dps, slow_speed_dps=slow_speed_dps, tension_g=tension_g)
    machines = None
    if o.machine_draws:
        from fogwind.production.machines import check_machines
        from fogwind.tension.unit_model import model_machine_draws

        machines = model_machine_draws(o.model, o.machine_draws, o.seed)
        check_machines(design, machines)
    return StudyPlan("yield", [design], o, coil, tolerances, limits, folder, machines)


def plan_sweep(o: StudyOptions, axes: list[str]) -> StudyPlan:
    """``fogwind sweep``: a design per point of the grid of ``axes`` (``KEY=V1,V2,...`` each),
    ``o.runs`` coils of each; at most :data:`MAX_SWEEP_COILS` coils in all."""
    from fogwind.production.sweep import grid, parse_axes, point_design

    check_counts(o.runs, o.window_turns, o.tension_layers, o.seed)
    parsed = parse_axes(axes)
    coil, tolerances, limits, folder = _inputs(o, "sweep")
    base = {"machine_path": o.machine, "model": o.model, "model_profile": o.model_profile}
    points = grid(parsed)
    if o.runs * len(points) > MAX_SWEEP_COILS:
        raise InputError(f"--runs {o.runs}: {o.runs * len(points)} coils over {len(points)} design points; "
                         f"keep runs x points at most {MAX_SWEEP_COILS}")
    designs = [point_design(coil, point, base) for point in points]
    return StudyPlan("sweep", designs, o, coil, tolerances, limits, folder)

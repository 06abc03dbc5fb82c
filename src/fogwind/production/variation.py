"""What varies from coil to coil, and one coil's draw of it from a seed and its run number.

A :class:`Variation` holds the tolerances (``production/variation.toml``, or a user's
file through :func:`load_variation`): plant parameters of the supply-unit model as
+- percent bands, and the ride clamps' unbalance (amplitude band, phase band). Beyond
those, every coil draws a new fiber diameter profile, a new camera-noise realisation and
new load-cell noise / machine-disturbance streams.

:func:`draw` turns ``(seed, run)`` into a :class:`CoilDraw` through
``numpy.random.SeedSequence(seed, spawn_key=(run,))``: the draw depends on nothing else
(not on the worker, the process or the order runs are done in), which is what makes a
yield study give the same rows in-process and on any cluster.

Plant values are drawn uniformly in their band (a part is in tolerance or rejected: the
uniform law is the widest spread a tolerance allows); so are the unbalance's amplitude
and phase.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
from pydantic import Field

from fogwind.config import StrictModel, read_toml, validate
from fogwind.tension.unit_model import SupplyUnitModel

#: the plant parameters a variation file may give a tolerance for (PlantParams names)
VARIED_PLANT = ("J_s", "J_d", "M_d", "B_rs", "B_rd", "B_ld", "k1", "k2", "c1", "c2", "coulomb_friction_N")
#: seeds drawn per coil are below this (they shift numpy seeds, which take any int >= 0)
SEED_SPAN = 1 << 30


class PlantTolerances(StrictModel):
    """+- percent of the unit model's value, per plant parameter (0 or absent: fixed)."""

    J_s: float = Field(0.0, ge=0, lt=100)
    J_d: float = Field(0.0, ge=0, lt=100)
    M_d: float = Field(0.0, ge=0, lt=100)
    B_rs: float = Field(0.0, ge=0, lt=100)
    B_rd: float = Field(0.0, ge=0, lt=100)
    B_ld: float = Field(0.0, ge=0, lt=100)
    k1: float = Field(0.0, ge=0, lt=100)
    k2: float = Field(0.0, ge=0, lt=100)
    c1: float = Field(0.0, ge=0, lt=100)
    c2: float = Field(0.0, ge=0, lt=100)
    coulomb_friction_N: float = Field(0.0, ge=0, lt=100)


class UnbalanceTolerance(StrictModel):
    """The ride clamps' unbalance on the theta axis: +- % of its amplitude, +- deg of its phase."""

    amplitude_pct: float = Field(0.0, ge=0, lt=100)
    phase_deg: float = Field(0.0, ge=0, le=180)


class Variation(StrictModel):
    """Coil-to-coil tolerances (see the module docstring)."""

    plant: PlantTolerances = Field(default_factory=PlantTolerances)
    unbalance: UnbalanceTolerance = Field(default_factory=UnbalanceTolerance)


def default_variation_path() -> Path:
    """The shipped coil-to-coil variation file (``fogwind/production/variation.toml``)."""
    return Path(str(resources.files("fogwind.production") / "variation.toml"))


def load_variation(path: str | Path | None = None) -> Variation:
    """The shipped tolerances, or a user's file (any subset of its keys; the rest are 0:
    fixed). Errors name the file and the dotted key."""
    if path is None:
        return validate(Variation, read_toml(default_variation_path()), str(default_variation_path()))
    return validate(Variation, read_toml(path), str(path))


@dataclass(frozen=True)
class CoilDraw:
    """One coil's draw: its run number and seeds, and the values that vary.

    ``fiber_seed``: the diameter profile's seed; ``camera_seed``: the placement seed the
    camera noise runs on; ``noise_seed``: the shift of the load-cell noise and
    disturbance seeds; ``plant_factors``: multiplier per varied plant parameter;
    ``unbalance_factor`` and ``unbalance_phase_shift_deg``: on the model's unbalance.
    """

    run: int
    seed: int
    fiber_seed: int
    camera_seed: int
    noise_seed: int
    plant_factors: dict[str, float]
    unbalance_factor: float
    unbalance_phase_shift_deg: float

    def apply(self, model: SupplyUnitModel) -> SupplyUnitModel:
        """``model`` with this coil's plant values and unbalance."""
        plant = model.plant.model_copy(update={k: getattr(model.plant, k) * f for k, f in self.plant_factors.items()})
        theta = model.disturbances.theta_axis
        axis = theta.model_copy(update={"unbalance_Nm": theta.unbalance_Nm * self.unbalance_factor,
                                        "unbalance_phase_deg": theta.unbalance_phase_deg
                                        + self.unbalance_phase_shift_deg})
        dist = model.disturbances.model_copy(update={"theta_axis": axis})
        return model.model_copy(update={"plant": plant, "disturbances": dist})

    def columns(self) -> dict[str, float | int]:
        """The draw as flat table columns (``plant_J_s_factor`` ...)."""
        cols: dict[str, float | int] = {"run": self.run, "seed": self.seed, "fiber_seed": self.fiber_seed,
                                        "camera_seed": self.camera_seed, "noise_seed": self.noise_seed,
                                        "unbalance_factor": self.unbalance_factor,
                                        "unbalance_phase_shift_deg": self.unbalance_phase_shift_deg}
        for name in VARIED_PLANT:
            cols[f"plant_{name}_factor"] = self.plant_factors.get(name, 1.0)
        return cols


def draw(variation: Variation, seed: int, run: int) -> CoilDraw:
    """Coil ``run`` of a study seeded ``seed`` (both ints >= 0): deterministic in (seed, run)."""
    rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(int(run),)))
    fiber_seed, camera_seed, noise_seed = (int(v) for v in rng.integers(0, SEED_SPAN, size=3))
    u = rng.uniform(-1.0, 1.0, size=len(VARIED_PLANT) + 2)   # drawn whether used or not: adding a
    tol = variation.plant                                    # tolerance does not move the others
    factors = {name: 1.0 + getattr(tol, name) / 100.0 * float(u[i])
               for i, name in enumerate(VARIED_PLANT) if getattr(tol, name) > 0}
    ub = variation.unbalance
    unbalance = 1.0 + ub.amplitude_pct / 100.0 * float(u[-2])
    phase = ub.phase_deg * float(u[-1])
    return CoilDraw(int(run), int(seed), fiber_seed, camera_seed, noise_seed, factors, unbalance,
                    phase if math.isfinite(phase) else 0.0)

"""The supply-unit model: one parameter set, one home, named profiles.

A :class:`SupplyUnitModel` is everything that decides how one supply unit's tension
behaves: the plant (:class:`~fogwind.tension.plant.PlantParams`), the two loops and the
feedforward (:class:`~fogwind.tension.control.ControllerConfig`), the feedback sensors'
quantization (:class:`~fogwind.tension.disturbances.SensorModel`), the load-cell noise
the thesis simulated (:class:`~fogwind.tension.disturbances.LoadCellNoise`, chapter 4)
and the disturbances the thesis measured on the machine
(:class:`~fogwind.tension.machine_disturbances.MachineDisturbances`, section 4.3: load
cell, spinning shaft, jogs: sensor noise measured without fiber; the theta axis with its
friction, unbalance and 59.62 Hz shaft mode, which moves the fiber's end).

Every caller builds its unit from one of these: ``fogwind simulate`` and ``fogwind
reproduce`` (through scenarios), the machine twin (``Twin(unit_model=...)``), its dry run
(the equilibrium model reads the same plant), the ride calibration and the batch runner.

Model files (``tension/models/*.toml``, or a path) hold the tables above and named
profiles, each a partial set of the same tables merged over the base::

    [plant] ...             # SI, see PlantParams
    [controller] ...        # loops, Gain 1, feedforward
    [sensors] ...
    [noise] ...             # the thesis's simulated load-cell noise
    [disturbances] ...      # the machine's measured disturbances
    [profiles.idealized]    # e.g. the thesis's SIMULINK conditions
    disturbances.enabled = false
    [controllers.fogwind_ff] # a named controller set: a partial [controller] over the base
    feedforward.source = "theta_reference"

Two more tables describe what the model does not know (format and loader:
:mod:`fogwind.tension.uncertainty`): ``[priors]``, the calibrated parameters' priors, and
``[uncertainty]``, the spreads the posterior (``<model>_posterior.csv`` beside the file)
does not cover; :func:`model_machine_draws` draws machines from both.

A machine file's unit picks a controller set by name (``[units.A] controller = ...``,
:meth:`SupplyUnitModel.with_controller`); the base ``[controller]`` is the thesis's PID.

Unknown keys, impossible values and a profile the file does not define are one
:class:`~fogwind.errors.InputError` line naming the file and the dotted key.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any

from pydantic import Field

from fogwind.config import StrictModel, merge, read_toml, validate, with_values
from fogwind.errors import InputError, did_you_mean
from fogwind.tension.control import ControllerConfig
from fogwind.tension.controller_sets import BASE_CONTROLLER
from fogwind.tension.disturbances import LoadCellNoise, SensorModel
from fogwind.tension.machine_disturbances import MachineDisturbances
from fogwind.tension.plant import PlantParams
from fogwind.tension.uncertainty import (MachineDraws, Posterior, Prior, load_posterior, machine_draws, parse_priors,
                                         parse_uncertainty)

#: the shipped model the twin and the thesis reproductions use
DEFAULT_MODEL = "thesis"
#: the profile of a machine that winds (every measured disturbance on)
MACHINE_PROFILE = "machine"
MODEL_TABLES = ("plant", "controller", "sensors", "noise", "disturbances")
#: the named tables a model file may hold besides MODEL_TABLES
NAMED_TABLES = ("profiles", "controllers", "priors", "uncertainty")


class SupplyUnitModel(StrictModel):
    """One supply unit: plant + loops + feedforward + sensors + disturbances (SI inside)."""

    plant: PlantParams = Field(default_factory=PlantParams)
    controller: ControllerConfig = Field(default_factory=ControllerConfig)
    sensors: SensorModel = Field(default_factory=SensorModel)
    noise: LoadCellNoise = Field(default_factory=LoadCellNoise)
    disturbances: MachineDisturbances = Field(default_factory=MachineDisturbances)
    controllers: dict[str, ControllerConfig] = Field(
        default_factory=dict, description="named controller sets (the model file's [controllers.NAME])")

    def with_controller(self, name: str | None) -> "SupplyUnitModel":
        """A copy running controller set ``name`` (None or ``BASE_CONTROLLER``, ``thesis_pid``:
        this model's own ``[controller]``). An unknown name is a ValueError listing the sets."""
        if name is None or name == BASE_CONTROLLER:
            return self
        if name not in self.controllers:
            raise ValueError(f"no controller set {name!r}{did_you_mean(name, [BASE_CONTROLLER, *self.controllers])} in the unit model "
                             f"(sets: {', '.join([BASE_CONTROLLER, *sorted(self.controllers)])})")
        return self.model_copy(update={"controller": self.controllers[name]})

    def with_gains(self, gains: dict[str, float]) -> "SupplyUnitModel":
        """A copy with loop gains replaced: keys ``loop1_kp`` ... ``loop2_kd`` (the machine
        file's per-unit names), any subset."""
        loops = {}
        for name in ("loop1", "loop2"):
            prefix = f"{name}_"
            update = {k.removeprefix(prefix): v for k, v in gains.items() if k.startswith(prefix)}
            loops[name] = getattr(self.controller, name).model_copy(update=update)
        unknown = sorted(k for k in gains if not k.startswith(("loop1_", "loop2_")))
        if unknown:
            raise ValueError(f"unknown gain keys {unknown}: expected loop1_* or loop2_*")
        return self.model_copy(update={"controller": self.controller.model_copy(update=loops)})

    def with_values(self, values: dict[str, Any], source: str = "override") -> "SupplyUnitModel":
        """A copy with dotted keys of its tables set (``{"plant.k1": 12.0}``; tables
        :data:`MODEL_TABLES`), e.g. a machine draw of the posterior. Unknown keys and values
        a table rejects are one InputError naming ``source`` and the key."""
        return with_values(self, values, MODEL_TABLES, source)

    def without_disturbances(self) -> "SupplyUnitModel":
        """A copy without the machine's measured disturbances (load-cell noise streams, fiber
        vibration, jogs, the theta axis's unbalance wobble): the shaft turns exactly at its
        speed profile and the load cell reads the fiber."""
        return self.model_copy(update={"disturbances": self.disturbances.model_copy(update={"enabled": False})})

    def gains(self) -> dict[str, float]:
        """The loop gains as ``loop1_kp`` ... ``loop2_kd``."""
        return {f"{lp}_{k}": getattr(getattr(self.controller, lp), k) for lp in ("loop1", "loop2")
                for k in ("kp", "ki", "kd")}


def _models_dir() -> Path:
    return Path(str(resources.files("fogwind.tension") / "models"))


def shipped_models() -> list[str]:
    """Names of the model files the package ships (``tension/models/*.toml``)."""
    return sorted(p.stem for p in _models_dir().glob("*.toml"))


def model_path(name: str | Path, relative_to: Path | None = None) -> Path:
    """A shipped model by name (no ``/``), else a TOML path (relative to ``relative_to``'s folder)."""
    shipped = _models_dir() / f"{name}.toml"
    if isinstance(name, str) and "/" not in name and shipped.is_file():
        return shipped
    path = Path(name)
    if not path.is_absolute() and relative_to is not None:
        path = relative_to.parent / path
    if not path.is_file():
        raise InputError(f"{path}: no such model file, and not a shipped model (shipped: {', '.join(shipped_models())})")
    return path


def model_tables(name: str | Path = DEFAULT_MODEL, profile: str | None = MACHINE_PROFILE, *,
                 relative_to: Path | None = None) -> tuple[dict[str, Any], str]:
    """The raw tables of model ``name`` with ``profile`` merged in, and the source label
    for messages (``file [profiles.NAME]``). ``profile=None``: the base tables only."""
    path = model_path(name, relative_to)
    data = read_toml(path)
    profiles = data.pop("profiles", {})
    controllers = data.pop("controllers", {})
    data.pop("priors", None)  # the calibration's priors: model_priors()
    data.pop("uncertainty", None)  # the spreads the posterior does not cover: model_uncertainty()
    if not isinstance(controllers, dict) or not all(isinstance(v, dict) for v in controllers.values()):
        raise InputError(f"{path}: controllers: must be a table of named controller sets ([controllers.NAME])")
    if not isinstance(profiles, dict):
        raise InputError(f"{path}: profiles: must be a table of named profiles")
    unknown = sorted(set(data) - set(MODEL_TABLES))
    if unknown:
        raise InputError(f"{path}: {unknown[0]}: unknown table (a model file has {', '.join(MODEL_TABLES)}, "
                         "[profiles.NAME], [controllers.NAME], [priors] and [uncertainty])")
    source = str(path)
    if profile is not None:
        if profile not in profiles:
            raise InputError(f"{path}: profiles.{profile}: no such profile (profiles: {', '.join(sorted(profiles)) or 'none'})")
        over = profiles[profile]
        bad = sorted(set(over) - set(MODEL_TABLES))
        if bad:
            raise InputError(f"{path}: profiles.{profile}.{bad[0]}: unknown table (a profile sets {', '.join(MODEL_TABLES)})")
        data = merge(data, over)
        source = f"{path} [profiles.{profile}]"
    base = data.get("controller", {})
    data["controllers"] = {name: merge(base, over) for name, over in controllers.items()}
    return data, source


def model_priors(name: str | Path = DEFAULT_MODEL, *, relative_to: Path | None = None) -> dict[str, Prior]:
    """The ``[priors]`` table of model ``name``: each calibrated parameter's prior and source
    (empty when the model file has none). Format: :mod:`fogwind.tension.uncertainty`."""
    path = model_path(name, relative_to)
    return parse_priors(read_toml(path).get("priors", {}), str(path))


def model_uncertainty(name: str | Path = DEFAULT_MODEL, *, relative_to: Path | None = None) -> dict[str, Prior]:
    """The ``[uncertainty]`` table of model ``name``: the spreads its posterior does not cover
    (line frequency, damping, ...), each with its source (empty when the file has none)."""
    path = model_path(name, relative_to)
    return parse_uncertainty(read_toml(path).get("uncertainty", {}), str(path))


def model_machine_draws(name: str | Path = DEFAULT_MODEL, n: int = 100, seed: int = 0) -> MachineDraws:
    """``n`` machines of model ``name``: its posterior (else its priors, labelled prior
    predictive; else the nominal model) and its ``[uncertainty]`` spreads
    (:func:`fogwind.tension.uncertainty.machine_draws`)."""
    path = model_path(name)
    return machine_draws(path, n, seed, priors=model_priors(path), uncertainty=model_uncertainty(path))


def model_posterior(name: str | Path = DEFAULT_MODEL, *, relative_to: Path | None = None) -> Posterior | None:
    """The posterior draws shipped beside model ``name`` (``<model>_posterior.csv``), or None."""
    return load_posterior(model_path(name, relative_to))


def load_unit_model(name: str | Path = DEFAULT_MODEL, profile: str | None = MACHINE_PROFILE,
                    overrides: dict[str, Any] | None = None) -> SupplyUnitModel:
    """The validated model ``name`` (shipped name or path) in ``profile``, with optional
    ``overrides`` (the same tables) merged last. Errors name the file, profile and key."""
    data, source = model_tables(name, profile)
    if overrides:
        data = merge(data, overrides)
    return validate(SupplyUnitModel, data, source)

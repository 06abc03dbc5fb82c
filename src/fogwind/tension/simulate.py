"""Scenarios: one supply unit winding under tension control, from a TOML file to a report.

A scenario names its conditions (a shipped file under ``tension/conditions/`` or a path:
the record length, set tension, winding profile, and the unit model and profile to run,
see :mod:`fogwind.tension.unit_model`); the model's tables, then the conditions', then
the scenario's own are merged key by key. Case switches (``friction``,
``noise.enabled``, ``profile.slow_zone``, ``feedforward``, ``fiber``, ``jogging``)
select the thesis's cases. Quantities at the top level carry their unit
(``duration = "10 s"``, ``tension = "6 g"``); tables use unit-suffixed keys
(``speed_dps``) or SI (the ``[plant]`` table).

With the model's machine disturbances on (``disturbances.enabled``), the product fiber's
speed is the theta axis's actual motion under its servo and unbalance, the analog
feedforward reads that axis's motor command, and the load cell adds the measured
disturbances (:mod:`fogwind.tension.machine_disturbances`); without them the fiber
speed is the profile's.

This module is the high-level layer over :mod:`fogwind.tension.kernel` (it builds the
arrays and reads the record back); nothing here is compiled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Annotated, Any

import numpy as np
from pydantic import BeforeValidator, Field

from fogwind import units
from fogwind.config import StrictModel, merge, read_toml, validate, with_value
from fogwind.errors import DivergenceError, InputError
from fogwind.outputs import save_figure
from fogwind.tension.control import ControllerConfig, fiber_acceleration_from_profile, fiber_acceleration_from_theta_command
from fogwind.tension.disturbances import LoadCellNoise, SensorModel
from fogwind.tension.machine_disturbances import LoadCellDisturbance, MachineDisturbances, ThetaAxisMotion
from fogwind.tension.plant import PlantParams
from fogwind.tension.profiles import SpeedProfile, theta_command
from fogwind.tension.theta_feedforward import feedforward_from_theta_reference
from fogwind.tension.unit_model import DEFAULT_MODEL, SupplyUnitModel, model_tables


def _quantity(dimension: str):
    return BeforeValidator(lambda v: units.parse_quantity(v, dimension))


MAX_RECORD_ROWS = 5_000_000  # 440 MB of float64 record at most

Force = Annotated[float, _quantity("force")]
Time = Annotated[float, _quantity("time")]
Frequency = Annotated[float, _quantity("frequency")]


#: the scenario tables :meth:`Scenario.with_values` can set keys in
VALUE_TABLES = ("plant", "controller", "noise", "sensors", "disturbances", "profile")


class Scenario(StrictModel):
    """One tension-control simulation (see the module docstring for the file layout)."""

    name: str = Field("scenario", description="case name used in reports")
    description: str = ""
    conditions: str = Field("chapter4", description="shipped conditions name or TOML path")
    model: str = Field(DEFAULT_MODEL, description="unit model: shipped name or TOML path")
    model_profile: str | None = Field(None, description="the model's profile (None: its base tables)")
    controller_set: str | None = Field(None, description="the model's named controller set to run "
                                       "([controllers.NAME]; None: its base [controller], the thesis's PID)")
    duration: Time = Field(10.0, gt=0, description="simulated time, e.g. \"10 s\"")
    tension: Force = Field(units.gf_to_n(6.0), gt=0, description="set tension, e.g. \"6 g\"")
    record_rate: Frequency = Field(500.0, gt=0, description="record (DAQ) rate, e.g. \"500 Hz\"")
    settle_band: Force = Field(units.gf_to_n(0.5), gt=0, description="settling band around the set tension")
    friction: bool = Field(True, description="dancer-motor coulomb friction on (level in [plant])")
    feedforward: bool = Field(False, description="disturbance feedforward on loop 1")
    fiber: bool = Field(True, description="fiber attached and wound (false: the load cell alone, thesis Figs 4.16-4.18)")
    jogging: bool = Field(True, description="the supply unit jogs once per revolution at the jog zone "
                          "(rings the load cell when the machine disturbances are on)")
    plant: PlantParams = Field(default_factory=PlantParams)
    controller: ControllerConfig = Field(default_factory=ControllerConfig)
    profile: SpeedProfile = Field(default_factory=SpeedProfile)
    noise: LoadCellNoise = Field(default_factory=LoadCellNoise)
    sensors: SensorModel = Field(default_factory=SensorModel)
    disturbances: MachineDisturbances = Field(default_factory=MachineDisturbances)

    @property
    def n_steps(self) -> int:
        """Control periods in the run."""
        return int(round(self.duration * self.controller.sample_rate_hz))

    @property
    def decimation(self) -> int:
        """Control periods per recorded sample."""
        return max(1, int(round(self.controller.sample_rate_hz / self.record_rate)))

    def effective_plant(self) -> PlantParams:
        """The plant the run uses (dancer friction off when ``friction`` is false)."""
        return self.plant if self.friction else self.plant.model_copy(update={"coulomb_friction_N": 0.0})

    def with_values(self, values: dict[str, Any], source: str = "override") -> "Scenario":
        """A copy with dotted keys of its tables set (``{"plant.coulomb_friction_N": 0.01,
        "controller.loop2.kp": 1.5}``); tables: :data:`VALUE_TABLES`. Unknown keys and
        values a table rejects are one InputError naming ``source`` and the key."""
        tables: dict[str, dict] = {}
        for key, value in values.items():
            top, _, rest = key.partition(".")
            if top not in VALUE_TABLES or not rest:
                raise InputError(f"{source}: {key}: only keys inside {', '.join(VALUE_TABLES)} can be set")
            tables[top] = with_value(tables.get(top, getattr(self, top).model_dump()), rest, value, f"{source}: {key}")
        update = {top: validate(type(getattr(self, top)), data, f"{source} [{top}]") for top, data in tables.items()}
        return self.model_copy(update=update)

    def unit_model(self) -> SupplyUnitModel:
        """The supply-unit model this scenario runs (friction as the case switch has it)."""
        return SupplyUnitModel(plant=self.effective_plant(), controller=self.controller, sensors=self.sensors,
                               noise=self.noise, disturbances=self.disturbances)


# --- finding and loading scenario files ------------------------------------------------------

def _package_dir(sub: str) -> Path:
    return Path(str(resources.files("fogwind.tension") / sub))


def _shipped(kind: str) -> list[str]:
    """Names of the ``kind`` files the package ships (``tension/<kind>/*.toml``)."""
    return sorted(p.stem for p in _package_dir(kind).glob("*.toml"))


def _shipped_or_file(kind: str, what: str, name: str | Path, relative_to: Path | None = None) -> Path:
    """A shipped ``kind`` file by name (a string without ``/``), else a TOML path; a relative
    path is taken beside ``relative_to`` when given. InputError names the path and lists the shipped."""
    shipped = _package_dir(kind) / f"{name}.toml"
    if isinstance(name, str) and "/" not in name and shipped.is_file():
        return shipped
    path = Path(name)
    if not path.is_absolute() and relative_to is not None:
        path = relative_to.parent / path
    if not path.exists():
        raise InputError(f"{path}: no such {what} file, and not a shipped {what} "
                         f"(shipped: {', '.join(_shipped(kind))})")
    return path


def shipped_scenarios() -> list[str]:
    """Names of the scenarios the package ships (``tension/scenarios/*.toml``)."""
    return _shipped("scenarios")


def shipped_conditions() -> list[str]:
    """Names of the conditions files the package ships (``tension/conditions/*.toml``)."""
    return _shipped("conditions")


def scenario_path(name_or_path: str | Path) -> Path:
    """A shipped scenario by name, else a path to a user TOML file."""
    return _shipped_or_file("scenarios", "scenario", name_or_path)


def conditions_path(name: str, relative_to: Path | None = None) -> Path:
    """Shipped conditions by name, else a TOML path (relative to the scenario file)."""
    return _shipped_or_file("conditions", "conditions", name, relative_to)


def _name_key(data: dict[str, Any], key: str, default: str | None, path: Path) -> str | None:
    value = data.get(key, default)
    if value is not None and not isinstance(value, str):
        raise InputError(f"{path}: {key}: must be a name or a path string (got {value!r})")
    return value


def load_scenario(name_or_path: str | Path) -> Scenario:
    """Read a scenario, merge it over its conditions and their unit model, and validate it.

    Errors name the scenario file and the dotted key (one line, ``InputError``).
    """
    path = scenario_path(name_or_path)
    data = read_toml(path)
    cond_file = conditions_path(_name_key(data, "conditions", "chapter4", path), path)
    cond = read_toml(cond_file)
    merged = merge(cond, data)
    model = _name_key(merged, "model", DEFAULT_MODEL, path)
    profile = _name_key(merged, "model_profile", None, path)
    tables, _ = model_tables(model, profile, relative_to=cond_file if "model" not in data else path)
    sets = tables.pop("controllers")
    chosen = _name_key(merged, "controller_set", None, path)
    if chosen is not None:
        if chosen not in sets:
            raise InputError(f"{path}: controller_set: no controller set {chosen!r} in model {model} "
                             f"(sets: {', '.join(sorted(sets)) or 'none'})")
        tables["controller"] = sets[chosen]
    data.setdefault("name", path.stem)
    sc = validate(Scenario, merge(tables, merge(cond, data)), str(path))
    rows = sc.duration * min(sc.record_rate, sc.controller.sample_rate_hz)
    if rows > MAX_RECORD_ROWS:
        raise InputError(f"{path}: record_rate: {rows:.3g} record rows for {sc.duration:g} s; keep duration x "
                         f"record_rate below {MAX_RECORD_ROWS:.0e} (e.g. record_rate = \"{MAX_RECORD_ROWS / sc.duration:.3g} Hz\")")
    return sc


# --- running ------------------------------------------------------------------------------------

@dataclass
class SimulationResult:
    """The record and metrics of one scenario run (SI arrays, metrics in grams)."""

    scenario: Scenario
    t: np.ndarray
    signals: dict[str, np.ndarray]
    metrics: dict[str, float]
    diverged_at_s: float | None = None
    extras: dict[str, Any] = field(default_factory=dict)

    def tension_g(self) -> np.ndarray:
        """The true fiber tension of the load cell's segment (segment 2) at each recorded sample [g]."""
        return units.n_to_gf(self.signals["tension_N"])

    def load_cell_g(self) -> np.ndarray:
        """What the load cell reads at each recorded sample [g]: its segments' real tension
        plus the sensor noise, quantized by the DAQ (``signals["tension_meas_N"]``)."""
        return units.n_to_gf(self.signals["tension_meas_N"])

    def coil_tension_g(self) -> np.ndarray:
        """What the coil receives at each recorded sample [g]: the tension of segment 3 at
        the product spool (``signals["tension_coil_N"]``; the load-cell segment's tension
        where the model has no guide-wheel dynamics)."""
        return units.n_to_gf(self.signals["tension_coil_N"])

    def to_json(self) -> dict[str, Any]:
        return {"name": self.scenario.name, "diverged_at_s": self.diverged_at_s, **self.metrics}


def tension_metrics(t: np.ndarray, tension_N: np.ndarray, set_N: float, motion_start_s: float,
                    settle_band_N: float) -> dict[str, float]:
    """Mean, std (whole record), peak deviation and settling time of a tension record.

    ``settling_time_s``: time from the start of motion until the tension last leaves
    the band ``set +- settle_band`` (0 if it never leaves it).
    """
    g = units.n_to_gf(tension_N)
    dev = np.abs(tension_N - set_N)
    outside = np.nonzero((dev > settle_band_N) & (t >= motion_start_s))[0]
    settle = float(t[outside[-1]] - motion_start_s) if outside.size else 0.0
    return {
        "mean_g": float(g.mean()),
        "std_g": float(g.std()),
        "peak_deviation_g": float(units.n_to_gf(dev.max())),
        "settling_time_s": settle,
    }


AVERAGE_S = 0.05   # thesis 4.3: the DAQ record averaged over 50 ms blocks


def measured_metrics(meas_N: np.ndarray, record_rate_hz: float) -> dict[str, float]:
    """The load cell's figures as the thesis reports them: ``std_measured_g`` (raw, at the
    record rate) and ``avg_std_measured_g`` (std of the 50 ms block means) [g]."""
    g = units.n_to_gf(np.asarray(meas_N, dtype=float))
    m = max(1, int(round(AVERAGE_S * record_rate_hz)))
    nb = g.size // m
    avg = g[:nb * m].reshape(nb, m).mean(axis=1) if nb else g[:0]
    return {"std_measured_g": float(g.std()), "avg_std_measured_g": float(avg.std()) if nb else 0.0}


def coil_metrics(coil_N: np.ndarray, record_rate_hz: float) -> dict[str, float]:
    """What the coil receives, as the thesis reports tension: ``mean_coil_g``, ``std_coil_g``
    (raw, at the record rate) and ``avg_std_coil_g`` (std of the 50 ms block means) [g]."""
    m = measured_metrics(coil_N, record_rate_hz)
    return {"mean_coil_g": float(units.n_to_gf(np.mean(coil_N))) if len(coil_N) else 0.0,
            "std_coil_g": m["std_measured_g"], "avg_std_coil_g": m["avg_std_measured_g"]}


@dataclass
class ShaftInputs:
    """The product spool's motion over a scenario and what it makes (SI, per control step).

    ``theta, omega``: the axis's actual angle [rad] and speed [rad/s] (the profile's
    when the machine disturbances are off); ``command``: the theta motor's torque
    command [N m]; ``f_p``: the product spool's surface speed along the fiber (the axis's
    speed and its shaft mode's times the winding radius; 0 without fiber); ``ff``: the
    feedforward signal (estimated fiber acceleration [m/s^2], gain included for the
    analog source); ``disturbance``: the additive load-cell disturbance [N].
    """

    theta: np.ndarray
    omega: np.ndarray
    command: np.ndarray
    f_p: np.ndarray
    ff: np.ndarray
    disturbance: np.ndarray


def shaft_inputs(sc: Scenario, *, seed_offset: int = 0) -> ShaftInputs:
    """The per-step inputs of ``sc`` that come from the product spool and the machine."""
    n, dt = sc.n_steps, sc.controller.dt
    theta_ref, omega_ref = sc.profile.angular_speed(n + 1, dt)
    d = sc.disturbances
    ax = d.theta_axis
    if d.enabled:
        motion = ThetaAxisMotion(ax, dt, mode=d.shaft_mode, seed=d.seed, seed_offset=seed_offset)
        theta, omega, command, mode_rate = motion.advance(theta_ref[:n], omega_ref[:n], float(omega_ref[n]))
        stream = LoadCellDisturbance(d, dt, jog_start_deg=sc.profile.jog_start_deg, seed_offset=seed_offset)
        disturbance = stream.samples(omega, theta, spinning=True, jogging=sc.jogging)
    else:
        theta, omega = theta_ref[:n], omega_ref[:n]
        command = theta_command(theta_ref, omega_ref, dt, ax.inertia_kgm2, ax.viscous_Nms)[:n]
        mode_rate = np.zeros(n)
        disturbance = np.zeros(n)
    radius = sc.profile.winding_radius_m
    # the fiber's end: the product spool's surface, with the axis and its shaft mode
    f_p = (omega + mode_rate) * radius if sc.fiber else np.zeros(n)
    fc = sc.controller.feedforward
    if fc.source == "profile":
        ff = fiber_acceleration_from_profile(omega_ref * radius, dt)[:n]
    elif fc.source == "theta_reference":
        ff = feedforward_from_theta_reference(omega_ref, dt, radius, sc.effective_plant())[:n]
    else:
        ff = fc.analog_gain * fiber_acceleration_from_theta_command(command, ax.inertia_kgm2, radius)
    return ShaftInputs(theta, omega, command, f_p, ff, disturbance)


@dataclass
class KernelInputs:
    """Everything one kernel run of a scenario needs (float64 SI arrays, see
    :mod:`fogwind.tension.kernel`): initial state ``x0``, plant ``p``, controller ``c``,
    settings ``flags``, per-step inputs ``f_p, ff, noise``, and for the metrics the set
    tension, the settling band [N] and the motion start [s]."""

    x0: np.ndarray
    p: np.ndarray
    c: np.ndarray
    flags: np.ndarray
    f_p: np.ndarray
    ff: np.ndarray
    noise: np.ndarray
    tension_N: float
    band_N: float
    motion_start_s: float
    theta: np.ndarray | None = None  # the shaft's actual angle [rad] and speed [rad/s] per step
    omega: np.ndarray | None = None  # (what the learning controller indexes its memory by)


def kernel_inputs(sc: Scenario, *, shared: KernelInputs | None = None, seed_offset: int = 0) -> KernelInputs:
    """The kernel arrays of ``sc`` (ACTIVE tension mode from steady rest).

    The one place a scenario becomes kernel arrays (:func:`run_scenario` and the batch
    runner both use it). With ``shared`` the per-step inputs and settings (``flags, f_p,
    ff, noise``) are taken from it and only the plant, controller and initial state are
    built (a grid point of the same scenario). ``seed_offset`` shifts the seeds of the
    load-cell noise and the machine disturbances (another realisation).
    """
    from fogwind.tension import kernel as K

    plant = sc.effective_plant()
    c = K.controller_array(sc.controller, plant, daq_lsb_N=sc.sensors.daq_lsb_N(), daq_range_N=sc.sensors.daq_range_N(),
                           encoder_lsb_m=sc.sensors.encoder_lsb_m(plant.arm_length), decimation=sc.decimation)
    x0 = K.initial_state(plant, sc.tension, 0.0, gain1=sc.controller.gain1)
    if shared is not None:
        return KernelInputs(x0, plant.to_array(), c, shared.flags, shared.f_p, shared.ff, shared.noise,
                            shared.tension_N, shared.band_N, shared.motion_start_s)
    n, dt = sc.n_steps, sc.controller.dt
    shaft = shaft_inputs(sc, seed_offset=seed_offset)
    noise_model = sc.noise if seed_offset == 0 else sc.noise.model_copy(update={"seed": sc.noise.seed + seed_offset})
    noise = noise_model.samples(n, dt) + shaft.disturbance
    flags = K.settings_array(tension_set_N=sc.tension, feedforward=sc.feedforward)
    return KernelInputs(x0, plant.to_array(), c, flags, shaft.f_p, shaft.ff, noise,
                        sc.tension, sc.settle_band, sc.profile.rest_s, shaft.theta, shaft.omega)


def _load_cell_alone(sc: Scenario, seed_offset: int) -> SimulationResult:
    """A scenario without fiber: the load cell reads its noise and the machine's
    disturbances only (thesis Figs 4.16-4.18), quantized as the DAQ does."""
    n, dt = sc.n_steps, sc.controller.dt
    noise = kernel_inputs(sc, seed_offset=seed_offset).noise
    lsb, full = sc.sensors.daq_lsb_N(), sc.sensors.daq_range_N()
    meas = np.clip(np.round(noise / lsb) * lsb if lsb > 0 else noise, -full, full)
    idx = np.arange(0, n, sc.decimation)
    theta, _ = sc.profile.angular_speed(n, dt)
    zero = np.zeros(idx.size)
    signals = {"tension_meas_N": meas[idx], "tension_N": zero, "tension_coil_N": zero, "shaft_rad": theta[idx]}
    metrics = {"mean_g": 0.0, "std_g": 0.0, "peak_deviation_g": 0.0, "settling_time_s": 0.0,
               "mean_coil_g": 0.0, "std_coil_g": 0.0, "avg_std_coil_g": 0.0,
               **measured_metrics(signals["tension_meas_N"], sc.record_rate),
               "dancer_peak_mm": 0.0, "fiber_paid_out_m": 0.0, "fiber_wound_m": 0.0}
    return SimulationResult(sc, idx * dt, signals, metrics)


def run_scenario(sc: Scenario, *, raise_on_divergence: bool = True, progress: bool | None = None,
                 seed_offset: int = 0, inputs: KernelInputs | None = None) -> SimulationResult:
    """Simulate ``sc`` with the compiled kernel (ACTIVE tension mode from steady rest).

    ``seed_offset`` shifts the seeds of every random source (another noise realisation).
    Without fiber (``sc.fiber`` false) the record is the load cell's reading alone.
    ``inputs``: the kernel arrays to run instead of ``kernel_inputs(sc)`` (e.g. the
    controller of ``sc`` on another plant). With ``controller.learning`` enabled the run
    goes through :func:`_run_learning` (the learning controller between kernel blocks).
    """
    from fogwind.tension import kernel as K

    if not sc.fiber:
        return _load_cell_alone(sc, seed_offset)
    k = inputs if inputs is not None else kernel_inputs(sc, seed_offset=seed_offset)
    if sc.controller.learning.enabled:
        return _run_learning(sc, k, raise_on_divergence)
    x, p, c, flags, f_p, ff, noise = k.x0.copy(), k.p, k.c, k.flags, k.f_p, k.ff, k.noise
    dt = sc.controller.dt
    n = sc.n_steps
    out = K.output_buffer(n, sc.decimation)
    block = 20_000
    rows = 0
    diverged_at = None
    show = progress if progress is not None else n > 200_000
    task_iter = range(0, n, block)
    bar = None
    if show:
        from rich.progress import Progress

        bar = Progress(transient=True)
        bar.start()
        task = bar.add_task(f"simulating {sc.name}", total=n)
    try:
        for k0 in task_iter:
            k1 = min(n, k0 + block)
            r, div = K.step_closed_loop(x, p, c, flags, f_p[k0:k1], ff[k0:k1], noise[k0:k1], out[rows:])
            rows += r
            if bar is not None:
                bar.update(task, advance=k1 - k0)
            if div >= 0:
                diverged_at = (k0 + div + 1) * dt
                break
    finally:
        if bar is not None:
            bar.stop()
    return _result(sc, out[:rows], x, diverged_at, raise_on_divergence)


def _result(sc: Scenario, rec: np.ndarray, x: np.ndarray, diverged_at: float | None, raise_on_divergence: bool,
            extra_signals: dict[str, np.ndarray] | None = None, extras: dict[str, Any] | None = None) -> SimulationResult:
    """The :class:`SimulationResult` of a kernel record ``rec`` and end state ``x``."""
    from fogwind.tension import kernel as K

    signals = {name: rec[:, i].copy() for i, name in enumerate(K.OUT_NAMES) if name != "t"}
    signals.update(extra_signals or {})
    t = rec[:, K.O_T].copy()
    if diverged_at is not None:
        if raise_on_divergence:
            raise DivergenceError(f"scenario {sc.name!r}: the loop diverged at t = {diverged_at:.3f} s "
                                  "(tension, spool speed or dancer travel left its physical range; check the gains)")
        metrics = {"mean_g": math.nan, "std_g": math.nan, "peak_deviation_g": math.nan, "settling_time_s": math.nan}
    else:
        metrics = tension_metrics(t, signals["tension_N"], sc.tension, sc.profile.rest_s, sc.settle_band)
        metrics.update(measured_metrics(signals["tension_meas_N"], sc.record_rate))
        metrics.update(coil_metrics(signals["tension_coil_N"], sc.record_rate))
        metrics["dancer_peak_mm"] = float(np.abs(signals["dancer_pos_m"]).max() * 1e3)
        metrics["fiber_paid_out_m"] = float(x[K.K_LPAID])
        metrics["fiber_wound_m"] = float(x[K.K_LWOUND])
    return SimulationResult(sc, t, signals, metrics, diverged_at, extras=dict(extras or {}))


def _run_learning(sc: Scenario, k: KernelInputs, raise_on_divergence: bool) -> SimulationResult:
    """Run ``k`` with the learning controller (:mod:`fogwind.tension.learning`): the kernel
    steps one ``update_period_s`` block at a time with loop 2's set point ``T_set + u[bin]``;
    each block's mean measured tension error teaches the memory. The record gains
    ``learning_correction_N`` (the correction applied at each record row)."""
    from fogwind.tension import kernel as K
    from fogwind.tension.learning import RepetitiveLearner
    from fogwind.tension.learning_loop import step_with_learning

    learner = RepetitiveLearner(sc.controller.learning)
    dt, n = sc.controller.dt, sc.n_steps
    if k.theta is None or k.omega is None:
        raise ValueError("learning control needs the shaft's angle and speed per step (KernelInputs.theta/omega)")
    x = k.x0.copy()
    out = K.output_buffer(n, sc.decimation)
    rows, div, applied = step_with_learning(learner, x, k.p, k.c, k.flags, k.f_p, k.ff, k.noise, out,
                                            k.theta, k.omega, dt)
    diverged_at = (div + 1) * dt if div >= 0 else None
    return _result(sc, out[:rows], x, diverged_at, raise_on_divergence,
                   {"learning_correction_N": applied},
                   {"learning_turns": learner.turns, "learning_resets": learner.resets,
                    "learning_cleared_bins": learner.cleared_bins,
                    "learning_memory_N": learner.u.tolist()})


# --- plots ------------------------------------------------------------------------------------------

def _two_panel(path: Path, t: np.ndarray, top: tuple, bottom: tuple, title: str, set_line: float | None = None) -> Path:
    """Save a two-panel time plot; ``top``/``bottom`` are ``(values, ylabel, color, linewidth)``."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    for ax, (values, label, color, lw) in zip(axes, (top, bottom)):
        ax.plot(t, values, lw=lw, color=color)
        ax.set_ylabel(label)
    if set_line is not None:
        axes[0].axhline(set_line, color="k", lw=0.5, ls="--")
    axes[0].set_title(title, fontsize=10)
    axes[1].set_xlabel("time [s]")
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    return path


def plot_result(res: SimulationResult, out_dir: Path, title: str | None = None) -> list[Path]:
    """Thesis-style figures: tension and dancer position vs time (Figs 4.4-4.8, 4.13-4.15);
    with friction, also the friction force and the dancer command (Figs 4.9/4.10)."""
    from fogwind.cli_support import use_agg

    use_agg()
    sc = res.scenario
    title = title or sc.name
    sig = res.signals
    files = [_two_panel(out_dir / f"{sc.name}_tension.png", res.t,
                        (units.n_to_gf(sig["tension_N"]), "tension [g]", "tab:blue", 0.8),
                        (sig["dancer_pos_m"] * 1e3, "dancer position [mm, down +]", "tab:green", 0.8),
                        f"{title}: std {res.metrics['std_g']:.3f} g", units.n_to_gf(sc.tension))]
    if sc.effective_plant().coulomb_friction_N > 0:
        files.append(_two_panel(out_dir / f"{sc.name}_friction.png", res.t,
                                (units.n_to_gf(sig["friction_N"]), "coulomb friction [gf]", "tab:red", 0.6),
                                (units.n_to_gf(sig["dancer_force_N"]), "dancer command [gf]", "tab:blue", 0.6),
                                f"{title}: friction force and dancer command"))
    return files

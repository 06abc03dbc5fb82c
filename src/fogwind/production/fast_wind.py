"""One coil on the fast path: placement, per-layer tension windows, Shupe of the as-wound turns.

A full wind on the twin (``fogwind wind``) simulates every control period of every layer,
the swaps, the state machine and the 500 Hz run log: about 40 s for a 1 km coil. A yield
study needs hundreds of coils, so each coil is wound here by three cheaper models that
the full wind itself is built from:

- **placement**: the placement model (:func:`fogwind.coil.placement.wind`) on this coil's
  fiber diameter profile and camera noise, exactly as the full wind places its turns
  (:func:`fogwind.program.wound_coil.placed_turns` winds the same model): the turns, the
  defects by kind, the rest layers;
- **tension**: per layer, a window of ``window_turns`` turns from rest on the same
  supply-unit model (this coil's plant values and unbalance, the paying unit's controller
  set and gains from the machine file, its own noise and disturbance streams) at that
  layer's winding radius, set tension (:meth:`Design.tension_of`), speed, slow-zone speed
  and jog zone, through the scenario runner
  (:func:`fogwind.tension.simulate.run_scenario`, the same compiled kernel and
  disturbance models the twin runs); the load cell's raw std and the std of its 50 ms
  averages over the layer's motion, as the wind summary counts them per layer (a layer
  longer than the window: its first turn once, the window's later turns for all the rest,
  :func:`layer_window`);
- **Shupe**: the rate error per 1 K/min of the built-in temperature-rate fields
  (:mod:`fogwind.coil.fields`) summed over the *placed* turns (their radius, axial
  position and signed distance from the fiber midpoint), with the plan's coefficient
  (:func:`fogwind.coil.thermal.shupe_coefficient`).

What the fast path leaves out is :data:`LEFT_OUT` (the report and the guide
``docs/guides/yield.md`` repeat it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fogwind import units
from fogwind.coil.fields import BUILTIN_FIELDS, WindingExtent, builtin_field
from fogwind.coil.geometry import CoilGeometry
from fogwind.coil.placement import DEFECT_KINDS, PlacementResult, wind
from fogwind.coil.plan import WindPlan, build_plan
from fogwind.coil.profile import DiameterProfile
from fogwind.coil.spec import CoilSpec
from fogwind.coil.thermal import SHUPE_RATE_K_PER_MIN, shupe_as_wound  # noqa: F401 (re-exported)
from fogwind.production.variation import CoilDraw
from fogwind.tension.profiles import SpeedProfile
from fogwind.tension.simulate import AVERAGE_S, Scenario, run_scenario
from fogwind.tension.unit_model import SupplyUnitModel

RECORD_RATE_HZ = 500.0   # the twin's signal rate (thesis DAQ)
REST_S = 0.2             # at rest under control before a window's turns start [s]
LAYER_SEED_STRIDE = 7919  # noise-seed shift between one coil's layer windows (a prime: no overlap)

#: what a full wind has that the fast path does not (shown in every report)
LEFT_OUT = (
    "A long layer's tension is estimated from a window of its first window_turns turns (default 3): the "
    "first turn (the start from rest) once, the later ones standing for all the layer's later turns. The "
    "once-per-revolution disturbances (unbalance, slow zone, jog) repeat every turn; a drift over hundreds of "
    "turns would be missed, and the stop at the layer's end is not simulated.",
    "The swaps, the ride of the waiting unit on its clamp, the set-point ramp before a layer, the state "
    "machine's phases, every monitor and fault: a fast-path coil cannot fault or break its fiber.",
    "The load-cell thermal offset between a unit and its channel (machine file calibration) and the "
    "guide-wheel load on a riding unit.",
    "Tension does not act on placement (nor does it in the full wind: the placement model has no tension input).",
)


@dataclass(frozen=True)
class Design:
    """What is wound and how (operator units as the program gives them).

    ``unit_models``: the model each supply unit (``"A"``, ``"B"``) runs, its machine-file
    gains applied; ``jog_zone_deg``: the slow zone's width from theta = 0, as the twin
    places it; ``slow_speed_dps`` equal to ``speed_dps``: no slow zone.
    """

    def tension_of(self, layer) -> float:
        """Set tension [g] a placed layer (:class:`~fogwind.coil.placement.PlacedLayer`) winds at."""
        index = layer.after_index if layer.rest else layer.index
        return float(self.layer_tensions_g.get(index, self.tension_g))

    spec: CoilSpec
    unit_models: dict[str, SupplyUnitModel]
    speed_dps: float = 90.0
    slow_speed_dps: float = 60.0
    jog_zone_deg: float = 25.0
    accel_dps2: float = 480.0
    tension_g: float = 6.0
    #: plan layer index -> set tension [g] of a spec's ``[winding.tension_profile]`` (empty: every
    #: layer at ``tension_g``); a rest layer winds at the tension of the layer it follows
    layer_tensions_g: dict[int, float] = field(default_factory=dict)
    feedforward: bool = False
    label: str = ""
    parameters: dict = field(default_factory=dict)   # a sweep point's own values, for the table


@dataclass(frozen=True)
class FastPath:
    """How much of each layer is simulated: ``window_turns`` turns (fewer if the layer has
    fewer), on every layer (``tension_layers`` 0) or on that many layers spread evenly over
    the coil, first and last included."""

    window_turns: float = 3.0
    tension_layers: int = 0


def diameter_profile(spec: CoilSpec, fiber_seed: int) -> DiameterProfile:
    """The coil's fiber diameter along its length: the spec's tolerance and correlation
    length on its own seed."""
    tol = spec.fiber.diameter_tolerance_pct / 100.0
    if tol == 0:
        return DiameterProfile.constant(spec.fiber.length_m, spec.fiber_diameter_m)
    return DiameterProfile.random(spec.fiber.length_m, spec.fiber_diameter_m, tol,
                                  spec.placement.correlation_length_m, fiber_seed)


def place(spec: CoilSpec, plan: WindPlan, draw: CoilDraw) -> PlacementResult:
    """The placement of coil ``draw``: its diameter profile, its camera noise."""
    coil = spec.with_placement(seed=draw.camera_seed)
    return wind(coil, plan, strategy=spec.placement.strategy, profile=diameter_profile(spec, draw.fiber_seed))


def window_profile(design: Design, radius_m: float) -> SpeedProfile:
    """The shaft's speed profile of one layer window (the twin's slow zone starts at theta = 0)."""
    slow = design.slow_speed_dps < design.speed_dps
    return SpeedProfile(rest_s=REST_S, accel_dps2=design.accel_dps2, speed_dps=design.speed_dps, slow_zone=slow,
                        slow_speed_dps=design.slow_speed_dps if slow else design.speed_dps,
                        jog_start_deg=0.0, jog_zone_deg=design.jog_zone_deg, winding_radius_m=radius_m)


def window_duration_s(profile: SpeedProfile, turns: float, dt: float) -> float:
    """Time from the start (rest included) until the shaft has turned ``turns`` turns [s]."""
    lap = 360.0 / max(min(profile.speed_dps, profile.slow_speed_dps if profile.slow_zone else profile.speed_dps), 1e-9)
    n = int(math.ceil((profile.rest_s + 2.0 * profile.speed_dps / profile.accel_dps2 + turns * lap) / dt)) + 1
    theta, _ = profile.angular_speed(n, dt)
    k = int(np.searchsorted(theta, 2.0 * math.pi * turns))
    return min(k, n - 1) * dt


def pooled_std(first: np.ndarray, rest: np.ndarray, rest_weight: float) -> float:
    """Std of ``first`` and ``rest`` pooled, each sample of ``rest`` counting ``rest_weight``
    times (the window's later turns standing for all the layer's later turns)."""
    parts = [(np.asarray(first, dtype=float), 1.0), (np.asarray(rest, dtype=float), float(rest_weight))]
    parts = [(v, w) for v, w in parts if v.size]
    total = sum(v.size * w for v, w in parts)
    mean = sum(v.sum() * w for v, w in parts) / total
    var = sum(w * float(np.sum((v - mean) ** 2)) for v, w in parts) / total
    return float(math.sqrt(var))


def layer_window(design: Design, model: SupplyUnitModel, radius_m: float, layer_turns: float,
                 window_turns: float, seed_offset: int, tension_g: float | None = None) -> dict:
    """Tension of one layer of ``layer_turns`` turns on ``model`` [g], from a window of at most
    ``window_turns`` turns from rest: ``std_g`` (the load cell, raw at 500 Hz), ``avg_std_g``
    (its 50 ms averages), ``mean_g``, ``true_std_g`` (the fiber's own tension), ``diverged``
    (the loop left its physical range: the other figures are NaN). ``tension_g``: the set
    tension (default the design's).

    A layer no longer than the window is simulated whole. A longer one is estimated from the
    window's first turn (the start from rest, once per layer) and its later turns standing
    for all the layer's later turns (each of their samples counts ``(layer_turns - 1) /
    (window_turns - 1)`` times), so a short window does not overweight the start.
    """
    profile = window_profile(design, radius_m)
    turns = min(float(layer_turns), float(window_turns))
    dt = model.controller.dt
    duration = window_duration_s(profile, turns, dt)
    set_g = design.tension_g if tension_g is None else float(tension_g)
    sc = Scenario(name="layer", duration=f"{duration!r} s", tension=f"{set_g!r} g",
                  record_rate=f"{RECORD_RATE_HZ!r} Hz", plant=model.plant, controller=model.controller,
                  sensors=model.sensors, noise=model.noise, disturbances=model.disturbances, profile=profile,
                  feedforward=design.feedforward)
    res = run_scenario(sc, raise_on_divergence=False, progress=False, seed_offset=seed_offset)
    if res.diverged_at_s is not None:
        return {"std_g": math.nan, "avg_std_g": math.nan, "mean_g": math.nan, "true_std_g": math.nan, "diverged": True}
    moving = res.t >= profile.rest_s
    t = res.t[moving]
    meas = units.n_to_gf(res.signals["tension_meas_N"][moving])
    true = units.n_to_gf(res.signals["tension_N"][moving])
    extrapolate = layer_turns > window_turns and turns > 1
    weight = (float(layer_turns) - 1.0) / (turns - 1.0) if extrapolate else 1.0
    first = t < (window_duration_s(profile, 1.0, dt) if extrapolate else math.inf)
    m = max(1, int(round(AVERAGE_S * sc.record_rate)))
    nb = meas.size // m
    blocks = meas[:nb * m].reshape(nb, m).mean(axis=1)
    block_first = first[:nb * m].reshape(nb, m)[:, 0]
    mean = (meas[first].sum() + weight * meas[~first].sum()) / (first.sum() + weight * (~first).sum())
    return {"std_g": pooled_std(meas[first], meas[~first], weight),
            "avg_std_g": pooled_std(blocks[block_first], blocks[~block_first], weight) if nb else 0.0,
            "mean_g": float(mean), "true_std_g": pooled_std(true[first], true[~first], weight), "diverged": False}


def tension_layers(n_layers: int, wanted: int) -> list[int]:
    """Positions (0-based) of the layers whose tension is simulated: all (``wanted`` 0 or at
    least ``n_layers``), else ``wanted`` spread evenly, first and last included."""
    if wanted <= 0 or wanted >= n_layers:
        return list(range(n_layers))
    return sorted({int(round(v)) for v in np.linspace(0, n_layers - 1, wanted)})


def wind_coil(design: Design, draw: CoilDraw, fast: FastPath = FastPath(), plan: WindPlan | None = None) -> dict:
    """One coil on the fast path: a flat row (see :data:`fogwind.production.results.SCHEMA`)."""
    spec = design.spec
    plan = plan if plan is not None else build_plan(spec)
    placed = place(spec, plan, draw)
    counts = placed.defects_by_kind()
    row: dict = {"design": design.label, **design.parameters, **draw.columns(),
                 "turns": int(placed.x_m.size), "plan_turns": int(sum(placed.plan_layer_turns)),
                 "layers": len(placed.layers), "defects": placed.defect_count,
                 **{f"defects_{k}": int(counts[k]) for k in DEFECT_KINDS},
                 "diameter_min_um": float(placed.diameter_m.min() * 1e6) if placed.diameter_m.size else math.nan,
                 "diameter_max_um": float(placed.diameter_m.max() * 1e6) if placed.diameter_m.size else math.nan,
                 **shupe_as_wound(spec, plan, placed)}
    row["shupe_worst_dph"] = max(abs(row[f"shupe_{n.replace('-', '_')}_dph"]) for n in BUILTIN_FIELDS)
    wound = [pl for pl in placed.layers if pl.turns > 0]
    models = {unit: draw.apply(m) for unit, m in design.unit_models.items()}
    idx, std, avg, mean, true_std = [], [], [], [], []
    diverged = False
    for pos in tension_layers(len(wound), fast.tension_layers):
        pl = wound[pos]
        w = layer_window(design, models[pl.half], pl.radius_m, float(pl.turns), fast.window_turns,
                         draw.noise_seed + LAYER_SEED_STRIDE * pl.level, design.tension_of(pl))
        diverged = diverged or w["diverged"]
        idx.append(int(pl.level))
        std.append(w["std_g"])
        avg.append(w["avg_std_g"])
        mean.append(w["mean_g"])
        true_std.append(w["true_std_g"])
    row.update({"layer_level": idx, "layer_std_g": std, "layer_avg_std_g": avg, "layer_mean_g": mean,
                "layer_true_std_g": true_std, "diverged": diverged,
                "std_g_max": _reduce(np.max, std), "std_g_mean": _reduce(np.mean, std),
                "avg_std_g_max": _reduce(np.max, avg), "avg_std_g_mean": _reduce(np.mean, avg)})
    return row


def _reduce(fn, values: list[float]) -> float:
    """``fn`` of ``values`` (NaN when empty or when any is NaN: a diverged window)."""
    if not values:
        return math.nan
    arr = np.asarray(values, dtype=float)
    return float(fn(arr)) if np.all(np.isfinite(arr)) else math.nan

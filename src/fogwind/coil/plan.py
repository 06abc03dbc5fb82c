"""The wind plan: ordered layer segments, supply-unit swaps, flange crossovers, turns.

Conventions
-----------
- Layers are numbered from 1 at the mandrel; ``x`` is measured from the inner face of
  flange 0, so a layer with direction ``"+x"`` starts at flange 0 (``"x=0"``) and ends
  at flange W (``"x=W"``).
- ``s`` is the signed fiber distance from the fiber midpoint, m: negative on half A
  (fiber end 1), positive on half B. A single-ended coil winds everything from spool A,
  end 1 at the mandrel, so its ``s`` runs from ``-L/2 + lead`` upwards.
- Configurations (thesis Fig. 2.1): active supply unit x product-spool rotation sense:
  ``a`` = (A, ccw), ``b`` = (A, cw), ``c`` = (B, ccw), ``d`` = (B, cw). The two halves of
  one fiber leave the midpoint in opposite senses, so a symmetric plan uses ``a`` + ``d``
  (the thesis's quadrupole) or ``b`` + ``c`` (``winding.half_a_rotation = "cw"``).

JSON (stable; other tools read it)::

    {"fiber_length_m": float,
     "layers": [{"index", "half", "configuration", "direction", "turns",
                 "radius_m", "s_start_m", "s_end_m"}, ...],
     "turns": [{"layer", "x_m", "r_m", "s_m"}, ...]}      # only with turns=True

Swaps and crossovers are derived from the layers, so they survive the round trip.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fogwind.coil.geometry import CoilGeometry
from fogwind.coil.patterns import Pattern
from fogwind.errors import InputError

HALVES = ("A", "B")
HALF_SIGN = {"A": -1.0, "B": 1.0}
CONFIGURATIONS = {("A", "ccw"): "a", ("A", "cw"): "b", ("B", "ccw"): "c", ("B", "cw"): "d"}
OTHER_SENSE = {"ccw": "cw", "cw": "ccw"}
LAYER_KEYS = ("index", "half", "configuration", "direction", "turns", "radius_m", "s_start_m", "s_end_m")
TURN_KEYS = ("layer", "x_m", "r_m", "s_m")


@dataclass(frozen=True)
class LayerSegment:
    """One layer as the machine winds it.

    ``s_start_m``/``s_end_m`` bound the fiber of the layer's turns in winding order
    (the climb from the half's previous layer lies just before ``s_start_m``).
    """

    index: int
    half: str
    configuration: str
    direction: str
    turns: int
    radius_m: float
    s_start_m: float
    s_end_m: float

    @property
    def start_flange(self) -> str:
        return "x=0" if self.direction == "+x" else "x=W"

    @property
    def end_flange(self) -> str:
        return "x=W" if self.direction == "+x" else "x=0"

    @property
    def turn_length_m(self) -> float:
        return abs(self.s_end_m - self.s_start_m) / self.turns

    def to_json(self) -> dict:
        return {k: getattr(self, k) for k in LAYER_KEYS}


@dataclass(frozen=True)
class Swap:
    """Supply-unit swap between two layers: ``from_half`` goes to ride, ``to_half`` pays out."""

    after_layer: int
    from_half: str
    to_half: str
    from_configuration: str
    to_configuration: str

    def to_json(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class Crossover:
    """A half climbing at a flange over layers the other half wound, to start ``layer``."""

    layer: int
    half: str
    flange: str
    over_layers: tuple[int, ...]
    climb_m: float

    def to_json(self) -> dict:
        return {**self.__dict__, "over_layers": list(self.over_layers)}


@dataclass
class TurnArrays:
    """Every turn in winding order (layer by layer): numpy arrays of equal length."""

    layer: np.ndarray  # int, 1-based layer number
    x_m: np.ndarray  # axial centre, m
    r_m: np.ndarray  # radius of the fiber centre, m
    s_m: np.ndarray  # signed distance of the turn's middle from the fiber midpoint, m
    length_m: np.ndarray  # fiber length of the turn, m

    def __len__(self) -> int:
        return int(self.x_m.size)

    @classmethod
    def empty(cls) -> "TurnArrays":
        z = np.zeros(0)
        return cls(np.zeros(0, dtype=np.int64), z, z.copy(), z.copy(), z.copy())


@dataclass
class WindPlan:
    """What the machine winds: layers in order, and every turn's position."""

    fiber_length_m: float
    layers: list[LayerSegment]
    turns: TurnArrays = field(default_factory=TurnArrays.empty)

    # --- derived ------------------------------------------------------------------------
    @property
    def layer_string(self) -> str:
        return "".join(seg.half for seg in self.layers)

    @property
    def single_ended(self) -> bool:
        return "B" not in self.layer_string

    @property
    def swaps(self) -> list[Swap]:
        out = []
        for prev, seg in zip(self.layers, self.layers[1:]):
            if seg.half != prev.half:
                out.append(Swap(prev.index, prev.half, seg.half, prev.configuration, seg.configuration))
        return out

    @property
    def crossovers(self) -> list[Crossover]:
        """Flange crossovers: a half starting a layer not directly on its previous one."""
        out = []
        last: dict[str, LayerSegment] = {}
        for seg in self.layers:
            prev = last.get(seg.half)
            prev_index = prev.index if prev else 0
            if seg.index - prev_index > 1:
                base_r = prev.radius_m if prev else self.layers[0].radius_m
                over = tuple(range(prev_index + 1, seg.index))
                out.append(Crossover(seg.index, seg.half, seg.start_flange, over, seg.radius_m - base_r))
            last[seg.half] = seg
        return out

    def wound_length_m(self, half: str) -> float:
        """Fiber of ``half`` from the midpoint (or the inner lead) to its last turn, m."""
        segs = [s for s in self.layers if s.half == half]
        if not segs:
            return 0.0
        if self.single_ended:
            return segs[-1].s_end_m - segs[0].s_start_m
        return abs(segs[-1].s_end_m)

    def leads_m(self) -> dict[str, float]:
        """Free fiber left at each end after winding: where the leftover fiber goes, m."""
        half_l = self.fiber_length_m / 2.0
        if self.single_ended:
            return {"end1_inner": self.layers[0].s_start_m + half_l, "end2_outer": half_l - self.layers[-1].s_end_m}
        return {"A": half_l - self.wound_length_m("A"), "B": half_l - self.wound_length_m("B")}

    @property
    def total_turns(self) -> int:
        return int(sum(seg.turns for seg in self.layers))

    def layer_slices(self) -> dict[int, slice]:
        """Slice of the turn arrays for each layer index (turns are stored layer by layer)."""
        out, start = {}, 0
        for seg in self.layers:
            out[seg.index] = slice(start, start + seg.turns)
            start += seg.turns
        return out

    def layer_x_range(self, index: int) -> tuple[float, float]:
        """Axial centre of the first and last turn of layer ``index`` in winding order, m."""
        sl = self.layer_slices()[index]
        return float(self.turns.x_m[sl.start]), float(self.turns.x_m[sl.stop - 1])

    @property
    def mean_diameter_m(self) -> float:
        """Length-weighted mean turn diameter D = 2 sum(l r) / sum(l) (Sagnac: L D = 4 N A)."""
        t = self.turns
        return float(2.0 * np.sum(t.length_m * t.r_m) / np.sum(t.length_m))

    @property
    def sensing_area_m2(self) -> float:
        """Effective sensing area N A = sum of the turns' enclosed areas, m^2."""
        return float(np.sum(np.pi * self.turns.r_m**2))

    # --- JSON ---------------------------------------------------------------------------
    def to_json(self, turns: bool = False) -> dict:
        out = {"fiber_length_m": self.fiber_length_m, "layers": [seg.to_json() for seg in self.layers]}
        if turns:
            t = self.turns
            out["turns"] = [
                {"layer": int(l), "x_m": float(x), "r_m": float(r), "s_m": float(s)}
                for l, x, r, s in zip(t.layer.tolist(), t.x_m.tolist(), t.r_m.tolist(), t.s_m.tolist())
            ]
        return out

    @classmethod
    def from_json(cls, data: dict, source: str = "<plan>") -> "WindPlan":
        """Read a plan printed by :meth:`to_json`; bad structure is an InputError naming the key."""
        try:
            fiber_length = float(data["fiber_length_m"])
            layers = []
            for i, item in enumerate(data["layers"]):
                missing = [k for k in LAYER_KEYS if k not in item]
                if missing:
                    raise InputError(f"{source}: layers[{i}]: missing key(s) {', '.join(missing)}")
                layers.append(
                    LayerSegment(
                        int(item["index"]), str(item["half"]), str(item["configuration"]), str(item["direction"]),
                        int(item["turns"]), float(item["radius_m"]), float(item["s_start_m"]), float(item["s_end_m"]),
                    )
                )
        except KeyError as exc:
            raise InputError(f"{source}: missing key {exc.args[0]!r}") from None
        plan = cls(fiber_length, layers)
        if "turns" in data:
            rows = data["turns"]
            layer = np.array([int(t["layer"]) for t in rows], dtype=np.int64)
            lengths = {seg.index: seg.turn_length_m for seg in layers}
            plan.turns = TurnArrays(
                layer,
                np.array([float(t["x_m"]) for t in rows]),
                np.array([float(t["r_m"]) for t in rows]),
                np.array([float(t["s_m"]) for t in rows]),
                np.array([lengths[int(l)] for l in layer], dtype=float),
            )
            if len(plan.turns) != plan.total_turns:
                raise InputError(f"{source}: turns: {len(plan.turns)} turns listed but the layers add up to {plan.total_turns}")
        return plan


# --- building a plan -------------------------------------------------------------------------
@dataclass
class FiberUse:
    """Fiber use of each half after each layer of a layer string (climbs included), m."""

    layer_string: str
    climb_m: np.ndarray  # per layer
    layer_fiber_m: np.ndarray  # per layer
    cumulative_m: dict[str, np.ndarray]  # per half: use after each layer

    def used_after(self, layers: int) -> dict[str, float]:
        if layers == 0:
            return {h: 0.0 for h in self.cumulative_m}
        return {h: float(c[layers - 1]) for h, c in self.cumulative_m.items()}


def fiber_use(geom: CoilGeometry, layer_string: str) -> FiberUse:
    """Per-half fiber accounting of ``layer_string`` on ``geom``."""
    n = len(layer_string)
    idx = np.arange(1, n + 1)
    radius = geom.layer_radius(idx)
    layer_fiber = geom.layer_length(idx)
    climb = np.zeros(n)
    last_r = {h: float(radius[0]) for h in HALVES}
    halves = sorted(set(layer_string))
    cumulative = {h: np.zeros(n) for h in halves}
    running = {h: 0.0 for h in halves}
    for j, h in enumerate(layer_string):
        climb[j] = radius[j] - last_r[h]
        last_r[h] = radius[j]
        running[h] += climb[j] + layer_fiber[j]
        for hh in halves:
            cumulative[hh][j] = running[hh]
    return FiberUse(layer_string, climb, layer_fiber, cumulative)


def _budget(spec, single_ended: bool) -> float:
    """Fiber each half may wind: its share minus its lead(s), m."""
    lead = spec.fiber.lead_length_m
    if single_ended:
        return spec.fiber.length_m - 2 * lead
    return spec.fiber.length_m / 2.0 - lead


def _fiber_needed(use: FiberUse, layers: int, spec, single_ended: bool) -> float:
    """Fiber length that winds exactly ``layers`` layers and leaves the minimum leads, m."""
    used = use.used_after(layers)
    lead = spec.fiber.lead_length_m
    if single_ended:
        return used["A"] + 2 * lead
    return 2 * (max(used.values()) + lead)


def choose_layer_count(spec, geom: CoilGeometry, pattern: Pattern) -> int:
    """Layer count of the plan: ``winding.layers`` checked, or as many as the fiber fills.

    Raises InputError naming the key to change when the pattern cannot use the count,
    the flanges cannot hold the fiber, the fiber is too short, or a half would leave
    more unwound than the pattern's next period would take.
    """
    period = len(pattern.period)
    single = pattern.single_ended
    budget = _budget(spec, single)
    cap = geom.max_layers
    min_layer_fiber = max(geom.turns_per_layer_max - 1, 1) * 2 * math.pi * float(geom.layer_radius(1))
    probe_periods = int(math.ceil(spec.fiber.length_m / (min_layer_fiber * period))) + 2
    explicit = spec.winding.layers
    if explicit is not None:
        probe_periods = max(probe_periods, explicit // period + 2)
    use = fiber_use(geom, pattern.period * probe_periods)

    def fits(k: int) -> bool:
        return all(u <= budget + 1e-9 for u in use.used_after(k * period).values())

    k_fiber = 0
    while k_fiber + 1 <= probe_periods and fits(k_fiber + 1):
        k_fiber += 1
    name = pattern.name if pattern.name != "custom" else f"layer string {pattern.period}"
    k_cap = cap // period

    if explicit is not None:
        if explicit % period:
            near = " or ".join(str(n) for n in pattern.usable_layer_counts_near(explicit))
            raise spec.error(
                "winding.layers",
                f"{explicit} layers cannot be used by the {name} pattern (its layer string {pattern.period} repeats "
                f"every {period} layers); use {near}",
            )
        k = explicit // period
        if explicit > cap:
            raise spec.error(
                "winding.layers",
                f"{explicit} layers need {geom.winding_height(explicit) * 1e3:.3f} mm of winding height but "
                f"mandrel.flange_height_mm = {spec.mandrel.flange_height_mm:g} holds {cap} layers; use at most "
                f"{k_cap * period} layers or raise the flange height",
            )
        if not fits(k):
            raise spec.error(
                "fiber.length_m",
                f"{spec.fiber.length_m:g} m is too short for winding.layers = {explicit} ({name}): it needs "
                f"{_fiber_needed(use, explicit, spec, single):.1f} m with the leads; lengthen fiber.length_m or use "
                f"winding.layers = {k_fiber * period}" if k_fiber else
                f"{spec.fiber.length_m:g} m is too short for winding.layers = {explicit} ({name}): it needs "
                f"{_fiber_needed(use, explicit, spec, single):.1f} m with the leads; lengthen fiber.length_m",
            )
    else:
        if k_cap == 0:
            raise spec.error(
                "mandrel.flange_height_mm",
                f"{spec.mandrel.flange_height_mm:g} mm holds {cap} layers, fewer than one period of the {name} "
                f"pattern ({period} layers); raise it to at least {geom.winding_height(period) * 1e3:.3f} mm or "
                "choose a pattern with a shorter period",
            )
        if k_fiber == 0:
            raise spec.error(
                "fiber.length_m",
                f"{spec.fiber.length_m:g} m is too short for one period of the {name} pattern ({period} layers need "
                f"{_fiber_needed(use, period, spec, single):.1f} m with the leads); lengthen fiber.length_m or use a "
                "smaller mandrel",
            )
        if k_fiber > k_cap:
            raise spec.error(
                "fiber.length_m",
                f"fiber too long for the flanges: {spec.fiber.length_m:g} m needs {k_fiber * period} layers of the "
                f"{name} pattern but mandrel.flange_height_mm = {spec.mandrel.flange_height_mm:g} holds {cap} layers; "
                f"shorten fiber.length_m to {_fiber_needed(use, k_cap * period, spec, single):.1f} m "
                f"({k_cap * period} layers) or raise mandrel.flange_height_mm to at least "
                f"{geom.winding_height(k_fiber * period) * 1e3:.3f} mm",
            )
        k = k_fiber

    if explicit is not None and k < k_fiber:
        unused = {h: budget - u for h, u in use.used_after(k * period).items()}
        worst = max(unused, key=unused.get)
        raise spec.error(
            "winding.layers",
            f"{explicit} layers leave {unused[worst]:.1f} m of half {worst} unwound, enough for more periods of the "
            f"{name} pattern; both halves must use their share: use winding.layers = {k_fiber * period} or shorten "
            f"fiber.length_m to {_fiber_needed(use, k * period, spec, single):.1f} m",
        )
    return k * period


def build_plan(spec) -> WindPlan:
    """The wind plan of ``spec`` (override the pattern with ``spec.with_pattern``)."""
    pattern = spec.pattern
    geom = CoilGeometry.from_spec(spec)
    layers = choose_layer_count(spec, geom, pattern)
    return lay_out(spec, geom, pattern.layer_string(layers))


def lay_out(spec, geom: CoilGeometry, layer_string: str) -> WindPlan:
    """Layer segments and turn arrays of ``layer_string`` (no fiber checks)."""
    single = "B" not in layer_string
    length = spec.fiber.length_m
    rot = {"A": spec.winding.half_a_rotation, "B": OTHER_SENSE[spec.winding.half_a_rotation]}
    if single:
        origin, sign = -length / 2.0 + spec.fiber.lead_length_m, {"A": 1.0}
    else:
        origin, sign = 0.0, HALF_SIGN
    use = fiber_use(geom, layer_string)
    at_flange0 = {h: True for h in HALVES}
    running = {h: 0.0 for h in HALVES}
    segs, parts = [], []
    for j, half in enumerate(layer_string):
        index = j + 1
        r = float(geom.layer_radius(index))
        x = geom.turn_positions(index)
        direction = "+x" if at_flange0[half] else "-x"
        if direction == "-x":
            x = x[::-1]
        at_flange0[half] = not at_flange0[half]
        ell = float(geom.turn_length(r))
        running[half] += use.climb_m[j]
        u0 = running[half]
        u_mid = u0 + ell * (np.arange(x.size) + 0.5)
        running[half] = u0 + ell * x.size
        s_sign = sign[half]
        segs.append(
            LayerSegment(index, half, CONFIGURATIONS[(half, rot[half])], direction, int(x.size), r,
                         origin + s_sign * u0, origin + s_sign * running[half])
        )
        parts.append((np.full(x.size, index), x, np.full(x.size, r), origin + s_sign * u_mid, np.full(x.size, ell)))
    turns = TurnArrays(*(np.concatenate(p) for p in zip(*parts)))
    turns.layer = turns.layer.astype(np.int64)
    return WindPlan(length, segs, turns)

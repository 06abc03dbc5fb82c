"""The wind plan: ordered layer segments, supply-unit swaps, flange crossovers, turns.

Conventions
-----------
- Layers are numbered from 1 at the mandrel; ``x`` is measured from the inner face of
  flange 0, so a whole layer with direction ``"+x"`` starts at flange 0 (``"x=0"``) and
  ends at flange W (``"x=W"``). A partial layer (:mod:`fogwind.coil.layout`) starts where
  its half's fiber is and ends where its fiber or its support ends.
- ``s`` is the signed fiber distance from the fiber midpoint, m: negative on half A
  (fiber end 1), positive on half B. A symmetric plan winds both halves from the
  midpoint to their budget (each half's share L/2 less its lead), so its wound fiber runs
  from ``s = -Lw/2`` to ``+Lw/2`` (Lw the wound fiber, turns and climbs; the halves differ
  by less than one turn). A single-ended coil winds everything from spool A, end 1 at the
  mandrel; its wound fiber is centred on the fiber midpoint as well, ``s`` from ``-Lw/2``
  at the first turn to ``+Lw/2`` at the last (both ends keep at least the lead).
- Configurations (thesis Fig. 2.1): active supply unit x product-spool rotation sense:
  ``a`` = (A, ccw), ``b`` = (A, cw), ``c`` = (B, ccw), ``d`` = (B, cw). The two halves of
  one fiber leave the midpoint in opposite senses, so a symmetric plan uses ``a`` + ``d``
  (the thesis's quadrupole) or ``b`` + ``c`` (``winding.half_a_rotation = "cw"``).

JSON (stable; other tools read it)::

    {"fiber_length_m": float,
     "layers": [{"index", "half", "configuration", "direction", "turns",
                 "radius_m", "s_start_m", "s_end_m"}, ...],
     "fiber": {...},                                      # the accounting (coil.accounting)
     "turns": [{"layer", "x_m", "r_m", "s_m"}, ...]}      # only with turns=True

``fiber`` is output (read back only for its ``lead_length_m``). Swaps and crossovers are
derived from the layers, so they survive the round trip.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from fogwind.coil.accounting import HALF_SIGN, FiberAccount
from fogwind.coil.geometry import CoilGeometry
from fogwind.coil.layout import Layout, lay_out_layers
from fogwind.coil.placement import nominal_excess_m, nominal_turn_radii_m
from fogwind.errors import InputError
from fogwind.vocabulary import UNIT_NAMES

HALVES = UNIT_NAMES   # each half of the fiber is wound from the supply unit it is named after
CONFIGURATIONS = {("A", "ccw"): "a", ("A", "cw"): "b", ("B", "ccw"): "c", ("B", "cw"): "d"}
OTHER_SENSE = {"ccw": "cw", "cw": "ccw"}
LAYER_KEYS = ("index", "half", "configuration", "direction", "turns", "radius_m", "s_start_m", "s_end_m")
TURN_KEYS = ("layer", "x_m", "r_m", "s_m")


@dataclass(frozen=True)
class LayerSegment:
    """One layer as the machine winds it.

    ``s_start_m``/``s_end_m`` bound the fiber of the layer's turns in winding order
    (the climb from the half's previous layer lies just before ``s_start_m``);
    ``x_start_m``/``x_end_m`` are the axial centres of its first and last turn (not in
    the JSON schema: read back from the turns, NaN without them).
    """

    index: int
    half: str
    configuration: str
    direction: str
    turns: int
    radius_m: float
    s_start_m: float
    s_end_m: float
    x_start_m: float = math.nan
    x_end_m: float = math.nan

    @property
    def start_flange(self) -> str:
        """The flange the layer starts at: ``x=0`` (winding towards +x) or ``x=W``."""
        return "x=0" if self.direction == "+x" else "x=W"

    @property
    def end_flange(self) -> str:
        """The flange the layer ends at: ``x=W`` (winding towards +x) or ``x=0``."""
        return "x=W" if self.direction == "+x" else "x=0"

    @property
    def turn_length_m(self) -> float:
        """Mean fiber length of one turn of the layer [m]."""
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
        """Turn arrays with no turn."""
        z = np.zeros(0)
        return cls(np.zeros(0, dtype=np.int64), z, z.copy(), z.copy(), z.copy())


@dataclass
class WindPlan:
    """What the machine winds: layers in order, and every turn's position."""

    fiber_length_m: float
    layers: list[LayerSegment]
    turns: TurnArrays = field(default_factory=TurnArrays.empty)
    lead_m: float | None = None  # the spec's free lead at each end (None: unknown, a plan read without it)

    # --- derived ------------------------------------------------------------------------
    @property
    def layer_string(self) -> str:
        """The halves of the layers in order, e.g. ``ABBAABBA``."""
        return "".join(seg.half for seg in self.layers)

    @property
    def single_ended(self) -> bool:
        """Every layer is wound from half A (one supply unit)."""
        return "B" not in self.layer_string

    @property
    def swaps(self) -> list[Swap]:
        """Every supply-unit swap: between consecutive layers of different halves."""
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
        """Fiber of ``half`` on the coil, turns and climbs, m (a single-ended coil: all of it)."""
        segs = [s for s in self.layers if s.half == half]
        if not segs:
            return 0.0
        if self.single_ended:
            return segs[-1].s_end_m - segs[0].s_start_m
        return abs(segs[-1].s_end_m)

    def leads_m(self) -> dict[str, float]:
        """Free fiber at each end of the wound coil, m: the lead plus what the spool keeps beyond it."""
        half_l = self.fiber_length_m / 2.0
        if self.single_ended:
            return {"end1_inner": self.layers[0].s_start_m + half_l, "end2_outer": half_l - self.layers[-1].s_end_m}
        return {"A": half_l - self.wound_length_m("A"), "B": half_l - self.wound_length_m("B")}

    def fiber_account(self) -> FiberAccount:
        """Where the plan puts the fiber: wound per spool, leads, left on the spools (:mod:`.accounting`)."""
        turns = float(sum(abs(seg.s_end_m - seg.s_start_m) for seg in self.layers))
        wound = {h: self.wound_length_m(h) for h in HALVES}
        return FiberAccount(self.fiber_length_m, self.lead_m, self.single_ended, wound, turns)

    @property
    def total_turns(self) -> int:
        """Turns of all layers."""
        return int(sum(seg.turns for seg in self.layers))

    def layer_slices(self) -> dict[int, slice]:
        """Slice of the turn arrays for each layer index (turns are stored layer by layer)."""
        out, start = {}, 0
        for seg in self.layers:
            out[seg.index] = slice(start, start + seg.turns)
            start += seg.turns
        return out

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
        out = {"fiber_length_m": self.fiber_length_m, "layers": [seg.to_json() for seg in self.layers],
               "fiber": self.fiber_account().to_json()}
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
            return cls._from_json(data, source)
        except KeyError as exc:
            raise InputError(f"{source}: missing key {exc.args[0]!r} (plan schema: README, section coil)") from None
        except (TypeError, ValueError) as exc:
            raise InputError(f"{source}: not a wind plan: {exc}") from None

    @classmethod
    def _from_json(cls, data: dict, source: str) -> "WindPlan":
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
        lead = (data.get("fiber") or {}).get("lead_length_m")
        plan = cls(fiber_length, layers, lead_m=None if lead is None else float(lead))
        if "turns" not in data:
            return plan
        rows = data["turns"]
        lengths = {seg.index: seg.turn_length_m for seg in layers}
        layer = np.array([int(t["layer"]) for t in rows], dtype=np.int64)
        unknown = sorted(set(layer.tolist()) - set(lengths))
        if unknown:
            raise InputError(f"{source}: turns: layer {unknown[0]} is not in layers")
        plan.turns = TurnArrays(
            layer,
            np.array([float(t["x_m"]) for t in rows]),
            np.array([float(t["r_m"]) for t in rows]),
            np.array([float(t["s_m"]) for t in rows]),
            np.array([lengths[int(l)] for l in layer], dtype=float),
        )
        if len(plan.turns) != plan.total_turns:
            raise InputError(f"{source}: turns: {len(plan.turns)} turns listed but the layers add up to {plan.total_turns}")
        slices = plan.layer_slices()
        plan.layers = [
            replace(seg, x_start_m=float(plan.turns.x_m[slices[seg.index].start]),
                    x_end_m=float(plan.turns.x_m[slices[seg.index].stop - 1]))
            for seg in layers
        ]
        return plan


# --- building a plan -------------------------------------------------------------------------
LENGTH_STEP_M = 0.01  # fiber lengths a refusal suggests are found to this step
UNLIMITED_M = 1e12  # a budget no coil uses up


def _budgets(spec, single_ended: bool, length_m: float | None = None) -> dict[str, float]:
    """Fiber each half may wind: its share minus its lead(s), m."""
    length = spec.fiber.length_m if length_m is None else length_m
    lead = spec.fiber.lead_length_m
    if single_ended:
        return {"A": length - 2 * lead}
    return {"A": length / 2.0 - lead, "B": length / 2.0 - lead}


def _layer_count(spec, geom: CoilGeometry, period: str, length_m: float, cap: int) -> int:
    """Layers the layout of ``length_m`` of fiber takes (cap + 1: more than ``cap``)."""
    budgets = _budgets(spec, "B" not in period, length_m)
    if min(budgets.values()) <= 0:
        return 0
    layout = lay_out_layers(geom, period, budgets, cap)
    return cap + 1 if layout.hit_flange_height else len(layout.layers)


def length_range(spec, geom: CoilGeometry, period: str, layers: int) -> tuple[float, float] | None:
    """Fiber lengths (m, to LENGTH_STEP_M) whose plan takes exactly ``layers`` layers: from the
    shortest (the last layer one turn) to the longest of the first such stretch; None if none.
    By bisection: more fiber takes more layers, except where rest layers add one that whole
    layers take back a little further on (the stretch found is then the shorter one)."""
    count, hi = _counter(spec, geom, period, layers + 1, layers)
    lo = 2.0 * spec.fiber.lead_length_m
    lo_edge = _first_length(count, lambda n: n >= layers, lo, hi)
    hi_edge = _first_length(count, lambda n: n > layers, lo, hi) - LENGTH_STEP_M
    if hi_edge < lo_edge or count(lo_edge) != layers:
        return None
    return round(lo_edge, 2), round(hi_edge, 2)


def longest_fitting(spec, geom: CoilGeometry, period: str, layers: int) -> float:
    """The longest fiber (m, to LENGTH_STEP_M) whose plan takes at most ``layers`` layers."""
    count, hi = _counter(spec, geom, period, layers, layers)
    return round(_first_length(count, lambda n: n > layers, 2.0 * spec.fiber.lead_length_m, hi) - LENGTH_STEP_M, 2)


def _counter(spec, geom: CoilGeometry, period: str, cap: int, layers: int):
    """(length -> layer count with the flanges at ``cap`` layers, a length taking more than ``layers``)."""
    def count(length: float) -> int:
        return _layer_count(spec, geom, period, length, cap)

    hi = 2.0 * spec.fiber.lead_length_m + LENGTH_STEP_M
    while count(hi) <= layers:
        hi *= 2.0
    return count, hi


def _first_length(count, reached, lo: float, hi: float) -> float:
    """The shortest length on the LENGTH_STEP_M grid in (lo, hi] whose layer count is ``reached``."""
    step = LENGTH_STEP_M
    lo_k, hi_k = int(math.floor(lo / step)), int(math.ceil(hi / step))
    while hi_k - lo_k > 1:
        mid = (lo_k + hi_k) // 2
        if reached(count(mid * step)):
            hi_k = mid
        else:
            lo_k = mid
    return hi_k * step


def whole_length(spec, geom: CoilGeometry, period: str, layers: int) -> float | None:
    """The fiber length (m, rounded up to LENGTH_STEP_M) that fills ``layers`` layers of the pattern
    whole, both halves to their last turn; None if that fiber would take another layer (the
    dipole's B half is a turn per period shorter: its surplus needs more)."""
    halves = sorted(set(period))
    full = lay_out_layers(geom, period, {h: UNLIMITED_M for h in halves}, layers)  # every layer whole
    lead = spec.fiber.lead_length_m
    need = full.wound_m["A"] + 2 * lead if len(halves) == 1 else 2.0 * (max(full.wound_m.values()) + lead)
    length = math.ceil(need / LENGTH_STEP_M - 1e-6) * LENGTH_STEP_M
    return round(length, 2) if _layer_count(spec, geom, period, length, layers + 1) == layers else None


def _lengths_text(spec, geom: CoilGeometry, period: str, layers: int) -> str:
    """Which fiber.length_m gives ``layers`` layers: the one that fills them whole, else a range."""
    whole = whole_length(spec, geom, period, layers)
    if whole is not None:
        return f"fiber.length_m = {whole:.2f} m fills {layers} layers whole"
    r = length_range(spec, geom, period, layers)
    if r is None:
        return f"no fiber length gives exactly {layers} layers"
    return f"fiber.length_m = {r[0]:.2f} to {r[1]:.2f} m gives {layers} layers"


def _pattern_name(pattern) -> str:
    return pattern.name if pattern.name != "custom" else f"layer string {pattern.period}"


def plan_layout(spec) -> Layout:
    """The checked layout of ``spec``'s fiber (refusals name the key to change).

    Where the flange margin opens a pocket, each half's budget keeps back the fiber the pocket's
    hump takes beyond the lattice (:func:`_reserve_for_pocket_hump`), so the coil wound as
    planned never runs out before its last planned turn.
    """
    pattern = spec.pattern
    geom = CoilGeometry.from_spec(spec)
    period, single = pattern.period, pattern.single_ended
    cap = geom.max_layers
    name = _pattern_name(pattern)
    layout = lay_out_layers(geom, period, _budgets(spec, single), cap)
    if geom.even_layer_pocket and not layout.hit_flange_height and {lay.half for lay in layout.layers} == set(period):
        layout = _reserve_for_pocket_hump(spec, geom, period, layout, cap)
    if layout.hit_flange_height:
        unbounded = lay_out_layers(geom, period, _budgets(spec, single), 100_000)
        fits = whole_length(spec, geom, period, cap) or longest_fitting(spec, geom, period, cap)
        raise spec.error(
            "fiber.length_m",
            f"fiber too long for the flanges: {spec.fiber.length_m:g} m needs {len(unbounded.layers)} layers of the "
            f"{name} pattern but mandrel.flange_height_mm = {spec.mandrel.flange_height_mm:g} holds {cap} layers; "
            f"shorten fiber.length_m to {fits:.2f} m ({cap} layers) or raise "
            f"mandrel.flange_height_mm to at least {geom.winding_height(len(unbounded.layers)) * 1e3:.3f} mm",
        )
    if {layer.half for layer in layout.layers} != set(period):  # a half without a turn
        one_turn = float(geom.turn_length(float(geom.layer_radius(1))))
        need = (one_turn if single else 2 * (one_turn + float(geom.layer_radius(2) - geom.layer_radius(1)))) \
            + 2 * spec.fiber.lead_length_m
        raise spec.error(
            "fiber.length_m",
            f"{spec.fiber.length_m:g} m is too short to wind one turn of each half of the {name} pattern "
            f"(it needs more than {need:.2f} m with the leads); lengthen fiber.length_m or shorten fiber.lead_length_m",
        )
    explicit = spec.winding.layers
    n = len(layout.layers)
    if explicit is not None and explicit != n:
        if explicit > cap:
            raise spec.error(
                "winding.layers",
                f"{explicit} layers need {geom.winding_height(explicit) * 1e3:.3f} mm of winding height but "
                f"mandrel.flange_height_mm = {spec.mandrel.flange_height_mm:g} holds {cap} layers; use at most "
                f"{cap} layers or raise the flange height",
            )
        wanted = _lengths_text(spec, geom, period, explicit)
        if explicit < n:
            raise spec.error(
                "fiber.length_m",
                f"{spec.fiber.length_m:g} m fills {n} layers of the {name} pattern, more than winding.layers = "
                f"{explicit}; {wanted}: shorten fiber.length_m, or use winding.layers = {n}",
            )
        raise spec.error(
            "winding.layers",
            f"{explicit} layers of the {name} pattern: {wanted}, but fiber.length_m = {spec.fiber.length_m:g} "
            f"fills {n} (the last one partly); use winding.layers = {n} or lengthen fiber.length_m",
        )
    return layout


#: layouts :func:`_reserve_for_pocket_hump` tries at most (one or two re-layouts are the rule)
HUMP_ITERATIONS = 4


def _reserve_for_pocket_hump(spec, geom: CoilGeometry, period: str, layout: Layout, cap: int) -> Layout:
    """``layout`` laid again with each half's budget less the fiber its flange-pocket hump takes.

    The layout puts every turn of a layer at the layer's lattice radius. Where the flange
    margin opens a pocket (:attr:`CoilGeometry.even_layer_pocket`), the pocket turn and the
    turns over it sit higher (:func:`~fogwind.coil.placement.nominal_excess_m`), so a half
    laid to within a turn of its budget would run out before its last planned turn; where a
    pocket is wider than half a diameter its turns sit lower, and the half has fiber to spare.
    The returned layout is laid on each half's budget less that excess (more, where it is
    negative), the last one whose turns fit the budget as wound; it reports the full budget.
    """
    budgets = dict(layout.budget_m)
    best = None
    for _ in range(HUMP_ITERATIONS):
        excess = nominal_excess_m(spec, _plan_at(spec, layout))
        if all(layout.wound_m[h] + excess.get(h, 0.0) <= budgets[h] + 1e-12 for h in budgets):
            best = layout   # what the coil wound as planned takes fits each half's budget
        again = lay_out_layers(geom, period, {h: budgets[h] - excess.get(h, 0.0) for h in budgets}, cap)
        if [lay.turns for lay in again.layers] == [lay.turns for lay in layout.layers]:
            break
        layout = again
    layout = best or layout
    return replace(layout, budget_m=budgets, wound_m={h: layout.wound_m[h] for h in budgets})


def build_plan(spec) -> WindPlan:
    """The wind plan of ``spec`` (override the pattern with ``spec.with_pattern``)."""
    return plan_from_layout(spec, plan_layout(spec))


def plan_from_layout(spec, layout: Layout) -> WindPlan:
    """Layer segments and turn arrays of ``layout``, with s from the fiber midpoint (see the module docstring).

    Each turn lies at its layer's lattice radius, except where a flange pocket lifts it: there the
    turn and those over it lie where the nominal fiber rests (fixed pitch on fiber of the nominal
    diameter, :func:`~fogwind.coil.placement.nominal_turn_radii_m`), and their lengths and ``s``
    follow, so the plan's fiber account holds what the coil wound as planned takes.
    """
    plan = _plan_at(spec, layout)
    if CoilGeometry.from_spec(spec).even_layer_pocket and len(plan.turns):
        plan = _plan_at(spec, layout, nominal_turn_radii_m(spec, plan))
    return plan


def _plan_at(spec, layout: Layout, radii_m: np.ndarray | None = None) -> WindPlan:
    """The plan of ``layout`` with its turns at ``radii_m`` (in the layout's turn order; None: each
    layer's lattice radius)."""
    geom = CoilGeometry.from_spec(spec)
    single = "B" not in {layer.half for layer in layout.layers}
    rot = {"A": spec.winding.half_a_rotation, "B": OTHER_SENSE[spec.winding.half_a_rotation]}
    bounds = np.cumsum([0] + [layer.x_m.size for layer in layout.layers])
    radii = [np.full(layer.x_m.size, layer.radius_m) if radii_m is None else radii_m[lo:hi]
             for layer, lo, hi in zip(layout.layers, bounds[:-1], bounds[1:])]
    lengths = [np.full(r.size, layer.turn_length_m) if radii_m is None else np.asarray(geom.turn_length(r), float)
               for layer, r in zip(layout.layers, radii)]
    if single:
        wound = (sum(layer.fiber_m for layer in layout.layers) if radii_m is None
                 else sum(layer.climb_m + float(ell.sum()) for layer, ell in zip(layout.layers, lengths)))
        origin, sign = -wound / 2.0, {"A": 1.0}
    else:
        origin, sign = 0.0, dict(HALF_SIGN)
    running = {h: 0.0 for h in HALVES}
    segs, parts = [], []
    for layer, r, ell in zip(layout.layers, radii, lengths):
        half, x = layer.half, layer.x_m
        running[half] += layer.climb_m
        u0 = running[half]
        if radii_m is None:   # one length per layer (as exact as the layout's own sums)
            u_mid = u0 + layer.turn_length_m * (np.arange(x.size) + 0.5)
            running[half] = u0 + layer.turn_length_m * x.size
        else:
            u_mid = u0 + np.cumsum(ell) - ell / 2.0
            running[half] = u0 + float(ell.sum())
        s_sign = sign[half]
        segs.append(
            LayerSegment(layer.index, half, CONFIGURATIONS[(half, rot[half])], layer.direction, int(x.size),
                         layer.radius_m, float(origin + s_sign * u0), float(origin + s_sign * running[half]),
                         float(x[0]), float(x[-1]))
        )
        parts.append((np.full(x.size, layer.index), x, r, origin + s_sign * u_mid, ell))
    turns = TurnArrays(*(np.concatenate(p) for p in zip(*parts)))
    turns.layer = turns.layer.astype(np.int64)
    return WindPlan(spec.fiber.length_m, segs, turns, lead_m=spec.fiber.lead_length_m)

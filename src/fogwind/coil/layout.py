"""Where the turns of a plan go: whole layers, then partial layers that use up the fiber.

Each half (spool A, spool B; a single-ended coil has only A) winds its share of the fiber
less its lead, its *budget*, into the layers of the pattern's layer string in order. A
layer lies on the lattice of its layer number (:meth:`CoilGeometry.turn_positions`: on an
orthocyclic coil the grooves of the layer below, on a helical one a flat pitch of one
diameter), and holds a contiguous run of those sites:

- it starts at the site nearest where its half's fiber is (the flange it last reached, or
  the end of its half's last partial layer), and runs away from there;
- it holds only *supported* sites: on the mandrel every site; on an orthocyclic layer a
  groove whose two neighbours below are wound (a flange pocket needs its one neighbour);
  on a flat (helical) layer a site less than a diameter beyond the turns below;
- it holds at most as many turns as its half's remaining fiber pays for (whole turns, each
  ``turn_length`` at its radius, after the climb from the half's last layer).

A layer that holds every site of its lattice is *whole*. The fiber ends in *partial*
layers: a half whose fiber runs out mid-layer leaves the rest of that layer empty, and a
layer above a partial layer holds only the sites it supports (a staircase at the free
edge: an orthocyclic groove layer one turn shorter than the layer under it).

Symmetric patterns (both halves from the fiber midpoint) must end with both halves
wound to their budget, so that both stay equal in length from the midpoint, in the
pattern's layer order. :func:`lay_out_layers` tries, in order, and keeps the first that
leaves each half less than a turn (else the one that leaves the least):

1. **Greedy**: every layer as full as its support and its half's fiber allow. This ends
   most coils: the partial layers are the last one or two of each half (a quadrupole's
   ``..AB`` or ``..BA`` pair: the upper one over the lower, from the same flange).
2. **A narrower final section**: when the greedy order leaves a half unable to reach
   its budget (a finished half's empty layer under the other half's next one, as in the
   layer string AABB), the layers from the last whole period on are wound in a band: the
   first of them holds at most ``T`` turns from the flange where both halves stand at the
   period boundary, and those above it lie on it, for the widest ``T`` that works.
3. **Rest layers**: a half that still holds fiber when nothing more of the pattern can be
   wound winds it in layers of its own over its last layer, if that layer is the top of
   the coil.
4. **Balanced final section**: from the last whole period on, each layer is wound by the
   half with more fiber left. The dipole needs it: its B half lies on the N-1-turn groove
   layers, one turn per period shorter than A, and on a tall coil cannot fit that surplus
   over A's last partial layer; wound first, it lies under A's.

Rest layers and the layers the balanced section gives the other half are the only ones
outside the pattern's order (``LaidLayer.rest``).

What none of these can wind (at most a few turns, on short coils of few turns) is left on
the spool and counted (:attr:`Layout.left_m`). Every turn of a layer is laid at the layer's
lattice radius; where a flange pocket lifts its turn and those over it,
:func:`fogwind.coil.plan.plan_layout` lays the halves again with that fiber kept back. Distances are in m; x is measured from the
inner face of flange 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from fogwind.coil.geometry import CoilGeometry

#: how far (in fiber diameters) a layer's first turn may be from where its half's fiber is:
#: a climb over the staircase edge of a partial layer, or into a flange pocket
REACH = 2.01
#: a flat (helical) layer's turn is supported while its centre is less than this many diameters
#: beyond the outermost turn below (a whole helical layer's end turn lies up to the flange margin,
#: less than a diameter, beyond the one below)
FLAT_OVERHANG = 1.0
MAX_REST_LAYERS = 64


@dataclass(frozen=True)
class LaidLayer:
    """One layer of the layout: its half, direction, turn centres in winding order, radius, climb."""

    index: int
    half: str
    direction: str  # "+x" or "-x"
    x_m: np.ndarray
    radius_m: float
    climb_m: float  # radial climb from the half's previous layer (0 for its first)
    turn_length_m: float
    whole: bool  # holds every site of its lattice
    rest: bool = False  # outside the pattern's order (a rest layer, or given to the other half)

    @property
    def turns(self) -> int:
        """Number of turns in the layer."""
        return int(self.x_m.size)

    @property
    def fiber_m(self) -> float:
        """Fiber of the layer, climb included, m."""
        return self.climb_m + self.turns * self.turn_length_m


@dataclass
class Layout:
    """The layers of a plan and what each half winds and leaves, m."""

    layers: list[LaidLayer]
    budget_m: dict[str, float]
    wound_m: dict[str, float]
    method: str  # "greedy", "band T=<sites>" or "balanced", with "+rest" when rest layers were added
    hit_flange_height: bool = False
    left_m: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.left_m = {h: self.budget_m[h] - self.wound_m[h] for h in self.budget_m}


class _Sites:
    """Lattice sites of each layer and which of them a partial layer below supports."""

    def __init__(self, geom: CoilGeometry):
        self.geom = geom
        self.d = geom.fiber_diameter_m
        self._cache: dict[tuple[int, str], np.ndarray] = {}

    def lattice(self, layer: int, direction: str) -> np.ndarray:
        """Site centres of ``layer`` in ascending x (orthocyclic: one lattice either way)."""
        key = (layer, "+x" if self.geom.orthocyclic else direction)
        if key not in self._cache:
            self._cache[key] = np.sort(self.geom.turn_positions(layer, key[1]))
        return self._cache[key]

    def supported(self, layer: int, direction: str, below: np.ndarray | None, below_lattice: np.ndarray | None) -> np.ndarray:
        """Mask over :meth:`lattice` of the sites the turns ``below`` (x, ascending) support."""
        sites = self.lattice(layer, direction)
        if layer == 1 or below is None:
            return np.ones(sites.size, dtype=bool)
        if below.size == 0:
            return np.zeros(sites.size, dtype=bool)
        if not self.geom.orthocyclic:
            tol = FLAT_OVERHANG * self.d * (1.0 - 1e-9)
            return (sites > below[0] - tol) & (sites < below[-1] + tol)
        # orthocyclic: both bracketing sites of the lattice below must be wound (or be a flange)
        lat = below_lattice
        occupied = np.zeros(lat.size, dtype=bool)
        occupied[np.searchsorted(lat, below - 1e-12)] = True
        right = np.searchsorted(lat, sites)  # first lattice-below site > site (they never coincide)
        left = right - 1
        ok_left = (left < 0) | occupied[np.clip(left, 0, lat.size - 1)]
        ok_right = (right >= lat.size) | occupied[np.clip(right, 0, lat.size - 1)]
        return ok_left & ok_right


@dataclass
class _State:
    """Where each half is and how much fiber it has left, while layers are laid."""

    position: dict[str, float]  # x of the half's last turn (0: the midpoint at flange 0)
    direction: dict[str, str]  # direction of the half's next layer
    radius: dict[str, float]  # radius of the half's last layer
    remaining: dict[str, float]  # fiber left in the budget
    below: np.ndarray | None = None  # x (ascending) of the top layer so far
    below_lattice: np.ndarray | None = None

    def copy(self) -> "_State":
        return _State(dict(self.position), dict(self.direction), dict(self.radius), dict(self.remaining),
                      self.below, self.below_lattice)


def _lay_one(sites: _Sites, state: _State, index: int, half: str, limit: int | None = None) -> LaidLayer | None:
    """Lay layer ``index`` for ``half`` from ``state`` (updated); None if it holds no turn."""
    geom, d = sites.geom, sites.d
    direction = state.direction[half]
    lattice = sites.lattice(index, direction)
    mask = sites.supported(index, direction, state.below, state.below_lattice)
    r = float(geom.layer_radius(index))
    climb = r - state.radius[half]
    ell = float(geom.turn_length(r))
    afford = int(math.floor((state.remaining[half] - climb) / ell + 1e-9))
    if afford <= 0 or not mask.any():
        return None
    pos = state.position[half]
    if direction == "+x":
        candidates = np.flatnonzero(mask & (lattice >= pos - REACH * d))
        if candidates.size == 0 or lattice[candidates[0]] - pos > REACH * d + 1e-12:
            return None
        start = int(candidates[0])
        run_end = start
        while run_end + 1 < lattice.size and mask[run_end + 1]:
            run_end += 1
        idx = np.arange(start, run_end + 1)
    else:
        candidates = np.flatnonzero(mask & (lattice <= pos + REACH * d))
        if candidates.size == 0 or pos - lattice[candidates[-1]] > REACH * d + 1e-12:
            return None
        start = int(candidates[-1])
        run_end = start
        while run_end - 1 >= 0 and mask[run_end - 1]:
            run_end -= 1
        idx = np.arange(start, run_end - 1, -1)
    n = min(idx.size, afford, limit if limit is not None else idx.size)
    idx = idx[:n]
    x = lattice[idx]
    layer = LaidLayer(index, half, direction, x, r, climb if index > 1 else 0.0, ell, n == lattice.size)
    state.remaining[half] -= layer.fiber_m
    state.position[half] = float(x[-1])
    state.direction[half] = "-x" if direction == "+x" else "+x"
    state.radius[half] = r
    state.below = np.sort(x)
    state.below_lattice = lattice
    return layer


def _initial_state(geom: CoilGeometry, halves: str, budget: dict[str, float]) -> _State:
    r1 = float(geom.layer_radius(1))
    return _State({h: 0.0 for h in halves}, {h: "+x" for h in halves}, {h: r1 for h in halves}, dict(budget))


def _lay(sites: _Sites, state: _State, layer_string, first_index: int, max_layers: int,
         band: int | None = None) -> tuple[list[LaidLayer], bool]:
    """Lay ``layer_string`` (an iterable of halves) from layer ``first_index`` until a layer holds
    no turn; ``band``: at most that many turns in the first layer. Returns (layers, hit the cap)."""
    out: list[LaidLayer] = []
    for k, half in enumerate(layer_string):
        index = first_index + k
        if index > max_layers:  # the flanges are full: would the fiber wind another layer?
            return out, _lay_one(sites, state.copy(), index, half) is not None
        layer = _lay_one(sites, state, index, half, band if k == 0 else None)
        if layer is None:
            return out, False
        out.append(layer)
    return out, False


def _pattern_string(period: str):
    while True:
        yield from period


def _left_turns(geom: CoilGeometry, layers: list[LaidLayer], state: _State) -> float:
    """The larger of the halves' leftovers, in turns of the top layer."""
    ell = layers[-1].turn_length_m if layers else float(geom.turn_length(float(geom.layer_radius(1))))
    return max(state.remaining.values()) / ell


def lay_out_layers(geom: CoilGeometry, period: str, budget: dict[str, float], max_layers: int) -> Layout:
    """The layout of ``period`` (a pattern's layer string, repeated) for each half's ``budget`` (m).

    ``max_layers``: the most layers the flanges hold; a fiber that needs more sets
    ``Layout.hit_flange_height`` (the caller refuses it). See the module docstring.
    """
    sites = _Sites(geom)
    halves = "".join(sorted(set(period)))
    state = _initial_state(geom, halves, budget)
    layers, hit = _lay(sites, state, _pattern_string(period), 1, max_layers)
    if hit:
        return Layout(layers, budget, {h: budget[h] - state.remaining[h] for h in halves}, "greedy", True)
    best = _with_rest(sites, layers, state, max_layers, "greedy")
    if _left_turns(geom, best[0], best[1]) >= 1.0 and len(halves) == 2:
        for candidate in _band_layouts(sites, period, budget, layers, max_layers):
            if _left_turns(geom, candidate[0], candidate[1]) < _left_turns(geom, best[0], best[1]) - 1e-9:
                best = candidate
            if _left_turns(geom, best[0], best[1]) < 1.0:
                break
    if _left_turns(geom, best[0], best[1]) >= 1.0 and len(halves) == 2:
        candidate = _balanced_layout(sites, period, budget, layers, max_layers)
        if candidate is not None and _left_turns(geom, candidate[0], candidate[1]) < _left_turns(geom, best[0], best[1]) - 1e-9:
            best = candidate
    layers, state, method = best
    return Layout(layers, budget, {h: budget[h] - state.remaining[h] for h in halves}, method)


def _with_rest(sites: _Sites, layers: list[LaidLayer], state: _State, max_layers: int, method: str):
    """``layers`` and, if a half still holds a turn of fiber, rest layers of the top half over them."""
    if not layers or _left_turns(sites.geom, layers, state) < 1.0:
        return layers, state, method
    top = layers[-1].half
    rest, _ = _lay(sites, state, [top] * MAX_REST_LAYERS, layers[-1].index + 1, max_layers)
    if not rest:
        return layers, state, method
    return layers + [replace(layer, rest=True) for layer in rest], state, method + "+rest"


def _boundary(sites: _Sites, period: str, budget: dict[str, float], greedy: list[LaidLayer]):
    """The whole periods of the greedy layout and the state after them."""
    p = len(period)
    first_partial = next((k for k, layer in enumerate(greedy) if not layer.whole), len(greedy))
    base = greedy[: (first_partial // p) * p]
    state = _initial_state(sites.geom, "".join(sorted(set(period))), budget)
    for layer in base:  # replay the whole periods: the state at the period boundary
        _lay_one(sites, state, layer.index, layer.half)
    return base, state


def _balanced_layout(sites: _Sites, period: str, budget: dict[str, float], greedy: list[LaidLayer], max_layers: int):
    """The final section (from the last whole period on) with each layer wound by the half that has
    more fiber left (the other half if that one cannot wind it), then rest layers."""
    base, state = _boundary(sites, period, budget, greedy)
    section: list[LaidLayer] = []
    index = len(base) + 1
    while index <= max_layers:
        pattern_half = period[(index - 1) % len(period)]
        other = "B" if pattern_half == "A" else "A"
        order = [other, pattern_half] if state.remaining[other] > state.remaining[pattern_half] else [pattern_half, other]
        layer = None
        for half in order:
            trial = state.copy()
            layer = _lay_one(sites, trial, index, half)
            if layer is not None:
                state = trial
                break
        if layer is None:
            break
        section.append(layer if layer.half == pattern_half else replace(layer, rest=True))
        index += 1
    if not section:
        return None
    return _with_rest(sites, base + section, state, max_layers, "balanced")


def _band_layouts(sites: _Sites, period: str, budget: dict[str, float], greedy: list[LaidLayer], max_layers: int):
    """Layouts whose final section (from the last whole period of the greedy layout on) lies in a band
    of ``T`` sites, for ``T`` from the full layer down to one site, each with its rest layers."""
    base, state0 = _boundary(sites, period, budget, greedy)
    n_sites = sites.lattice(len(base) + 1, state0.direction[period[0]]).size
    for band in range(n_sites - 1, 0, -1):
        state = state0.copy()
        section, hit = _lay(sites, state, _pattern_string(period), len(base) + 1, max_layers, band)
        if hit or not section:
            continue
        yield _with_rest(sites, base + section, state, max_layers, f"band T={band}")

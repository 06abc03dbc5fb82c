"""Where each turn really lands: the per-turn placement model and the pitch strategies.

The guide wheel sends a turn to an axial position ``x_guide``; the fiber lands on the
surface below it:

- on a flat surface (the mandrel, or any layer of a helical coil) the turn rolls
  against the previous turn of its layer. Sent closer than contact by more than
  ``climb_tolerance`` d0 it **climbs** onto that turn; sent farther than contact by more
  than ``gap_tolerance`` d0 it lands there and leaves a **gap**.
- on an orthocyclic layer it rolls into the nearest *site* of the layer below: a groove
  between two turns, or a pocket between a flange and the end turn (only where the layer
  below reaches that flange: a partial layer ending short of it leaves none). Its exact (x, r)
  follow from touching both supports (2-D circles). A site already taken means the
  turn **climbs**; sites passed over stay empty (**gap**: the next layer falls into
  it); a groove or pocket wider than the fiber can bridge makes the turn **fall**.
- a turn driven into a flange beyond ``climb_tolerance`` d0 is **wedged**; on a flat
  layer, a turn sent beyond the edge of a partial layer below it **falls**.
- a half whose fiber runs out (its share less the minimum lead) before its last layer
  leaves the rest of its layers **short**; running out in its last layer is how a plan
  ends (:class:`Winder`: a half's last layer and the top half's rest layers wind until
  the fiber is used).

A turn seats in its groove at the height where it touches both supports (r, exact
2-D contact); its x is kept at the groove centre, so the lattice stays regular (the
exact contact point differs by a few percent of d when the supports differ). If it then overlaps the previous turn of its layer by
more than ``climb_tolerance`` d0 (fat fiber beside fat fiber over thin) it cannot stay
in the groove and **climbs**; a smaller overlap is taken by the coating, as on a flat
layer. Climbed and wedged turns ride on top and do not support the next layer.

Strategies give ``x_guide`` for the next turn, or None to turn around at the flange:

- :class:`FixedPitch`: the plan's turn positions (nominal pitch d0) and turn count.
- :class:`AdaptivePitch`: measures with a camera (Gaussian noise). On flat layers it
  measures the last turn's edge and the incoming fiber and places the next turn
  against it (never closer to flange 0 than the nominal pitch, so thin fiber keeps the
  nominal lattice with harmless small gaps), spreading the space it predicts at the
  flange over the remaining turns (unless that space makes a good pocket for the next
  layer; only once the count of turns still to come is certain despite the camera's
  diameter error, which that count multiplies), and turning around when no turn fits
  (edge correction). On orthocyclic layers it
  measures the next free groove (the space beside the last turn) and places the turn
  there, turning around when no free site is left before the flange.

``CoilBuild.max_overlap_m`` reports the largest overlap of two same-layer neighbours
that the coating took (at most ``climb_tolerance`` d0 by construction).

Step-wise use::

    build = CoilBuild(geom)
    build.start_layer(index, direction, planned_x)        # planned_x: the plan's turns (optional)
    x = strategy.guide(build, turn_in_layer, diameter_m)   # None: turn around
    landing = build.place(x, diameter_m)
    gaps_x = build.finish_layer()
"""

from __future__ import annotations

import bisect
import copy
import math
from dataclasses import dataclass, field

import numpy as np

from fogwind.coil.geometry import POCKET_OPEN, CoilGeometry
from fogwind.coil.layout import FLAT_OVERHANG
from fogwind.coil.accounting import HALF_SIGN, FiberAccount
from fogwind.coil.profile import DiameterProfile

DEFECT_KINDS = ("climb", "gap", "fall", "wedge", "short")
POCKET_FALL = 0.85  # a pocket turn falls when its support is this far off (x contact distance)
POCKET_SPARE = 0.75  # adaptive pitch leaves up to this much width (x d0) at the flange for a pocket
POCKET_MARGIN = 8.0  # ... and at least this many camera sigmas more than POCKET_OPEN, so noise cannot close it
SPREAD_MAX = 0.5  # largest extra spacing adaptive pitch adds between turns (x gap tolerance)
REST_REACH = 1.01  # a rest layer's first turn: the site of its layer within this (x d0) of the half's last turn
POCKET_REACH = 1.5  # a layer whose first turn is this close (x d0) to its flange starts at the flange


@dataclass(frozen=True)
class Landing:
    """Where a turn came to rest.

    ``kind`` is ``"seated"`` or one of :data:`DEFECT_KINDS`; ``site`` the index of the
    site on the layer below (-1 on a flat surface); ``gaps_x`` the axial positions of
    sites the turn passed over (left empty).
    """

    x_m: float
    r_m: float
    kind: str
    site: int = -1
    gaps_x: tuple[float, ...] = ()


@dataclass(frozen=True)
class Defect:
    """A deviation from the pattern: layer, turn number in the layer (1-based), kind, where."""

    layer: int
    turn: int
    kind: str
    x_m: float
    s_m: float

    def to_json(self) -> dict:
        return dict(self.__dict__)


class CoilBuild:
    """The coil as it grows, layer by layer; coordinates ``x`` from flange 0, m.

    Parameters
    ----------
    geom : CoilGeometry
        Mandrel, nominal diameter d0 and winding type.
    gap_tolerance, climb_tolerance : float
        Largest harmless gap and overlap, fractions of d0.
    """

    def __init__(self, geom: CoilGeometry, gap_tolerance: float = 0.5, climb_tolerance: float = 0.2):
        self.geom = geom
        self.d0 = geom.fiber_diameter_m
        self.width = geom.width_m
        self.gap_tol = gap_tolerance * self.d0
        self.climb_tol = climb_tolerance * self.d0
        self._below: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  # x, r, d of supports
        #: whether the layer below reaches each flange (a partial layer may end short of one: no pocket there)
        self._below_reaches = {"x=0": True, "x=W": True}
        self.layer = 0
        self.direction = "+x"
        #: largest overlap of two neighbouring turns of one layer so far (the coating takes it), m
        self.max_overlap_m = 0.0

    # --- layer bookkeeping ---------------------------------------------------------------
    def start_layer(self, index: int, direction: str, planned_x=None) -> None:
        """Begin layer ``index`` traversing ``direction`` (``"+x"`` or ``"-x"``).

        ``planned_x``: the plan's turn centres of the layer in winding order (m). A partial
        layer (:mod:`fogwind.coil.layout`) may start away from the flange: its first
        planned turn sets where the layer starts (sites before it are not gaps), and a layer
        above finds a flange pocket only where this one reaches the flange.
        """
        self.layer = index
        self.direction = direction
        self.planned_x = None if planned_x is None else np.asarray(planned_x, dtype=float)
        self._prev: tuple[float, float, float] | None = None  # u, r, d of the last turn lying in the layer
        self._lying: list[tuple[float, float, float]] = []
        self.flat = self._below is None or not self.geom.orthocyclic
        first_u = self._u(float(self.planned_x[0])) if self.planned_x is not None and self.planned_x.size else None
        if first_u is not None and first_u < POCKET_REACH * self.d0:
            first_u = None  # the layer starts at its flange (a flange pocket at most): as every whole layer
        #: layer coordinate of the layer's start edge (0: the flange it starts at)
        self.start_u = max(first_u - self.d0 / 2.0, 0.0) if first_u is not None else 0.0
        #: layer coordinate where the surface under the layer ends (a flat layer turns around there)
        self.end_u = self.width
        if self._below is None:
            self._base_r = self.geom.inner_radius_m
            self._support_u = None
        else:
            x, r, d = self._below
            self._base_r = float(np.max(r + d / 2.0))
            u = np.array([self._u(v) for v in x])
            self._support_u = (float(u.min()), float(u.max()))
            if self.flat:
                self.end_u = min(self.width, self._support_u[1] + self.d0 / 2.0 + FLAT_OVERHANG * self.d0)
        self._next_free = 0
        if not self.flat:
            self._build_sites()
            if first_u is not None:  # a partial layer starting inside the width: earlier sites are not its own
                self._next_free = bisect.bisect_left(self._site_u, first_u - self.d0 / 2.0)

    def _u(self, x: float) -> float:
        """Layer coordinate: distance from the flange where this layer starts."""
        return x if self.direction == "+x" else self.width - x

    def _x(self, u: float) -> float:
        return u if self.direction == "+x" else self.width - u

    def x_of(self, u: float) -> float:
        """Axial position of layer coordinate ``u`` (distance from the starting flange)."""
        return self._x(u)

    def _build_sites(self) -> None:
        x, r, d = self._below
        u = np.array([self._u(v) for v in x])
        order = np.argsort(u)
        su, sr, sd = u[order], r[order], d[order]
        d0, w = self.d0, self.width
        sites: list[tuple[float, int, int, int]] = []  # (u, type 0 groove / 1 start pocket / 2 end pocket, left, right)
        open_room = POCKET_OPEN * d0 - 1e-12  # same rule as CoilGeometry.even_layer_pocket
        # a pocket lies between a flange and the end turn of the layer below, if that layer
        # reaches the flange (a partial layer that ends short of it leaves no pocket there)
        start_flange, end_flange = ("x=0", "x=W") if self.direction == "+x" else ("x=W", "x=0")
        if self._below_reaches[start_flange] and su[0] - d0 / 2.0 >= open_room:
            sites.append((d0 / 2.0, 1, -1, 0))
        for i in range(su.size - 1):
            sites.append((0.5 * (su[i] + su[i + 1]), 0, i, i + 1))
        if self._below_reaches[end_flange] and w - d0 / 2.0 - su[-1] >= open_room:
            sites.append((w - d0 / 2.0, 2, su.size - 1, -1))
        self._sites = sites
        self._site_u = [s[0] for s in sites]
        self._support = (su, sr, sd)

    def free_sites(self) -> int:
        """Sites of this layer not yet taken or passed over (orthocyclic layers)."""
        return 0 if self.flat else len(self._sites) - self._next_free

    def next_site_u(self) -> float | None:
        """Layer coordinate of the next free site (None if none is left or the layer is flat)."""
        if self.flat or self._next_free >= len(self._sites):
            return None
        return self._site_u[self._next_free]

    def leading_edge_u(self) -> float:
        """Leading edge of the last turn lying in this layer, from the starting flange (the layer's
        start edge, 0 at a flange, if none), m."""
        return self.start_u if self._prev is None else self._prev[0] + self._prev[2] / 2.0

    def leading_edge_x(self) -> float:
        """Axial position of the layer's leading edge [m, from flange x = 0]."""
        return self._x(self.leading_edge_u())

    # --- landing -------------------------------------------------------------------------
    def place(self, x_guide: float, diameter: float) -> Landing:
        """Land a turn of ``diameter`` (m) sent by the guide to ``x_guide`` (m)."""
        self._undo = (self._prev, len(self._lying), self._next_free, self.max_overlap_m)
        u_g = self._u(x_guide)
        if u_g + diameter / 2.0 > self.width + self.climb_tol or u_g - diameter / 2.0 < -self.climb_tol:
            return self._wedge(u_g, diameter)
        landing = self._place_flat(u_g, diameter) if self.flat else self._place_site(u_g, diameter)
        return landing

    def take_back(self) -> None:
        """Undo the last :meth:`place` (a turn the fiber does not last for): the layer is as before it."""
        self._prev, n_lying, self._next_free, self.max_overlap_m = self._undo
        del self._lying[n_lying:]

    def _on_top(self, diameter: float, kind: str, u: float | None = None) -> Landing:
        if self._prev is None:
            u_top = diameter / 2.0 if u is None else u
            r_top = self._base_r + diameter / 2.0 + math.sqrt(3) / 2 * diameter
        else:
            pu, pr, pd = self._prev
            u_top, r_top = pu, pr + (pd + diameter) / 2.0
        return Landing(self._x(u_top), r_top, kind)

    def _wedge(self, u_g: float, diameter: float) -> Landing:
        u = min(max(u_g, diameter / 2.0), self.width - diameter / 2.0)
        return self._on_top(diameter, "wedge", u)

    def _lie(self, u: float, r: float, diameter: float, kind: str, site: int = -1, gaps=()) -> Landing:
        if self._prev is not None:
            pu, pr, pd = self._prev
            overlap = (pd + diameter) / 2.0 - math.hypot(u - pu, r - pr)
            self.max_overlap_m = max(self.max_overlap_m, overlap)
        self._prev = (u, r, diameter)
        self._lying.append((self._x(u), r, diameter))
        return Landing(self._x(u), r, kind, site, gaps)

    def _place_flat(self, u_g: float, d: float) -> Landing:
        reach = FLAT_OVERHANG * self.d0
        if self._support_u is not None and not (self._support_u[0] - reach < u_g < self._support_u[1] + reach):
            return self._on_top(d, "fall", u_g)  # off the edge of the partial layer below
        if self._prev is None:
            u_c = self.start_u + d / 2.0
        else:
            pu, pr, pd = self._prev
            u_c = pu + (pd + d) / 2.0
        r = self._base_r + d / 2.0
        if self._prev is not None and u_g < u_c - self.climb_tol:
            return self._on_top(d, "climb")
        if u_g > u_c + self.gap_tol:
            return self._lie(u_g, r, d, "gap")
        u = max(u_g, u_c)
        if u + d / 2.0 > self.width:  # pressed against the far flange, within tolerance
            if u_c + d / 2.0 > self.width + self.climb_tol:
                return self._on_top(d, "wedge")
            u = self.width - d / 2.0
        return self._lie(u, r, d, "seated")

    def _place_site(self, u_g: float, d: float) -> Landing:
        k = bisect.bisect_left(self._site_u, u_g)
        if k == len(self._site_u) or (k > 0 and u_g - self._site_u[k - 1] < self._site_u[k] - u_g):
            k -= 1
        if k < self._next_free:
            return self._on_top(d, "climb")
        gaps = tuple(self._x(self._site_u[j]) for j in range(self._next_free, k))
        self._next_free = k + 1
        u, r, fell = self._seat(self._sites[k], d)
        if self._prev is not None and not fell:
            pu, pr, pd = self._prev
            if (pd + d) / 2.0 - math.hypot(u - pu, r - pr) > self.climb_tol:
                return self._on_top(d, "climb")  # too fat for the groove beside its neighbour
        kind = "fall" if fell else ("gap" if gaps else "seated")
        return self._lie(u, r, d, kind, k, gaps)

    def _seat(self, site, d: float) -> tuple[float, float, bool]:
        """Rest position (u, r) of a turn of diameter ``d`` in ``site``; True if it falls in."""
        _, kind, i, j = site
        su, sr, sd = self._support
        if kind == 0:
            ul, rl, rad_l = su[i], sr[i], (d + sd[i]) / 2.0
            ur, rr, rad_r = su[j], sr[j], (d + sd[j]) / 2.0
            du, dr = ur - ul, rr - rl
            dist = math.hypot(du, dr)
            wide = (ur - ul) - (sd[i] + sd[j]) / 2.0 > self.gap_tol
            if dist >= rad_l + rad_r:
                return 0.5 * (ul + ur), max(rl, rr), True
            a = (rad_l**2 - rad_r**2 + dist**2) / (2.0 * dist)
            h = math.sqrt(max(rad_l**2 - a * a, 0.0))
            r = rl + a * dr / dist + h * du / dist  # resting on both supports
            return 0.5 * (ul + ur), r, wide  # x kept at the groove centre: the lattice stays regular
        s = j if kind == 1 else i
        u = d / 2.0 if kind == 1 else self.width - d / 2.0
        contact = (d + sd[s]) / 2.0
        delta = abs(su[s] - u)
        r = sr[s] + math.sqrt(max(contact**2 - delta**2, 0.0))
        return u, r, delta > POCKET_FALL * contact

    def finish_layer(self) -> list[float]:
        """End the layer; returns the x of sites left empty (gaps at the flange end)."""
        gaps = [] if self.flat else [self._x(self._site_u[j]) for j in range(self._next_free, len(self._sites))]
        if self._lying:
            arr = np.array(self._lying)
            self._below = (arr[:, 0], arr[:, 1], arr[:, 2])
            self._below_reaches = self._reaches(arr[:, 0])
        return gaps

    def _reaches(self, lying_x: np.ndarray) -> dict[str, bool]:
        """Whether this layer reaches each flange: it is a whole layer (its plan holds every site of
        its lattice; a layer without a plan counts as one), or a turn lies within half a diameter of
        the lattice's end site there. A partial layer's plan does not vouch for its ends: adaptive
        pitch may start it a site or two away from where the plan (or the half's fiber) put its first
        turn, and turn around before its last."""
        lattice = self.geom.turn_positions(self.layer, self.direction)
        if self.planned_x is None or self.planned_x.size == lattice.size:
            return {"x=0": True, "x=W": True}
        lo, hi = float(np.min(lattice)), float(np.max(lattice))
        tol = self.d0 / 2.0
        return {"x=0": bool(lying_x.min() <= lo + tol), "x=W": bool(lying_x.max() >= hi - tol)}


# --- strategies ------------------------------------------------------------------------------
class FixedPitch:
    """The plan's turn positions (nominal pitch d0) in winding order, and its turn count.

    Beyond the plan's turns of a layer (a half's last layer winding the rest of its fiber)
    it keeps the pitch, up to the flange.
    """

    name = "fixed"

    def guide(self, build: CoilBuild, turn: int, diameter: float) -> float | None:
        """Where the guide puts turn ``turn`` of the layer [m from flange x = 0]: the plan's position, then
        the plan's pitch on; None when no turn fits before the flange. ``diameter``: the fiber's there
        [m] (not used: a fixed pitch does not look)."""
        x = build.planned_x if build.planned_x is not None else build.geom.turn_positions(build.layer, build.direction)
        if turn < x.size:
            return float(x[turn])
        step = build.d0 if build.direction == "+x" else -build.d0  # beyond the plan: keep the pitch
        nxt = float(x[-1] + (turn - x.size + 1) * step)
        return nxt if build.d0 / 2.0 - 1e-12 <= nxt <= build.width - build.d0 / 2.0 + 1e-12 else None


class AdaptivePitch:
    """Camera-measured edge and diameter, turn placed against the last turn, edge correction.

    Parameters
    ----------
    noise_m : float
        1-sigma error of each camera measurement (edge and diameter), m.
    rng : numpy.random.Generator
    smoothing : int
        The diameter estimate is the mean of the last this many measurements.
    """

    name = "adaptive"

    def __init__(self, noise_m: float, rng: np.random.Generator, smoothing: int = 5):
        self.noise = noise_m
        self.rng = rng
        self.smoothing = smoothing
        self._recent: list[float] = []

    def _measure(self, value: float) -> float:
        return value + (self.rng.normal(0.0, self.noise) if self.noise > 0 else 0.0)

    def guide(self, build: CoilBuild, turn: int, diameter: float) -> float | None:
        """Where the guide puts turn ``turn`` [m from flange x = 0], from the measured leading edge and the
        running mean of the measured fiber diameter ``diameter`` [m]; None when the layer is full."""
        self._recent = (self._recent + [self._measure(diameter)])[-self.smoothing:]
        d_est = sum(self._recent) / len(self._recent)  # running mean: the camera's diameter estimate
        edge = self._measure(build.leading_edge_u()) - 3.0 * self.noise  # aim into contact: it rolls back
        if build.flat:
            room = build.end_u - edge
            squeeze = 0.5 * build.climb_tol
            if room < d_est - squeeze:
                return None  # edge correction: no room for another turn, turn around
            d0 = build.d0
            nominal = build.start_u + d0 / 2.0 + turn * d0
            u0 = max(edge + d_est / 2.0, nominal)  # against the last turn, never short of nominal
            # turns that may still fit, this one included. The count multiplies the error of
            # d_est by the number of turns, so near a whole count it is ambiguous; counting
            # with d_est less its 3-sigma error takes the larger count there, which leaves no
            # spare to spread: the turns lie in contact until the count is certain.
            d_low = max(d_est - 3.0 * self.noise / math.sqrt(len(self._recent)), 0.5 * d_est)
            fits = max(int((build.end_u - (u0 - d_est / 2.0) + squeeze) // d_low), 1)
            last = max(u0 + (fits - 1) * d_est, nominal + (fits - 1) * d0)  # centre of the last turn
            spare = build.end_u - last - d_est / 2.0  # width the last turn would leave at the flange
            # the next layer's flange pocket (CoilBuild's rule). Carried over the turns to come, the
            # diameter estimate's error would swamp the pocket's margin, so a fiber the camera cannot
            # tell from nominal (within 3 sigma of the running mean) is taken as nominal there
            nominal_fiber = abs(d_est - d0) <= 3.0 * self.noise / math.sqrt(len(self._recent))
            pocket = build.width - d0 / 2.0 - (u0 + (fits - 1) * d0 if nominal_fiber else last)
            # the pocket CoilBuild opens (the plan's rule), plus room for the camera's error
            if POCKET_OPEN * d0 - 1e-12 + POCKET_MARGIN * self.noise <= pocket <= POCKET_SPARE * d0:
                spare = 0.0  # leave it: the next layer seats a turn in that pocket
            spread = min(max(spare, 0.0) / fits, SPREAD_MAX * build.gap_tol)
            u = max(u0, min(u0 + spread, edge + d_est / 2.0 + SPREAD_MAX * build.gap_tol))  # never a gap
            return build.x_of(min(u, build.end_u - d_est / 2.0))
        site = build.next_site_u()
        if site is None:
            return None  # the camera sees no free site before the flange: turn around
        return build.x_of(self._measure(site))


# --- winding a plan ---------------------------------------------------------------------------
@dataclass(frozen=True)
class PlacedLayer:
    """One layer as the placement wound it: a plan layer, or a rest layer beyond the plan.

    ``index``: the plan's layer index (a rest layer: its layer number); ``level``: the
    layer number it lies at, from 1 at the mandrel; ``turns`` placed (``planned_turns`` the plan's, 0
    for a rest layer); ``radius_m`` of its level; ``x_first_m``/``x_last_m`` the axial
    centres of its first and last turn (NaN without turns), m; ``after_index``: a rest
    layer is wound right after this plan layer (the plan's last), None for a plan layer.
    """

    index: int
    half: str
    direction: str
    turns: int
    planned_turns: int
    radius_m: float
    x_first_m: float
    x_last_m: float
    level: int
    after_index: int | None = None

    @property
    def rest(self) -> bool:
        """A rest layer, wound after the plan's last layer with the half's remaining fiber."""
        return self.after_index is not None

    def to_json(self) -> dict:
        return {"index": self.index, "level": self.level, "half": self.half, "direction": self.direction,
                "turns": self.turns, "planned_turns": self.planned_turns, "radius_m": self.radius_m,
                "after_index": self.after_index}


@dataclass
class PlacementResult:
    """Every placed turn, the layers as wound, the defects and the fiber accounting, for one strategy."""

    strategy: str
    layer: np.ndarray
    x_m: np.ndarray
    r_m: np.ndarray
    s_m: np.ndarray
    diameter_m: np.ndarray
    kind: np.ndarray  # str per turn
    defects: list[Defect]
    layer_turns: list[int]  # placed turns per plan layer wound
    plan_layer_turns: list[int]
    fiber_used_m: dict[str, float]
    settings: dict = field(default_factory=dict)
    layers: list[PlacedLayer] = field(default_factory=list)  # plan layers wound, then rest layers
    account: FiberAccount | None = None

    @property
    def defect_count(self) -> int:
        """Number of placement defects (gaps, climbs, overlaps)."""
        return len(self.defects)

    @property
    def rest_layers(self) -> list[PlacedLayer]:
        """The rest layers wound after the plan's layers."""
        return [layer for layer in self.layers if layer.rest]

    def defects_by_kind(self) -> dict[str, int]:
        """Defect kind -> count (every kind of :data:`DEFECT_KINDS`, zeros included)."""
        counts = {k: 0 for k in DEFECT_KINDS}
        for d in self.defects:
            counts[d.kind] += 1
        return counts

    def to_json(self, max_defects: int = 200) -> dict:
        return {
            "strategy": self.strategy,
            **self.settings,
            "turns": int(self.x_m.size),
            "plan_turns": int(sum(self.plan_layer_turns)),
            "defects_total": self.defect_count,
            "defects_by_kind": self.defects_by_kind(),
            "defects": [d.to_json() for d in self.defects[:max_defects]],
            "layer_turns": self.layer_turns,
            "plan_layer_turns": self.plan_layer_turns,
            "rest_layers": [layer.to_json() for layer in self.rest_layers],
            "fiber_used_m": self.fiber_used_m,
            "fiber": self.account.to_json() if self.account is not None else None,
            "diameter_min_um": float(self.diameter_m.min() * 1e6) if self.diameter_m.size else None,
            "diameter_max_um": float(self.diameter_m.max() * 1e6) if self.diameter_m.size else None,
        }


def make_strategy(name: str, spec, seed_offset: int = 1):
    """Strategy ``"fixed"`` or ``"adaptive"`` with the spec's camera noise and seed."""
    if name == "fixed":
        return FixedPitch()
    if name == "adaptive":
        rng = np.random.default_rng(spec.placement.seed + seed_offset)
        return AdaptivePitch(spec.placement.camera_noise_um * 1e-6, rng)
    raise ValueError(f"unknown strategy {name!r}; use fixed or adaptive")


class Winder:
    """Winds a plan layer by layer with a pitch strategy, each half within its fiber budget.

    Each half winds at most its share of the fiber less its lead(s). Fixed pitch winds the
    plan's turns. Adaptive pitch winds a whole layer as the camera finds room for it (it
    turns around when no turn fits: on fat fiber it may place fewer turns than planned, on
    thin fiber more), a partial layer with the plan's turns plus those its half saved on
    earlier layers, and a half's **last** layer on until the half's fiber is used (or the
    layer has no room left). What the top half (the half of the plan's last layer) still
    holds after that it winds in **rest layers** over it, each turning back where the last
    one ended, while they have room under the flange height. (The other half's rest would
    have to lie under the top half's last layers and take their support: it stays on its
    spool.) A half whose fiber runs out before its last layer leaves the rest of its layers
    **short**.

    A turn is wound only if its half's fiber lasts for it at the radius it lands at (a turn
    that lands higher than the one before is longer than it), so a half never winds into its
    lead. ``budget_m`` (half -> m) replaces the budgets (e.g. ``math.inf``: wind the plan's
    turns whatever they take, to measure it).

    Step-wise: :meth:`wind_layer` for each plan layer in order (after the plan's last layer
    it winds the rest layers), then :meth:`result`.
    """

    def __init__(self, spec, plan, strategy: str = "adaptive", profile: DiameterProfile | None = None,
                 budget_m: dict[str, float] | None = None):
        self.spec, self.plan = spec, plan
        self.geom = CoilGeometry.from_spec(spec)
        self.profile = profile or DiameterProfile.from_spec(spec)
        self.strategy = strategy
        self.strat = make_strategy(strategy, spec)
        self.build = CoilBuild(self.geom, spec.placement.gap_tolerance, spec.placement.climb_tolerance)
        self.single = plan.single_ended
        self.origin = plan.layers[0].s_start_m if self.single else 0.0
        self.sign = {"A": 1.0} if self.single else dict(HALF_SIGN)
        length, lead = plan.fiber_length_m, spec.fiber.lead_length_m
        self.budget = {"A": length - 2 * lead} if self.single else {"A": length / 2.0 - lead, "B": length / 2.0 - lead}
        if budget_m is not None:
            self.budget = {h: budget_m.get(h, b) for h, b in self.budget.items()}
        self.run = {h: 0.0 for h in self.budget}
        self.last_r = {h: plan.layers[0].radius_m for h in self.budget}
        self.last_x: dict[str, float] = {}
        self.last_direction: dict[str, str] = {}
        self.exhausted: set[str] = set()
        self.final = {seg.half: seg.index for seg in plan.layers}
        self.slices = plan.layer_slices() if len(plan.turns) else {}
        self.max_turns = 4 * self.geom.turns_per_layer_max + 4
        self.level = 0  # the highest layer number wound so far
        self.cols: list[tuple] = []
        self.defects: list[Defect] = []
        self.layers: list[PlacedLayer] = []
        self.turns_m = 0.0

    def _s(self, half: str, u: float) -> float:
        return self.origin + self.sign[half] * u

    def _turns(self, level: int, half: str, direction: str, planned_x, radius: float, cap: int | None,
               until_budget: bool) -> int:
        """Place turns of one layer at layer number ``level``; returns how many. ``cap``: at most this
        many; ``until_budget``: running out of fiber ends the layer normally (else ``short`` defect)."""
        geom, build, h = self.geom, self.build, half
        build.start_layer(level, direction, planned_x)
        ell_est = 2.0 * math.pi * radius  # the circle: the turn's length once it lands
        k = 0
        while k < self.max_turns and (cap is None or k < cap):
            s_est = self._s(h, self.run[h] + 0.5 * ell_est)
            d = float(np.interp(s_est + self.plan.fiber_length_m / 2.0, self.profile.z_m, self.profile.diameter_m))
            x_g = self.strat.guide(build, k, d)
            if x_g is None:
                break
            land = build.place(x_g, d)
            ell = float(geom.turn_length(float(land.r_m)))
            if self.run[h] + ell > self.budget[h] + 1e-12:
                # the half's fiber ends before this turn does, at the radius the turn lands at (a turn
                # that lands higher than the last is longer): it is not wound, the rest stays on the spool
                build.take_back()
                if not until_budget:
                    self.defects.append(Defect(level, k + 1, "short", x_g, self._s(h, self.run[h])))
                    self.exhausted.add(h)
                break
            s_mid = self._s(h, self.run[h] + 0.5 * ell)
            self.run[h] += ell
            self.turns_m += ell
            ell_est = ell
            k += 1
            self.cols.append((level, land.x_m, land.r_m, s_mid, d, land.kind))
            self.last_x[h] = land.x_m
            if land.kind != "seated":
                self.defects.append(Defect(level, k, land.kind, land.x_m, s_mid))
            for gx in land.gaps_x:
                if land.kind != "gap":
                    self.defects.append(Defect(level, k, "gap", gx, s_mid))
        return k

    def _climb_to(self, half: str, radius: float, direction: str) -> None:
        self.run[half] += radius - self.last_r[half]
        self.last_r[half] = radius
        self.last_direction[half] = direction

    def wind_layer(self, seg) -> PlacedLayer:
        """Wind plan layer ``seg`` (a :class:`~fogwind.coil.plan.LayerSegment`), and after its half's
        last layer the half's rest layers (see :attr:`layers`)."""
        h = seg.half
        level, radius = seg.index, seg.radius_m
        planned_x = self.plan.turns.x_m[self.slices[seg.index]] if seg.index in self.slices else None
        self._climb_to(h, radius, seg.direction)
        whole = seg.turns == int(self.geom.layer_turns(seg.index))
        if not whole and self.strat.name != "fixed" and h in self.last_x:
            # a partial layer starts where its half's fiber is, which adaptive pitch may have moved
            start = self._start_site(level, seg.direction, self.last_x[h])
            planned_x = planned_x if start is None else np.array([start])
        final = seg.index == self.final[h]
        start = len(self.cols)
        if h in self.exhausted:
            x0 = float(planned_x[0]) if planned_x is not None else math.nan
            self.build.start_layer(level, seg.direction, planned_x)
            self.defects.append(Defect(level, 1, "short", x0, self._s(h, self.run[h])))
            k = 0
        else:
            # fixed pitch winds the plan's turns; adaptive pitch winds a whole layer and a half's
            # last layer as the camera finds room, a partial layer with the plan's turns and those
            # its half saved on earlier layers (so a partial section keeps its shape)
            if self.strat.name == "fixed":
                cap = seg.turns
            elif whole or final:
                cap = None
            else:
                saved = abs(seg.s_start_m - self.origin) - self.run[h]
                cap = seg.turns + max(int(saved // seg.turn_length_m), 0)
            k = self._turns(level, h, seg.direction, planned_x, radius, cap, until_budget=final)
        if whole:  # sites a whole layer left empty are gaps; a partial layer's empty rest is not
            for gx in self.build.finish_layer():
                self.defects.append(Defect(level, k + 1, "gap", gx, self._s(h, self.run[h])))
        else:
            self.build.finish_layer()
        self.level = max(self.level, level)
        placed = self._record(seg.index, level, h, seg.direction, k, seg.turns, radius, start, None)
        if seg.index == self.plan.layers[-1].index and self.strat.name != "fixed":
            self._wind_rest(h, seg.index)
        return placed

    def _record(self, index, level, half, direction, k, planned, radius, start, after) -> PlacedLayer:
        xs = [c[1] for c in self.cols[start:]]
        layer = PlacedLayer(index, half, direction, k, planned, radius, xs[0] if xs else math.nan,
                            xs[-1] if xs else math.nan, level, after)
        self.layers.append(layer)
        return layer

    def left_m(self, half: str) -> float:
        """Fiber ``half`` may still wind (its budget less what it wound), m."""
        return self.budget[half] - self.run[half]

    def _start_site(self, level: int, direction: str, x: float) -> float | None:
        """The first site (in winding order) of layer ``level`` within REST_REACH of ``x``, m."""
        sites = self.geom.turn_positions(level, direction)
        near = np.flatnonzero(np.abs(sites - x) <= REST_REACH * self.geom.fiber_diameter_m)
        return float(sites[near[0]]) if near.size else None

    def _wind_rest(self, half: str, after: int) -> list[PlacedLayer]:
        """Rest layers of ``half`` (whose layer is the top of the coil) while it holds a turn of fiber."""
        geom = self.geom
        out: list[PlacedLayer] = []
        while half not in self.exhausted and half in self.last_x and self.level < geom.max_layers:
            level = self.level + 1
            radius = float(geom.layer_radius(level))
            if self.left_m(half) - (radius - self.last_r[half]) < float(geom.turn_length(radius)):
                break
            direction = "-x" if self.last_direction[half] == "+x" else "+x"
            start_x = self._start_site(level, direction, self.last_x[half])
            if start_x is None:
                break
            undo = (copy.deepcopy(self.build), dict(self.run), self.turns_m, dict(self.last_x),
                    (self.last_r[half], self.last_direction[half]), len(self.defects))
            self._climb_to(half, radius, direction)
            start = len(self.cols)
            # planned: only its first site (where it starts); the camera finds the rest
            k = self._turns(level, half, direction, np.array([start_x]), radius, None, until_budget=True)
            self.build.finish_layer()
            if k == 0 or self.cols[start][5] != "seated":
                # nothing fits there, or no groove holds its first turn (the top layer is too short
                # to support one): the rest layer is not wound, its fiber stays on the spool
                self.build, self.run, self.turns_m, self.last_x, last, n_defects = undo
                self.last_r[half], self.last_direction[half] = last
                del self.cols[start:], self.defects[n_defects:]
                break
            self.level = level
            out.append(self._record(level, level, half, direction, k, 0, radius, start, after))
        return out

    def result(self) -> PlacementResult:
        """The placement as wound so far: turns (layer, x, r, s, diameter, kind), layers, defects, fiber
        account."""
        cols = self.cols
        if cols:
            layer, x, r, s, dia, kind = (np.array(c) for c in zip(*cols))
        else:
            layer, x, r, s, dia, kind = (np.zeros(0) for _ in range(6))
        plan_layers = [layer for layer in self.layers if not layer.rest]
        account = FiberAccount(self.plan.fiber_length_m, self.spec.fiber.lead_length_m, self.single,
                               dict(self.run), self.turns_m)
        return PlacementResult(
            self.strategy,
            layer.astype(np.int64), x.astype(float), r.astype(float), s.astype(float), dia.astype(float), kind,
            self.defects, [pl.turns for pl in plan_layers], [pl.planned_turns for pl in plan_layers],
            {h: v for h, v in self.run.items() if v > 0 or not self.single},
            {
                "correlation_length_m": self.spec.placement.correlation_length_m,
                "seed": self.spec.placement.seed,
                "camera_noise_um": self.spec.placement.camera_noise_um,
                "max_neighbour_overlap_um": self.build.max_overlap_m * 1e6,
            },
            list(self.layers), account,
        )


def wind(spec, plan, strategy: str = "adaptive", profile: DiameterProfile | None = None,
         progress=None, layers: int | None = None, budget_m: dict[str, float] | None = None) -> PlacementResult:
    """Wind ``plan`` turn by turn with ``strategy`` on fiber of ``profile`` (default: the spec's).

    ``layers``: wind only the plan's first ``layers`` layers (a run that stopped there).
    ``budget_m``: each half's budget, m (default: its share less its lead(s); see :class:`Winder`).
    ``progress``, if given, is called as
    ``progress(layers_done, layers_total)`` after each layer.
    """
    winder = Winder(spec, plan, strategy, profile, budget_m)
    todo = plan.layers if layers is None else plan.layers[:layers]
    for k, seg in enumerate(todo, start=1):
        winder.wind_layer(seg)
        if progress is not None:
            progress(k, len(plan.layers))
    return winder.result()


def nominal_turn_radii_m(spec, plan) -> np.ndarray:
    """Radius of each of ``plan``'s turns (in its order) as wound with fixed pitch on fiber of the
    nominal diameter, m: the lattice radius, or higher over a flange pocket (:func:`nominal_excess_m`).

    The wind is not held to the budgets (it measures where the plan's turns lie); a turn it could
    not place keeps the plan's radius.
    """
    unlimited = {seg.half: math.inf for seg in plan.layers}
    run = wind(spec, plan, "fixed", DiameterProfile.constant(plan.fiber_length_m, spec.fiber_diameter_m),
               budget_m=unlimited)
    r = np.array(plan.turns.r_m, dtype=float)
    for seg in plan.layers:
        idx = np.flatnonzero(plan.turns.layer == seg.index)
        placed = run.r_m[run.layer == seg.index]
        n = min(idx.size, placed.size)
        r[idx[:n]] = placed[:n]
    return r


def nominal_excess_m(spec, plan) -> dict[str, float]:
    """Fiber each half's turns take beyond ``plan``'s turn lengths when wound as planned, m (>= 0 where
    the pack rises).

    ``plan`` (a :class:`~fogwind.coil.plan.WindPlan`) is wound with fixed pitch on fiber of the
    nominal diameter (:func:`nominal_turn_radii_m`). A turn in a flange pocket rests on the flange and
    on the end turn below, higher than a groove when the pocket is narrower than half a diameter, and
    the turns over it rise with it, layer after layer: a hump at the flange whose turns are longer
    than the lattice radius says. A plan whose halves end within a turn of their budget must keep
    that fiber in reserve (:func:`fogwind.coil.plan.plan_layout`).
    """
    extra = CoilGeometry.from_spec(spec).turn_length(nominal_turn_radii_m(spec, plan)) - plan.turns.length_m
    half_of = {seg.index: seg.half for seg in plan.layers}
    excess = {seg.half: 0.0 for seg in plan.layers}
    for index, e in zip(plan.turns.layer, extra):
        excess[half_of[int(index)]] += float(e)
    return excess

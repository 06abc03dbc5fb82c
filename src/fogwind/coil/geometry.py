"""Coil geometry: orthocyclic and helical packing on a flanged mandrel.

Coordinates: ``x`` along the coil axis from the inner face of flange 0 (m), ``r``
radius of a turn's fiber centre (m). Layers are numbered from 1 at the mandrel.

Orthocyclic (REFERENCE.md): layers alternate N and N-1 turns, N = floor(W/d), the
odd layers at x = d/2 + i d, the even ones nested in the grooves at x = d + i d. If
the width left beside N turns, W - N d, is at least POCKET_OPEN d, the even layers
also take a turn in the pocket at the far flange (x = W - d/2): N turns every layer;
layer pitch sqrt(3)/2 d; a turn runs perpendicular to the axis and steps one
diameter inside the jog zone. Helical: N turns per layer, each turn advancing one
diameter along a helix, layers crossing the one below (no nesting), layer pitch d.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SQRT3_2 = math.sqrt(3.0) / 2.0
#: A flange pocket (between the flange and the end turn below) takes a turn when the end
#: turn leaves at least this much room, in fiber diameters (see coil.placement): with
#: less, a turn against the flange would overlap its neighbour in the last groove; with
#: more and no pocket turn, the next layer's end turn would sit too low (it falls when
#: its support is more than 0.85 of the contact distance off: 0.5 + 0.35).
POCKET_OPEN = 0.35
ORTHOCYCLIC_FILL_LIMIT = math.pi / math.sqrt(12.0)  # 0.9069


@dataclass(frozen=True)
class CoilGeometry:
    """Packing of one fiber diameter on one mandrel.

    Parameters
    ----------
    fiber_diameter_m : float
        Nominal coated fiber diameter d, m.
    inner_radius_m : float
        Radius of the winding surface R0, m.
    width_m : float
        Winding width W between the flanges, m.
    flange_height_m : float
        Flange height H above the winding surface, m.
    winding_type : {"orthocyclic", "helical"}
    jog_zone_rad : float
        Orthocyclic jog zone angle, rad.
    """

    fiber_diameter_m: float
    inner_radius_m: float
    width_m: float
    flange_height_m: float
    winding_type: str = "orthocyclic"
    jog_zone_rad: float = math.radians(25.0)

    @classmethod
    def from_spec(cls, spec) -> "CoilGeometry":
        """The geometry of a coil spec (:class:`~fogwind.coil.spec.CoilSpec`), in SI."""
        return cls(
            spec.fiber_diameter_m,
            spec.inner_radius_m,
            spec.width_m,
            spec.flange_height_m,
            spec.winding_type,
            spec.jog_zone_rad,
        )

    @property
    def orthocyclic(self) -> bool:
        """Turns of a layer lie in the grooves of the layer below (else helical, side by side)."""
        return self.winding_type == "orthocyclic"

    @property
    def turns_per_layer_max(self) -> int:
        """N = floor(W/d) (a tiny tolerance keeps W = N d exact)."""
        return int(math.floor(self.width_m / self.fiber_diameter_m + 1e-9))

    @property
    def flange_margin_m(self) -> float:
        """Width left over beside N turns, W - N d, m."""
        return self.width_m - self.turns_per_layer_max * self.fiber_diameter_m

    @property
    def even_layer_pocket(self) -> bool:
        """True if the flange margin lets even orthocyclic layers take an Nth turn at x = W - d/2."""
        return self.orthocyclic and self.flange_margin_m >= POCKET_OPEN * self.fiber_diameter_m - 1e-12

    @property
    def layer_pitch_m(self) -> float:
        """Radial distance between layers: sqrt(3)/2 d (orthocyclic) or d (helical)."""
        return SQRT3_2 * self.fiber_diameter_m if self.orthocyclic else self.fiber_diameter_m

    @property
    def max_layers(self) -> int:
        """Most layers whose outer fiber surface stays within the flange height."""
        free = self.flange_height_m - self.fiber_diameter_m
        if free < -1e-12:
            return 0
        return int(math.floor(free / self.layer_pitch_m + 1e-9)) + 1

    # --- per layer (vectorised over 1-based layer numbers) ---------------------------
    def layer_radius(self, layer) -> np.ndarray:
        """Radius of the fiber centres of ``layer`` (1-based), m."""
        layer = np.asarray(layer)
        return self.inner_radius_m + self.fiber_diameter_m / 2.0 + (layer - 1) * self.layer_pitch_m

    def layer_turns(self, layer) -> np.ndarray:
        """Turns in ``layer``: N, N-1 alternating (orthocyclic) or N (helical, or wide margin)."""
        layer = np.asarray(layer)
        n = self.turns_per_layer_max
        if self.orthocyclic and not self.even_layer_pocket:
            return np.where(layer % 2 == 1, n, n - 1)
        return np.full(layer.shape, n)

    def turn_length(self, radius):
        """Fiber length of one turn at ``radius`` (float or array), m.

        Orthocyclic: the circle plus the extra length of the one-diameter step over the
        jog-zone arc. Helical: one helix turn of pitch d. A float radius is computed with
        ``math`` (fast in per-turn loops), an array with numpy.
        """
        xp = math if np.ndim(radius) == 0 else np
        r = float(radius) if xp is math else np.asarray(radius, dtype=float)
        d = self.fiber_diameter_m
        if self.orthocyclic:
            arc = r * self.jog_zone_rad
            return 2.0 * xp.pi * r + (xp.hypot(arc, d) - arc)
        return xp.hypot(2.0 * xp.pi * r, d)

    def turn_positions(self, layer: int, direction: str = "+x") -> np.ndarray:
        """Axial centres of the turns of ``layer`` in winding order for ``direction``, m.

        Orthocyclic layers sit on the lattice set by layer 1 whichever way they are wound;
        a helical layer packs from the flange it starts at.
        """
        d = self.fiber_diameter_m
        n = int(self.layer_turns(layer))
        if self.orthocyclic and layer % 2 == 0:
            x = d + d * np.arange(self.turns_per_layer_max - 1)
            if self.even_layer_pocket:
                x = np.append(x, self.width_m - d / 2.0)
        else:
            x = d / 2.0 + d * np.arange(n)
        if direction == "+x":
            return x
        return self.width_m - x if not self.orthocyclic else x[::-1]

    def layer_length(self, layer) -> np.ndarray:
        """Fiber in ``layer`` (its turns, no transitions), m."""
        return self.layer_turns(layer) * self.turn_length(self.layer_radius(layer))

    def winding_height(self, layers: int) -> float:
        """Radial height of ``layers`` layers above the winding surface, m."""
        return (layers - 1) * self.layer_pitch_m + self.fiber_diameter_m if layers > 0 else 0.0

    def fill_factor(self, layers: int, turns: int | None = None) -> float:
        """Fiber cross-section / (width x winding height) for ``layers`` layers holding ``turns``
        turns (default: every layer whole)."""
        if layers <= 0:
            return 0.0
        if turns is None:
            turns = int(np.sum(self.layer_turns(np.arange(1, layers + 1))))
        fiber_area = turns * math.pi * self.fiber_diameter_m**2 / 4.0
        return fiber_area / (self.width_m * self.winding_height(layers))

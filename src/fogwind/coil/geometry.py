"""Coil geometry: orthocyclic and helical packing on a flanged mandrel.

Coordinates: ``x`` along the coil axis from the inner face of flange 0 (m), ``r``
radius of a turn's fiber centre (m). Layers are numbered from 1 at the mandrel.

Orthocyclic (REFERENCE.md): layers alternate N and N-1 turns, N = floor(W/d), the
odd layers at x = d/2 + i d, the even ones nested in the grooves at x = d + i d;
layer pitch sqrt(3)/2 d; a turn runs perpendicular to the axis and steps one
diameter inside the jog zone. Helical: N turns per layer, each turn advancing one
diameter along a helix, layers crossing the one below (no nesting), layer pitch d.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

SQRT3_2 = math.sqrt(3.0) / 2.0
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
        """Turns in ``layer``: N, N-1 alternating (orthocyclic) or N (helical)."""
        layer = np.asarray(layer)
        n = self.turns_per_layer_max
        if self.orthocyclic:
            return np.where(layer % 2 == 1, n, n - 1)
        return np.full(layer.shape, n)

    def turn_length(self, radius) -> np.ndarray:
        """Fiber length of one turn at ``radius``, m.

        Orthocyclic: the circle plus the extra length of the one-diameter step over the
        jog-zone arc. Helical: one helix turn of pitch d.
        """
        r = np.asarray(radius, dtype=float)
        d = self.fiber_diameter_m
        if self.orthocyclic:
            arc = r * self.jog_zone_rad
            return 2.0 * np.pi * r + (np.hypot(arc, d) - arc)
        return np.hypot(2.0 * np.pi * r, d)

    def turn_positions(self, layer: int) -> np.ndarray:
        """Axial centres of the turns of ``layer`` in increasing x, m."""
        d = self.fiber_diameter_m
        n = int(self.layer_turns(layer))
        first = d if (self.orthocyclic and layer % 2 == 0) else d / 2.0
        return first + d * np.arange(n)

    def layer_length(self, layer) -> np.ndarray:
        """Fiber in ``layer`` (its turns, no transitions), m."""
        return self.layer_turns(layer) * self.turn_length(self.layer_radius(layer))

    def winding_height(self, layers: int) -> float:
        """Radial height of ``layers`` layers above the winding surface, m."""
        return (layers - 1) * self.layer_pitch_m + self.fiber_diameter_m if layers > 0 else 0.0

    def fill_factor(self, layers: int) -> float:
        """Fiber cross-section / (width x winding height) for ``layers`` full layers."""
        if layers <= 0:
            return 0.0
        turns = int(np.sum(self.layer_turns(np.arange(1, layers + 1))))
        fiber_area = turns * math.pi * self.fiber_diameter_m**2 / 4.0
        return fiber_area / (self.width_m * self.winding_height(layers))

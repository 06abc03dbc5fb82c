"""Winding tension as a function of the pack: a profile by layer or by radius.

Some manufacturers wind the inner layers at a higher tension than the outer ones, so the
layers wound later do not crush the ones under them (or the other way round). A coil
spec states it in ``[winding.tension_profile]``::

    [winding.tension_profile]
    by = "layer"                       # or "radius_mm": the layer's fiber radius [mm]
    points = [[1, 8.0], [35, 5.0]]     # (layer or radius, tension [gf]) pairs

The tension at a layer is the points' piecewise-linear interpolation at its index (or
radius), held at the first and last points' tensions outside them. The compiler writes
a ``set_tension`` of the layer's paying unit before every layer whose tension differs
from that unit's set point, so the program states each change and the loops hold it
(the twin ramps an ACTIVE unit's set point at rest, :meth:`fogwind.machine.twin.Twin.set_tension`).
"""

from __future__ import annotations

from typing import Any, Iterable, Literal

import numpy as np
from pydantic import Field, field_validator

from fogwind import units
from fogwind.config import StrictModel

TENSION_MAX_G = 100.0   # as winding.tension_g


class TensionProfileSpec(StrictModel):
    """``[winding.tension_profile]``: the set tension [gf] along the pack."""

    by: Literal["layer", "radius_mm"] = Field(
        description="what the points' first numbers are: the layer index (1 = innermost) or the layer's fiber radius, mm")
    points: list[tuple[float, float]] = Field(
        min_length=1, description="(layer or radius, tension gf) pairs, in increasing layer or radius; "
                                  "linear between them, held outside")

    @field_validator("points")
    @classmethod
    def _increasing_and_in_range(cls, points: list[tuple[float, float]]) -> list[tuple[float, float]]:
        for i, (x, g) in enumerate(points):
            if not (np.isfinite(x) and np.isfinite(g)):
                raise ValueError(f"point {i + 1} ({x:g}, {g:g}): must be finite numbers")
            if not 0.0 < g <= TENSION_MAX_G:
                raise ValueError(f"point {i + 1}: tension {g:g} g must lie in (0, {TENSION_MAX_G:g}] g")
            if i and x <= points[i - 1][0]:
                raise ValueError(f"point {i + 1}: {x:g} does not increase on point {i} ({points[i - 1][0]:g}); "
                                 "list the points in increasing layer or radius")
        return points

    def tension_g(self, layer_index: int, radius_m: float) -> float:
        """The set tension [gf] of the layer ``layer_index`` (1-based) at fiber radius ``radius_m`` [m]."""
        x = float(layer_index) if self.by == "layer" else units.m_to_mm(radius_m)
        xs, gs = zip(*self.points)
        return float(np.interp(x, xs, gs))


def layer_tensions_g(profile: TensionProfileSpec | None, layers: Iterable[Any],
                     decimals: int = 3) -> tuple[tuple[int, float], ...]:
    """``((layer index, set tension [gf]), ...)`` of plan ``layers`` (each with ``index`` and
    ``radius_m``), rounded to ``decimals`` as the program writes them; empty without a profile."""
    if profile is None:
        return ()
    return tuple((int(layer.index), round(profile.tension_g(layer.index, layer.radius_m), decimals))
                 for layer in layers)

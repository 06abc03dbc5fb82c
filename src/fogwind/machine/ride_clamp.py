"""The two ride clamps: a DC motor and lead screw close a quasi-kinematic coupling that
locks an inactive supply unit to the main shaft (thesis 3).

The unit clamps at a height that grows with the coil (its guide wheel stays above the
coil surface); the PCB's vertical copper lines keep the spring probes in contact over
``[pcb_min_mm, pcb_max_mm]`` of clamping height. Each clamp holds one unit.
"""

from __future__ import annotations

from fogwind import units
from fogwind.machine.params import RideClampParams


class RideClamp:
    """One ride clamp, numbered 1 or 2 (slip ring 1 or 2).

    Attributes
    ----------
    closed : bool
        The lead screw has closed the coupling.
    unit : str or None
        The unit held (``"A"``/``"B"``) while closed.
    height : float
        Clamping height of the held unit [m] (radius of its guide wheel tip).
    """

    def __init__(self, index: int, params: RideClampParams):
        self.index = index
        self.params = params
        self.center_x = units.mm_to_m(params.center_x_mm[index - 1])
        self.half_width = units.mm_to_m(params.half_width_mm)
        self.hub_radius = units.mm_to_m(params.hub_radius_mm)
        self.stroke_time_s = params.stroke_time_s
        self.closed = False
        self.unit: str | None = None
        self.height = 0.0

    def dock_height(self, coil_radius: float) -> float:
        """Clamping height for the current coil radius [m]."""
        return coil_radius + units.mm_to_m(self.params.dock_offset_mm)

    def height_reason(self, coil_radius: float) -> str | None:
        """Why the unit cannot be clamped at this coil radius (out of PCB contact), or None."""
        h = units.m_to_mm(self.dock_height(coil_radius))
        lo, hi = self.params.pcb_min_mm, self.params.pcb_max_mm
        if not lo <= h <= hi:
            return f"clamping height {h:.1f} mm outside the PCB contact range [{lo:.0f}, {hi:.0f}] mm"
        return None

    def close(self, unit: str, coil_radius: float) -> float:
        """Close on ``unit``; returns the time it took [s]."""
        self.closed, self.unit, self.height = True, unit, self.dock_height(coil_radius)
        return self.stroke_time_s

    def reseat(self, coil_radius: float) -> None:
        """The held unit at the clamping height of a newly mounted spool's coil radius [m]."""
        self.height = self.dock_height(coil_radius)

    def open(self) -> float:
        """Open the clamp; returns its stroke time [s]."""
        self.closed, self.unit = False, None
        return self.stroke_time_s

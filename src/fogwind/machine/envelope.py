"""What the machine lets a program do, in one place: its spool, and its speed and acceleration range.

The static checker (:mod:`fogwind.program.checker`, through :mod:`fogwind.program.machine_check`)
and the compiler's speed choice (``fogwind program``) ask this module; the twin's dry
run refuses the same commands because the limits behind it are the same functions of
:mod:`fogwind.machine.wind_limits` (``max_wind_speed_dps``, ``max_shaft_accel_dps2``,
``spool_side_floor_g``). This is the only module outside the machine's own that calls
them, so what is behind them can change without the checker and the dry run disagreeing.

Radii are of the fiber's centre [m]; speeds in dps, accelerations in dps^2, tensions in
gram-force.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from fogwind import units


@dataclass(frozen=True)
class MachineEnvelope:
    """The mounted machine as the checker sees it.

    ``hub_radius_m``/``flange_radius_m``/``half_width_m``: the machine file's product spool
    (a program's ``spool`` command mounts another); ``set_tension_g``: the set point a unit
    has until ``set_tension``; ``shaft_max_speed_dps``/``shaft_max_accel_dps2``: the main
    shaft's own limits.
    """

    hub_radius_m: float
    flange_radius_m: float
    half_width_m: float
    set_tension_g: float
    shaft_max_speed_dps: float
    shaft_max_accel_dps2: float
    tension: Any  # fogwind.machine.params.TensionParams
    unit_model: Any  # fogwind.tension.unit_model.SupplyUnitModel: what the twin winds with

    def max_speed_dps(self, radius_m: float, set_tension_g: float) -> float:
        """Largest shaft speed the dry run accepts with fiber landing at ``radius_m`` at ``set_tension_g``."""
        from fogwind.machine import wind_limits

        return min(self.shaft_max_speed_dps,
                   wind_limits.max_wind_speed_dps(self.unit_model, radius_m, set_tension_g, self.tension))

    def max_accel_dps2(self, radius_m: float, speed_dps: float, set_tension_g: float) -> float:
        """Largest shaft acceleration the dry run accepts at fiber radius ``radius_m`` winding
        at ``speed_dps`` with ``set_tension_g`` (the transients the unit model's loops hold)."""
        from fogwind.machine import wind_limits

        return wind_limits.max_shaft_accel_dps2(self.unit_model, radius_m, speed_dps, set_tension_g, self.tension,
                                                self.shaft_max_accel_dps2)

    def spool_side_floor_g(self) -> float:
        """Least steady spool-side tension a wind may leave [gf]."""
        from fogwind.machine import wind_limits

        return wind_limits.spool_side_floor_g(self.tension)


def machine_envelope(params: Any = None, unit_model: Any = None) -> MachineEnvelope:
    """The envelope of ``params`` (a :class:`~fogwind.machine.params.MachineParams`; default
    the shipped machine) with ``unit_model`` (default the shipped model's machine profile)."""
    from fogwind.machine.params import load_machine_params
    from fogwind.tension.unit_model import load_unit_model

    p = params or load_machine_params()
    return MachineEnvelope(hub_radius_m=units.mm_to_m(p.shaft.hub_radius_mm),
                           flange_radius_m=units.mm_to_m(p.shaft.flange_radius_mm),
                           half_width_m=units.mm_to_m(p.shaft.spool_half_width_mm),
                           set_tension_g=p.tension.set_tension_g,
                           shaft_max_speed_dps=p.shaft.max_speed_dps,
                           shaft_max_accel_dps2=p.shaft.max_accel_dps2,
                           tension=p.tension, unit_model=unit_model if unit_model is not None else load_unit_model())

"""How fast the tension system lets the shaft wind at a coil radius: speed and acceleration.

**Speed: the dancer pulley's drag** (thesis 4.1, the lumped model).

In steady winding at fiber speed ``F_p`` [m/s] the dancer pulley (radius ``r_d`` [m],
viscous friction ``B_rd`` [N m s]) turns at ``w_d = F_p / r_d``; its drag torque
``B_rd w_d`` is carried by the tension difference across it, ``r_d (T2 - T1)``. The
load cell side (segment 2) is held at the set point ``T``, so the spool side
(segment 1) is left with

    T1 = T - B_rd F_p / r_d^2                                   [N]

Winding needs the steady ``T1`` at least ``T_floor = min_tension_g +
pulley_drag_margin_g`` (slack at ``min_tension_g``; the margin is the room the ripple
needs: on the kernel, segment 1 dips 1.1-1.4 g below its steady value while winding at
25-35 mm/s), so the largest fiber speed is

    F_max = (T - T_floor) r_d^2 / B_rd                          [m/s]

and at fiber radius ``r`` [m] the largest shaft speed is ``w_max = F_max / r`` [rad/s].
With the chapter-4 plant (``B_rd = 2e-4 N m s``, ``r_d = 0.5 in``), a 6 g set point and a
2.0 g floor (0.5 g + 1.5 g): ``F_max = 31.6 mm/s``, i.e. 141.6 dps on the 12.8 mm
calibration hub, 38.2 dps on the example coil's 47.5 mm mandrel and 34.8 dps at its
outer layer (52.0 mm).

**Acceleration: the fiber's.** Starting, stopping and the jog zone's slow-down change
the fiber speed at ``a_f = r alpha``; the supply spool (``J_s``) must follow through
loop 1, and until it does segment 1 carries the difference. The loops are tuned and
tested on the 12.8 mm calibration hub at the thesis's 480 dps^2, i.e. ``a_f`` = 107
mm/s^2; on the 52 mm outer layer of the example coil the same shaft acceleration is
436 mm/s^2, and a wind restarted right after the previous layer's stop took segment 1 to
0 g on the kernel (240 dps^2: 0 g as well; 120-160 dps^2: >= 0.97 g, like the hub at
480). So the shaft acceleration is limited to keep ``a_f <= max_fiber_accel_mm_s2``
(machine file ``[tension]``, 130 mm/s^2: the thesis's 480 dps^2 up to 15.5 mm radius):
``alpha_max = min(shaft limit, a_max / r)``, 143 dps^2 at 52.0 mm.
"""

from __future__ import annotations

from fogwind import units
from fogwind.machine.params import TensionParams


def _plant():
    from fogwind.machine.tension_link import chapter4_calibration

    return chapter4_calibration()[0]


def drag_g(fiber_speed_m_s: float) -> float:
    """Tension the pulley drag takes from the spool-side segment at ``fiber_speed_m_s`` [gf]."""
    plant = _plant()
    return units.n_to_gf(plant.B_rd * fiber_speed_m_s / plant.r_d**2)


def spool_side_floor_g(tension: TensionParams) -> float:
    """Least steady spool-side tension a wind may leave: slack + margin [gf]."""
    return tension.min_tension_g + tension.pulley_drag_margin_g


def max_fiber_speed(set_tension_g: float, tension: TensionParams) -> float:
    """Largest steady fiber speed that keeps the spool side at its floor [m/s] (0 if none)."""
    plant = _plant()
    room_n = units.gf_to_n(set_tension_g - spool_side_floor_g(tension))
    return max(room_n, 0.0) * plant.r_d**2 / plant.B_rd


def max_wind_speed_dps(radius_m: float, set_tension_g: float, tension: TensionParams) -> float:
    """Largest shaft speed [dps] for fiber landing at ``radius_m`` [m] at ``set_tension_g`` [gf]."""
    return units.rads_to_dps(max_fiber_speed(set_tension_g, tension) / radius_m)


def max_shaft_accel_dps2(radius_m: float, tension: TensionParams, shaft_max_dps2: float) -> float:
    """Largest shaft acceleration [dps^2] that keeps the fiber's at fiber radius ``radius_m``
    [m] within ``max_fiber_accel_mm_s2`` (and within the shaft's own ``shaft_max_dps2``)."""
    return min(shaft_max_dps2, units.rads_to_dps(units.mm_to_m(tension.max_fiber_accel_mm_s2) / radius_m))

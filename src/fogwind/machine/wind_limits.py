"""How fast the tension system lets the shaft wind at a coil radius: speed and acceleration.

Both limits come from the supply-unit model the twin runs
(:class:`~fogwind.tension.unit_model.SupplyUnitModel`), so a model with other parameters
has other limits; none is a number set by hand.

**Speed: the dancer pulley's drag.** In steady winding at fiber speed ``F_p`` [m/s] the
dancer pulley (radius ``r_d`` [m], viscous friction ``B_rd`` [N m s]) turns at ``w_d =
F_p / r_d``; its drag torque ``B_rd w_d`` is carried by the tension difference across it,
``r_d (T2 - T1)``. The load-cell side (segment 2) is held at the set point ``T``, so the
spool side (segment 1) is left with ``T1 = T - B_rd F_p / r_d^2`` and winding needs
``T1 >= T_floor = min_tension_g + spool_side_margin_g``:

    F_max = (T - T_floor) r_d^2 / B_rd                          [m/s]

With the thesis plant as its printed state matrix places the drag (``B_rd = 2e-4 r_d^2``,
a bearing-mounted idler) this is 196 m/s at 6 g: no limit a winder reaches. (Read as a
rotational drag of 2e-4 N m s at the pulley, the same formula gave 31.6 mm/s and kept the
example coil at 34 dps; see the unit-model docs.)

**Acceleration: the transients the loops hold.** Starting, stopping and the jog zone's
slow-down change the fiber speed at ``a_f = r alpha``; until loop 1 has the supply spool
in step the dancer moves and the tension dips or rises. :func:`max_fiber_accel` finds, on
the model's own closed loop (the compiled kernel, friction on, the machine's disturbances
off), the largest ``a_f`` for which a start from rest to the wind's fiber speed, a second
at speed and a stop keep the spool-side tension at or above ``T_floor`` and the dancer
clear of the spring probe and the lower end stop by :data:`DANCER_MARGIN_M`; bisection on
``a_f``, cached per model, set tension and fiber speed.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from fogwind import units
from fogwind.machine.params import TensionParams
from fogwind.tension.unit_model import SupplyUnitModel

DANCER_MARGIN_M = 1e-3      # the transient keeps the dancer this far from the probe and the lower stop
HOLD_AT_SPEED_S = 1.0       # time at speed between the start and the stop of the test profile
ACCEL_SEARCH_M_S2 = (0.01, 20.0)   # bisection bracket of the fiber acceleration [m/s^2]


def drag_g(model: SupplyUnitModel, fiber_speed_m_s: float) -> float:
    """Tension the pulley drag takes from the spool-side segment at ``fiber_speed_m_s`` [gf]."""
    plant = model.plant
    return units.n_to_gf(plant.B_rd * fiber_speed_m_s / plant.r_d**2)


def spool_side_floor_g(tension: TensionParams) -> float:
    """Least spool-side tension a wind may leave: slack + margin [gf]."""
    return tension.min_tension_g + tension.spool_side_margin_g


def max_fiber_speed(model: SupplyUnitModel, set_tension_g: float, tension: TensionParams) -> float:
    """Largest steady fiber speed that keeps the spool side at its floor [m/s] (0 if none)."""
    plant = model.plant
    room_n = units.gf_to_n(set_tension_g - spool_side_floor_g(tension))
    if plant.B_rd <= 0.0:
        return math.inf if room_n > 0 else 0.0
    return max(room_n, 0.0) * plant.r_d**2 / plant.B_rd


def max_wind_speed_dps(model: SupplyUnitModel, radius_m: float, set_tension_g: float, tension: TensionParams) -> float:
    """Largest shaft speed [dps] for fiber landing at ``radius_m`` [m] at ``set_tension_g`` [gf]."""
    return units.rads_to_dps(max_fiber_speed(model, set_tension_g, tension) / radius_m)


def start_stop_extremes(model: SupplyUnitModel, set_tension_g: float, fiber_speed_m_s: float,
                        fiber_accel_m_s2: float) -> tuple[float, float, float]:
    """Start from rest to ``fiber_speed_m_s`` at ``fiber_accel_m_s2``, hold, stop: the
    lowest spool-side tension [gf] and the dancer's highest (most negative) and lowest
    position [m] on the model's closed loop (ACTIVE, friction on, no machine disturbance)."""
    from fogwind.tension import kernel as K

    plant, cfg = model.plant, model.controller
    dt = cfg.dt
    ramp = fiber_speed_m_s / fiber_accel_m_s2
    n_ramp = max(1, int(math.ceil(ramp / dt)))
    n_hold = int(round(HOLD_AT_SPEED_S / dt))
    rest = int(round(0.2 / dt))
    up = np.minimum(np.arange(1, n_ramp + 1) * fiber_accel_m_s2 * dt, fiber_speed_m_s)
    f_p = np.concatenate([np.zeros(rest), up, np.full(n_hold, fiber_speed_m_s), up[::-1] - up[0], np.zeros(n_hold)])
    t_set = units.gf_to_n(set_tension_g)
    c = K.controller_array(cfg, plant, tension_limit_N=2.0, decimation=1)
    x = K.initial_state(plant, t_set, 0.0, gain1=cfg.gain1)
    out = K.output_buffer(f_p.shape[0], 1)
    flags = K.settings_array(tension_set_N=t_set)
    rows, diverged = K.step_closed_loop(x, plant.to_array(), c, flags, f_p, np.zeros_like(f_p), np.zeros_like(f_p), out)
    if diverged >= 0:
        return -math.inf, -math.inf, math.inf
    rec = out[:rows]
    return units.n_to_gf(float(rec[:, K.O_T1].min())), float(rec[:, K.O_XD].min()), float(rec[:, K.O_XD].max())


@functools.lru_cache(maxsize=256)
def _max_fiber_accel(model_json: str, set_tension_g: float, fiber_speed_m_s: float, floor_g: float) -> float:
    model = SupplyUnitModel.model_validate_json(model_json)
    plant = model.plant
    x_up = plant.probe_position + DANCER_MARGIN_M        # the probe is above (negative)
    x_down = plant.travel_max - DANCER_MARGIN_M

    def holds(a: float) -> bool:
        t1, lo, hi = start_stop_extremes(model, set_tension_g, fiber_speed_m_s, a)
        return t1 >= floor_g and lo >= x_up and hi <= x_down

    lo, hi = ACCEL_SEARCH_M_S2
    if holds(hi):
        return hi
    if not holds(lo):
        return 0.0
    for _ in range(30):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if holds(mid) else (lo, mid)
        if hi / lo < 1.01:
            break
    return lo


def max_fiber_accel(model: SupplyUnitModel, set_tension_g: float, fiber_speed_m_s: float,
                    tension: TensionParams) -> float:
    """Largest fiber acceleration [m/s^2] the loops hold at ``set_tension_g`` [gf] winding at
    ``fiber_speed_m_s`` [m/s] (module docstring); 0 if not even the bracket's low end."""
    fast = model.without_disturbances()
    return _max_fiber_accel(fast.model_dump_json(), round(float(set_tension_g), 6), round(float(fiber_speed_m_s), 6),
                            spool_side_floor_g(tension))


def max_shaft_accel_dps2(model: SupplyUnitModel, radius_m: float, speed_dps: float, set_tension_g: float,
                         tension: TensionParams, shaft_max_dps2: float) -> float:
    """Largest shaft acceleration [dps^2] at fiber radius ``radius_m`` [m] winding at
    ``speed_dps``: the model's :func:`max_fiber_accel` over the radius, within the shaft's
    own ``shaft_max_dps2``."""
    v = units.dps_to_rads(speed_dps) * radius_m
    a = max_fiber_accel(model, set_tension_g, v, tension)
    return min(shaft_max_dps2, units.rads_to_dps(a / radius_m))

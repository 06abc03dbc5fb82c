"""The main shaft (theta): product spool, coil build-up and the wind speed profile.

Angles in rad, rates in rad/s inside; the shaft turns in the positive sense when
winding (the product-spool rotation sense of Fig. 2.1 is the ``sense`` sign).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from fogwind import units
from fogwind.machine.params import ShaftParams


@njit(cache=True)
def _speed_profile(total, v_fast, v_slow, z_start, z_end, accel, dt, theta0):
    """Shaft rate samples [rad/s] at period ``dt`` for a rest-to-rest wind of ``total`` rad.

    The slow zone ``[z_start, z_end)`` (rad within each revolution, measured from the
    angle ``theta0`` of the wind's start + the absolute shaft angle) is crossed at
    ``v_slow``; elsewhere the target is ``v_fast``. The speed tracks the lowest of the
    target, the braking curve to the next slow zone and the braking curve to the end,
    rate-limited to ``accel``.
    """
    two_pi = 2.0 * math.pi
    n_max = int((total / max(v_slow, 1e-9) + 4.0 * v_fast / accel) / dt) + 16
    out = np.empty(n_max)
    theta = 0.0
    v = 0.0
    n = 0
    has_zone = z_end > z_start and v_slow < v_fast
    while theta < total and n < n_max:
        a_abs = (theta0 + theta) % two_pi
        target = v_fast
        if has_zone:
            if z_start <= a_abs < z_end:
                target = v_slow
            else:
                # look one step ahead so the speed is down to v_slow at the zone entry
                d_zone = (z_start - a_abs) % two_pi - v * dt
                if theta + d_zone < total:
                    vb = math.sqrt(v_slow * v_slow + 2.0 * accel * max(d_zone, 0.0))
                    if vb < target:
                        target = vb
        v_end = math.sqrt(2.0 * accel * max(total - theta, 0.0))
        if v_end < target:
            target = v_end
        if target > v + accel * dt:
            v = v + accel * dt
        elif target < v - accel * dt:
            v = v - accel * dt
        else:
            v = target
        if v <= 0.0:
            v = min(accel * dt, v_end) if total - theta > 0.0 else 0.0
            if v <= 0.0:
                break
        step = v * dt
        if theta + step > total:
            v = (total - theta) / dt
            step = total - theta
        out[n] = v
        theta += step
        n += 1
    return out[:n]


class Shaft:
    """Main shaft state and limits.

    Attributes
    ----------
    angle : float
        Shaft angle [rad], unbounded (counts turns).
    speed : float
        Current rate [rad/s]; 0 at rest (all actions end at rest).
    coil_build : float
        Radial thickness of the fiber wound so far [m]; the clamping height grows with it.
    hub_radius, flange_radius, half_width : float
        The product spool on the shaft [m]: winding-surface radius, flange radius and
        half the distance between the flanges (x = 0 is the spool's mid-plane: flange 1's
        face at ``-half_width``, flange 2's at ``+half_width``). The machine file's spool
        until a coil's own is mounted (:meth:`mount`).
    """

    def __init__(self, params: ShaftParams):
        self.params = params
        self.max_speed = units.dps_to_rads(params.max_speed_dps)
        self.max_accel = units.dps_to_rads(params.max_accel_dps2)
        self.hub_radius = units.mm_to_m(params.hub_radius_mm)
        self.flange_radius = units.mm_to_m(params.flange_radius_mm)
        self.half_width = units.mm_to_m(params.spool_half_width_mm)
        self.angle = 0.0
        self.speed = 0.0
        self.coil_build = 0.0
        self.stopped_by_brake = True

    def mount(self, hub_radius: float, flange_radius: float, half_width: float | None = None) -> None:
        """Put a product spool with this hub and flange radius and half width between the
        flanges [m] on the shaft (empty: no build; ``half_width`` None: keep the present one)."""
        self.hub_radius, self.flange_radius = float(hub_radius), float(flange_radius)
        if half_width is not None:
            self.half_width = float(half_width)
        self.coil_build = 0.0

    def spool(self) -> dict[str, float]:
        """The mounted spool [m] (checkpoints keep it)."""
        return {"hub_radius": self.hub_radius, "flange_radius": self.flange_radius, "half_width": self.half_width}

    @property
    def coil_radius(self) -> float:
        """Outer radius of the coil: where the fiber lands [m]."""
        return self.hub_radius + self.coil_build

    @property
    def turning(self) -> bool:
        """The shaft is turning (its commanded speed is not zero)."""
        return self.speed != 0.0

    def speed_profile(self, angle: float, speed: float, accel: float, dt: float,
                      slow_zone: tuple[float, float, float] | None = None) -> np.ndarray:
        """Rate samples [rad/s] for a rest-to-rest wind of ``angle`` rad (see module)."""
        if angle <= 0.0:
            return np.zeros(0)
        z0, z1, v_slow = slow_zone if slow_zone is not None else (0.0, 0.0, speed)
        return _speed_profile(float(angle), float(speed), float(v_slow), float(z0), float(z1),
                              float(accel), float(dt), float(self.angle % (2 * math.pi)))

    def stop_time(self) -> float:
        """Controlled stop at max deceleration from the current speed [s]."""
        return abs(self.speed) / self.max_accel

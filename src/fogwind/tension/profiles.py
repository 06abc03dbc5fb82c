"""Product-spool (theta axis) speed profiles of thesis 4.1.3: the disturbance input.

The product spool rests ``rest_s``, then accelerates at the limit to the winding
speed. With a slow zone it decelerates (at the same limit) so that it enters the jog
zone at the slow speed, crosses the ``jog_zone_deg`` wide zone slowly, and accelerates
back after leaving it, once per revolution. The fiber speed the supply unit sees is
the angular speed times the current winding (mandrel) radius.

Angles: the spool starts at ``theta = 0`` at rest; the jog zone spans
``[jog_start_deg, jog_start_deg + jog_zone_deg]`` modulo 360 degrees.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from pydantic import Field, model_validator

from fogwind import units
from fogwind.config import StrictModel


class SpeedProfile(StrictModel):
    """Product-spool speed profile (thesis defaults: 480 dps^2, 90 dps, slow zone 30 dps)."""

    rest_s: float = Field(1.0, ge=0, description="time at rest before the start [s]")
    accel_dps2: float = Field(480.0, gt=0, description="acceleration and deceleration limit [deg/s^2]")
    speed_dps: float = Field(90.0, ge=0, description="winding speed [deg/s]")
    slow_zone: bool = Field(False, description="slow down over the jog zone once per revolution")
    slow_speed_dps: float = Field(30.0, gt=0, description="speed inside the jog zone [deg/s]")
    jog_start_deg: float = Field(150.0, description="angle where the jog zone begins [deg]")
    jog_zone_deg: float = Field(30.0, gt=0, lt=360, description="jog-zone width [deg] (thesis: 15-40)")
    winding_radius_m: float = Field(0.012, gt=0, description="mandrel / current winding radius [m]")

    @model_validator(mode="after")
    def _slow_below_wind(self):
        if self.slow_zone and self.slow_speed_dps > self.speed_dps:
            raise ValueError(f"slow_speed_dps ({self.slow_speed_dps}) must not exceed speed_dps ({self.speed_dps})")
        return self

    def angular_speed(self, n_steps: int, dt: float, *, start_step: int = 0,
                      start: tuple[float, float] = (0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
        """``(theta [rad], omega [rad/s])`` at the ``n_steps`` control instants ``k dt``.

        The speed command is rate limited to the acceleration limit; before a jog zone
        it follows the braking curve ``sqrt(w_slow^2 + 2 a d)`` (``d`` the angle left to
        the zone) so the zone is entered at the slow speed.

        Resumable block by block: the profile's state at an instant is its own sample, so
        ``start_step=k0, start=(theta[k0], omega[k0])`` continues a run at step ``k0``
        with exactly the samples the one-shot run has there (generate one sample more per
        block and resume from it).
        """
        return _angular_profile(n_steps, dt, self.rest_s, units.deg_to_rad(self.accel_dps2),
                                units.dps_to_rads(self.speed_dps), self.slow_zone, units.dps_to_rads(self.slow_speed_dps),
                                units.deg_to_rad(self.jog_start_deg) % (2 * math.pi), units.deg_to_rad(self.jog_zone_deg),
                                start_step, float(start[0]), float(start[1]))

    def fiber_speed(self, n_steps: int, dt: float) -> np.ndarray:
        """Product fiber velocity ``F_p`` [m/s] at the control instants (ZOH per period)."""
        return self.angular_speed(n_steps, dt)[1] * self.winding_radius_m


def theta_command(theta: np.ndarray, omega: np.ndarray, dt: float, axis_inertia: float,
                  axis_viscous: float = 0.0, unbalance_torque_Nm: float = 0.0) -> np.ndarray:
    """Theta-axis motor torque command [N m] that executes the profile.

    ``u = J_theta alpha + B_theta omega + U sin(theta)``: inertia, viscous friction and
    the ride-clamp unbalance (thesis 4.3.3: a low-frequency sinusoid). The command for
    period ``k`` produces the acceleration from ``omega[k]`` to ``omega[k+1]``.
    """
    alpha = np.zeros_like(omega)
    alpha[:-1] = np.diff(omega) / dt
    return axis_inertia * alpha + axis_viscous * omega + unbalance_torque_Nm * np.sin(theta)


@njit(cache=True)
def _angular_profile(n_steps, dt, rest_s, a, w_wind, slow_zone, w_slow, start, width, k0, th0, w0):
    """Compiled loop of :meth:`SpeedProfile.angular_speed` (angles in rad, speeds in rad/s),
    from step ``k0`` at angle ``th0`` and speed ``w0``."""
    theta = np.zeros(n_steps)
    omega = np.zeros(n_steps)
    th, w = th0, w0
    dw = a * dt
    two_pi = 2.0 * math.pi
    for i in range(n_steps):
        k = k0 + i
        theta[i], omega[i] = th, w
        if k * dt < rest_s:
            target = 0.0
        elif slow_zone:
            rel = (th - start) % two_pi  # angle past the zone start
            if rel <= width:
                target = w_slow
            else:
                d = two_pi - rel  # angle left to the next zone start
                target = min(w_wind, math.sqrt(w_slow * w_slow + 2.0 * a * max(d - w * dt, 0.0)))
        else:
            target = w_wind
        w_next = min(max(target, w - dw), w + dw)
        th += 0.5 * (w + w_next) * dt
        w = w_next
    return theta, omega

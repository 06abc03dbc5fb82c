"""The product-spool (theta) axis of the section-4.3 experiments: a PD position servo
executing the speed profile against the ride-clamp unbalance ``U sin(theta + phi)``.

It gives the actual shaft motion (so the fiber speed the supply unit sees) and the
motor command, which is what the thesis's analog feedforward used (thesis 4.3.3: the
command "is proportional to the acceleration of the product spool" - plus whatever the
servo spends against the unbalance). Angles in rad, speeds in rad/s, torque in N m,
positive in the winding sense. Parameters: ``[theta_axis]`` of ``sensors.toml``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from fogwind.analysis.sensors import SensorCalibration


@njit(cache=True)
def _theta_servo(theta_ref, omega_ref, dt, J, B, U, phi, kp, kd):  # pragma: no cover - compiled
    n = theta_ref.size
    th = np.empty(n)
    om = np.empty(n)
    u = np.empty(n)
    x, v = theta_ref[0], omega_ref[0]
    for k in range(n):
        th[k] = x
        om[k] = v
        a_ref = (omega_ref[k + 1] - omega_ref[k]) / dt if k + 1 < n else 0.0
        cmd = J * a_ref + B * omega_ref[k] + kp * (theta_ref[k] - x) + kd * (omega_ref[k] - v)
        u[k] = cmd
        acc = (cmd - B * v - U * np.sin(x + phi)) / J
        v += acc * dt  # semi-implicit Euler: stable for bandwidths far below 1/dt
        x += v * dt
    return th, om, u


def theta_axis(cal: SensorCalibration, theta_ref: np.ndarray, omega_ref: np.ndarray,
               dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The product-spool axis following a profile against the ride-clamp unbalance.

    PD position servo (bandwidth ``servo_bandwidth_hz``, critically damped) plus the
    model feedforward ``J alpha_ref + B omega_ref``; the load torque is
    ``U sin(theta + phi)``.

    Returns
    -------
    theta [rad], omega [rad/s], command [N m] per step. The command carries the
    unbalance the servo fights: ``command / J`` is the acceleration estimate the
    thesis's analog feedforward used (thesis 4.3.3).
    """
    ax = cal.theta_axis
    wn = 2 * np.pi * ax.servo_bandwidth_hz
    kp = ax.inertia_kgm2 * wn**2
    kd = 2.0 * ax.inertia_kgm2 * wn
    return _theta_servo(np.asarray(theta_ref, float), np.asarray(omega_ref, float), float(dt), ax.inertia_kgm2,
                        ax.viscous_Nms, ax.unbalance_Nm, np.deg2rad(ax.unbalance_phase_deg), kp, kd)

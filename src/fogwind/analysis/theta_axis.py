"""The product-spool (theta) axis of the section-4.3 experiments: a PD position servo
executing the speed profile against the ride-clamp unbalance ``U sin(theta + phi)``.

Rigid without ``[shaft_mode]``; with it (mechanism A, the shipped calibration) it
is two inertias: the motor (encoder, servo) and the mandrel side, coupled by the main
shaft's torsional spring and damper; the unbalance and the spinning shaft's torque
excitation act on the mandrel side, and the returned motion is the mandrel's. The
servo's derivative (velocity) term is sampled with the position term at the control
rate, or (``velocity_loop = "analog"``, the shipped calibration) the drive's own fast
velocity loop, integrated with the mechanics; held stiff, it makes the mandrel ring on
the shaft: the closed-loop 59.62 Hz resonance (:mod:`fogwind.analysis.mechanism_a`).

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


#: integration substeps per control period of the two-inertia axis (its torsional mode
#: up to ~200 Hz stays far inside the semi-implicit Euler step's accuracy)
TWO_MASS_SUBSTEPS = 20


@njit(cache=True)
def _theta_servo_two_mass(theta_ref, omega_ref, dt, J, Jm, kt, ct, B, U, phi, kp, kd, torque,
                          nsub, analog_velocity):  # pragma: no cover - compiled
    n = theta_ref.size
    Jl = J - Jm
    th = np.empty(n)
    om = np.empty(n)
    u = np.empty(n)
    xm, vm, xl, vl = theta_ref[0], omega_ref[0], theta_ref[0], omega_ref[0]
    h = dt / nsub
    for k in range(n):
        th[k] = xl
        om[k] = vl
        a_ref = (omega_ref[k + 1] - omega_ref[k]) / dt if k + 1 < n else 0.0
        held = J * a_ref + B * omega_ref[k] + kp * (theta_ref[k] - xm)
        if analog_velocity:
            u[k] = held + kd * (omega_ref[k] - vm)  # the command as sampled at the period's start
        else:
            held += kd * (omega_ref[k] - vm)
            u[k] = held  # held over the period (the servo samples at the control rate)
        for _ in range(nsub):
            cmd = held + kd * (omega_ref[k] - vm) if analog_velocity else held
            shaft = kt * (xm - xl) + ct * (vm - vl)
            vm += (cmd - B * vm - shaft) / Jm * h
            vl += (shaft - U * np.sin(xl + phi) + torque[k]) / Jl * h
            xm += vm * h
            xl += vl * h
    return th, om, u


def shaft_stiffness(J: float, Jm: float, mode_hz: float) -> float:
    """Torsional stiffness [N m/rad] giving the two-inertia shaft the free frequency ``mode_hz``."""
    return (2 * np.pi * mode_hz) ** 2 * Jm * (J - Jm) / J


def theta_axis(cal: SensorCalibration, theta_ref: np.ndarray, omega_ref: np.ndarray,
               dt: float, torque: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The product-spool axis following a profile against the ride-clamp unbalance.

    PD servo ``kp = J w**2``, ``kd = 2 zeta J w`` (``w`` from ``servo_bandwidth_hz``,
    ``zeta`` = ``servo_damping_ratio``, 1 = critically damped rigid axis) plus the
    model feedforward ``J alpha_ref + B omega_ref``; the load torque is
    ``U sin(theta + phi)``; ``torque`` [N m] per step is an extra load torque (mechanism
    A's shaft excitation, on the mandrel side of a ``[shaft_mode]`` axis).

    Returns
    -------
    theta [rad], omega [rad/s], command [N m] per step. The command carries the
    unbalance the servo fights: ``command / J`` is the acceleration estimate the
    thesis's analog feedforward used (thesis 4.3.3).
    """
    ax = cal.theta_axis
    wn = 2 * np.pi * ax.servo_bandwidth_hz
    kp = ax.inertia_kgm2 * wn**2
    kd = 2.0 * ax.servo_damping_ratio * ax.inertia_kgm2 * wn
    sm = cal.shaft_mode
    if sm is not None:
        from fogwind.errors import InputError

        J, Jm = ax.inertia_kgm2, sm.motor_inertia_kgm2
        if not Jm < J:
            raise InputError(f"sensors.toml: shaft_mode.motor_inertia_kgm2: {Jm} must be below theta_axis.inertia_kgm2 {J}")
        kt = shaft_stiffness(J, Jm, sm.mode_hz)
        ct = 2.0 * sm.damping_ratio * np.sqrt(kt * Jm * (J - Jm) / J)
        tq = np.zeros(len(theta_ref)) if torque is None else np.asarray(torque, float)
        return _theta_servo_two_mass(np.asarray(theta_ref, float), np.asarray(omega_ref, float), float(dt), J, Jm, kt,
                                     ct, ax.viscous_Nms, ax.unbalance_Nm, np.deg2rad(ax.unbalance_phase_deg), kp, kd, tq,
                                     TWO_MASS_SUBSTEPS, sm.velocity_loop == "analog")
    if torque is not None:
        raise ValueError("an extra shaft torque needs a [shaft_mode] axis")
    return _theta_servo(np.asarray(theta_ref, float), np.asarray(omega_ref, float), float(dt), ax.inertia_kgm2,
                        ax.viscous_Nms, ax.unbalance_Nm, np.deg2rad(ax.unbalance_phase_deg), kp, kd)

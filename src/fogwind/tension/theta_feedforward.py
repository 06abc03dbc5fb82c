"""Software feedforward from the theta command: the supply torque the product spool's
commanded motion needs, computed from the command itself (thesis 4.2 recommends it; its
machine had an analog circuit on the theta motor's torque command instead).

The theta axis is commanded a trajectory ``theta_ref(t)`` (the motion controller's
position command; its speed ``omega_ref`` and acceleration follow). The product fiber
leaves the spool at ``F_p = omega R``, so to keep the dancer still the supply spool must
pay out at the same speed, which takes the supply torque

    E_ff = J_eff a_p + B_rs F_p / r_s,     J_eff = J_s / r_s + r_s J_d / r_d^2,

(``a_p = alpha_ref R``; the first term accelerates the supply spool and the dancer
pulley with the fiber, :func:`~fogwind.tension.control.feedforward_torque_per_accel`;
the second holds the spool's viscous friction at that speed, which loop 1's integrator
would otherwise have to build up, slowly, every time the speed changes: in every slow
zone). Both come from the command, so nothing the axis's servo does against the ride
clamps' unbalance leaks in (the analog circuit's weakness, thesis 4.3.3: its command
carries the unbalance compensation). Signs: positive torque pays fiber out.

The kernel's feedforward input is one signal multiplied by ``gain * J_eff``
(:func:`fogwind.tension.kernel.controller_array`), so the friction term enters as the
equivalent acceleration ``B_rs F_p / (r_s J_eff)``; ``gain`` scales both terms.
"""

from __future__ import annotations

import numpy as np

from fogwind.tension.control import feedforward_torque_per_accel, fiber_acceleration_from_profile
from fogwind.tension.plant import PlantParams


def feedforward_from_theta_reference(omega_ref: np.ndarray, dt: float, winding_radius_m: float,
                                     plant: PlantParams) -> np.ndarray:
    """The kernel's feedforward signal [m/s^2 equivalent] per control step from the theta
    axis's commanded speed ``omega_ref`` [rad/s] (one sample per step; the last step's
    acceleration is taken as zero).

    ``plant``: the parameters the controller was designed for (the nominal unit, not
    the plant it may run on), for the viscous term's ``B_rs / (r_s J_eff)``.
    """
    fiber = np.asarray(omega_ref, dtype=float) * winding_radius_m
    accel = fiber_acceleration_from_profile(fiber, dt)
    j_eff = feedforward_torque_per_accel(plant.J_s, plant.r_s, plant.J_d, plant.r_d)
    return accel + plant.B_rs * fiber / (plant.r_s * j_eff)

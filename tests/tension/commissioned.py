"""The model's values as commissioned before issue 20's calibration moved them to the posterior
medians (`thesis_posterior.csv`): the values the mechanism tests were designed at.

A mechanism test states what a mechanism does at stated parameter values; it is pinned here
so a new calibration (new medians) does not silently change what it tests. The calibrated
model's own figures are judged by the validation page (`fogwind reproduce validation`).
"""

COMMISSIONED = {
    "plant.coulomb_friction_N": 0.02412, "plant.static_friction_ratio": 1.15, "plant.supply_coulomb_Nm": 3e-4,
    "plant.guide_wheel_inertia": 1.0e-6, "plant.k3": 780.0, "plant.load_cell_coil_weight": 0.5,
    "controller.loop1.kp": 1.0, "controller.loop1.ki": 0.21, "controller.loop1.kd": 0.047,
    "controller.loop2.kp": 0.41, "controller.loop2.ki": 2.37, "controller.loop2.kd": 0.036,
    "controller.loop2.filter_hz": 140.0, "controller.feedforward.analog_gain": 0.888,
    "noise.bandwidth_hz": 34.04, "disturbances.shaft_mode.damping_ratio": 0.02,
    "disturbances.shaft_mode.rms_urad": 308.9, "disturbances.shaft_mode.encoder_participation": 0.1,
    "disturbances.theta_axis.coulomb_Nm": 0.08, "disturbances.theta_axis.unbalance_Nm": 0.5,
    "profile.winding_radius_m": 0.0391,
}

"""The dancer motor of a stationary, braked supply unit: command -> resting tension.

With the brake on and the counterbalanced dancer free, the fiber tension at rest is
half the dancer-motor force. The twin's motor is not ideal: its tension per command
unit is ``dancer_motor_gain_g_per_cmd``, it has a cogging ripple of
``dancer_motor_cogging_g`` (period 1.3 command units) that a linear calibration cannot
follow, and coulomb friction: coming from rest with the motor just switched on (as in
the thesis's trials) the dancer sticks somewhere in the band
``[ideal - dancer_friction_g, ideal]``, a different place each trial.
"""

from __future__ import annotations

import math

import numpy as np

from fogwind.machine.params import UnitCalibration

COGGING_PERIOD_CMD = 1.3


def ideal_tension_g(cal: UnitCalibration, command: float) -> float:
    """Friction-free resting tension for ``command`` [g]."""
    return (cal.dancer_motor_gain_g_per_cmd * command
            + cal.dancer_motor_cogging_g * math.sin(2.0 * math.pi * command / COGGING_PERIOD_CMD))


def resting_tension_g(cal: UnitCalibration, command: float, rng: np.random.Generator) -> float:
    """Tension one trial ends at after the motor is switched on with ``command`` [g]."""
    return ideal_tension_g(cal, command) - cal.dancer_friction_g * float(rng.uniform(0.0, 1.0))

"""The dancer motor of a supply unit: open-loop command -> force, as tension.

The ride calibration commands the dancer motor in command units. The twin's motor is
not ideal: its tension per command unit is ``dancer_motor_gain_g_per_cmd`` and it has a
command-dependent ripple of ``dancer_motor_cogging_g`` (period 1.3 command units) that a
linear calibration cannot follow. Both are the twin's constants (not thesis values),
different per unit. The value returned is the tension-equivalent of the motor force
(force / 2: the dancer pulley carries both fiber segments); where the braked dancer
then comes to rest, coulomb friction included, is the tension model's business.
"""

from __future__ import annotations

import math

from fogwind.machine.params import UnitCalibration

COGGING_PERIOD_CMD = 1.3


def ideal_tension_g(cal: UnitCalibration, command: float) -> float:
    """Tension-equivalent of the dancer-motor force for ``command`` [g] (friction-free rest)."""
    return (cal.dancer_motor_gain_g_per_cmd * command
            + cal.dancer_motor_cogging_g * math.sin(2.0 * math.pi * command / COGGING_PERIOD_CMD))

"""A supply unit's controller settings, and phases of them: what a tension state is made of.

:class:`UnitSettings` has the same fields as the keyword arguments of the tension kernel's
``settings_array`` (:mod:`fogwind.tension.kernel`); a :class:`Phase` holds settings for a
time. :func:`fogwind.machine.tension_link.state_phases` makes the phases of each tension
state, :mod:`fogwind.machine.ride_approach` those of an open-loop ride approach. Units SI.
"""

from __future__ import annotations

from dataclasses import dataclass, fields


@dataclass(frozen=True)
class UnitSettings:
    """Controller settings of one supply unit (the kernel's ``flags``), SI."""

    loop1: bool = False
    loop2: bool = False
    brake: bool = True
    supply_bias_Nm: float = 0.0
    dancer_bias_N: float = 0.0
    tension_set_N: float = 0.0
    feedforward: bool = False
    dancer_set_m: float = 0.0

    def as_kwargs(self) -> dict:
        """The settings as the keyword arguments of the kernel's ``settings_array``."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True)
class Phase:
    """Settings held for ``duration_s`` (``None``: until the next state change).

    ``ramp``: move the two bias values linearly from the settings in force to these
    over the phase (no step for the spool or the dancer to overshoot on).
    """

    settings: UnitSettings
    duration_s: float | None
    ramp: bool = False

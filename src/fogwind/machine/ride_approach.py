"""How a braked dancer is brought to an open-loop command against coulomb friction.

With the brake on, the counterbalanced dancer rests where the dancer-motor force
``E_d`` and the two fiber segments balance up to the motor's coulomb friction
``F_c``: ``|E_d - (T1 + T2)| <= F_c``, so the resting tension lies anywhere in a band
``E_d / 2 +- F_c / 2`` (3.5 gf friction: +-1.75 g). Where in the band it stops depends
on how the command was applied: a step (the thesis's "motor off, then the command")
lets the dancer overshoot and stick at a place that changes with the step size, so a
calibration fitted on steps cannot be inverted to better than the band.

A real machine's answer is to approach every set point the same way. Here: the
command is first ramped up to ``from_g`` (tension) ABOVE the target, then brought
down to the target along a decelerating ramp ``target + from_g (1 - s)^2`` in
``steps`` stairs over ``duration_s``. The dancer breaks away on the way down (``from_g``
must exceed the band width ``F_c`` in tension) and creeps at the friction edge, so it
ends at ``target + F_c / 2`` every time, whatever it did before; the ramp's vanishing
rate leaves no overshoot. The calibration fits that constant offset; RIDE_ACTIVE
enters by the same approach. Approaching from above keeps the fiber away from slack.
``kind = "step"`` is the thesis's literal procedure, kept to show what it costs.

Units: tension in gram-force at the API, dancer force in newtons in the phases
(``dancer_bias_N = 2 x tension``: the dancer pulley carries both segments).
"""

from __future__ import annotations

from fogwind import units
from fogwind.machine.unit_settings import Phase, UnitSettings

APPROACH_KINDS = ("ramp", "step")


def approach_phases(target_g: float, *, kind: str = "ramp", from_g: float = 4.0, duration_s: float = 1.5,
                    steps: int = 30, pre_s: float = 0.5, start_g: float | None = None) -> list[Phase]:
    """Braked phases that bring the dancer-motor command to the tension ``target_g`` [g].

    ``kind="ramp"``: ramp up (from where the unit is) to ``target_g + from_g`` over
    ``pre_s``, then the decelerating ramp down to ``target_g`` (``steps`` stairs over ``duration_s``). ``kind="step"``:
    the motor dropped to ``start_g`` (the OFF bias, as tension) for ``pre_s``, then the
    command stepped to ``target_g`` and held ``duration_s``. The last phase holds the
    target indefinitely (``duration_s=None``).
    """
    def hold(tension_g: float, seconds: float | None) -> Phase:
        return Phase(UnitSettings(brake=True, dancer_bias_N=2.0 * units.gf_to_n(tension_g)), seconds)

    if kind == "step":
        low = target_g if start_g is None else start_g
        return [hold(low, pre_s), hold(target_g, duration_s), hold(target_g, None)]
    if kind != "ramp":
        raise ValueError(f"unknown approach {kind!r} ({', '.join(APPROACH_KINDS)})")
    top = hold(target_g + from_g, pre_s)
    phases = [Phase(top.settings, pre_s, ramp=True)]   # a ramp up, not a step: no overshoot into the stop
    for k in range(1, steps + 1):
        s = k / steps
        phases.append(hold(target_g + from_g * (1.0 - s) ** 2, duration_s / steps))
    phases.append(hold(target_g, None))
    return phases


def ride_active_phases(command_g: float, rc, off_tension_g: float) -> list[Phase]:
    """The approach configured in ``[ride_calibration]`` (``rc``: RideCalibrationParams)
    to the open-loop command ``command_g`` [g]; ``off_tension_g``: the OFF bias as
    tension (where the ``step`` approach starts)."""
    return approach_phases(command_g, kind=rc.approach, from_g=rc.approach_from_g, duration_s=rc.approach_s,
                           steps=rc.approach_steps, pre_s=rc.approach_pre_s, start_g=off_tension_g)

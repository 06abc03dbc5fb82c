"""The recurring machine sequences as Python calls on the twin's operator methods.

These are the reference for the command language's standard sublists (the supply-unit
swap of thesis 1.4.2 / 2.2): the same steps, in the same order, that the interlocks
accept.
"""

from __future__ import annotations

from fogwind.machine.twin import Twin


def prepare(machine: Twin, unit: str = "A") -> None:
    """Clean start, home every axis, bring ``unit`` to the payout pose in ACTIVE."""
    machine.power_on(previous_cleanup=True)
    machine.home()
    machine.goto("active")
    machine.set_tension_state(unit, "PASSIVE")
    machine.set_tension_state(unit, "ACTIVE")


def park(machine: Twin, unit: str, clamp: int, ride_active: bool = True) -> None:
    """Put the carried ``unit`` on ride clamp ``clamp`` and let the coupler go.

    RIDE before the payout clamp lets go; RIDE_PREP and RIDE_ACTIVE once it rides
    (``ride_active=False`` leaves it in RIDE).
    """
    machine.set_tension_state(unit, "RIDE")
    machine.goto(f"dock{clamp}")
    machine.clamp(unit)
    machine.decouple(unit)
    if ride_active:
        machine.set_tension_state(unit, "RIDE_PREP")
        machine.set_tension_state(unit, "RIDE_ACTIVE")


def pick_up(machine: Twin, unit: str, clamp: int, state: str) -> None:
    """Couple the riding ``unit`` (tension state ``state``) on ``clamp``, unclamp it and
    bring it to the payout pose in ACTIVE."""
    machine.goto(f"dock{clamp}")
    machine.couple(unit)
    if state in ("RIDE_PREP", "RIDE_ACTIVE"):
        machine.set_tension_state(unit, "RIDE")
    machine.unclamp(unit)
    machine.goto("active")
    machine.set_tension_state(unit, "PASSIVE")
    machine.set_tension_state(unit, "ACTIVE")


def swap(machine: Twin, out: str, out_clamp: int, inn: str, in_clamp: int) -> None:
    """The supply-unit swap: ``out`` goes to ride on ``out_clamp``, ``inn`` (riding on
    ``in_clamp``) becomes the active unit."""
    state = machine.status()["units"][inn]["state"]
    park(machine, out, out_clamp)
    pick_up(machine, inn, in_clamp, state)

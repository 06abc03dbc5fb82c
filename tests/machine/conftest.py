"""Fixtures of the machine tests: a twin made ready to wind, and the swap sequence."""

from __future__ import annotations

import pytest

from fogwind.machine.params import load_machine_params
from fogwind.machine.twin import Twin


@pytest.fixture(scope="session")
def params():
    return load_machine_params()


def make_ready(params, model: str = "kernel", seed: int = 0) -> Twin:
    """Powered (clean start), homed, unit A at the payout pose in ACTIVE, B on clamp 2 in OFF."""
    tw = Twin(params, seed=seed, tension_model=model)
    tw.power_on(previous_cleanup=True)
    tw.home()
    tw.goto("active")
    tw.set_tension_state("A", "PASSIVE")
    tw.set_tension_state("A", "ACTIVE")
    return tw


def swap(tw: Twin, out: str, out_clamp: int, inn: str, in_clamp: int) -> None:
    """The supply-unit swap (thesis 1.4.2, 2.2): ``out`` goes to ride, ``inn`` becomes active."""
    tw.set_tension_state(out, "RIDE")
    tw.goto(f"dock{out_clamp}")
    tw.clamp(out)
    tw.decouple(out)
    tw.set_tension_state(out, "RIDE_PREP")
    tw.set_tension_state(out, "RIDE_ACTIVE")
    tw.goto(f"dock{in_clamp}")
    tw.couple(inn)
    if tw.units[inn].state.value in ("RIDE_PREP", "RIDE_ACTIVE"):
        tw.set_tension_state(inn, "RIDE")
    tw.unclamp(inn)
    tw.goto("active")
    tw.set_tension_state(inn, "PASSIVE")
    tw.set_tension_state(inn, "ACTIVE")


def frozen(tw: Twin) -> dict:
    """Everything that must not change when an action is refused."""
    st = tw.status()
    st["true_pose"] = tw.axes.true_pose()
    st["settings"] = {n: u.settings for n, u in tw.units.items()}
    st["models"] = {n: u.model.snapshot() for n, u in tw.units.items()}
    st["relays"] = dict(tw.wiring.board.coils)
    return st


@pytest.fixture
def ready(params):
    return make_ready(params)


@pytest.fixture
def snapshot_of():
    """``snapshot_of(twin)``: the state a refusal must leave untouched."""
    return frozen


@pytest.fixture
def do_swap():
    return swap

"""Fixtures of the machine tests: a twin made ready to wind, and the swap sequence."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind.machine import sequences
from fogwind.machine.params import load_machine_params
from fogwind.machine.twin import Twin


@pytest.fixture(scope="session")
def params():
    return load_machine_params()


def make_ready(params, model: str = "kernel", seed: int = 0) -> Twin:
    """Powered (clean start), homed, unit A at the payout pose in ACTIVE, B on clamp 2 in OFF."""
    tw = Twin(params, seed=seed, tension_model=model)
    sequences.prepare(tw)
    return tw


def swap(tw: Twin, out: str, out_clamp: int, inn: str, in_clamp: int) -> None:
    """The supply-unit swap (thesis 1.4.2, 2.2): ``out`` goes to ride, ``inn`` becomes active."""
    sequences.swap(tw, out, out_clamp, inn, in_clamp)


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


@pytest.fixture
def park():
    """``park(twin, unit, clamp, ride_active=False)``: the carried unit onto a ride clamp."""
    return sequences.park


def spin_record(tw: Twin, speed_dps: float, seconds: float) -> dict:
    """Spin the shaft at ``speed_dps``, dwell ``seconds``, stop; the 500 Hz signals
    (``signal_sink`` keys) of all that, concatenated."""
    sig = []
    tw.signal_sink = sig.append
    tw.spin(speed_dps)
    tw.dwell(seconds)
    tw.stop_shaft()
    tw.signal_sink = None
    return {k: np.concatenate([s[k] for s in sig]) for k in sig[0]}


@pytest.fixture
def spin_signals():
    """``spin_signals(twin, speed_dps, seconds)``: see :func:`spin_record`."""
    return spin_record

"""The twin's tension model of one unit: the kernel on the injected unit model, its
block at a fixed point, and the equilibrium model on the same plant."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind import units
from fogwind.machine.tension_link import KernelTension
from fogwind.machine.unit_settings import UnitSettings
from fogwind.tension.unit_model import load_unit_model

RIDE = UnitSettings(brake=True, dancer_bias_N=units.gf_to_n(12.0))


def _parked(model, seconds=30.0):
    """A braked unit, loops off, no fiber drawn, run until it is at its fixed point."""
    kt = KernelTension(model, units.gf_to_n(6.0), seed=3)
    kt.advance(RIDE, np.zeros(int(seconds / kt.dt)), 2)
    return kt


def test_a_unit_at_rest_skips_the_kernel_and_gives_what_the_kernel_gives():
    model = load_unit_model()
    kt = _parked(model)
    assert kt._at_rest(RIDE, np.zeros(10))          # braked, stuck, every momentum exactly zero
    n = 5000
    noise = np.random.default_rng(1).normal(0.0, 7e-4, n)
    held = kt.advance(RIDE, np.zeros(n), 2, disturbance=noise)
    ref = _parked(model)
    ref._last_settings = None                        # force the kernel for the same block
    stepped = ref.advance(RIDE, np.zeros(n), 2, disturbance=noise)
    np.testing.assert_allclose(held.trace_N, stepped.trace_N, rtol=0, atol=1e-12)
    np.testing.assert_allclose(held.meas_trace_N, stepped.meas_trace_N, rtol=0, atol=1e-12)
    np.testing.assert_allclose(held.dancer_trace_m, stepped.dancer_trace_m, rtol=0, atol=1e-15)
    assert kt.x[kt.K.K_STEP] == ref.x[ref.K.K_STEP]
    np.testing.assert_allclose(kt.x[:8], ref.x[:8], rtol=0, atol=1e-15)


@pytest.mark.parametrize("change", ["fiber", "loops", "settings"])
def test_anything_that_can_move_the_unit_runs_the_kernel(change):
    kt = _parked(load_unit_model())
    n = 100
    fs = np.zeros(n)
    s = RIDE
    if change == "fiber":
        fs = np.full(n, 1e-3)
    elif change == "loops":
        s = UnitSettings(loop1=True, loop2=True, brake=False, tension_set_N=units.gf_to_n(6.0))
    else:
        s = UnitSettings(brake=True, dancer_bias_N=units.gf_to_n(13.0))
    assert not kt._at_rest(s, fs)


def test_both_tension_models_define_every_method_of_the_protocol():
    """They subclass TensionModel for its documentation; none may fall back on a protocol stub."""
    import inspect

    from fogwind.machine.tension_link import EquilibriumTension, TensionModel

    methods = [n for n, m in vars(TensionModel).items() if inspect.isfunction(m) and not n.startswith("_")]
    for cls in (EquilibriumTension, KernelTension):
        assert [n for n in methods if n not in vars(cls)] == [], cls.__name__

"""The exact affine step and the Hermite stick/slip location against plain RK4."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind import units
from fogwind.tension import kernel as kn
from fogwind.tension.disturbances import SensorModel
from fogwind.tension.plant import load_plant_params
from fogwind.tension.simulate import kernel_inputs, load_scenario


def _tension_g(k, c, p=None):
    n = len(k.f_p)
    c = c.copy()
    c[kn.C_DECIM] = 1
    out = kn.output_buffer(n, 1)
    rows, div = kn.step_closed_loop(k.x0.copy(), k.p if p is None else p, c, k.flags, k.f_p, k.ff, k.noise, out)
    assert div < 0
    return units.n_to_gf(out[:rows, kn.O_TTRUE])


def _without_tables(c, substeps=1):
    c = c.copy()
    c[kn.C_AFF_H] = 0.0  # the kernel then integrates every step with RK4 + events
    c[kn.C_NSUB] = substeps
    return c


# (slowzone_friction: 2e-7 g since the dancer's breakaway friction, which switches stick/slip
# more often than the plain coulomb level did at 1e-8 g)
@pytest.mark.parametrize("name, tol_g", [("constant", 1e-10), ("slowzone_friction", 2e-7)])
def test_exact_step_matches_fine_rk4(name, tol_g):
    """Exact step (+ Hermite-located stick/slip switches) vs RK4 with 8 substeps per period:
    closer to it than RK4 with 1 substep is (no quantization, so trajectories stay comparable)."""
    sc = load_scenario(name).model_copy(update={"sensors": SensorModel(daq_bits=0, encoder_counts_per_rev=0)})
    k = kernel_inputs(sc)
    assert k.c[kn.C_AFF_H] == k.c[kn.C_DT]  # the tables are there
    exact = _tension_g(k, k.c)
    rk1 = _tension_g(k, _without_tables(k.c))
    rk8 = _tension_g(k, _without_tables(k.c, 8))
    assert np.abs(exact - rk8).max() < tol_g
    assert np.abs(exact - rk8).max() < np.abs(rk1 - rk8).max()
    assert exact.std() > 0.02  # the loop did move


def test_tables_of_another_plant_are_not_used():
    """``c`` built for one plant, run with another: the kernel falls back to RK4 (bitwise)."""
    k = kernel_inputs(load_scenario("slowzone_friction").model_copy(update={"duration": 3.0}))
    other = load_plant_params().model_copy(update={"M_d": 0.03}).to_array()
    other[10] = k.p[10]  # same friction level
    with_foreign_tables = _tension_g(k, k.c, other)
    rk4 = _tension_g(k, _without_tables(k.c), other)
    assert np.array_equal(with_foreign_tables, rk4)
    assert not np.array_equal(with_foreign_tables, _tension_g(k, k.c))  # the plant did change

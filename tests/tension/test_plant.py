"""The plant model: linearization, steady state, slack, friction."""

from __future__ import annotations

from fogwind.tension.plant import NO_GUIDE_WHEEL  # the reference solvers' plant

import numpy as np
import pytest

from fogwind import units
from fogwind.tension import plant
from fogwind.tension.plant import PlantParams, linear_matrices, load_plant_params, rhs, steady_state


@pytest.fixture(scope="module")
def params():
    """The shipped plant without its coulomb friction (the linear model is friction-free)."""
    return load_plant_params().model_copy(update={**NO_GUIDE_WHEEL, "coulomb_friction_N": 0.0})


def _fd_jacobian(f, x0, eps):
    f0 = f(x0)
    J = np.zeros((f0.size, x0.size))
    for i in range(x0.size):
        dx = np.zeros_like(x0)
        dx[i] = eps[i]
        J[:, i] = (f(x0 + dx) - f(x0 - dx)) / (2 * eps[i])
    return J


def test_linear_matrices_match_finite_difference(params):
    p = params.to_array()
    x0, e_s, e_d = steady_state(params, units.gf_to_n(6.0), fiber_speed=0.02)
    A6, B6, C6, D6 = linear_matrices(params, with_position=True)
    scale = np.array([1e-6, 1e-8, 1e-5, 1e-5, 1e-5, 1e-5])
    Jx = _fd_jacobian(lambda x: rhs(x, e_s, e_d, 0.02, p), x0, scale)
    np.testing.assert_allclose(Jx, A6, rtol=1e-6, atol=1e-9)
    u0 = np.array([e_s, e_d, 0.02])
    Ju = _fd_jacobian(lambda u: rhs(x0, u[0], u[1], u[2], p), u0, np.array([1e-6, 1e-5, 1e-5]))
    np.testing.assert_allclose(Ju, B6, rtol=1e-6, atol=1e-9)


def test_steady_state_is_an_equilibrium_and_tension_is_half_dancer_force(params):
    p = params.to_array()
    x0, e_s, e_d = steady_state(params, units.gf_to_n(6.0), fiber_speed=0.0)
    d = rhs(x0, e_s, e_d, 0.0, p)
    np.testing.assert_allclose(d, 0.0, atol=1e-12)
    assert plant.load_cell_tension(x0, p) == pytest.approx(e_d / 2)


def test_moving_steady_state_is_an_equilibrium(params):
    p = params.to_array()
    x0, e_s, e_d = steady_state(params, units.gf_to_n(6.0), fiber_speed=0.03)
    np.testing.assert_allclose(rhs(x0, e_s, e_d, 0.03, p), 0.0, atol=1e-12)


def test_slack_segment_carries_no_tension(params):
    p = params.to_array()
    x = np.zeros(6)
    x[plant.S_XK2] = -1e-3
    assert plant.load_cell_tension(x, p) == 0.0
    d = rhs(x, 0.0, 0.0, 0.0, p)
    assert d[plant.S_PLD] == 0.0 and d[plant.S_PRD] == 0.0


def test_coulomb_friction_sticks_below_breakaway_and_slips_above():
    p = PlantParams(coulomb_friction_N=0.05).to_array()
    x = np.zeros(6)
    assert rhs(x, 0.0, 0.04, 0.0, p)[plant.S_PLD] == 0.0  # stuck
    assert rhs(x, 0.0, 0.07, 0.0, p)[plant.S_PLD] == pytest.approx(0.02)  # breaks away
    x[plant.S_PLD] = PlantParams().M_d * 0.01  # moving down at 1 cm/s
    assert rhs(x, 0.0, 0.0, 0.0, p)[plant.S_PLD] == pytest.approx(-PlantParams().B_ld * 0.01 - 0.05)


def test_brake_holds_the_spool(params):
    p = params.to_array()
    x = np.zeros(6)
    x[plant.S_XK1] = 0.01
    assert rhs(x, 0.0, 0.0, 0.0, p, brake=1.0)[plant.S_PRS] == 0.0
    assert rhs(x, 0.0, 0.0, 0.0, p, brake=0.0)[plant.S_PRS] > 0.0

"""The linearized plant in python-control: ss, poles, Bode, margins, natural frequency.

The pole checks use an independent derivation: the lumped model written as a
mechanical system ``M q'' + C q' + K q = 0`` in the coordinates
``q = (theta_s, theta_d, x_d)`` (spool angle, pulley angle, dancer position), with
the two fiber segments as springs on the stretches
``X_k1 = r_d theta_d + x_d - r_s theta_s`` and ``X_k2 = x_d - r_d theta_d``.
"""

from __future__ import annotations

from fogwind.tension.plant import NO_GUIDE_WHEEL  # the reference solvers' plant

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

control = pytest.importorskip("control")

from fogwind import units  # noqa: E402
from fogwind.tension import reference  # noqa: E402
from fogwind.tension.plant import S_XD, S_XK1, S_XK2, PlantParams, linear_matrices, load_plant_params, steady_state  # noqa: E402


@pytest.fixture(scope="module")
def params() -> PlantParams:
    """The shipped plant without its coulomb friction (the linear model is friction-free)."""
    return load_plant_params().model_copy(update={**NO_GUIDE_WHEEL, "coulomb_friction_N": 0.0})


def lagrangian_poles(p: PlantParams) -> np.ndarray:
    """Eigenvalues of the (q, q') first-order form of the mechanical model."""
    M = np.diag([p.J_s, p.J_d, p.M_d])
    C = np.diag([p.B_rs, p.B_rd, p.B_ld])
    a1 = np.array([-p.r_s, p.r_d, 1.0])  # dX_k1 / dq
    a2 = np.array([0.0, -p.r_d, 1.0])  # dX_k2 / dq
    K = p.k1 * np.outer(a1, a1) + p.k2 * np.outer(a2, a2)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-Minv @ K, -Minv @ C]])
    return np.linalg.eigvals(A)


def _sorted(z: np.ndarray) -> np.ndarray:
    return np.array(sorted(z, key=lambda c: (round(c.real, 6), c.imag)))


def test_linear_iosys_is_a_python_control_statespace(params):
    sys = reference.linear_iosys(params)
    assert isinstance(sys, control.StateSpace)
    assert sys.ninputs == 3 and sys.noutputs == 3 and sys.nstates == 6
    assert sys.input_labels == ["E_s", "E_d", "F_p"]
    assert sys.output_labels == ["T_f", "V_d", "x_d"]
    A, *_ = linear_matrices(params, with_position=True)
    np.testing.assert_allclose(_sorted(sys.poles()), _sorted(np.linalg.eigvals(A)), atol=1e-9)


@settings(max_examples=25, deadline=None)
@given(
    scale_js=st.floats(0.2, 5.0), scale_jd=st.floats(0.2, 5.0), scale_md=st.floats(0.2, 5.0),
    k1=st.floats(2.0, 50.0), k2=st.floats(2.0, 50.0), damped=st.booleans(),
)
def test_poles_match_the_mechanical_derivation(scale_js, scale_jd, scale_md, k1, k2, damped):
    base = PlantParams()
    p = base.model_copy(update={
        "J_s": base.J_s * scale_js, "J_d": base.J_d * scale_jd, "M_d": base.M_d * scale_md,
        "k1": k1, "k2": k2,
        **({} if damped else {"B_rs": 0.0, "B_rd": 0.0, "B_ld": 0.0}),
    })
    poles = reference.linear_iosys(p).poles()
    expected = lagrangian_poles(p)
    scale = np.max(np.abs(expected))
    # the rigid mode (spool paying out into a growing loop) gives poles at the origin; undamped
    # they form a Jordan block whose computed values scatter by ~sqrt(eps): compare them by count
    zero = 1e-5 * scale
    assert np.count_nonzero(np.abs(poles) < zero) == np.count_nonzero(np.abs(expected) < zero)
    np.testing.assert_allclose(_sorted(poles[np.abs(poles) >= zero]), _sorted(expected[np.abs(expected) >= zero]),
                               atol=1e-7 * scale)
    # the plant is passive: no pole in the right half plane
    assert np.all(poles.real <= 1e-9 * scale)


@pytest.mark.filterwarnings("ignore:invalid value encountered in divide:RuntimeWarning")  # damp(): pole at 0
@settings(max_examples=25, deadline=None)
@given(m_d=st.floats(0.005, 0.1), k=st.floats(2.0, 50.0), b_ld=st.floats(0.0, 0.01))
def test_dancer_natural_frequency_is_sqrt_2k_over_m(m_d, k, b_ld):
    """Spool held (very large inertia), equal segments: the dancer mode decouples from
    the pulley mode and its natural frequency is sqrt((k1 + k2) / M_d) exactly."""
    p = PlantParams(M_d=m_d, k1=k, k2=k, B_ld=b_ld, J_s=1e9)
    wn, zeta, poles = control.damp(reference.linear_iosys(p), doprint=False)
    expected = np.sqrt(2 * k / m_d)
    assert np.min(np.abs(wn - expected)) < 1e-6 * expected
    i = int(np.argmin(np.abs(wn - expected)))
    assert zeta[i] == pytest.approx(b_ld / (2 * np.sqrt(2 * k * m_d)), abs=1e-7)


def test_nonlinear_dancer_rings_at_the_natural_frequency(params):
    """Free oscillation of the nonlinear plant (scipy reference, brake on, fiber taut):
    the measured ringing frequency is the damped natural frequency of the parameters."""
    x0, e_s, e_d = steady_state(params, units.gf_to_n(6.0))
    x0 = x0.copy()
    x0[[S_XD, S_XK1, S_XK2]] += 2e-5  # dancer 20 um below equilibrium: both segments stretch
    res = reference.simulate_scipy(params, x0, 2.0, 1e-3, lambda k, t, x: (e_s, e_d, 1.0),
                                   lambda t: 0.0)
    xd = res.x[:, S_XD] - res.x[-400:, S_XD].mean()
    assert np.all(res.x[:, 3:5] > 0)  # never slack: the linear result applies
    # zero crossings by linear interpolation, while the ring is well above the rest offset
    xd = xd[res.t < 1.0]
    s = np.signbit(xd)
    idx = np.nonzero(s[1:] != s[:-1])[0]
    tc = res.t[idx] - xd[idx] * (res.t[idx + 1] - res.t[idx]) / (xd[idx + 1] - xd[idx])
    measured = np.pi / np.mean(np.diff(tc))
    w0 = np.sqrt((params.k1 + params.k2) / params.M_d)
    sigma = (params.B_ld + params.c1 + params.c2) / (2 * params.M_d)   # motor and fiber-path damping
    assert len(tc) > 8
    assert measured == pytest.approx(np.sqrt(w0**2 - sigma**2), rel=2e-3)


def test_margins_locate_the_stability_boundary(params):
    """Tension loop closed with a proportional gain on the dancer force: at the gain
    margin the closed loop has a pole pair on the imaginary axis at the phase-crossover
    frequency, and at the gain-crossover frequency |L| = 1 with the reported phase margin.
    (On the path without its damping: the damped path's proportional loop never crosses.)"""
    A, B, C, D = linear_matrices(params.model_copy(update={"c1": 0.0, "c2": 0.0}))
    G = control.ss(A, B[:, [1]], C[[0], :], D[[0], [1]])  # E_d [N] -> T_f [N]
    K = 0.1  # [N/N]: stable (the loop goes unstable near K = 0.55)
    gm, pm, wcg, wcp = control.margin(K * G)
    assert np.isfinite(gm) and np.isfinite(pm) and gm > 1 and 0 < pm < 180
    assert control.feedback(K * G, 1).poles().real.max() < 0
    assert control.feedback(1.01 * K * gm * G, 1).poles().real.max() > 0
    cl = control.feedback(K * gm * G, 1)
    p = cl.poles()
    i = int(np.argmin(np.abs(p.real)))
    assert abs(p[i].real) < 1e-6 * abs(p[i])
    assert abs(p[i].imag) == pytest.approx(wcg, rel=1e-6)
    L = (K * G)(1j * wcp)
    assert abs(L) == pytest.approx(1.0, rel=1e-6)
    assert np.degrees(np.angle(L)) % 360 - 180 == pytest.approx(pm, abs=1e-4)


def test_bode_peaks_at_the_dancer_resonance():
    """Dancer force -> dancer velocity with the spool held: the Bode magnitude peaks at
    sqrt((k1 + k2) / M_d) (a lightly damped mass on two springs)."""
    p = PlantParams(J_s=1e9)
    sys = reference.linear_iosys(p)
    w = np.logspace(0, 3, 4000)
    mag, phase, omega = control.frequency_response(sys[1, 1], w)  # E_d -> V_d
    w_peak = omega[int(np.argmax(np.squeeze(mag)))]
    assert w_peak == pytest.approx(np.sqrt((p.k1 + p.k2) / p.M_d), rel=3e-3)


def test_nonlinear_iosys_is_plant_rhs_and_linearizes_to_the_linear_model(params):
    """python-control's NonlinearIOSystem of the plant: its dynamics are plant_rhs, and
    control.linearize at a steady winding state reproduces linear_iosys."""
    from fogwind.tension.plant import rhs

    sys = reference.plant_iosys(params)
    x0, e_s, e_d = steady_state(params, units.gf_to_n(6.0), fiber_speed=0.02)
    u0 = np.array([e_s, e_d, 0.02])
    np.testing.assert_array_equal(sys.dynamics(0.0, x0, u0), rhs(x0, e_s, e_d, 0.02, params.to_array()))
    y = sys.output(0.0, x0, u0)
    assert y[0] == pytest.approx(units.gf_to_n(6.0)) and y[1] == 0.0 and y[2] == 0.0
    lin = control.linearize(sys, x0, u0, eps=1e-9)
    ref = reference.linear_iosys(params)
    for got, want in ((lin.A, ref.A), (lin.B, ref.B), (lin.C, ref.C), (lin.D, ref.D)):
        np.testing.assert_allclose(got, want, rtol=1e-5, atol=1e-6 * np.abs(want).max())

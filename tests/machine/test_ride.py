"""Ride position: guide-wheel load on a rotating load cell and eq. 4 / eq. 5 (thesis 3.5)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from fogwind.machine.ride import compensation_eq4, compensation_eq5, guide_wheel_load_g, residual_study


def test_compensation_golden_values(params):
    p = params.ride_load_cell
    assert (p.m_g, p.c_g_per_dps2, p.k_g_per_dps) == (30.6, 6.57e-5, 0.007)
    assert compensation_eq4(0.0, 0.0, p) == 0.0
    assert compensation_eq4(math.pi, 0.0, p) == pytest.approx(-61.2)             # upside down: -2 m
    assert compensation_eq4(0.0, 270.0, p) == pytest.approx(6.57e-5 * 270**2)    # 4.79 g centripetal
    assert compensation_eq5(0.0, 270.0, p) == pytest.approx(6.57e-5 * 270**2 + 0.007 * 270 * math.cos(math.pi / 4))


def test_no_unmodelled_load_at_rest(params):
    p = params.ride_load_cell
    th = np.linspace(0, 2 * np.pi, 50)
    assert np.allclose(guide_wheel_load_g(th, 0.0, p), compensation_eq5(th, 0.0, p))


def test_residuals_like_the_thesis(params):
    """The shipped calibration of the unmodelled ripple (ride.py docstring): the eq. 4
    peaks are its targets (Fig. 3.5), the eq. 5 peaks follow from it."""
    rows = {r["speed_dps"]: r for r in residual_study(params.ride_load_cell, seed=3)}
    slow, fast = rows[60.0], rows[270.0]
    # uncompensated: the guide-wheel mass dominates (2 m = 61 g swing)
    assert slow["raw_peak_g"] > 50 and fast["raw_peak_g"] > 50
    # after eq. 4: about +-2.5 g at 60 dps, +-5 g at 270 dps (Fig. 3.5)
    assert slow["eq4_peak_g"] == pytest.approx(2.5, abs=0.4)
    assert fast["eq4_peak_g"] == pytest.approx(5.0, abs=0.6)
    # eq. 5 removes the speed x orientation term: less, and more so at speed (Fig. 3.6)
    assert slow["eq5_peak_g"] < slow["eq4_peak_g"] and fast["eq5_peak_g"] < fast["eq4_peak_g"]
    assert fast["eq4_peak_g"] - fast["eq5_peak_g"] > slow["eq4_peak_g"] - slow["eq5_peak_g"]


def test_riding_unit_reading_is_compensated_on_the_twin(ready, spin_signals):
    """While the shaft spins, the riding unit's load cell reads the true tension plus the
    eq. 5 residual; the orientation term (61 g swing) is gone."""
    sig = spin_signals(ready, 60, 6.0)
    steady = sig["shaft_dps"] > 59.9
    err = sig["load_cell_B_g"][steady] - sig["tension_B_g"][steady]
    assert np.abs(err).max() < 3.0 and np.abs(err).max() > 0.5


@settings(max_examples=40, deadline=None)
@given(theta=st.floats(-10.0, 10.0), w=st.floats(-300.0, 300.0))
def test_compensation_removes_the_modelled_terms_exactly(params, theta, w):
    """With the unmodelled ripple and noise off, eq. 5 leaves nothing and eq. 4 leaves
    exactly the k-term: the compensation code subtracts what the twin adds."""
    p = params.ride_load_cell.model_copy(update={"ripple_g": 0.0, "noise_std_g": 0.0})
    load = guide_wheel_load_g(theta, w, p)
    assert load - compensation_eq5(theta, w, p) == pytest.approx(0.0, abs=1e-12)
    assert load - compensation_eq4(theta, w, p) == pytest.approx(p.k_g_per_dps * w * math.cos(theta + math.pi / 4),
                                                                abs=1e-12)


@settings(max_examples=25, deadline=None)
@given(ripple=st.floats(0.0, 5.0), exponent=st.floats(0.1, 1.5), noise=st.floats(0.0, 0.3),
       w=st.floats(10.0, 300.0), seed=st.integers(0, 1000))
def test_eq5_beats_eq4_by_the_variance_of_the_term_it_models(params, ripple, exponent, noise, w, seed):
    """Over whole revolutions the k-term (first harmonic) is orthogonal to the 2-theta
    ripple and to the noise, so var(eq. 4 residual) - var(eq. 5 residual) = (k w)^2 / 2
    for ANY unmodelled ripple and noise: eq. 5 is better whatever the calibration."""
    p = params.ride_load_cell.model_copy(update={"ripple_g": ripple, "ripple_exponent": exponent,
                                                 "noise_std_g": noise})
    (row,) = residual_study(p, speeds_dps=(w,), seed=seed)
    kvar = (p.k_g_per_dps * w) ** 2 / 2
    n = 3 * 360.0 / w * p.sample_rate_hz
    tol = 0.01 * kvar + 5 * 2 * math.sqrt(kvar) * noise / math.sqrt(n) + 1e-9
    assert row["eq4_std_g"] ** 2 - row["eq5_std_g"] ** 2 == pytest.approx(kvar, abs=tol)
    assert row["eq5_std_g"] < row["eq4_std_g"]

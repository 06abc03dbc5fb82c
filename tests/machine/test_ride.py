"""Ride position: guide-wheel load on a rotating load cell and eq. 4 / eq. 5 (thesis 3.5)."""

from __future__ import annotations

import math

import numpy as np
import pytest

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


def test_riding_unit_reading_is_compensated_on_the_twin(ready):
    """While the shaft spins, the riding unit's load cell reads the true tension plus the
    eq. 5 residual; the orientation term (61 g swing) is gone."""
    sig = []
    ready.signal_sink = sig.append
    ready.spin(60)
    ready.dwell(6.0)
    ready.stop_shaft()
    true_b = np.concatenate([s["tension_B_g"] for s in sig])
    read_b = np.concatenate([s["load_cell_B_g"] for s in sig])
    w = np.concatenate([s["shaft_dps"] for s in sig])
    steady = w > 59.9
    err = read_b[steady] - true_b[steady]
    assert np.abs(err).max() < 3.0 and np.abs(err).max() > 0.5

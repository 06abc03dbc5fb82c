"""The twin's sensors and section-4.3 disturbances (calibration in sensors.toml)."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind import units
from fogwind.analysis.sensors import SensorCalibration, jog_times, load_calibration, load_cell_noise
from fogwind.analysis.theta_axis import theta_axis
from fogwind.analysis.spectra import amplitude_spectrum
from fogwind.config import validate
from fogwind.errors import InputError

DT = 1e-3


def _noise(cal, speed_dps, seconds=60.0, **kw):
    n = int(seconds / DT)
    w = np.full(n, units.dps_to_rads(speed_dps))
    th = w * np.arange(n) * DT
    opts = dict(spinning=speed_dps > 0, jogging=False, fiber=False) | kw
    return units.n_to_gf(load_cell_noise(cal, w, th, DT, **opts)), th


def test_noise_at_rest_has_the_thesis_std_and_lines():
    cal = load_calibration()
    g, _ = _noise(cal, 0.0)
    assert g.std() == pytest.approx(0.07, rel=0.05)
    peaks = amplitude_spectrum(g[::2][:5000], 500.0).peaks  # a 10 s record at 500 Hz, as the DAQ took it
    for f0 in (17.03, 59.62):
        assert any(abs(p.freq_hz - f0) < 0.05 for p in peaks)


def test_spinning_noise_has_the_thesis_std_and_scales_with_speed():
    cal = load_calibration()
    assert _noise(cal, 90.0)[0].std() == pytest.approx(0.1544, rel=0.05)
    half = _noise(cal, 45.0)[0].std()
    assert 0.07 < half < 0.1544


def test_jogs_break_one_gram_once_per_revolution():
    cal = load_calibration()
    g, th = _noise(cal, 90.0, seconds=10.0, jogging=True)
    times = jog_times(th, DT, cal.experiment.jog_start_deg)
    # from 0 deg at 90 dps the jog-zone start (200 deg) is passed at 2.22 s and 6.22 s
    # (thesis Fig. 4.18: 2.2 s and 6.6 s)
    np.testing.assert_allclose(times, [200 / 90, 200 / 90 + 4.0], atol=2 * DT)
    for t0 in times:
        k = int(t0 / DT)
        assert np.abs(g[k : k + 100]).max() > 1.0
    quiet = np.ones(g.size, bool)
    for t0 in times:
        quiet[int(t0 / DT) : int((t0 + cal.jog.duration_s) / DT)] = False
    assert np.abs(g[quiet]).max() < 1.0


def test_fiber_vibration_is_narrowband_at_the_shaft_resonance():
    cal = load_calibration()
    base, _ = _noise(cal, 90.0, seconds=20.0)
    wind, _ = _noise(cal, 90.0, seconds=20.0, fiber=True)
    extra = wind - base
    assert extra.std() == pytest.approx(cal.winding.vibration_std_g, rel=0.05)
    f = np.fft.rfftfreq(extra.size, DT)
    p = np.abs(np.fft.rfft(extra)) ** 2
    band = (f > 59.62 * (1 - 1 / cal.winding.resonance_q)) & (f < 59.62 * (1 + 1 / cal.winding.resonance_q))
    assert p[band].sum() / p.sum() > 0.6


def test_theta_axis_command_carries_the_unbalance_the_servo_fights():
    """The rigid axis (no [shaft_mode]; the two-inertia one: test_mechanism_a.py)."""
    cal = load_calibration().model_copy(deep=True, update={"shaft_mode": None})
    n = 40_000
    w_ref = np.full(n, units.dps_to_rads(90.0))
    th_ref = w_ref * np.arange(n) * DT
    U, J, B = cal.theta_axis.unbalance_Nm, cal.theta_axis.inertia_kgm2, cal.theta_axis.viscous_Nms
    th, w, u = theta_axis(cal, th_ref, w_ref, DT)
    steady = slice(10_000, n)
    # command = B w + U sin(theta + phi): the servo supplies the unbalance torque
    phi = np.deg2rad(cal.theta_axis.unbalance_phase_deg)
    resid = u[steady] - B * w_ref[steady] - U * np.sin(th[steady] + phi)
    assert np.abs(resid).max() < 0.1 * U
    assert np.abs(th[steady] - th_ref[steady]).max() < 0.05  # tracks within 3 deg
    cal.theta_axis.unbalance_Nm = 0.0
    th0, w0, u0 = theta_axis(cal, th_ref, w_ref, DT)
    np.testing.assert_allclose(th0, th_ref, atol=1e-9)
    np.testing.assert_allclose(u0, B * w_ref, atol=1e-9)


def test_calibration_errors_name_the_key():
    raw = load_calibration().model_dump()
    raw["jog"]["peak_gram"] = 1.0
    with pytest.raises(InputError, match=r"sensors.toml: jog.peak_gram: unknown key"):
        validate(SensorCalibration, raw, "sensors.toml")

"""Speed profiles (rest, acceleration limit, slow zone once per revolution) and sensors."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind import units
from fogwind.tension.disturbances import LoadCellNoise, SensorModel
from fogwind.tension.profiles import SpeedProfile, theta_command

DT = 1e-3


@given(st.floats(100, 2000), st.floats(30, 180), st.floats(5, 29), st.floats(10, 40), st.booleans())
@settings(max_examples=30, deadline=None)
def test_profile_respects_rest_and_acceleration_limit(accel, speed, slow, jog, slow_zone):
    prof = SpeedProfile(accel_dps2=accel, speed_dps=speed, slow_speed_dps=slow, jog_zone_deg=jog, slow_zone=slow_zone)
    theta, omega = prof.angular_speed(12000, DT)
    assert np.all(omega[: int(prof.rest_s / DT)] == 0.0)
    a = np.diff(omega) / DT
    assert np.all(np.abs(a) <= units.deg_to_rad(accel) * (1 + 1e-9))
    assert omega.max() <= units.dps_to_rads(speed) * (1 + 1e-12)
    if not slow_zone:  # with a slow zone a low acceleration may never leave room to reach full speed
        assert omega.max() == pytest.approx(units.dps_to_rads(speed))


def test_slow_zone_once_per_revolution_at_slow_speed_inside_the_jog_zone():
    prof = SpeedProfile(slow_zone=True)
    theta, omega = prof.angular_speed(20000, DT)
    deg = np.degrees(theta) % 360.0
    inside = (deg >= prof.jog_start_deg + 0.5) & (deg <= prof.jog_start_deg + prof.jog_zone_deg - 0.5) & (np.arange(theta.size) * DT > prof.rest_s)
    np.testing.assert_allclose(units.rads_to_dps(omega[inside]), prof.slow_speed_dps, atol=1e-9)
    slow = units.rads_to_dps(omega) < prof.slow_speed_dps + 1e-6
    slow[: int(1.2 / DT)] = False  # the start from rest
    entries = np.count_nonzero(slow[1:] & ~slow[:-1])
    zone_starts = np.count_nonzero(np.diff(np.floor((theta - np.radians(prof.jog_start_deg)) / (2 * np.pi))) > 0)
    assert zone_starts >= 2
    assert entries == zone_starts  # one slow episode per revolution, entered at the zone


def test_fiber_speed_is_angular_speed_times_radius():
    prof = SpeedProfile(winding_radius_m=0.02)
    _, omega = prof.angular_speed(3000, DT)
    np.testing.assert_allclose(prof.fiber_speed(3000, DT), omega * 0.02)


def test_theta_command_is_inertia_times_acceleration_plus_unbalance():
    prof = SpeedProfile()
    theta, omega = prof.angular_speed(3000, DT)
    u = theta_command(theta, omega, DT, 0.02, 0.0, 0.0)
    assert u.max() == pytest.approx(0.02 * units.deg_to_rad(480.0), rel=1e-9)
    u2 = theta_command(theta, omega, DT, 0.02, 0.0, 0.001)
    np.testing.assert_allclose(u2 - u, 0.001 * np.sin(theta))


def test_noise_is_reproducible_bounded_and_scaled():
    model = LoadCellNoise(enabled=True, peak_g=0.3, bandwidth_hz=20.0, seed=7)
    a = model.samples(50000, DT)
    b = model.samples(50000, DT)
    np.testing.assert_array_equal(a, b)
    other = LoadCellNoise(enabled=True, seed=8).samples(50000, DT)
    assert not np.array_equal(a, other)
    assert np.abs(a).max() <= units.gf_to_n(0.3) + 1e-15
    assert a.std() == pytest.approx(units.gf_to_n(0.1), rel=0.02)  # peak / 3, a few samples clipped
    spectrum = np.abs(np.fft.rfft(a)) ** 2
    f = np.fft.rfftfreq(a.size, DT)
    assert spectrum[f > 100].mean() < 0.05 * spectrum[f < 10].mean()  # band limited
    assert np.all(LoadCellNoise(enabled=False).samples(10, DT) == 0.0)


def test_quantization_steps():
    s = SensorModel(daq_bits=16, daq_full_scale_g=100.0, encoder_counts_per_rev=8000)
    assert s.daq_lsb_N() == pytest.approx(2 * units.gf_to_n(100.0) / 65536)
    assert s.encoder_lsb_m(0.034925) == pytest.approx(2 * np.pi * 0.034925 / 8000)
    assert SensorModel(daq_bits=0, encoder_counts_per_rev=0).daq_lsb_N() == 0.0


@pytest.mark.parametrize("block", [1, 997, 4000])
def test_slow_zone_profile_resumes_block_by_block_exactly(block):
    """Blocks resumed from their own last sample reproduce the one-shot profile bitwise."""
    prof = SpeedProfile(slow_zone=True, jog_zone_deg=29.0, winding_radius_m=0.0127)
    n = 12_000
    theta, omega = prof.angular_speed(n, DT)
    parts_t, parts_w = [], []
    k0, state = 0, (0.0, 0.0)
    while k0 < n:
        m = min(block, n - k0)
        th, w = prof.angular_speed(m + 1, DT, start_step=k0, start=state)
        parts_t.append(th[:m])
        parts_w.append(w[:m])
        k0, state = k0 + m, (th[m], w[m])
    assert np.array_equal(np.concatenate(parts_t), theta)
    assert np.array_equal(np.concatenate(parts_w), omega)
    assert omega.max() > 1.5 and omega[2000:].min() < 0.6  # it did wind and slow down

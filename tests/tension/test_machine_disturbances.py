"""The machine's measured disturbances (thesis 4.3) as streams, and the theta axis."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind import units
from fogwind.analysis.spectra import amplitude_spectrum
from fogwind.config import validate
from fogwind.errors import InputError
from fogwind.machine.ride_calibration import LOAD_CELL_NOISE_G
from fogwind.tension.machine_disturbances import (LoadCellDisturbance, MachineDisturbances, ThetaAxis,
                                                  ThetaAxisMotion, rest_noise_std_g)
from fogwind.tension.unit_model import load_unit_model

DT = 1e-3


@pytest.fixture(scope="module")
def dist() -> MachineDisturbances:
    return load_unit_model().disturbances


def _record(d, speed_dps, seconds=60.0, jog_start_deg=0.0, seed_offset=0, **kw):
    n = int(round(seconds / DT))
    w = np.full(n, units.dps_to_rads(speed_dps))
    th = w * np.arange(n) * DT
    opts = dict(spinning=speed_dps > 0, jogging=False) | kw
    s = LoadCellDisturbance(d, DT, jog_start_deg=jog_start_deg, seed_offset=seed_offset)
    return units.n_to_gf(s.samples(w, th, **opts)), th


def test_rest_noise_has_the_thesis_std_and_lines(dist):
    g, _ = _record(dist, 0.0)
    assert g.std() == pytest.approx(0.07, rel=0.05)
    assert rest_noise_std_g(dist) == pytest.approx(LOAD_CELL_NOISE_G, rel=0.02)  # the fault monitors' figure
    peaks = amplitude_spectrum(g[::2][:5000], 500.0).peaks  # a 10 s record at 500 Hz, as the DAQ took it
    for f0 in (17.03, 59.62):
        assert any(abs(p.freq_hz - f0) < 0.05 for p in peaks)


def test_spinning_has_the_thesis_std_and_grows_with_speed(dist):
    assert _record(dist, 90.0)[0].std() == pytest.approx(0.1544, rel=0.05)
    half = _record(dist, 45.0)[0].std()
    assert 0.07 < half < 0.1544


def test_jogs_ring_past_one_gram_once_per_revolution_and_not_between(dist):
    g, th = _record(dist, 90.0, seconds=10.0, jog_start_deg=200.0, jogging=True)
    starts = np.flatnonzero(np.diff(np.floor((th - np.radians(200.0)) / (2 * np.pi))) > 0) + 1
    np.testing.assert_allclose(starts * DT, [200 / 90, 200 / 90 + 4.0], atol=2 * DT)
    quiet = np.ones(g.size, bool)
    for k in starts:
        assert np.abs(g[k:k + 100]).max() > 1.0
        quiet[k:k + int(dist.jog.duration_s / DT)] = False
    assert np.abs(g[quiet]).max() < 1.0


def _mode_record(dist, speed_dps, seconds=20.0, seed_offset=0):
    n = int(round(seconds / DT))
    w = np.full(n + 1, units.dps_to_rads(speed_dps))
    th = w[:n] * np.arange(n) * DT
    axis = ThetaAxisMotion(dist.theta_axis.model_copy(update={"unbalance_Nm": 0.0}), DT, 0.0, w[0],
                           mode=dist.shaft_mode, seed=dist.seed, seed_offset=seed_offset)
    return axis.advance(th, w[:n], w[n])


def test_shaft_mode_is_narrowband_at_the_line_with_its_rms_and_scales_with_speed(dist):
    """The main shaft's 59.62 Hz mode (thesis 4.3.1): its rate is narrowband at the line,
    its rotation has the model's rms at 90 dps, half of it at 45 dps (excitation ~ speed)."""
    mode = dist.shaft_mode
    assert mode.rms_urad > 0
    rate = _mode_record(dist, 90.0)[3][2000:]
    w_r = 2 * np.pi * mode.freq_hz
    assert rate.std() == pytest.approx(w_r * mode.rms_urad * 1e-6, rel=0.15)  # rms rate = w_r x rms angle
    f = np.fft.rfftfreq(rate.size, DT)
    p = np.abs(np.fft.rfft(rate)) ** 2
    half_band = 59.62 * max(4 * mode.damping_ratio, 0.03)
    assert p[np.abs(f - 59.62) < half_band].sum() / p.sum() > 0.6
    slow = _mode_record(dist, 45.0)[3][2000:]
    assert slow.std() == pytest.approx(0.5 * rate.std(), rel=0.15)
    assert np.abs(_mode_record(dist, 0.0)[3]).max() == 0.0  # at rest nothing drives it


def test_theta_axis_with_its_mode_in_blocks_equals_one_call_and_rewinds(dist):
    n = 6_000
    w = np.full(n + 1, units.dps_to_rads(90.0))
    th = w[:n] * np.arange(n) * DT
    def axis():
        return ThetaAxisMotion(dist.theta_axis, DT, 0.0, w[0], mode=dist.shaft_mode, seed=3)
    one = axis().advance(th, w[:n], w[n])
    a = axis()
    parts = []
    for lo, hi in ((0, 777), (777, 3000), (3000, n)):
        if lo == 3000:
            snap = a.snapshot()
            first = a.advance(th[lo:hi], w[lo:hi], w[hi])
            a.restore(snap)
            again = a.advance(th[lo:hi], w[lo:hi], w[hi])
            for x, y in zip(first, again):
                np.testing.assert_array_equal(x, y)
            parts.append(again)
        else:
            parts.append(a.advance(th[lo:hi], w[lo:hi], w[hi]))
    for i in range(4):
        np.testing.assert_array_equal(np.concatenate([p[i] for p in parts]), one[i])


def test_the_theta_command_carries_the_shaft_mode_the_encoder_sees(dist):
    """With encoder participation the servo reacts to the mode: its command carries the
    59.62 Hz line (what the analog feedforward passes on, thesis 4.3.3); without, it does not."""
    n = 20_000
    w = np.full(n + 1, units.dps_to_rads(90.0))
    th = w[:n] * np.arange(n) * DT
    line = []
    for beta in (0.0, 0.2):
        mode = dist.shaft_mode.model_copy(update={"encoder_participation": beta})
        cmd = ThetaAxisMotion(dist.theta_axis.model_copy(update={"unbalance_Nm": 0.0, "coulomb_Nm": 0.0}), DT, 0.0,
                              w[0], mode=mode).advance(th, w[:n], w[n])[2][2000:]
        f = np.fft.rfftfreq(cmd.size, DT)
        p = np.abs(np.fft.rfft(cmd - cmd.mean())) ** 2
        line.append(p[np.abs(f - 59.62) < 3].sum())
    assert line[1] > 100 * max(line[0], 1e-30)


def test_stream_in_blocks_equals_one_call_and_rewinds_exactly(dist):
    n = 7_000
    w = np.full(n, units.dps_to_rads(90.0))
    th = w * np.arange(n) * DT
    one = LoadCellDisturbance(dist, DT, jog_start_deg=30.0).samples(w, th, jogging=True)
    s = LoadCellDisturbance(dist, DT, jog_start_deg=30.0)
    parts = []
    for a, b in ((0, 1234), (1234, 1235), (1235, 4000), (4000, n)):
        if a == 4000:
            snap = s.snapshot()
            first = s.samples(w[a:b], th[a:b], jogging=True)
            s.restore(snap)
            again = s.samples(w[a:b], th[a:b], jogging=True)
            np.testing.assert_array_equal(first, again)
            parts.append(again)
        else:
            parts.append(s.samples(w[a:b], th[a:b], jogging=True))
    np.testing.assert_allclose(np.concatenate(parts), one, rtol=0, atol=1e-15)


def test_seed_offsets_give_other_realisations_of_the_same_statistics(dist):
    a, _ = _record(dist, 90.0, seconds=20.0)
    b, _ = _record(dist, 90.0, seconds=20.0, seed_offset=7)
    assert not np.allclose(a, b)
    assert b.std() == pytest.approx(a.std(), rel=0.05)


def test_theta_axis_command_carries_the_unbalance_the_servo_fights():
    axis = ThetaAxis(inertia_kgm2=0.02, viscous_Nms=0.002, unbalance_Nm=0.3, unbalance_phase_deg=40.0,
                     servo_bandwidth_hz=8.0, servo_damping_ratio=1.0)
    n = 40_000
    w_ref = np.full(n + 1, units.dps_to_rads(90.0))
    th_ref = w_ref[:n] * np.arange(n) * DT
    th, w, u, _ = ThetaAxisMotion(axis, DT, 0.0, w_ref[0]).advance(th_ref, w_ref[:n], w_ref[n])
    steady = slice(10_000, n)
    phi = np.radians(axis.unbalance_phase_deg)
    resid = u[steady] - axis.viscous_Nms * w_ref[steady] - axis.unbalance_Nm * np.sin(th[steady] + phi)
    assert np.abs(resid).max() < 0.1 * axis.unbalance_Nm
    assert np.abs(th[steady] - th_ref[steady]).max() < 0.05  # tracks within 3 deg
    still = axis.model_copy(update={"unbalance_Nm": 0.0})
    th0, _, u0, _ = ThetaAxisMotion(still, DT, 0.0, w_ref[0]).advance(th_ref, w_ref[:n], w_ref[n])
    np.testing.assert_allclose(th0, th_ref, atol=1e-9)
    np.testing.assert_allclose(u0, still.viscous_Nms * w_ref[:n], atol=1e-9)


def test_bad_disturbance_keys_name_the_key(dist):
    raw = dist.model_dump()
    raw["jog"]["peak_gram"] = 1.0
    with pytest.raises(InputError, match=r"m.toml: jog.peak_gram: unknown key"):
        validate(MachineDisturbances, raw, "m.toml")
    raw = dist.model_dump()
    raw["shaft_mode"]["damping_ratio"] = 0.0
    with pytest.raises(InputError, match=r"shaft_mode.damping_ratio"):
        validate(MachineDisturbances, raw, "m.toml")

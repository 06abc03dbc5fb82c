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
    opts = dict(spinning=speed_dps > 0, jogging=False, fiber=False) | kw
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


def test_fiber_vibration_is_narrowband_at_the_shaft_line_and_scales_with_speed(dist):
    base, _ = _record(dist, 90.0, seconds=20.0)
    wind, _ = _record(dist, 90.0, seconds=20.0, fiber=True)
    extra = wind - base   # each source has its own generator: the others are unchanged
    assert extra.std() == pytest.approx(dist.fiber.vibration_std_g, rel=0.05)
    f = np.fft.rfftfreq(extra.size, DT)
    p = np.abs(np.fft.rfft(extra)) ** 2
    q = dist.fiber.resonance_q
    band = (f > 59.62 * (1 - 1 / q)) & (f < 59.62 * (1 + 1 / q))
    assert p[band].sum() / p.sum() > 0.6
    slow, _ = _record(dist, 45.0, seconds=20.0, fiber=True)
    base_slow, _ = _record(dist, 45.0, seconds=20.0)
    assert (slow - base_slow).std() == pytest.approx(0.5 * extra.std(), rel=0.05)


def test_stream_in_blocks_equals_one_call_and_rewinds_exactly(dist):
    n = 7_000
    w = np.full(n, units.dps_to_rads(90.0))
    th = w * np.arange(n) * DT
    one = LoadCellDisturbance(dist, DT, jog_start_deg=30.0).samples(w, th, fiber=True, jogging=True)
    s = LoadCellDisturbance(dist, DT, jog_start_deg=30.0)
    parts = []
    for a, b in ((0, 1234), (1234, 1235), (1235, 4000), (4000, n)):
        if a == 4000:
            snap = s.snapshot()
            first = s.samples(w[a:b], th[a:b], fiber=True, jogging=True)
            s.restore(snap)
            again = s.samples(w[a:b], th[a:b], fiber=True, jogging=True)
            np.testing.assert_array_equal(first, again)
            parts.append(again)
        else:
            parts.append(s.samples(w[a:b], th[a:b], fiber=True, jogging=True))
    np.testing.assert_allclose(np.concatenate(parts), one, rtol=0, atol=1e-15)


def test_seed_offsets_give_other_realisations_of_the_same_statistics(dist):
    a, _ = _record(dist, 90.0, seconds=20.0, fiber=True)
    b, _ = _record(dist, 90.0, seconds=20.0, fiber=True, seed_offset=7)
    assert not np.allclose(a, b)
    assert b.std() == pytest.approx(a.std(), rel=0.05)


def test_theta_axis_command_carries_the_unbalance_the_servo_fights():
    axis = ThetaAxis(inertia_kgm2=0.02, viscous_Nms=0.002, unbalance_Nm=0.3, unbalance_phase_deg=40.0,
                     servo_bandwidth_hz=8.0, servo_damping_ratio=1.0)
    n = 40_000
    w_ref = np.full(n + 1, units.dps_to_rads(90.0))
    th_ref = w_ref[:n] * np.arange(n) * DT
    th, w, u = ThetaAxisMotion(axis, DT, 0.0, w_ref[0]).advance(th_ref, w_ref[:n], w_ref[n])
    steady = slice(10_000, n)
    phi = np.radians(axis.unbalance_phase_deg)
    resid = u[steady] - axis.viscous_Nms * w_ref[steady] - axis.unbalance_Nm * np.sin(th[steady] + phi)
    assert np.abs(resid).max() < 0.1 * axis.unbalance_Nm
    assert np.abs(th[steady] - th_ref[steady]).max() < 0.05  # tracks within 3 deg
    still = axis.model_copy(update={"unbalance_Nm": 0.0})
    th0, _, u0 = ThetaAxisMotion(still, DT, 0.0, w_ref[0]).advance(th_ref, w_ref[:n], w_ref[n])
    np.testing.assert_allclose(th0, th_ref, atol=1e-9)
    np.testing.assert_allclose(u0, still.viscous_Nms * w_ref[:n], atol=1e-9)


def test_bad_disturbance_keys_name_the_key(dist):
    raw = dist.model_dump()
    raw["jog"]["peak_gram"] = 1.0
    with pytest.raises(InputError, match=r"m.toml: jog.peak_gram: unknown key"):
        validate(MachineDisturbances, raw, "m.toml")
    raw = dist.model_dump()
    raw["fiber"]["resonance_q"] = 0.0
    with pytest.raises(InputError, match=r"fiber.resonance_q"):
        validate(MachineDisturbances, raw, "m.toml")

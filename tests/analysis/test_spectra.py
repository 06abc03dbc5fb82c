"""Spectral peaks on synthetic tones at known frequencies and noise levels."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.signal import welch

from fogwind.analysis.spectra import SpectralLine, WelchAccumulator, amplitude_spectrum, label_peaks

from .conftest import FS, tones


@pytest.mark.parametrize("noise_g", [0.0, 0.07, 0.1544])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_thesis_lines_resolved_within_0_05_hz_in_10_s(noise_g, seed):
    _, x = tones(noise_g=noise_g, seed=seed)
    peaks = amplitude_spectrum(x, FS).peaks
    for f0, a0 in ((17.03, 0.05), (59.62, 0.03)):
        near = [p for p in peaks if abs(p.freq_hz - f0) < 0.05]
        assert len(near) == 1, (f0, [p.to_json() for p in peaks])
        assert abs(near[0].freq_hz - f0) < 0.02
        assert near[0].amplitude_g == pytest.approx(a0, rel=0.15)


# In 0.05 g of white noise over 10 s a tone's amplitude is read with about 0.0012 g of random
# error (1 sigma, measured over 300 seeds at 2-239 Hz). From 0.04 g on, 20 % is 7 sigma, a bound
# a search over seeds cannot beat by luck; at 0.02 g it was 4 sigma, and hypothesis found a seed
# (f=2.0 Hz, amp=0.0215 g, seed=366: 20.3 % off).
@settings(max_examples=30, deadline=None)
@given(f=st.floats(2.0, 240.0), amp=st.floats(0.04, 1.0), seed=st.integers(0, 10_000))
def test_any_tone_found_at_its_frequency(f, amp, seed):
    _, x = tones(freqs=(f,), amps=(amp,), noise_g=0.05, seed=seed)
    peaks = amplitude_spectrum(x, FS).peaks
    best = max(peaks, key=lambda p: p.amplitude_g)
    assert abs(best.freq_hz - f) < 0.05
    assert best.amplitude_g == pytest.approx(amp, rel=0.2)


def test_two_close_tones_are_separated():
    _, x = tones(freqs=(17.03, 17.43), amps=(0.05, 0.05), noise_g=0.02)
    fs = sorted(p.freq_hz for p in amplitude_spectrum(x, FS).peaks if 16 < p.freq_hz < 18)
    assert len(fs) == 2 and abs(fs[0] - 17.03) < 0.05 and abs(fs[1] - 17.43) < 0.05


def test_white_noise_gives_almost_no_false_peaks():
    false = 0
    for seed in range(20):
        _, x = tones(freqs=(), amps=(), noise_g=0.1, seed=seed)
        false += len(amplitude_spectrum(x, FS).peaks)
    assert false <= 2


def test_streaming_welch_equals_scipy_whatever_the_chunking():
    _, x = tones(duration_s=30.0)
    f_ref, p_ref = welch(x, fs=FS, nperseg=1024, detrend="constant")
    for chunk in (1, 333, 1024, 7777, x.size):
        w = WelchAccumulator(FS, 1024)
        for a in range(0, x.size, chunk):
            w.update(x[a : a + chunk], np.ones(min(chunk, x.size - a), bool))
        np.testing.assert_allclose(w.freq_hz, f_ref)
        np.testing.assert_allclose(w.psd(), p_ref, rtol=1e-9, atol=1e-15)


def test_welch_skips_segments_with_nan_or_gap():
    _, x = tones(duration_s=20.0)
    ok = np.ones(x.size, bool)
    ok[3000] = False
    breaks = np.zeros(x.size, bool)
    breaks[7000] = True
    w = WelchAccumulator(FS, 1000, overlap=0.5)
    w.update(x, ok, breaks)
    assert w.segments + w.skipped == (x.size - 1000) // 500 + 1
    # sample 3000 lies in the segments starting at 2500 and 3000; the break at 7000 spoils the
    # segment starting at 6500 but not the one starting at 7000 (a segment may begin at a break)
    assert w.skipped == 3
    assert np.isfinite(w.psd()).all()


def test_welch_peaks_found_and_labelled():
    _, x = tones(duration_s=60.0)
    w = WelchAccumulator(FS, 2048)
    w.update(x, np.ones(x.size, bool))
    lines = [SpectralLine(17.03, "vibration"), SpectralLine(59.62, "shaft")]
    peaks = label_peaks(w.peaks(), lines, 0.3)
    labels = {p.label for p in peaks}
    assert {"vibration", "shaft"} <= labels
    assert all(abs(p.freq_hz - 17.03) < 0.05 for p in peaks if p.label == "vibration")


def test_detection_limit_is_about_five_times_the_noise_floor():
    # noise 0.2 g: a bin's noise amplitude ~ 4 sigma sqrt(3/(8N)) = 0.007 g, median 0.0058 g
    _, x = tones(freqs=(17.03, 59.62), amps=(0.06, 0.01), noise_g=0.2, seed=3)
    fs = [p.freq_hz for p in amplitude_spectrum(x, FS).peaks]
    assert any(abs(f - 17.03) < 0.05 for f in fs)  # 0.06 g: well above 5 x median
    assert not any(abs(f - 59.62) < 0.05 for f in fs)  # 0.01 g: inside the noise

"""Synthetic tension records with known content."""

from __future__ import annotations

import numpy as np
import pytest

FS = 500.0


def tones(duration_s=10.0, fs=FS, freqs=(17.03, 59.62), amps=(0.05, 0.03), noise_g=0.07, seed=0, mean=6.0):
    rng = np.random.default_rng(seed)
    t = np.arange(int(round(duration_s * fs))) / fs
    x = mean + noise_g * rng.standard_normal(t.size)
    for f, a in zip(freqs, amps):
        x += a * np.sin(2 * np.pi * f * t + rng.uniform(0, 2 * np.pi))
    return t, x


@pytest.fixture
def write_csv(tmp_path):
    from fogwind.analysis.daq_csv import write_daq_csv

    def _write(name, columns, comments=None):
        return write_daq_csv(tmp_path / name, columns, comments=comments)

    return _write

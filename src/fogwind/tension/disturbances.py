"""Sensor imperfections of the supply unit: load-cell noise and quantization.

Load-cell noise (thesis 4.1.2): broadband, "peak 0.3 g". fogwind draws white
Gaussian samples at the control rate from a seeded generator (reproducible), band
limits them with a 2nd-order Butterworth low-pass at ``bandwidth_hz`` (the thesis
does not give the bandwidth: it is part of the calibration), scales them so that the
standard deviation is ``peak / 3`` and clips at +-peak (so the peak is never exceeded
and is reached about 3 samples in 1000). Quantization: a 16-bit DAQ over the load
cell's full scale, and the dancer encoder's counts per revolution on the dancer arm.
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field

from fogwind import units
from fogwind.config import StrictModel


class LoadCellNoise(StrictModel):
    """Broadband additive load-cell noise."""

    enabled: bool = Field(False, description="add the noise to the measured tension")
    peak_g: float = Field(0.3, ge=0, description="peak noise [gram-force]; std = peak / 3")
    bandwidth_hz: float = Field(100.0, gt=0, description="noise bandwidth, 2nd-order low-pass [Hz]")
    seed: int = Field(1, ge=0, description="random seed (same seed, same noise)")

    def samples(self, n_steps: int, dt: float) -> np.ndarray:
        """``n_steps`` noise samples [N] at the control rate ``1/dt``; zeros when disabled."""
        if not self.enabled or self.peak_g == 0.0 or n_steps == 0:
            return np.zeros(n_steps)
        from scipy import signal

        rng = np.random.default_rng(self.seed)
        white = rng.standard_normal(n_steps)
        nyquist = 0.5 / dt
        if self.bandwidth_hz < 0.99 * nyquist:
            sos = signal.butter(2, self.bandwidth_hz / nyquist, output="sos")
            white = signal.sosfilt(sos, white)
        std = white.std()
        sigma = units.gf_to_n(self.peak_g) / 3.0
        noise = white * (sigma / std) if std > 0 else white
        peak = units.gf_to_n(self.peak_g)
        return np.clip(noise, -peak, peak)


class SensorModel(StrictModel):
    """Quantization of the two feedback signals."""

    daq_bits: int = Field(16, ge=0, le=32, description="DAQ resolution [bits] (0: ideal)")
    daq_full_scale_g: float = Field(100.0, gt=0, description="load-cell span, +-full scale [gram-force]")
    encoder_counts_per_rev: int = Field(8000, ge=0, description="dancer encoder counts per revolution (0: ideal)")

    def daq_lsb_N(self) -> float:
        """Load-cell quantization step [N] (0: none)."""
        if self.daq_bits == 0:
            return 0.0
        return 2.0 * units.gf_to_n(self.daq_full_scale_g) / 2**self.daq_bits

    def daq_range_N(self) -> float:
        return units.gf_to_n(self.daq_full_scale_g)

    def encoder_lsb_m(self, arm_length_m: float) -> float:
        """Dancer position quantization step [m]: one count of arc on the arm (0: none)."""
        if self.encoder_counts_per_rev == 0:
            return 0.0
        return 2.0 * math.pi * arm_length_m / self.encoder_counts_per_rev

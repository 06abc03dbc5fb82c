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

    def stream(self, dt: float, seed: int | None = None) -> "NoiseStream":
        """The same noise (std ``peak / 3``, clipped at the peak) as a block-by-block stream
        for long runs (the machine twin); ``seed`` replaces :attr:`seed`."""
        return NoiseStream(units.gf_to_n(self.peak_g), self.bandwidth_hz, dt, self.seed if seed is None else seed)


NOISE_BATCH = 65_536  # stream samples filtered per call (about a minute at 1 kHz)


class NoiseStream:
    """Band-limited Gaussian noise [N], block after block: white noise through the
    2nd-order Butterworth low-pass of :class:`LoadCellNoise` (none at or above 0.99 of
    the Nyquist frequency), scaled to ``peak / 3`` and clipped at ``peak``; the filter
    state carries over (no transient at block edges) and the sequence does not depend on
    how it is asked for. :meth:`snapshot` / :meth:`restore` rewind it exactly."""

    def __init__(self, peak_N: float, bandwidth_hz: float, dt: float, seed: int):
        from scipy import signal

        self.peak = float(peak_N)
        self.rng = np.random.default_rng(seed)
        nyquist = 0.5 / dt
        self.sos = signal.butter(2, bandwidth_hz / nyquist, output="sos") if bandwidth_hz < 0.99 * nyquist else None
        probe = np.random.default_rng(0).standard_normal(200_000)
        if self.sos is not None:
            probe = signal.sosfilt(self.sos, probe)[1000:]
        self.scale = (self.peak / 3.0) / probe.std()
        self.zi = np.zeros((self.sos.shape[0], 2)) if self.sos is not None else None
        self._buf = np.zeros(0)
        self._pos = 0
        self._batch_start = None

    def _refill(self) -> None:
        """Draw the next batch; remember the generator and filter state it started from."""
        from scipy import signal

        self._batch_start = (self.rng.bit_generator.state, None if self.zi is None else self.zi.copy())
        y = self.rng.standard_normal(NOISE_BATCH)
        if self.sos is not None:
            y, self.zi = signal.sosfilt(self.sos, y, zi=self.zi)
        self._buf, self._pos = np.clip(y * self.scale, -self.peak, self.peak), 0

    def samples(self, n: int) -> np.ndarray:
        """The next ``n`` samples [N]."""
        out = np.empty(n)
        done = 0
        while done < n:
            if self._pos >= self._buf.shape[0]:
                self._refill()
            k = min(n - done, self._buf.shape[0] - self._pos)
            out[done:done + k] = self._buf[self._pos:self._pos + k]
            done += k
            self._pos += k
        return out

    def snapshot(self) -> dict:
        """JSON-able position in the sequence (the batch's start state and the offset in it)."""
        if self._batch_start is None:
            return {"start": None, "pos": 0, "rng": self.rng.bit_generator.state}
        rng, zi = self._batch_start
        return {"start": {"rng": rng, "zi": None if zi is None else zi.tolist()}, "pos": self._pos}

    def restore(self, snap: dict) -> None:
        """Put the stream back into a ``snapshot`` (generator state, filter state)."""
        if snap["start"] is None:
            self.rng.bit_generator.state = snap["rng"]
            self.zi = None if self.sos is None else np.zeros((self.sos.shape[0], 2))
            self._buf, self._pos, self._batch_start = np.zeros(0), 0, None
            return
        self.rng.bit_generator.state = snap["start"]["rng"]
        self.zi = None if snap["start"]["zi"] is None else np.array(snap["start"]["zi"])
        self._refill()
        self._pos = int(snap["pos"])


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
        """The DAQ's full scale as tension [N]."""
        return units.gf_to_n(self.daq_full_scale_g)

    def encoder_lsb_m(self, arm_length_m: float) -> float:
        """Dancer position quantization step [m]: one count of arc on the arm (0: none)."""
        if self.encoder_counts_per_rev == 0:
            return 0.0
        return 2.0 * math.pi * arm_length_m / self.encoder_counts_per_rev

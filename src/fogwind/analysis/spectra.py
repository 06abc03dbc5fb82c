"""Tension spectra: Welch accumulated over a stream, and a high-resolution FFT with
interpolated peaks, labelled with the machine's known lines.

Scaling: the Welch estimate is a one-sided power spectral density in gf^2/Hz (as
``scipy.signal.welch(..., detrend="constant", scaling="density")``); the
high-resolution spectrum is the amplitude spectrum in gf (a sine of amplitude A gives
a peak of height A). Peak frequencies are refined by zero padding (x ``pad``) and a
parabola through the log-magnitude of the three highest padded bins, which puts a
tone well inside 0.01 Hz in a 10 s record (raw bin spacing 0.1 Hz).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view


@dataclass(frozen=True)
class SpectralLine:
    """A known frequency of the machine and what causes it."""

    freq_hz: float
    label: str


@dataclass
class Peak:
    freq_hz: float
    amplitude_g: float
    label: str = ""

    def to_json(self) -> dict:
        return {"freq_hz": self.freq_hz, "amplitude_g": self.amplitude_g, "label": self.label}


def label_peaks(peaks: list[Peak], lines: Sequence[SpectralLine], tolerance_hz: float) -> list[Peak]:
    """Give each peak the label of the nearest known line within ``tolerance_hz``."""
    for p in peaks:
        best = min(lines, key=lambda ln: abs(ln.freq_hz - p.freq_hz), default=None)
        if best is not None and abs(best.freq_hz - p.freq_hz) <= tolerance_hz:
            p.label = best.label
        else:
            p.label = "unlabelled"
    return peaks


def _parabolic_log(y: np.ndarray, k: int) -> tuple[float, float]:
    """Offset (in bins) and height of the vertex of a parabola through log y[k-1:k+2]."""
    if k <= 0 or k >= y.size - 1:
        return 0.0, float(y[k])
    a, b, c = np.log(np.maximum(y[k - 1 : k + 2], 1e-300))
    den = a - 2 * b + c
    if den >= 0:
        return 0.0, float(y[k])
    delta = 0.5 * (a - c) / den
    return float(delta), float(np.exp(b - 0.25 * (a - c) * delta))


def find_peaks(freq: np.ndarray, spec: np.ndarray, *, min_separation_hz: float, min_freq_hz: float,
               threshold: float, max_peaks: int) -> list[Peak]:
    """Local maxima of ``spec`` above ``threshold``, at least ``min_separation_hz`` apart,
    refined by log-parabolic interpolation; the ``max_peaks`` highest, by frequency."""
    df = float(freq[1] - freq[0])
    dist = max(1, int(round(min_separation_hz / df)))
    thr = np.broadcast_to(threshold, spec.shape)
    inner = np.arange(1, spec.size - 1)
    cand = inner[(spec[1:-1] > spec[:-2]) & (spec[1:-1] >= spec[2:]) & (spec[1:-1] > thr[1:-1])
                 & (freq[1:-1] >= min_freq_hz)]
    taken: list[int] = []
    for k in cand[np.argsort(-spec[cand])]:  # highest first; drop lower maxima within `dist`
        if all(abs(int(k) - j) >= dist for j in taken):
            taken.append(int(k))
            if len(taken) == max_peaks:
                break
    idx = np.array(taken, dtype=np.int64)
    peaks = []
    for k in idx:
        delta, height = _parabolic_log(spec, int(k))
        peaks.append(Peak(float(freq[k] + delta * df), height))
    return sorted(peaks, key=lambda p: p.freq_hz)


def chi2_quantile(dof: int, q: float) -> float:
    """Quantile ``q`` of the chi-squared distribution: exact for 2 degrees of freedom,
    Wilson-Hilferty otherwise (high by at most ~8 % at the far tail for 4 dof, less for
    more: it only sets how conservative the peak threshold is)."""
    if dof == 2:
        return -2.0 * np.log1p(-q)
    from statistics import NormalDist

    z = NormalDist().inv_cdf(q)
    h = 2.0 / (9.0 * dof)
    return float(dof * max(1.0 - h + z * np.sqrt(h), 0.0) ** 3)


def noise_threshold(spec: np.ndarray, factor: float, stride: int = 1, window_bins: int = 31) -> np.ndarray:
    """Peak threshold per bin: ``factor`` x the larger of the spectrum's global median and
    its running median over ``window_bins`` raw bins (``stride`` padded bins per raw bin).

    A Rayleigh-distributed noise bin exceeds 5 x its median with probability ~1e-8; the
    running median keeps the side lobes of broad features (a step, a drift) from
    counting as tones.
    """
    raw = spec[::stride]
    if raw.size < 3:
        return np.full(spec.size, np.inf)
    half = min(window_bins, raw.size | 1) // 2
    padded = np.pad(raw, half, mode="edge")
    local = np.median(sliding_window_view(padded, 2 * half + 1), axis=1)
    floor = np.maximum(local, np.median(raw[1:]))
    return factor * np.interp(np.arange(spec.size) / stride, np.arange(raw.size), floor)


@dataclass
class AmplitudeSpectrum:
    """High-resolution amplitude spectrum (gf) of one clean stretch of a record."""

    freq_hz: np.ndarray
    amplitude_g: np.ndarray
    start_s: float
    duration_s: float
    resolution_hz: float  # 1 / duration: the raw bin spacing before zero padding
    peaks: list[Peak] = field(default_factory=list)

    def to_json(self) -> dict:
        return {
            "start_s": self.start_s,
            "duration_s": self.duration_s,
            "resolution_hz": self.resolution_hz,
            "peaks": [p.to_json() for p in self.peaks],
        }


def amplitude_spectrum(x: np.ndarray, rate_hz: float, *, pad: int = 16, start_s: float = 0.0,
                       peak_factor: float = 5.0, max_peaks: int = 8) -> AmplitudeSpectrum:
    """Hann-windowed, zero-padded amplitude spectrum of ``x`` (gf) with peaks found.

    Parameters
    ----------
    x : ndarray
        Uniformly sampled tension, gf. Its mean is removed.
    rate_hz : float
    pad : int
        Zero-padding factor (FFT length = next power of two >= pad * len(x)).
    start_s : float
        Time of the first sample, s (kept with the spectrum).
    peak_factor : float
        Peaks must exceed this multiple of the spectrum's median (its noise floor).
    max_peaks : int
        At most this many peaks, the largest.
    """
    x = np.asarray(x, dtype=np.float64)
    n = x.size
    if n < 16:
        raise ValueError("amplitude spectrum needs at least 16 samples")
    w = np.hanning(n)
    nfft = 1 << int(np.ceil(np.log2(pad * n)))
    spec = 2.0 * np.abs(np.fft.rfft((x - x.mean()) * w, nfft)) / w.sum()
    freq = np.fft.rfftfreq(nfft, 1.0 / rate_hz)
    raw_res = rate_hz / n
    # the floor is estimated on the unpadded grid so that padding does not bias it
    floor = noise_threshold(spec, peak_factor, stride=max(1, nfft // n))
    peaks = find_peaks(freq, spec, min_separation_hz=2.0 * raw_res, min_freq_hz=1.5 * raw_res,
                       threshold=floor, max_peaks=max_peaks)
    return AmplitudeSpectrum(freq, spec, start_s, n / rate_hz, raw_res, peaks)


class WelchAccumulator:
    """Welch PSD (gf^2/Hz) accumulated over a stream of samples.

    Segments of ``nperseg`` samples, Hann window, ``overlap`` fraction, mean removed per
    segment. A segment containing an unusable sample or a timing break is skipped and
    counted, so NaNs, saturation and gaps never enter the estimate.
    """

    def __init__(self, rate_hz: float, nperseg: int, overlap: float = 0.5) -> None:
        self.rate = float(rate_hz)
        self.nperseg = int(nperseg)
        self.step = max(1, int(round(self.nperseg * (1 - overlap))))
        # periodic Hann, as scipy.signal.get_window("hann", n) (the Welch default)
        self.window = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(self.nperseg) / self.nperseg)
        self._wdc = np.fft.rfft(self.window)  # spectrum of the window: removes each segment's mean
        self.scale = 1.0 / (self.rate * np.sum(self.window**2))
        self.psd_sum = np.zeros(self.nperseg // 2 + 1)
        self.segments = 0
        self.skipped = 0
        self._x = np.zeros(0)
        self._unusable = np.zeros(0, dtype=bool)
        self._breaks = np.zeros(0, dtype=bool)

    def update(self, x: np.ndarray, usable: np.ndarray, breaks: np.ndarray | None = None) -> None:
        """Add samples; ``breaks[i]`` marks a discontinuity between sample i-1 and i."""
        if breaks is None:
            breaks = np.zeros(x.size, dtype=bool)
        xs = np.concatenate((self._x, np.where(usable, x, 0.0)))
        us = np.concatenate((self._unusable, ~usable))
        bs = np.concatenate((self._breaks, breaks))
        n = xs.size
        if n < self.nperseg:
            self._x, self._unusable, self._breaks = xs, us, bs
            return
        nseg = (n - self.nperseg) // self.step + 1
        segs = sliding_window_view(xs, self.nperseg)[:: self.step][:nseg]
        if us.any() or bs.any():
            cu = np.concatenate(([0], np.cumsum(us)))
            cb = np.concatenate(([0], np.cumsum(bs)))
            s = np.arange(nseg) * self.step
            # an unusable sample anywhere in the segment, or a break after its first sample
            good = (cu[s + self.nperseg] - cu[s] + cb[s + self.nperseg] - cb[s + 1]) == 0
            segs = segs[good]
        else:
            good = np.ones(nseg, dtype=bool)
        self.skipped += int(nseg - good.sum())
        if segs.shape[0]:
            spec = np.fft.rfft(segs * self.window, axis=1)
            spec -= segs.mean(axis=1, keepdims=True) * self._wdc  # = rfft(window * (seg - mean))
            self.psd_sum += (spec.real**2 + spec.imag**2).sum(axis=0)
            self.segments += int(segs.shape[0])
        keep = nseg * self.step
        self._x, self._unusable, self._breaks = xs[keep:], us[keep:], bs[keep:]

    @property
    def freq_hz(self) -> np.ndarray:
        """The frequencies of the averaged spectrum's bins [Hz]."""
        return np.fft.rfftfreq(self.nperseg, 1.0 / self.rate)

    def psd(self) -> np.ndarray:
        """One-sided PSD in gf^2/Hz (NaN if no segment was usable)."""
        if self.segments == 0:
            return np.full(self.psd_sum.size, np.nan)
        p = self.psd_sum * self.scale / self.segments
        p[1:] *= 2.0
        if self.nperseg % 2 == 0:
            p[-1] /= 2.0
        return p

    def peaks(self, *, factor: float = 5.0, max_peaks: int = 8) -> list[Peak]:
        """Peaks of the PSD, reported as amplitude (gf) of an equivalent sine: sqrt(2 P df_enbw)."""
        if self.segments == 0:
            return []
        p = self.psd()
        df = self.rate / self.nperseg
        # same false-alarm probability per bin as `factor` x median on one amplitude
        # spectrum (Rayleigh: exp(-factor^2 ln 2)), for an average of K segments (chi^2, 2K dof)
        dof = 2 * self.segments
        p_fa = np.exp(-(factor**2) * np.log(2.0))
        floor = noise_threshold(p, chi2_quantile(dof, 1.0 - p_fa) / chi2_quantile(dof, 0.5))
        found = find_peaks(self.freq_hz, p, min_separation_hz=2 * df, min_freq_hz=1.5 * df,
                           threshold=floor, max_peaks=max_peaks)
        enbw = self.rate * np.sum(self.window**2) / np.sum(self.window) ** 2
        for pk in found:
            pk.amplitude_g = float(np.sqrt(2.0 * pk.amplitude_g * enbw))
        return found

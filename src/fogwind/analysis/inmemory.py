"""The in-memory reference path: whole arrays, plain numpy/scipy, no streaming.

It exists to check the streaming analysis (tests compare both on the same data) and as
the peer in ``benchmarks/record_speed.py``. It assumes a clean, uniformly sampled
record (no NaN, no gaps): exactly what it is compared on.
"""

from __future__ import annotations

import numpy as np

from fogwind.analysis.averaging import block_means


def excursion_runs(x: np.ndarray, set_point: float, band: float) -> tuple[int, int]:
    """(number of runs, number of samples) with |x - set_point| > band."""
    out = np.abs(x - set_point) > band
    starts = np.count_nonzero(out[1:] & ~out[:-1]) + int(out[0]) if out.size else 0
    return int(starts), int(out.sum())


def analyze_in_memory(x: np.ndarray, rate_hz: float, set_point: float, *, block_s: float = 0.05,
                      band: float = 1.0, nperseg: int = 2048) -> dict:
    """Statistics, 50 ms averages, excursions and Welch PSD of a whole array ``x`` (gf)."""
    from scipy.signal import welch

    m = max(1, int(round(block_s * rate_hz)))
    avg = block_means(x, m)
    f, p = welch(x, fs=rate_hz, nperseg=min(nperseg, x.size), detrend="constant")
    runs, samples = excursion_runs(x, set_point, band)
    aruns, asamples = excursion_runs(avg, set_point, band)
    q = np.percentile(x, [1, 5, 50, 95, 99], method="inverted_cdf")  # an order statistic, as streamed
    return {
        "n": int(x.size),
        "mean_g": float(x.mean()),
        "std_g": float(x.std()),
        "percentiles_g": dict(zip(("p1", "p5", "p50", "p95", "p99"), map(float, q))),
        "avg_mean_g": float(avg.mean()),
        "avg_std_g": float(avg.std()),
        "blocks": int(avg.size),
        "excursions_raw": runs,
        "excursion_samples_raw": samples,
        "excursions_averaged": aruns,
        "welch_f": f,
        "welch_psd": p,
    }

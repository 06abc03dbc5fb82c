"""Raw ADC counts -> gram-force, and where the converter saturates.

The thesis's DAQ is a 16-bit board (thesis 4.3). A DAQ export may hold raw counts;
tension is then ``(counts - offset_counts) * gain_g_per_count``. A sample at either
end of the converter's range (0 or 65535 unsigned, -32768 or 32767 signed) is
saturated: the true tension is beyond it, so it is flagged, never averaged in.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CountsCalibration:
    """Linear load-cell calibration of raw ADC counts.

    Parameters
    ----------
    gain_g_per_count : float
        Gram-force per count (non-zero; negative if the amplifier inverts).
    offset_counts : float
        Counts at zero tension.
    bits : int
        Converter resolution (16 on the thesis's board).
    signed : bool
        Two's-complement counts (range -2**(bits-1) .. 2**(bits-1)-1) instead of 0 .. 2**bits-1.
    """

    gain_g_per_count: float
    offset_counts: float = 0.0
    bits: int = 16
    signed: bool = False

    @property
    def count_range(self) -> tuple[int, int]:
        """(lowest, highest) raw count the ADC gives: its end of range, signed or not."""
        if self.signed:
            return -(2 ** (self.bits - 1)), 2 ** (self.bits - 1) - 1
        return 0, 2**self.bits - 1

    def to_grams(self, counts: np.ndarray) -> np.ndarray:
        """Tension in gf of raw counts (NaN stays NaN)."""
        return (np.asarray(counts, dtype=np.float64) - self.offset_counts) * self.gain_g_per_count

    def saturated(self, counts: np.ndarray) -> np.ndarray:
        """Mask of counts at (or beyond) the converter's end of range."""
        lo, hi = self.count_range
        c = np.asarray(counts)
        return (c <= lo) | (c >= hi)

    def to_counts(self, grams: np.ndarray) -> np.ndarray:
        """Inverse: what the converter reads for a tension, rounded and clipped to its range."""
        lo, hi = self.count_range
        c = np.rint(np.asarray(grams, dtype=np.float64) / self.gain_g_per_count + self.offset_counts)
        return np.clip(c, lo, hi).astype(np.int64)

"""50 ms block averages: what the coil really gets (thesis 4.3), computed on a stream.

Blocks are consecutive runs of ``m = round(block_s * rate)`` samples counted from the
first sample of the record (25 samples at 500 Hz). A block is *valid* only if every
sample in it is usable and no timing break falls inside it; invalid blocks are
reported and kept out of the averaged statistics. A last incomplete block is dropped.
"""

from __future__ import annotations

import numpy as np


def block_size(block_s: float, rate_hz: float) -> int:
    """Samples per block (at least 1)."""
    if not block_s > 0:
        raise ValueError(f"block length must be > 0 s (got {block_s})")
    return max(1, int(round(block_s * rate_hz)))


class Blocker:
    """Cut a stream of equal-length arrays into whole blocks of ``m`` samples."""

    def __init__(self, m: int) -> None:
        self.m = int(m)
        self._rest: dict[str, np.ndarray] | None = None

    def push(self, arrays: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Return the complete blocks as ``(n_blocks, m)`` arrays; keep the remainder."""
        if self._rest:
            arrays = {k: np.concatenate((self._rest[k], v)) for k, v in arrays.items()}
        n = next(iter(arrays.values())).size
        nb = n // self.m
        cut = nb * self.m
        self._rest = {k: v[cut:] for k, v in arrays.items()}
        return {k: v[:cut].reshape(nb, self.m) for k, v in arrays.items()}

    @property
    def remainder(self) -> int:
        """Samples held back for the next block (fewer than a block) [samples]."""
        return 0 if not self._rest else next(iter(self._rest.values())).size


def block_means(x: np.ndarray, m: int) -> np.ndarray:
    """In-memory block means of ``x`` (drops a last incomplete block)."""
    nb = x.size // m
    return x[: nb * m].reshape(nb, m).mean(axis=1)


class BlockSeries:
    """Per-block time, mean, within-block std and validity of one channel, accumulated."""

    def __init__(self) -> None:
        self._t: list[np.ndarray] = []
        self._mean: list[np.ndarray] = []
        self._std: list[np.ndarray] = []
        self._valid: list[np.ndarray] = []

    def update(self, t: np.ndarray, x: np.ndarray, usable: np.ndarray, breaks: np.ndarray) -> None:
        """Add blocks: arrays of shape (n_blocks, m)."""
        if t.shape[0] == 0:
            return
        valid = usable.all(axis=1) & ~breaks[:, 1:].any(axis=1)
        xs = np.where(usable, x, 0.0)
        mean = xs.mean(axis=1)
        std = np.sqrt(np.maximum((xs * xs).mean(axis=1) - mean * mean, 0.0))
        mean[~valid] = np.nan
        std[~valid] = np.nan
        self._t.append(t.mean(axis=1))
        self._mean.append(mean)
        self._std.append(std)
        self._valid.append(valid)

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(t_center_s, mean_g, within_block_std_g, valid) over all blocks so far."""
        if not self._t:
            e = np.zeros(0)
            return e, e, e, np.zeros(0, dtype=bool)
        return (np.concatenate(self._t), np.concatenate(self._mean), np.concatenate(self._std),
                np.concatenate(self._valid))

"""Fiber diameter along the fiber: a seedable random profile with a correlation length.

d(z) = d0 (1 + tol * u(z)), z from fiber end 1 (m). u is a stationary Gauss-Markov
process (exponential autocorrelation exp(-|dz| / correlation_length)) with standard
deviation 1/2, clipped to [-1, 1], so the diameter stays within +-tol of nominal and
reaches the bounds now and then (thesis 2.1: up to +-10 %).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DiameterProfile:
    """Diameter on a regular grid of fiber positions; evaluate with :meth:`at`."""

    z_m: np.ndarray
    diameter_m: np.ndarray
    nominal_m: float

    @classmethod
    def random(
        cls,
        length_m: float,
        nominal_m: float,
        tolerance: float,
        correlation_length_m: float,
        seed: int,
        step_m: float | None = None,
    ) -> "DiameterProfile":
        """Random profile; ``tolerance`` as a fraction (0.1 = +-10 %).

        The Gaussian process is sampled exactly by circulant embedding (FFT) of its
        exponential covariance, which is positive definite on the doubled circle.
        """
        step = step_m or min(0.05, correlation_length_m / 10.0)
        n = int(math.ceil(length_m / step)) + 1
        z = np.linspace(0.0, length_m, n)
        lags = np.arange(n) * (z[1] - z[0])
        cov = np.exp(-lags / correlation_length_m)
        row = np.concatenate((cov, cov[-2:0:-1]))
        eig = np.clip(np.fft.fft(row).real, 0.0, None)
        rng = np.random.default_rng(seed)
        m = row.size
        white = rng.standard_normal(m) + 1j * rng.standard_normal(m)
        g = np.fft.fft(np.sqrt(eig / m) * white).real[:n]
        u = np.clip(0.5 * g, -1.0, 1.0)
        return cls(z, nominal_m * (1.0 + tolerance * u), nominal_m)

    @classmethod
    def constant(cls, length_m: float, nominal_m: float) -> "DiameterProfile":
        """A fiber of ``length_m`` [m] with the diameter ``nominal_m`` [m] all along."""
        return cls(np.array([0.0, length_m]), np.array([nominal_m, nominal_m]), nominal_m)

    @classmethod
    def from_spec(cls, spec, tolerance: float | None = None) -> "DiameterProfile":
        """The spec's profile (``fiber.diameter_tolerance_pct``, ``placement`` keys)."""
        tol = spec.fiber.diameter_tolerance_pct / 100.0 if tolerance is None else tolerance
        if tol == 0:
            return cls.constant(spec.fiber.length_m, spec.fiber_diameter_m)
        p = spec.placement
        return cls.random(spec.fiber.length_m, spec.fiber_diameter_m, tol, p.correlation_length_m, p.seed)

    def at(self, z_m):
        """Diameter at fiber position(s) ``z_m`` (m from end 1), m."""
        return np.interp(z_m, self.z_m, self.diameter_m)

    def at_s(self, s_m, fiber_length_m: float):
        """Diameter at signed distance(s) ``s_m`` from the midpoint, m."""
        return self.at(np.asarray(s_m) + fiber_length_m / 2.0)

"""Load-cell reading of a rotating supply unit and its compensation (thesis 3.5).

While a unit rides on the shaft the guide-wheel assembly sitting on the load cell
adds its weight component and its centripetal load to the reading (Fig. 3.4). The
twin's reading, in gram-force, added to the true fiber tension::

    m (cos theta - 1) + c w^2 + k w cos(theta + pi/4)      (modelled: thesis eq. 5 terms)
    + r(w) sin(2 theta + 0.6) + noise                     (calibrated: what eq. 5 leaves)

with ``theta`` the unit's orientation (0 upright) [rad], ``w`` its rotation rate [dps].

What is modelled and what is calibrated
---------------------------------------
* ``m = 30.6 g``, ``c = 6.57e-5 g/dps^2``, ``k = 0.007 g/dps``: the thesis's constants,
  used both in the twin's load and in the compensation. So eq. 4 removes the first
  two terms exactly and eq. 5 all three (``tests/machine/test_ride.py`` proves it to
  float precision, and that eq. 5's residual variance is eq. 4's minus exactly the
  variance of the k-term, ``(k w)^2 / 2``, whatever the rest is).
* ``r(w) = ripple_g (|w| / 100 dps)^ripple_exponent`` (wheel eccentricity,
  misalignment; zero at rest) and white noise of ``noise_std_g``: NOT from the thesis.
  ``ripple_g`` and ``ripple_exponent`` were chosen so the eq. 4 residual peaks come out
  near Fig. 3.5's +-2.5 g at 60 dps and +-5 g at 270 dps. Those two figures are
  therefore calibration targets, not predictions; the eq. 5 peaks (which the thesis
  only calls "less") follow from the model once that calibration is made.
"""

from __future__ import annotations

import numpy as np

from fogwind import units
from fogwind.machine.params import RideLoadCellParams


def residual_amplitude_g(w_dps, p: RideLoadCellParams):
    """Amplitude of the 2-theta ripple eq. 5 leaves, ``r(w) = ripple_g (|w| / 100 dps)^ripple_exponent`` [g]."""
    return p.ripple_g * (np.abs(np.asarray(w_dps, dtype=float)) / 100.0) ** p.ripple_exponent


def guide_wheel_load_g(theta, w_dps, p: RideLoadCellParams, rng: np.random.Generator | None = None):
    """What the guide-wheel assembly adds to the ride load-cell reading [g]."""
    theta = np.asarray(theta, dtype=float)
    w = np.asarray(w_dps, dtype=float)
    load = (p.m_g * (np.cos(theta) - 1.0) + p.c_g_per_dps2 * w**2
            + p.k_g_per_dps * w * np.cos(theta + np.pi / 4)
            + residual_amplitude_g(w, p) * np.sin(2.0 * theta + 0.6))
    if rng is not None and p.noise_std_g > 0:
        load = load + rng.normal(0.0, p.noise_std_g, size=np.shape(load))
    return load


def compensation_eq4(theta, w_dps, p: RideLoadCellParams):
    """Thesis eq. 4: ``F_comp = m (cos theta - 1) + c w^2`` [g]; subtract from the reading."""
    theta = np.asarray(theta, dtype=float)
    w = np.asarray(w_dps, dtype=float)
    return p.m_g * (np.cos(theta) - 1.0) + p.c_g_per_dps2 * w**2


def compensation_eq5(theta, w_dps, p: RideLoadCellParams):
    """Thesis eq. 5: eq. 4 ``+ k w cos(theta + pi/4)`` [g]."""
    theta = np.asarray(theta, dtype=float)
    w = np.asarray(w_dps, dtype=float)
    return compensation_eq4(theta, w, p) + p.k_g_per_dps * w * np.cos(theta + np.pi / 4)


def residual_study(p: RideLoadCellParams, speeds_dps=(60.0, 270.0), revolutions: float = 3.0,
                   seed: int = 0) -> list[dict]:
    """Spin an unloaded unit (no fiber, as in Fig. 3.4) at each speed; residuals per equation.

    Returns one dict per speed: ``speed_dps``, ``raw_peak_g`` (max |reading|),
    ``eq4_peak_g``, ``eq5_peak_g`` (max |reading - F_comp|), ``eq4_std_g``, ``eq5_std_g``.
    """
    rng = np.random.default_rng(seed)
    rows = []
    for w in speeds_dps:
        duration = revolutions * 360.0 / w
        t = np.arange(0.0, duration, 1.0 / p.sample_rate_hz)
        theta = units.deg_to_rad(w * t)
        reading = guide_wheel_load_g(theta, np.full_like(t, w), p, rng)
        r4 = reading - compensation_eq4(theta, w, p)
        r5 = reading - compensation_eq5(theta, w, p)
        rows.append({
            "speed_dps": float(w),
            "raw_peak_g": float(np.max(np.abs(reading))),
            "eq4_peak_g": float(np.max(np.abs(r4))),
            "eq5_peak_g": float(np.max(np.abs(r5))),
            "eq4_std_g": float(np.std(r4)),
            "eq5_std_g": float(np.std(r5)),
        })
    return rows

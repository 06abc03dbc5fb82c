"""Sagnac scale factor, drift grades and attenuation (thesis 1.2, 1.4, eqs. 1-3).

SI inside: lengths in m, rates in rad/s, phases in rad. Rate errors for people are
in deg/h (``units.rads_to_dph``).
"""

from __future__ import annotations

import math

from fogwind import units

#: Drift grade bands in deg/h (thesis 1.4): upper limits, best grade first. The thesis
#: defines strategic < 0.01, navigation < 0.1 and tactical >= 1 deg/h; the band between
#: 0.1 and 1 deg/h is not named there and is reported as "intermediate".
GRADE_BANDS_DPH: tuple[tuple[str, float], ...] = (
    ("strategic", 0.01),
    ("navigation", 0.1),
    ("intermediate", 1.0),
    ("tactical", math.inf),
)


def sagnac_path_difference(area_m2: float, rate_rads: float) -> float:
    """Path length difference dL = 4 A Omega / c0 (eq. 1), m, for enclosed area A (m^2)."""
    return 4.0 * area_m2 * rate_rads / units.C0


def sagnac_phase(area_m2: float, rate_rads: float, wavelength_m: float) -> float:
    """Sagnac phase dphi = 8 pi A Omega / (lambda0 c0) (eq. 2), rad.

    ``area_m2`` is the effective sensing area N A (sum of the turns' enclosed areas).
    """
    return 8.0 * math.pi * area_m2 * rate_rads / (wavelength_m * units.C0)


def scale_factor(length_m: float, mean_diameter_m: float, wavelength_m: float) -> float:
    """Sagnac scale factor dphi/dOmega = 2 pi L D / (lambda0 c0), rad per rad/s (= s)."""
    return 2.0 * math.pi * length_m * mean_diameter_m / (wavelength_m * units.C0)


def earth_rate_phase(length_m: float, mean_diameter_m: float, wavelength_m: float) -> float:
    """Sagnac phase at the sidereal Earth rate (15.04 deg/h), rad."""
    return scale_factor(length_m, mean_diameter_m, wavelength_m) * units.dph_to_rads(units.EARTH_RATE_DPH)


def grade(drift_dph: float) -> str:
    """Name of the grade band a bias drift (deg/h, magnitude) falls in."""
    drift = abs(drift_dph)
    for name, limit in GRADE_BANDS_DPH:
        if drift < limit:
            return name
    return GRADE_BANDS_DPH[-1][0]


def attenuation_db(power_in_w: float, power_out_w: float) -> float:
    """Attenuation 10 log10(P_in / P_out), dB, positive for a loss.

    The thesis prints eq. 3 as ``A = -10 log(P_i/P_o)``; the extracted text is garbled
    and the sign there would make a loss negative. We use the usual positive-loss form.
    """
    if power_in_w <= 0 or power_out_w <= 0:
        raise ValueError("powers must be > 0")
    return 10.0 * math.log10(power_in_w / power_out_w)


def output_power(power_in_w: float, loss_db: float) -> float:
    """Power after a loss of ``loss_db`` dB."""
    return power_in_w * 10.0 ** (-loss_db / 10.0)

"""Shupe error of a wind plan: thermally induced non-reciprocity, turn by turn.

    Omega_E = n / (L D) (dn/dT + n alpha) * integral_0^L dT/dt(z) (2 z - L) dz

(REFERENCE.md; Shupe, Appl. Opt. 19(5):654, 1980), z along the fiber from end 1.
With s = z - L/2 the signed distance from the midpoint, the weight is 2 s. Taken
turn by turn, the field is evaluated at each turn's centre (r, x) and the weight
integrates exactly over the turn: sum_i dT/dt_i 2 s_i l_i. L is the whole fiber
(leads included: they are outside the field), D the plan's mean diameter.

Sign: a positive rate error is the rotation rate the gyro reads (rad/s) for a field
that heats the fiber nearer end 2 (s > 0) faster.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fogwind import optics, units
from fogwind.coil.fields import Field


def shupe_coefficient(spec, plan) -> float:
    """n (dn/dT + n alpha) / (L D), 1/(K m^2) times (K/s m^2) -> rad/s."""
    f = spec.fiber
    n = f.effective_index
    return n * (f.dn_dT_per_K + n * f.expansion_per_K) / (plan.fiber_length_m * plan.mean_diameter_m)


def shupe_weights(plan) -> np.ndarray:
    """Per-turn Shupe weight 2 s l (m^2): the error of a turn per K/s is coefficient x weight."""
    t = plan.turns
    return 2.0 * t.s_m * t.length_m


def shupe_integral(plan, field: Field) -> float:
    """sum_i dT/dt(r_i, x_i) 2 s_i l_i, K m^2 / s."""
    t = plan.turns
    rate = np.asarray(field(t.r_m, t.x_m), dtype=float)
    return float(np.sum(rate * shupe_weights(plan)))


def shupe_rate(spec, plan, field: Field) -> float:
    """Shupe rate error Omega_E of ``plan`` under ``field``, rad/s."""
    return shupe_coefficient(spec, plan) * shupe_integral(plan, field)


@dataclass(frozen=True)
class ShupeResult:
    """Rate error of one plan under one field."""

    field: str
    rate_error_dph: float
    asymmetric_length_m: float
    grade: str

    def to_json(self) -> dict:
        return dict(self.__dict__)


def evaluate(spec, plan, name: str, field: Field, amplitude_k_per_s: float) -> ShupeResult:
    """Rate error (deg/h), effective asymmetric length and grade band of ``plan`` under ``field``.

    The effective asymmetric length is the fiber length which, heated at
    ``amplitude_k_per_s`` right at one end without its mirror (weight L), gives the same
    integral: |integral| / (L x amplitude).
    """
    integral = shupe_integral(plan, field)
    rate = shupe_coefficient(spec, plan) * integral
    dph = units.rads_to_dph(rate)
    asym = abs(integral) / (plan.fiber_length_m * amplitude_k_per_s) if amplitude_k_per_s else math.nan
    return ShupeResult(name, dph, asym, optics.grade(dph))

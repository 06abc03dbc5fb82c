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

#: the field rate the as-wound Shupe figures are per (K/min), as ``fogwind coil thermal`` reports
SHUPE_RATE_K_PER_MIN = 1.0


def shupe_coefficient(spec, plan) -> float:
    """n (dn/dT + n alpha) / (L D), 1/(K m^2) times (K/s m^2) -> rad/s."""
    f = spec.fiber
    n = f.effective_index
    return n * (f.dn_dT_per_K + n * f.expansion_per_K) / (plan.fiber_length_m * plan.mean_diameter_m)


def shupe_as_wound(spec, plan, placed) -> dict[str, float]:
    """Shupe rate error [deg/h] per :data:`SHUPE_RATE_K_PER_MIN` of each built-in field, over
    the placed turns (a :class:`~fogwind.coil.placement.PlacementResult`, or a plan's ``turns``): ``shupe_<field>_dph`` (``one-sided`` as ``one_sided``)."""
    from fogwind.coil.fields import BUILTIN_FIELDS, WindingExtent, builtin_field
    from fogwind.coil.geometry import CoilGeometry

    amplitude = units.k_per_min_to_k_per_s(SHUPE_RATE_K_PER_MIN)
    extent = WindingExtent.of_plan(plan, spec.fiber_diameter_m, spec.width_m)
    length = CoilGeometry.from_spec(spec).turn_length(placed.r_m)
    weights = 2.0 * placed.s_m * np.asarray(length, dtype=float)
    coefficient = shupe_coefficient(spec, plan)
    out = {}
    for name in BUILTIN_FIELDS:
        rate = np.asarray(builtin_field(name, extent, amplitude)(placed.r_m, placed.x_m), dtype=float)
        out[f"shupe_{name.replace('-', '_')}_dph"] = float(units.rads_to_dph(coefficient * float(np.sum(rate * weights))))
    return out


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


COMPARE_PATTERNS = ("dipole", "quadrupole", "octupole", "reverse-octupole")


@dataclass
class PatternThermal:
    """Shupe results of one pattern on the coil (or the refusal if it cannot be planned)."""

    pattern: str
    layers: int | None
    mean_diameter_m: float | None
    results: dict[str, ShupeResult]
    error: str | None = None

    def to_json(self) -> dict:
        out = {"pattern": self.pattern, "layers": self.layers, "mean_diameter_m": self.mean_diameter_m,
               "results": {k: v.to_json() for k, v in self.results.items()}}
        if self.error:
            out["error"] = self.error
        return out


@dataclass
class ThermalReport:
    """Shupe rate error per field for the spec's pattern and, optionally, the others."""

    rate_k_per_min: float
    fields: list[str]
    patterns: list[PatternThermal]

    def to_json(self) -> dict:
        return {"rate_k_per_min": self.rate_k_per_min, "fields": self.fields,
                "patterns": [p.to_json() for p in self.patterns]}

    def plot(self, path) -> None:
        """Bar chart of |rate error| (deg/h, log scale) per pattern and field."""
        from fogwind.cli_support import use_agg

        use_agg()
        import matplotlib.pyplot as plt

        ok = [p for p in self.patterns if not p.error]
        fig, ax = plt.subplots(figsize=(9, 4.5))
        width = 0.8 / len(self.fields)
        for i, field in enumerate(self.fields):
            values = [max(abs(p.results[field].rate_error_dph), 1e-12) for p in ok]
            ax.bar(np.arange(len(ok)) + i * width, values, width, label=field)
        for limit, name in ((0.01, "strategic"), (0.1, "navigation"), (1.0, "tactical")):
            ax.axhline(limit, color="grey", linestyle=":", linewidth=0.8)
            ax.text(len(ok) - 0.4, limit, name, fontsize=7, va="bottom", ha="right", color="grey")
        ax.set_xticks(np.arange(len(ok)) + 0.4 - width / 2)
        ax.set_xticklabels([f"{p.pattern}\n[{p.layers} layers]" for p in ok], fontsize=8)
        ax.set_yscale("log")
        ax.set_ylabel(f"|Shupe rate error| (deg/h) per {self.rate_k_per_min:g} K/min")
        ax.legend(fontsize=8)
        ax.set_title("Thermal sensitivity by winding pattern (same mandrel and fiber)")
        fig.tight_layout()
        from fogwind.outputs import save_figure

        save_figure(fig, path, dpi=150)
        plt.close(fig)

    def render_text(self) -> str:
        head = f"Shupe rate error, deg/h, per {self.rate_k_per_min:g} K/min field (asymmetric length in m)"
        width = max(len(f) for f in self.fields) + 24
        lines = [head, "pattern".ljust(18) + "".join(f.ljust(width) for f in self.fields)]
        for p in self.patterns:
            if p.error:
                lines.append(p.pattern.ljust(18) + f"refused: {p.error}")
                continue
            cells = [f"{p.results[f].rate_error_dph:+.3e} ({p.results[f].asymmetric_length_m:.3g})".ljust(width)
                     for f in self.fields]
            lines.append(f"{p.pattern} [{p.layers}]".ljust(18) + "".join(cells))
        return "\n".join(lines)


def pattern_thermal(spec, fields: dict[str, object], amplitude_k_per_s: float, refusals_raise: bool = True) -> PatternThermal:
    """Plan ``spec`` and evaluate every field; a refused plan raises, or is recorded.

    ``fields`` maps a name to a builtin field name or to ``(lambda extent: field)``.
    """
    from fogwind.coil.fields import WindingExtent, builtin_field
    from fogwind.coil.plan import build_plan
    from fogwind.errors import InputError

    name = spec.winding.pattern
    try:
        plan = build_plan(spec)
    except InputError as exc:
        if refusals_raise:
            raise
        return PatternThermal(name, None, None, {}, str(exc))
    extent = WindingExtent.of_plan(plan, spec.fiber_diameter_m, spec.width_m)
    results = {}
    for label, maker in fields.items():
        if isinstance(maker, str):
            field, amplitude = builtin_field(maker, extent, amplitude_k_per_s), amplitude_k_per_s
        else:  # a user field is absolute (K/s); its amplitude is its largest rate on the turns
            field = maker(extent)
            amplitude = float(np.max(np.abs(field(plan.turns.r_m, plan.turns.x_m))))
        results[label] = evaluate(spec, plan, label, field, amplitude)
    return PatternThermal(name, len(plan.layers), plan.mean_diameter_m, results)


def thermal_report(spec, compare: bool = False, rate_k_per_min: float = 1.0, user_fields: dict | None = None) -> ThermalReport:
    """Rate errors of the spec's pattern (and, with ``compare``, of the single-ended coil and
    the symmetric patterns on the same mandrel and fiber) under the built-in fields and
    ``user_fields`` (name -> ``extent -> field``)."""
    from fogwind.coil.fields import BUILTIN_FIELDS

    amplitude = units.k_per_min_to_k_per_s(rate_k_per_min)
    fields: dict[str, object] = {f: f for f in BUILTIN_FIELDS}
    fields.update(user_fields or {})
    entries = [pattern_thermal(spec, fields, amplitude)]
    if compare:
        for pat in (spec.winding.type, *COMPARE_PATTERNS):
            if pat != spec.winding.pattern:
                entries.append(pattern_thermal(spec.with_pattern(pat), fields, amplitude, refusals_raise=False))
    return ThermalReport(rate_k_per_min, list(fields), entries)

"""What the thesis model is calibrated against and judged on: conditions, figures, conclusions.

A *condition* is one shipped scenario (a thesis case: ``constant``, ``pid_slowzone``, ...)
with a *role*: ``fit`` (the calibration sees its figures: chapter 4's PID cases, section
4.3's noise records and PID winding) or ``predict`` (every feedforward condition: chapter 4
Figs 4.13-4.15, section 4.3 Figs 4.22 and 4.23, predicted from the posterior and never
seen by the calibration). Each condition is summarised by its *measures* [g]:

``true``  std of the true fiber tension at the load cell over the whole record (chapter 4:
          the thesis's figures are simulations of the true tension);
``raw``   std of the load cell's reading at 500 Hz (section 4.3: what the DAQ recorded);
``avg``   std of that reading's 50 ms block means;
``peak``  largest excursion of the reading from its mean (the jog record, Fig. 4.18);
``coil``, ``coil_avg``  std of what the coil receives (the tension at the product spool), raw
          and over 50 ms blocks: reported beside the load cell's, no thesis figure.

A *figure* is a thesis number for one measure of one condition, with the tolerance the
distance weights it by; a figure that a model input was solved one-to-one against
(``solved_by``) is consumed by that input and is not a calibration target. A *conclusion*
is a thesis ordering ``a < b`` (``a <= b`` where ``strict`` is false) of two measures, or
of a measure and a number.

The ids are the reproductions' (``chapter4.constant``, ``section4.3.pid_constant.avg``,
``chapter4.ordering.noise_raises_std``, ``section4.3.conclusion.ff_lowers_raw_constant``);
the thesis values come from the reproductions' tables (one home:
:data:`fogwind.tension.reproduce.THESIS_CASES`, :data:`fogwind.analysis.reproduce.THESIS`).
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Literal

import numpy as np

from fogwind import units

Role = Literal["fit", "predict"]
MEASURES = ("true", "raw", "avg", "peak", "coil", "coil_avg")
#: a figure is reproduced when the thesis value lies in the posterior-predictive 90 % interval
#: and that interval is no wider than this fraction of the thesis value either side
TOLERANCE = 0.25
#: a conclusion is reproduced when it holds in at least this share of posterior draws
CONCLUSION_SHARE = 0.9
#: the tolerance of an ordering's hinge term in the distance (a 10 % wrong-way ratio costs 1)
ORDERING_TOLERANCE = 0.10
#: seed offsets the calibration's runs draw from (0 is the shipped realisation; the reproductions
#: used 0-24): every run of a calibration gets another noise realisation
SEED_RANGE = (1000, 2**31 - 1)


@dataclass(frozen=True)
class Condition:
    """One thesis condition: a shipped scenario, its role and the measures that summarise it."""

    name: str
    role: Role
    measures: tuple[str, ...]
    source: str

    def keys(self) -> list[str]:
        """The summary-statistic keys of this condition: ``<name>.<measure>``."""
        return [f"{self.name}.{m}" for m in self.measures]


@dataclass(frozen=True)
class Figure:
    """A thesis figure [g]: one measure of one condition, weighted by ``tolerance`` (relative)."""

    id: str
    condition: str
    measure: str
    thesis: float
    source: str
    tolerance: float = TOLERANCE
    solved_by: str | None = None

    @property
    def key(self) -> str:
        """The summary-statistic key the figure is read from."""
        return f"{self.condition}.{self.measure}"


Operand = tuple[str, str] | float


@dataclass(frozen=True)
class Conclusion:
    """A thesis ordering: measure ``a`` below ``b`` (each ``(condition, measure)`` or a number [g])."""

    id: str
    text: str
    a: Operand
    b: Operand
    strict: bool = True

    def conditions(self) -> set[str]:
        """The conditions the conclusion compares."""
        return {op[0] for op in (self.a, self.b) if isinstance(op, tuple)}

    def values(self, stats: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        """(a, b) from per-draw summary statistics (arrays; numbers broadcast)."""
        def get(op):
            return np.asarray(op, float) if not isinstance(op, tuple) else np.asarray(stats[f"{op[0]}.{op[1]}"], float)
        return get(self.a), get(self.b)

    def holds(self, stats: dict[str, np.ndarray]) -> np.ndarray:
        """Whether the ordering holds, per draw (False where a figure is not finite)."""
        a, b = self.values(stats)
        ok = np.isfinite(a) & np.isfinite(b)
        return ok & ((a < b) if self.strict else (a <= b))

    def thesis_ratio(self, figures: dict[str, "Figure"]) -> float | None:
        """a / b from the thesis's numbers where it gives both, else None."""
        by_key = {f.key: f.thesis for f in figures.values()}
        vals = [op if not isinstance(op, tuple) else by_key.get(f"{op[0]}.{op[1]}") for op in (self.a, self.b)]
        return None if None in vals else float(vals[0] / vals[1])


@dataclass(frozen=True)
class TargetSet:
    """Conditions, figures and conclusions of one calibration problem (the thesis's by default)."""

    conditions: tuple[Condition, ...]
    figures: tuple[Figure, ...]
    conclusions: tuple[Conclusion, ...]
    sanity: bool = True

    def condition(self, name: str) -> Condition:
        """The condition called ``name`` (KeyError if none)."""
        for c in self.conditions:
            if c.name == name:
                return c
        raise KeyError(name)

    def role(self, name: str) -> Role:
        """``fit`` or ``predict``: the role of condition ``name``."""
        return self.condition(name).role

    def condition_names(self, role: Role | None = None) -> list[str]:
        """The conditions (of ``role``, all when None), in table order."""
        return [c.name for c in self.conditions if role is None or c.role == role]

    def calibration_figures(self, exclude: frozenset[str] = frozenset(), roles: tuple[Role, ...] = ("fit",)) -> list[Figure]:
        """The figures a calibration fits: of conditions in ``roles`` and not in ``exclude``,
        not consumed by a solved input."""
        return [f for f in self.figures if f.solved_by is None and self.role(f.condition) in roles
                and f.condition not in exclude]

    def calibration_conclusions(self, exclude: frozenset[str] = frozenset(),
                                roles: tuple[Role, ...] = ("fit",)) -> list[Conclusion]:
        """The orderings a calibration uses: every condition they compare in ``roles``, none excluded."""
        return [c for c in self.conclusions
                if all(self.role(n) in roles and n not in exclude for n in c.conditions())]

    def with_observed(self, observed: dict[str, float]) -> "TargetSet":
        """A copy whose figures are ``observed`` (figure id -> value [g]) instead of the thesis's:
        synthetic data for a recovery test, or a target the model cannot reach."""
        unknown = sorted(set(observed) - {f.id for f in self.figures})
        if unknown:
            raise KeyError(f"no such figures: {unknown}")
        return replace(self, figures=tuple(replace(f, thesis=float(observed.get(f.id, f.thesis))) for f in self.figures))

    def keys(self, names: list[str] | None = None) -> list[str]:
        """Summary-statistic keys of conditions ``names`` (all when None)."""
        return [k for c in self.conditions if names is None or c.name in names for k in c.keys()]


def _chapter4_figures() -> list[Figure]:
    from fogwind.tension.reproduce import THESIS_CASES

    return [Figure(f"chapter4.{name}", name, "true", value, f"thesis {fig}")
            for name, (value, fig) in THESIS_CASES.items() if value is not None]


def _section43_figures() -> list[Figure]:
    from fogwind.analysis.reproduce import THESIS

    solved = {"noise_rest": "disturbances.load_cell.broadband_std_g",
              "noise_spinning": "disturbances.spinning.broadband_std_g"}
    sources = {"noise_rest": "Fig. 4.16", "noise_spinning": "Fig. 4.17", "pid_constant": "Fig. 4.19, 4.3.3",
               "pid_slowzone": "Fig. 4.20", "ff_constant": "Fig. 4.22"}
    out = []
    for name, pair in THESIS.items():
        for measure, value in zip(("raw", "avg"), pair):
            if value is not None:
                out.append(Figure(f"section4.3.{name}.{measure}", name, measure, value, f"thesis {sources[name]}",
                                  solved_by=solved.get(name)))
    return out


def _conclusions() -> list[Conclusion]:
    from fogwind.analysis.reproduce import CONCLUSIONS
    from fogwind.tension.reproduce import ORDERINGS

    out = [Conclusion(f"chapter4.ordering.{key}", text, (a, "true"), (b, "true"),
                      strict=key != "feedforward_no_worse_constant")
           for key, (text, (a, b)) in ORDERINGS.items()]
    measure = ("raw", "avg")
    out += [Conclusion(f"section4.3.conclusion.{key}", text, (a, measure[i]), (b, measure[j]))
            for key, (text, (a, i), (b, j)) in CONCLUSIONS.items()]
    out += [Conclusion("section4.3.jog_breaks_1g", "the jogs break the +-1 g lines (Fig. 4.18)", 1.0,
                       ("noise_jog", "peak")),
            Conclusion("section4.3.spinning_within_1g", "spinning without jogs stays within +-1 g (Fig. 4.17)",
                       ("noise_spinning", "peak"), 1.0)]
    return out


@lru_cache(maxsize=1)
def thesis_targets() -> TargetSet:
    """The thesis's calibration problem: fit on the PID and noise conditions, predict every
    feedforward condition."""
    conditions = (
        Condition("constant", "fit", ("true",), "thesis Fig. 4.4 (PID, no noise, no friction)"),
        Condition("constant_noise", "fit", ("true",), "thesis Fig. 4.6 (PID, noise)"),
        Condition("slowzone_friction", "fit", ("true",), "thesis Figs 4.7, 4.9 (PID, friction)"),
        Condition("slowzone_friction_noise", "fit", ("true",), "thesis Figs 4.8, 4.10 (PID, friction, noise)"),
        Condition("noise_rest", "fit", ("raw", "avg", "peak"), "thesis Fig. 4.16 (load cell at rest)"),
        Condition("noise_spinning", "fit", ("raw", "avg", "peak"), "thesis Fig. 4.17 (spinning, no fiber)"),
        Condition("noise_jog", "fit", ("raw", "avg", "peak"), "thesis Fig. 4.18 (spinning and jogging)"),
        Condition("pid_constant", "fit", ("raw", "avg", "true", "coil", "coil_avg"), "thesis Fig. 4.19 (PID, constant speed)"),
        Condition("pid_slowzone", "fit", ("raw", "avg", "true", "coil", "coil_avg"), "thesis Fig. 4.20 (PID, slow zone)"),
        Condition("constant_feedforward", "predict", ("true",), "thesis Figs 4.13 vs 4.14 (feedforward)"),
        Condition("slowzone_feedforward", "predict", ("true",), "thesis Fig. 4.15 (feedforward, slow zone)"),
        Condition("ff_constant", "predict", ("raw", "avg", "true", "coil", "coil_avg"), "thesis Fig. 4.22 (analog feedforward)"),
        Condition("ff_slowzone", "predict", ("raw", "avg", "true", "coil", "coil_avg"), "thesis Fig. 4.23 (analog feedforward, slow zone)"),
    )
    return TargetSet(conditions, tuple(_chapter4_figures() + _section43_figures()), tuple(_conclusions()))


# ------------------------------------------------------------------ running the conditions
@lru_cache(maxsize=None)
def _base_scenario(name: str):
    from fogwind.tension.simulate import load_scenario

    return load_scenario(name)


#: the sanity figures every run reports besides the measures (see :func:`sanity_penalty`)
SANITY_KEYS = ("sanity.constant_tail_g", "sanity.dancer_peak_mm", "sanity.tension_min_g")


def condition_stats(name: str, measures: tuple[str, ...], values: dict[str, float], seed_offset: int,
                    sanity: dict[str, float]) -> dict[str, float]:
    """The measures [g] of condition ``name`` run with the model keys ``values`` set, on noise
    realisation ``seed_offset``; NaN where the loop diverged. Updates ``sanity`` in place
    (the constant case's last-2-s std, the largest dancer excursion [mm], the lowest true
    tension once winding [g])."""
    from fogwind.tension.simulate import run_scenario

    sc = _base_scenario(name)
    if values:
        sc = sc.with_values(values, f"calibration: {name}")
    r = run_scenario(sc, raise_on_divergence=False, seed_offset=seed_offset)
    if r.diverged_at_s is not None:
        sanity["diverged"] = 1.0
        return {f"{name}.{m}": math.nan for m in measures}
    meas = units.n_to_gf(r.signals["tension_meas_N"])
    out = {}
    for m in measures:
        if m == "true":
            out[f"{name}.{m}"] = float(r.metrics["std_g"])
        elif m == "raw":
            out[f"{name}.{m}"] = float(r.metrics["std_measured_g"])
        elif m == "avg":
            out[f"{name}.{m}"] = float(r.metrics["avg_std_measured_g"])
        elif m in ("coil", "coil_avg"):
            out[f"{name}.{m}"] = float(r.metrics.get("std_coil_g" if m == "coil" else "avg_std_coil_g", math.nan))
        else:
            out[f"{name}.{m}"] = float(np.abs(meas - meas.mean()).max())
    if sc.fiber:
        true = units.n_to_gf(r.signals["tension_N"])
        rows_2s = int(round(2.0 * sc.record_rate))
        sanity["sanity.dancer_peak_mm"] = max(sanity.get("sanity.dancer_peak_mm", 0.0), r.metrics["dancer_peak_mm"])
        sanity["sanity.tension_min_g"] = min(sanity.get("sanity.tension_min_g", math.inf), float(true[rows_2s:].min()))
        if name == "constant":
            sanity["sanity.constant_tail_g"] = float(true[-rows_2s:].std())
    return out


def run_seed(values: dict[str, float]) -> int:
    """A noise realisation for a run at ``values``: a seed offset in :data:`SEED_RANGE` derived
    from the values (reproducible; another for every particle)."""
    text = ",".join(f"{k}={values[k]!r}" for k in sorted(values))
    lo, hi = SEED_RANGE
    return lo + zlib.crc32(text.encode()) % (hi - lo)


#: the analog feedforward's potentiometer: not calibrated, set by the thesis's commissioning rule
ANALOG_GAIN_KEY = "controller.feedforward.analog_gain"
#: the scenario the potentiometer is tuned on (fogwind.tension.commissioning.tune_analog_gain)
ANALOG_TUNING_CONDITION = "ff_slowzone"


def uses_analog_feedforward(name: str) -> bool:
    """Whether condition ``name`` runs the thesis's analog feedforward (the theta motor command)."""
    sc = _base_scenario(name)
    return bool(sc.fiber and sc.feedforward and sc.controller.feedforward.source == "theta_command")


def commissioned_gain(values: dict[str, float], seed_offset: int) -> float:
    """The analog feedforward gain a commissioning engineer would set on the machine ``values``
    describe: the thesis's rule (least tension transients) on :data:`ANALOG_TUNING_CONDITION`."""
    from fogwind.tension.commissioning import tune_analog_gain

    sc = _base_scenario(ANALOG_TUNING_CONDITION)
    if values:
        sc = sc.with_values(values, "calibration: commissioning")
    return float(tune_analog_gain(sc, seed_offset=seed_offset).gain)


def simulate_conditions(values: dict[str, float], names: list[str], targets: TargetSet | None = None,
                        seed_offset: int | None = None, analog_gain: float | str | None = None) -> dict[str, float]:
    """The summary statistics of conditions ``names`` at model keys ``values``: every measure
    of each (``<condition>.<measure>`` [g]) and the sanity figures :data:`SANITY_KEYS`. All
    conditions share one noise realisation (``seed_offset``; default :func:`run_seed`).
    ``analog_gain``: for the conditions with the analog feedforward, the potentiometer's gain
    (a number), ``"tune"`` (commissioned on this machine: :func:`commissioned_gain`, reported
    as ``commissioning.analog_gain``) or None (the model's)."""
    targets = targets or thesis_targets()
    seed = run_seed(values) if seed_offset is None else seed_offset
    stats: dict[str, float] = {}
    sanity: dict[str, float] = {}
    ff_values = values
    if analog_gain is not None and any(uses_analog_feedforward(n) for n in names):
        gain = commissioned_gain(values, seed) if analog_gain == "tune" else float(analog_gain)
        ff_values = {**values, ANALOG_GAIN_KEY: gain}
        stats["commissioning.analog_gain"] = gain
    for name in names:
        v = ff_values if uses_analog_feedforward(name) else values
        stats.update(condition_stats(name, targets.condition(name).measures, v, seed, sanity))
    stats["sanity.constant_tail_g"] = sanity.get("sanity.constant_tail_g", 0.0)
    stats["sanity.dancer_peak_mm"] = sanity.get("sanity.dancer_peak_mm", 0.0)
    stats["sanity.tension_min_g"] = min(sanity.get("sanity.tension_min_g", math.inf), 1e9)
    stats["sanity.diverged"] = sanity.get("diverged", 0.0)
    return stats


# ------------------------------------------------------------------ the distance
@dataclass(frozen=True)
class Distance:
    """The calibration's distance between simulated statistics and the thesis's figures.

    ``d = sqrt(sum_f (ln(sim_f / thesis_f) / ln(1 + tol_f))^2 + sum_o (max(0, ln(a_o / b_o)) /
    ln(1 + ORDERING_TOLERANCE))^2 + sanity^2)``: a figure off by its tolerance costs 1, an
    ordering the wrong way by 10 % costs 1; :func:`sanity_penalty` adds what a commissioning
    engineer would reject (a loop that does not settle, a dancer on its spring probe, slack
    fiber). A diverged run is infinitely far.
    """

    figures: tuple[Figure, ...]
    conclusions: tuple[Conclusion, ...] = ()
    sanity: bool = True
    probe_clear_mm: float = field(default=5.0)

    def __call__(self, sim: dict[str, float], observed: dict | None = None) -> float:
        """The distance of statistics ``sim`` (``observed`` is ignored: the figures carry the data)."""
        if sim.get("sanity.diverged", 0.0):
            return math.inf
        total = 0.0
        for f in self.figures:
            v = sim[f.key]
            if not (v > 0 and math.isfinite(v)):
                return math.inf
            total += (math.log(v / f.thesis) / math.log1p(f.tolerance)) ** 2
        for c in self.conclusions:
            a, b = (float(x) for x in c.values({k: np.asarray(v) for k, v in sim.items()}))
            if not (a > 0 and b > 0):
                return math.inf
            total += (max(0.0, math.log(a / b)) / math.log1p(ORDERING_TOLERANCE)) ** 2
        if self.sanity:
            total += sanity_penalty(sim, self.probe_clear_mm) ** 2
        return math.sqrt(total)


def sanity_penalty(sim: dict[str, float], probe_clear_mm: float) -> float:
    """What a commissioning engineer would reject, as a penalty (0 when none): the constant-speed
    run still moving in its last 2 s (std over 0.01 g: 1 per 0.01 g), the dancer within 1 mm
    of its spring probe (1 per mm), the true tension below 2.5 g once winding (1 per g)."""
    p = max(0.0, sim.get("sanity.constant_tail_g", 0.0) - 0.01) / 0.01
    p += max(0.0, sim.get("sanity.dancer_peak_mm", 0.0) - probe_clear_mm)
    p += max(0.0, 2.5 - sim.get("sanity.tension_min_g", math.inf))
    return p


def probe_clearance_mm() -> float:
    """The largest dancer excursion a run may reach: 1 mm short of the spring probe [mm]."""
    return -1e3 * _base_scenario("constant").plant.probe_position - 1.0


def distance_for(targets: TargetSet, exclude: frozenset[str] = frozenset(),
                 roles: tuple[Role, ...] = ("fit",)) -> Distance:
    """The distance over the figures and orderings of ``targets`` a calibration on ``roles``
    without the conditions ``exclude`` uses."""
    return Distance(tuple(targets.calibration_figures(exclude, roles)),
                    tuple(targets.calibration_conclusions(exclude, roles)), targets.sanity, probe_clearance_mm())


#: figure or conclusion id -> the mechanism the model lacks, for the validation page's list of
#: what is not reproduced (written by whoever adds or removes a mechanism; empty: not yet said)
MISSING_MECHANISM: dict[str, str] = {
    "section4.3.ff_constant.raw": (
        "the raw std is the 59.62 Hz shaft line, which reaches the coil through segment 3 downstream of "
        "every actuator: neither loop 2 nor the analog feedforward (through the soft spool-side path) moves "
        "it by 20 %; the thesis's 1.53 -> 1.24 g needs the line itself to change between its two records "
        "(the mode's excitation or damping on another day, or the servo's reaction on the mode, which the "
        "model folds into a fixed damping ratio)"),
    "section4.3.conclusion.ff_lowers_raw_constant": (
        "as section4.3.ff_constant.raw: the line that makes the raw std is not the feedforward's to move"),
    "section4.3.conclusion.ff_beats_pid_raw_slowzone": (
        "as section4.3.ff_constant.raw: in both records the raw std is the shaft line's"),
    "section4.3.ff_constant.avg": (
        "Fig. 4.22's once-per-rev sinusoid: on commissioned loops the ride-clamp unbalance that the theta "
        "command carries moves the dancer (loop 1), and loop 2 keeps the tension; a dancer-position-dependent "
        "force (the arm's geometry over its travel, a passive spring, motor torque ripple with angle) that "
        "would turn that travel into tension is not modelled; sized by the sinusoid the unbalance reaches "
        "~0.9 N m, where the feedforward wind diverges"),
    "section4.3.conclusion.ff_raises_avg_constant": ("as section4.3.ff_constant.avg"),
    "section4.3.pid_slowzone.avg": (
        "the large deviations entering and leaving the slow zone (Fig. 4.20, 3 s and 7 s) need a loop 1 "
        "slower than the commissioned one (the thesis: 'the supply spool motor cannot accelerate the supply "
        "spool in time') or a supply-motor torque limit reached at 480 dps^2; the model's are 0.05 N m and "
        "a 1.9 Hz loop 1, which follow the slow zone"),
    "chapter4.constant": (
        "the start-up transient (0.14 g) is loop 1's lag behind the first acceleration: the thesis's "
        "(unstated) gains were slower than the commissioned ones; a parameter (the gains' priors), not a "
        "missing mechanism"),
}

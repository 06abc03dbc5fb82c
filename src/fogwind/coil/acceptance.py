"""Acceptance of a wound coil: its limits (one definition), the shipped defaults per coil class, the verdict.

One home for "is this coil good": ``fogwind wind`` and ``fogwind report`` (from a run
folder's summary, :mod:`fogwind.program.acceptance_figures`) and ``fogwind yield`` /
``fogwind sweep`` (from a fast-path row, :func:`figures_of_row`) all judge a coil with
:func:`judge` against :class:`AcceptanceLimits`.

The limits (:data:`LIMITS`: what each bounds, its unit, what measures it):

- ``max_defects``: placement defects of the wound coil (the placement model's gaps,
  climbs, overlaps);
- ``max_std_g`` / ``max_avg_std_g``: the load cell's std of the paying unit while it winds
  a layer, raw (500 Hz) and of its 50 ms averages (the thesis's two figures, section 4.3),
  on every layer;
- ``min_tension_g`` with ``max_slack_s``: slack: the time a layer's 50 ms averaged tension
  is below ``min_tension_g`` while winding, at most ``max_slack_s`` in all;
- ``max_shupe_dph``: the worst |Shupe rate error| of the as-wound turns over the built-in
  temperature-rate fields, deg/h per 1 K/min (:func:`fogwind.coil.thermal.shupe_as_wound`);
- ``min_fiber_left_m``: the fiber left on each supply spool beyond its lead (less the
  fiber a splice lost): below 0 the coil used fiber its lead needs;
- ``max_splices``: fiber breaks the wind was resumed after (each one a splice in the coil).

A coil also fails when it is not complete (the run did not wind every layer) or a tension
loop diverged (the fast path). A limit whose figure the record does not have (no coil
spec: no placement, no Shupe) is listed as not judged, never silently passed.

A coil spec's ``[acceptance]`` table (:class:`AcceptanceSpec`) names its ``coil_class``
(default ``tactical``) and may override any limit; :data:`COIL_CLASSES` are the shipped
defaults, with where each number comes from (:data:`CLASS_SOURCES`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Literal, Optional

from pydantic import Field

from fogwind.config import StrictModel


@dataclass(frozen=True)
class LimitDef:
    """One acceptance limit: its figure, unit and sense (``"max"``: the figure at most the bound)."""

    figure: str
    unit: str
    sense: str
    fast_path: bool   # the yield's fast path measures it


#: limit name -> what it bounds (the one definition: wind, report, yield and sweep use it)
LIMITS: dict[str, LimitDef] = {
    "max_defects": LimitDef("placement defects", "", "max", True),
    "max_std_g": LimitDef("a layer's raw load-cell std while winding", "g", "max", True),
    "max_avg_std_g": LimitDef("a layer's 50 ms averaged std while winding", "g", "max", True),
    "min_tension_g": LimitDef("50 ms averaged tension while winding (below it: slack)", "g", "min", False),
    "max_slack_s": LimitDef("time below min_tension_g while winding", "s", "max", False),
    "max_shupe_dph": LimitDef("worst |Shupe rate error| of the as-wound turns", "deg/h per 1 K/min", "max", True),
    "min_fiber_left_m": LimitDef("fiber left on a supply spool beyond its lead, less splice losses", "m", "min", False),
    "max_splices": LimitDef("splices (fiber breaks the wind was resumed after)", "", "max", False),
}
FAST_PATH_LIMITS = tuple(k for k, v in LIMITS.items() if v.fast_path)
CoilClass = Literal["tactical", "navigation", "strategic"]
DEFAULT_CLASS = "tactical"


class AcceptanceLimits(StrictModel):
    """The acceptance limits of a coil (None: not a criterion). Units in the names: g, s, m;
    ``max_shupe_dph`` in deg/h per 1 K/min."""

    max_defects: Optional[int] = Field(None, ge=0, description="placement defects at most this many")
    max_std_g: Optional[float] = Field(None, gt=0, description="each layer's raw (500 Hz) load-cell std while winding at most this, g")
    max_avg_std_g: Optional[float] = Field(None, gt=0, description="each layer's 50 ms averaged std while winding at most this, g")
    min_tension_g: Optional[float] = Field(None, gt=0, description="50 ms averaged tension while winding below this is slack, g")
    max_slack_s: Optional[float] = Field(None, ge=0, description="slack (below min_tension_g) at most this long in all, s (default 0 with min_tension_g)")
    max_shupe_dph: Optional[float] = Field(None, gt=0, description="worst |Shupe rate error| of the as-wound turns at most this, deg/h per 1 K/min")
    min_fiber_left_m: Optional[float] = Field(None, description="fiber left on each supply spool beyond its lead, less splice losses, at least this, m")
    max_splices: Optional[int] = Field(None, ge=0, description="splices (resumed fiber breaks) at most this many")

    def given(self) -> dict[str, float]:
        """The limits set: name -> bound (the unset left out)."""
        return {k: v for k, v in self.model_dump().items() if v is not None}

    def check(self, row: dict) -> dict[str, bool]:
        """A fast-path row (``fogwind yield``) judged: ``pass_<limit>`` per given limit and ``passed``
        (:func:`judge` of :func:`figures_of_row`)."""
        verdict = judge(figures_of_row(row), self)
        failed = {f.limit for f in verdict.failures}
        out = {f"pass_{name}": name not in failed for name in self.given()}
        out["passed"] = verdict.passed
        return out


#: shipped defaults per coil class: ``min_tension_g`` as a fraction of the spec's set tension
#: (``min_tension_fraction``), the rest as written
COIL_CLASSES: dict[str, dict[str, float]] = {
    "tactical": {"max_defects": 2, "max_std_g": 2.0, "max_avg_std_g": 0.5, "min_tension_fraction": 0.5,
                 "max_slack_s": 0.5, "max_shupe_dph": 1.0, "min_fiber_left_m": 0.0, "max_splices": 1},
    "navigation": {"max_defects": 0, "max_std_g": 1.8, "max_avg_std_g": 0.45, "min_tension_fraction": 2 / 3,
                   "max_slack_s": 0.1, "max_shupe_dph": 0.1, "min_fiber_left_m": 0.0, "max_splices": 0},
    "strategic": {"max_defects": 0, "max_std_g": 1.6, "max_avg_std_g": 0.4, "min_tension_fraction": 5 / 6,
                  "max_slack_s": 0.0, "max_shupe_dph": 0.01, "min_fiber_left_m": 0.0, "max_splices": 0},
}
#: where each class default comes from (docs/guides/records-and-reports.md repeats it)
CLASS_SOURCES: dict[str, str] = {
    "max_shupe_dph": "the grade's bias drift (REFERENCE.md, thesis 1: tactical 1 deg/h, navigation 0.1, strategic "
                     "0.01) at the 1 K/min rate the Shupe figure is per: the thermal error alone may use the whole "
                     "budget at that rate, no more",
    "max_avg_std_g": "tactical 0.5 g: the first machine's dancer accuracy (+-0.5 g, thesis 2.2); navigation 0.45 g: "
                     "between the thesis's PID figures at constant speed (0.37 g) and with the slow zone (0.49 g, "
                     "thesis 4.3), the yield guide's limit; strategic 0.40 g: the thesis's best (PID, 0.37 g) "
                     "rounded up",
    "max_std_g": "the thesis's raw std at constant speed, 1.53 g (PID, thesis 4.3, mostly the 17 and 59.6 Hz lines "
                 "the load cell picks up): strategic 1.6 g rounds it up, navigation 1.8 g and tactical 2.0 g allow "
                 "for the slow zone (a choice)",
    "min_tension_g": "the set tension less the thesis's +-1 g band (thesis 4.3) at its 6 g: 5/6 of the set tension "
                     "(strategic); navigation 2/3, tactical 1/2 (a choice)",
    "max_slack_s": "a choice: strategic 0 s, navigation 0.1 s, tactical 0.5 s below min_tension_g (a short dip is a "
                   "transient, a long one a loose turn)",
    "max_defects": "a choice: no placement defect on a navigation or strategic coil (a crossover outside the jog "
                   "zone is a local Shupe and polarisation source), two on a tactical one",
    "min_fiber_left_m": "0 m beyond the lead (fiber.lead_length_m): a coil may not use its leads' fiber",
    "max_splices": "a choice: a splice adds loss and a non-reciprocal point; one allowed on a tactical coil",
}


class AcceptanceSpec(AcceptanceLimits):
    """A coil spec's ``[acceptance]`` table: the coil class, and any of its limits overridden (the
    keys of :class:`AcceptanceLimits`; unset: the class's)."""

    coil_class: CoilClass = Field(DEFAULT_CLASS, description="the class whose shipped limits apply: tactical, "
                                                             "navigation or strategic")

    def limits(self, tension_g: float) -> AcceptanceLimits:
        """The class's limits with this table's overrides; ``tension_g``: the spec's set tension [g]
        (the class's slack bound is a fraction of it)."""
        overrides = {k: v for k, v in self.given().items() if k != "coil_class"}
        return class_limits(self.coil_class, tension_g).model_copy(update=overrides)


def class_limits(coil_class: str, tension_g: float) -> AcceptanceLimits:
    """The shipped limits of ``coil_class`` for a coil wound at ``tension_g`` [g]."""
    values = dict(COIL_CLASSES[coil_class])
    values["min_tension_g"] = round(values.pop("min_tension_fraction") * float(tension_g), 3)
    return AcceptanceLimits(**values)


# --- the figures a verdict reads ---------------------------------------------------------------------

@dataclass(frozen=True)
class Where:
    """Where on the coil and in the run: layer (from 1 at the mandrel), turn in it, unit, machine time [s]."""

    layer: int | None = None
    turn: int | None = None
    t_s: float | None = None
    unit: str | None = None

    def text(self) -> str:
        """``"layer 3 turn 12 (unit B) at t=812.4 s"`` (the known parts)."""
        parts = []
        if self.layer is not None:
            parts.append(f"layer {self.layer}" + (f" turn {self.turn}" if self.turn is not None else ""))
        if self.unit is not None:
            parts.append(f"(unit {self.unit})")
        if self.t_s is not None:
            parts.append(f"at t={self.t_s:.1f} s")
        return " ".join(parts)

    def to_json(self) -> dict:
        return {"layer": self.layer, "turn": self.turn, "unit": self.unit, "t_s": self.t_s}


@dataclass(frozen=True)
class LayerFigures:
    """One layer's tension while its paying unit winds it [g, s]; ``where``: its start."""

    layer: int
    std_g: float | None = None
    avg_std_g: float | None = None
    min_avg_g: float | None = None
    min_where: Where | None = None
    slack_s: float | None = None
    slack_where: Where | None = None
    where: Where | None = None
    slack_below_g: float | None = None   # the threshold slack_s was timed below (None: the limit's)


@dataclass
class CoilFigures:
    """What a verdict reads of one coil (None: not measured)."""

    complete: bool | None = None
    incomplete_why: str = ""
    incomplete_where: Where | None = None
    defects: int | None = None
    defect_where: list[Where] = field(default_factory=list)   # the first defects, in order
    layers: list[LayerFigures] = field(default_factory=list)
    tension_measured: bool = True   # layer figures include min / slack
    shupe_dph: dict[str, float] | None = None   # field -> signed rate error
    fiber_left_m: dict[str, float] | None = None   # spool -> m beyond its lead, splice losses taken off
    splices: list[dict] | None = None   # {"where": Where, "lost_m", ...}
    diverged: bool = False


@dataclass(frozen=True)
class Failure:
    """One failed limit: its bound, the coil's figure, where (the worst place), and the other places."""

    limit: str
    bound: float | None
    value: Any
    where: Where | None
    text: str
    places: tuple[Where, ...] = ()

    def to_json(self) -> dict:
        return {"limit": self.limit, "bound": self.bound, "value": self.value, "unit": LIMITS[self.limit].unit
                if self.limit in LIMITS else "", "where": self.where.to_json() if self.where else None,
                "places": [p.to_json() for p in self.places], "text": self.text}


@dataclass(frozen=True)
class Verdict:
    """PASS or FAIL, each failure, the limits judged and those the record could not judge."""

    passed: bool
    failures: tuple[Failure, ...]
    limits: dict[str, float]
    not_judged: tuple[str, ...] = ()
    coil_class: str | None = None

    def to_json(self) -> dict:
        return {"verdict": "PASS" if self.passed else "FAIL", "passed": self.passed, "coil_class": self.coil_class,
                "limits": self.limits, "failures": [f.to_json() for f in self.failures],
                "not_judged": list(self.not_judged)}


def verdict_lines(verdict: dict) -> list[str]:
    """A verdict (:meth:`Verdict.to_json`) as a terminal prints it: ``verdict: PASS against the
    tactical class (8 limits)``, then one line per failed limit with where it failed."""
    against = f"the {verdict['coil_class']} class" if verdict.get("coil_class") else "the limits given"
    head = f"verdict: {verdict['verdict']} against {against} ({len(verdict['limits'])} limits"
    head += f"; not judged: {', '.join(verdict['not_judged'])})" if verdict["not_judged"] else ")"
    return [head, *(f"  failed {f['limit']}: {f['text']}" for f in verdict["failures"])]


def _fmt(x: float) -> str:
    return f"{x:.4g}" if isinstance(x, float) else str(x)


def judge(fig: CoilFigures, limits: AcceptanceLimits, coil_class: str | None = None) -> Verdict:
    """The verdict of coil ``fig`` against ``limits``: every given limit checked, each failure with
    where on the coil and in the run; an incomplete coil and a diverged loop fail too."""
    given = limits.given()
    if "min_tension_g" in given and "max_slack_s" not in given:
        given["max_slack_s"] = 0.0
    failures: list[Failure] = []
    not_judged: list[str] = []
    if fig.complete is False:
        failures.append(Failure("complete", None, False, fig.incomplete_where,
                                f"the coil is not complete ({fig.incomplete_why})"
                                + (f"; {fig.incomplete_where.text()}" if fig.incomplete_where else "")))
    if fig.diverged:
        failures.append(Failure("diverged", None, True, None, "a tension loop diverged"))
    for name, bound in given.items():
        result = _CHECKS[name](fig, bound, given)
        if result is None:
            not_judged.append(name)
        elif result is not True:
            failures.append(result)
    return Verdict(not failures, tuple(failures), given, tuple(not_judged), coil_class)


def _places_text(places: list[Where], most: int = 3) -> str:
    more = f" and {len(places) - most} more" if len(places) > most else ""
    return "; ".join(p.text() for p in places[:most]) + more


def _check_defects(fig: CoilFigures, bound: float, _given) -> Failure | bool | None:
    if fig.defects is None:
        return None
    if fig.defects <= bound:
        return True
    places = fig.defect_where
    return Failure("max_defects", bound, fig.defects, places[0] if places else None,
                   f"{fig.defects} placement defects (limit {int(bound)})"
                   + (f": {_places_text(places)}" if places else ""), tuple(places))


def _layer_limit(name: str, attr: str):
    unit = LIMITS[name].unit

    def check(fig: CoilFigures, bound: float, _given) -> Failure | bool | None:
        values = [(lf, getattr(lf, attr)) for lf in fig.layers]
        values = [(lf, v) for lf, v in values if v is not None]
        if not values:
            return None
        over = [(lf, v) for lf, v in values if not (math.isfinite(v) and v <= bound)]
        if not over:
            return True
        worst, value = max(over, key=lambda p: p[1] if math.isfinite(p[1]) else math.inf)
        layers = ", ".join(str(lf.layer) for lf, _ in over)
        where = worst.where or Where(worst.layer)
        return Failure(name, bound, value, where,
                       f"{LIMITS[name].figure} {_fmt(value)} {unit} on {where.text()} (limit {bound:g} {unit}); "
                       f"layers over it: {layers}", tuple(lf.where or Where(lf.layer) for lf, _ in over))
    return check


def _check_min_tension(fig: CoilFigures, bound: float, given) -> Failure | bool | None:
    values = [lf for lf in fig.layers if lf.min_avg_g is not None]
    if not fig.tension_measured or not values:
        return None
    low = [lf for lf in values if lf.min_avg_g < bound]
    # a layer whose slack was timed below another threshold: its time below this one is unknown
    untimed = [lf for lf in low if lf.slack_below_g is not None and lf.slack_below_g != bound]
    slack = sum(lf.slack_s or 0.0 for lf in values if lf not in untimed)
    if not low or (not untimed and slack <= given.get("max_slack_s", 0.0)):
        return True
    worst = min(low, key=lambda lf: lf.min_avg_g)
    first = min((lf.slack_where for lf in low if lf.slack_where and lf.slack_where.t_s is not None),
                key=lambda w: w.t_s, default=worst.min_where)
    return Failure("min_tension_g", bound, worst.min_avg_g, first or worst.min_where,
                   (f"slack: below {bound:g} g while winding, not timed (the record timed slack below "
                    f"{untimed[0].slack_below_g:g} g), " if untimed else
                    f"slack: {slack:.2f} s below {bound:g} g while winding (allowed {given.get('max_slack_s', 0.0):g} s), ")
                   +
                   f"first {first.text() if first else '?'}; lowest {worst.min_avg_g:.2f} g on "
                   f"{worst.min_where.text() if worst.min_where else f'layer {worst.layer}'}",
                   tuple(lf.slack_where or Where(lf.layer) for lf in low))


def _check_slack(fig: CoilFigures, bound: float, given) -> Failure | bool | None:
    # judged with min_tension_g (the slack threshold): a failure is named there
    if "min_tension_g" not in given:
        return None
    return True if _check_min_tension(fig, given["min_tension_g"], given) is not None else None


def _check_shupe(fig: CoilFigures, bound: float, _given) -> Failure | bool | None:
    if not fig.shupe_dph:
        return None
    name, value = max(fig.shupe_dph.items(), key=lambda kv: abs(kv[1]) if math.isfinite(kv[1]) else math.inf)
    if math.isfinite(value) and abs(value) <= bound:
        return True
    return Failure("max_shupe_dph", bound, abs(value), None,
                   f"|Shupe| {abs(value):.4g} deg/h per 1 K/min in the {name} field (limit {bound:g})")


def _check_fiber_left(fig: CoilFigures, bound: float, _given) -> Failure | bool | None:
    if fig.fiber_left_m is None:
        return None
    short = {s: v for s, v in fig.fiber_left_m.items() if v < bound}
    if not short:
        return True
    spool, value = min(short.items(), key=lambda kv: kv[1])
    return Failure("min_fiber_left_m", bound, value, Where(unit=spool),
                   f"spool {spool} has {value:.2f} m left beyond its lead (limit {bound:g} m)"
                   + ("; splices lost " + ", ".join(f"{s['lost_m']:.2f} m" for s in fig.splices) if fig.splices else ""))


def _check_splices(fig: CoilFigures, bound: float, _given) -> Failure | bool | None:
    if fig.splices is None:
        return None
    if len(fig.splices) <= bound:
        return True
    places = [s["where"] for s in fig.splices]
    return Failure("max_splices", bound, len(fig.splices), places[0] if places else None,
                   f"{len(fig.splices)} splice(s) (limit {int(bound)}): "
                   + "; ".join(f"{s['where'].text()}, {s['lost_m']:.2f} m of fiber lost" for s in fig.splices),
                   tuple(places))


_CHECKS = {"max_defects": _check_defects, "max_std_g": _layer_limit("max_std_g", "std_g"),
           "max_avg_std_g": _layer_limit("max_avg_std_g", "avg_std_g"), "min_tension_g": _check_min_tension,
           "max_slack_s": _check_slack, "max_shupe_dph": _check_shupe, "min_fiber_left_m": _check_fiber_left,
           "max_splices": _check_splices}


def figures_of_row(row: dict) -> CoilFigures:
    """The figures of a fast-path row (``fogwind yield``): defects, per-layer raw and 50 ms std,
    the Shupe columns, divergence; a fast-path coil cannot break, so no splices."""
    from fogwind.coil.fields import BUILTIN_FIELDS

    layers = [LayerFigures(int(level), std_g=s, avg_std_g=a, where=Where(int(level)))
              for level, s, a in zip(row.get("layer_level") or [], row.get("layer_std_g") or [],
                                     row.get("layer_avg_std_g") or [])]
    if not layers and ("std_g_max" in row or "avg_std_g_max" in row):   # only the worst layer's figures
        layers = [LayerFigures(0, std_g=row.get("std_g_max"), avg_std_g=row.get("avg_std_g_max"), where=Where())]
    shupe = {n: row[f"shupe_{n.replace('-', '_')}_dph"] for n in BUILTIN_FIELDS
             if f"shupe_{n.replace('-', '_')}_dph" in row}
    if not shupe and row.get("shupe_worst_dph") is not None:
        shupe = {"worst": row["shupe_worst_dph"]}
    return CoilFigures(complete=True, defects=row.get("defects"), layers=layers, tension_measured=False,
                       shupe_dph=shupe or None, fiber_left_m=None, splices=[], diverged=bool(row.get("diverged")))

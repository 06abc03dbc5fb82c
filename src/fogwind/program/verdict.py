"""The verdict of a wind: its run folder's figures judged against the coil spec's acceptance limits.

:func:`run_verdict` gathers what :func:`fogwind.coil.acceptance.judge` reads from a run's
summary (:mod:`.summary`): each layer's tension while its paying unit winds it (raw and
50 ms std, lowest 50 ms average, slack, with layer, turn and time), the wound coil's
defects, Shupe figure and fiber left (:mod:`.wound_coil`), whether the run completed, and
its splices. The limits are the run's coil spec's ``[acceptance]``
(:meth:`fogwind.coil.spec.CoilSpec.acceptance_limits`); a run without a coil spec is
judged against the default class at the run's set tension, its coil limits (defects,
Shupe, fiber left) listed as not judged.

A **splice** (:func:`splices`) is a fiber break the wind was resumed after (``fogwind
wind --resume`` of a run a ``fiber_break`` fault stopped): the resumed run went on from
the checkpoint before the break, winding again what was wound since. On the machine that
stretch is unwound and cut off, and the fiber spliced where the checkpoint left the coil:
the fiber lost is what the paying unit wound between the checkpoint and the break (its
turns, from the shaft angles the checkpoint snapshot and the fault event record, at the
layer's radius), taken from that unit's spool. The free span between guide wheel and coil
is not counted.
"""

from __future__ import annotations

import math

from fogwind.coil.acceptance import (DEFAULT_CLASS, AcceptanceLimits, CoilFigures, LayerFigures, Verdict, Where,
                                     class_limits, judge)
from fogwind.errors import FogwindError
from fogwind.runlog.layer_stats import paying_rows, set_point_g
from fogwind.runlog.timeline import is_resume_break


def run_limits(spec_record: dict | None, parameters: dict) -> tuple[AcceptanceLimits, str]:
    """(limits, coil class) of a run: its coil spec's ``[acceptance]``; without a (valid) spec,
    the default class at the run's set tension (6 g when the run names none)."""
    if spec_record is not None:
        from fogwind.program.wound_coil import spec_from_record

        try:
            spec = spec_from_record(spec_record)
            return spec.acceptance_limits(), spec.acceptance.coil_class
        except FogwindError:
            pass
    return class_limits(DEFAULT_CLASS, set_point_g(parameters) or 6.0), DEFAULT_CLASS


def splices(events: list[dict]) -> list[dict]:
    """Every fiber break a resume went on after, from the whole log (the abandoned stretch
    included): ``{"unit" (whose fiber broke), "paying_unit", "layer", "turn", "t_s" (the
    break), "checkpoint", "checkpoint_t_s", "turns_lost", "lost_m", "radius_m"}``."""
    out = []
    for i, e in enumerate(events):
        if not is_resume_break(e):
            continue
        before = events[:i]
        fault = next((x for x in reversed(before) if x.get("kind") == "fault"), None)
        if fault is None or fault.get("fault") != "fiber_break" or e.get("previous_outcome") != "fault":
            continue
        mark = next((x for x in reversed(before) if x.get("kind") == "program.checkpoint"
                     and x.get("seq") == e.get("seq")), None)
        layer = next((x for x in reversed(before) if x.get("kind") == "program.command"
                      and x.get("command") == "layer" and x["t_s"] <= fault["t_s"]
                      and x["t_s"] >= e["t_s"]), None)
        angle = ((mark or {}).get("snapshot") or {}).get("shaft", {}).get("angle")
        params = (layer or {}).get("params") or {}
        turns = None
        if angle is not None and fault.get("theta_deg") is not None and layer is not None:
            turns = max(0.0, (float(fault["theta_deg"]) - math.degrees(float(angle))) / 360.0)
        radius = params.get("radius")
        out.append({"unit": fault.get("target"), "paying_unit": params.get("unit"),
                    "layer": params.get("index"), "turn": None if turns is None else int(math.floor(turns)) + 1,
                    "t_s": fault.get("detected_s", fault["t_s"]), "checkpoint": e.get("checkpoint"),
                    "checkpoint_t_s": e["t_s"], "turns_lost": turns, "radius_m": radius,
                    "lost_m": None if turns is None or radius is None else 2 * math.pi * float(radius) * turns})
    return out


def splice_text(s: dict) -> str:
    """``"fiber A broke at layer 3 turn 45 (unit B winding) at t=600.0 s; went on from checkpoint
    'layer 2': 44.6 turns, 5.71 m of fiber lost"``."""
    lost = "fiber lost unknown" if s["lost_m"] is None else f"{s['turns_lost']:.1f} turns, {s['lost_m']:.2f} m of fiber lost"
    return (f"fiber {s['unit']} broke at {_where(s).text()}; spliced where checkpoint {s['checkpoint']!r} "
            f"(t={s['checkpoint_t_s']:.1f} s) left the coil: {lost}")


def _where(s: dict) -> Where:
    return Where(s["layer"], s["turn"], s["t_s"], s["paying_unit"])


def figures(summary: dict, outcome: dict) -> CoilFigures:
    """What the verdict reads of a run's summary (``layers``, ``coil``, ``splices``) and its
    run.json ``outcome``."""
    coil = summary.get("coil") or {}
    layers = []
    for r in paying_rows(summary):
        unit = r["unit"]
        layers.append(LayerFigures(
            r["layer"], std_g=r["std_g"], avg_std_g=r["avg_std_g"], min_avg_g=r.get("min_avg_g"),
            min_where=Where(r["layer"], r.get("min_avg_turn"), r.get("min_avg_t_s"), unit),
            slack_s=r.get("slack_s"), slack_below_g=r.get("slack_below_g"),
            slack_where=Where(r["layer"], r.get("slack_turn"), r.get("slack_t_s"), unit)
            if r.get("slack_t_s") is not None else None,
            where=Where(r["layer"], None, r.get("t_start_s"), unit)))
    spliced = [{**s, "where": _where(s), "lost_m": s["lost_m"] or 0.0} for s in summary.get("splices") or []]
    left = None
    fiber = coil.get("fiber")
    if fiber and fiber.get("left_on_spools_m"):
        left = dict(fiber["left_on_spools_m"])
        for s in spliced:
            if s["paying_unit"] in left:
                left[s["paying_unit"]] -= s["lost_m"]
    status = outcome.get("status")
    placement = coil.get("defects_total") is not None
    complete = status == "completed" and (coil.get("complete") if placement else True)
    why = f"the run ended {status}" if status != "completed" else \
        f"{len(coil.get('layers_wound') or [])} of {coil.get('layers_planned')} layers wound"
    interrupted = coil.get("layer_interrupted")
    defects = coil.get("defects") or []
    return CoilFigures(
        complete=bool(complete), incomplete_why=why,
        incomplete_where=Where(interrupted, None, outcome.get("t_end_s")) if not complete else None,
        defects=coil.get("defects_total"), defect_where=[Where(d["layer"], d["turn"]) for d in defects],
        layers=layers, tension_measured=any(lf.min_avg_g is not None for lf in layers),
        shupe_dph=coil.get("shupe_dph"), fiber_left_m=left, splices=spliced)


def run_verdict(summary: dict, outcome: dict, limits: AcceptanceLimits, coil_class: str | None) -> Verdict:
    """The verdict of a run (:func:`figures` judged by :func:`fogwind.coil.acceptance.judge`)."""
    return judge(figures(summary, outcome), limits, coil_class)


def verdict_lines(summary: dict) -> list[str]:
    """A run summary's splices and verdict as the terminal prints them (the wind's last lines)."""
    from fogwind.coil.acceptance import verdict_lines as lines

    return [*(f"splice: {splice_text(s)}" for s in summary.get("splices") or []), *lines(summary["verdict"])]


"""The static check's knowledge of the machine: layer radii against the mounted spool, speeds
and accelerations against what the dry run refuses.

Walks the checked steps in order, keeping what the program has set so far the way the
machine link does (:mod:`fogwind.program.machine_link`): the mounted spool (``spool``,
else the machine's), the winding speed and acceleration, each unit's set point, and the
coil build (the coil radius a layer is wound at is the hub plus how far its radius lies
above the first layer's, as the link tells the twin). Each ``layer`` is then checked:

- its radius (the fiber's centre) must lie on the spool: not below the hub, not above
  the flanges' tops;
- the speed must be one the tension system holds there, and the acceleration one the
  loops follow (:class:`fogwind.machine.envelope.MachineEnvelope`: the same limits the
  twin's dry run applies, from one place).

Every problem is a :class:`~fogwind.program.nodes.Diagnostic` at the layer, naming the
command that set the value.
"""

from __future__ import annotations

import math
from typing import Any, Iterable

from fogwind import units
from fogwind.program.nodes import Diagnostic

#: what the machine link starts with before any parameter command (fogwind.program.machine_link)
DEFAULT_SPEED_DPS = 90.0
REL_TOL = 1e-9   # values the dry run accepts exactly at its limit are accepted here too


def _down(x: float) -> str:
    return f"{math.floor(x * 10) / 10:g}"


def machine_diagnostics(steps: Iterable[Any], machine: Any) -> list[Diagnostic]:
    """Problems of ``steps`` (checked :class:`~fogwind.program.checker.Step`) on ``machine``
    (a :class:`~fogwind.machine.envelope.MachineEnvelope`)."""
    out: list[Diagnostic] = []
    hub, flange = machine.hub_radius_m, machine.flange_radius_m
    spool_where = "the machine's spool"
    speed, speed_where = DEFAULT_SPEED_DPS, "the default speed"
    accel, accel_where = None, None
    tension = {"A": (machine.set_tension_g, "the machine's set point"),
               "B": (machine.set_tension_g, "the machine's set point")}
    first_radius = None
    for step in steps:
        p = step.params
        if step.name == "spool":
            hub = p["radius"]
            if p.get("flange") is not None:
                flange = hub + p["flange"]
            else:
                flange = hub + (machine.flange_radius_m - machine.hub_radius_m)
            spool_where = f"the spool mounted at {step.pos}"
        elif step.name == "speed":
            speed, speed_where = units.rads_to_dps(p["value"]), f"speed at {step.pos}"
            if speed > machine.shaft_max_speed_dps * (1 + REL_TOL):
                out.append(Diagnostic(step.pos, f"speed: {speed:g} dps is above the main shaft's "
                                                f"{machine.shaft_max_speed_dps:g} dps"))
        elif step.name == "accel":
            accel, accel_where = units.rads_to_dps(p["value"]), f"accel at {step.pos}"
            if accel > machine.shaft_max_accel_dps2 * (1 + REL_TOL):
                out.append(Diagnostic(step.pos, f"accel: {accel:g} deg/s2 is above the main shaft's "
                                                f"{machine.shaft_max_accel_dps2:g} deg/s2"))
        elif step.name == "set_tension":
            tension[p["unit"]] = (units.n_to_gf(p["value"]), f"set_tension at {step.pos}")
        elif step.name == "layer":
            out += _check_layer(step, machine, hub, flange, spool_where, speed, speed_where, accel, accel_where,
                                tension[p["unit"]], first_radius)
            first_radius = p["radius"] if first_radius is None else first_radius
    return out


def _check_layer(step, machine, hub, flange, spool_where, speed, speed_where, accel, accel_where,
                 tension, first_radius) -> list[Diagnostic]:
    p = step.params
    r = p["radius"]
    mm = units.m_to_mm
    where = f"layer {p['index']}"
    if r < hub * (1 - REL_TOL):
        return [Diagnostic(step.pos, f"{where}: radius {mm(r):g} mm is below the hub of {spool_where} "
                                     f"({mm(hub):g} mm); the fiber cannot lie inside the mandrel")]
    if r > flange * (1 + REL_TOL):
        return [Diagnostic(step.pos, f"{where}: radius {mm(r):g} mm is above the flanges of {spool_where} "
                                     f"(their tops at {mm(flange):g} mm); mount the coil's spool with "
                                     "`spool radius=... flange=...` before the first layer")]
    out = []
    coil_r = hub + max(0.0, r - (first_radius if first_radius is not None else r))
    set_g, tension_where = tension
    v_max = machine.max_speed_dps(coil_r, set_g)
    # above the shaft's own limit the speed command was reported already
    if v_max * (1 + REL_TOL) < speed <= machine.shaft_max_speed_dps * (1 + REL_TOL):
        out.append(Diagnostic(step.pos, f"{where}: {speed_where} ({speed:g} dps) is faster than the tension "
                                        f"system holds on the {mm(coil_r):.3f} mm coil radius at {set_g:g} g "
                                        f"({tension_where}): at most {_down(v_max)} dps (the dry run refuses it)"))
    if accel is not None:
        a_max = machine.max_accel_dps2(coil_r, speed, set_g)
        # above the shaft's own limit the accel command was reported already
        if a_max * (1 + REL_TOL) < accel <= machine.shaft_max_accel_dps2 * (1 + REL_TOL):
            out.append(Diagnostic(step.pos, f"{where}: {accel_where} ({accel:g} deg/s2) accelerates the fiber "
                                            f"faster than the tension loops follow on the {mm(coil_r):.3f} mm "
                                            f"coil radius: at most {_down(a_max)} deg/s2 (the dry run refuses it)"))
    return out

"""Compile a wind plan into a program an operator can read and edit (``.wind`` text).

The program winds the plan layer by layer: winding parameters first, then the
standard ``start`` sublist (the first layer's unit pays out, the other rides), then
one ``layer`` command per plan layer followed by a ``checkpoint`` (a faulted run
resumes from the last one), a ``call swap`` through the standard sublist wherever
the paying half changes, and the standard ``finish``. Every number is written with
its unit, rounded to what the machine can resolve (0.1 um), so the program checks
and runs as it reads.

The plan is any object with ``fiber_length_m`` and ``layers``, each layer with
``index, half, configuration, direction, turns, radius_m, s_start_m, s_end_m`` (the
schema of ``fogwind coil plan --json``, e.g. :class:`fogwind.coil.plan.WindPlan`).
"""

from __future__ import annotations

import math

from dataclasses import dataclass
from typing import Any, Iterable

from fogwind import __version__
from fogwind.errors import InputError

_DIRECTIONS = {"+x": 1, "+": 1, "+1": 1, "1": 1, "-x": -1, "-": -1, "-1": -1}


@dataclass(frozen=True)
class WindingParameters:
    """The parameter commands at the head of a compiled program (operator units)."""

    speed_dps: float = 90.0
    slow_speed_dps: float = 30.0
    accel_dps2: float = 480.0
    jog_zone_deg: float = 25.0
    tension_g: float = 6.0


def _num(x: float, decimals: int) -> str:
    """``x`` rounded to ``decimals``, without trailing zeros ("12.125", "-0.5", "0")."""
    text = f"{x:.{decimals}f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def direction_sign(direction: Any, where: str) -> int:
    """+1 or -1 from a plan direction ("+x", "-x", +1, -1)."""
    key = str(direction).strip()
    if key in _DIRECTIONS:
        return _DIRECTIONS[key]
    raise InputError(f"{where}: direction {direction!r}: expected +x or -x")


def layer_line(layer: Any, pitch_m: float | None = None) -> str:
    """The ``layer`` command of one plan layer (lengths to 0.1 um: radius and pitch in mm, s in m)."""
    sign = direction_sign(layer.direction, f"layer {layer.index}")
    pitch = f" pitch={_num(pitch_m * 1e3, 4)} mm" if pitch_m else ""
    return (f"layer index={layer.index} unit={layer.half} configuration={layer.configuration} "
            f"direction={sign:+d} turns={layer.turns} radius={_num(layer.radius_m * 1e3, 4)} mm "
            f"s_start={_num(layer.s_start_m, 7)} m s_end={_num(layer.s_end_m, 7)} m{pitch}")


def layer_pitch(layer: Any) -> float | None:
    """Axial turn spacing of a layer from its first and last turn centres (None if unknown), m."""
    x0 = getattr(layer, "x_start_m", math.nan)
    x1 = getattr(layer, "x_end_m", math.nan)
    if layer.turns < 2 or not (math.isfinite(x0) and math.isfinite(x1)):
        return None
    return abs(x1 - x0) / (layer.turns - 1) or None


def compile_plan(plan: Any, params: WindingParameters = WindingParameters(), *, title: str = "",
                 source: str = "", spec_path: str = "") -> str:
    """The ``.wind`` program of ``plan``; refuses a plan without layers or with a bad half.

    ``spec_path``: the coil spec the plan came from, written as a ``# coil spec: PATH``
    header line (``fogwind wind`` reads it for the placement model of the wound coil).
    """
    layers: list[Any] = list(plan.layers)
    if not layers:
        raise InputError(f"{source or 'plan'}: the plan has no layers; nothing to wind")
    for layer in layers:
        if layer.half not in ("A", "B"):
            raise InputError(f"{source or 'plan'}: layer {layer.index}: half {layer.half!r} must be A or B")
    halves = "".join(layer.half for layer in layers)
    first = layers[0].half
    other = "B" if first == "A" else "A"
    out: list[str] = []
    add = out.append
    add(f"# fogwind program{': ' + title if title else ''}")
    add(f"# {len(layers)} layers ({halves}), {_num(plan.fiber_length_m, 3)} m of fiber"
        + (f", compiled from {source}" if source else "") + f" by fogwind {__version__}.")
    add("# Edit freely; `fogwind check` this file before `fogwind wind`. `fogwind commands` lists")
    add("# every command. A layer: its index, the paying unit (the plan's half), the machine")
    add("# configuration (thesis Fig. 2.1), traverse direction, turns, radius, and the fiber range")
    add("# from the midpoint (half A negative, half B positive).")
    if spec_path:
        add(f"# coil spec: {spec_path}")
    add("")
    add("# winding parameters")
    add(f"speed {_num(params.speed_dps, 3)} dps")
    add(f"slow_speed {_num(params.slow_speed_dps, 3)} dps")
    add(f"accel {_num(params.accel_dps2, 3)} deg/s2")
    add(f"jog_zone {_num(params.jog_zone_deg, 3)} deg")
    for unit in ("A", "B"):
        add(f"set_tension {unit} {_num(params.tension_g, 3)} g")
    add("")
    add(f"# {first} pays out from the midpoint; {other} waits on its ride clamp (OFF, brake on)")
    add(f"call start active={first}")
    active = first
    swapped = False
    for layer in layers:
        add("")
        if layer.half != active:
            block = "swap" if swapped else "first_swap"
            add(f"# swap: {layer.half} pays out, {active} rides")
            add(f"call {block} from={active} to={layer.half}")
            active, swapped = layer.half, True
        add(f"# layer {layer.index}: half {layer.half}, configuration {layer.configuration}, "
            f"{layer.turns} turns at r = {_num(layer.radius_m * 1e3, 3)} mm")
        add(layer_line(layer, layer_pitch(layer)))
        add(f'checkpoint "layer {layer.index}"')
    add("")
    add(f"call finish active={active} riding={'B' if active == 'A' else 'A'}")
    return "\n".join(out) + "\n"


def parameters_from_spec(spec: Any, **overrides: float) -> WindingParameters:
    """Winding parameters from a coil spec's ``winding`` table (jog zone, tension), then overrides."""
    values: dict[str, float] = {}
    winding = getattr(spec, "winding", None)
    for name in ("jog_zone_deg", "tension_g"):
        if winding is not None and getattr(winding, name, None) is not None:
            values[name] = float(getattr(winding, name))
    values.update({k: v for k, v in overrides.items() if v is not None})
    return WindingParameters(**values)


def layer_commands(steps: Iterable[Any]) -> list[dict]:
    """The parameters of the ``layer`` steps of a checked program (round-trip tests, progress)."""
    return [dict(s.params) for s in steps if s.name == "layer"]

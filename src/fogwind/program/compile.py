"""Compile a wind plan into a program an operator can read and edit (``.wind`` text).

The program winds the plan layer by layer: the product spool (``spool``: the coil's
mandrel, its radius, flange height and width, so the machine winds at the coil's radius
between its flanges) and the winding parameters first,
then the
standard ``start`` sublist (the first layer's unit pays out, the other rides), then
one ``layer`` command per plan layer (its first turn's ``x_start`` from the spool's
mid-plane and the turn ``pitch``: the layer runs from the flange on its start side to the
other) followed by a ``checkpoint`` (a faulted run
resumes from the last one), a ``call swap`` through the standard sublist wherever
the paying half changes, and the standard ``finish``. Every number is written with
its unit, rounded to what the machine can resolve (0.1 um), so the program checks
and runs as it reads.

The plan is any object with ``fiber_length_m`` and ``layers``, each layer with
``index, half, configuration, direction, turns, radius_m, s_start_m, s_end_m`` (the
schema of ``fogwind coil plan --json``, e.g. :class:`fogwind.coil.plan.WindPlan`).

The winding speed is the thesis's 90 dps where the machine holds it (the limits of
:mod:`fogwind.machine.wind_limits`, from the supply-unit model, and the shaft's own);
otherwise it is the limit at the outermost layer, rounded down to a whole dps
(:func:`winding_speed`), and a requested speed above the limit is refused.
"""

from __future__ import annotations

import math

from dataclasses import dataclass, replace
from typing import Any, Callable, Iterable, Mapping

from fogwind import __version__
from fogwind.errors import InputError
from fogwind.vocabulary import UNIT_NAMES

_DIRECTIONS = {"+x": 1, "+": 1, "+1": 1, "1": 1, "-x": -1, "-": -1, "-1": -1}


THESIS_SPEED_DPS = 90.0       # thesis 4.3: the machine's nominal wind speed
THESIS_SLOW_SPEED_DPS = 60.0  # thesis 4.3: the machine's slow-zone speed


@dataclass(frozen=True)
class WindingParameters:
    """The parameter commands at the head of a compiled program (operator units)."""

    speed_dps: float = THESIS_SPEED_DPS
    slow_speed_dps: float = THESIS_SLOW_SPEED_DPS
    accel_dps2: float = 480.0       # the main shaft's own limit (machine.toml [shaft] max_accel_dps2)
    jog_zone_deg: float = 25.0
    tension_g: float = 6.0
    #: ((layer index, set tension [gf]), ...) from the spec's tension profile; empty: every
    #: layer at ``tension_g`` (:mod:`fogwind.coil.tension_profile`)
    layer_tensions_g: tuple[tuple[int, float], ...] = ()
    tension_profile_by: str = ""      # "layer" or "radius_mm": what the profile follows (for the comments)
    controller: str = ""              # controller set both units switch to before the start ("": the machine's)
    feedforward: bool = False         # both units' tension feedforward switched on before the start

    def layer_tension_g(self, index: int) -> float:
        """The set tension [gf] of layer ``index``: the profile's, else ``tension_g``."""
        return dict(self.layer_tensions_g).get(index, self.tension_g)


@dataclass(frozen=True)
class Spool:
    """The product spool a program mounts (``spool`` command) [m]: winding-surface radius,
    flange height and winding width between the flanges (None: the machine's)."""

    radius_m: float
    flange_m: float | None = None
    source: str = "coil spec [mandrel]"
    width_m: float | None = None


@dataclass(frozen=True)
class SpeedLimit:
    """The fastest wind the tension system holds over a plan: at its outermost layer.

    ``speed_dps`` is the limit at ``radius_m`` (layer ``layer``), rounded down to a whole
    dps; ``floor_g`` the spool-side tension it keeps at ``tension_g``; ``shaft_dps`` the
    main shaft's own limit when known (then the limit names which of the two binds).
    """

    speed_dps: float
    layer: int
    radius_m: float
    tension_g: float
    floor_g: float
    accel_dps2: float | None = None   # the shaft acceleration limit there (whole dps^2), if known
    shaft_dps: float | None = None    # the main shaft's own speed limit [dps], if known

    @property
    def by_shaft(self) -> bool:
        """True when the main shaft's own limit, not the pulley drag, sets the speed."""
        return self.shaft_dps is not None and self.speed_dps >= math.floor(self.shaft_dps)

    def describe(self) -> str:
        """What limits the speed, in words, with its figures (dps, mm)."""
        if self.by_shaft:
            return f"the main shaft's own limit ({self.shaft_dps:g} dps)"
        return (f"the fastest the machine holds at layer {self.layer} (r = {_num(self.radius_m * 1e3, 3)} "
                f"mm: the dancer-pulley drag B_rd F_p / r_d^2 leaves the spool-side "
                f"fiber {self.floor_g:g} g of the {self.tension_g:g} g)")


#: (fiber radius [m], set tension [g]) -> largest shaft speed [dps] (the machine's limit)
LimitAt = Callable[[float, float], float]


def plan_speed_limit(plan: Any, tension_g: float, limit_at: LimitAt, floor_g: float,
                     accel_at: Callable[[float, float], float] | None = None,
                     top: tuple[int, float] | None = None, shaft_dps: float | None = None,
                     layer_tensions_g: Mapping[int, float] | None = None) -> SpeedLimit:
    """The speed limit of ``plan`` at ``tension_g``: ``limit_at`` at its outermost layer
    (and ``accel_at``, (fiber radius [m], set tension [gf]) -> largest shaft acceleration
    [dps^2], there). ``top``: (layer, radius [m]) of the outermost layer the wind lays if it
    is above the plan's (the rest layers of :func:`fogwind.program.wound_coil.placed_top`);
    ``shaft_dps``: the main shaft's own speed limit [dps], which ``limit_at`` includes.
    ``layer_tensions_g``: layer index -> set tension [gf] of a tension profile; then the
    limit is the lowest over every layer at its own tension (the outermost layer is not
    the binding one when an inner layer winds at a lower tension)."""
    outer = max(plan.layers, key=lambda layer: layer.radius_m)
    tensions = dict(layer_tensions_g or {})
    candidates = [(outer.index, outer.radius_m, tensions.get(outer.index, tension_g))]
    if top is not None and top[1] > outer.radius_m:
        candidates = [(top[0], top[1], tensions.get(outer.index, tension_g))]
    if tensions:
        candidates += [(layer.index, layer.radius_m, tensions.get(layer.index, tension_g)) for layer in plan.layers]
    layer, radius, at_g = min(candidates, key=lambda c: limit_at(c[1], c[2]))
    accel = float(math.floor(accel_at(radius, at_g))) if accel_at is not None else None
    return SpeedLimit(float(math.floor(limit_at(radius, at_g))), layer, radius, at_g, floor_g, accel,
                      shaft_dps)


def envelope_speed_limit(plan: Any, tension_g: float, machine: Any,
                         top: tuple[int, float] | None = None,
                         layer_tensions_g: Mapping[int, float] | None = None) -> SpeedLimit:
    """:func:`plan_speed_limit` on a machine envelope (a
    :class:`~fogwind.machine.envelope.MachineEnvelope`: the limits the checker and the dry run
    apply): the shaft's speed and the pulley drag's, and the acceleration the loops hold at the
    thesis's speed (or at the speed limit, if lower)."""

    def accel_at(r: float, t_g: float) -> float:
        return machine.max_accel_dps2(r, min(THESIS_SPEED_DPS, machine.max_speed_dps(r, t_g)), t_g)

    return plan_speed_limit(plan, tension_g, machine.max_speed_dps, machine.spool_side_floor_g(), accel_at, top,
                            machine.shaft_max_speed_dps, layer_tensions_g)


def winding_speed(requested_dps: float | None, limit: SpeedLimit | None, where: str = "--speed") -> float:
    """The program's winding speed [dps]: ``requested_dps`` if the limit allows it (else an
    InputError naming ``where``), by default the thesis's 90 dps or the limit if lower."""
    if limit is not None and limit.speed_dps < 1.0:
        raise InputError(f"{where}: no winding speed of 1 dps or more keeps the tension on this coil: "
                         f"{limit.describe()}; raise the tension set point")
    if requested_dps is None:
        return THESIS_SPEED_DPS if limit is None else min(THESIS_SPEED_DPS, limit.speed_dps)
    if limit is not None and requested_dps > limit.speed_dps:
        more = "" if limit.by_shaft else " (or raise the tension set point)"
        raise InputError(f"{where} {requested_dps:g} dps: above {limit.speed_dps:g} dps, {limit.describe()}; "
                         f"wind at {limit.speed_dps:g} dps or less{more}")
    return requested_dps


def choose_parameters(plan: Any, spec: Any | None, machine: Any | None, *, speed_dps: float | None = None,
                      slow_speed_dps: float | None = None, tension_g: float | None = None,
                      where: str = "") -> tuple[WindingParameters, SpeedLimit | None]:
    """The winding parameters a program of ``plan`` is compiled with, and the speed limit.

    From the coil ``spec`` (None: a plan without its spec; :func:`parameters_from_spec`, the
    tension profile unless ``tension_g`` [gf] is given), on ``machine`` (a
    :class:`~fogwind.machine.envelope.MachineEnvelope`; None: no machine known, no limit): the
    speed ``speed_dps`` if the limit allows it (:func:`winding_speed`, ``where`` prefixing
    ``--speed`` in its message), the slow-zone speed ``slow_speed_dps`` (default the thesis's
    60 dps, at most the speed; one above it is refused, naming ``--slow-speed``), the acceleration the loops hold (at most the shaft's own
    480 deg/s^2). The limit is taken at the outermost layer the wind lays (with the spec:
    :func:`fogwind.program.wound_coil.placed_top`, rest layers included).
    """
    winding = parameters_from_spec(spec, plan, tension_g=tension_g)
    limit = None
    if machine is not None:
        from fogwind.program.wound_coil import placed_top

        limit = envelope_speed_limit(plan, winding.tension_g, machine,
                                     placed_top(spec, plan) if spec is not None else None,
                                     dict(winding.layer_tensions_g))
    speed = winding_speed(speed_dps, limit, f"{where}--speed")
    slow = slow_speed_dps if slow_speed_dps is not None else min(THESIS_SLOW_SPEED_DPS, speed)
    if slow > speed:   # the machine would not slow down in the jog zone: the program would say what it does not do
        raise InputError(f"{where}--slow-speed {slow:g} dps: above the winding speed {speed:g} dps; the slow zone "
                         f"slows the shaft in the jog zone: give at most {speed:g} dps (equal: no slow zone)")
    accel = WindingParameters().accel_dps2
    if limit is not None and limit.accel_dps2 is not None:
        accel = min(accel, limit.accel_dps2)
    return replace(winding, speed_dps=float(speed), slow_speed_dps=float(slow), accel_dps2=float(accel)), limit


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


def layer_line(layer: Any, pitch_m: float | None = None, x_start_m: float | None = None) -> str:
    """The ``layer`` command of one plan layer (lengths to 0.1 um: radius, pitch and x_start
    in mm, s in m); ``x_start_m``: its first turn's centre from the spool's mid-plane."""
    sign = direction_sign(layer.direction, f"layer {layer.index}")
    pitch = f" pitch={_num(pitch_m * 1e3, 4)} mm" if pitch_m else ""
    x_start = f" x_start={_num(x_start_m * 1e3, 4)} mm" if x_start_m is not None else ""
    return (f"layer index={layer.index} unit={layer.half} configuration={layer.configuration} "
            f"direction={sign:+d} turns={layer.turns} radius={_num(layer.radius_m * 1e3, 4)} mm "
            f"s_start={_num(layer.s_start_m, 7)} m s_end={_num(layer.s_end_m, 7)} m{pitch}{x_start}")


def layer_x_start(layer: Any, width_m: float | None) -> float | None:
    """The layer's first turn centre from the spool's mid-plane [m]: the plan's ``x_start_m``
    (from flange 0's face, the machine's flange 1) minus half the ``width_m`` between the
    flanges; None when either is unknown."""
    x0 = getattr(layer, "x_start_m", math.nan)
    if width_m is None or not math.isfinite(x0):
        return None
    return x0 - 0.5 * width_m


def layer_pitch(layer: Any) -> float | None:
    """Axial turn spacing of a layer from its first and last turn centres (None if unknown), m."""
    x0 = getattr(layer, "x_start_m", math.nan)
    x1 = getattr(layer, "x_end_m", math.nan)
    if layer.turns < 2 or not (math.isfinite(x0) and math.isfinite(x1)):
        return None
    return abs(x1 - x0) / (layer.turns - 1) or None


def compile_plan(plan: Any, params: WindingParameters = WindingParameters(), *, title: str = "",
                 source: str = "", spec_path: str = "", spool: Spool | None = None,
                 speed_limit: SpeedLimit | None = None) -> str:
    """The ``.wind`` program of ``plan``; refuses a plan without layers or with a bad half.

    ``spec_path``: the coil spec the plan came from, written as a ``# coil spec: PATH``
    header line (``fogwind wind`` reads it for the placement model of the wound coil).
    ``spool``: the product spool to mount (``spool`` command; None: the machine's own).
    ``speed_limit``: the plan's limit, explained in a comment when it sets the speed.
    """
    layers: list[Any] = list(plan.layers)
    if not layers:
        raise InputError(f"{source or 'plan'}: the plan has no layers; nothing to wind")
    for layer in layers:
        if layer.half not in UNIT_NAMES:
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
    if spool is not None:
        add(f"# the product spool: the coil's mandrel ({spool.source}); the machine winds at its radius")
        flange = f" flange={_num(spool.flange_m * 1e3, 4)} mm" if spool.flange_m else ""
        width = f" width={_num(spool.width_m * 1e3, 4)} mm" if spool.width_m else ""
        add(f"spool radius={_num(spool.radius_m * 1e3, 4)} mm{flange}{width}")
        add("")
    add("# winding parameters")
    if (speed_limit is not None and speed_limit.speed_dps < THESIS_SPEED_DPS
            and params.speed_dps >= speed_limit.speed_dps):
        add(f"# speed: {_num(speed_limit.speed_dps, 3)} dps (the thesis's {THESIS_SPEED_DPS:g} dps is above it), "
            f"{speed_limit.describe()}")
    add(f"speed {_num(params.speed_dps, 3)} dps")
    add(f"slow_speed {_num(params.slow_speed_dps, 3)} dps")
    loops_bind = (speed_limit is not None and speed_limit.accel_dps2 is not None
                  and speed_limit.accel_dps2 < WindingParameters.accel_dps2)
    if loops_bind and params.accel_dps2 >= speed_limit.accel_dps2:
        add(f"# accel: {_num(speed_limit.accel_dps2, 3)} deg/s2 keeps the fiber's acceleration at layer "
            f"{speed_limit.layer} within what the tension loops hold (machine/wind_limits.py, from the unit model)")
    add(f"accel {_num(params.accel_dps2, 3)} deg/s2")
    add(f"jog_zone {_num(params.jog_zone_deg, 3)} deg")
    set_g = {unit: next((params.layer_tension_g(layer.index) for layer in layers if layer.half == unit),
                        params.tension_g) for unit in UNIT_NAMES}
    if params.layer_tensions_g:
        add(f"# tension profile by {params.tension_profile_by or 'layer'} (coil spec [winding.tension_profile]): "
            "each unit starts at its first layer's tension; a set_tension before a layer changes it")
    for unit in UNIT_NAMES:
        add(f"set_tension {unit} {_num(set_g[unit], 3)} g")
    if params.controller:
        add("# tension controller (coil spec winding.controller), switched while both units are OFF")
        for unit in UNIT_NAMES:
            add(f"controller {unit} {params.controller}")
    if params.feedforward:
        add("# tension feedforward (coil spec winding.feedforward)")
        for unit in UNIT_NAMES:
            add(f"feedforward {unit} on")
    add("")
    add(f"# {first} pays out from the midpoint; {other} waits on its ride clamp (OFF, brake on)")
    add(f"call start active={first}")
    active = first
    swapped = False
    for layer in layers:
        add("")
        tension_g = params.layer_tension_g(layer.index)
        if round(tension_g, 3) != round(set_g[layer.half], 3):
            # before the swap that makes the unit pay out (it takes the new set point riding);
            # between layers of one unit, at rest (the twin ramps an ACTIVE set point)
            add(f"# tension profile: {_num(tension_g, 3)} g from layer {layer.index} on (was {_num(set_g[layer.half], 3)} g)")
            add(f"set_tension {layer.half} {_num(tension_g, 3)} g")
            set_g[layer.half] = tension_g
        if layer.half != active:
            block = "swap" if swapped else "first_swap"
            add(f"# swap: {layer.half} pays out, {active} rides")
            add(f"call {block} from={active} to={layer.half}")
            active, swapped = layer.half, True
        add(f"# layer {layer.index}: half {layer.half}, configuration {layer.configuration}, "
            f"{layer.turns} turns at r = {_num(layer.radius_m * 1e3, 3)} mm")
        add(layer_line(layer, layer_pitch(layer), layer_x_start(layer, spool.width_m if spool else None)))
        add(f'checkpoint "layer {layer.index}"')
    add("")
    add(f"call finish active={active} riding={'B' if active == 'A' else 'A'}")
    return "\n".join(out) + "\n"


def spool_of(plan: Any, spec: Any | None) -> Spool:
    """The spool of a plan: its spec's mandrel, else (a plan without spec) the first layer's radius."""
    if spec is not None:
        return Spool(spec.inner_radius_m, spec.flange_height_m, width_m=spec.width_m)
    return Spool(min(layer.radius_m for layer in plan.layers), None, "the plan's innermost layer radius: no coil spec")


def parameters_from_spec(spec: Any, plan: Any = None, **overrides: float) -> WindingParameters:
    """Winding parameters from a coil spec's ``winding`` table (jog zone, tension, controller
    set and feedforward, and with ``plan`` the tension profile's tension of each of its
    layers), then overrides. A
    ``tension_g`` override winds every layer at that tension (the profile is not used)."""
    values: dict[str, Any] = {}
    winding = getattr(spec, "winding", None)
    for name in ("jog_zone_deg", "tension_g"):
        if winding is not None and getattr(winding, name, None) is not None:
            values[name] = float(getattr(winding, name))
    if winding is not None:
        values["controller"] = getattr(winding, "controller", None) or ""
        values["feedforward"] = bool(getattr(winding, "feedforward", False))
    profile = getattr(winding, "tension_profile", None)
    if profile is not None and plan is not None and overrides.get("tension_g") is None:
        from fogwind.coil.tension_profile import layer_tensions_g

        values["layer_tensions_g"] = layer_tensions_g(profile, plan.layers)
        values["tension_profile_by"] = profile.by
        from fogwind.program.command_ranges import check_in_range

        source = getattr(spec, "source", "coil spec")
        for index, tension_g in values["layer_tensions_g"]:
            check_in_range(f"{source}: winding.tension_profile: layer {index} at", tension_g, "set_tension")
    values.update({k: v for k, v in overrides.items() if v is not None})
    return WindingParameters(**values)


def layer_commands(steps: Iterable[Any]) -> list[dict]:
    """The parameters of the ``layer`` steps of a checked program (round-trip tests, progress)."""
    return [dict(s.params) for s in steps if s.name == "layer"]

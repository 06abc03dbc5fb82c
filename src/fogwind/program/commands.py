"""The one registry of program commands: name, parameters (unit, range), help, backend call.

Every command an operator can write in a ``.wind`` file is registered here once
(as Klipper registers its G-code commands with a help string each). Execution
commands actuate the machine, parameter commands change winding parameters,
program commands (``pause``, ``message``) act on the run itself. A command's
parameters are named exactly like the keyword arguments of its
:class:`~fogwind.machine.backend.Backend` method, and their values reach the
backend in SI units (m, rad, rad/s, rad/s^2, N, s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Literal

from fogwind import units
from fogwind.program.nodes import Value
from fogwind.tension.controller_sets import controller_set_names
from fogwind.vocabulary import AXIS_NAMES, FAULT_KINDS, TENSION_STATES, UNIT_FAULTS, UNIT_NAMES

ParamKind = Literal["quantity", "integer", "number", "choice", "text"]
CommandKind = Literal["execution", "parameter", "program"]

ON_OFF = {"on": True, "off": False}


def _article(dimension: str) -> str:
    words = dimension.replace("_", " ")
    return ("an " if words[0] in "aeiou" else "a ") + words


def _fmt(x: float) -> str:
    return f"{x:g}"


@dataclass(frozen=True)
class ParamSpec:
    """One parameter of a command.

    ``minimum``/``maximum`` are in ``unit`` (the unit shown to the operator); the
    value handed to the backend is SI. ``choices`` maps each accepted word to the
    value passed on (usually the word itself). ``allowed`` restricts an integer to
    a set of values.
    """

    name: str
    kind: ParamKind
    help: str
    dimension: str | None = None
    unit: str | None = None
    minimum: float | None = None
    maximum: float | None = None
    choices: dict[str, Any] | None = None
    allowed: tuple[int, ...] | None = None
    required: bool = True

    def describe(self) -> str:
        """Short type description: ``15..40 deg``, ``A|B``, ``integer 1..1000``."""
        if self.kind == "choice":
            return "|".join(self.choices)
        if self.kind == "text":
            return "text"
        if self.allowed:
            return "|".join(f"{a:+d}" for a in self.allowed)
        lo = _fmt(self.minimum) if self.minimum is not None else ""
        hi = _fmt(self.maximum) if self.maximum is not None else ""
        rng = f"{lo}..{hi}" if (lo or hi) else ""
        if self.kind == "quantity":
            return f"{rng} {self.unit}".strip()
        return f"{self.kind} {rng}".strip()

    def read(self, value: Value) -> tuple[Any, str | None]:
        """The backend value of ``value`` (SI), or ``(None, problem)`` naming what is wrong."""
        shown = value.show()
        if self.kind == "choice":
            if value.kind != "word" or value.text not in self.choices:
                near = [c for c in self.choices if c.lower() == value.text.lower()]
                hint = f" (did you mean {near[0]}?)" if near else ""
                return None, f"is {shown}, must be one of {', '.join(self.choices)}{hint}"
            return self.choices[value.text], None
        if self.kind == "text":
            if value.kind not in ("string", "word"):
                return None, f"is {shown}, must be text (a word or a quoted string)"
            return value.text, None
        if value.kind not in ("number", "quantity"):
            return None, f"is {shown}, must be a number" + (f" in {self.unit}" if self.unit else "")
        if not math.isfinite(value.number):
            return None, f"is {value.text}, not a finite number"
        if self.kind == "quantity":
            allowed_units = units.QUANTITY_UNITS[self.dimension]
            if value.kind == "number":
                return None, f"is {shown} without a unit; write it with one of {', '.join(allowed_units)}"
            if value.unit not in allowed_units:
                dim = units.dimension_of(value.unit)
                what = _article(dim) if dim else "not a unit fogwind knows; units are case-sensitive"
                near = units.suggest_unit(value.unit, self.dimension)
                hint = f" (did you mean {near!r}?)" if near and near in allowed_units else ""
                scaled = units.prefixed_unit(value.unit)
                if scaled and scaled[1] in allowed_units and not hint:
                    hint = f" ({value.unit!r} is {scaled[1]!r} with the prefix {scaled[0]!r}: write the value in {scaled[1]})"
                return None, (f"has unit {value.unit!r} ({what}); it is {_article(self.dimension)}:"
                              f" use one of {', '.join(allowed_units)}{hint}")
            si = units.to_si(value.number, value.unit)
            shown_value = si / units.to_si(1.0, self.unit)
        else:
            if value.kind == "quantity":
                return None, f"is {shown}, must be a plain number without a unit"
            si = value.number
            shown_value = si
            if self.kind == "integer" and not float(si).is_integer():
                return None, f"is {shown}, must be a whole number"
            if self.kind == "integer":
                si = int(si)
        if self.allowed is not None and si not in self.allowed:
            return None, f"is {shown}, must be one of {', '.join(f'{a:+d}' for a in self.allowed)}"
        suffix = f" {self.unit}" if self.unit else ""
        tol = 1e-9 * max(1.0, abs(shown_value))
        if self.minimum is not None and shown_value < self.minimum - tol:
            return None, f"is {shown}, below the minimum {_fmt(self.minimum)}{suffix}"
        if self.maximum is not None and shown_value > self.maximum + tol:
            return None, f"is {shown}, above the maximum {_fmt(self.maximum)}{suffix}"
        return si, None

    def to_json(self) -> dict:
        return {
            "name": self.name, "kind": self.kind, "unit": self.unit, "dimension": self.dimension,
            "minimum": self.minimum, "maximum": self.maximum,
            "choices": list(self.choices) if self.choices else None,
            "allowed": list(self.allowed) if self.allowed else None,
            "required": self.required, "help": self.help,
        }


@dataclass(frozen=True)
class CommandSpec:
    """A registered command. ``backend_method`` is None for program commands.

    ``check`` takes the read parameters (SI, absent ones None) and returns a problem
    with the combination (e.g. a move that names no axis), or None.
    """

    name: str
    kind: CommandKind
    help: str
    params: tuple[ParamSpec, ...]
    backend_method: str | None
    check: Callable[[dict[str, Any]], str | None] | None = field(default=None, compare=False)

    def param(self, name: str) -> ParamSpec | None:
        """The parameter named ``name``, or None."""
        for p in self.params:
            if p.name == name:
                return p
        return None

    def usage(self) -> str:
        """The command as written, its parameters with their kinds (optional ones in brackets)."""
        parts = [self.name]
        for p in self.params:
            parts.append(f"{p.name}=<{p.describe()}>" if p.required else f"[{p.name}=<{p.describe()}>]")
        return " ".join(parts)

    def to_json(self) -> dict:
        return {"name": self.name, "kind": self.kind, "help": self.help, "usage": self.usage(),
                "backend_method": self.backend_method, "params": [p.to_json() for p in self.params]}


REGISTRY: dict[str, CommandSpec] = {}


def register(spec: CommandSpec) -> CommandSpec:
    """Add a command to the registry; a name registered twice is a programming error."""
    if spec.name in REGISTRY:
        raise ValueError(f"command {spec.name!r} registered twice")
    REGISTRY[spec.name] = spec
    return spec


def lookup(name: str) -> CommandSpec | None:
    """The registered command ``name``, or None."""
    return REGISTRY.get(name)


# --- parameter builders ---------------------------------------------------------

def _unit(help: str = "supply unit", required: bool = True) -> ParamSpec:
    return ParamSpec("unit", "choice", help, choices={u: u for u in UNIT_NAMES}, required=required)


def _length(name: str, help: str, lo: float, hi: float, unit: str = "mm", required: bool = True) -> ParamSpec:
    return ParamSpec(name, "quantity", help, "length", unit, lo, hi, required=required)


def _angle(name: str, help: str, lo: float, hi: float, required: bool = True) -> ParamSpec:
    return ParamSpec(name, "quantity", help, "angle", "deg", lo, hi, required=required)


def _speed(help: str) -> ParamSpec:
    return ParamSpec("value", "quantity", help, "angular_speed", "dps", 1.0, 360.0)


def _direction(help: str) -> ParamSpec:
    return ParamSpec("direction", "integer", help, allowed=(-1, 1))


def _move_needs_an_axis(p: dict[str, Any]) -> str | None:
    if all(p.get(a) is None for a in AXIS_NAMES):
        return "names no axis; give at least one of x, y, z, a, b"
    return None


def _fault_target(p: dict[str, Any]) -> str | None:
    if p.get("unit") is not None and p["kind"] not in UNIT_FAULTS:
        return f"kind={p['kind']} is not a unit fault; drop unit="
    if p.get("axis") is not None and p["kind"] != "axis_drive_fault":
        return f"kind={p['kind']} is not an axis fault; axis= goes with axis_drive_fault"
    return None


# --- execution commands -------------------------------------------------------------

register(CommandSpec("home", "execution",
    "Home the positioning-system axes (all, or one). No axis moves before it is homed.",
    (ParamSpec("axes", "choice", "which axes to home", choices={a: a for a in ("all",) + AXIS_NAMES}, required=False),),
    "home"))
register(CommandSpec("move", "execution",
    "Move positioning-system axes to absolute positions (trapezoidal move; checked along its whole path).",
    (_length("x", "x stage target", -500.0, 500.0, required=False),
     _length("y", "y stage target", -500.0, 500.0, required=False),
     _length("z", "z stage target", -500.0, 500.0, required=False),
     _angle("a", "rotary stage a target", -360.0, 360.0, required=False),
     _angle("b", "rotary stage b target", -360.0, 360.0, required=False)),
    "move", check=_move_needs_an_axis))
register(CommandSpec("position", "execution",
    "Carry (or reach) a supply unit with the positioning system to a pose: payout (guide wheel at the "
    "product spool) or ride (beside the main shaft at its ride clamp, at the current clamping height).",
    (_unit(), ParamSpec("pose", "choice", "target pose", choices={"payout": "payout", "ride": "ride"})),
    "position"))
register(CommandSpec("wind", "execution",
    "Wind turns with the active unit at the winding speed, slowing in the jog zone; the shaft stops after.",
    (ParamSpec("turns", "number", "turns to wind", minimum=0.01, maximum=100000.0),
     _direction("traverse direction along the axis, +1 or -1"),
     _length("pitch", "axial advance per turn (default: none, x stays)", 0.001, 2.0, required=False)),
    "wind_turns"))
register(CommandSpec("layer", "execution",
    "Wind one layer of the wind plan: its turns from s_start to s_end along the fiber, in its "
    "configuration and traverse direction; the shaft stops after.",
    (ParamSpec("index", "integer", "layer index in the plan (1 = on the mandrel)", minimum=1, maximum=10000),
     _unit("supply unit paying out (the plan's half)"),
     ParamSpec("configuration", "choice", "machine configuration (thesis Fig. 2.1)",
               choices={c: c for c in "abcd"}),
     _direction("traverse direction along the axis, +1 or -1"),
     ParamSpec("turns", "integer", "turns in the layer", minimum=1, maximum=100000),
     _length("radius", "layer radius (fiber centre)", 1.0, 1000.0),
     _length("s_start", "fiber position at the layer start, from the midpoint (A negative)", -1e7, 1e7, "m"),
     _length("s_end", "fiber position at the layer end, from the midpoint", -1e7, 1e7, "m"),
     _length("pitch", "axial advance per turn (the plan's turn spacing; default: none, x stays)", 0.001, 2.0,
             required=False),
     _length("x_start", "axial centre of the layer's first turn from the spool's mid-plane (flange faces at "
             "-width/2 and +width/2); the turns run from there to x_start + direction pitch (turns - 1) "
             "(default: the layer starts where x is)", -500.0, 500.0, required=False)),
    "wind_layer"))
register(CommandSpec("tension", "execution",
    "Set a supply unit's tension-control state (thesis 3.4); transitions out of order are refused.",
    (_unit(), ParamSpec("state", "choice", "tension-control state", choices={s: s for s in TENSION_STATES})),
    "set_tension_state"))
register(CommandSpec("clamp", "execution",
    "Close a ride clamp on a supply unit beside the main shaft; the unit must be detected.",
    (_unit(), ParamSpec("ride", "integer", "ride clamp 1 or 2 (default: the one the unit is docked at)",
                        minimum=1, maximum=2, required=False)),
    "clamp"))
register(CommandSpec("unclamp", "execution", "Open the ride clamp holding a supply unit.", (_unit(),), "unclamp"))
register(CommandSpec("couple", "execution",
    "Couple the positioning system to a supply unit, mechanically and electrically.", (_unit(),), "couple"))
register(CommandSpec("decouple", "execution",
    "Decouple the positioning system from a supply unit (the unit must be clamped).", (_unit(),), "decouple"))
register(CommandSpec("brake", "execution", "Engage or release a supply unit's spool brake.",
    (_unit(), ParamSpec("engaged", "choice", "on engages, off releases", choices=ON_OFF)), "set_brake"))
register(CommandSpec("relays", "execution",
    "Switch the ride relay board (both relays together, eight channels each) so each unit keeps its own "
    "control channel (load-cell compensation and gains).",
    (ParamSpec("switched", "choice", "on: slip ring 1 to unit B; off: slip ring 1 to unit A", choices=ON_OFF),),
    "switch_relays"))
register(CommandSpec("dwell", "execution", "Wait with everything held as it is.",
    (ParamSpec("time", "quantity", "how long", "time", "s", 0.0, 36000.0),), "dwell"))
register(CommandSpec("checkpoint", "execution",
    "Mark a completed stage (normally a layer); a faulted run resumes from its last checkpoint.",
    (ParamSpec("label", "text", "name of the checkpoint"),), "checkpoint"))
register(CommandSpec("fault", "execution",
    "Inject a fault on the twin (testing): the machine must reach its safe state.",
    (ParamSpec("kind", "choice", "fault kind", choices={k: k for k in FAULT_KINDS}),
     _unit("unit of a unit fault (default: the paying unit; detection_lost: the riding one)", required=False),
     ParamSpec("axis", "choice", "axis of axis_drive_fault (default x)", choices={a: a for a in AXIS_NAMES},
               required=False)),
    "inject_fault", check=_fault_target))

# --- parameter commands -------------------------------------------------------------

register(CommandSpec("speed", "parameter", "Winding speed of the main shaft.",
    (_speed("winding speed"),), "set_winding_speed"))
register(CommandSpec("slow_speed", "parameter", "Main-shaft speed inside the jog zone (slow zone).",
    (_speed("slow-zone speed"),), "set_slow_zone_speed"))
register(CommandSpec("accel", "parameter", "Acceleration and deceleration limit of the main shaft.",
    (ParamSpec("value", "quantity", "acceleration limit", "angular_acceleration", "deg/s2", 10.0, 5000.0),),
    "set_acceleration"))
register(CommandSpec("jog_zone", "parameter", "Angular width of the jog zone where turns cross over.",
    (_angle("angle", "jog-zone width", 15.0, 40.0),), "set_jog_zone"))
register(CommandSpec("set_tension", "parameter", "Tension set point of a supply unit.",
    (_unit(), ParamSpec("value", "quantity", "tension set point", "force", "g", 0.5, 50.0)), "set_tension_setpoint"))
register(CommandSpec("spool", "parameter",
    "The product spool this program winds on (the coil's mandrel): its winding-surface radius, "
    "flange height and winding width between the flanges. Before the first motion; without it the "
    "machine's own spool is used.",
    (_length("radius", "mandrel winding-surface radius (the coil's inner radius)", 1.0, 500.0),
     _length("flange", "flange height above the winding surface (default: the machine spool's)", 0.1, 200.0,
             required=False),
     _length("width", "winding width between the flanges, centred on x = 0 (default: the machine spool's)",
             0.1, 1000.0, required=False)),
    "set_spool"))
register(CommandSpec("feedforward", "parameter",
    "Switch a supply unit's tension feedforward on or off (the source its controller set names: the thesis's "
    "analog path from the theta command, or fogwind's from the theta reference).",
    (_unit(), ParamSpec("on", "choice", "on switches it on, off off", choices=ON_OFF)), "set_feedforward"))
register(CommandSpec("controller", "parameter",
    "Switch a supply unit's controller set: the unit model's [controllers.NAME] (loops, notch, feedforward "
    "source, learning control over turns) or thesis_pid, its base (the thesis's PID). Refused while the unit is "
    "ACTIVE (its loops hold the fiber: the new set's filters and integrators would start under load); switch "
    "before `tension UNIT ACTIVE` or while it rides. The unit's tension, dancer position and gains are kept.",
    (_unit(), ParamSpec("name", "choice", "controller set", choices={n: n for n in controller_set_names()})),
    "set_controller"))
register(CommandSpec("gains", "parameter", "Tension-loop PID gains of a supply unit (load cell -> dancer motor).",
    (_unit(),
     ParamSpec("kp", "number", "proportional gain", minimum=0.0, maximum=1e4),
     ParamSpec("ki", "number", "integral gain", minimum=0.0, maximum=1e5, required=False),
     ParamSpec("kd", "number", "derivative gain", minimum=0.0, maximum=1e3, required=False)),
    "set_gains"))

# --- program commands -----------------------------------------------------------------

register(CommandSpec("pause", "program",
    "Stop and wait for the operator to confirm at the terminal (an unattended run logs it and goes on).",
    (ParamSpec("message", "text", "what the operator should check", required=False),), None))
register(CommandSpec("message", "program", "Show a message to the operator and log it.",
    (ParamSpec("text", "text", "the message"),), None))

"""The winder's OPC UA information model, as data (no server, no client here).

One object ``Winder`` under ``Objects`` in namespace :data:`NAMESPACE_URI` holds:

* ``Identification`` and ``MachineryBuildingBlocks`` with the OPC 40001 (Machinery)
  names (``Manufacturer``, ``Model``, ..., ``MachineryItemState/CurrentState``,
  ``MachineryOperationMode/CurrentState``), as plain variables: the companion
  specification's object and state-machine types are not imported (see
  :data:`MACHINERY_NOTE`);
* the machine's state (:data:`VARIABLES`): axes, supply units, main shaft, ride clamps,
  relays, the heartbeat and watchdog, every value in SI;
* ``Commands``: one method per :class:`fogwind.machine.backend.Backend` method
  (:func:`backend_methods`: same names in PascalCase, same arguments in the same units),
  plus the controller's own (:data:`CONTROLLER_METHODS`); every method answers the same
  outputs (:data:`METHOD_OUTPUTS`);
* two event types (:data:`EVENT_TYPES`): every machine event, and every block of the
  500 Hz signals.

Every Double with a unit is an analog value: an ``AnalogUnitRangeType`` (an AnalogItemType
with mandatory EngineeringUnits) carrying its unit as EUInformation with the UNECE code
(:data:`UNECE_UNITS`) and its EURange from the machine file (:func:`analog_ranges`); the two
clocks (``MachineTime``, ``Heartbeat/Timeout``) have a unit but no range and are
``AnalogUnitType``. Every machine event carries a Severity by its kind (:func:`severity`).

OPC UA has no null: an absent optional argument is sent as NaN (a number), ``""`` (a
string) or 0 (an integer: ``ride``), see :data:`ABSENT`.
"""

from __future__ import annotations

import inspect
import math
import typing
from dataclasses import dataclass
from typing import Any

from fogwind.machine.backend import Backend
from fogwind.vocabulary import AXIS_NAMES, UNIT_NAMES

NAMESPACE_URI = "urn:fogwind:winder"
#: the model's version (``Identification/ModelVersion``): a client refuses a server with another
MODEL_VERSION = "3"
#: the date this version of the model was published (NodeSet2 ``<Models>``, NamespaceMetadata)
PUBLICATION_DATE = "2026-12-25T00:00:00Z"
ROOT = "Winder"
CLAMP_NUMBERS = (1, 2)

MACHINERY_NOTE = (
    "The names follow OPC 40001-1 (Machinery): `Identification` with the MachineIdentificationType's "
    "Manufacturer, Model, SerialNumber, ProductInstanceUri and SoftwareRevision, and "
    "`MachineryBuildingBlocks` with MachineryItemState (NotAvailable, OutOfService, NotExecuting, Executing) "
    "and MachineryOperationMode (None, Maintenance, Setup, Processing). They are plain variables of this "
    "namespace with String values, not instances of the companion specification's types (its NodeSet "
    "and the DI NodeSet it needs are not loaded), so a Machinery-aware client finds them by browse name, "
    "not by type. `ModelVersion` is this model's own. Axes, supply units, shaft, clamps, relays, heartbeat "
    "and the commands have no Machinery counterpart (OPC 40001 describes a machine, not its process); they "
    "are this namespace's.")

#: UNECE Recommendation 20 common code and name of each unit the models use (the SI units; the MES
#: view's hours) (OPC UA Part 8,
#: EUInformation: UnitId packs the code's characters into an Int32, :func:`unece_unit_id`)
UNECE_URI = "http://www.opcfoundation.org/UA/units/un/cefact"
UNECE_UNITS = {"m": ("MTR", "metre"), "rad": ("C81", "radian"), "N": ("NEW", "newton"), "s": ("SEC", "second"),
               "rad/s": ("2A", "radian per second"), "h": ("HUR", "hour")}


def unece_unit_id(code: str) -> int:
    """The EUInformation UnitId of a UNECE common code (OPC UA Part 8, 5.6.3: each character's
    byte shifted in, ``"MTR"`` -> 5067858)."""
    unit_id = 0
    for char in code:
        unit_id = (unit_id << 8) | ord(char)
    return unit_id


MACHINERY_ITEM_STATES = ("NotAvailable", "OutOfService", "NotExecuting", "Executing")
OPERATION_MODES = ("None", "Maintenance", "Setup", "Processing")


@dataclass(frozen=True)
class Variable:
    """One variable: its browse path under ``Winder`` (``/``-separated), OPC UA type, unit, meaning."""

    path: str
    type: str          # Double, Boolean, String, UInt32, Int32
    unit: str          # SI unit ("" for none)
    description: str
    writable: bool = False

    @property
    def analog(self) -> bool:
        """A value with a unit (AnalogUnitType; with a range AnalogUnitRangeType)."""
        return self.type == "Double" and self.unit != ""


def analog_ranges(machine: Any, dancer_travel_m: tuple[float, float]) -> dict[str, tuple[float, float]]:
    """EURange (low, high) in SI of each analog value with a range, from a machine's parameters.

    Parameters
    ----------
    machine
        :class:`fogwind.machine.params.MachineParams`: axis travel [mm, deg], shaft speed limit
        [deg/s], spool hub and flange radii [mm], tension set-point limits and load-cell full
        scale [g].
    dancer_travel_m
        The supply units' dancer end stops (the unit model's plant ``travel_min``, ``travel_max``) [m].
    """
    from fogwind import units

    out: dict[str, tuple[float, float]] = {}
    for name, axis in machine.axes.items():
        conv = units.mm_to_m if name in ("x", "y", "z") else units.deg_to_rad
        out[f"Axes/{name.upper()}/Position"] = (float(conv(axis.travel_min)), float(conv(axis.travel_max)))
    t = machine.tension
    full_scale = float(units.gf_to_n(machine.faults.load_cell_full_scale_g))
    for u in UNIT_NAMES:
        base = f"SupplyUnits/{u}"
        out[f"{base}/TensionSetpoint"] = (float(units.gf_to_n(t.set_tension_min_g)), float(units.gf_to_n(t.set_tension_max_g)))
        out[f"{base}/Tension"] = (0.0, float(units.gf_to_n(t.max_tension_g)))   # above it: a fault
        out[f"{base}/LoadCell"] = (-full_scale, full_scale)
        out[f"{base}/DancerPosition"] = (float(dancer_travel_m[0]), float(dancer_travel_m[1]))
    shaft = machine.shaft
    top = float(units.dps_to_rads(shaft.max_speed_dps))
    out["MainShaft/Angle"] = (0.0, 2 * math.pi)
    out["MainShaft/Speed"] = (-top, top)
    out["MainShaft/CoilBuild"] = (0.0, float(units.mm_to_m(shaft.flange_radius_mm - shaft.hub_radius_mm)))
    out["MainShaft/HubRadius"] = (0.0, float(units.mm_to_m(shaft.flange_radius_mm)))
    return out


def _axis_vars(axis: str) -> list[Variable]:
    unit = "m" if axis in ("x", "y", "z") else "rad"
    base = f"Axes/{axis.upper()}"
    return [Variable(f"{base}/Position", "Double", unit, f"axis {axis} position (encoder) [{unit}]"),
            Variable(f"{base}/Homed", "Boolean", "", f"axis {axis} homed since power-on"),
            Variable(f"{base}/Enabled", "Boolean", "", f"axis {axis} drive enabled"),
            Variable(f"{base}/Fault", "Boolean", "", f"axis {axis} drive faulted")]


def _unit_vars(unit: str) -> list[Variable]:
    base = f"SupplyUnits/{unit}"
    return [Variable(f"{base}/TensionState", "String", "", f"unit {unit} tension-control state (OFF, PASSIVE, "
                     "ACTIVE, RIDE, RIDE_PREP, RIDE_ACTIVE)"),
            Variable(f"{base}/TensionSetpoint", "Double", "N", f"unit {unit} fiber tension set point in ACTIVE [N]"),
            Variable(f"{base}/Tension", "Double", "N", f"unit {unit} fiber tension at the last safe point [N] "
                     "(the twin's true tension; a real controller serves its best estimate)"),
            Variable(f"{base}/LoadCell", "Double", "N", f"unit {unit} load-cell reading, last sample [N]"),
            Variable(f"{base}/DancerPosition", "Double", "m", f"unit {unit} dancer position [m]"),
            Variable(f"{base}/Brake", "Boolean", "", f"unit {unit} supply-spool brake engaged"),
            Variable(f"{base}/Coupled", "Boolean", "", f"unit {unit} on the positioning system"),
            Variable(f"{base}/Clamp", "Int32", "", f"ride clamp holding unit {unit} (0: none)"),
            Variable(f"{base}/Channel", "String", "", f"control channel (A or B: load-cell compensation, gains) "
                     f"unit {unit} is wired to through the slip rings and the ride relays")]


def _clamp_vars(n: int) -> list[Variable]:
    base = f"RideClamps/Clamp{n}"
    return [Variable(f"{base}/Closed", "Boolean", "", f"ride clamp {n} closed"),
            Variable(f"{base}/Unit", "String", "", f"unit held by ride clamp {n} (\"\": none)"),
            Variable(f"{base}/Detected", "Boolean", "", f"ride clamp {n}'s presence detection sees a unit")]


IDENTIFICATION = ("Manufacturer", "Model", "SerialNumber", "ProductInstanceUri", "SoftwareRevision", "ModelVersion")
#: the names that describe the machine itself (not this model: ``ModelVersion``)
MACHINE_IDENTIFICATION = IDENTIFICATION[:-1]

VARIABLES: tuple[Variable, ...] = tuple(
    [Variable(f"Identification/{n}", "String", "", f"OPC 40001 identification: {n}" if n != "ModelVersion"
              else "version of this information model (a client refuses another)") for n in IDENTIFICATION]
    + [Variable("MachineryBuildingBlocks/MachineryItemState/CurrentState", "String", "",
                "OPC 40001 MachineryItemState: " + ", ".join(MACHINERY_ITEM_STATES)),
       Variable("MachineryBuildingBlocks/MachineryOperationMode/CurrentState", "String", "",
                "OPC 40001 MachineryOperationMode: " + ", ".join(OPERATION_MODES))]
    + [Variable("MachineTime", "Double", "s", "machine time since the controller started [s]"),
       Variable("Powered", "Boolean", "", "the machine's DIO start-up is done"),
       Variable("Fault", "String", "", "the fault holding the machine in its safe state (\"\": none)"),
       Variable("FaultKind", "String", "", "that fault's kind (fiber_break, emergency_stop, ...; \"\": none)"),
       Variable("FaultTarget", "String", "", "the unit or axis that fault struck (\"\": none or the machine)"),
       Variable("EmergencyStop", "Boolean", "", "the emergency stop is active (ClearFaults releases it)"),
       Variable("Held", "Boolean", "", "a running wind is held at a safe point, waiting for ResumeHold"),
       Variable("MachineConfiguration/Toml", "String", "", "the machine file the controller runs (fogwind's "
                "machine TOML: geometry, limits, tension loops): a host's dry run runs on it"),
       Variable("MachineConfiguration/Version", "String", "", "that file's version: the SHA-256 of its text "
                "(hex); a host refuses a configuration whose text does not hash to it")]
    + [v for a in AXIS_NAMES for v in _axis_vars(a)]
    + [v for u in UNIT_NAMES for v in _unit_vars(u)]
    + [Variable("MainShaft/Angle", "Double", "rad", "main-shaft angle, wrapped to [0, 2 pi) [rad]"),
       Variable("MainShaft/Speed", "Double", "rad/s", "main-shaft speed, winding sense positive [rad/s]"),
       Variable("MainShaft/CoilBuild", "Double", "m", "radial build of the coil on the hub [m]"),
       Variable("MainShaft/HubRadius", "Double", "m", "product spool's hub radius [m]")]
    + [v for n in CLAMP_NUMBERS for v in _clamp_vars(n)]
    + [Variable("Relays/Swapped", "Boolean", "", "ride relay board crossed (slip ring 1 to B, 2 to A)")]
    + [Variable("Events/LastSequence", "UInt32", "", "Sequence of the last MachineEvent emitted (0: none yet): "
                "a host that subscribes later starts after it, the events before it are not its run's"),
       Variable("Events/LastSignalSequence", "UInt32", "", "Sequence of the last SignalBlock emitted (0: none yet)")]
    + [Variable("Heartbeat/Counter", "UInt32", "", "written by the supervising host, changed at least every "
                "Heartbeat/Timeout; the controller's watchdog trips when it stops changing", writable=True),
       Variable("Heartbeat/Timeout", "Double", "s", "the watchdog's timeout [s]"),
       Variable("Heartbeat/Tripped", "Boolean", "", "the watchdog tripped: the machine was brought to its "
                "safe state (shaft stopped, units OFF, brakes on); cleared when the heartbeat comes back")]
)

#: outputs of every method: how the command ended (Status 0 done, 1 refused, 2 fault, 3 aborted)
METHOD_OUTPUTS: tuple[tuple[str, str, str], ...] = (
    ("Status", "Int32", "0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), "
                        "3 aborted (held at a safe point, at rest)"),
    ("Message", "String", "the controller's message for a refusal, fault or abort (\"\" when done)"),
    ("MachineTime", "Double", "machine time when the command ended [s]"),
    ("EventSequence", "UInt32", "sequence number of the last MachineEvent the command emitted"),
    ("SignalSequence", "UInt32", "sequence number of the last SignalBlock the command emitted"),
    ("Data", "String", "JSON result: the machine snapshot for Checkpoint, else \"\""),
)
STATUS_DONE, STATUS_REFUSED, STATUS_FAULT, STATUS_ABORTED = 0, 1, 2, 3

#: the controller's own methods (not Backend methods): name, inputs (name, type, description), meaning
CONTROLLER_METHODS: tuple[tuple[str, tuple[tuple[str, str, str], ...], str], ...] = (
    ("PowerOn", (), "the machine's DIO start-up (a fresh run, before its first command)"),
    ("Restore", (("Snapshot", "String", "JSON snapshot a Checkpoint returned"),),
     "put the machine back into a checkpointed state (a resumed run)"),
    ("RequestHold", (), "hold a running wind at the next safe point: the controller emits a `held` "
                        "MachineEvent (Details: turns, turns_wound, turns_left), sets Held and waits for "
                        "ResumeHold; call it on a second session: the first one is waiting for the wind"),
    ("ResumeHold", (("Proceed", "Boolean", "true: wind the turns left; false: abort the wind (it then ends "
                                           "with Status 3, at rest)"),),
     "answer a held wind (refused when nothing is held); a host that is lost answers false (the watchdog)"),
    ("EmergencyStop", (), "stop now, on any session and while a command runs: shaft stopped at its maximum "
                          "deceleration, both units OFF with their brakes on, the axes disabled; a running "
                          "command ends with Status 2"),
    ("ClearFaults", (), "clear the faults (and the emergency stop) once the machine is at rest; the axes "
                        "must be homed again"),
)

#: OPC UA encoding of an absent optional argument, per type
ABSENT = {"Double": math.nan, "String": "", "Int32": 0}

_TYPES = {float: "Double", int: "Int32", str: "String", bool: "Boolean"}


#: what each Backend argument means, with its unit (``method.argument`` where a name means
#: different things in different methods); an InputArguments Description (absent: "optional: ...")
ARGUMENT_TEXT = {
    "axes": "the axes to home: all, x, y, z, a or b (absent: all)",
    "x": "x target [m from the product spool's mid-plane, along the shaft] (absent: x stays)",
    "y": "y target [m] (absent: y stays)", "z": "z target [m] (absent: z stays)",
    "a": "a target [rad, round the shaft from +y towards +z] (absent: a stays)",
    "b": "b target [rad, tilt about z] (absent: b stays)",
    "unit": "supply unit: A or B",
    "inject_fault.unit": "unit the fault strikes: A or B (absent: the paying unit; detection_lost: the riding one)",
    "pose": "payout (guide wheel at the product spool) or ride (at its ride clamp)",
    "turns": "turns to wind (> 0)",
    "direction": "traverse direction: +1 towards +x, -1 towards -x",
    "pitch": "axial advance per turn [m, >= 0] (absent: x stays)",
    "index": "layer number of the plan (1: on the mandrel)",
    "configuration": "machine configuration a, b, c or d (thesis Fig. 2.1)",
    "radius": "winding radius at the fiber centre [m]",
    "s_start": "fiber position where the layer starts [m from the fiber's midpoint; half A negative]",
    "s_end": "fiber position where the layer ends [m from the fiber's midpoint; half A negative]",
    "x_start": "axial centre of the first turn [m from the spool's mid-plane] (absent: from where x is)",
    "state": "tension-control state: OFF, PASSIVE, ACTIVE, RIDE, RIDE_PREP or RIDE_ACTIVE",
    "ride": "ride clamp expected: 1 or 2 (absent, 0: whichever the unit is docked at)",
    "engaged": "true: brake engaged, false: released",
    "switched": "false: slip ring 1 to unit A, ring 2 to B; true: crossed",
    "time": "dwell time [s, >= 0]",
    "label": "name of the completed stage (normally the layer)",
    "kind": "fault kind (fiber_break, emergency_stop, axis_drive_fault, ...: fogwind.vocabulary.FAULT_KINDS)",
    "axis": "axis the fault strikes: x, y, z, a or b (absent: x)",
    "set_winding_speed.value": "main-shaft winding speed [rad/s, > 0]",
    "set_slow_zone_speed.value": "main-shaft speed inside the jog zone [rad/s, > 0]",
    "set_acceleration.value": "main-shaft acceleration and deceleration limit [rad/s^2, > 0]",
    "set_tension_setpoint.value": "fiber tension set point in ACTIVE [N, a pull]",
    "angle": "width of the jog zone [rad, from shaft angle 0 in the winding sense]",
    "kp": "loop-2 proportional gain (load-cell tension [N] -> dancer force [N]; dimensionless, >= 0)",
    "ki": "loop-2 integral gain [1/s, >= 0] (absent: kept)",
    "kd": "loop-2 derivative gain [s, >= 0] (absent: kept)",
    "on": "true: tension feedforward on, false: off",
    "name": "controller set of the unit model ([controllers.NAME], or thesis_pid)",
    "set_spool.radius": "product spool's hub (winding-surface) radius [m]",
    "flange": "flange height above the hub [m] (absent: the machine spool's)",
    "width": "winding width between the flanges [m] (absent: the machine spool's)",
    "reason": "why the run is stopped (the operator's or the interpreter's words)",
}


@dataclass(frozen=True)
class Argument:
    """One method input: the Backend parameter's name, OPC UA type, whether it may be absent,
    and what it means (with its unit: :data:`ARGUMENT_TEXT`, :data:`CONTROLLER_METHODS`)."""

    name: str
    type: str
    optional: bool
    description: str = ""


@dataclass(frozen=True)
class Method:
    """One ``Commands`` method: its browse name, the Backend method it mirrors, inputs, docstring."""

    name: str
    backend: str | None
    inputs: tuple[Argument, ...]
    description: str


def pascal(name: str) -> str:
    """``wind_layer`` -> ``WindLayer``."""
    return "".join(part.capitalize() for part in name.split("_"))


def _argument(method: str, name: str, hint: object) -> Argument:
    args = typing.get_args(hint)
    optional = type(None) in args
    base = next((a for a in args if a is not type(None)), hint) if args else hint
    text = ARGUMENT_TEXT.get(f"{method}.{name}") or ARGUMENT_TEXT[name]
    return Argument(name, _TYPES[base], optional, ("optional: " if optional else "") + text)


def backend_methods() -> tuple[Method, ...]:
    """One method per :class:`~fogwind.machine.backend.Backend` method (``now`` is the
    ``MachineTime`` variable instead), its arguments taken from the protocol's signature."""
    out = []
    for name, fn in inspect.getmembers(Backend, inspect.isfunction):
        if name.startswith("_") or name == "now":
            continue
        hints = typing.get_type_hints(fn)
        params = [p for p in inspect.signature(fn).parameters if p != "self"]
        out.append(Method(pascal(name), name, tuple(_argument(name, p, hints[p]) for p in params),
                          inspect.cleandoc(fn.__doc__ or "")))
    return tuple(sorted(out, key=lambda m: m.name))


def controller_methods() -> tuple[Method, ...]:
    """The controller's own methods (:data:`CONTROLLER_METHODS`), in the order listed."""
    return tuple(Method(name, None, tuple(Argument(a, t, False, d) for a, t, d in args), doc)
                 for name, args, doc in CONTROLLER_METHODS)


def all_methods() -> tuple[Method, ...]:
    """Every ``Commands`` method: the Backend's, then the controller's."""
    return backend_methods() + controller_methods()


def method_by_backend_name() -> dict[str, Method]:
    """The Backend's methods by their Python name (``wind_layer`` -> the ``WindLayer`` method)."""
    return {m.backend: m for m in backend_methods()}


#: the two event types: name, fields (name, type, array?, unit, description), meaning
EVENT_TYPES: tuple[tuple[str, tuple[tuple[str, str, bool, str, str], ...], str], ...] = (
    ("MachineEventType", (
        ("Sequence", "UInt32", False, "", "1, 2, ... in the order the machine emitted them (a gap is a lost event)"),
        ("MachineTime", "Double", False, "s", "machine time of the event [s]"),
        ("Kind", "String", False, "", "the event's kind (tension_state, clamp, refused, fault, checkpoint, ...)"),
        ("Details", "String", False, "", "the event's other fields as a JSON object (SI where they carry a unit "
                                          "in their name, as the twin's)"),
        ("SignalSequence", "UInt32", False, "", "Sequence of the last SignalBlock emitted before this event"),
    ), "every machine event: state transitions, clamps, refusals, faults"),
    ("SignalBlockEventType", (
        ("Sequence", "UInt32", False, "", "1, 2, ... per block (a gap is a lost block)"),
        ("EventSequence", "UInt32", False, "", "Sequence of the last MachineEvent emitted before this block"),
        ("SampleTime", "Double", True, "s", "machine time of each 500 Hz sample [s]"),
        ("ShaftAngle", "Double", True, "rad", "main-shaft angle, unwrapped [rad]"),
        ("ShaftSpeed", "Double", True, "rad/s", "main-shaft speed [rad/s]"),
        *((f"LoadCell{u}", "Double", True, "N", f"unit {u} load-cell reading [N]") for u in UNIT_NAMES),
        *((f"Tension{u}", "Double", True, "N", f"unit {u} true fiber tension [N] (the twin's; NaN on hardware)")
          for u in UNIT_NAMES),
        *((f"Dancer{u}", "Double", True, "m", f"unit {u} dancer position [m]") for u in UNIT_NAMES),
        *((f"SpoolSpeed{u}", "Double", True, "rad/s", f"unit {u} supply-spool speed [rad/s] (NaN: not measured)")
          for u in UNIT_NAMES),
    ), "one block of the 500 Hz signals, emitted after each block the controller commits"),
)


#: Severity (OPC UA Part 5 BaseEventType: 1 lowest ... 1000 highest) of a MachineEvent by its
#: kind: a fault or a tripped watchdog high, a refusal medium, the rest (state changes,
#: checkpoints, ...) low; a SignalBlock (data, not a notification) lowest
SEVERITY = {"fault": 900, "watchdog": 900, "fault_onset": 800, "safe_state": 700, "refused": 500, "refusal": 500}
SEVERITY_INFO = 100
SEVERITY_SIGNALS = 1


def severity(kind: str) -> int:
    """The Severity of a MachineEvent of ``kind`` (:data:`SEVERITY`; others :data:`SEVERITY_INFO`)."""
    return SEVERITY.get(kind, SEVERITY_INFO)

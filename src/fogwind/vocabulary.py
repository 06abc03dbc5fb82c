"""The machine's words, defined once: supply units, axes, tension states, fault kinds.

A leaf module (it imports nothing of fogwind), so the command language
(:mod:`fogwind.program.commands`), the run-folder format (:mod:`fogwind.runlog.schema`),
the twin (:mod:`fogwind.machine`) and the console all take their words from here.

==================  ==========================================================================
``UNIT_NAMES``      the two supply units, ``A`` and ``B`` (thesis 1.4)
``AXIS_NAMES``      the positioning system: linear ``x`` (along the shaft), ``y``, ``z`` [m];
                    rotary ``a`` (round the shaft), ``b`` [rad] (user units mm and deg)
``TensionState``    the six tension-control states of a supply unit (thesis 3.4); their
                    transitions are :mod:`fogwind.machine.tension_states`'
``TENSION_STATES``  their names in this order; a run folder's ``state_a``/``state_b`` hold an
                    index into it (the order is part of the run-folder format)
``FAULT_KINDS``     the faults that can be injected (:mod:`fogwind.machine.faults` says how
                    each is detected); ``UNIT_FAULTS`` strike a supply unit, ``axis_drive_fault``
                    an axis, ``emergency_stop`` the machine
``DETECTED_FAULTS`` what the monitors report: the injectable kinds and ``over_tension``
                    (the slack monitor's twin, tension above its maximum)
==================  ==========================================================================
"""

from __future__ import annotations

from enum import Enum
from typing import Literal, get_args

#: a supply unit's name, as a type (pydantic models and the console's API take it)
UnitName = Literal["A", "B"]
UNIT_NAMES: tuple[str, ...] = get_args(UnitName)
#: an axis's name, as a type
AxisName = Literal["x", "y", "z", "a", "b"]
AXIS_NAMES: tuple[str, ...] = get_args(AxisName)


class TensionState(str, Enum):
    """A supply unit's tension-control state (thesis 3.4); the value is the name."""

    OFF = "OFF"
    PASSIVE = "PASSIVE"
    ACTIVE = "ACTIVE"
    RIDE = "RIDE"
    RIDE_PREP = "RIDE_PREP"
    RIDE_ACTIVE = "RIDE_ACTIVE"


TENSION_STATES: tuple[str, ...] = tuple(s.value for s in TensionState)
#: a tension state's name, as a type
TensionStateName = Literal[TENSION_STATES]  # type: ignore[valid-type]

UNIT_FAULTS = ("fiber_break", "load_cell_stuck", "load_cell_nan", "load_cell_saturation",
               "dancer_end_stop", "detection_lost")
FAULT_KINDS = UNIT_FAULTS + ("axis_drive_fault", "emergency_stop")
DETECTED_FAULTS = FAULT_KINDS + ("over_tension",)

"""What the console tells an operator about a fault: what happened and what to do.

One entry per kind the machine detects (:data:`fogwind.vocabulary.DETECTED_FAULTS`: the
injectable kinds and ``over_tension``, which the slack monitor reports when the tension
exceeds its maximum).
Every fault leaves the machine in the same safe state (shaft stopped, both units OFF with
their brakes on); what to do before going on differs.
"""

from __future__ import annotations

SAFE_STATE = "The machine stopped the shaft and turned both supply units OFF (brakes on)."
GO_ON = ("Then clear the fault (Clear faults), and resume the run from its last checkpoint "
         "(Past runs: Resume): the layer that was struck is wound again.")

#: the fault kinds that disable the axes (their home is lost): no job starts until they are homed
NEEDS_HOMING = ("emergency_stop", "axis_drive_fault")

ADVICE: dict[str, tuple[str, str]] = {
    "fiber_break": ("The fiber broke at unit {target}: its load cell read slack.",
                    "Splice or re-thread the fiber on unit {target} and check the guide wheels for a burr. "),
    "over_tension": ("The tension at unit {target} went over its maximum.",
                     "Check unit {target}'s fiber path for a snag (guide wheel, pulley) and its set point. "),
    "load_cell_stuck": ("Unit {target}'s load cell stopped changing (stuck reading).",
                        "Check unit {target}'s load-cell cable and amplifier; replace the cell if it stays stuck. "),
    "load_cell_nan": ("Unit {target}'s load cell gave no valid reading.",
                      "Check unit {target}'s load-cell cable and its slip ring contact. "),
    "load_cell_saturation": ("Unit {target}'s load cell read full scale.",
                             "Check unit {target} for a jammed fiber or a shorted load-cell cable. "),
    "dancer_end_stop": ("Unit {target}'s dancer reached an end of its travel (the supply spool jammed or ran free).",
                        "Free unit {target}'s supply spool, check its motor, and bring the dancer back to mid travel. "),
    "detection_lost": ("The detection input of unit {target}'s ride clamp opened while it was clamped.",
                       "Check that unit {target} sits in its ride clamp and that the detection jumper makes contact. "),
    "axis_drive_fault": ("The drive of axis {target} reported a fault.",
                         "Check the {target} drive's display and its cable; the axes must be homed again. "),
    "link_lost": ("The link to the controller at {target} was lost (the controller stopped answering or the "
                  "network dropped); the controller's watchdog stops the machine once the host's heartbeat stops.",
                  "Check that the controller runs and is reachable; fogwind connects again by itself. "),
    "emergency_stop": ("The emergency stop was pressed.",
                       "Make sure it is safe to go on; the axes are disabled and must be homed again. "),
}


def advice(kind: str, target: str | None = None) -> dict[str, str]:
    """``{"kind", "what_happened", "what_to_do"}`` for a fault of ``kind`` on ``target``."""
    what, todo = ADVICE.get(kind, (f"The machine reported a fault ({kind}).",
                                   "Find its cause in the run's events before going on. "))
    target = target or "?"
    return {"kind": kind, "what_happened": f"{what.format(target=target)} {SAFE_STATE}",
            "what_to_do": todo.format(target=target) + GO_ON}


def refusal_advice(message: str) -> dict[str, str]:
    """A refused command: nothing moved; the message says which interlock."""
    return {"kind": "refused", "what_happened": f"The machine refused a command and moved nothing: {message}",
            "what_to_do": "Fix the program (or the machine's set-up) at that line, check it again and start it; "
                          "or resume the run from its last checkpoint."}

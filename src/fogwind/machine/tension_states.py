"""The six tension-control states of a supply unit (thesis 3.4) and their transitions.

============  ====================================================================
OFF           brake engaged; a small dancer-motor bias is kept (the counterbalanced
              dancer would lose tension if the motor were disabled)
PASSIVE       brake released; the supply spool pulls back with a calibrated motor
              bias and the dancer rises against the spring probe (unwinding, swaps)
ACTIVE        the supply-spool servo lowers the dancer to horizontal, then the
              load-cell -> dancer-motor loop engages (winding)
RIDE          before the payout clamp lets go: the supply spool pulls the dancer up
              against the spring probe (20 g), then the brake engages
RIDE_PREP     dancer lowered to horizontal, brake engaged (no payout in ride)
RIDE_ACTIVE   calibrated open-loop dancer-motor bias keeps tension while rotating
============  ====================================================================

The states themselves are :class:`fogwind.vocabulary.TensionState` (one vocabulary for
the twin, the command language and the run folders). The allowed transitions are the table :data:`ALLOWED`; every state may drop to OFF
(the safe state faults use). Anything else raises :class:`TensionStateError`.
"""

from __future__ import annotations

from fogwind.machine.refusals import TensionStateError
from fogwind.vocabulary import TensionState


S = TensionState

#: state -> states it may change to (thesis 3.4 order; OFF reachable from everywhere).
ALLOWED: dict[TensionState, frozenset[TensionState]] = {
    S.OFF: frozenset({S.PASSIVE}),
    S.PASSIVE: frozenset({S.OFF, S.ACTIVE, S.RIDE}),
    S.ACTIVE: frozenset({S.OFF, S.PASSIVE, S.RIDE}),
    S.RIDE: frozenset({S.OFF, S.PASSIVE, S.RIDE_PREP}),
    S.RIDE_PREP: frozenset({S.OFF, S.RIDE, S.RIDE_ACTIVE}),
    S.RIDE_ACTIVE: frozenset({S.OFF, S.RIDE}),
}

#: states that need the unit on the ride clamp with its own channel (active ride system).
RIDE_SIDE = frozenset({S.RIDE_PREP, S.RIDE_ACTIVE})
#: states in which the brake holds the supply spool.
BRAKED = frozenset({S.OFF, S.RIDE, S.RIDE_PREP, S.RIDE_ACTIVE})


def parse_state(name: str | TensionState) -> TensionState:
    """``"ride_prep"``, ``"RIDE PREP"``, ``"ride-active"`` -> :class:`TensionState`."""
    if isinstance(name, TensionState):
        return name
    key = str(name).strip().upper().replace(" ", "_").replace("-", "_")
    try:
        return TensionState(key)
    except ValueError:
        raise TensionStateError(
            f"set tension state {name!r}", f"unknown state; choose one of {', '.join(s.value for s in S)}"
        ) from None


def check_transition(unit: str, old: TensionState, new: TensionState) -> None:
    """Raise :class:`TensionStateError` unless ``old -> new`` is in :data:`ALLOWED`."""
    if new == old:
        return
    if new not in ALLOWED[old]:
        allowed = ", ".join(sorted(s.value for s in ALLOWED[old]))
        raise TensionStateError(
            f"tension {unit} {new.value}",
            f"transition {old.value} -> {new.value} is not allowed (from {old.value}: {allowed})",
        )

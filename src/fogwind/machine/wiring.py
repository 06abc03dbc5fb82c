"""Wiring of the active ride system (thesis 3.2, 3.3).

* Two controller channels, ``"A"`` and ``"B"``: each carries one unit's load-cell
  thermal compensation and tuned gains (8 signals each, 16 in all).
* Three paths a unit can be connected through: the positioning-system coupler
  (``"head"``) and the slip rings of the two ride clamps (``"ring1"``, ``"ring2"``).
* The relay board: two relay modules of four SPDT relays each (8 channels per
  module), driven by ONE activation line so both always switch together. Off: ring 1
  -> channel A, ring 2 -> channel B (the head gets the channel no ring holds for a
  riding unit, i.e. the other one). On: swapped. Also on the board: the z-axis brake
  relay and two unused relays (clean-up discharges the board through them).
* Detection: a jumper on each unit shorts the clamp's digital input to ground when
  the unit sits at the clamp (works in any orientation). Active low: ``False`` = present.
* The DIO card flashes every output high for ``dio_flash_s`` when it initialises. If
  the board still has power or charge, the flash releases the z brake relay and z
  slips: the caller must re-home z. Clean-up (cut power, pulse the two unused relays
  for ``discharge_s``) leaves the board discharged so the next flash does nothing.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from fogwind.machine.params import WiringParams
from fogwind.vocabulary import UNIT_NAMES

CHANNELS = UNIT_NAMES           # one control channel per supply unit, named after it
RINGS = ("ring1", "ring2")
MODULES = ("K1", "K2")           # the two 4-SPDT ride-switching modules
Z_BRAKE = "K3"
UNUSED = ("K7", "K8")
ALL_RELAYS = ("K1", "K2", "K3", "K4", "K5", "K6", "K7", "K8")


def ring_of_clamp(clamp: int) -> str:
    """Clamp 1 or 2 -> its slip ring."""
    return RINGS[clamp - 1]


@dataclass
class RelayBoard:
    """Relay coils, board power and residual charge."""

    powered: bool = False
    charged: bool = True          # a fresh machine has never been cleaned up
    coils: dict[str, bool] = field(default_factory=lambda: {r: False for r in ALL_RELAYS})

    @property
    def ride_swapped(self) -> bool:
        """Both ride modules energised (they are driven together; see :meth:`set_ride_swap`)."""
        return self.coils["K1"] and self.coils["K2"]

    def consistent(self) -> bool:
        """Both ride modules in the same position (one activation line drives both)."""
        return self.coils["K1"] == self.coils["K2"]

    def set_ride_swap(self, on: bool) -> None:
        """Energise (``on``) or release both ride-switching modules; needs board power."""
        if not self.powered:
            raise RuntimeError("relay board has no power")
        for m in MODULES:
            self.coils[m] = on

    def channel_of(self, path: str, riding_ring: str | None) -> str:
        """The controller channel a unit on ``path`` is connected to."""
        swapped = self.ride_swapped
        if path in RINGS:
            base = 0 if path == "ring1" else 1
            return CHANNELS[base ^ int(swapped)]
        # the coupler gets the channel that the riding unit's ring does not use
        if riding_ring is None:
            return CHANNELS[int(swapped)]
        return CHANNELS[1 - CHANNELS.index(self.channel_of(riding_ring, None))]


class Wiring:
    """Relay board, detection inputs and the DIO card start-up / clean-up behaviour."""

    def __init__(self, params: WiringParams):
        self.params = params
        self.board = RelayBoard()
        self.jumper_ok = {"A": True, "B": True}       # a fault can open a unit's jumper contact
        self.z_brake_released = False

    def detection_input(self, clamp: int, unit_at_clamp: str | None) -> bool:
        """Digital input level of clamp ``clamp`` (active low: False = unit present)."""
        return not (unit_at_clamp is not None and self.jumper_ok[unit_at_clamp])

    def initialise_dio(self) -> dict:
        """DIO card start-up flash. Returns what it did (for the event log).

        ``z_slipped`` is True when the flash released the z brake (board powered or
        still charged): the z position is then unknown.
        """
        live = self.board.powered or self.board.charged
        self.board.powered = True     # the program powers the board after init
        self.board.charged = True
        for r in ALL_RELAYS:
            self.board.coils[r] = False
        return {"flash_s": self.params.dio_flash_s, "board_live": live, "z_slipped": live}

    def cleanup(self) -> dict:
        """Cut relay-board power, then pulse the two unused relays to discharge it."""
        self.board.powered = False
        for r in ALL_RELAYS:
            self.board.coils[r] = False
        self.board.charged = False
        return {"relays_pulsed": list(UNUSED), "discharge_s": self.params.discharge_s}

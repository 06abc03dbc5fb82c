"""Fiber accounting: where a coil's fiber is, m. One vocabulary for the plan, the placement and a wind.

A fiber of length L is split between the supply spools before winding: a symmetric
pattern puts half of it (L/2, from the midpoint to one end) on spool A (fiber end 1) and
half on spool B (end 2); a single-ended coil puts all of it on spool A (end 1 at the
mandrel, end 2 outside). Each end keeps a free *lead* of ``fiber.lead_length_m``. Then

    L = sum(wound_by_spool_m) + sum(leads_m) + sum(left_on_spools_m)

``wound_by_spool_m``: fiber on the coil from each spool, turns plus the climbs between
layers; ``leads_m``: the free lead at each end (``end1``, ``end2``); ``left_on_spools_m``:
what each spool still holds beyond its lead(s), neither wound nor needed as lead (less
than a turn per spool once a plan is wound). ``turns_vs_budget_pct`` compares the
turns alone with L minus both leads.

JSON (stable; ``fogwind coil plan|design|place --json`` and the ``coil`` key of ``fogwind
wind --json`` / ``fogwind report --json`` carry it as ``"fiber"``)::

    {"length_m", "lead_length_m", "wound_m", "turns_m", "climbs_m",
     "wound_by_spool_m": {"A", "B"}, "leads_m": {"end1", "end2"},
     "left_on_spools_m": {"A", "B"}, "turns_vs_budget_pct"}

``lead_length_m``, ``leads_m`` and ``turns_vs_budget_pct`` are null when the lead is not
known (a plan read from JSON without its ``fiber`` block); ``left_on_spools_m`` then
counts the leads in.
"""

from __future__ import annotations

from dataclasses import dataclass

from fogwind.vocabulary import UNIT_NAMES

SPOOLS = UNIT_NAMES   # the supply units' spools, one per half of the fiber
#: sign of ``s`` (the fiber distance from the midpoint) on each half: half A runs to fiber end 1
#: (s < 0), half B to end 2 (s > 0)
HALF_SIGN = {"A": -1.0, "B": 1.0}
FIBER_KEYS = ("length_m", "lead_length_m", "wound_m", "turns_m", "climbs_m", "wound_by_spool_m", "leads_m",
              "left_on_spools_m", "turns_vs_budget_pct")


@dataclass(frozen=True)
class FiberAccount:
    """Where the fiber of one coil is.

    Parameters
    ----------
    length_m : float
        Fiber length L, m.
    lead_length_m : float or None
        Free lead kept at each end, m (None: unknown).
    single_ended : bool
        All fiber on spool A (else L/2 on each spool).
    wound_by_spool_m : dict
        Fiber on the coil from each spool (turns and climbs), m.
    turns_m : float
        Fiber in the turns alone, m.
    """

    length_m: float
    lead_length_m: float | None
    single_ended: bool
    wound_by_spool_m: dict[str, float]
    turns_m: float

    def share_m(self, spool: str) -> float:
        """Fiber the supply spool held before winding, m."""
        if self.single_ended:
            return self.length_m if spool == "A" else 0.0
        return self.length_m / 2.0

    def budget_m(self, spool: str) -> float:
        """Fiber the spool may wind: its share less its lead(s), m (its share if the lead is unknown)."""
        lead = self.lead_length_m or 0.0
        if self.single_ended:
            return self.length_m - 2.0 * lead if spool == "A" else 0.0
        return self.length_m / 2.0 - lead

    @property
    def wound_m(self) -> float:
        """Fiber wound onto the coil from both spools [m]."""
        return float(sum(self.wound_by_spool_m.get(s, 0.0) for s in SPOOLS))

    @property
    def leads_m(self) -> dict[str, float] | None:
        """The leads left at each end of the coil [m] (None when the spec gives no lead length)."""
        if self.lead_length_m is None:
            return None
        return {"end1": self.lead_length_m, "end2": self.lead_length_m}

    @property
    def left_on_spools_m(self) -> dict[str, float]:
        """Fiber left on each supply spool after the wind [m] (negative: the coil took more than its
        budget)."""
        return {s: self.budget_m(s) - self.wound_by_spool_m.get(s, 0.0) for s in SPOOLS}

    @property
    def turns_vs_budget_pct(self) -> float | None:
        """(turns - (L - 2 leads)) / (L - 2 leads), %; None if the lead is unknown."""
        if self.lead_length_m is None:
            return None
        budget = self.length_m - 2.0 * self.lead_length_m
        return 100.0 * (self.turns_m - budget) / budget

    def to_json(self) -> dict:
        return {
            "length_m": self.length_m,
            "lead_length_m": self.lead_length_m,
            "wound_m": self.wound_m,
            "turns_m": self.turns_m,
            "climbs_m": self.wound_m - self.turns_m,
            "wound_by_spool_m": {s: float(self.wound_by_spool_m.get(s, 0.0)) for s in SPOOLS},
            "leads_m": self.leads_m,
            "left_on_spools_m": self.left_on_spools_m,
            "turns_vs_budget_pct": self.turns_vs_budget_pct,
        }

    def describe(self) -> str:
        """One line: wound, leads, left on the spools."""
        return describe_json(self.to_json())


def describe_json(fiber: dict) -> str:
    """One line from the ``fiber`` JSON block: wound, leads, left on the spools."""
    single = fiber["wound_by_spool_m"]["B"] == 0.0 and fiber["left_on_spools_m"]["B"] == 0.0
    left = ", ".join(f"{s} {v:.2f} m" for s, v in fiber["left_on_spools_m"].items() if not (single and s == "B"))
    lead = f"leads 2 x {fiber['lead_length_m']:g} m, " if fiber["lead_length_m"] is not None else ""
    return f"wound {fiber['wound_m']:.2f} m of {fiber['length_m']:g} m, {lead}left on the spools: {left}"

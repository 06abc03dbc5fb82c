"""The placement strategies compared on one coil (``fogwind coil place SPEC``).

:func:`compare_strategies` winds the coil's plan turn by turn with each strategy asked for
(:func:`fogwind.coil.placement.wind`) on one random fiber-diameter profile
(:class:`fogwind.coil.profile.DiameterProfile`), so the strategies meet the same fiber.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional

from fogwind.errors import InputError

#: ``--strategy`` -> the strategies it winds
STRATEGIES = {"both": ["adaptive", "fixed"], "adaptive": ["adaptive"], "fixed": ["fixed"]}


@dataclass(frozen=True)
class StrategyComparison:
    """Each strategy's :class:`~fogwind.coil.placement.PlacementResult` on the same fiber,
    the spec they wound (seed and correlation length applied) and the diameter variation [+-%]."""

    spec: object
    variation_pct: float
    results: dict

    def to_json(self) -> dict:
        """``{"variation_pct", "results": {strategy: placement result}}``."""
        return {"variation_pct": self.variation_pct, "results": {n: r.to_json() for n, r in self.results.items()}}


def strategy_names(strategy: str = "both", variation_pct: Optional[float] = None) -> list[str]:
    """The strategies ``--strategy`` winds (adaptive, fixed or both), refusing a bad one or a
    ``variation_pct`` outside 0..30 [+-%] (one line naming the option)."""
    names = STRATEGIES.get(strategy)
    if names is None:
        raise InputError(f"--strategy: use adaptive, fixed or both (got {strategy!r})")
    if variation_pct is not None and not 0 <= variation_pct <= 30:
        raise InputError(f"--variation: must be between 0 and 30 % (got {variation_pct:g})")
    return names


def with_profile_options(spec, seed: Optional[int] = None, correlation_length_m: Optional[float] = None):
    """``spec`` with the profile and camera ``seed`` and the profile's correlation length [m] (> 0) given."""
    if seed is not None:
        spec = spec.with_placement(seed=seed)
    if correlation_length_m is not None:
        if correlation_length_m <= 0:
            raise InputError(f"--correlation-length: must be > 0 m (got {correlation_length_m:g})")
        spec = spec.with_placement(correlation_length_m=correlation_length_m)
    return spec


def compare_strategies(spec, names: list[str], variation_pct: Optional[float] = None, plan=None,
                       progress: Optional[Callable[[int, int], None]] = None) -> StrategyComparison:
    """Wind ``plan`` (default: ``spec``'s) with each strategy of ``names`` on one diameter
    profile (``variation_pct`` [+-%] overrides ``fiber.diameter_tolerance_pct``);
    ``progress(done, total)`` after each layer of each strategy."""
    from fogwind.coil.placement import wind
    from fogwind.coil.plan import build_plan
    from fogwind.coil.profile import DiameterProfile

    plan = plan if plan is not None else build_plan(spec)
    tol = None if variation_pct is None else variation_pct / 100.0
    profile = DiameterProfile.from_spec(spec, tolerance=tol)
    results = {n: wind(spec, plan, n, profile, progress=progress) for n in names}
    return StrategyComparison(spec, spec.fiber.diameter_tolerance_pct if variation_pct is None else variation_pct,
                              results)

"""Everything about a coil before a metre of fiber is spent: geometry, plan, optics, loss.

:func:`design` gathers the geometry, the wind plan's fiber accounting, the Sagnac
figures and the placement verdict (both strategies) into one :class:`CoilDesign`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fogwind import optics
from fogwind.coil.geometry import CoilGeometry
from fogwind.coil.placement import PlacementResult, wind
from fogwind.coil.plan import WindPlan, build_plan


@dataclass
class CoilDesign:
    """A designed coil: spec, geometry, plan, and the placement of both strategies."""

    spec: object
    geometry: CoilGeometry
    plan: WindPlan
    placements: dict[str, PlacementResult]

    def to_json(self) -> dict:
        s, g, p = self.spec, self.geometry, self.plan
        n = len(p.layers)
        layer_fiber = [abs(seg.s_end_m - seg.s_start_m) for seg in p.layers]
        wound = float(np.sum(p.turns.length_m))
        scale = optics.scale_factor(p.fiber_length_m, p.mean_diameter_m, s.wavelength_m)
        return {
            "name": s.name,
            "pattern": s.pattern.name,
            "layer_string": p.layer_string,
            "winding_type": g.winding_type,
            "fiber_diameter_um": s.fiber.diameter_um,
            "fiber_length_m": p.fiber_length_m,
            "turns_per_layer": sorted({seg.turns for seg in p.layers}, reverse=True),
            "layers": n,
            "max_layers": g.max_layers,
            "turns_total": p.total_turns,
            "layer_pitch_um": g.layer_pitch_m * 1e6,
            "winding_height_mm": g.winding_height(n) * 1e3,
            "flange_height_mm": s.mandrel.flange_height_mm,
            "flange_margin_um": g.flange_margin_m * 1e6,
            "fiber_per_layer_m": layer_fiber,
            "wound_length_m": wound,
            "transitions_m": p.fiber_length_m - wound - sum(p.leads_m().values()),
            "leads_m": p.leads_m(),
            "lead_exits": self.lead_exits(),
            "fiber": p.fiber_account().to_json(),
            "mean_diameter_m": p.mean_diameter_m,
            "sensing_area_m2": p.sensing_area_m2,
            "fill_factor": g.fill_factor(n, p.total_turns),
            "scale_factor_s": scale,
            "earth_rate_phase_rad": optics.earth_rate_phase(p.fiber_length_m, p.mean_diameter_m, s.wavelength_m),
            "loss_db": s.fiber.attenuation_db_per_km * p.fiber_length_m / 1e3,
            "configurations": sorted({seg.configuration for seg in p.layers}),
            "swaps": len(p.swaps),
            "crossovers": len(p.crossovers),
            "tension_g": s.winding.tension_g,
            "jog_zone_deg": s.winding.jog_zone_deg,
            "placement": {
                name: {
                    "defects_total": r.defect_count,
                    "defects_by_kind": r.defects_by_kind(),
                    "max_neighbour_overlap_um": r.settings["max_neighbour_overlap_um"],
                    "turns": int(r.x_m.size),
                    "rest_layers": len(r.rest_layers),
                    "fiber": r.account.to_json(),
                }
                for name, r in self.placements.items()
            },
        }

    def lead_exits(self) -> dict[str, dict]:
        """Where each fiber end leaves the coil: the layer of its half's first (end 1 of a single-ended
        coil) or last turn, that turn's axial centre ``x_m`` (from flange 0) and ``flange`` (``"x=0"``
        or ``"x=W"`` if the turn lies against it, None for the end of a partial layer inside the width)."""
        p, d, w = self.plan, self.geometry.fiber_diameter_m, self.geometry.width_m

        def exit_at(seg, x: float) -> dict:
            flange = "x=0" if x <= d + 1e-12 else ("x=W" if x >= w - d - 1e-12 else None)
            return {"layer": seg.index, "flange": flange, "x_m": x}

        if p.single_ended:
            first, last = p.layers[0], p.layers[-1]
            return {"end1_inner": exit_at(first, first.x_start_m), "end2_outer": exit_at(last, last.x_end_m)}
        out = {}
        for seg in p.layers:
            out[seg.half] = exit_at(seg, seg.x_end_m)
        return out

    def render_text(self) -> str:
        j = self.to_json()
        def where(k: str) -> str:
            e = j["lead_exits"][k]
            return e["flange"] or f"x = {e['x_m'] * 1e3:.3f} mm"

        leads = ", ".join(f"{k} {v:.2f} m (leaves layer {j['lead_exits'][k]['layer']} at {where(k)})"
                          for k, v in j["leads_m"].items())
        account = self.plan.fiber_account()
        place = "; ".join(f"{k}: {v['defects_total']} defects" for k, v in j["placement"].items())
        return "\n".join(
            [
                f"{j['name']}: {j['pattern']} ({j['winding_type']}), {j['fiber_length_m']:g} m of {j['fiber_diameter_um']:g} um fiber",
                f"  layers {j['layers']} of at most {j['max_layers']}, turns per layer {j['turns_per_layer']}, "
                f"{j['turns_total']} turns, winding height {j['winding_height_mm']:.3f} mm, fill {j['fill_factor']:.4f}",
                f"  {account.describe()} ({account.turns_vs_budget_pct:+.3f} % turns vs length - 2 leads)",
                f"  free fiber at the ends: {leads}",
                f"  mean diameter {j['mean_diameter_m'] * 1e3:.3f} mm, sensing area N A {j['sensing_area_m2']:.3f} m^2",
                f"  scale factor {j['scale_factor_s']:.4f} s, Earth-rate phase {j['earth_rate_phase_rad']:.3e} rad, "
                f"loss {j['loss_db']:.2f} dB",
                f"  configurations {', '.join(j['configurations'])}; {j['swaps']} supply-unit swaps, {j['crossovers']} flange crossovers",
                f"  placement with +-{self.spec.fiber.diameter_tolerance_pct:g} % diameter variation: {place}",
            ]
        )


def design(spec) -> CoilDesign:
    """Design ``spec``: its plan and the placement of both strategies."""
    plan = build_plan(spec)
    placements = {name: wind(spec, plan, name) for name in ("adaptive", "fixed")}
    return CoilDesign(spec, CoilGeometry.from_spec(spec), plan, placements)

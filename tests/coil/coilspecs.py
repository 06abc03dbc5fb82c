"""Coil test helpers: the shipped examples and small hand-checkable specs."""

from __future__ import annotations

from pathlib import Path


from fogwind.coil.spec import spec_from_dict

ROOT = Path(__file__).resolve().parents[2]
STRATEGIC = ROOT / "examples" / "strategic_quadrupole.toml"
TACTICAL = ROOT / "examples" / "tactical_quadrupole.toml"


def small_spec_dict(**over) -> dict:
    """A small orthocyclic coil: 200 um fiber, 20 turns per odd layer, 30 mm mandrel."""
    data = {
        "name": "small",
        "fiber": {"diameter_um": 200.0, "length_m": 25.0, "lead_length_m": 0.5, "diameter_tolerance_pct": 0.0},
        "mandrel": {"inner_diameter_mm": 30.0, "width_mm": 4.02, "flange_height_mm": 3.0},
        "winding": {"pattern": "quadrupole"},
    }
    for dotted, value in over.items():
        section, key = dotted.split("__")
        data.setdefault(section, {})[key] = value
    return data


def small_spec(**over):
    return spec_from_dict(small_spec_dict(**over), "small.toml")



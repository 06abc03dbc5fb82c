"""The final cross-section of a run folder's coil (thesis Fig. 1.7), for its report.

A run folder whose ``run.json`` carries the coil spec (``spec``: ``{"path", "toml"}`` with
the coil TOML's text, as ``fogwind wind --spec`` records it, or the TOML's tables as a
JSON object) gets its planned
cross-section drawn by :func:`fogwind.coil.render.render_cross_section`, limited to the
layers the record reached (the ``layer`` column): what is on the mandrel when the run
ended. A spec that does not validate is reported, not raised: the tension analysis of
the run stays valid.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fogwind.errors import FogwindError

FILE_NAME = "cross_section.png"


def draw_run_cross_section(spec_data: Any, layers_reached: list[int], out_dir: Path) -> dict | None:
    """Draw ``out_dir/cross_section.png``; None when the run has no spec.

    Parameters
    ----------
    spec_data : dict or None
        ``run.json``'s ``spec``.
    layers_reached : list of int
        Layer numbers (1-based) that appear in the record; empty: the whole plan.

    Returns
    -------
    ``{"file", "coil", "pattern", "layers_planned", "layers_drawn", "turns_drawn"}``, or
    ``{"error": message}`` when the spec is not a valid coil spec.
    """
    if spec_data is None:
        return None
    from fogwind.coil.plan import build_plan
    from fogwind.coil.render import Window, render_cross_section
    from fogwind.coil.spec import spec_from_dict

    if not isinstance(spec_data, dict):
        return {"error": f"run.json: spec is a {type(spec_data).__name__}, not a coil spec table"}
    source = "run.json: spec"
    if isinstance(spec_data.get("toml"), str):
        import tomllib

        source = f"run.json: spec ({spec_data.get('path', 'toml text')})"
        try:
            spec_data = tomllib.loads(spec_data["toml"])
        except tomllib.TOMLDecodeError as exc:
            return {"error": f"{source}: {exc}"}
    try:
        spec = spec_from_dict(spec_data, source)
        plan = build_plan(spec)
    except FogwindError as exc:
        return {"error": str(exc)}
    planned = len(plan.layers)
    reached = [k for k in layers_reached if 1 <= k <= planned]
    last = max(reached) if reached else planned
    path = Path(out_dir) / FILE_NAME
    drawn = render_cross_section(spec, plan, [path], window=Window(layers=(1, last)))
    return {"file": str(path), "coil": spec.name, "pattern": spec.winding.pattern, "layers_planned": planned,
            "layers_drawn": last, "turns_drawn": drawn["turns_drawn"]}

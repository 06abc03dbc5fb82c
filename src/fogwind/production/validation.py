"""The fast path against a full wind on the twin: same coil, same unit model, layer by layer.

:func:`compare_with_full_wind` compiles the spec as ``fogwind program`` does, winds it
on the twin (:func:`fogwind.program.run.execute`, a run folder per twin seed, as
``fogwind wind`` does) and winds the same coil on the fast path with the spec's own
placement seed (so the placement is the full wind's, turn for turn) and the nominal unit
model (no coil-to-coil variation). The noise streams differ (the twin's seeds are its
own): the tension figures agree as two realisations of the same process do.
"""

from __future__ import annotations

import contextlib
import io
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from fogwind.production.fast_wind import FastPath, wind_coil
from fogwind.production.variation import CoilDraw


def full_wind(spec_path: Path, folder: Path, seed: int) -> dict[str, Any]:
    """Compile and wind ``spec_path`` on the twin (seed ``seed``) into run folder ``folder``:
    ``{"layers": [{"layer", "unit", "std_g", "avg_std_g", "mean_g"}], "coil": ..., "machine_time_s"}``."""
    from fogwind.cli import main
    from fogwind.program.checker import SHIPPED, check_program
    from fogwind.program.run import Session, execute, outcome_payload
    from fogwind.program.wound_coil import spec_record

    program = folder / "coil.wind"
    with contextlib.redirect_stdout(io.StringIO()):   # its one line "coil.wind: 4 layers, ..."
        code = main(["program", str(spec_path), "--out", str(program)])
    if code != 0:
        raise RuntimeError(f"{spec_path}: fogwind program failed")
    checked = check_program(program, machine=SHIPPED)
    session = Session("twin", out=folder / "run", seed=seed, spec=spec_record(spec_path))
    result, machine = execute(checked, session)
    payload = outcome_payload(result, machine, folder / "run")
    if result.outcome != "completed":
        raise RuntimeError(f"{spec_path}: the full wind ended {result.outcome}")
    return {"layers": payload["tension_by_layer"], "coil": payload["coil"], "machine_time_s": payload["machine_time_s"]}


def compare_with_full_wind(spec_path: Path, twin_seeds: tuple[int, ...] = (0,), fast_seeds: tuple[int, ...] = (0,),
                           fast: FastPath = FastPath()) -> dict[str, Any]:
    """Per layer: the full winds' raw and 50 ms std (one entry per twin seed) beside the fast
    path's (one per noise seed), and the placement of both (turns, defects by kind)."""
    from fogwind.coil.spec import load_spec
    from fogwind.production.design import design_of

    spec = load_spec(spec_path)
    design = design_of(spec)
    winds = []
    with tempfile.TemporaryDirectory(prefix="fogwind-validate-") as tmp:
        for s in twin_seeds:
            folder = Path(tmp) / f"seed{s}"
            folder.mkdir()
            winds.append(full_wind(spec_path, folder, s))
    seed = spec.placement.seed
    rows = [wind_coil(design, CoilDraw(0, 0, seed, seed, n, {}, 1.0, 0.0), fast) for n in fast_seeds]
    layers = []
    for pos, level in enumerate(rows[0]["layer_level"]):
        full = [next(r for r in w["layers"] if r["layer"] == level) for w in winds]
        entry = {"layer": level, "unit": full[0]["unit"],
                 "full_std_g": [r["std_g"] for r in full], "full_avg_std_g": [r["avg_std_g"] for r in full],
                 "fast_std_g": [r["layer_std_g"][pos] for r in rows],
                 "fast_avg_std_g": [r["layer_avg_std_g"][pos] for r in rows]}
        for key in ("std_g", "avg_std_g"):
            f, q = float(np.mean(entry[f"full_{key}"])), float(np.mean(entry[f"fast_{key}"]))
            entry[f"{key}_ratio"] = q / f
        layers.append(entry)
    coil = winds[0]["coil"]
    return {"spec": str(spec_path), "twin_seeds": list(twin_seeds), "fast_seeds": list(fast_seeds),
            "window_turns": fast.window_turns, "design": {"speed_dps": design.speed_dps,
                                                          "slow_speed_dps": design.slow_speed_dps,
                                                          "tension_g": design.tension_g},
            "full_wind_machine_time_s": winds[0]["machine_time_s"],
            "placement": {"full": {"turns": coil["turns"], "defects": coil["defects_total"],
                                   "defects_by_kind": coil["defects_by_kind"]},
                          "fast": {"turns": rows[0]["turns"], "defects": rows[0]["defects"],
                                   "defects_by_kind": {k.removeprefix("defects_"): v for k, v in rows[0].items()
                                                       if k.startswith("defects_")}}},
            "layers": layers}

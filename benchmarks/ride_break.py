"""Riding unit's fiber-break monitor at speed: the reading's dip, the bounds, break latency.

For each shaft speed: a unit riding in OFF (B on clamp 2, 3 g) and one riding in
RIDE_ACTIVE (A on clamp 1, 6 g ride tension) while the other pays out at 20 g (the
pulley-drag limit then allows 300 dps on the 12.8 mm hub). Spin, dwell 3 s, stop; prints
the riding unit's true tension, the lowest load-cell reading at full speed, the dip
(true - lowest), the residual bound ``B(w)`` and the collapse floor ``T_c(w)``
(:mod:`fogwind.machine.faults`), whether a fault tripped or the spin was refused; then a
fiber break on the riding unit at 4 ripple phases at ``--break-speed``: the detection
latencies [ms].

    .venv/bin/python benchmarks/ride_break.py [--speeds 60,150,200,250,300] [--break-speed 250] [--json]
"""

from __future__ import annotations

import argparse
import json

import numpy as np

SET_G = 20.0


def _twin(riding: str):
    from fogwind.machine import sequences
    from fogwind.machine.params import load_machine_params
    from fogwind.machine.twin import Twin

    tw = Twin(load_machine_params(), seed=0, tension_model="kernel")
    sequences.prepare(tw)
    if riding == "A":
        sequences.swap(tw, "A", 1, "B", 2)
        tw.set_tension("B", SET_G)
    else:
        tw.set_tension("A", SET_G)
    return tw


def spin_row(riding: str, speed: float) -> dict:
    from fogwind import units
    from fogwind.machine import faults as fl
    from fogwind.machine.refusals import FaultStop, Refusal

    tw = _twin(riding)
    u = tw.units[riding]
    p = tw.p
    row = {"unit": riding, "state": u.state.value, "speed_dps": speed,
           "true_g": units.n_to_gf(u.model.tension_N()),
           "bound_g": float(fl.ride_residual_bound_g(speed, p.ride_load_cell, p.faults)),
           "floor_g": fl.ride_break_floor_g(speed, p.ride_load_cell, p.faults, tw.dt * tw.decim),
           "reading_min_g": None, "dip_g": None, "outcome": "ok"}
    sig = []
    tw.signal_sink = sig.append
    try:
        tw.spin(speed)
        tw.dwell(3.0)
        tw.stop_shaft()
    except Refusal:
        row["outcome"] = "refused"
        return row
    except FaultStop as exc:
        row["outcome"] = f"fault {exc.report['kind']}"
    s = {k: np.concatenate([b[k] for b in sig]) for k in sig[0]} if sig else None
    if s is not None:
        steady = s["shaft_dps"] >= speed - 1e-9
        lc = s[f"load_cell_{riding}_g"][steady]
        row["reading_min_g"] = float(lc.min())
        row["dip_g"] = float(s[f"tension_{riding}_g"][steady].mean() - lc.min())
    return row


def break_latencies_ms(riding: str, speed: float) -> list[float]:
    from fogwind.machine.refusals import FaultStop

    period = 360.0 / (2 * speed)
    out = []
    for frac in (0.125, 0.375, 0.625, 0.875):
        tw = _twin(riding)
        tw.spin(speed)
        t_fault = tw.time_s + frac * period
        tw.inject_fault("fiber_break", at_s=t_fault, target=riding)
        try:
            tw.dwell(2.0)
        except FaultStop as exc:
            rep = exc.report
            out.append({"kind": rep["kind"], "latency_ms": 1e3 * (rep["detected_s"] - t_fault)})
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", default="60,150,200,250,300")
    ap.add_argument("--break-speed", type=float, default=250.0)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    speeds = [float(s) for s in a.speeds.split(",")]
    rows = [spin_row(u, w) for u in ("B", "A") for w in speeds]
    breaks = {u: break_latencies_ms(u, a.break_speed if u == "A" else min(a.break_speed, 250.0)) for u in ("A", "B")}
    if a.json:
        print(json.dumps({"spins": rows, "breaks": breaks, "break_speed_dps": a.break_speed}, indent=1))
        return
    print("unit state        dps  true_g  reading_min  dip    B(w)   T_c(w)  outcome")
    for r in rows:
        rm = "   -  " if r["reading_min_g"] is None else f"{r['reading_min_g']:6.2f}"
        dp = "  -  " if r["dip_g"] is None else f"{r['dip_g']:5.2f}"
        print(f"{r['unit']}    {r['state']:11s} {r['speed_dps']:5.0f}  {r['true_g']:6.2f}  {rm}       {dp}  "
              f"{r['bound_g']:5.2f}  {r['floor_g']:5.2f}   {r['outcome']}")
    for u, lat in breaks.items():
        w = a.break_speed if u == "A" else min(a.break_speed, 250.0)
        print(f"break on riding unit {u} at {w:g} dps, 4 ripple phases: "
              + ", ".join(f"{x['kind']} {x['latency_ms']:.0f} ms" for x in lat))


if __name__ == "__main__":
    main()

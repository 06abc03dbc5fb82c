"""Machine-layer speed: one simulated hour of winding on the twin, both units live.

Unit B pays out in ACTIVE (both loops on the compiled tension kernel), unit A rides on
clamp 1 in RIDE_ACTIVE (the kernel keeps running it, the load cell reads the rotating
guide wheel); 900 turns at 90 dps in layers of 90 turns with the x traverse. Peers
measured in the same run:

* ``kernel_only``: the tension kernel alone stepping the same two units for the same
  number of control periods in the same 100 ms blocks (the floor the machine adds to);
* ``twin_equilibrium``: the same hour on the twin with the equilibrium tension model.

Per unit (one more hour, not among the timed ones): the kernel's ns per control step
(``step_closed_loop`` alone, timed around each call the twin makes) for the riding unit
(brake on, loops off) and the paying unit (both loops on), and the whole
``KernelTension.advance`` per step (noise, buffers, the Python around the kernel).

Target (issue 4): the hour in under 15 s. Prints medians over ``--repeat`` runs.

    .venv/bin/python benchmarks/machine_speed.py [--repeat 3] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import time

import numpy as np

HOUR_TURNS = 900          # 1 h at 90 dps
LAYER_TURNS = 90


def _ready_twin(model: str):
    from fogwind.machine import sequences
    from fogwind.machine.params import load_machine_params
    from fogwind.machine.twin import Twin

    tw = Twin(load_machine_params(), tension_model=model)
    sequences.prepare(tw, "A")
    sequences.swap(tw, "A", 1, "B", 2)    # B pays out, A rides in RIDE_ACTIVE
    return tw


def wind_hour(model: str) -> dict:
    tw = _ready_twin(model)
    t_sim0 = tw.time_s
    w0 = time.perf_counter()
    for k in range(HOUR_TURNS // LAYER_TURNS):
        tw.wind(LAYER_TURNS, 90.0, pitch_mm=0.2 if k % 2 == 0 else -0.2)
    wall = time.perf_counter() - w0
    lo = min(r["min_g"] for r in tw.tension_record if r["action"].startswith("wind"))
    hi = max(r["max_g"] for r in tw.tension_record if r["action"].startswith("wind"))
    return {"wall_s": wall, "simulated_s": tw.time_s - t_sim0, "steps": tw.step, "tension_min_g": lo, "tension_max_g": hi}


def per_unit_ns() -> dict:
    """ns per control step of the riding and the paying unit in the twin's own calls."""
    from fogwind.machine.tension_link import KernelTension
    from fogwind.tension import kernel as K

    acc = {"riding": [0.0, 0], "paying": [0.0, 0], "riding_advance": [0.0, 0], "paying_advance": [0.0, 0]}
    step, advance = K.step_closed_loop, KernelTension.advance

    def timed_step(x, p, c, flags, f_p, *rest):
        t0 = time.perf_counter()
        res = step(x, p, c, flags, f_p, *rest)
        a = acc["riding" if flags[K.F_BRAKE] >= 0.5 else "paying"]
        a[0] += time.perf_counter() - t0
        a[1] += f_p.shape[0]
        return res

    def timed_advance(self, settings, fiber_speed, decimation=2):
        t0 = time.perf_counter()
        res = advance(self, settings, fiber_speed, decimation)
        a = acc["riding_advance" if settings.brake else "paying_advance"]
        a[0] += time.perf_counter() - t0
        a[1] += len(fiber_speed)
        return res

    K.step_closed_loop, KernelTension.advance = timed_step, timed_advance
    try:
        wind_hour("kernel")
    finally:
        K.step_closed_loop, KernelTension.advance = step, advance
    return {f"{k}_ns_per_step": 1e9 * t / max(n, 1) for k, (t, n) in acc.items()} | {
        "riding_steps": acc["riding"][1], "paying_steps": acc["paying"][1]}


def kernel_only(n_steps: int) -> float:
    from fogwind import units
    from fogwind.tension import kernel as K
    from fogwind.tension.unit_model import load_unit_model

    model = load_unit_model()
    plant, cfg = model.plant, model.controller
    p = plant.to_array()
    c = K.controller_array(cfg, plant, decimation=2)
    T = units.gf_to_n(6.0)
    xs = [K.initial_state(plant, T, gain1=cfg.gain1) for _ in range(2)]
    flags = [K.settings_array(tension_set_N=T), K.settings_array(loop1=False, loop2=False, brake=True, dancer_bias_N=2 * T)]
    fp = [np.full(100, 0.0128 * np.radians(90.0)), np.zeros(100)]
    rng = np.random.default_rng(0)
    out = K.output_buffer(100, 2)
    w0 = time.perf_counter()
    for _ in range(n_steps // 100):
        for x, f, v in zip(xs, flags, fp):
            K.step_closed_loop(x, p, c, f, v, np.zeros(100), rng.normal(0.0, 7e-4, 100), out)
    return time.perf_counter() - w0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = ap.parse_args(argv)
    wind_hour("kernel")          # warm-up: numba compile / cache load
    runs = [wind_hour("kernel") for _ in range(args.repeat)]
    eq = [wind_hour("equilibrium") for _ in range(args.repeat)]
    steps = runs[0]["steps"]
    kern = [kernel_only(3_600_000) for _ in range(args.repeat)]
    units_ns = per_unit_ns()
    res = {
        "simulated_hour_wall_s": statistics.median(r["wall_s"] for r in runs),
        "simulated_s": runs[0]["simulated_s"],
        "target_s": 15.0,
        "tension_min_g": min(r["tension_min_g"] for r in runs),
        "tension_max_g": max(r["tension_max_g"] for r in runs),
        "peers": {
            "kernel_only_2_units_1h_wall_s": statistics.median(kern),
            "twin_equilibrium_1h_wall_s": statistics.median(r["wall_s"] for r in eq),
        },
        "per_unit": units_ns,
        "repeat": args.repeat,
        "total_steps_of_the_twin": steps,
        "load_average_1min": os.getloadavg()[0],
        "cpus": os.cpu_count(),
    }
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"one simulated hour ({res['simulated_s']:.0f} s of winding, A riding, B active) on the twin: "
              f"{res['simulated_hour_wall_s']:.2f} s wall (median of {args.repeat}; target < 15 s)")
        print(f"  tension during winding: {res['tension_min_g']:.2f} .. {res['tension_max_g']:.2f} g")
        print(f"  peer: tension kernel alone, 2 units x 1 h: {res['peers']['kernel_only_2_units_1h_wall_s']:.2f} s")
        print(f"  peer: twin with the equilibrium model: {res['peers']['twin_equilibrium_1h_wall_s']:.2f} s")
        u = res["per_unit"]
        print(f"  per control step in the twin's calls: riding unit (braked) {u['riding_ns_per_step']:.0f} ns "
              f"in the kernel ({u['riding_advance_ns_per_step']:.0f} ns with KernelTension.advance), "
              f"paying unit {u['paying_ns_per_step']:.0f} ns ({u['paying_advance_ns_per_step']:.0f} ns)")
        print(f"  load average {res['load_average_1min']:.1f} on {res['cpus']} CPUs (other work slows every wall figure)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

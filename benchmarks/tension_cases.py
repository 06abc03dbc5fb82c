"""Kernel time per control step for each shipped chapter-4 scenario.

Prints, per case, the median and minimum time of one 1 kHz closed-loop step of
``fogwind.tension.kernel.step_closed_loop`` over repeated 10 s runs (plant, both loops,
feedforward, noise, quantization, 500 Hz record) and the real-time factor of the median.
No peers here: the python-control and scipy peers are measured by
``benchmarks/tension_speed.py``. ``--json`` prints
``{"cases": [{"name", "median_ns_per_step", "min_ns_per_step", "realtime_factor"}], "repeats"}``.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np


def measure(name: str, repeats: int) -> dict:
    from fogwind.tension import kernel as K
    from fogwind.tension.simulate import feedforward_signal, load_scenario

    sc = load_scenario(name)
    plant = sc.effective_plant()
    dt = sc.controller.dt
    n = sc.n_steps
    c = K.controller_array(sc.controller, plant, daq_lsb_N=sc.sensors.daq_lsb_N(), daq_range_N=sc.sensors.daq_range_N(),
                           encoder_lsb_m=sc.sensors.encoder_lsb_m(plant.arm_length), decimation=sc.decimation)
    f_p = sc.profile.fiber_speed(n, dt)
    ff = feedforward_signal(sc, f_p)
    noise = sc.noise.samples(n, dt)
    flags = K.settings_array(tension_set_N=sc.tension, feedforward=sc.feedforward)
    p = plant.to_array()
    times = []
    for _ in range(repeats + 1):  # the first run loads or compiles the kernel
        x = K.initial_state(plant, sc.tension, gain1=sc.controller.gain1)
        out = K.output_buffer(n, sc.decimation)
        t0 = time.perf_counter()
        K.step_closed_loop(x, p, c, flags, f_p, ff, noise, out)
        times.append(time.perf_counter() - t0)
    per_step = np.array(times[1:]) / n
    return {"name": name, "median_ns_per_step": float(np.median(per_step) * 1e9),
            "min_ns_per_step": float(per_step.min() * 1e9),
            "realtime_factor": float(dt / np.median(per_step))}


def main() -> None:
    from fogwind.tension.reproduce import THESIS_CASES

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    cases = [measure(name, args.repeats) for name in THESIS_CASES]
    if args.json:
        print(json.dumps({"cases": cases, "repeats": args.repeats}, indent=2))
        return
    print(f"{'case':<26}{'median ns/step':>16}{'min ns/step':>13}{'x real time':>13}")
    for r in cases:
        print(f"{r['name']:<26}{r['median_ns_per_step']:>16.1f}{r['min_ns_per_step']:>13.1f}{r['realtime_factor']:>13.0f}")


if __name__ == "__main__":
    main()

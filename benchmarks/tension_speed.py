"""Speed of the tension twin: compiled kernel vs python-control and scipy, batch, memory.

All figures come from this one run on this machine:

* kernel: the full closed loop of the shipped ``slowzone_friction_noise`` scenario (1 kHz
  control, coulomb friction, load-cell noise, 16-bit DAQ and encoder quantization, slow
  zone) over a 1-hour horizon; median wall and CPU time of 7 repeats after a warm-up run,
  inputs precomputed.
* braked: the same plant and controller array run as a riding unit runs them (brake
  on, loops off, dancer bias, no fiber drawn), engaged while paying out, and settled on
  balanced segments: ns per step next to the paying loop's.
* peers: the SAME loop (the kernel's own controller evaluated at every sample by
  ``reference.kernel_controller``, commands held between samples) integrated by scipy
  ``solve_ivp`` and by python-control ``input_output_response``, one call per sample
  period, on a short window in motion (they are slow); their real-time factor is the
  window length over the wall time (i.e. scaled to any horizon), said so in the output.
* batch: 10,000 ten-second scenarios (100 x 100 grid of loop gains) in a fresh process,
  wall time from process start (imports and numba compilation included) with an empty
  numba cache (cold) and again with the cache filled (warm).
* memory: a simulated 4-hour wind of the same slow-zone scenario (friction and noise on) in a fresh
  process, streamed in blocks: per block the inputs are generated, the kernel runs, the
  tension is folded into running metrics and kept only as 50 ms averages; peak RSS and
  peak traced allocations are reported.

Usage: ``python benchmarks/tension_speed.py [--json] [--quick]``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

import numpy as np

SCENARIO = "slowzone_friction_noise"
TARGET_RTF = 20_000.0
TARGET_PEER_RATIO = 100.0
TARGET_BATCH_S = 20.0


def _median_wall(fn, repeats: int, clock=time.perf_counter) -> tuple[float, list[float]]:
    walls = []
    for _ in range(repeats):
        t0 = clock()
        fn()
        walls.append(clock() - t0)
    return float(np.median(walls)), walls


BRAKED_CASES = {
    "moving": "brake engaged while paying out 20 mm/s",
    "settled": "at rest on balanced segments with a last 1e-20 kg m^2/s of pulley momentum "
               "(where the twin's riding unit sits after RIDE_PREP)",
}


def measure_kernel(horizon_s: float, repeats: int, braked: str | None = None) -> dict:
    """The scenario's closed loop; ``braked`` (a :data:`BRAKED_CASES` key): the same plant
    and controller array as a riding unit runs them (brake on, loops off, the dancer at
    twice the 6 g tension, no fiber drawn), from the state the key names."""
    from fogwind import units
    from fogwind.tension import kernel as kn
    from fogwind.tension.simulate import kernel_inputs
    from fogwind.tension.simulate import load_scenario

    sc = load_scenario(SCENARIO).model_copy(update={"duration": horizon_s})
    t0 = time.perf_counter()
    k = kernel_inputs(sc)
    inputs_s = time.perf_counter() - t0
    n = len(k.f_p)
    flags, x0, f_p = k.flags, k.x0, k.f_p
    if braked:
        tension = units.gf_to_n(6.0)
        flags = kn.settings_array(loop1=False, loop2=False, brake=True, dancer_bias_N=2.0 * tension)
        x0 = kn.initial_state(sc.effective_plant(), tension, 0.02 if braked == "moving" else 0.0)
        if braked == "settled":
            x0[kn.K_PRD] = 1e-20
        f_p = np.zeros(n)
    out = kn.output_buffer(n, int(k.c[kn.C_DECIM]))
    kn.step_closed_loop(x0.copy(), k.p, k.c, flags, f_p[:10], k.ff[:10], k.noise[:10], out)  # compile

    def run():
        rows, div = kn.step_closed_loop(x0.copy(), k.p, k.c, flags, f_p, k.ff, k.noise, out)
        if div >= 0:
            raise RuntimeError(f"{SCENARIO} diverged in the benchmark")

    run()  # warm-up: first touch of the record buffer's pages
    wall, walls = _median_wall(run, repeats)
    cpu, cpus = _median_wall(run, repeats, clock=time.process_time)
    return {
        "scenario": SCENARIO + (f" braked (riding unit), {BRAKED_CASES[braked]}" if braked else ""),
        "horizon_s": horizon_s,
        "control_rate_hz": 1.0 / float(k.c[kn.C_DT]),
        "friction_N": float(k.p[10]), "noise": bool(np.any(k.noise)), "repeats": repeats,
        "median_wall_s": wall, "walls_s": walls, "ns_per_step": wall / n * 1e9,
        "realtime_factor": horizon_s / wall, "input_generation_s": inputs_s,
        "median_cpu_s": cpu, "cpus_s": cpus, "cpu_realtime_factor": horizon_s / cpu, "cpu_ns_per_step": cpu / n * 1e9,
        "note": "kernel only, inputs (profile, noise) precomputed; one core. realtime_factor from wall "
                "time; cpu_realtime_factor from this process's CPU time (excludes time the OS gave to "
                "other processes on a shared machine)",
    }


def measure_peers(t_start: float, window_s: float, repeats: int, which: tuple[str, ...]) -> dict:
    """Peers on ``[t_start, t_start + window_s]`` of the same scenario, from the kernel's state."""
    from fogwind import units
    from fogwind.tension import kernel as kn
    from fogwind.tension import reference
    from fogwind.tension.simulate import kernel_inputs
    from fogwind.tension.plant import N_STATES
    from fogwind.tension.simulate import load_scenario

    sc = load_scenario(SCENARIO).model_copy(update={"duration": t_start + window_s})
    k = kernel_inputs(sc)
    plant = sc.effective_plant()
    dt = float(k.c[kn.C_DT])
    k0, m = int(round(t_start / dt)), int(round(window_s / dt))
    c1 = k.c.copy()
    c1[kn.C_DECIM] = 1
    x = k.x0.copy()
    kn.step_closed_loop(x, k.p, c1, k.flags, k.f_p[:k0], k.ff[:k0], k.noise[:k0], kn.output_buffer(k0, 1))
    xs = x.copy()  # kernel state (plant + controller memory) at t_start
    out = kn.output_buffer(m, 1)
    kn.step_closed_loop(x, k.p, c1, k.flags, k.f_p[k0:], k.ff[k0:], k.noise[k0:], out)
    kernel_t = units.n_to_gf(out[:m, kn.O_TTRUE])
    sl = slice(k0, k0 + m)
    settings = {
        "scipy": (reference.simulate_scipy, {"method": "RK45", "rtol": 1e-6, "atol": reference.DEFAULT_ATOL * 1e3}),
        "python-control": (reference.simulate_control, {"method": "RK45", "rtol": 1e-6, "atol": 1e-9}),
    }
    result = {}
    for name in which:
        simulate, kw = settings[name]

        def run():
            law = reference.kernel_controller(k.p, c1, k.flags, xs, k.f_p[sl], k.ff[sl], k.noise[sl])
            return simulate(plant, xs[:N_STATES], window_s, dt, law, k.f_p[sl], **kw)

        run()  # warm-up (numba dispatch, imports)
        walls = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            ref = run()
            walls.append(time.perf_counter() - t0)
        wall = float(np.median(walls))
        diff = np.abs(units.n_to_gf(ref.tension(plant))[:m] - kernel_t)
        result[name] = {
            "realtime_factor": window_s / wall, "window_s": [t_start, t_start + window_s],
            "median_wall_s": wall, "repeats": repeats, "solver": kw["method"], "rtol": kw["rtol"],
            "scaled": True,
            "note": (f"measured on the {window_s:g} s window {t_start:g}-{t_start + window_s:g} s of "
                     f"{SCENARIO} (in motion, slow zone) and scaled: realtime_factor = window / wall"),
            "max_tension_diff_vs_kernel_g": float(diff.max()),
            "tension_std_window_g": float(units.n_to_gf(ref.tension(plant)).std()),
        }
    result["_kernel_window_std_g"] = float(kernel_t.std())
    return result


# --- child processes ------------------------------------------------------------------------------


def child_batch(n_side: int) -> None:
    """Child: the batch grid; prints its own timings as JSON."""
    t_start = time.perf_counter()
    from fogwind.tension.batch import run_grid
    from fogwind.tension.simulate import load_scenario

    sc = load_scenario(SCENARIO)
    axes = {"controller.loop1.kp": list(np.linspace(0.3, 1.2, n_side)),
            "controller.loop2.kp": list(np.linspace(0.5, 8.0, n_side))}
    res = run_grid(sc, axes)
    import resource

    cpu = sum(r.ru_utime + r.ru_stime for r in (resource.getrusage(resource.RUSAGE_SELF),
                                                  resource.getrusage(resource.RUSAGE_CHILDREN)))
    print(json.dumps({"n_scenarios": res.n_scenarios, "duration_s": res.duration_s, "batch_wall_s": res.wall_s,
                      "in_process_s": time.perf_counter() - t_start, "n_diverged": res.n_diverged,
                      "cpu_s": cpu}))


def child_longrun(hours: float, block_s: float) -> None:
    """Child: a streamed long wind; prints wall, metrics and memory as JSON."""
    import tracemalloc

    import psutil

    from fogwind import units
    from fogwind.tension import kernel as kn
    from fogwind.tension.batch import N_METRICS, fold_rows, new_accumulator
    from fogwind.tension.simulate import kernel_inputs
    from fogwind.tension.simulate import load_scenario

    from fogwind.tension.control import fiber_acceleration_from_profile

    sc = load_scenario(SCENARIO).model_copy(update={"duration": block_s})
    assert sc.controller.feedforward.source == "profile"
    first = kernel_inputs(sc)  # plant, controller, settings and initial state
    dt = float(first.c[kn.C_DT])
    nb = int(round(block_s / dt))
    decim = int(first.c[kn.C_DECIM])
    out = kn.output_buffer(nb, decim)
    kn.step_closed_loop(first.x0.copy(), first.p, first.c, first.flags, first.f_p[:10], first.ff[:10],
                        first.noise[:10], out)  # compile before measuring
    avg_rows = int(round(0.05 / (decim * dt)))  # 50 ms averages, as the thesis's DAQ
    n_blocks = int(round(hours * 3600.0 / block_s))
    rss_before = psutil.Process().memory_info().rss
    tracemalloc.start()
    t0 = time.perf_counter()
    x = first.x0.copy()
    acc = new_accumulator()
    averages = np.empty(n_blocks * (nb // (decim * avg_rows)) + 1)
    n_avg = 0
    gen_s = 0.0
    state = (0.0, 0.0)  # the slow-zone profile, resumed block by block from its own sample
    for b in range(n_blocks):
        g0 = time.perf_counter()
        theta, omega = sc.profile.angular_speed(nb + 1, dt, start_step=b * nb, start=state)
        state = (theta[nb], omega[nb])
        speed = omega * sc.profile.winding_radius_m
        f_p = speed[:nb]
        ff = fiber_acceleration_from_profile(speed, dt)[:nb]  # the last one looks into the next block
        noise = first.noise if b == 0 else sc.noise.model_copy(update={"seed": sc.noise.seed + b}).samples(nb, dt)
        gen_s += time.perf_counter() - g0
        rows, div = kn.step_closed_loop(x, first.p, first.c, first.flags, f_p, ff, noise, out)
        if div >= 0:
            raise RuntimeError(f"diverged in block {b}")
        fold_rows(out, rows, first.tension_N, first.band_N, first.motion_start_s, acc)
        k = rows // avg_rows
        averages[n_avg:n_avg + k] = out[:k * avg_rows, kn.O_TTRUE].reshape(k, avg_rows).mean(axis=1)
        n_avg += k
    wall = time.perf_counter() - t0
    _, traced_peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    mean_d = acc[1] / acc[0]
    simulated = n_blocks * block_s
    print(json.dumps({
        "simulated_s": simulated, "block_s": block_s, "wall_s": wall, "realtime_factor": simulated / wall,
        "input_generation_s": gen_s, "steps": int(acc[0]) * decim,
        "tension_mean_g": float(units.n_to_gf(first.tension_N + mean_d)),
        "tension_std_g": float(units.n_to_gf(np.sqrt(acc[2] / acc[0] - mean_d**2))),
        "averages_50ms": n_avg, "averaged_std_g": float(units.n_to_gf(averages[:n_avg]).std()),
        "peak_traced_MB": traced_peak / 1e6,
        "rss_before_run_MB": rss_before / 1e6,
        "peak_rss_MB": _peak_rss_bytes() / 1e6,
        "full_record_would_be_MB": simulated / (decim * dt) * kn.N_OUT * 8 / 1e6,
        "fiber_wound_m": float(x[kn.K_LWOUND]), "metrics_kept": N_METRICS,
    }))


def _peak_rss_bytes() -> float:
    """This process's peak resident set (``VmHWM``; ``ru_maxrss`` would carry the parent's
    peak over the fork + exec that started this child)."""
    import resource

    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return float(line.split()[1]) * 1024.0
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024.0


def _child(args: list[str], env_extra: dict | None = None) -> tuple[dict, float]:
    env = dict(os.environ, **(env_extra or {}))
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, __file__, *args], capture_output=True, text=True, env=env, check=False)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"benchmark child {args} failed:\n{proc.stderr}")
    return json.loads(proc.stdout.strip().splitlines()[-1]), wall


def measure_batch(n_side: int) -> dict:
    with tempfile.TemporaryDirectory(prefix="fogwind-numba-") as cache:
        cold, cold_wall = _child(["--child-batch", str(n_side)], {"NUMBA_CACHE_DIR": cache})
        warm, warm_wall = _child(["--child-batch", str(n_side)], {"NUMBA_CACHE_DIR": cache})
    return {
        "scenario": SCENARIO, "n_scenarios": cold["n_scenarios"], "duration_s": cold["duration_s"],
        "grid": f"{n_side} x {n_side}: controller.loop1.kp 0.3..1.2 x controller.loop2.kp 0.5..8",
        "wall_s_cold": cold_wall, "wall_s_warm": warm_wall,
        "batch_call_s_cold": cold["batch_wall_s"], "batch_call_s_warm": warm["batch_wall_s"],
        "n_diverged": cold["n_diverged"], "cpu_s_cold": cold["cpu_s"], "cpu_s_warm": warm["cpu_s"],
        "note": "wall from process start to exit (imports, scenario/grid build, numba compile); "
                "cold = empty numba cache, warm = cache filled by the cold run; cpu_s = CPU seconds of "
                "the process and its worker processes (compile + run), for comparison on a loaded machine",
    }


def measure_memory(hours: float, block_s: float) -> dict:
    res, wall = _child(["--child-longrun", str(hours), str(block_s)])
    res["process_wall_s"] = wall
    res["scenario"] = (f"{SCENARIO} (slow zone every revolution, friction, noise), streamed: the profile "
                       "resumed block by block (bitwise equal to one long profile), noise reseeded per block")
    return res


def plot_report(report: dict, path: str) -> None:
    """Real-time factors on a log scale: kernel (wall and CPU time), peers, target."""
    from fogwind.cli_support import use_agg

    use_agg()
    import matplotlib.pyplot as plt

    names = ["fogwind kernel\n(wall)", "fogwind kernel\n(CPU time)"] + list(report["peers"])
    values = [report["realtime_factor"], report["kernel"]["cpu_realtime_factor"]] + [
        v["realtime_factor"] for v in report["peers"].values()]
    fig, ax = plt.subplots(figsize=(6.5, 4))
    ax.bar(names, values, color=["tab:blue", "tab:cyan"] + ["tab:gray"] * len(report["peers"]))
    ax.axhline(TARGET_RTF, color="tab:red", ls="--", lw=1, label=f"target {TARGET_RTF:,.0f}x")
    ax.set_yscale("log")
    ax.set_ylabel("real-time factor (simulated s per wall s)")
    ax.set_title(f"{SCENARIO}: same closed loop, 1 kHz; load avg "
                 f"{report['machine']['load_average_1min_at_start']:.1f}")
    for i, v in enumerate(values):
        ax.text(i, v, f"{v:,.0f}x" if v >= 100 else f"{v:.3g}x", ha="center", va="bottom", fontsize=8)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def machine() -> dict:
    import numba

    return {"cpu": platform.processor() or platform.machine(), "logical_cpus": os.cpu_count(),
            "python": platform.python_version(), "numba": numba.__version__,
            "load_average_1min": os.getloadavg()[0],
            "note": "the machine is shared: load_average_* > 0 means other processes competed for the CPUs"}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    ap.add_argument("--quick", action="store_true", help="small sizes (smoke test, not the figures)")
    ap.add_argument("--plot", metavar="PNG", help="also write a bar chart of the real-time factors")
    ap.add_argument("--child-batch", type=int, help=argparse.SUPPRESS)
    ap.add_argument("--child-longrun", nargs=2, type=float, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child_batch:
        child_batch(a.child_batch)
        return 0
    if a.child_longrun:
        child_longrun(*a.child_longrun)
        return 0

    quick = a.quick
    load_start = os.getloadavg()[0]
    kernel = measure_kernel(20.0 if quick else 3600.0, 3 if quick else 7)
    braked = {case: measure_kernel(20.0 if quick else 3600.0, 3 if quick else 7, braked=case) for case in BRAKED_CASES}
    peers = measure_peers(3.0, 0.2 if quick else 1.0, 1 if quick else 3, ("scipy", "python-control"))
    kernel_window_std = peers.pop("_kernel_window_std_g")
    batch = measure_batch(10 if quick else 100)
    memory = measure_memory(0.05 if quick else 4.0, 60.0)
    rtf = kernel["realtime_factor"]
    report = {
        "realtime_factor": rtf,
        "kernel": kernel,
        "kernel_braked": braked,
        "peers": peers,
        "speedup_vs_peers": {name: rtf / v["realtime_factor"] for name, v in peers.items()},
        "kernel_window_std_g": kernel_window_std,
        "batch": batch,
        "memory": memory,
        "targets": {
            "realtime_factor": TARGET_RTF, "met_realtime_factor": rtf >= TARGET_RTF,
            "speedup_vs_peers": TARGET_PEER_RATIO,
            "met_speedup": all(rtf / v["realtime_factor"] >= TARGET_PEER_RATIO for v in peers.values()),
            "batch_wall_s": TARGET_BATCH_S, "met_batch": batch["wall_s_cold"] < TARGET_BATCH_S,
        },
        "quick": quick,
        "machine": dict(machine(), load_average_1min_at_start=load_start),
    }
    if a.plot:
        plot_report(report, a.plot)
    if a.json:
        print(json.dumps(report, indent=2))
        return 0
    k, mem = kernel, memory
    print(f"kernel  {k['scenario']}: {k['horizon_s']:g} s simulated, median {k['median_wall_s'] * 1e3:.1f} ms "
          f"of {k['repeats']} -> {rtf:,.0f}x real time ({k['ns_per_step']:.0f} ns/step; "
          f"{k['cpu_realtime_factor']:,.0f}x on CPU time), target {TARGET_RTF:,.0f}x")
    for case, b in braked.items():
        print(f"braked  as a riding unit runs it (brake on, loops off; {BRAKED_CASES[case]}): "
              f"{b['ns_per_step']:.0f} ns/step ({b['cpu_ns_per_step']:.0f} on CPU time) next to "
              f"{k['ns_per_step']:.0f} ns/step ({k['cpu_ns_per_step']:.0f}) paying out")
    for name, v in peers.items():
        print(f"peer    {name}: {v['realtime_factor']:.3g}x real time ({v['note']}); "
              f"kernel is {rtf / v['realtime_factor']:,.0f}x faster; max |dT| vs kernel {v['max_tension_diff_vs_kernel_g']:.3g} g")
    print(f"batch   {batch['n_scenarios']} x {batch['duration_s']:g} s: {batch['wall_s_cold']:.1f} s cold "
          f"(compile included), {batch['wall_s_warm']:.1f} s warm; CPU {batch['cpu_s_cold']:.1f} s / "
          f"{batch['cpu_s_warm']:.1f} s over all processes; target < {TARGET_BATCH_S:g} s wall")
    print(f"load    1-min load average {load_start:.2f} at start, {report['machine']['load_average_1min']:.2f} "
          f"at end on {os.cpu_count()} CPUs (shared machine: figures are lower bounds when load > 0)")
    print(f"memory  {mem['simulated_s'] / 3600:g} h wind streamed in {mem['block_s']:g} s blocks: {mem['wall_s']:.2f} s "
          f"({mem['realtime_factor']:,.0f}x incl. input generation), peak RSS {mem['peak_rss_MB']:.0f} MB, "
          f"peak traced {mem['peak_traced_MB']:.1f} MB (full record would be {mem['full_record_would_be_MB']:,.0f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

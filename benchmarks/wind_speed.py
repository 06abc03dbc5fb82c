"""Wind the example 1 km quadrupole on the twin, run folder included; print wall and CPU time.

Figures (medians over --repeat runs, wall seconds with the CPU seconds beside them):

- ``command``: the whole ``fogwind wind examples/strategic_quadrupole.wind --out DIR``
  as a user runs it (a fresh process: start-up, static check, dry run, the wind with
  its run folder, summary with placement model and cross-section) - the figure the
  target (issue 5: under 60 s, logging included) is about;
- its parts, in this process on the same program: the wind with its run folder, the
  same wind without one, the dry run (twin on the equilibrium tension model), the
  static check, and the summary (tension statistics, placement, cross-section).

- the floors of the same run: ``kernel_floor``, the compiled tension kernel alone for the
  wind's control periods (one unit winding at 90 dps: the least any wind can cost), and
  ``physics_floor``, that plus the machine's disturbance streams and the theta axis for
  the same periods (what the twin must compute; the rest is bookkeeping, monitors,
  logging).

The load average and CPU count are printed with them: the 2-core machine is shared,
and other work slows every wall figure (the CPU figures less so).

    python benchmarks/wind_speed.py [--repeat N] [--json]
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PROGRAM = ROOT / "examples" / "strategic_quadrupole.wind"


def _timed(fn):
    """(result, wall s, cpu s) of ``fn()`` in this process."""
    w0, c0 = time.perf_counter(), time.process_time()
    out = fn()
    return out, time.perf_counter() - w0, time.process_time() - c0


def _command(out: Path) -> tuple[float, float, dict]:
    """Wall and CPU seconds (of the child) of the whole ``fogwind wind`` command; its --json."""
    import json

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    w0 = time.perf_counter()
    res = subprocess.run([sys.executable, "-m", "fogwind", "wind", str(PROGRAM), "--out", str(out), "--json"],
                         capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - w0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if res.returncode != 0:
        raise SystemExit(f"fogwind wind failed ({res.returncode}): {res.stderr.strip()[-500:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, json.loads(res.stdout)


def _floors(machine_s: float) -> tuple[float, float]:
    """Wall seconds of (kernel alone, kernel + disturbance streams + theta axis) for the
    control periods of ``machine_s`` of machine time, one unit winding at 90 dps."""
    import numpy as np

    from fogwind import units
    from fogwind.tension import kernel as K
    from fogwind.tension.machine_disturbances import LoadCellDisturbance, ThetaAxisMotion
    from fogwind.tension.unit_model import load_unit_model

    model = load_unit_model()
    plant, cfg = model.plant, model.controller
    dt = cfg.dt
    n = int(machine_s / dt)
    block = 1000
    w = np.full(block, units.dps_to_rads(90.0))
    f_p = w * 0.05
    c = K.controller_array(cfg, plant, tension_limit_N=2.0, decimation=2)
    flags = K.settings_array(tension_set_N=units.gf_to_n(6.0))
    p = plant.to_array()
    out = K.output_buffer(block, 2)
    zero = np.zeros(block)

    def run(with_streams: bool) -> float:
        x = K.initial_state(plant, units.gf_to_n(6.0), f_p[0], gain1=cfg.gain1)
        stream = LoadCellDisturbance(model.disturbances, dt)
        axis = ThetaAxisMotion(model.disturbances.theta_axis, dt, 0.0, w[0], mode=model.disturbances.shaft_mode)
        theta = np.cumsum(w) * dt
        t0 = time.perf_counter()
        for k in range(0, n, block):
            noise, fiber = zero, f_p
            if with_streams:   # the axis with its shaft mode moves the fiber's end
                _, om, _, mode_rate = axis.advance(theta + k * dt * w[0], w)
                noise = stream.samples(om, theta, jogging=True)
                fiber = (om + mode_rate) * 0.05
            K.step_closed_loop(x, p, c, flags, fiber, zero, noise, out)
        return time.perf_counter() - t0

    return run(False), run(True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()

    from fogwind.cli_support import to_json_text
    from fogwind.program.backends import open_backend
    from fogwind.program.checker import check_program
    from fogwind.program.wound_coil import spec_from_program, spec_record
    from fogwind.program.interpreter import Interpreter
    from fogwind.program.run import Session, execute
    from fogwind.program.summary import write_summary
    from fogwind.runlog import RunReader

    os.chdir(ROOT)  # the program's '# coil spec:' line is relative to the checkout
    names = ("command", "wind_with_run_folder", "wind_no_run_folder", "dry_run", "static_check", "summary")
    wall: dict[str, list[float]] = {k: [] for k in names}
    cpu: dict[str, list[float]] = {k: [] for k in names}
    machine_s = rows = 0.0
    defects = None
    for _ in range(args.repeat):
        with tempfile.TemporaryDirectory() as tmp:
            w, c, report = _command(Path(tmp) / "cmd")
            wall["command"].append(w)
            cpu["command"].append(c)
            defects = report["coil"]["defects_total"]
        checked, w, c = _timed(lambda: check_program(PROGRAM))
        wall["static_check"].append(w)
        cpu["static_check"].append(c)
        assert checked.ok
        spec = spec_record(spec_from_program(checked.files[checked.path].lines, PROGRAM))
        dry, w, c = _timed(lambda: Interpreter(checked, open_backend("twin", dry_run=True),
                                               continue_on_refusal=True).run())
        wall["dry_run"].append(w)
        cpu["dry_run"].append(c)
        assert dry.outcome == "completed", dry.diagnostics[:1]
        (bare, _), w, c = _timed(lambda: execute(checked, Session("twin")))
        wall["wind_no_run_folder"].append(w)
        cpu["wind_no_run_folder"].append(c)
        assert bare.outcome == "completed", bare.diagnostics[:1]
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp) / "run"
            (result, machine), w, c = _timed(lambda: execute(checked, Session("twin", out=folder, spec=spec)))
            wall["wind_with_run_folder"].append(w)
            cpu["wind_with_run_folder"].append(c)
            assert result.outcome == "completed", result.diagnostics[:1]
            _, w, c = _timed(lambda: write_summary(folder))
            wall["summary"].append(w)
            cpu["summary"].append(c)
            rows = len(RunReader(folder).read_signals(["t_s"])["t_s"])
        machine_s = machine.now()
    kernel_floor, physics_floor = _floors(machine_s)
    out = {f"{k}_s": statistics.median(v) for k, v in wall.items()}
    out.update(kernel_floor_s=kernel_floor, physics_floor_s=physics_floor)
    out.update({f"{k}_cpu_s": statistics.median(v) for k, v in cpu.items()})
    out.update(machine_time_s=machine_s, signal_rows=int(rows), commands=len(checked.steps),
               layers=sum(1 for s in checked.steps if s.name == "layer"), defects=defects, repeat=args.repeat,
               target_s=60.0, speedup_vs_machine=machine_s / out["command_s"],
               load_average_1min=os.getloadavg()[0], cpus=os.cpu_count())
    if args.json:
        print(to_json_text(out))
        return 0
    print(f"1 km quadrupole: {out['layers']} layers, {out['commands']} commands, "
          f"{machine_s / 3600:.2f} h of machine time, {rows} signal rows, {defects} placement defects")
    print(f"  fogwind wind (whole command: check, dry run, wind, run folder, summary): {out['command_s']:.1f} s "
          f"(CPU {out['command_cpu_s']:.1f} s; target < 60 s), {out['speedup_vs_machine']:.0f}x real time")
    print(f"  parts: wind + run folder {out['wind_with_run_folder_s']:.1f} s (CPU {out['wind_with_run_folder_cpu_s']:.1f}), "
          f"without run folder {out['wind_no_run_folder_s']:.1f} s (CPU {out['wind_no_run_folder_cpu_s']:.1f}), "
          f"dry run {out['dry_run_s']:.1f} s, summary {out['summary_s']:.1f} s, "
          f"static check {out['static_check_s'] * 1e3:.0f} ms (medians of {args.repeat})")
    print(f"  floors of the same machine time: kernel alone {out['kernel_floor_s']:.1f} s, kernel + disturbance "
          f"streams + theta axis {out['physics_floor_s']:.1f} s")
    print(f"  load average {out['load_average_1min']:.1f} on {out['cpus']} CPUs (other work slows every wall figure)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

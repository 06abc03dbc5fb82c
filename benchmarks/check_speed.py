"""How long ``fogwind check`` takes on large programs: a valid 10 MB program and 10 MB of bad lines.

Writes the two programs into a temporary folder (the valid one: the example program's
header, then layers with their checkpoints and comments, the layer index cycling
1..10000, until the file has ``--mb`` megabytes; the bad one: the same size of
``speed 90 DPS`` lines, every one an error), then runs ``fogwind check --no-dry-run``
on each as a subprocess and prints wall and CPU time, peak memory of the child (``ru_maxrss``)
and the number of lines printed. ``--json`` prints the figures as JSON.

    .venv/bin/python benchmarks/check_speed.py [--mb 10] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HEADER = "spool radius=47.5 mm flange=5.5 mm\nspeed 34 dps\nset_tension A 6 g\ncall start active=A\n"
LAYER = ("# layer {k}: half A, configuration a, 100 turns\n"
         "layer index={k} unit=A configuration=a direction={d} turns=100 radius=47.5825 mm "
         "s_start=0 m s_end=-29.8970321 m pitch=0.165 mm\ncheckpoint \"layer {k}\"\n")


def valid_program(size: int) -> str:
    parts, n, k = [HEADER], len(HEADER), 0
    while n < size:
        block = LAYER.format(k=k % 10000 + 1, d="+1" if k % 2 == 0 else "-1")
        parts.append(block)
        n += len(block)
        k += 1
    return "".join(parts)


def bad_program(size: int) -> str:
    line = "speed 90 DPS\n"
    return line * (size // len(line) + 1)


def run_check(path: Path) -> dict:
    usage0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    before = usage0.ru_maxrss
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "fogwind", "check", str(path), "--no-dry-run"],
                          capture_output=True, text=True)
    wall = time.perf_counter() - t0
    usage1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    peak = usage1.ru_maxrss
    cpu = (usage1.ru_utime + usage1.ru_stime) - (usage0.ru_utime + usage0.ru_stime)
    out = (proc.stdout + proc.stderr).splitlines()
    return {"bytes": path.stat().st_size, "wall_s": round(wall, 2), "cpu_s": round(cpu, 2),
            "exit_code": proc.returncode,
            "lines_printed": len(out), "peak_rss_MB": round(max(peak, before) / 1024, 1),
            "last_line": out[-1][:160] if out else ""}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mb", type=float, default=10.0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    size = int(args.mb * 1e6)
    with tempfile.TemporaryDirectory() as tmp:
        good, bad = Path(tmp) / "valid.wind", Path(tmp) / "bad.wind"
        good.write_text(valid_program(size))
        bad.write_text(bad_program(size))
        figures = {"valid": run_check(good), "bad_lines": run_check(bad),
                   "load_average_1min": os.getloadavg()[0]}
    if args.json:
        print(json.dumps(figures, indent=2))
        return
    for name in ("valid", "bad_lines"):
        f = figures[name]
        print(f"{name}: {f['bytes'] / 1e6:.1f} MB checked in {f['wall_s']} s wall ({f['cpu_s']} CPU-s), "
              f"exit {f['exit_code']}, "
              f"{f['lines_printed']} lines printed, child peak RSS {f['peak_rss_MB']} MB")
        print(f"  last line: {f['last_line']}")
    print(f"load average (1 min): {figures['load_average_1min']:.2f}")


if __name__ == "__main__":
    main()

"""Four-hour 500 Hz tension record (7.2 M samples per channel, two channels): analysis
time and peak memory of the streaming path against the in-memory path, same run.

Targets (issue 6): streaming analysis < 5 s and peak RSS < 500 MB.

Modes, each run in a fresh subprocess (so peak RSS is its own):
  stream-csv      fogwind.analysis.analyze on the DAQ CSV (chunked pyarrow reader)
  stream-run      the same record as a fogwind run folder (Parquet parts)
  memory-arrow    peer: pyarrow.csv.read_csv of the whole file + whole-array numpy/scipy
  memory-loadtxt  peer: numpy.loadtxt of the first 10 minutes (loadtxt is too slow for 4 h)
Also measured: RunWriter throughput writing the run folder in 1 s blocks.

Usage: python benchmarks/record_speed.py [--hours 4] [--repeat 3] [--data DIR] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

FS = 500.0


def synth_block(t: np.ndarray, rng) -> dict:
    """Tension like the twin's: 6 g, broadband noise, the thesis's two lines, jog bursts."""
    out = {"t_s": np.round(t, 3)}
    for name, phase in (("tension_a_g", 0.0), ("tension_b_g", 1.0)):
        x = 6.0 + 0.3 * rng.standard_normal(t.size)
        x += 0.05 * np.sin(2 * np.pi * 17.03 * t + phase) + 0.03 * np.sin(2 * np.pi * 59.62 * t + phase)
        x += 1.5 * np.exp(-(((t % 4.0) - 2.2) / 0.05) ** 2)  # a jog burst every revolution
        out[name] = np.round(x, 4)
    return out


def make_data(folder: Path, hours: float) -> tuple[Path, Path]:
    import pyarrow as pa
    import pyarrow.csv as pc

    from fogwind.runlog import RunWriter

    n = int(hours * 3600 * FS)
    csv_path = folder / f"record_{hours:g}h.csv"
    run_path = folder / f"run_{hours:g}h"
    if csv_path.exists() and run_path.exists():
        return csv_path, run_path
    rng = np.random.default_rng(0)
    step = 1_000_000
    writer_s = 0.0
    with csv_path.open("wb") as fh, RunWriter(run_path, parameters={"tension_g": 6.0}) as w:
        fh.write(f"# sample_rate_hz = {FS}\n# set_point_g = 6\n".encode())
        for k, a in enumerate(range(0, n, step)):
            blk = synth_block(np.arange(a, min(n, a + step)) / FS, rng)
            pc.write_csv(pa.table(blk), fh, write_options=pc.WriteOptions(include_header=(k == 0)))
            t0 = time.perf_counter()
            for i in range(0, blk["t_s"].size, 500):  # live logging: one second at a time
                t = (a + i + np.arange(min(500, blk["t_s"].size - i))) / FS
                s = slice(i, i + t.size)
                w.append(t_s=t, tension_a_g=blk["tension_a_g"][s], tension_b_g=blk["tension_b_g"][s],
                         dancer_a_m=0.0, dancer_b_m=0.0, spool_a_rads=4.0, spool_b_rads=0.0, shaft_deg=90.0 * t,
                         layer=1 + (t // 600).astype(np.int32), turn=1, state_a=2, state_b=3)
            writer_s += time.perf_counter() - t0
        t0 = time.perf_counter()
    writer_s += time.perf_counter() - t0  # close: last part + run.json
    (folder / f"writer_{hours:g}h.json").write_text(json.dumps({"seconds": writer_s, "rows": n}))
    return csv_path, run_path


def child(mode: str, path: str) -> dict:
    t0 = time.perf_counter()
    if mode.startswith("stream"):
        from fogwind.analysis.analyze import AnalysisOptions, analyze
        from fogwind.analysis.record_files import open_record

        a = analyze(open_record(path), AnalysisOptions())
        ch = a.channels[0]
        result = {"samples": ch.raw["n"], "raw_std_g": ch.raw["std_g"], "avg_std_g": ch.averaged["std_g"],
                  "excursions_raw": ch.excursions_raw["count"], "p99_g": ch.raw["percentiles_g"]["p99"]}
    else:
        from fogwind.analysis.inmemory import analyze_in_memory

        if mode == "memory-arrow":
            import pyarrow.csv as pc

            table = pc.read_csv(path, read_options=pc.ReadOptions(skip_rows=2))
            x = table.column("tension_a_g").to_numpy()
            analyze_in_memory(table.column("tension_b_g").to_numpy(), FS, 6.0)  # both channels, as streamed
        else:  # memory-loadtxt: first 10 minutes only
            data = np.loadtxt(path, delimiter=",", skiprows=3, max_rows=int(600 * FS))
            x = data[:, 1]
            analyze_in_memory(data[:, 2], FS, 6.0)
        r = analyze_in_memory(x, FS, 6.0)
        result = {"samples": r["n"], "raw_std_g": r["std_g"], "avg_std_g": r["avg_std_g"],
                  "excursions_raw": r["excursions_raw"], "p99_g": r["percentiles_g"]["p99"]}
    seconds = time.perf_counter() - t0
    return {"seconds": seconds, "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, "result": result}


def run_child(mode: str, path: Path) -> dict:
    out = subprocess.run([sys.executable, __file__, "--child", mode, str(path)], capture_output=True, text=True,
                         check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hours", type=float, default=4.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--data", type=Path, default=Path(tempfile.gettempdir()) / "fogwind-bench-records")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--child", nargs=2, metavar=("MODE", "PATH"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        print(json.dumps(child(*args.child)))
        return
    args.data.mkdir(parents=True, exist_ok=True)
    csv_path, run_path = make_data(args.data, args.hours)
    writer = json.loads((args.data / f"writer_{args.hours:g}h.json").read_text())
    modes = {"stream-csv": csv_path, "stream-run": run_path, "memory-arrow": csv_path, "memory-loadtxt": csv_path}
    figures = {}
    for mode, path in modes.items():
        runs = [run_child(mode, path) for _ in range(args.repeat)]
        figures[mode] = {
            "median_s": statistics.median(r["seconds"] for r in runs),
            "peak_rss_mb": max(r["peak_rss_mb"] for r in runs),
            "runs_s": [r["seconds"] for r in runs],
            "result": runs[0]["result"],
        }
    payload = {
        "load_average_1min": os.getloadavg()[0],  # other work on the machine slows every mode
        "hours": args.hours,
        "samples_per_channel": int(args.hours * 3600 * FS),
        "csv_mb": os.path.getsize(csv_path) / 1e6,
        "targets": {"stream_s": 5.0, "peak_rss_mb": 500.0},
        "modes": figures,
        "writer": {"seconds": writer["seconds"], "rows_per_s": writer["rows"] / writer["seconds"],
                   "note": "RunWriter, 12 columns, appended 500 rows (1 s) at a time, fsync'd events"},
    }
    if args.json:
        print(json.dumps(payload, indent=2))
        return
    print(f"record: {args.hours:g} h at 500 Hz = {payload['samples_per_channel']:,} samples/channel x 2, "
          f"CSV {payload['csv_mb']:.0f} MB; median of {args.repeat} runs each")
    for mode, f in figures.items():
        r = f["result"]
        print(f"  {mode:15s} {f['median_s']:7.2f} s   peak RSS {f['peak_rss_mb']:7.0f} MB   "
              f"(samples {r['samples']:,}, raw std {r['raw_std_g']:.4f} g, avg std {r['avg_std_g']:.4f} g, "
              f"excursions {r['excursions_raw']})")
    print(f"  load average (1 min) at the end: {payload['load_average_1min']:.1f} on {os.cpu_count()} cores")
    print(f"  targets: streaming < 5 s, < 500 MB. RunWriter: {payload['writer']['rows_per_s']:,.0f} rows/s "
          f"({writer['seconds']:.1f} s for the whole record)")


if __name__ == "__main__":
    main()

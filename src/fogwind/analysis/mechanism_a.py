"""Mechanism A: "the real machine's fiber path is stiff at winding tension".

The section-4.3 twin with ``[fiber_path]`` (both supply-unit segments at a tight glass
fiber's axial stiffness instead of the thesis's 12.57 N/m bending lump) and
``[shaft_mode]`` (the theta axis as motor + main shaft + mandrel, the spinning shaft's
narrowband torque at the 59.62 Hz resonance on the mandrel side): the mandrel surface
vibration is product-fiber speed, it makes TRUE tension through the stiff fiber, the
theta servo fights it so its command carries it, and the feedforward from that command
can cancel part of it. The chapter-4 reproduction (the thesis's SIMULINK model) keeps
12.57 N/m.

:func:`plausibility` measures what the mechanism asks of the machine (shaft vibration
at the mandrel surface, torsion, the supply motor's torque against its limit) and what
it does (the true-tension line with feedforward off and on); :func:`seed_table` the
section-4.3 figures and the thesis's conclusions per noise seed. Units: g, um, urad, N m.
"""

from __future__ import annotations

import numpy as np

#: band of the main-shaft resonance line [Hz]
LINE_BAND_HZ = (50.0, 70.0)
SETTLE_S = 1.0  # start-up (the product spool starts at 0.6 s) left out


def band_rms(x: np.ndarray, fs: float, lo: float, hi: float) -> float:
    """RMS of ``x``'s content between ``lo`` and ``hi`` Hz (mean removed; Parseval)."""
    x = np.asarray(x, float) - np.mean(x)
    f = np.fft.rfftfreq(x.size, 1.0 / fs)
    p = np.abs(np.fft.rfft(x)) ** 2
    return float(np.sqrt(2.0 * p[(f >= lo) & (f < hi)].sum()) / x.size)


def plausibility(cal, *, seed_offset: int = 0) -> dict:
    """What mechanism A asks of the machine and what it does (constant speed, 90 dps).

    Returns ``{"shaft_torque_std_Nm", "mandrel_vibration_um_rms", "mandrel_vibration_urad_rms",
    "theta_command_line_Nm_rms", "supply_torque_max_Nm", "supply_torque_limit_Nm",
    "true_line_pid_g_rms", "true_line_ff_g_rms", "ff_over_pid_line", "min_true_tension_g"}``:
    line quantities are the 50-70 Hz content; vibration is the mandrel surface's
    (winding radius) and angle's; the supply torque is the FF case's largest.
    """
    from fogwind.analysis.experiments43 import machine_scenario, run_case
    from fogwind.analysis.sensors import shaft_torque
    from fogwind.analysis.theta_axis import theta_axis
    from fogwind.tension.profiles import SpeedProfile

    if cal.shaft_mode is None:
        raise ValueError("mechanism A needs [shaft_mode] and [fiber_path] in the calibration")
    sc = machine_scenario(cal)
    dt = sc.controller.dt
    ex = cal.experiment
    n = int(round(cal.daq.record_s / dt))
    prof = SpeedProfile(rest_s=ex.start_s, accel_dps2=ex.accel_dps2, speed_dps=ex.speed_dps, slow_zone=False,
                        jog_start_deg=ex.jog_start_deg, jog_zone_deg=ex.jog_zone_deg,
                        winding_radius_m=sc.profile.winding_radius_m)
    th_ref, om_ref = prof.angular_speed(n, dt)
    tq = shaft_torque(cal, om_ref, dt, seed_offset=seed_offset)
    theta, _, command = theta_axis(cal, th_ref, om_ref, dt, tq)
    k0 = int(round(SETTLE_S / dt))
    fs = 1.0 / dt
    lo, hi = LINE_BAND_HZ
    angle_urad = band_rms(theta[k0:] - th_ref[k0:], fs, lo, hi) * 1e6
    pid = run_case("pid_constant", cal, seed_offset=seed_offset)
    ff = run_case("ff_constant", cal, seed_offset=seed_offset)
    m = int(round(SETTLE_S * cal.daq.sample_rate_hz))
    fs_rec = cal.daq.sample_rate_hz
    line_pid = band_rms(pid.true_tension_g[m:], fs_rec, lo, hi)
    line_ff = band_rms(ff.true_tension_g[m:], fs_rec, lo, hi)
    return {
        "shaft_torque_std_Nm": float(np.std(tq[k0:])),
        "mandrel_vibration_um_rms": angle_urad * sc.profile.winding_radius_m,
        "mandrel_vibration_urad_rms": angle_urad,
        "theta_command_line_Nm_rms": band_rms(command[k0:], fs, lo, hi),
        "supply_torque_max_Nm": float(np.max(np.abs(ff.supply_torque_Nm[m:]))),
        "supply_torque_limit_Nm": float(sc.controller.loop1.out_max),
        "true_line_pid_g_rms": line_pid,
        "true_line_ff_g_rms": line_ff,
        "ff_over_pid_line": line_ff / line_pid,
        "min_true_tension_g": float(min(pid.true_tension_g[m:].min(), ff.true_tension_g[m:].min())),
    }


def seed_table(cal, seeds=(0, 1, 2, 3, 4)) -> dict:
    """Section-4.3 winding figures and the thesis's conclusions for each noise seed.

    Returns ``{"figures": [{case: [raw, avg]}], "held": [seeds holding conclusion i],
    "texts": [conclusion i]}``.
    """
    from fogwind.analysis.calibrate43 import figures, seed_figures
    from fogwind.analysis.reproduce import conclusions

    per_seed: list = []
    figures(cal, seeds=seeds, per_seed=per_seed)
    runs = seed_figures(per_seed)
    cons = [conclusions(f) for f in runs]
    return {"figures": [{k: [round(v[0], 4), round(v[1], 4)] for k, v in f.items()} for f in runs],
            "held": [sum(c[i]["holds"] for c in cons) for i in range(len(cons[0]))],
            "texts": [c["text"].split(":")[0] for c in cons[0]]}


#: one-at-a-time robustness scan: factors for the scaled parameters, offsets for the phase
SCAN_FACTORS = (0.5, 0.7, 0.85, 1.0, 1.15, 1.4, 2.0)
SCAN_PHASE_OFFSETS_DEG = (-90.0, -40.0, -20.0, -10.0, 0.0, 10.0, 20.0, 40.0, 90.0)


def robustness(cal, seeds=(0, 1, 2, 3, 4), keys=None, progress=None) -> list[dict]:
    """Scan each fitted parameter alone around ``cal`` (gains included) and count, per
    value, the noise seeds on which each thesis conclusion holds and the single-seed
    figures outside +-25 %.

    Returns ``[{"section", "key", "value", "held": [per conclusion], "outside": int,
    "all_hold": bool}]`` (``all_hold``: every conclusion on at least 4 of 5 seeds and
    every figure within tolerance); ``keys`` limits the scan to some ``(section, key)``.
    """
    from fogwind.analysis.calibrate43 import _get, _set, figures, outside_tolerance, search_space, seed_figures
    from fogwind.analysis.experiments43 import machine_gains
    from fogwind.analysis.reproduce import conclusions

    base = (cal, machine_gains(cal))
    rows = []
    space = [k for k in search_space(cal) if keys is None or k in keys]
    for sec, key in space:
        cur = _get(base, sec, key)
        values = ([(cur + d) % 360.0 for d in SCAN_PHASE_OFFSETS_DEG] if key == "unbalance_phase_deg"
                  else [cur * f for f in SCAN_FACTORS])
        for v in values:
            point = (cal.model_copy(deep=True), dict(base[1]))
            _set(point, sec, key, v)
            per_seed: list = []
            ok = bool(figures(point[0], seeds=seeds, per_seed=per_seed, gains=point[1]))
            if ok:
                cons = [conclusions(f) for f in seed_figures(per_seed)]
                held = [sum(c[i]["holds"] for c in cons) for i in range(len(cons[0]))]
                outside = outside_tolerance(per_seed)
            else:
                held, outside = [0] * 5, -1
            need = len(seeds) - 1
            rows.append({"section": sec, "key": key, "value": float(v), "held": held, "outside": outside,
                         "all_hold": ok and outside == 0 and min(held) >= need})
            if progress is not None:
                progress()
    return rows


def main() -> None:
    import argparse
    import json

    from rich.console import Console
    from rich.progress import Progress

    from fogwind.analysis.sensors import load_calibration

    ap = argparse.ArgumentParser(description="mechanism A: plausibility, per-seed conclusions, robustness scan")
    ap.add_argument("--robustness", action="store_true", help="also scan each fitted parameter alone (minutes)")
    args = ap.parse_args()
    cal = load_calibration()
    out = {"plausibility": plausibility(cal), "seeds": seed_table(cal)}
    if args.robustness:
        from fogwind.analysis.calibrate43 import search_space

        n = sum(len(SCAN_PHASE_OFFSETS_DEG) if k[1] == "unbalance_phase_deg" else len(SCAN_FACTORS)
                for k in search_space(cal))
        with Progress(console=Console(stderr=True)) as bar:  # stdout is the JSON
            task = bar.add_task("robustness scan", total=n)
            out["robustness"] = robustness(cal, progress=lambda: bar.advance(task))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

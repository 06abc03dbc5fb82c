"""Mechanism A: "the real machine's fiber path is stiff at winding tension".

The section-4.3 twin with ``[fiber_path]`` (both supply-unit segments at a tight glass
fiber's axial stiffness instead of the thesis's 12.57 N/m bending lump) and
``[shaft_mode]`` (the theta axis as motor + main shaft + mandrel): the mandrel surface
vibration is product-fiber speed, it makes TRUE tension through the stiff fiber, the
theta servo fights it so its command carries it, and the feedforward from that command
can cancel part of it. The chapter-4 reproduction (the thesis's SIMULINK model) keeps
12.57 N/m.

In the shipped calibration the 59.62 Hz line is a closed-loop resonance: the mandrel
rings on the shaft's torsional spring against the motor, which the servo's stiff
(analog) velocity loop holds; a broadband torque flat across the line excites it.
:func:`axis_matrices`, :func:`closed_loop_modes`, :func:`torque_response` give the
linearised axis, its modes and its response from a mandrel-side torque;
:func:`place_resonance` sets the shaft stiffness that puts the peak at a frequency.

:func:`plausibility` measures what the mechanism asks of the machine (shaft vibration
at the mandrel surface, torsion, excitation against the unbalance, the servo's effort,
the supply motor's torque against its limit) and what it does (the true-tension line
with feedforward off and on); :func:`seed_table` the section-4.3 figures and the
thesis's conclusions per noise seed; :func:`robustness` the one-at-a-time scan.
Units: g, um, urad, N m, Hz.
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


def axis_matrices(cal) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The two-inertia theta axis under its PD servo, linearised about a constant speed.

    State ``[motor angle, motor speed, mandrel angle, mandrel speed]`` (deviations from
    the reference, rad and rad/s); input: torque on the mandrel side [N m]. The servo
    is taken as continuous (its 1 kHz sampling of the position term neglected; the
    simulation keeps it) and the unbalance as a load, not a stiffness. Returns
    ``(A, b, c_cmd)`` with ``command = c_cmd @ x`` (the servo's feedback torque).
    """
    ax, sm = cal.theta_axis, cal.shaft_mode
    from fogwind.analysis.theta_axis import shaft_stiffness

    J, Jm = ax.inertia_kgm2, sm.motor_inertia_kgm2
    Jl = J - Jm
    wn = 2 * np.pi * ax.servo_bandwidth_hz
    kp, kd = J * wn**2, 2.0 * ax.servo_damping_ratio * J * wn
    kt = shaft_stiffness(J, Jm, sm.mode_hz)
    ct = 2.0 * sm.damping_ratio * np.sqrt(kt * Jm * Jl / J)
    B = ax.viscous_Nms
    A = np.array([[0.0, 1.0, 0.0, 0.0],
                  [-(kp + kt) / Jm, -(kd + B + ct) / Jm, kt / Jm, ct / Jm],
                  [0.0, 0.0, 0.0, 1.0],
                  [kt / Jl, ct / Jl, -kt / Jl, -ct / Jl]])
    return A, np.array([0.0, 0.0, 0.0, 1.0 / Jl]), np.array([-kp, -kd, 0.0, 0.0])


def closed_loop_modes(cal) -> list[tuple[float, float]]:
    """The theta axis's oscillatory closed-loop modes: ``[(natural frequency Hz, damping
    ratio)]``, least damped first (see :func:`axis_matrices`)."""
    ev = np.linalg.eigvals(axis_matrices(cal)[0])
    modes = [(float(abs(e) / (2 * np.pi)), float(-e.real / abs(e))) for e in ev if e.imag > 0]
    return sorted(modes, key=lambda m: m[1])


def torque_response(cal, freqs_hz) -> tuple[np.ndarray, np.ndarray]:
    """Closed-loop response to a mandrel-side torque at ``freqs_hz``: mandrel speed per
    torque [rad/s per N m] and the servo command per mandrel acceleration times the axis
    inertia (``command / (J a_mandrel)``: what the feedforward from the command sees of
    the mandrel's motion, 1 = all of it), both complex (see :func:`axis_matrices`)."""
    A, b, c = axis_matrices(cal)
    s = 2j * np.pi * np.atleast_1d(np.asarray(freqs_hz, float))
    x = np.linalg.solve(s[:, None, None] * np.eye(4) - A, np.broadcast_to(b, (s.size, 4))[..., None])[..., 0]
    return x[:, 3], (x @ c) / (cal.theta_axis.inertia_kgm2 * s * x[:, 3])


#: where the resonance peak of :func:`torque_response` is looked for [Hz] (coarse grid step)
PEAK_SEARCH_HZ = (30.0, 100.0, 0.1)


def resonance_peak_hz(cal) -> float:
    """Frequency [Hz] of the largest mandrel-speed response to a mandrel-side torque
    (coarse grid, then refined to 1e-4 Hz)."""
    from scipy.optimize import minimize_scalar

    lo, hi, step = PEAK_SEARCH_HZ
    f = np.arange(lo, hi + step / 2, step)
    k = int(np.argmax(np.abs(torque_response(cal, f)[0])))
    a, b = f[max(k - 1, 0)], f[min(k + 1, f.size - 1)]
    r = minimize_scalar(lambda x: -abs(torque_response(cal, x)[0][0]), bounds=(a, b), method="bounded",
                        options={"xatol": 1e-4})
    return float(r.x)


def place_resonance(cal, target_hz: float) -> float:
    """Set ``cal.shaft_mode.mode_hz`` (the shaft's free torsional frequency, so its
    stiffness) so the closed-loop resonance peak sits at ``target_hz``; returns it.
    Raises ValueError when no shaft stiffness puts it there (servo too soft)."""
    from scipy.optimize import brentq

    def miss(mode_hz):
        cal.shaft_mode.mode_hz = mode_hz
        return resonance_peak_hz(cal) - target_hz

    grid = target_hz * np.geomspace(0.7, 5.0, 40)  # free frequencies tried, then the first crossing refined
    misses = [miss(f) for f in grid]
    for a, b, ma, mb in zip(grid[:-1], grid[1:], misses[:-1], misses[1:]):
        if ma <= 0.0 < mb and mb - ma < 0.5 * target_hz:  # a crossing, not a jump between two peaks
            cal.shaft_mode.mode_hz = brentq(miss, a, b, xtol=1e-4)
            return cal.shaft_mode.mode_hz
    raise ValueError(f"no shaft stiffness puts the closed-loop resonance at {target_hz} Hz")


def plausibility(cal, *, seed_offset: int = 0) -> dict:
    """What mechanism A asks of the machine and what it does (constant speed, 90 dps).

    Returns ``{"shaft_torque_std_Nm", "shaft_torque_line_Nm_rms", "unbalance_Nm",
    "resonance_hz", "resonance_damping", "resonance_peak_hz", "command_sees_mandrel",
    "mandrel_vibration_um_rms", "mandrel_vibration_urad_rms", "shaft_twist_urad_rms",
    "theta_command_line_Nm_rms",
    "supply_torque_max_Nm", "supply_torque_limit_Nm", "true_line_pid_g_rms",
    "true_line_ff_g_rms", "ff_over_pid_line", "min_true_tension_g"}``: line quantities are
    the 50-70 Hz content; ``resonance_*`` the least-damped closed-loop mode of the axis
    (natural frequency, damping ratio) and the peak of its torque-to-mandrel-speed
    response (:func:`torque_response`); ``command_sees_mandrel`` that response's
    ``|command / (J a_mandrel)|`` at the peak; vibration is the mandrel surface's
    (winding radius) and angle's, the twist the shaft's (linear model, same torque); the
    supply torque is the FF case's largest.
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
    mode_hz, damping = closed_loop_modes(cal)[0]
    peak = resonance_peak_hz(cal)
    from scipy import signal

    A, b, _ = axis_matrices(cal)  # the shaft's twist (motor minus mandrel angle) under the same torque
    twist = signal.lsim((A, b[:, None], np.array([[1.0, 0.0, -1.0, 0.0]]), np.zeros((1, 1))), tq[k0:],
                        np.arange(tq.size - k0) * dt)[1]
    return {
        "shaft_torque_std_Nm": float(np.std(tq[k0:])),
        "shaft_torque_line_Nm_rms": band_rms(tq[k0:], fs, lo, hi),
        "unbalance_Nm": float(cal.theta_axis.unbalance_Nm),
        "resonance_hz": mode_hz,
        "resonance_damping": damping,
        "resonance_peak_hz": peak,
        "command_sees_mandrel": float(abs(torque_response(cal, peak)[1][0])),
        "mandrel_vibration_um_rms": angle_urad * sc.profile.winding_radius_m,
        "mandrel_vibration_urad_rms": angle_urad,
        "shaft_twist_urad_rms": float(np.std(twist)) * 1e6,
        "theta_command_line_Nm_rms": band_rms(command[k0:], fs, lo, hi),
        "supply_torque_max_Nm": float(np.max(np.abs(ff.supply_torque_Nm[m:]))),
        "supply_torque_limit_Nm": float(sc.controller.loop1.out_max),
        "true_line_pid_g_rms": line_pid,
        "true_line_ff_g_rms": line_ff,
        "ff_over_pid_line": line_ff / line_pid,
        "min_true_tension_g": float(min(pid.true_tension_g[m:].min(), ff.true_tension_g[m:].min())),
    }


def what_if_axis(cal, *, motor_inertia_kgm2: float | None = None,
                 servo_damping_ratio: float | None = None):
    """What-if: another motor share of the axis inertia and/or servo damping, the shaft
    stiffness re-placed so the closed-loop resonance stays at ``excitation_hz`` and the
    excitation torque rescaled so the mandrel vibrates as much as with ``cal``; returns
    that calibration (everything else, gains included, unchanged; ``cal`` is not
    changed). Needs a resonance calibration (broadband excitation)."""
    target = plausibility(cal)["mandrel_vibration_um_rms"]
    alt = cal.model_copy(deep=True)
    if motor_inertia_kgm2 is not None:
        alt.shaft_mode.motor_inertia_kgm2 = motor_inertia_kgm2
    if servo_damping_ratio is not None:
        alt.theta_axis.servo_damping_ratio = servo_damping_ratio
    place_resonance(alt, alt.shaft_mode.excitation_hz)
    got = plausibility(alt)["mandrel_vibration_um_rms"]
    alt.shaft_mode.torque_std_Nm *= target / got  # the axis is linear in the excitation
    return alt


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
    "all_hold": bool, "resonance": [Hz, damping] or None}]`` (``all_hold``: every
    conclusion on at least 4 of 5 seeds and every figure within tolerance); ``keys``
    limits the scan to some ``(section, key)``. For a resonance calibration the shaft
    stiffness is re-placed after each change so the closed-loop resonance stays at
    ``excitation_hz`` (the line the thesis measured), except when the scanned key is the
    shaft's free frequency itself (then the resonance moves); ``resonance`` is the
    least-damped closed-loop mode of the point.
    """
    from fogwind.analysis.calibrate43 import (
        _get, _set, figures, is_resonance, outside_tolerance, search_space, seed_figures)
    from fogwind.analysis.experiments43 import machine_gains
    from fogwind.analysis.reproduce import conclusions

    base = (cal, machine_gains(cal))
    rows = []
    resonant = is_resonance(cal)
    space = list(search_space(cal)) + ([("shaft_mode", "mode_hz")] if resonant else [])
    space = [k for k in space if keys is None or k in keys]
    for sec, key in space:
        cur = _get(base, sec, key)
        values = ([(cur + d) % 360.0 for d in SCAN_PHASE_OFFSETS_DEG] if key == "unbalance_phase_deg"
                  else [cur * f for f in SCAN_FACTORS])
        for v in values:
            point = (cal.model_copy(deep=True), dict(base[1]))
            _set(point, sec, key, v)
            ok, mode = True, None
            if resonant:
                if key != "mode_hz":
                    try:
                        place_resonance(point[0], cal.shaft_mode.excitation_hz)
                    except ValueError:
                        ok = False
                mode = [round(x, 4) for x in closed_loop_modes(point[0])[0]] if ok else None
            per_seed: list = []
            ok = ok and bool(figures(point[0], seeds=seeds, per_seed=per_seed, gains=point[1]))
            if ok:
                cons = [conclusions(f) for f in seed_figures(per_seed)]
                held = [sum(c[i]["holds"] for c in cons) for i in range(len(cons[0]))]
                outside = outside_tolerance(per_seed)
            else:
                held, outside = [0] * 5, -1
            need = len(seeds) - 1
            rows.append({"section": sec, "key": key, "value": float(v), "held": held, "outside": outside,
                         "all_hold": ok and outside == 0 and min(held) >= need, "resonance": mode})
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

        from fogwind.analysis.calibrate43 import is_resonance

        keys = list(search_space(cal)) + ([("shaft_mode", "mode_hz")] if is_resonance(cal) else [])
        n = sum(len(SCAN_PHASE_OFFSETS_DEG) if k[1] == "unbalance_phase_deg" else len(SCAN_FACTORS) for k in keys)
        with Progress(console=Console(stderr=True)) as bar:  # stdout is the JSON
            task = bar.add_task("robustness scan", total=n)
            out["robustness"] = robustness(cal, progress=lambda: bar.advance(task))
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()

"""What-if: the machine twin's supply units on the section-4.3 supply-unit model.

The machine twin (:class:`~fogwind.machine.tension_link.KernelTension`) runs the thesis's
chapter-4 plant (12.57 N/m bending-stiffness fiber springs), the per-unit gains of
``machine.toml`` and a 20 Hz band-limited load-cell noise. The section-4.3 twin
(:mod:`fogwind.analysis.experiments43`) puts the fiber path at
``sensors.toml [fiber_path] stiffness_Npm`` (mechanism A), its own loop gains
(``[experiment.gains]``) and the load-cell noise of :func:`fogwind.analysis.sensors.load_cell_noise`.

:func:`section43_supply_units` is a context manager that makes every
``KernelTension`` the twin (and the ride calibration) creates inside it use any mix of
those three: ``stiff`` (k1 = k2 = ``[fiber_path]``), ``gains`` (``"machine"``: the
channel's own; ``"experiment"``: ``[experiment.gains]``) and ``noise`` (``"band"``: the
twin's; ``"section43"``: :class:`Section43Noise`). Nothing outside the context changes.
:func:`hour_case` runs the machine-speed benchmark's simulated hour in one such
configuration and returns per-layer figures. Command::

    .venv/bin/python -m fogwind.machine.fiber_path_whatif [--json]

Units: g (gram-force) in the results, SI inside.
"""

from __future__ import annotations

import contextlib
import itertools
import math

import numpy as np

from fogwind import units

NOISES = ("band", "section43")
GAIN_SETS = ("machine", "experiment")


class Section43Noise:
    """The section-4.3 load-cell noise [N] as a stream, block by block.

    The terms of :func:`fogwind.analysis.sensors.load_cell_noise` with fiber attached:
    at rest the broadband noise and the 17.03 / 59.62 Hz lines; spinning, the broadband
    term and the 59.62 Hz line's growth in proportion to shaft speed; winding, the
    additive narrowband (Q ``[winding] resonance_q``) vibration at 59.62 Hz in
    proportion to shaft speed. The shaft speed is the fiber speed of the block divided
    by ``radius_m`` (the twin's kernel sees only the fiber speed). The supply unit's jog
    rings are left out (the machine's programs do not jog the paying unit). Filter state
    and tone phases carry over from block to block.
    """

    def __init__(self, dt: float, seed: int, radius_m: float, cal=None):
        from scipy import signal

        from fogwind.analysis.sensors import load_calibration

        self.cal = cal or load_calibration()
        self.dt = dt
        self.radius_m = radius_m
        self.rng = np.random.default_rng(self.cal.load_cell.seed + seed)
        self.phase17, self.phase59 = self.rng.uniform(0, 2 * np.pi, 2)
        fs = 1.0 / dt
        self.b, self.a = signal.iirpeak(self.cal.load_cell.freq_59_hz, self.cal.winding.resonance_q, fs=fs)
        probe = signal.lfilter(self.b, self.a, np.random.default_rng(0).standard_normal(200_000))[2000:]
        self.nb_scale = 1.0 / probe.std()
        self.zi = np.zeros(max(len(self.a), len(self.b)) - 1)
        self.k = 0
        self.fiber_speed = np.zeros(0)   # set by the model before each block [m/s]

    def samples(self, n: int) -> np.ndarray:
        from scipy import signal

        c = self.cal
        lc = c.load_cell
        t = (self.k + np.arange(n)) * self.dt
        self.k += n
        fp = self.fiber_speed if self.fiber_speed.shape[0] == n else np.zeros(n)
        w = np.abs(fp) / self.radius_m
        s_spin = w / units.dps_to_rads(c.spinning.reference_speed_dps)
        s_wind = w / units.dps_to_rads(c.winding.reference_speed_dps)
        z = self.rng.standard_normal((n, 3))   # one row per step: the stream does not depend on the blocks
        g = lc.broadband_std_g * z[:, 0]
        g += lc.tone_17_g * np.sin(2 * np.pi * lc.freq_17_hz * t + self.phase17)
        g += s_spin * c.spinning.broadband_std_g * z[:, 1]
        g += (lc.tone_59_g + s_spin * c.spinning.resonance_g) * np.sin(2 * np.pi * lc.freq_59_hz * t + self.phase59)
        nb, self.zi = signal.lfilter(self.b, self.a, z[:, 2], zi=self.zi)
        g += s_wind * c.winding.vibration_std_g * self.nb_scale * nb
        return units.gf_to_n(g)


def _patched_class(stiff: bool, gains: str, noise: str, radius_m: float):
    from fogwind.analysis.sensors import load_calibration
    from fogwind.machine import tension_link as tl

    cal = load_calibration()
    k = cal.fiber_path.stiffness_Npm
    exp_gains = dict(cal.experiment.gains)

    class WhatIfKernelTension(tl.KernelTension):
        """KernelTension with the what-if's fiber path, gains and noise."""

        def __init__(self, tension_N: float, seed: int = 0, dancer_m: float = 0.0):
            super().__init__(tension_N, seed=seed, dancer_m=dancer_m)
            if stiff:
                self.plant = self.plant.model_copy(update={"k1": k, "k2": k})
                self.p_nominal = self.plant.to_array()
                self.p = self.p_nominal.copy()
                self.x = self.K.initial_state(self.plant, tension_N, 0.0, gain1=self.base.gain1)
                self.x[self.K.K_XD] = dancer_m
                self._c = None
            if noise == "section43":
                self.noise = Section43Noise(self.dt, seed % 1000, radius_m, cal)

        def configure(self, g: dict[str, float], comp_error_N: float = 0.0) -> None:
            super().configure(exp_gains if gains == "experiment" else g, comp_error_N)

        def advance(self, settings, fiber_speed, decimation: int = 2):
            if isinstance(self.noise, Section43Noise):
                self.noise.fiber_speed = np.ascontiguousarray(fiber_speed, dtype=float)
            return super().advance(settings, fiber_speed, decimation)

    return WhatIfKernelTension


@contextlib.contextmanager
def section43_supply_units(*, stiff: bool = True, gains: str = "machine", noise: str = "band",
                           radius_m: float = 0.0128, ramp_steps: int | None = None):
    """Inside: every KernelTension built by the twin or the ride calibration is the
    what-if's (see the module docstring). ``radius_m``: fiber radius [m] that turns the
    fiber speed into shaft speed for the section-4.3 noise. ``ramp_steps``: the number of
    stairs a ramped state-entry phase is cut into (the twin's
    :data:`~fogwind.machine.tension_link.SERVO_RAMP_STEPS`, 20 over 2 s; 2000 is a
    staircase of 1 ms steps, i.e. a continuous ramp); None keeps the twin's."""
    from fogwind.machine import tension_link as tl

    if gains not in GAIN_SETS or noise not in NOISES:
        raise ValueError(f"gains in {GAIN_SETS}, noise in {NOISES}")
    original, steps = tl.KernelTension, tl.SERVO_RAMP_STEPS
    tl.KernelTension = _patched_class(stiff, gains, noise, radius_m)
    if ramp_steps is not None:
        tl.SERVO_RAMP_STEPS = int(ramp_steps)
    try:
        yield
    finally:
        tl.KernelTension, tl.SERVO_RAMP_STEPS = original, steps


def _layer_rows(tw) -> list[dict]:
    rows = []
    for r in tw.tension_record:
        if r["action"].startswith("wind") and r["state"] == "ACTIVE":
            rows.append(r)
    return rows


def hour_case(*, stiff: bool, gains: str, noise: str, layers: int = 10, turns: int = 90,
              speed_dps: float = 90.0, ramp_steps: int | None = None) -> dict:
    """The machine-speed benchmark's hour (B pays out in ACTIVE, A rides in RIDE_ACTIVE;
    ``layers`` x ``turns`` at ``speed_dps`` on the 12.8 mm hub) in one configuration.

    Returns per-layer true-tension mean/std [g] of the paying unit (from the twin's
    500 Hz signal record), the lowest paying-unit and spool-side (segment 1) tension,
    the riding unit's range, and ``fault`` (the error text when the twin stopped).
    """
    from fogwind.errors import FogwindError
    from fogwind.machine import sequences
    from fogwind.machine.params import load_machine_params
    from fogwind.machine.twin import Twin

    params = load_machine_params()
    res = {"stiff": stiff, "gains": gains, "noise": noise, "ramp_steps": ramp_steps, "layers": [], "fault": None}
    tw = None
    with section43_supply_units(stiff=stiff, gains=gains, noise=noise, radius_m=units.mm_to_m(params.shaft.hub_radius_mm),
                                ramp_steps=ramp_steps):
        sink = _Signals()
        try:
            tw = Twin(params, signal_sink=sink)
            sequences.prepare(tw, "A")
            sequences.swap(tw, "A", 1, "B", 2)
            for k in range(layers):
                n0 = len(tw.tension_record)
                sink.chunks.clear()
                tw.wind(turns, speed_dps, pitch_mm=0.2 if k % 2 == 0 else -0.2)
                res["layers"].append(_layer_stats(tw, n0, sink))
        except (FogwindError, Exception) as e:  # noqa: BLE001 - any stop is a result here
            res["fault"] = f"{type(e).__name__}: {e}"[:300]
    recs = [r for r in (tw.tension_record if tw is not None else []) if r["action"].startswith("wind")]
    pay = [r for r in recs if r["unit"] == "B"]
    ride = [r for r in recs if r["unit"] == "A"]
    res["paying_min_g"] = min((r["min_g"] for r in pay), default=math.nan)
    res["paying_max_g"] = max((r["max_g"] for r in pay), default=math.nan)
    res["segment1_min_g"] = min((r["segment1_min_g"] for r in pay), default=math.nan)
    res["riding_min_g"] = min((r["min_g"] for r in ride), default=math.nan)
    res["riding_max_g"] = max((r["max_g"] for r in ride), default=math.nan)
    return res


class _Signals:
    """Signal sink keeping the 500 Hz chunks of the current wind."""

    def __init__(self):
        self.chunks: list[dict] = []

    def __call__(self, sig: dict) -> None:
        self.chunks.append(sig)


def _layer_stats(tw, n0: int, sink: _Signals) -> dict:
    """The last wind's paying-unit (B) figures [g]: true and load-cell tension mean/std
    while the shaft turns, range and spool-side minimum (the twin's tension record)."""
    recs = [r for r in tw.tension_record[n0:] if r["unit"] == "B"]
    out = {"min_g": min(r["min_g"] for r in recs), "max_g": max(r["max_g"] for r in recs),
           "segment1_min_g": min(r["segment1_min_g"] for r in recs)}
    if sink.chunks:
        w = np.concatenate([c["shaft_dps"] for c in sink.chunks])
        turning = np.abs(w) > 1.0
        for key, name in (("true", "tension_B_g"), ("load_cell", "load_cell_B_g")):
            x = np.concatenate([c[name] for c in sink.chunks])[turning]
            out[f"{key}_mean_g"], out[f"{key}_std_g"] = float(np.mean(x)), float(np.std(x))
    return out


def winding_case(*, stiff: bool, gains: str, noise: str, unit: str = "B", speed_dps: float = 90.0,
                 turns: float = 90.0, radius_m: float = 0.0128, seed: int = 0) -> dict:
    """One layer on a single unit's kernel in ACTIVE, started at its steady state at the
    set tension (no state transitions): rest 1 s, accelerate at the twin's limit
    (:func:`~fogwind.machine.wind_limits.max_shaft_accel_dps2`), ``turns`` at
    ``speed_dps`` at fiber radius ``radius_m``, stop, rest 1 s; advanced in the twin's
    100 ms blocks. Returns true-tension mean/std while turning, its range, the lowest
    spool-side (segment 1) tension [g] and ``fault`` (divergence text or None)."""
    from fogwind.errors import DivergenceError
    from fogwind.machine import tension_link as tl
    from fogwind.machine.params import load_machine_params
    from fogwind.machine.wind_limits import max_shaft_accel_dps2

    params = load_machine_params()
    t = params.tension
    set_n = units.gf_to_n(t.set_tension_g)
    acc = units.dps_to_rads(max_shaft_accel_dps2(radius_m, t, params.shaft.max_accel_dps2))
    w = units.dps_to_rads(speed_dps)
    dt = t.control_period_s
    t_ramp = w / acc
    t_const = turns * 2 * np.pi / w - t_ramp
    tt = np.arange(int((2.0 + 2 * t_ramp + t_const) / dt)) * dt - 1.0
    omega = np.clip(np.minimum(tt * acc, (2 * t_ramp + t_const - tt) * acc), 0.0, w)
    omega[tt < 0] = 0.0
    res = {"stiff": stiff, "gains": gains, "noise": noise, "unit": unit, "fault": None}
    with section43_supply_units(stiff=stiff, gains=gains, noise=noise, radius_m=radius_m):
        m = tl.KernelTension(set_n, seed=seed + 1)
        m.configure(params.units[unit].gains())
        hold = m.holding_commands(False)
        st = tl.UnitSettings(loop1=True, loop2=True, brake=False, supply_bias_Nm=hold[0], tension_set_N=set_n)
        fp = omega * radius_m
        block = int(round(0.1 / dt))
        tr, lo1 = [], math.inf
        try:
            for i in range(0, fp.shape[0], block):
                b = m.advance(st, fp[i:i + block], 2)
                tr.append(b.trace_N)
                lo1 = min(lo1, b.segment1_min_N)
        except DivergenceError as e:
            res["fault"] = str(e)
    x = units.n_to_gf(np.concatenate(tr)) if tr else np.zeros(0)
    turning = omega[::2][:x.shape[0]] > units.dps_to_rads(1.0)
    xs = x[turning] if x.size else x
    res.update({"mean_g": float(np.mean(xs)) if xs.size else math.nan,
                "std_g": float(np.std(xs)) if xs.size else math.nan,
                "min_g": float(np.min(x)) if x.size else math.nan, "max_g": float(np.max(x)) if x.size else math.nan,
                "segment1_min_g": units.n_to_gf(lo1)})
    return res


def speed_limit_check(set_tension_g: float = 6.0) -> dict:
    """The wind-speed limit's pulley drag on both fiber paths: the steady spool-side
    tension [g] of the kernel plant (:func:`fogwind.tension.plant.steady_state`) at the
    machine's largest fiber speed (:func:`~fogwind.machine.wind_limits.max_fiber_speed`),
    with the chapter-4 springs and with ``[fiber_path]``; the drag does not involve k."""
    from fogwind.analysis.sensors import load_calibration
    from fogwind.machine.params import load_machine_params
    from fogwind.machine.tension_link import chapter4_calibration
    from fogwind.machine.wind_limits import drag_g, max_fiber_speed
    from fogwind.tension import plant as pl

    t = load_machine_params().tension
    f = max_fiber_speed(set_tension_g, t)
    soft = chapter4_calibration()[0]
    k = load_calibration().fiber_path.stiffness_Npm
    out = {"fiber_speed_mm_s": units.m_to_mm(f), "drag_g": drag_g(f)}
    for name, plant in (("soft", soft), ("stiff", soft.model_copy(update={"k1": k, "k2": k}))):
        x, _, _ = pl.steady_state(plant, units.gf_to_n(set_tension_g), f)
        out[f"{name}_k_Npm"] = plant.k1
        out[f"{name}_segment1_g"] = units.n_to_gf(plant.k1 * x[pl.S_XK1])
    return out


def ride_case(*, stiff: bool, gains: str, unit: str = "A") -> dict:
    """``fogwind calibrate ride`` of ``unit`` in one configuration (the ride plant runs
    its loops only in RIDE_PREP; the load-cell noise model does not enter): the fit,
    repeatability (+- half spread) and accuracy (largest error) [g], or ``fault``."""
    from fogwind.machine.params import load_machine_params
    from fogwind.machine.ride_calibration import calibrate_ride

    res = {"stiff": stiff, "gains": gains, "unit": unit, "fault": None}
    with section43_supply_units(stiff=stiff, gains=gains):
        try:
            r = calibrate_ride(load_machine_params(), unit, with_residuals=False)
        except Exception as e:  # noqa: BLE001 - a failure is a result here
            res["fault"] = f"{type(e).__name__}: {e}"[:300]
            return res
    res.update({"gain_g_per_cmd": r.fit.gain_g_per_cmd, "offset_g": r.fit.offset_g, "fit_rms_g": r.fit.rms_g,
                "repeatability_g": r.repeatability_g, "accuracy_g": r.accuracy_g})
    return res


def program_case(program, out, *, stiff: bool, gains: str, noise: str, radius_m: float = 0.050,
                 ramp_steps: int | None = None) -> dict:
    """``fogwind wind PROGRAM --out OUT`` (in this process, unattended) in one
    configuration; ``radius_m``: the coil's fiber radius for the section-4.3 noise (the
    example coil winds at 47.5-52 mm). Returns the outcome, commands completed / total,
    errors and the per-layer tension rows' mean and std ranges [g]."""
    import json

    from typer.testing import CliRunner

    from fogwind.cli import app

    with section43_supply_units(stiff=stiff, gains=gains, noise=noise, radius_m=radius_m, ramp_steps=ramp_steps):
        r = CliRunner().invoke(app, ["wind", str(program), "--out", str(out), "--json", "--unattended"])
    res = {"stiff": stiff, "gains": gains, "noise": noise, "ramp_steps": ramp_steps, "exit_code": r.exit_code}
    try:
        d = json.loads(r.output)
    except ValueError:
        res["error"] = r.output[-300:]
        return res
    rows = d.get("tension_by_layer") or []
    res.update({k: d.get(k) for k in ("outcome", "completed", "total", "errors")})
    for key in ("mean_g", "std_g", "min_g", "max_g"):
        v = [row[key] for row in rows]
        res[f"layer_{key}"] = [min(v), max(v)] if v else None
    return res


def main(argv=None) -> None:
    import argparse
    import json

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--layers", type=int, default=10)
    ap.add_argument("--program", help="also wind this .wind program (fogwind program ... --out) in the two "
                    "configurations that complete the hour, run folders under --out")
    ap.add_argument("--out", default="runs/fiber_path_whatif")
    a = ap.parse_args(argv)
    configs = [dict(stiff=s, gains=g, noise=n) for s, g, n in itertools.product((False, True), GAIN_SETS, NOISES)]
    configs += [dict(stiff=True, gains=g, noise=n, ramp_steps=2000) for g, n in itertools.product(GAIN_SETS, NOISES)]
    rows = [hour_case(layers=a.layers, **c) for c in configs]
    single = [winding_case(**c) for c in configs if "ramp_steps" not in c]
    rides = [ride_case(stiff=s, gains=g, unit=u) for s, g in ((False, "machine"), (True, "machine"), (True, "experiment"))
             for u in ("A", "B")]
    limit = speed_limit_check()
    programs = []
    if a.program:
        from pathlib import Path

        for i, c in enumerate((dict(stiff=False, gains="machine", noise="band"),
                               dict(stiff=True, gains="experiment", noise="section43", ramp_steps=2000))):
            programs.append(program_case(a.program, Path(a.out) / f"case{i}", **c))
    if a.json:
        print(json.dumps({"hour": rows, "single_layer": single, "ride": rides, "speed_limit": limit,
                          "program": programs}, indent=1, default=float))
        return
    for r in programs:
        print(f"program {r}")
    for r in single:
        print(f"single layer stiff={r['stiff']!s:5} gains={r['gains']:10} noise={r['noise']:9}: "
              f"{r['mean_g']:.2f} +- {r['std_g']:.3f} g, {r['min_g']:.2f}..{r['max_g']:.2f} g, "
              f"seg1 min {r['segment1_min_g']:.2f} g, fault={r['fault']}")
    for r in rides:
        print(f"ride {r}")
    print(f"speed limit {limit}")
    for r in rows:
        print(f"hour stiff={r['stiff']!s:5} gains={r['gains']:10} noise={r['noise']:9} ramp={r['ramp_steps']} "
              f"paying {r['paying_min_g']:.2f}..{r['paying_max_g']:.2f} g seg1 min {r['segment1_min_g']:.2f} g "
              f"riding {r['riding_min_g']:.2f}..{r['riding_max_g']:.2f} fault={r['fault']}")
        for i, L in enumerate(r["layers"]):
            print(f"   layer {i}: {L}")


if __name__ == "__main__":
    main()

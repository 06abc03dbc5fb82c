"""The twin's safety monitors and its fault reaction.

:class:`FaultMonitor` schedules injected faults and applies them at their time, looks at
every block's 500 Hz readings for what the monitors detect (:mod:`fogwind.machine.faults`
says how each kind is detected), and on a detection brings the machine to its safe state:
the shaft decelerated to rest at its maximum deceleration, the axes stopped with it, both
units OFF with their dancer bias (brakes on). It then raises
:class:`~fogwind.machine.refusals.FaultStop` with the report (onset, detection, safe
state, the bound the time to safe must stay within). Times are machine time [s].
"""

from __future__ import annotations

import math
import numpy as np

from fogwind import units
from fogwind.machine import faults as fl
from fogwind.machine.refusals import FaultStop, Refusal
from fogwind.machine.tension_states import TensionState
from fogwind.machine.twin_state import TwinState, n_periods
from fogwind.machine.unit_settings import UnitSettings
from fogwind.vocabulary import FAULT_KINDS, UNIT_FAULTS, UNIT_NAMES

S = TensionState
#: kinds whose onset is the injection itself (the others: the first sample of the condition)
INPUT_FAULTS = ("detection_lost", "axis_drive_fault", "emergency_stop")


class FaultMonitor:
    """Faults of the machine in ``state``, detected and reacted to (module docstring).

    ``stepper``: the :class:`~fogwind.machine.twin_stepper.Stepper` that owns this monitor
    (the reaction runs the safe-state stop through it; named in the annotations only: the
    stepper imports this module, not the other way round).
    """

    def __init__(self, state: TwinState, stepper: "Stepper"):
        self.st = state
        self.stepper = stepper

    # ---------------------------------------------------------------- injection
    def schedule(self, kind: str, at_s: float | None, target: str | None) -> None:
        """Schedule ``kind`` at machine time ``at_s`` [s] (default: now) on ``target``.

        Unit faults default to the active unit (``detection_lost``: the riding unit),
        ``axis_drive_fault`` to axis x. It takes effect while time advances.
        """
        st = self.st
        if kind not in FAULT_KINDS:
            raise Refusal(f"fault {kind}", f"unknown kind; choose one of {', '.join(FAULT_KINDS)}")
        if target is None:
            if kind == "detection_lost":
                target = (st.riding_units() or [None])[0]
            elif kind in UNIT_FAULTS:
                target = st.active_unit() or "A"
            elif kind == "axis_drive_fault":
                target = "x"
        if kind in UNIT_FAULTS and target not in st.units:
            raise Refusal(f"fault {kind}", f"target {target!r} is not a unit (A or B)")
        if kind == "axis_drive_fault" and target not in st.axes.axes:
            raise Refusal(f"fault {kind}", f"target {target!r} is not an axis (x, y, z, a, b)")
        at = st.time_s if at_s is None else max(float(at_s), st.time_s)
        st.faults.append(fl.Fault(kind, at, target))
        st.emit("fault_scheduled", fault=kind, at_s=at, target=target)

    def apply(self, f: fl.Fault) -> None:
        """The fault ``f`` strikes now: the fiber breaks, a sensor fails, a spool jams, an
        input opens (input faults are detected their latency later)."""
        st = self.st
        f.applied = True
        lat = fl.detection_latency(f.kind, st.p.faults)
        if f.kind == "fiber_break":
            st.units[f.target].model.break_fiber()
        elif f.kind.startswith("load_cell_"):
            u = st.units[f.target]
            u.load_cell_fault = f.kind.removeprefix("load_cell_")
            u.stuck_value_g = units.n_to_gf(u.model.tension_N())
        elif f.kind == "dancer_end_stop":
            st.units[f.target].jammed = True
        elif f.kind == "detection_lost":
            st.wiring.jumper_ok[f.target] = False
            st.pending_detect.append((st.time_s + lat, f.kind, f.target, st.time_s))
        elif f.kind == "axis_drive_fault":
            st.axes[f.target].fault()
            st.pending_detect.append((st.time_s + lat, f.kind, f.target, st.time_s))
        elif f.kind == "emergency_stop":
            st.estop = True
            st.pending_detect.append((st.time_s + lat, f.kind, None, st.time_s))
        st.emit("fault_onset", fault=f.kind, target=f.target)
        st.reset_learning(f"fault {f.kind}")

    def clear(self) -> None:
        """Clear faults once the machine is at rest: splice the fiber, reset the load
        cells, free the jam, restore detection, release the e-stop. Axes that faulted
        or were disabled stay un-homed."""
        st = self.st
        for u in st.units.values():
            u.load_cell_fault = None
            u.jammed = False
            u.model.repair_fiber(units.gf_to_n(u.cal.off_dancer_bias_g) / 2.0)
        st.reset_learning("faults cleared")
        for ax in st.axes.axes.values():
            if ax.faulted:
                ax.faulted = False
            if not ax.enabled:
                ax.enable()
        st.wiring.jumper_ok = {n: True for n in UNIT_NAMES}
        st.faults = [f for f in st.faults if not f.applied]
        st.pending_detect.clear()
        st.monitor_runs.clear()
        st.estop = False
        st.fault = None
        st.emit("faults_cleared")

    # ---------------------------------------------------------------- detection
    def detect(self, blocks: dict, w: np.ndarray, m: int, readings: dict):
        """Earliest detection in this block of ``m`` periods: (period index, kind, target,
        onset time [s]) or None."""
        st = self.st
        fp = st.p.faults
        tp = st.p.tension
        best = None
        sample_dt = st.dt * st.decim

        def consider(k, kind, target, onset):
            nonlocal best
            k = min(max(k, 0), m)
            if best is None or k < best[0]:
                best = (k, kind, target, onset)

        for t_det, kind, target, onset in st.pending_detect:
            if t_det < st.time_s + m * st.dt:
                consider(int(math.ceil((t_det - st.time_s) / st.dt - 1e-9)), kind, target, onset)
        L = readings["idx"].shape[0]
        plant = st.unit_model.plant
        for name, b in blocks.items():
            meas = readings[name]["load_cell_g"]
            slack = meas < tp.min_tension_g
            if st.rotating(name):   # the eq.-5 residual: a lower slack level, and the collapse itself
                bound = fl.ride_residual_bound_g(readings["w_dps"], st.p.ride_load_cell, fp)
                slack = meas < tp.min_tension_g - bound
                lag = fl.collapse_lag(fp, sample_dt)
                key = (name, "collapse_history")
                drop, st.monitor_runs[key] = fl.collapse_mask(meas, st.monitor_runs.get(key, meas[:0]), lag,
                                                              fp.fiber_break_drop_g)
                slack = slack | drop
            checks = [
                ("load_cell_nan", np.isnan(meas), fp.detect_nan_s),
                ("load_cell_saturation", np.abs(meas) >= fp.load_cell_full_scale_g, fp.detect_saturation_s),
                ("load_cell_stuck", np.concatenate([[False], np.diff(meas) == 0.0]), fp.detect_stuck_s),
                ("fiber_break", slack, fp.detect_fiber_break_s),
                ("over_tension", meas > tp.max_tension_g, fp.detect_fiber_break_s),
                ("dancer_end_stop", (b.dancer_trace_m[:L] <= plant.travel_min + fl.END_STOP_MARGIN_M)
                 | (b.dancer_trace_m[:L] >= plant.travel_max - fl.END_STOP_MARGIN_M),
                 fp.detect_end_stop_s),
            ]
            for kind, mask, latency in checks:
                key = (name, kind)
                need = max(1, int(math.ceil(latency / sample_dt)))
                i, run = fl.first_run(mask, need, st.monitor_runs.get(key, 0))
                st.monitor_runs[key] = run
                if i >= 0:
                    onset_i = i - need + 1
                    onset = st.time_s + onset_i * sample_dt
                    consider((i + 1) * st.decim, kind, name, onset)
        return best

    # ---------------------------------------------------------------- reaction
    def react(self, kind: str, target: str | None, onset: float, w0: float, motion: "Motion", k: int,
              swept: float, label: str) -> None:
        """Bring the machine to its safe state after detecting ``kind`` (the shaft at ``w0``
        [rad/s], ``k`` periods and ``swept`` [rad] into the action ``label``); raise FaultStop."""
        st, stepper = self.st, self.stepper
        t_detect = st.time_s
        for f in st.faults:
            if f.applied and f.kind == kind:
                onset = min(onset, f.at_s) if kind in INPUT_FAULTS else onset
        # while the shaft decelerates, a unit whose brake is off holds its present tension
        # open loop (spool and dancer biases that balance it; no load cell needed); braking
        # it at once would let the fiber drawn during the stop slacken the spool side
        for u in st.units.values():
            if not u.settings.brake:
                e_s, e_d = u.model.holding_commands(False)
                u.settings = UnitSettings(brake=False, supply_bias_Nm=e_s, dancer_bias_N=e_d)
        # controlled stop of the shaft; the axes stop with it (wind) or at their own decel (move)
        stop = stepper.stop_profile(w0)
        axes_stop = 0.0
        if motion.kind == "wind":
            x_stop = motion.start["x"] + motion.x_per_rad * (swept + float(np.sum(stop)) * st.dt)
            st.axes["x"].set_commanded(x_stop)
            axes_stop = stop.shape[0] * st.dt
        elif motion.kind == "move" and motion.profile is not None:
            t_move = k * st.dt
            prof = motion.profile
            s_now = float(prof.position(t_move))
            v_now = float(prof.velocity(t_move))
            s_stop = min(1.0, s_now + v_now**2 / (2 * prof.accel)) if prof.accel > 0 else s_now
            axes_stop = v_now / prof.accel if prof.accel > 0 else 0.0
            for n, d in motion.deltas.items():
                if d != 0.0:
                    st.axes[n].set_commanded(motion.start[n] + d * s_stop)
        st.fault = {"kind": kind}   # monitors off while stopping
        stop_record = {n: [math.inf, -math.inf, "OFF", math.inf] for n in st.units}
        stepper.run_stop(stop, stop_record)
        st.shaft.speed = 0.0
        rest = max(axes_stop - stop.shape[0] * st.dt, 0.0) + st.p.faults.brake_engage_s
        # at rest: units OFF with their bias (brakes on)
        for name, u in st.units.items():
            old = u.state
            u.state = S.OFF
            u.settings = u.phases(S.OFF, st.channel_cal(name))[-1].settings
            if old != S.OFF:
                st.emit("tension_state", unit=name, old=old.value, new="OFF", forced_by=kind,
                        tension_g=units.n_to_gf(u.model.tension_N()))
        stepper.run_stop(np.zeros(n_periods(rest, st.dt)), stop_record)
        stepper.record(f"{label} (stop after {kind})", stop_record)
        if kind == "emergency_stop":
            for ax in st.axes.axes.values():
                ax.disable()
        t_safe = st.time_s
        sh_max = st.shaft.max_speed / st.shaft.max_accel
        ax_max = max(ax.max_speed / ax.max_accel for ax in st.axes.axes.values())
        bound = fl.safe_state_bound(kind, st.p.faults, sh_max, ax_max, st.dt * st.decim)
        injected = [f.at_s for f in st.faults if f.applied and f.kind == kind]
        report = {"kind": kind, "target": target, "action": label,
                  "injected_s": injected[-1] if injected else None, "onset_s": onset, "detected_s": t_detect,
                  "safe_s": t_safe, "time_to_safe_s": t_safe - onset, "bound_s": bound,
                  "within_bound": t_safe - onset <= bound + 1e-9,
                  "theta_deg": units.rad_to_deg(st.shaft.angle)}
        st.fault = report
        st.emit("fault", **{("fault" if k == "kind" else k): v for k, v in report.items()})
        st.emit("safe_state", fault=kind, shaft_dps=0.0, units={n: "OFF" for n in st.units},
                brakes_on=all(u.settings.brake for u in st.units.values()))
        raise FaultStop(report)

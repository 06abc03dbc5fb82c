"""The twin's stepper: everything advances together, block by block, between machine events.

:meth:`Stepper.advance` runs a sequence of commanded main-shaft rates [rad/s], one per
control period, in blocks of ``block_s``: at each block it applies the faults whose time
has come, advances both supply units' tension models (the paying unit takes the fiber at
the coil radius), has the monitors (:class:`~fogwind.machine.twin_monitors.FaultMonitor`)
look at the block's 500 Hz readings, and commits the block (time, shaft angle, signals).
On a detection it rolls the block back, re-runs it up to the detecting sample and hands
over to the fault reaction. After every committed block it asks the ``safe_point`` hook
whether to hold a wind (:func:`held_rates`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from fogwind import units
from fogwind.machine.axes import Trapezoid
from fogwind.machine.supply_unit import SupplyUnit
from fogwind.machine.twin_monitors import FaultMonitor
from fogwind.machine.twin_state import TwinState, n_periods
from fogwind.machine.unit_settings import UnitSettings
from fogwind.tension.control import fiber_acceleration_from_profile, fiber_acceleration_from_theta_command
from fogwind.tension.theta_feedforward import feedforward_from_theta_reference
from fogwind.tension.unit_model import SupplyUnitModel


@dataclass
class Motion:
    """What moves during an advance, so a fault can stop it where it is."""

    kind: str = "idle"                     # idle | move | wind
    start: dict[str, float] = field(default_factory=dict)
    deltas: dict[str, float] = field(default_factory=dict)
    profile: Trapezoid | None = None
    x_per_rad: float = 0.0                 # wind: x traverse per shaft radian [m/rad]
    hold_accel: float = 0.0                # wind: deceleration when held at a safe point [rad/s^2]
    held: bool = False                     # wind: the safe point asked to hold it (it ends early, at rest)


class Stepper:
    """Advances the machine in ``state`` (module docstring); its monitors are :attr:`monitor`."""

    def __init__(self, state: TwinState):
        self.st = state
        self.monitor = FaultMonitor(state, self)

    # ---------------------------------------------------------------- shaft rate sequences
    def shaft_hold(self, seconds: float) -> np.ndarray:
        """``seconds`` [s] of control periods at the shaft's present rate [rad/s]."""
        return np.full(n_periods(seconds, self.st.dt), self.st.shaft.speed)

    def stop_profile(self, w0: float) -> np.ndarray:
        """Rates [rad/s] that bring the shaft from ``w0`` to rest at its maximum deceleration."""
        n = n_periods(abs(w0) / self.st.shaft.max_accel, self.st.dt)
        return np.linspace(w0, 0.0, n + 1)[1:] if n > 0 else np.zeros(0)

    # ---------------------------------------------------------------- the time loop
    def advance(self, omega: np.ndarray, label: str, motion: Motion | None = None, monitors: bool = True) -> None:
        """Advance everything by ``len(omega)`` control periods at shaft rates ``omega`` [rad/s].

        Runs in blocks of ``block_s``; applies scheduled faults at their time, runs the
        monitors, and on a detection stops the machine (:meth:`FaultMonitor.react`, which
        raises :class:`~fogwind.machine.refusals.FaultStop`).
        """
        st = self.st
        motion = motion or Motion()
        n = omega.shape[0]
        chunk = max(st.decim, int(round(st.block_s / st.dt)) // st.decim * st.decim)
        record = {name: [math.inf, -math.inf, u.state.value, math.inf] for name, u in st.units.items()}
        pos = 0
        cum = 0.0
        while pos < n or (pos == n and st.faults_due_now()):
            for f in st.faults:
                if not f.applied and f.at_s <= st.time_s + 1e-12:
                    self.monitor.apply(f)
            if pos >= n:
                break
            m = min(chunk, n - pos)
            nxt = min((f.at_s for f in st.faults if not f.applied), default=math.inf)
            if nxt < st.time_s + m * st.dt:
                m = max(1, int(math.ceil((nxt - st.time_s) / st.dt - 1e-9)))
            w = omega[pos:pos + m]
            snaps = self.dynamics_snapshot()
            runs = dict(st.monitor_runs)
            blocks = self.run_block(w, motion.kind == "wind")
            readings = self.readings(blocks, w)
            hit = (self.monitor.detect(blocks, w, m, readings) if (monitors and st.powered and st.fault is None)
                   else None)
            if hit is not None:
                k, kind, target, onset = hit
                self.dynamics_restore(snaps)
                st.monitor_runs = runs
                if k > 0:
                    blocks = self.run_block(w[:k], motion.kind == "wind")
                    self.commit(blocks, w[:k], record)
                    cum += float(np.sum(w[:k])) * st.dt
                w_now = float(w[k - 1]) if k > 0 else (float(w[0]) if m else 0.0)
                self.record(label, record)
                self.monitor.react(kind, target, onset, w_now, motion, pos + k, cum, label)
                return
            self.commit(blocks, w, record, readings)
            cum += float(np.sum(w)) * st.dt
            pos += m
            if st.safe_point is not None and st.safe_point() and motion.kind == "wind" and pos < n:
                omega = held_rates(omega, pos, motion, st.dt)
                n = omega.shape[0]
        self.record(label, record)

    def dynamics_snapshot(self) -> dict:
        """Everything a block changes that a monitor's rollback must rewind exactly."""
        snap = {name: (u.model.snapshot(), u.disturbance.snapshot()) for name, u in self.st.units.items()}
        snap["theta_axis"] = None if self.st.theta_axis is None else self.st.theta_axis.snapshot()
        return snap

    def dynamics_restore(self, snap: dict) -> None:
        """Rewind what :meth:`dynamics_snapshot` took."""
        for name, u in self.st.units.items():
            u.model.restore(snap[name][0], keep_clock=False)
            u.disturbance.restore(snap[name][1])
        if self.st.theta_axis is not None:
            self.st.theta_axis.restore(snap["theta_axis"])

    # ---------------------------------------------------------------- one block
    def fiber_speed(self, name: str, omega: np.ndarray) -> np.ndarray:
        """Product-fiber speed [m/s] unit ``name`` pays out at shaft rates ``omega`` [rad/s]
        (the paying unit: ``coil radius x omega``; the others: 0)."""
        if name == self.st.active_unit():
            return self.st.shaft.coil_radius * omega
        return np.zeros_like(omega)

    def settings_of(self, u: SupplyUnit) -> UnitSettings:
        """The settings a unit's model runs (a jammed spool is as braked)."""
        return replace(u.settings, brake=True) if u.jammed else u.settings

    def run_block(self, w: np.ndarray, winding: bool = False) -> dict:
        """Advance both units by the block of commanded shaft rates ``w`` [rad/s].

        The product spool's actual motion is the theta axis's (when the model's machine
        disturbances are on); the active unit takes its fiber, its feedforward signal
        (the profile's acceleration, or the analog circuit's from the theta command), the
        shaft mode's motion of the fiber's end (real tension through the guide wheel) and
        its load cell's jog rings (``winding``: the traverse
        jogs once per revolution) and the product spool's actual angle and speed (what its
        learning controller, if it runs one, learns over); every load cell reads its rest
        noise, the carried unit's also the spinning shaft's vibration.
        """
        st = self.st
        dist = st.unit_model.disturbances
        theta = st.shaft.angle + np.cumsum(w) * st.dt - w * st.dt   # angle at each period's start
        if st.theta_axis is not None and w.shape[0]:
            actual, omega, command, mode_rate = st.theta_axis.advance(theta, w)
        else:
            actual, omega, command, mode_rate = theta, w, None, None
        # the product spool's surface moves with the axis and its shaft mode
        surface = omega if mode_rate is None else omega + mode_rate
        active = st.active_unit()
        out = {}
        for name, u in st.units.items():
            u.configure_channel(st.channel_cal(name))
            is_active = name == active
            fs = self.fiber_speed(name, surface)
            # the carried unit stands on the positioning system by the spinning shaft; a unit
            # riding a clamp or parked reads its rest noise (what the ride-break monitor's
            # thresholds are set for, faults.ride_noise_std_g)
            near = dist.enabled and u.coupled
            noise = u.disturbance.samples(omega, theta, spinning=near, jogging=near and is_active and winding)
            out[name] = u.model.advance(self.settings_of(u), fs, st.decim,
                                        ff=self.feedforward(fs, command, u.unit_model, w if is_active else None),
                                        disturbance=noise, theta=actual if is_active else None,
                                        omega=omega if is_active else None)
        return out

    def feedforward(self, fiber_speed: np.ndarray, command: np.ndarray | None, unit_model: SupplyUnitModel,
                    w_ref: np.ndarray | None = None) -> np.ndarray | None:
        """The feedforward signal [m/s^2] of a unit (running ``unit_model``) taking
        ``fiber_speed`` [m/s] (None: the model's software feedforward from the fiber speed
        itself); ``w_ref``: the shaft's commanded speed [rad/s] per period, for the
        feedforward from the speed profile and from the theta reference."""
        ffc = unit_model.controller.feedforward
        if ffc.source == "profile" and w_ref is not None and np.any(fiber_speed):
            # the speed profile the motion controller executes: the commanded rates, not the
            # axis's actual motion (whose shaft vibration a derivative would amplify)
            return fiber_acceleration_from_profile(self.st.shaft.coil_radius * w_ref, self.st.dt)
        if ffc.source == "theta_reference" and w_ref is not None and np.any(fiber_speed):
            return feedforward_from_theta_reference(w_ref, self.st.dt, self.st.shaft.coil_radius, unit_model.plant)
        if ffc.source != "theta_command" or command is None or not np.any(fiber_speed):
            return None
        ax = self.st.unit_model.disturbances.theta_axis
        return ffc.analog_gain * fiber_acceleration_from_theta_command(command, ax.inertia_kgm2, self.st.shaft.coil_radius)

    def measured(self, name: str, reading_N: np.ndarray, theta: np.ndarray, w_dps: np.ndarray) -> np.ndarray:
        """Unit ``name``'s load-cell reading [g] of ``reading_N`` [N] (a riding unit's eq.-5
        compensated at shaft angle ``theta`` [rad] and speed ``w_dps``)."""
        u = self.st.units[name]
        rotating = self.st.rotating(name)
        return u.measured_g(units.n_to_gf(reading_N), theta - math.pi / 2 if rotating else None,
                            w_dps if rotating else None)

    def signal_index(self, m: int) -> np.ndarray:
        """Indices in a block of ``m`` periods of the 500 Hz samples (global step multiples)."""
        return np.arange((-self.st.step) % self.st.decim, m, self.st.decim)

    def readings(self, blocks: dict, w: np.ndarray) -> dict:
        """The 500 Hz samples of a block as the sensors give them: ``idx`` (control periods
        into the block), ``theta`` and ``w_dps`` there, and per unit the true tension
        ``true_g`` (the load cell's segment), what the coil receives ``coil_g`` and the
        load cell ``load_cell_g`` (noise drawn once: the monitors and the signals see the
        same reading)."""
        ang = self.st.shaft.angle + np.cumsum(w) * self.st.dt
        idx = self.signal_index(w.shape[0])
        L = min([idx.shape[0]] + [b.trace_N.shape[0] for b in blocks.values()]
                + [b.meas_trace_N.shape[0] for b in blocks.values()])
        idx = idx[:L]
        theta, w_dps = ang[idx], units.rads_to_dps(w[idx])
        out = {"idx": idx, "theta": theta, "w_dps": w_dps, "end_angle": float(ang[-1]) if w.shape[0] else None}
        for name, b in blocks.items():
            tg = units.n_to_gf(b.trace_N[:L])
            coil = tg if b.coil_trace_N is None else units.n_to_gf(b.coil_trace_N[:L])
            out[name] = {"true_g": tg, "coil_g": coil, "load_cell_g": self.measured(name, b.meas_trace_N[:L], theta, w_dps)}
        return out

    def commit(self, blocks: dict, w: np.ndarray, record: dict, readings: dict | None = None) -> None:
        """Make a block happen: its tension extremes into ``record``, its signals to the
        signal sink, the shaft angle, machine time and the period counter forward."""
        st = self.st
        m = w.shape[0]
        for name, b in blocks.items():
            r = record[name]
            r[0] = min(r[0], units.n_to_gf(b.tension_min_N))
            r[1] = max(r[1], units.n_to_gf(b.tension_max_N))
            r[3] = min(r[3], units.n_to_gf(b.segment1_min_N))
        if m == 0:
            return
        if st.signal_sink is not None:
            rd = readings = readings if readings is not None else self.readings(blocks, w)
            idx = rd["idx"]
            L = idx.shape[0]
            sig = {"t_s": st.time_s + idx * st.dt, "theta_rad": rd["theta"], "shaft_dps": rd["w_dps"]}
            for name, b in blocks.items():
                sig[f"tension_{name}_g"] = rd[name]["true_g"]
                sig[f"coil_{name}_g"] = rd[name]["coil_g"]
                sig[f"load_cell_{name}_g"] = rd[name]["load_cell_g"]
                sig[f"dancer_{name}_mm"] = units.m_to_mm(b.dancer_trace_m[:L])
                spool = b.spool_trace_rads
                sig[f"spool_{name}_rads"] = spool[:L] if spool is not None else np.full(L, math.nan)
            st.signal_sink(sig)
        st.shaft.angle = (float(readings["end_angle"]) if readings is not None
                          else float(st.shaft.angle + np.cumsum(w)[-1] * st.dt))
        st.time_s += m * st.dt
        st.step += m

    def run_stop(self, omega: np.ndarray, record: dict) -> None:
        """Run and commit ``omega`` [rad/s] without monitors (the safe-state stop)."""
        if omega.shape[0] == 0:
            return
        blocks = self.run_block(omega)
        self.commit(blocks, omega, record)

    def record(self, label: str, record: dict) -> None:
        """Append each unit's tension extremes [g] of action ``label`` to the tension record."""
        for name, (lo, hi, state, lo1) in record.items():
            if math.isfinite(lo):
                self.st.tension_record.append({"action": label, "unit": name, "state": state,
                                               "state_after": self.st.units[name].state.value,
                                               "min_g": lo, "max_g": hi, "segment1_min_g": lo1})


def held_rates(omega: np.ndarray, pos: int, motion: Motion, dt: float) -> np.ndarray:
    """A wind's shaft rates [rad/s] held at period ``pos``: what ran, then a stop at the wind's
    acceleration (``motion.held`` set), unless the wind would end sooner by itself."""
    w0 = float(omega[pos - 1]) if pos > 0 else 0.0
    stop = np.linspace(w0, 0.0, n_periods(w0 / motion.hold_accel, dt) + 1)[1:] if motion.hold_accel > 0 else np.zeros(0)
    if motion.held or float(np.sum(omega[pos:])) <= float(np.sum(stop)):
        return omega
    motion.held = True
    return np.concatenate([omega[:pos], stop])

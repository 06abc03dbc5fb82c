"""The one place where machine states meet the tension dynamics.

:func:`state_phases` maps a tension-control state (thesis 3.4) to the controller
settings of the tension kernel, as a list of phases: an entry phase (dancer travel,
brake release) and the hold phase the state stays in (:mod:`fogwind.machine.unit_settings`).

A :class:`TensionModel` advances one unit's tension by a block of control periods
given the product-fiber velocity at each period. Two implementations:

* :class:`EquilibriumTension` (this module): each setting's static equilibrium
  (loop 2 on: the set tension; supply bias: the tension it pulls; dancer bias with
  the brake on: half the dancer force, plus the spring probe and end stops when fiber
  is drawn against the brake), approached with a first-order time constant. Fast,
  used for dry runs and whenever the compiled kernel is not installed.
* :class:`KernelTension`: the compiled closed loop of :mod:`fogwind.tension.kernel`
  (the default; :func:`make_tension_model`), with the unit's learning controller over
  turns when its controller set enables one (:mod:`fogwind.tension.learning`).

Learning control on the twin: the paying unit's blocks come with the shaft's actual angle
and speed (:meth:`TensionModel.advance` ``theta``/``omega``), and while loop 2 runs the
learner corrects its set point bin by bin (:func:`~fogwind.tension.learning_loop.step_with_learning`,
the scenario runner's own). What repeats is learned at one layer, path and state: the twin
calls :meth:`TensionModel.reset_learning` at a change of the coil build (a layer), of the
mounted spool, of the unit's tension state, coupling or clamp (a swap), of its set point,
at a fiber break or splice and at a controller switch; the learner itself clears a bin
whose speed changed and applies nothing below its ``min_speed_dps``. The memory is part
of :meth:`TensionModel.snapshot` (a monitor's rollback, a checkpoint, ``--resume``).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from typing import Protocol

import numpy as np
from numba import njit

from fogwind import units
from fogwind.errors import DivergenceError
from fogwind.machine.params import TensionParams, UnitCalibration
from fogwind.machine.ride_approach import ride_active_phases
from fogwind.machine.tension_states import TensionState
from fogwind.machine.unit_settings import Phase, UnitSettings
from fogwind.tension.plant import P_C2, P_C3, P_K2, P_K3, PlantParams, segment_tensions
from fogwind.tension.unit_model import SupplyUnitModel

S = TensionState

#: compression of the spring probe a probe pull leaves the dancer resting with [N]
RIDE_PROBE_MARGIN_N = units.gf_to_n(2.0)
#: ``dancer_set_m`` marker: ramp the loop-1 set point from where the dancer is to 0
#: over the phase (the servo lowers the dancer; no step for loop 1 to kick the spool)
SERVO_RAMP = float("nan")
SERVO_RAMP_STEPS = 20


def state_phases(state: TensionState, cal: UnitCalibration, tension: TensionParams, plant: PlantParams,
                 *, set_tension_g: float | None = None, ride_command_g: float | None = None,
                 feedforward: bool = False, held_bias_N: float = 0.0, ride_approach=None) -> list[Phase]:
    """Kernel settings that realise ``state`` with the calibration ``cal`` of a channel.

    ``plant``: the unit model's plant (supply radius, spring probe). ``cal`` is the
    calibration of the CONTROL CHANNEL the unit is wired to (its own on a
    correct wiring; the other unit's when wired wrongly). ``ride_command_g`` is the
    calibrated open-loop dancer tension command of RIDE_ACTIVE (default: the ride set
    tension). ``held_bias_N`` is the dancer bias in force before the change: OFF keeps
    it if it is above the small OFF bias (dropping it with the brake on would let the
    spring probe pull the dancer into its top stop). ``ride_approach``: the
    ``[ride_calibration]`` parameters, how RIDE_ACTIVE applies its command
    (:func:`~fogwind.machine.ride_approach.ride_active_phases`; None: a plain step).
    """
    g = units.gf_to_n
    off_bias = g(cal.off_dancer_bias_g)
    ride_set = g(ride_command_g if ride_command_g is not None else tension.ride_tension_g)
    settle = tension.settle_s
    if state == S.OFF:
        return [Phase(UnitSettings(brake=True, dancer_bias_N=max(off_bias, held_bias_N)), None)]
    if state == S.PASSIVE:
        passive = _probe_pull(g(cal.passive_tension_g), off_bias, plant)
        return [Phase(passive, settle, ramp=True), Phase(passive, None)]
    if state == S.ACTIVE:
        t_set = g(set_tension_g if set_tension_g is not None else tension.set_tension_g)
        lower = _balanced_lowering(t_set, plant)
        # the spool keeps the holding torque as a bias, so loop 1 starts from the right
        # command instead of winding its integrator up (segment 1 would go slack)
        loops = UnitSettings(loop1=True, loop2=True, brake=False, supply_bias_Nm=lower.supply_bias_Nm,
                             tension_set_N=t_set, feedforward=feedforward)
        ramp = replace(loops, dancer_set_m=SERVO_RAMP)
        return [Phase(lower, settle, ramp=True), Phase(ramp, settle), Phase(loops, None)]
    if state == S.RIDE:
        up = _probe_pull(g(cal.ride_spring_tension_g), off_bias, plant)
        return [Phase(up, settle, ramp=True), Phase(replace(up, brake=True, supply_bias_Nm=0.0), None)]
    if state == S.RIDE_PREP:
        lower = _balanced_lowering(ride_set, plant)
        # both loops (as in ACTIVE, at the ride tension) bring the dancer to horizontal;
        # loop 1 alone rings on this plant
        servo = UnitSettings(loop1=True, loop2=True, brake=False, supply_bias_Nm=lower.supply_bias_Nm,
                             tension_set_N=ride_set, dancer_set_m=SERVO_RAMP)
        return [Phase(lower, settle, ramp=True), Phase(servo, settle),
                Phase(replace(lower, brake=True, supply_bias_Nm=0.0), None)]
    if state == S.RIDE_ACTIVE:
        if ride_approach is not None:
            return ride_active_phases(units.n_to_gf(ride_set), ride_approach, cal.off_dancer_bias_g / 2.0)
        hold = UnitSettings(brake=True, dancer_bias_N=2.0 * ride_set)
        return [Phase(hold, settle), Phase(hold, None)]
    raise ValueError(state)  # pragma: no cover


def _probe_pull(tension_N: float, off_bias_N: float, plant: PlantParams) -> UnitSettings:
    """Brake off, loops off: the spool pulls back with ``tension_N``; the dancer motor
    carries what the spring probe does not, so the dancer rests just on the probe
    (``RIDE_PROBE_MARGIN_N`` of probe compression), inside its travel."""
    bias = max(off_bias_N, 2.0 * tension_N - plant.probe_preload_N - RIDE_PROBE_MARGIN_N)
    return UnitSettings(brake=False, supply_bias_Nm=-tension_N * plant.r_s, dancer_bias_N=bias)


def _balanced_lowering(tension_N: float, plant: PlantParams) -> UnitSettings:
    """Brake off, loops off: the spool pulls back with ``tension_N`` and the dancer motor
    pushes with twice that, so the dancer leaves the spring probe and comes to rest
    near horizontal at ``tension_N`` (no servo transient: the kernel's loops started
    from the probe ring into the end stops)."""
    return UnitSettings(brake=False, supply_bias_Nm=-tension_N * plant.r_s, dancer_bias_N=2.0 * tension_N)


def expand_phase(phase: Phase, hold: tuple[float, float], dancer_now_m: float) -> list[Phase]:
    """The steps the twin runs for ``phase``.

    A ramped phase becomes :data:`SERVO_RAMP_STEPS` steps with the biases interpolated
    from ``hold`` = (supply torque [N m], dancer force [N]) that hold the unit where it
    is (:meth:`TensionModel.holding_commands`); a :data:`SERVO_RAMP` set point becomes
    steps taking loop 1's set point from ``dancer_now_m`` to horizontal; anything else
    is returned as it is.
    """
    s = phase.settings
    n = SERVO_RAMP_STEPS
    dt = (phase.duration_s or 0.0) / n
    if phase.ramp:
        e_s, e_d = hold
        return [Phase(replace(s, supply_bias_Nm=e_s + (s.supply_bias_Nm - e_s) * k / n,
                              dancer_bias_N=e_d + (s.dancer_bias_N - e_d) * k / n), dt)
                for k in range(1, n + 1)]
    if np.isnan(s.dancer_set_m):
        return [Phase(replace(s, dancer_set_m=dancer_now_m * (1.0 - k / n)), dt) for k in range(1, n + 1)]
    return [phase]


@dataclass
class Block:
    """What a block of control periods produced (SI)."""

    tension_min_N: float
    tension_max_N: float
    tension_last_N: float
    dancer_last_m: float
    trace_N: np.ndarray          # decimated true tension
    dancer_trace_m: np.ndarray   # decimated dancer position
    segment1_min_N: float = float("inf")   # lowest tension of the spool-to-dancer segment
    spool_trace_rads: np.ndarray | None = None   # decimated supply-spool speed (payout positive)
    meas_trace_N: np.ndarray | None = None   # decimated load-cell reading as loop 2 sees it (compensated)
    coil_trace_N: np.ndarray | None = None   # decimated tension the coil receives (segment 3; None: trace_N)


class TensionModel(Protocol):
    """Advances one unit's tension dynamics in blocks."""

    def advance(self, settings: UnitSettings, fiber_speed: np.ndarray, decimation: int, *,
                ff: np.ndarray | None = None, disturbance: np.ndarray | None = None,
                theta: np.ndarray | None = None, omega: np.ndarray | None = None) -> Block:
        """Advance by ``len(fiber_speed)`` control periods with ``settings``, the product fiber drawn at
        ``fiber_speed`` [m/s]; ``decimation``: control periods per traced sample; ``ff``: the
        feedforward signal [m/s^2] (None: from ``fiber_speed``); ``disturbance``: what the load cell
        adds [N]; ``theta`` [rad] and ``omega`` [rad/s]: the product spool's angle and speed per
        period, given for the paying unit (what a learning controller learns over; None: no learning)."""

    def reset_learning(self) -> dict | None:
        """Clear a learning controller's memory (what repeated no longer will): what it held
        (``turns`` learned, ``max_correction_g``), or None if it held nothing."""

    def switch_controller(self, unit_model: SupplyUnitModel) -> None:
        """Run ``unit_model``'s controller set from the next block, the physical state kept
        (``unit_model`` differs from the present one in its controller only)."""

    def tension_N(self) -> float:
        """Fiber tension now [N] (the product-side segment's)."""

    def dancer_m(self) -> float:
        """Dancer position now [m] (0 = horizontal, down positive)."""

    broken: bool

    def break_fiber(self) -> None:
        """The fiber breaks: no tension from now on."""

    def holding_commands(self, braked: bool) -> tuple[float, float]:
        """(supply torque [N m], dancer force [N]) that hold the unit where it is, brake on (``braked``) or
        off."""

    def repair_fiber(self, tension_N: float) -> None:
        """The fiber is spliced and pulled taut at ``tension_N`` [N]."""

    def configure(self, gains: dict[str, float], comp_error_N: float = 0.0) -> None:
        """Use the loop gains ``gains`` (``loop1_kp`` ...) and a load-cell compensation error
        ``comp_error_N`` [N]."""

    def snapshot(self) -> dict:
        """The model's state as JSON-able data."""

    def restore(self, snap: dict, keep_clock: bool = True) -> None:
        """Put the model back into a :meth:`snapshot` (``keep_clock``: keep the period counter)."""

    def set_clock(self, step: int) -> None:
        """Set the control-period counter (the 500 Hz sample grid) to ``step``."""


@njit(cache=True)
def _equilibrium_tension(x_d, brake, loop1, loop2, bias_s, bias_d, t_set, g):
    """Static tension [N] at dancer position ``x_d`` for the given settings.

    ``g = (probe position, probe preload, probe stiffness, upper end stop, fiber stiffness,
    supply radius)`` of the unit model's plant. Brake off, supply servo off: the spool's
    bias torque sets the tension. Brake on (spool held, loop length fixed): half the
    dancer force (motor bias, or twice the set tension while loop 2 holds it) plus the
    spring probe above the probe position and the fiber itself stretching once the
    dancer is against its top stop.
    """
    x_probe, f_probe, k_probe, x_min, k_fiber, r_s = g
    if brake < 0.5:
        if loop2 > 0.5:
            return t_set
        if loop1 < 0.5:
            pull = -bias_s / r_s
            return pull if pull > 0.0 else 0.0
    f = 2.0 * t_set if loop2 > 0.5 else bias_d
    if x_d < x_probe:
        f += f_probe + k_probe * (x_probe - x_d)
    t = 0.5 * f
    if x_d < x_min:  # against the top stop: the fiber itself stretches
        t += k_fiber * 2.0 * (x_min - x_d)
    return t


@njit(cache=True)
def _equilibrium_block(state, fiber_speed, dt, tau, brake, loop1, loop2, bias_s, bias_d, t_set,
                       x_target, decim, trace, dtrace, g):
    """Advance ``state = [tension_N, x_d, broken, step]``; returns (min, max, rows).

    Rows are recorded at global step multiples of ``decim`` (as the kernel does)."""
    t = state[0]
    x = state[1]
    broken = state[2] > 0.5
    step0 = int(state[3])
    a = dt / (tau + dt)
    t_min = 1e300
    t_max = -1e300
    rows = 0
    for i in range(fiber_speed.shape[0]):
        if brake > 0.5:
            # spool held, fixed loop length: fiber taken by the product spool lifts the dancer
            x -= 0.5 * fiber_speed[i] * dt
        else:
            x += (x_target - x) * a
        teq = 0.0 if broken else _equilibrium_tension(x, brake, loop1, loop2, bias_s, bias_d, t_set, g)
        t += (teq - t) * a
        if broken:
            t = 0.0
        if t < t_min:
            t_min = t
        if t > t_max:
            t_max = t
        if (step0 + i) % decim == 0:
            trace[rows] = t
            dtrace[rows] = x
            rows += 1
    state[0] = t
    state[1] = x
    state[3] = step0 + fiber_speed.shape[0]
    return t_min, t_max, rows


class EquilibriumTension(TensionModel):
    """Quasi-static tension model of one unit (see module docstring), on the geometry and
    fiber stiffness of the unit model's plant.

    State: ``[tension_N, dancer_position_m, fiber_broken, step]``.
    """

    def __init__(self, unit_model: SupplyUnitModel, tension: TensionParams, tension_N: float, dancer_m: float = 0.0):
        pl = unit_model.plant
        self.plant = pl
        self.dt = tension.control_period_s
        self.tau = tension.time_constant_s
        self.geometry = (pl.probe_position, pl.probe_preload_N, pl.probe_stiffness, pl.travel_min,
                         0.5 * (pl.k1 + pl.k2), pl.r_s)
        self.state = np.array([tension_N, dancer_m, 0.0, 0.0])
        self.comp_error_N = 0.0

    def advance(self, settings: UnitSettings, fiber_speed: np.ndarray, decimation: int = 2, *,
                ff: np.ndarray | None = None, disturbance: np.ndarray | None = None,
                theta: np.ndarray | None = None, omega: np.ndarray | None = None) -> Block:
        """``ff``, ``theta`` and ``omega`` are accepted for the kernel's signature (no feedforward
        transient, no learning here); ``disturbance`` [N] per period adds to the load-cell
        reading of the rows."""
        fs = np.ascontiguousarray(fiber_speed, dtype=float)
        n = fs.shape[0]
        rows_max = n // max(decimation, 1) + 1
        trace = np.empty(rows_max)
        dtrace = np.empty(rows_max)
        s = settings
        x_target = self._dancer_target(s)
        if n == 0:
            t = float(self.state[0])
            return Block(t, t, t, float(self.state[1]), trace[:0], dtrace[:0], spool_trace_rads=trace[:0],
                         meas_trace_N=trace[:0])
        step0 = int(self.state[3])
        t_min, t_max, rows = _equilibrium_block(
            self.state, fs, self.dt, self.tau, float(s.brake), float(s.loop1), float(s.loop2),
            s.supply_bias_Nm, s.dancer_bias_N, s.tension_set_N - self.comp_error_N, x_target, max(decimation, 1), trace,
            dtrace, self.geometry)
        # the spool pays out what the product spool takes unless it is braked (quasi-static)
        first = (-step0) % max(decimation, 1)
        spool = np.zeros(rows) if s.brake else fs[first::max(decimation, 1)][:rows] / self.plant.r_s
        meas = trace[:rows] + self.comp_error_N
        if disturbance is not None:
            meas = meas + np.asarray(disturbance, dtype=float)[first::max(decimation, 1)][:rows]
        return Block(t_min, t_max, float(self.state[0]), float(self.state[1]), trace[:rows], dtrace[:rows], t_min,
                     spool, meas)

    def _dancer_target(self, s: UnitSettings) -> float:
        pl = self.plant
        if s.loop1:
            return s.dancer_set_m
        if not s.brake:
            net_up = -2.0 * s.supply_bias_Nm / pl.r_s - s.dancer_bias_N
            if net_up <= 1e-9:       # balanced: the dancer settles at horizontal
                return 0.0
            # the spool pulls the dancer up against the spring probe
            return pl.probe_position - max(0.0, (net_up - pl.probe_preload_N) / pl.probe_stiffness)
        return float(self.state[1])

    def tension_N(self) -> float:
        return float(self.state[0])

    def dancer_m(self) -> float:
        return float(self.state[1])

    @property
    def broken(self) -> bool:
        """The fiber has parted (until :meth:`repair_fiber`)."""
        return bool(self.state[2] > 0.5)

    def break_fiber(self) -> None:
        self.state[2] = 1.0

    def holding_commands(self, braked: bool) -> tuple[float, float]:
        """(supply torque [N m], dancer force [N]) that hold the present tension."""
        t = float(self.state[0])
        return -t * self.plant.r_s, 2.0 * t

    def configure(self, gains: dict[str, float], comp_error_N: float = 0.0) -> None:
        """Gains do not enter the equilibrium; a compensation error shifts what loop 2 holds."""
        self.comp_error_N = float(comp_error_N)

    def reset_learning(self) -> dict | None:
        """Nothing is learned in the equilibrium."""
        return None

    def switch_controller(self, unit_model: SupplyUnitModel) -> None:
        """The controller does not enter the equilibrium (its plant is the same)."""

    def repair_fiber(self, tension_N: float) -> None:
        """After a splice: fiber whole again at ``tension_N`` (no-op when not broken)."""
        if self.state[2] > 0.5:
            self.state[:3] = (tension_N, 0.0, 0.0)

    def snapshot(self) -> dict:
        return {"model": "equilibrium", "state": self.state.tolist()}

    def restore(self, snap: dict, keep_clock: bool = True) -> None:
        step = self.state[3]
        self.state = np.array(snap["state"], dtype=float)
        if keep_clock:
            self.state[3] = step

    def set_clock(self, step: int) -> None:
        """Set the control-period counter (which periods are sampled at 500 Hz)."""
        self.state[3] = float(step)


#: a braked, stuck unit whose pulley turns slower than this is at rest [rad/s]: what is left
#: of its ring-down moves the fiber by less than 1e-11 m/s (0.1 ng of tension through the path)
AT_REST_PULLEY_RADPS = 1e-9


class KernelTension(TensionModel):
    """One unit's closed loop on the compiled tension kernel (:mod:`fogwind.tension.kernel`).

    Everything comes from the injected :class:`~fogwind.tension.unit_model.SupplyUnitModel`:
    plant, loop structure and gains (per-unit overrides by :meth:`configure`), sensors, and
    the model's own load-cell noise when its ``[noise]`` is enabled. The machine's
    disturbances (the product spool's actual motion, the analog feedforward's signal, the
    load cell's measured disturbance) come from the twin with each block
    (:meth:`advance`). Divergence raises :class:`~fogwind.errors.DivergenceError` naming
    the step.
    """

    def __init__(self, unit_model: SupplyUnitModel, tension_N: float, seed: int = 0, dancer_m: float = 0.0):
        from fogwind.tension import kernel as K

        self.K = K
        self.unit_model = unit_model
        self.plant = unit_model.plant
        self.base = unit_model.controller
        self.learner = _learner_of(unit_model)
        self.p_nominal = self.plant.to_array()
        self.p = self.p_nominal.copy()
        self.dt = self.base.dt
        self.noise = unit_model.noise.stream(self.dt, seed) if unit_model.noise.enabled else None
        self.x = K.initial_state(self.plant, tension_N, 0.0, gain1=self.base.gain1)
        self.x[K.K_XD] = dancer_m
        self.broken = False
        self.comp_error_N = 0.0
        self._gains: dict[str, float] | None = None
        self._c = None
        self._c_decim = 0
        self._flags: dict[UnitSettings, np.ndarray] = {}
        self._last_settings: UnitSettings | None = None
        self.configure({})

    def configure(self, gains: dict[str, float], comp_error_N: float = 0.0) -> None:
        """Per-unit loop gains over the model's (``loop1_kp`` ... ``loop2_kd``, any subset)
        and the load-cell compensation error [N]."""
        self.comp_error_N = float(comp_error_N)
        if gains == self._gains and self._c is not None:
            return
        self._gains = dict(gains)
        self.cfg = self.unit_model.with_gains(gains).controller
        self._c = None

    def switch_controller(self, unit_model: SupplyUnitModel) -> None:
        """Run ``unit_model``'s controller set from the next block: the state vector (the
        plant's, and the loops' memories, which the kernel clears while a loop is off) and
        the noise stream are kept; a learning set starts from an empty memory."""
        if unit_model.plant != self.plant:
            raise ValueError("switch_controller: the unit model's plant differs (only the controller may change)")
        self.unit_model = unit_model
        self.base = unit_model.controller
        self.learner = _learner_of(unit_model)
        gains, self._gains = self._gains or {}, None
        self.configure(gains, self.comp_error_N)

    def reset_learning(self) -> dict | None:
        """Clear the learning controller's memory (no-op without one): what it held
        (``turns`` learned since its last reset, ``max_correction_g``), or None."""
        lr = self.learner
        if lr is None or not lr.learned:
            return None
        held = {"turns": lr.turns, "max_correction_g": units.n_to_gf(float(np.abs(lr.u).max()))}
        lr.reset()
        return held

    def _controller(self, decimation: int) -> np.ndarray:
        if self._c is None or self._c_decim != decimation:
            s = self.unit_model.sensors
            self._c = self.K.controller_array(self.cfg, self.plant, tension_limit_N=2.0, decimation=decimation,
                                              daq_lsb_N=s.daq_lsb_N(), daq_range_N=s.daq_range_N(),
                                              encoder_lsb_m=s.encoder_lsb_m(self.plant.arm_length))
            self._c_decim = decimation
        return self._c

    def advance(self, settings: UnitSettings, fiber_speed: np.ndarray, decimation: int = 2, *,
                ff: np.ndarray | None = None, disturbance: np.ndarray | None = None,
                theta: np.ndarray | None = None, omega: np.ndarray | None = None) -> Block:
        """Advance by ``len(fiber_speed)`` control periods at product fiber speed
        ``fiber_speed`` [m/s]. ``ff``: the feedforward signal (estimated fiber
        acceleration [m/s^2]; default: from ``fiber_speed``, the software feedforward);
        ``disturbance``: what the load cell adds to the tension [N] (default none);
        ``theta`` [rad], ``omega`` [rad/s]: the product spool's angle and speed per period
        (the paying unit's; with a learning controller and loop 2 on, it learns over them)."""
        from fogwind.tension.control import fiber_acceleration_from_profile

        K = self.K
        fs = np.ascontiguousarray(fiber_speed, dtype=float)
        n = fs.shape[0]
        if n == 0:
            t = self.tension_N()
            e = np.zeros(0)
            return Block(t, t, t, self.dancer_m(), e, e, spool_trace_rads=e, meas_trace_N=e)
        flags = self._flags.get(settings)
        if flags is None:
            flags = self._flags[settings] = K.settings_array(**settings.as_kwargs())
        if not settings.feedforward:
            ff = np.zeros(n)
        elif ff is None:
            ff = fiber_acceleration_from_profile(fs, self.dt)
        noise = np.full(n, self.comp_error_N)
        if self.noise is not None:
            noise += self.noise.samples(n)
        if disturbance is not None:
            noise += disturbance
        if self._at_rest(settings, fs):
            return self._hold(n, decimation, noise)
        self._last_settings = settings
        c = self._controller(decimation)
        out = K.output_buffer(n, decimation)
        step0 = self.x[K.K_STEP]
        ff = np.ascontiguousarray(ff, dtype=float)
        if self.learner is not None and settings.loop2 and theta is not None and omega is not None:
            from fogwind.tension.learning_loop import step_with_learning

            rows, diverged, _ = step_with_learning(self.learner, self.x, self.p, c, flags, fs, ff, noise, out,
                                                   theta, omega, self.dt)
        else:
            rows, diverged = K.step_closed_loop(self.x, self.p, c, flags, fs, ff, noise, out)
        if diverged >= 0:
            raise DivergenceError(f"tension kernel diverged at step {int(step0) + diverged + 1} "
                                  "(tension, spool speed or dancer travel out of range; check the gains)")
        # rows are sampled before each step; min/max also see the state after the last step
        trace = out[:rows, K.O_TTRUE]
        dtrace = out[:rows, K.O_XD]
        t_end = self.tension_N()
        lo = min(float(trace.min()), t_end) if rows else t_end
        hi = max(float(trace.max()), t_end) if rows else t_end
        t1 = float(out[:rows, K.O_T1].min()) if rows else lo
        return Block(lo, hi, t_end, self.dancer_m(), trace, dtrace, t1, out[:rows, K.O_WS], out[:rows, K.O_TMEAS],
                     out[:rows, K.O_TCOIL])

    def _at_rest(self, settings: UnitSettings, fiber_speed: np.ndarray) -> bool:
        """The unit is at a fixed point the block cannot leave: both loops off (nothing
        reads the load cell), brake on, no fiber drawn, the settings those of the last
        block, and every momentum exactly zero with the dancer stuck (a riding or parked
        unit, most of a wind). Its block is then :meth:`_hold`, not the kernel."""
        K, x = self.K, self.x
        return (not settings.loop1 and not settings.loop2 and settings.brake and not self.broken
                and settings == self._last_settings and not np.any(fiber_speed)
                and x[K.K_PRS] == 0.0 and x[K.K_PLD] == 0.0 and x[K.K_FMODE] == K.pl.FRICTION_STICK
                and abs(x[K.K_PRD]) < AT_REST_PULLEY_RADPS * self.plant.J_d)

    def _hold(self, n: int, decimation: int, noise: np.ndarray) -> Block:
        """A block at a fixed point: the state stays, the load cell reads the tension plus
        ``noise``, quantized and clipped as the kernel's DAQ does."""
        K = self.K
        s = self.unit_model.sensors
        step0 = int(self.x[K.K_STEP])
        first = (-step0) % decimation
        t_true = self.tension_N()
        meas = t_true + noise
        lsb, full = s.daq_lsb_N(), s.daq_range_N()
        if lsb > 0.0:
            meas = lsb * np.floor(meas / lsb + 0.5)
        if full > 0.0:
            meas = np.clip(meas, -full, full)
        rows = meas[first::decimation]
        self.x[K.K_PRD] = 0.0   # what is left of the pulley's ring-down: the fixed point itself
        self.x[K.K_STEP] = step0 + n
        self.x[K.K_TMEAS] = meas[-1]
        m = rows.shape[0]
        t1 = self._tensions()[0]
        return Block(t_true, t_true, t_true, self.dancer_m(), np.full(m, t_true), np.full(m, self.dancer_m()), t1,
                     np.zeros(m), rows)

    def holding_commands(self, braked: bool) -> tuple[float, float]:
        """(supply torque [N m], dancer force [N]) that balance the unit as it is: the
        spool torque that holds segment 1 and the dancer force that carries both
        segments (the last commands themselves carry the loops' transients)."""
        t1, t2 = self._tensions()
        return -t1 * self.plant.r_s, t1 + t2

    def _tensions(self) -> tuple[float, float]:
        """(spool side, load-cell side) tension of the state now [N], the fiber at rest."""
        t1, t2 = segment_tensions(self.x[:8], 0.0, 0.0, self.p)
        return float(t1), float(t2)

    def tension_N(self) -> float:
        return self._tensions()[1]

    def dancer_m(self) -> float:
        return float(self.x[self.K.K_XD])

    def break_fiber(self) -> None:
        """The fiber parts at the load cell: segment 2, and segment 3 on to the coil, carry
        nothing from now on."""
        self.broken = True
        self._cut(self.p)

    @staticmethod
    def _cut(p: np.ndarray) -> None:
        """The plant array of a fiber parted at the load cell: both segments there slack."""
        p[P_K2] = p[P_C2] = 0.0
        p[P_K3] = p[P_C3] = 0.0

    def repair_fiber(self, tension_N: float) -> None:
        if self.broken:
            self.broken = False
            self.p = self.p_nominal.copy()
            step = self.x[self.K.K_STEP]
            self.x = self.K.initial_state(self.plant, tension_N, 0.0, gain1=self.base.gain1)
            self.x[self.K.K_STEP] = step

    def snapshot(self) -> dict:
        snap = {"model": "kernel", "state": self.x.tolist(), "broken": self.broken}
        if self.noise is not None:
            snap["noise"] = self.noise.snapshot()
        if self.learner is not None:
            snap["learner"] = self.learner.snapshot()
        return snap

    def restore(self, snap: dict, keep_clock: bool = True) -> None:
        """Back to a snapshot's physical state. ``keep_clock``: the step counter keeps
        running (resuming from a checkpoint: time goes on); False: an exact rewind."""
        step = self.x[self.K.K_STEP]
        self.x = np.array(snap["state"], dtype=float)
        if keep_clock:
            self.x[self.K.K_STEP] = step
        self._last_settings = None   # the next block runs the kernel
        self.broken = bool(snap.get("broken", False))
        self.p = self.p_nominal.copy()
        if self.broken:
            self._cut(self.p)
        if self.noise is not None and "noise" in snap:
            self.noise.restore(snap["noise"])
        if self.learner is not None:
            if "learner" in snap:
                self.learner.restore(snap["learner"])
            else:   # a snapshot taken before this controller set ran: nothing learned then
                self.learner.reset()

    def set_clock(self, step: int) -> None:
        """Set the kernel's step counter (which periods are sampled at 500 Hz)."""
        self.x[self.K.K_STEP] = float(step)


def _learner_of(unit_model: SupplyUnitModel):
    """The learning controller of ``unit_model``'s controller set, or None when it has none."""
    from fogwind.tension.learning import RepetitiveLearner

    cfg = unit_model.controller.learning
    return RepetitiveLearner(cfg) if cfg.enabled else None


def make_tension_model(unit_model: SupplyUnitModel, tension: TensionParams, tension_N: float, dancer_m: float = 0.0,
                       *, kind: str = "kernel", seed: int = 0) -> TensionModel:
    """The tension model of one unit on ``unit_model``: ``"kernel"`` (default) or ``"equilibrium"``."""
    if kind == "kernel":
        return KernelTension(unit_model, tension_N, seed=seed, dancer_m=dancer_m)
    if kind == "equilibrium":
        return EquilibriumTension(unit_model, tension, tension_N, dancer_m)
    raise ValueError(f"unknown tension model {kind!r} (kernel, equilibrium)")

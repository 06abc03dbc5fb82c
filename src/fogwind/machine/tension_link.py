"""The one place where machine states meet the tension dynamics.

:func:`state_phases` maps a tension-control state (thesis 3.4) to the controller
settings of the tension kernel, as a list of phases: an entry phase (dancer travel,
brake release) and the hold phase the state stays in. :class:`UnitSettings` has the
same fields as the keyword arguments of the kernel's ``settings_array``.

A :class:`TensionModel` advances one unit's tension by a block of control periods
given the product-fiber velocity at each period. Two implementations:

* :class:`EquilibriumTension` (this module): each setting's static equilibrium
  (loop 2 on: the set tension; supply bias: the tension it pulls; dancer bias with
  the brake on: half the dancer force, plus the spring probe and end stops when fiber
  is drawn against the brake), approached with a first-order time constant. Fast,
  used for dry runs and whenever the compiled kernel is not installed.
* the tension kernel of :mod:`fogwind.tension.kernel`, when present
  (:func:`make_tension_model` picks it).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Protocol

import numpy as np
from numba import njit

from fogwind import units
from fogwind.machine.params import TensionParams, UnitCalibration
from fogwind.machine.tension_states import TensionState

S = TensionState

# Dancer geometry of the twin (positions down-positive, 0 = horizontal) used by the
# equilibrium model; the kernel carries its own (tension/data/supply_unit.toml).
PROBE_POSITION_M = -6e-3
TRAVEL_MIN_M = -8e-3
TRAVEL_MAX_M = 8e-3
PROBE_PRELOAD_N = units.gf_to_n(20.0)
PROBE_STIFFNESS_N_M = 50.0
FIBER_STIFFNESS_N_M = 12.57
SUPPLY_RADIUS_M = units.in_to_m(0.81)
RIDE_PROBE_MARGIN_N = units.gf_to_n(2.0)


@dataclass(frozen=True)
class UnitSettings:
    """Controller settings of one supply unit (the kernel's ``flags``), SI."""

    loop1: bool = False
    loop2: bool = False
    brake: bool = True
    supply_bias_Nm: float = 0.0
    dancer_bias_N: float = 0.0
    tension_set_N: float = 0.0
    feedforward: bool = False
    dancer_set_m: float = 0.0

    def as_kwargs(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Phase:
    """Settings held for ``duration_s`` (``None``: until the next state change)."""

    settings: UnitSettings
    duration_s: float | None


def state_phases(state: TensionState, cal: UnitCalibration, tension: TensionParams,
                 *, set_tension_g: float | None = None, ride_command_g: float | None = None,
                 feedforward: bool = False) -> list[Phase]:
    """Kernel settings that realise ``state`` with the calibration ``cal`` of a channel.

    ``cal`` is the calibration of the CONTROL CHANNEL the unit is wired to (its own on a
    correct wiring; the other unit's when wired wrongly). ``ride_command_g`` is the
    calibrated open-loop dancer tension command of RIDE_ACTIVE (default: the ride set
    tension).
    """
    g = units.gf_to_n
    off_bias = g(cal.off_dancer_bias_g)
    ride_set = g(ride_command_g if ride_command_g is not None else tension.ride_tension_g)
    settle = tension.settle_s
    if state == S.OFF:
        return [Phase(UnitSettings(brake=True, dancer_bias_N=off_bias), None)]
    if state == S.PASSIVE:
        pull = -g(cal.passive_tension_g) * SUPPLY_RADIUS_M
        return [Phase(UnitSettings(brake=False, supply_bias_Nm=pull, dancer_bias_N=off_bias), None)]
    if state == S.ACTIVE:
        t_set = g(set_tension_g if set_tension_g is not None else tension.set_tension_g)
        servo = UnitSettings(loop1=True, brake=False, dancer_bias_N=2.0 * t_set, tension_set_N=t_set)
        loops = replace(servo, loop2=True, dancer_bias_N=0.0, feedforward=feedforward)
        return [Phase(servo, settle), Phase(loops, None)]
    if state == S.RIDE:
        t_ride = g(cal.ride_spring_tension_g)
        pull = -t_ride * SUPPLY_RADIUS_M
        # the dancer motor carries what the spring does not, so the dancer rests just on
        # the spring probe (RIDE_PROBE_MARGIN_N of probe compression) inside its travel
        bias = max(off_bias, 2.0 * t_ride - PROBE_PRELOAD_N - RIDE_PROBE_MARGIN_N)
        up = UnitSettings(brake=False, supply_bias_Nm=pull, dancer_bias_N=bias)
        return [Phase(up, settle), Phase(replace(up, brake=True, supply_bias_Nm=0.0), None)]
    if state == S.RIDE_PREP:
        lower = UnitSettings(loop1=True, brake=False, dancer_bias_N=2.0 * ride_set)
        return [Phase(lower, settle), Phase(replace(lower, loop1=False, brake=True), None)]
    if state == S.RIDE_ACTIVE:
        return [Phase(UnitSettings(brake=True, dancer_bias_N=2.0 * ride_set), None)]
    raise ValueError(state)  # pragma: no cover


@dataclass
class Block:
    """What a block of control periods produced (SI)."""

    tension_min_N: float
    tension_max_N: float
    tension_last_N: float
    dancer_last_m: float
    trace_N: np.ndarray          # decimated true tension
    dancer_trace_m: np.ndarray   # decimated dancer position
    diverged_step: int = -1


class TensionModel(Protocol):
    """Advances one unit's tension dynamics in blocks."""

    def advance(self, settings: UnitSettings, fiber_speed: np.ndarray, decimation: int) -> Block: ...

    def tension_N(self) -> float: ...

    def dancer_m(self) -> float: ...

    def break_fiber(self) -> None: ...

    def repair_fiber(self, tension_N: float) -> None: ...

    def snapshot(self) -> dict: ...

    def restore(self, snap: dict) -> None: ...


@njit(cache=True)
def _equilibrium_tension(x_d, brake, loop1, loop2, bias_s, bias_d, t_set):
    """Static tension [N] at dancer position ``x_d`` for the given settings.

    Brake off, supply servo off: the spool's bias torque sets the tension. Brake on
    (spool held, loop length fixed): half the dancer force (motor bias, or twice the
    set tension while loop 2 holds it) plus the spring probe above ``PROBE_POSITION_M``
    and the fiber itself stretching once the dancer is against its top stop.
    """
    if brake < 0.5:
        if loop2 > 0.5:
            return t_set
        if loop1 < 0.5:
            pull = -bias_s / SUPPLY_RADIUS_M
            return pull if pull > 0.0 else 0.0
    f = 2.0 * t_set if loop2 > 0.5 else bias_d
    if x_d < PROBE_POSITION_M:
        f += PROBE_PRELOAD_N + PROBE_STIFFNESS_N_M * (PROBE_POSITION_M - x_d)
    t = 0.5 * f
    if x_d < TRAVEL_MIN_M:  # against the top stop: the fiber itself stretches
        t += FIBER_STIFFNESS_N_M * 2.0 * (TRAVEL_MIN_M - x_d)
    return t


@njit(cache=True)
def _equilibrium_block(state, fiber_speed, dt, tau, brake, loop1, loop2, bias_s, bias_d, t_set,
                       x_target, decim, trace, dtrace):
    """Advance ``state = [tension_N, x_d, broken]``; returns (min, max, rows)."""
    t = state[0]
    x = state[1]
    broken = state[2] > 0.5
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
        teq = 0.0 if broken else _equilibrium_tension(x, brake, loop1, loop2, bias_s, bias_d, t_set)
        t += (teq - t) * a
        if broken:
            t = 0.0
        if t < t_min:
            t_min = t
        if t > t_max:
            t_max = t
        if i % decim == 0:
            trace[rows] = t
            dtrace[rows] = x
            rows += 1
    state[0] = t
    state[1] = x
    return t_min, t_max, rows


class EquilibriumTension:
    """Quasi-static tension model of one unit (see module docstring).

    State: ``[tension_N, dancer_position_m, fiber_broken]``.
    """

    def __init__(self, tension: TensionParams, tension_N: float, dancer_m: float = 0.0):
        self.dt = tension.control_period_s
        self.tau = tension.time_constant_s
        self.state = np.array([tension_N, dancer_m, 0.0])

    def advance(self, settings: UnitSettings, fiber_speed: np.ndarray, decimation: int = 2) -> Block:
        fs = np.ascontiguousarray(fiber_speed, dtype=float)
        n = fs.shape[0]
        rows_max = n // max(decimation, 1) + 1
        trace = np.empty(rows_max)
        dtrace = np.empty(rows_max)
        s = settings
        x_target = self._dancer_target(s)
        if n == 0:
            t = float(self.state[0])
            return Block(t, t, t, float(self.state[1]), trace[:0], dtrace[:0])
        t_min, t_max, rows = _equilibrium_block(
            self.state, fs, self.dt, self.tau, float(s.brake), float(s.loop1), float(s.loop2),
            s.supply_bias_Nm, s.dancer_bias_N, s.tension_set_N, x_target, max(decimation, 1), trace, dtrace)
        return Block(t_min, t_max, float(self.state[0]), float(self.state[1]), trace[:rows], dtrace[:rows])

    def _dancer_target(self, s: UnitSettings) -> float:
        if s.loop1:
            return s.dancer_set_m
        if not s.brake:  # spool pulls the dancer up against the spring probe
            return PROBE_POSITION_M - max(0.0, (-2.0 * s.supply_bias_Nm / SUPPLY_RADIUS_M - s.dancer_bias_N
                                                 - PROBE_PRELOAD_N) / PROBE_STIFFNESS_N_M)
        return float(self.state[1])

    def tension_N(self) -> float:
        return float(self.state[0])

    def dancer_m(self) -> float:
        return float(self.state[1])

    def break_fiber(self) -> None:
        self.state[2] = 1.0

    def repair_fiber(self, tension_N: float) -> None:
        """After a splice: fiber whole again at ``tension_N`` (no-op when not broken)."""
        if self.state[2] > 0.5:
            self.state[:] = (tension_N, 0.0, 0.0)

    def snapshot(self) -> dict:
        return {"model": "equilibrium", "state": self.state.tolist()}

    def restore(self, snap: dict) -> None:
        self.state = np.array(snap["state"], dtype=float)


def make_tension_model(tension: TensionParams, tension_N: float, dancer_m: float = 0.0) -> TensionModel:
    """The tension model the twin uses for one unit (equilibrium until the kernel lands)."""
    return EquilibriumTension(tension, tension_N, dancer_m)

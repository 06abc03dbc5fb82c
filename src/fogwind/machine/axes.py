"""The positioning system: three linear axes (x, y, z) and two rotary axes (a, b).

Each axis has travel, speed and acceleration limits, a drive that can be disabled or
fault, and homing: no motion before homing, and homing is lost when the drive is
disabled or faults. Moves are coordinated straight lines in joint space with one
trapezoidal velocity profile (:func:`trapezoid`) scaled so that every axis keeps its
own limits. Positions are SI (m, rad).

The x axis is read by a linear encoder on the stage (the new machine, thesis 3). With
``encoder = "rotary"`` it is read at the motor, as on the old machine: the stage then
lags the motor by the lead-screw backlash after every reversal, and the controller
does not see it (:attr:`Axis.placement_error`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fogwind import units
from fogwind.machine.params import AxisParams
from fogwind.vocabulary import AXIS_NAMES


@dataclass(frozen=True)
class Trapezoid:
    """A rest-to-rest move of ``distance`` with peak speed ``v_peak`` and accel ``accel``.

    ``t_acc`` is the acceleration (= deceleration) time, ``t_total`` the duration.
    A triangle profile has ``t_acc == t_total / 2``.
    """

    distance: float
    v_peak: float
    accel: float
    t_acc: float
    t_total: float

    def position(self, t):
        """Distance covered at time ``t`` (scalar or array), 0 <= t <= t_total."""
        t = np.clip(np.asarray(t, dtype=float), 0.0, self.t_total)
        a, ta, tt, v = self.accel, self.t_acc, self.t_total, self.v_peak
        rise = 0.5 * a * t**2
        flat = 0.5 * a * ta**2 + v * (t - ta)
        fall = self.distance - 0.5 * a * (tt - t) ** 2
        return np.where(t < ta, rise, np.where(t <= tt - ta, flat, fall))

    def velocity(self, t):
        """Speed at time ``t`` [s] (scalar or array, clipped to the move), in the move's units per s."""
        t = np.clip(np.asarray(t, dtype=float), 0.0, self.t_total)
        a, ta, tt = self.accel, self.t_acc, self.t_total
        return np.where(t < ta, a * t, np.where(t <= tt - ta, self.v_peak, a * (tt - t)))


def trapezoid(distance: float, v_max: float, a_max: float) -> Trapezoid:
    """Fastest rest-to-rest profile for ``distance`` >= 0 under ``v_max`` and ``a_max``."""
    distance = abs(float(distance))
    if distance == 0.0:
        return Trapezoid(0.0, 0.0, a_max, 0.0, 0.0)
    if distance <= v_max**2 / a_max:  # triangle
        t_acc = math.sqrt(distance / a_max)
        return Trapezoid(distance, a_max * t_acc, a_max, t_acc, 2.0 * t_acc)
    t_acc = v_max / a_max
    return Trapezoid(distance, v_max, a_max, t_acc, t_acc * 2.0 + (distance - v_max * t_acc) / v_max)


class Axis:
    """One servo axis: limits, drive status, homing and the encoder reading.

    Parameters
    ----------
    name : str
        ``"x"``, ``"y"``, ``"z"``, ``"a"`` or ``"b"``.
    params : AxisParams
        Limits in user units (mm or deg); kept in SI here.
    """

    def __init__(self, name: str, params: AxisParams):
        self.name = name
        self.params = params
        s = params.scale
        self.kind = params.kind
        self.travel = (params.travel_min * s, params.travel_max * s)
        self.max_speed = params.max_speed * s
        self.max_accel = params.max_accel * s
        self.home_position = params.home * s
        self.backlash = units.um_to_m(params.backlash_um) if params.encoder == "rotary" else 0.0
        self.position = self.home_position  # true stage position [m or rad]
        self.motor_position = self.home_position
        self.homed = False
        self.enabled = True
        self.faulted = False
        self._last_dir = 0.0

    # --- status -------------------------------------------------------------------
    @property
    def ready(self) -> bool:
        """Homed, enabled and not faulted: may move."""
        return self.homed and self.enabled and not self.faulted

    def not_ready_reason(self) -> str | None:
        """Why the axis cannot move (drive fault, drive disabled, not homed), or None."""
        if self.faulted:
            return f"axis {self.name} drive fault (clear it and home again)"
        if not self.enabled:
            return f"axis {self.name} drive disabled"
        if not self.homed:
            return f"axis {self.name} not homed"
        return None

    @property
    def encoder_reading(self) -> float:
        """What the controller sees: the stage (linear encoder) or the motor (rotary)."""
        return self.motor_position if self.backlash > 0.0 else self.position

    @property
    def placement_error(self) -> float:
        """True stage position minus what the controller believes [m]."""
        return self.position - self.encoder_reading

    def user_value(self, si: float) -> float:
        """An SI value (m or rad) of this axis in user units (mm or deg)."""
        return si / self.params.scale

    # --- actions --------------------------------------------------------------------
    def home(self) -> None:
        """Drive to the home switch and zero the encoder; enables the drive."""
        self.faulted = False
        self.enabled = True
        self.position = self.motor_position = self.home_position
        self._last_dir = 0.0
        self.homed = True

    def disable(self) -> None:
        """Disable the drive; homing is lost."""
        self.enabled = False
        self.homed = False

    def enable(self) -> None:
        """Re-enable the drive; homing stays lost until :meth:`home`."""
        self.enabled = True

    def fault(self) -> None:
        """The drive reports a fault; homing is lost."""
        self.faulted = True
        self.homed = False

    def slip(self, distance: float) -> None:
        """Unaccounted motion (brake released with no servo): position data are wrong."""
        self.position += distance
        self.motor_position += distance
        self.homed = False

    def set_commanded(self, target: float) -> None:
        """Finish a move at the commanded ``target`` (controller coordinates)."""
        d = target - self.motor_position
        if d != 0.0:
            direction = math.copysign(1.0, d)
            self.motor_position = target
            # the stage follows the motor, lagging by the backlash on the driven flank
            self.position = target - direction * 0.5 * self.backlash
            self._last_dir = direction

    def check_target(self, target: float) -> str | None:
        """Why ``target`` [m or rad] is refused (outside the axis's travel), or None."""
        lo, hi = self.travel
        if not lo - 1e-12 <= target <= hi + 1e-12:
            u = "mm" if self.kind == "linear" else "deg"
            return (f"axis {self.name} target {self.user_value(target):.3f} {u} outside travel "
                    f"[{self.user_value(lo):.1f}, {self.user_value(hi):.1f}] {u}")
        return None


class PositioningSystem:
    """The five axes together, moving as coordinated straight lines in joint space."""

    def __init__(self, axis_params: dict[str, AxisParams]):
        self.axes = {name: Axis(name, axis_params[name]) for name in AXIS_NAMES}

    def __getitem__(self, name: str) -> Axis:
        return self.axes[name]

    def pose(self) -> dict[str, float]:
        """Controller coordinates of every axis (SI)."""
        return {n: ax.encoder_reading for n, ax in self.axes.items()}

    def true_pose(self) -> dict[str, float]:
        """Where the axes actually are (SI; x lags its motor by the backlash with a rotary encoder)."""
        return {n: ax.position for n, ax in self.axes.items()}

    def profile(self, targets: dict[str, float]) -> tuple[Trapezoid, dict[str, float]]:
        """The coordinated move to ``targets``: a unit-distance trapezoid and the deltas.

        The normalised path ``s(t)`` runs 0..1; axis ``i`` is at ``start_i + d_i s(t)``.
        Its limits ``V = min v_i/|d_i|``, ``A = min a_i/|d_i|`` keep every axis within
        its own speed and acceleration.
        """
        start = self.pose()
        deltas = {n: targets.get(n, start[n]) - start[n] for n in AXIS_NAMES}
        v_lim = min((self.axes[n].max_speed / abs(d) for n, d in deltas.items() if d != 0.0), default=1.0)
        a_lim = min((self.axes[n].max_accel / abs(d) for n, d in deltas.items() if d != 0.0), default=1.0)
        if all(d == 0.0 for d in deltas.values()):
            return trapezoid(0.0, 1.0, 1.0), deltas
        return trapezoid(1.0, v_lim, a_lim), deltas

    def stop_time(self, velocities: dict[str, float]) -> float:
        """Time to bring every axis to rest from ``velocities`` at its max decel [s]."""
        return max((abs(v) / self.axes[n].max_accel for n, v in velocities.items()), default=0.0)

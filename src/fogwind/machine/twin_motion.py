"""The twin's positioning actions: home, move, goto, drives.

Each action validates its arguments, checks its interlocks (:mod:`fogwind.machine.twin_checks`;
a refusal leaves everything untouched), plans the motion and runs it on the stepper.
Targets are in user units (mm, deg) at this interface and SI inside.
"""

from __future__ import annotations

from typing import Mapping

from fogwind.machine import twin_checks as check
from fogwind.machine.twin_geometry import TwinGeometry
from fogwind.machine.twin_state import TwinState
from fogwind.machine.twin_stepper import Motion, Stepper
from fogwind.vocabulary import AXIS_NAMES


class MotionActions:
    """The positioning system's actions on the machine in ``state``."""

    def __init__(self, state: TwinState, geometry: TwinGeometry, stepper: Stepper):
        self.st, self.geo, self.stepper = state, geometry, stepper

    def home(self, axes: list[str] | None = None) -> None:
        """Home ``axes`` (default all): drive to the home switches, zero the encoders."""
        st = self.st
        names = list(axes) if axes else list(AXIS_NAMES)
        action = f"home {' '.join(names)}"
        st.check(action, check.home(st, names))
        start = st.axes.true_pose()
        end = dict(start)
        for n in names:
            end[n] = st.axes[n].home_position
        st.check(action, check.path_clear(st, self.geo, start, end))
        duration = max(abs(end[n] - start[n]) / st.axes[n].max_speed for n in names)
        self.stepper.advance(self.stepper.shaft_hold(duration), label=action)
        for n in names:
            st.axes[n].home()
        st.emit("home", axes=names)

    def move(self, targets: Mapping[str, float]) -> None:
        """Coordinated move to ``targets`` in user units (mm, deg); other axes stay."""
        st = self.st
        action = "move " + " ".join(f"{k}={v:g}" for k, v in targets.items())
        st.check(action, check.ready(st))
        st.check(action, check.move_targets(st, targets))
        goal = {n: float(v) * st.axes[n].params.scale for n, v in targets.items()}
        self.move_si(action, goal)

    def move_si(self, action: str, goal: dict[str, float]) -> None:
        """Check, plan and run a move to ``goal`` (SI) from the commanded pose."""
        plan = self.plan_move(action, self.st.axes.pose(), goal)
        if plan is not None:
            self.execute_move(action, *plan)

    def plan_move(self, action: str, start: dict[str, float], goal: dict[str, float]):
        """Check a move from ``start`` (SI); returns ``(start, end, moving)`` or None (no motion)."""
        st = self.st
        moving = [n for n, v in goal.items() if abs(v - start[n]) > check.MOVE_RESOLUTION]
        st.check(action, check.moving_axes(st, goal, moving))
        if not moving:
            return None
        st.check(action, check.not_coupled_and_clamped(st))
        end = dict(start)
        end.update({n: goal[n] for n in moving})
        st.check(action, check.path_clear(st, self.geo, start, end))
        return start, end, moving

    def execute_move(self, action: str, start: dict[str, float], end: dict[str, float], moving: list[str]) -> None:
        """Run a planned move on one trapezoidal profile; a fault stops it where it is."""
        st = self.st
        prof, deltas = st.axes.profile(end)
        self.stepper.advance(self.stepper.shaft_hold(prof.t_total), label=action, motion=Motion("move", start, deltas, prof))
        for n in moving:
            st.axes[n].set_commanded(end[n])
        st.emit("move", targets=self.geo.to_user({n: end[n] for n in moving}), duration_s=prof.t_total)

    def goto(self, pose: str) -> None:
        """Go to a named pose (``active``, ``dock1``, ``dock2``, ``home``) round the shaft.

        Path (:meth:`~fogwind.machine.twin_geometry.TwinGeometry.legs`): out radially to the
        clear radius, along x, round the clear circle in 15 deg steps (the unit keeps facing
        the shaft), then radially in. Every leg is checked before the first moves.
        """
        st, geo = self.st, self.geo
        action = f"goto {pose}"
        targets = {"active": geo.active_pose, "dock1": lambda: geo.dock_pose(1), "dock2": lambda: geo.dock_pose(2)}
        if pose == "home":
            self.move_si(action, {n: ax.home_position for n, ax in st.axes.axes.items()})
            return
        if pose not in targets:
            st.refuse(action, "unknown pose (active, dock1, dock2, home)")
        st.check(action, check.ready(st))
        plans, pose_now = [], st.axes.pose()
        for leg in geo.legs(targets[pose]()):
            plan = self.plan_move(action, pose_now, leg)
            if plan is not None:
                plans.append(plan)
                pose_now = plan[1]
        for plan in plans:
            self.execute_move(action, *plan)

    def set_drive(self, axis: str, enabled: bool) -> None:
        """Enable or disable an axis drive; disabling loses its homing."""
        st = self.st
        action = f"drive {axis} {'on' if enabled else 'off'}"
        st.check(action, check.drive(st, axis, enabled))
        if enabled:
            st.axes[axis].enable()
        else:
            st.axes[axis].disable()
        st.emit("drive", axis=axis, enabled=bool(enabled), homed=st.axes[axis].homed)

"""Where things are on the twin: poses, what a carried unit must not hit, the guide wheel's reach.

Queries on a :class:`~fogwind.machine.twin_state.TwinState` that change nothing. Poses are
SI (m, rad) on the axes x, y, z, a, b; the shaft axis is x, the payout pose faces the coil
from +y, a docking pose faces a ride clamp at the shaft's angle.
"""

from __future__ import annotations

import math
from typing import Mapping

from fogwind import units
from fogwind.machine.geometry import TOUCH_TOL_M, Box, aligned
from fogwind.machine.interlocks import path_clearance, radial_block, swept_cylinder
from fogwind.machine.twin_state import POSE_TOL_M, POSE_TOL_RAD, TwinState, wrap

ARC_STEP_RAD = units.deg_to_rad(15.0)
SHAFT_X_HALF = 0.2       # main shaft rod extent along x [m]
SHAFT_ROD_RADIUS = 0.006
ZERO_POSE = {"x": 0.0, "y": 0.0, "z": 0.0, "a": 0.0, "b": 0.0}


class TwinGeometry:
    """Poses, obstacles and the guide wheel's reach of the machine in ``state``."""

    def __init__(self, state: TwinState):
        self.st = state

    # ---------------------------------------------------------------- poses
    def dock_angle(self, clamp: int) -> float:
        """Direction of the clamp's docking face at the current shaft angle [rad]."""
        return self.st.shaft.angle

    def dock_pose(self, clamp: int) -> dict[str, float]:
        """Coupler pose (SI) that docks a unit at ``clamp``: at the clamping height of the
        unit it holds, or for the current coil when it is open."""
        st = self.st
        phi = self.dock_angle(clamp)
        c = st.clamps[clamp]
        r = (c.height if c.closed else c.dock_height(st.shaft.coil_radius)) + st.shape.depth
        return {"x": c.center_x, "y": r * math.cos(phi), "z": r * math.sin(phi), "a": wrap(phi), "b": 0.0}

    def active_pose(self, x: float = 0.0) -> dict[str, float]:
        """Payout pose: guide wheel ``active_gap`` above the coil, facing it from +y (x [m])."""
        st = self.st
        return {"x": x, "y": st.shaft.coil_radius + st.active_gap + st.shape.depth, "z": 0.0, "a": 0.0, "b": 0.0}

    def clear_radius(self) -> float:
        """Radius at which a carried unit clears everything on the shaft [m]."""
        st = self.st
        top = max(c.dock_height(st.shaft.coil_radius) for c in st.clamps.values()) + st.shape.depth
        return top + st.shape.depth + 0.01

    def poses(self) -> dict[str, dict[str, float]]:
        """Named poses in user units (mm, deg): ``active``, ``dock1``, ``dock2``, ``home``."""
        out = {"active": self.active_pose(), "dock1": self.dock_pose(1), "dock2": self.dock_pose(2),
               "home": {n: ax.home_position for n, ax in self.st.axes.axes.items()}}
        return {k: self.to_user(v) for k, v in out.items()}

    def to_user(self, pose: Mapping[str, float]) -> dict[str, float]:
        """A pose (SI) in user units (mm, deg)."""
        return {n: self.st.axes[n].user_value(v) for n, v in pose.items()}

    def layer_start_pose(self, x: float) -> dict[str, float]:
        """Where a layer starts: the payout pose over the coil as it is now at ``x`` [m] when the
        unit faces the shaft from +y (its gap follows the coil build from layer to layer),
        else the present pose at ``x``."""
        p = self.st.axes.pose()
        facing = abs(p["z"]) < POSE_TOL_M and abs(p["a"]) < POSE_TOL_RAD and abs(p["b"]) < POSE_TOL_RAD and p["y"] > 0
        return self.active_pose(x) if facing else dict(p, x=x)

    def legs(self, goal: dict[str, float]) -> list[dict[str, float]]:
        """The legs of a ``goto`` to ``goal`` (SI): out radially to the clear radius, along x,
        round the clear circle in 15 deg steps (the unit keeps facing the shaft; the short way
        unless the a axis's travel forbids it), then radially in."""
        axes = self.st.axes
        cur = axes.pose()
        rc = self.clear_radius()
        ang0 = math.atan2(cur["z"], cur["y"]) if math.hypot(cur["y"], cur["z"]) > 1e-9 else 0.0
        ang1 = math.atan2(goal["z"], goal["y"])
        a0 = cur["a"]
        legs = [{"y": rc * math.cos(ang0), "z": rc * math.sin(ang0), "a": a0 + wrap(ang0 - a0), "b": goal["b"]},
                {"x": goal["x"]}]
        a_start = a0 + wrap(ang0 - a0)
        turn = wrap(ang1 - ang0)
        a_end = a_start + turn
        lo, hi = axes["a"].travel
        if not lo <= a_end <= hi:  # go round the other way
            turn = turn - math.copysign(2 * math.pi, turn)
        steps = max(1, int(math.ceil(abs(turn) / ARC_STEP_RAD)))
        for k in range(1, steps + 1):
            ang = ang0 + turn * k / steps
            legs.append({"y": rc * math.cos(ang), "z": rc * math.sin(ang), "a": a_start + turn * k / steps})
        legs.append({"y": goal["y"], "z": goal["z"]})
        return legs

    # ---------------------------------------------------------------- clamps and detection
    def unit_at_clamp(self, clamp: int) -> str | None:
        """Unit whose body sits at the clamp's docking pose (clamped or held there)."""
        c = self.st.clamps[clamp]
        if c.closed:
            return c.unit
        carried = self.st.carried_unit()
        if carried is not None and self.st.at_pose(self.dock_pose(clamp)):
            return carried
        return None

    def detected(self, clamp: int) -> bool:
        """Detection input of ``clamp`` reads 'unit present' (shorted to ground)."""
        return not self.st.wiring.detection_input(clamp, self.unit_at_clamp(clamp))

    def clamp_here(self) -> int | None:
        """The ride clamp whose docking pose the coupler is at, or None."""
        for i in self.st.clamps:
            if self.st.at_pose(self.dock_pose(i)):
                return i
        return None

    # ---------------------------------------------------------------- what must not be hit
    def obstacles(self) -> list[Box]:
        """World boxes of everything the carried parts must not enter."""
        st = self.st
        sh = st.shaft
        hw, ft = sh.half_width, 0.003
        obs = [aligned("main shaft", (-SHAFT_X_HALF, -SHAFT_ROD_RADIUS, -SHAFT_ROD_RADIUS),
                       (SHAFT_X_HALF, SHAFT_ROD_RADIUS, SHAFT_ROD_RADIUS)),
               aligned("coil", (-hw, -sh.coil_radius, -sh.coil_radius), (hw, sh.coil_radius, sh.coil_radius)),
               aligned("flange 1", (-hw - ft, -sh.flange_radius, -sh.flange_radius), (-hw, sh.flange_radius, sh.flange_radius)),
               aligned("flange 2", (hw, -sh.flange_radius, -sh.flange_radius), (hw + ft, sh.flange_radius, sh.flange_radius))]
        turning = sh.turning
        for i, c in st.clamps.items():
            ht = 0.6 * c.hub_radius
            if turning:
                obs.append(swept_cylinder(f"ride clamp {i} (turning)", c.center_x - c.half_width,
                                          c.center_x + c.half_width, math.hypot(c.hub_radius, ht)))
            else:
                obs.append(radial_block(f"ride clamp {i}", c.center_x, c.half_width, 0.0, c.hub_radius, ht,
                                        self.dock_angle(i)))
        for n in st.riding_units():
            u = st.units[n]
            if turning:
                r = st.clamps[u.clamp].height + st.shape.depth
                c = st.clamps[u.clamp]
                obs.append(swept_cylinder(f"riding unit {n} (turning)", c.center_x - st.shape.half_length,
                                          c.center_x + st.shape.half_length, r))
            else:
                obs.extend(st.shape.boxes(self.dock_pose(u.clamp), with_unit=True, tag=f" of riding unit {n}")[1:])
        return obs

    def carried_parts(self) -> list[Box]:
        """The coupler's parts (and the carried unit's) at the identity pose."""
        return self.st.shape.boxes(ZERO_POSE, with_unit=self.st.carried_unit() is not None)

    # ---------------------------------------------------------------- the guide wheel
    def wheel_reach(self, pose: Mapping[str, float] | None = None) -> tuple[float, float] | None:
        """The x range [m] the guide wheel's centre can take in the payout pose at the coil
        radius without touching a flange, or None when its tip (:meth:`wheel_tip_radius`)
        is above the flange tops and it passes over them.

        Between the flanges the centre keeps its half thickness plus the path checker's
        clearance (:func:`~fogwind.machine.interlocks.path_clearance`) from each flange
        face (flange faces at ``-half_width`` and ``+half_width``); an empty range (low >
        high) means the wheel does not fit between them.
        """
        sh = self.st.shaft
        if self.wheel_tip_radius(pose) >= sh.flange_radius + path_clearance(self.carried_parts()):
            return None
        keep = self.wheel_keep()
        return -sh.half_width + keep, sh.half_width - keep

    def wheel_keep(self) -> float:
        """How far the guide wheel's centre must stay from a flange face while below the
        flange tops [m]: its half thickness plus the clearance the path checker keeps for
        the carried unit's parts (plus the touch tolerance)."""
        shape = self.st.shape
        return shape.wheel_half_length + path_clearance(shape.boxes(ZERO_POSE, with_unit=True)) + TOUCH_TOL_M

    def wheel_fit_reason(self, tip_below_m: float) -> str:
        """Why the guide wheel does not fit between the mounted spool's flanges with its tip
        ``tip_below_m`` [m] below their tops ("" if it does)."""
        sh, keep = self.st.shaft, self.wheel_keep()
        if tip_below_m <= 0.0 or sh.half_width >= keep:
            return ""
        return (f"the guide wheel cannot reach between the flanges: at r = {units.m_to_mm(sh.coil_radius):.3f} mm "
                f"its tip is {units.m_to_mm(tip_below_m):.2f} mm below the flange tops, and its centre must keep "
                f"{units.m_to_mm(keep):.2f} mm (half thickness {units.m_to_mm(self.st.shape.wheel_half_length):g} mm + "
                f"path clearance) from each flange face, but the faces are only "
                f"{units.m_to_mm(2 * sh.half_width):g} mm apart")

    def wheel_tip_radius(self, pose: Mapping[str, float] | None = None) -> float:
        """Distance of the guide wheel's tip from the shaft axis at ``pose`` (default: the
        commanded one) [m] (the unit faces the shaft; ``active_gap`` above the coil in the
        payout pose)."""
        p = self.st.axes.pose() if pose is None else pose
        return math.hypot(p["y"], p["z"]) - self.st.shape.depth

"""Swept-path interference checks (pure functions on poses and boxes).

A move is a straight line in joint space. :func:`check_path` samples it (translation
steps <= 1 mm, rotation steps <= 0.25 deg) and tests every sample's carried boxes
against every obstacle with the exact oriented-box test, with a clearance of the
distance a part can travel between two samples (half a step, plus the corner reach
times half a rotation step: about 0.8 mm). So no contact between samples can be
missed; the price is that a move must keep that clearance from everything. The result
names the first interfering pair and where along the path it happens.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fogwind import units
from fogwind.machine.geometry import Box, aligned, first_hit, rot_x, rot_z
from fogwind.vocabulary import AXIS_NAMES

MAX_STEP_M = 1e-3
MAX_STEP_RAD = units.deg_to_rad(0.25)


@dataclass(frozen=True)
class Interference:
    """First interference along a path: fraction ``s`` (0 start .. 1 end), the parts, pose."""

    s: float
    moving: str
    obstacle: str
    pose: dict[str, float]

    def describe(self) -> str:
        """One line: what would hit what, where along the path, and the pose there (mm, deg)."""
        where = "at the start" if self.s == 0.0 else ("at the end" if self.s == 1.0 else f"at {100 * self.s:.0f}% of the path")
        p = self.pose
        return (f"{self.moving} would hit {self.obstacle} {where} (x={units.m_to_mm(p['x']):.1f} mm, "
                f"y={units.m_to_mm(p['y']):.1f} mm, z={units.m_to_mm(p['z']):.1f} mm, "
                f"a={units.rad_to_deg(p['a']):.1f} deg, b={units.rad_to_deg(p['b']):.1f} deg)")


def n_samples(start: dict[str, float], end: dict[str, float]) -> int:
    """Samples (>= 2) so that no step exceeds :data:`MAX_STEP_M` / :data:`MAX_STEP_RAD`."""
    dl = max(abs(end[k] - start[k]) for k in "xyz")
    dr = max(abs(end[k] - start[k]) for k in "ab")
    return max(2, int(math.ceil(max(dl / MAX_STEP_M, dr / MAX_STEP_RAD))) + 1)


def check_path(start: dict[str, float], end: dict[str, float], parts: list[Box],
               obstacles: list[Box]) -> Interference | None:
    """Check the joint-space line ``start -> end`` (SI poses) for interference.

    ``parts`` are the carried boxes at the IDENTITY pose (centers in the coupler frame,
    rotation = identity); they move rigidly with the pose. ``obstacles`` are world boxes.
    """
    if not parts or not obstacles:
        return None
    n = n_samples(start, end)
    s = np.linspace(0.0, 1.0, n)
    q = {k: start[k] + (end[k] - start[k]) * s for k in AXIS_NAMES}
    P = np.stack([q["x"], q["y"], q["z"]], axis=1)
    RS = np.stack([rot_x(a) @ rot_z(b) for a, b in zip(q["a"], q["b"])])
    local_c = np.stack([p.center for p in parts])
    halves = np.stack([p.half for p in parts])
    oc = np.stack([o.center for o in obstacles])
    oR = np.stack([o.R for o in obstacles])
    oh = np.stack([o.half for o in obstacles])
    i, j, l = first_hit(P, RS, local_c, halves, oc, oR, oh, -path_clearance(parts))
    if i < 0:
        return None
    pose = {k: float(q[k][i]) for k in AXIS_NAMES}
    return Interference(float(s[i]), parts[j].name, obstacles[l].name, pose)


def path_clearance(parts: list[Box]) -> float:
    """The clearance [m] :func:`check_path` keeps between ``parts`` (at the identity pose)
    and every obstacle: between two samples a part moves at most half a step from the
    nearer one (corner reach times half the rotation step for the rotary axes), so a
    graze between samples cannot slip through."""
    reach = max(float(np.linalg.norm(np.abs(p.center) + p.half)) for p in parts)
    return 0.5 * MAX_STEP_M + 0.5 * MAX_STEP_RAD * reach


def swept_cylinder(name: str, x_lo: float, x_hi: float, radius: float) -> Box:
    """Box around the cylinder a part on the turning shaft sweeps."""
    return aligned(name, (x_lo, -radius, -radius), (x_hi, radius, radius))


def radial_block(name: str, x_center: float, half_x: float, r_lo: float, r_hi: float,
                 half_tangential: float, angle: float) -> Box:
    """A block on the shaft from radius ``r_lo`` to ``r_hi`` in direction ``angle``."""
    R = rot_x(angle)
    center = np.array([x_center, 0.0, 0.0]) + R @ np.array([0.0, 0.5 * (r_lo + r_hi), 0.0])
    return Box(name, center, R, np.array([half_x, 0.5 * (r_hi - r_lo), half_tangential]))

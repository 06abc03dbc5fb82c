"""Volumes of the winder's parts as oriented boxes, and their exact overlap test.

World frame: the main shaft is the x axis (through y = z = 0); y horizontal, z up.
A supply unit's own frame has its guide wheel towards local -y (the "front"), the
positioning-system coupler behind it at local y = 0; its pose is the coupler point
``(x, y, z)`` and the rotations ``b`` (about z, applied first) and ``a`` (roll about
the shaft-parallel x axis). At ``a = b = 0`` the unit faces the shaft from +y.

Parts of a unit: the body, the thin guide wheel in front of it (it winds between the
spool flanges) and the coupler head. The shaft carries the spool (coil + flanges),
two ride clamps and the riding units. While the shaft turns, everything on it is
replaced by the box around its swept cylinder.

:func:`obb_overlap` is the separating-axis test for two oriented boxes; boxes that
only touch (penetration below ``tol``) do not interfere.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

TOUCH_TOL_M = 1e-6
COUPLING_GAP_M = 2e-3   # coupler face to the unit's back (the coupling pins bridge it)


@dataclass(frozen=True)
class Box:
    """An oriented box: ``center`` (3,), rotation ``R`` (3, 3) whose columns are its
    axes in world coordinates, ``half`` extents (3,) [m], and a ``name``."""

    name: str
    center: np.ndarray
    R: np.ndarray
    half: np.ndarray


def rot_x(angle: float) -> np.ndarray:
    """Rotation matrix about x by ``angle`` [rad] (right-handed)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_z(angle: float) -> np.ndarray:
    """Rotation matrix about z by ``angle`` [rad] (right-handed)."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def aligned(name: str, lo, hi) -> Box:
    """Axis-aligned box from its corners."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    return Box(name, 0.5 * (lo + hi), np.eye(3), 0.5 * (hi - lo))


@njit(cache=True)
def _obb_overlap(c1, R1, e1, c2, R2, e2, tol):
    """Separating-axis test (Gottschalk): True when the boxes penetrate by > ``tol``."""
    Rm = np.empty((3, 3))
    AR = np.empty((3, 3))
    t0 = np.empty(3)
    d = c2 - c1
    for i in range(3):
        t0[i] = R1[0, i] * d[0] + R1[1, i] * d[1] + R1[2, i] * d[2]
        for j in range(3):
            Rm[i, j] = R1[0, i] * R2[0, j] + R1[1, i] * R2[1, j] + R1[2, i] * R2[2, j]
            AR[i, j] = abs(Rm[i, j]) + 1e-12
    for i in range(3):
        ra = e1[i]
        rb = e2[0] * AR[i, 0] + e2[1] * AR[i, 1] + e2[2] * AR[i, 2]
        if abs(t0[i]) > ra + rb - tol:
            return False
    for j in range(3):
        ra = e1[0] * AR[0, j] + e1[1] * AR[1, j] + e1[2] * AR[2, j]
        rb = e2[j]
        if abs(t0[0] * Rm[0, j] + t0[1] * Rm[1, j] + t0[2] * Rm[2, j]) > ra + rb - tol:
            return False
    for i in range(3):
        i1 = (i + 1) % 3
        i2 = (i + 2) % 3
        for j in range(3):
            j1 = (j + 1) % 3
            j2 = (j + 2) % 3
            norm2 = 1.0 - Rm[i, j] * Rm[i, j]   # |A_i x B_j|^2
            if norm2 < 1e-12:                   # parallel edges: no new axis
                continue
            ra = e1[i1] * AR[i2, j] + e1[i2] * AR[i1, j]
            rb = e2[j1] * AR[i, j2] + e2[j2] * AR[i, j1]
            tl = abs(t0[i2] * Rm[i1, j] - t0[i1] * Rm[i2, j])
            if tl > ra + rb - tol * np.sqrt(norm2):
                return False
    return True


@njit(cache=True)
def first_hit(P, RS, local_c, halves, oc, oR, oh, tol):
    """First (sample, part, obstacle) that overlaps, or (-1, -1, -1).

    Sample ``i`` places the carried parts (centers ``local_c`` in the coupler frame,
    half extents ``halves``) at position ``P[i]`` with rotation ``RS[i]``; obstacles are
    world boxes (centers ``oc``, rotations ``oR``, half extents ``oh``). Kept in this
    module with :func:`_obb_overlap` so numba's cache sees both (it does not track
    changes in functions imported from other modules).
    """
    n = P.shape[0]
    k = local_c.shape[0]
    m = oc.shape[0]
    c = np.empty(3)
    for i in range(n):
        R = RS[i]
        for j in range(k):
            for r in range(3):
                c[r] = P[i, r] + R[r, 0] * local_c[j, 0] + R[r, 1] * local_c[j, 1] + R[r, 2] * local_c[j, 2]
            for l in range(m):
                if _obb_overlap(c, R, halves[j], oc[l], oR[l], oh[l], tol):
                    return i, j, l
    return -1, -1, -1


def obb_overlap(b1: Box, b2: Box, tol: float = TOUCH_TOL_M) -> bool:
    """True when ``b1`` and ``b2`` interfere (penetrate by more than ``tol``)."""
    return bool(_obb_overlap(b1.center, b1.R, b1.half, b2.center, b2.R, b2.half, tol))


@dataclass(frozen=True)
class UnitShape:
    """Dimensions of a supply unit and its coupler, SI (see module docstring)."""

    half_length: float     # along local x
    depth: float           # coupler face to guide-wheel tip
    half_height: float     # along local z
    head_depth: float
    wheel_depth: float = 0.03       # how far the thin guide wheel sticks out of the body
    wheel_half_length: float = 0.001
    wheel_half_height: float = 0.01

    def boxes(self, pose: dict[str, float], with_unit: bool, tag: str = "") -> list[Box]:
        """World boxes of the coupler (and the unit, if carried) at ``pose``."""
        p = np.array([pose["x"], pose["y"], pose["z"]])
        R = rot_x(pose["a"]) @ rot_z(pose["b"])
        gap = COUPLING_GAP_M   # the coupler's face stands off the unit's back by its pins
        out = [self._box(f"coupler{tag}", p, R, (0.0, gap + 0.5 * (self.head_depth - gap), 0.0),
                         (0.5 * self.half_length, 0.5 * (self.head_depth - gap), 0.5 * self.half_height))]
        if with_unit:
            body = self.depth - self.wheel_depth
            out.append(self._box(f"unit{tag}", p, R, (0.0, -0.5 * body, 0.0),
                                 (self.half_length, 0.5 * body, self.half_height)))
            out.append(self._box(f"guide wheel{tag}", p, R, (0.0, -body - 0.5 * self.wheel_depth, 0.0),
                                 (self.wheel_half_length, 0.5 * self.wheel_depth, self.wheel_half_height)))
        return out

    @staticmethod
    def _box(name, p, R, local_center, half) -> Box:
        return Box(name, p + R @ np.asarray(local_center, float), R, np.asarray(half, float))

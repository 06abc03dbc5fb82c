"""Design points of ``fogwind sweep``: the grid of ``--set KEY=V1,V2,...`` axes.

Keys (each a design question a process engineer asks):

- ``tension_g``: the winding tension set point [g] (every layer: it replaces the spec's
  tension profile, as ``fogwind program --tension`` does);
- ``speed_dps``: the winding speed [dps]; ``slow_speed_dps``: the slow-zone speed [dps];
- ``jog_zone_deg``: the slow zone's (jog zone's) width [deg];
- ``pattern``: the winding pattern (``quadrupole``, ``octupole``, a layer string ``ABBA...``);
- ``loop1_kp`` ... ``loop2_kd``: both units' loop gains (the unit model's units).

The grid is the Cartesian product of the axes, in the order given (the last axis varies
fastest). Every point winds the same coils (see :mod:`fogwind.production.study`).
"""

from __future__ import annotations

import itertools
import math
from typing import Any

from fogwind.errors import InputError

OPERATING_KEYS = ("tension_g", "speed_dps", "slow_speed_dps", "jog_zone_deg")
GAIN_KEYS = tuple(f"{loop}_{k}" for loop in ("loop1", "loop2") for k in ("kp", "ki", "kd"))
SWEEP_KEYS = (*OPERATING_KEYS, "pattern", *GAIN_KEYS)
MAX_POINTS = 1000


def parse_axes(items: list[str]) -> dict[str, list[Any]]:
    """``["tension_g=4,6,8", "pattern=quadrupole,octupole"]`` -> ``{"tension_g": [4.0, 6.0, 8.0], ...}``.

    Every mistake is one InputError naming ``--set`` and the item.
    """
    axes: dict[str, list[Any]] = {}
    for item in items:
        key, sep, values = item.partition("=")
        key = key.strip()
        if not sep or not values.strip():
            raise InputError(f"--set {item!r}: write KEY=V1,V2,... (keys: {', '.join(SWEEP_KEYS)})")
        if key not in SWEEP_KEYS:
            raise InputError(f"--set {item!r}: unknown key {key!r} (keys: {', '.join(SWEEP_KEYS)})")
        if key in axes:
            raise InputError(f"--set {item!r}: {key} is given twice; list all its values in one --set")
        raw = [v.strip() for v in values.split(",")]
        if any(not v for v in raw):
            raise InputError(f"--set {item!r}: an empty value in the list")
        if key == "pattern":
            axes[key] = raw
            continue
        parsed = []
        for v in raw:
            try:
                number = float(v)
            except ValueError:
                raise InputError(f"--set {item!r}: {v!r} is not a number") from None
            if not math.isfinite(number) or (key in GAIN_KEYS and number < 0):
                raise InputError(f"--set {item!r}: {v!r} must be a finite number{' >= 0' if key in GAIN_KEYS else ''}")
            parsed.append(number)
        axes[key] = parsed
    if not axes:
        raise InputError(f"sweep: give at least one --set KEY=V1,V2,... (keys: {', '.join(SWEEP_KEYS)})")
    points = math.prod(len(v) for v in axes.values())
    if points > MAX_POINTS:
        raise InputError(f"--set: {points} design points; keep the grid at most {MAX_POINTS}")
    return axes


def grid(axes: dict[str, list[Any]]) -> list[dict[str, Any]]:
    """The design points: one dict per combination (last axis fastest)."""
    names = list(axes)
    return [dict(zip(names, combo)) for combo in itertools.product(*(axes[n] for n in names))]


def label(point: dict[str, Any]) -> str:
    """``tension_g=4 speed_dps=60``: a point's name in the table and the plot."""
    return " ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in point.items())


def point_design(spec, point: dict[str, Any], base: dict[str, Any]):
    """The :class:`~fogwind.production.fast_wind.Design` of one point: ``base`` keyword
    arguments of :func:`~fogwind.production.design.design_of` with the point's values over them."""
    from fogwind.production.design import design_of

    kwargs = dict(base)
    kwargs.update({k: point[k] for k in OPERATING_KEYS if k in point})
    gains = {k: point[k] for k in GAIN_KEYS if k in point}
    name = label(point)
    try:
        coil = spec.with_pattern(point["pattern"]) if "pattern" in point else spec
        return design_of(coil, gains=gains or None, label=name, parameters=point, **kwargs)
    except InputError as exc:
        raise InputError(f"--set: design point {name}: {exc}") from None

"""The program commands' ranges applied to values given elsewhere: CLI options, spec keys.

A value that becomes a program command's parameter (``--speed`` becomes ``speed``, a tension
profile's layer tension becomes ``set_tension``) is refused before any work with the range
the command itself refuses, from the one registry (:data:`fogwind.program.commands.REGISTRY`,
the ranges ``fogwind commands`` lists).
"""

from __future__ import annotations

import math

from fogwind.errors import InputError


def check_in_range(where: str, value: float | None, command: str, param: str = "value") -> None:
    """Refuse ``value`` (in the parameter's unit) if the ``command``'s parameter ``param`` would:
    an :class:`~fogwind.errors.InputError` ``"WHERE VALUE: must lie in LO..HI UNIT (the range of
    the COMMAND command)"`` (or ``must be a finite number``). None is not checked (not given)."""
    if value is None:
        return
    from fogwind.program.commands import REGISTRY

    p = REGISTRY[command].param(param)
    if not math.isfinite(value):
        raise InputError(f"{where} {value}: must be a finite number of {p.unit}")
    if value < p.minimum or value > p.maximum:
        raise InputError(f"{where} {value:g}: must lie in {p.minimum:g}..{p.maximum:g} {p.unit} "
                         f"(the range of the {command} command)")

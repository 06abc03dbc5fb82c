"""Temperature-rate fields over the coil cross-section: dT/dt(r, x) in K/s.

A field is any callable ``f(r_m, x_m) -> K/s`` on numpy arrays. The built-in ones are
scaled by the coil's winding extents so that ``amplitude`` is the rate *difference*
across the winding (radial, axial) or the rate at the heated face (one-sided):

- ``radial``: uniform radial gradient, zero at mid-thickness,
  ``a (r - r_mid) / (r_out - r_in)``;
- ``axial``: uniform axial gradient, zero at mid-width, ``a (x - W/2) / W``;
- ``one-sided``: heat entering through the flange at x = 0, decaying into the
  winding over a quarter of its width, ``a exp(-x / (W/4))``.

User fields are expressions in ``r`` and ``x`` (metres) such as
``"1e-3 * (r - r_in) * x / W"``, checked against a whitelist before evaluation.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from typing import Callable

import numpy as np

from fogwind.errors import InputError

Field = Callable[[np.ndarray, np.ndarray], np.ndarray]
BUILTIN_FIELDS = ("radial", "axial", "one-sided")


@dataclass(frozen=True)
class WindingExtent:
    """Where the winding is: inner and outer fiber surfaces (m) and width (m)."""

    r_in: float
    r_out: float
    width: float

    @classmethod
    def of_plan(cls, plan, fiber_diameter_m: float, width_m: float) -> "WindingExtent":
        """The extent of a wind plan's turns: innermost and outermost fiber surface [m] and the winding
        width ``width_m`` [m]."""
        r = plan.turns.r_m
        return cls(float(r.min()) - fiber_diameter_m / 2, float(r.max()) + fiber_diameter_m / 2, width_m)


def builtin_field(name: str, extent: WindingExtent, amplitude_k_per_s: float) -> Field:
    """One of :data:`BUILTIN_FIELDS` on ``extent`` with ``amplitude_k_per_s``."""
    a = amplitude_k_per_s
    r_mid = 0.5 * (extent.r_in + extent.r_out)
    thickness = extent.r_out - extent.r_in
    w = extent.width
    if name == "radial":
        return lambda r, x: a * (np.asarray(r) - r_mid) / thickness
    if name == "axial":
        return lambda r, x: a * (np.asarray(x) - w / 2.0) / w
    if name == "one-sided":
        return lambda r, x: a * np.exp(-np.asarray(x) / (w / 4.0)) + 0.0 * np.asarray(r)
    raise InputError(f"unknown field {name!r}; use one of {', '.join(BUILTIN_FIELDS)} or an expression in r and x")


_ALLOWED_FUNCS = {
    "exp": np.exp, "log": np.log, "sqrt": np.sqrt, "sin": np.sin, "cos": np.cos, "tanh": np.tanh,
    "abs": np.abs, "where": np.where, "minimum": np.minimum, "maximum": np.maximum,
}
_ALLOWED_NODES = (
    ast.Expression, ast.BinOp, ast.UnaryOp, ast.Constant, ast.Name, ast.Load, ast.Call, ast.Compare,
    ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow, ast.USub, ast.UAdd, ast.Mod,
    ast.Lt, ast.Gt, ast.LtE, ast.GtE,
)


def expression_field(text: str, extent: WindingExtent, source: str = "--field") -> Field:
    """A field from an expression in ``r``, ``x`` (m) and the names ``r_in``, ``r_out``, ``W``.

    Allowed: numbers, + - * / ** %, comparisons, and exp log sqrt sin cos tanh abs where
    minimum maximum. Anything else is an InputError naming what is not allowed.
    """
    from fogwind import limits

    max_chars = int(limits.limit("expression_chars"))
    if len(text) > max_chars:
        raise InputError(f"{source}: the expression is {len(text)} characters long, above the limit "
                         f"expression_chars = {max_chars}")
    try:
        tree = ast.parse(text, mode="eval")
    except (SyntaxError, ValueError) as exc:
        raise InputError(f"{source}: not an expression: {getattr(exc, 'msg', exc)} in {text!r}") from None
    nodes = [n for n in ast.walk(tree) if not isinstance(n, (ast.Load, ast.operator, ast.unaryop, ast.cmpop))]
    max_nodes = int(limits.limit("expression_nodes"))
    if len(nodes) > max_nodes:
        raise InputError(f"{source}: the expression has {len(nodes)} terms, above the limit "
                         f"expression_nodes = {max_nodes} ({text[:40]!r}...)")
    max_exp = limits.limit("expression_exponent")
    names = {"r", "x", "r_in", "r_out", "W", *_ALLOWED_FUNCS}
    for node in ast.walk(tree):
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow) and isinstance(node.right, ast.Constant) \
                and isinstance(node.right.value, (int, float)) and abs(node.right.value) > max_exp:
            raise InputError(f"{source}: exponent {node.right.value:g} in {text!r} is above the limit "
                             f"expression_exponent = {max_exp:g}")
        if isinstance(node, ast.Constant) and not isinstance(node.value, (int, float)) or isinstance(node, ast.Constant) \
                and isinstance(node.value, bool):
            raise InputError(f"{source}: only numbers may be written in a field expression ({text!r})")
        if isinstance(node, ast.Constant):
            node.value = float(node.value)   # float arithmetic: 9**9**9 overflows at once, not after hours
        if not isinstance(node, _ALLOWED_NODES):
            raise InputError(f"{source}: {type(node).__name__} is not allowed in a field expression ({text!r})")
        if isinstance(node, ast.Name) and node.id not in names:
            raise InputError(
                f"{source}: unknown name {node.id!r} in {text!r}; use r, x, r_in, r_out, W and "
                f"{', '.join(_ALLOWED_FUNCS)}"
            )
        if isinstance(node, ast.Call) and not (isinstance(node.func, ast.Name) and node.func.id in _ALLOWED_FUNCS):
            raise InputError(f"{source}: only the functions {', '.join(_ALLOWED_FUNCS)} may be called ({text!r})")
    code = compile(tree, source, "eval")
    consts = {"r_in": extent.r_in, "r_out": extent.r_out, "W": extent.width, **_ALLOWED_FUNCS}

    def field(r, x):
        r = np.asarray(r, dtype=float)
        x = np.asarray(x, dtype=float)
        try:
            with np.errstate(all="ignore"):
                value = eval(code, {"__builtins__": {}}, {**consts, "r": r, "x": x})  # noqa: S307 - whitelisted AST
        except (ArithmeticError, ValueError, TypeError) as exc:
            raise InputError(f"{source}: {text!r} cannot be evaluated on the coil ({exc})") from None
        out = np.broadcast_to(np.asarray(value, dtype=float), np.broadcast(r, x).shape)
        if not np.isfinite(out).all():
            raise InputError(f"{source}: {text!r} is not a finite number at every turn (inf or nan)")
        return out

    return field

"""A method call's arguments checked before the controller acts, and a refused call read back.

What any client may send is checked against the method's signature (:mod:`fogwind.opcua.model`)
before the machine sees it (OPC UA Part 4, Call): too few arguments answer BadArgumentsMissing,
too many BadTooManyArguments; an argument of the wrong type (``Dwell("x")``) answers
BadInvalidArgument with BadTypeMismatch in that argument's InputArgumentResults; a value outside
its choices (``SetBrake("Q", true)``: no unit Q) or a number that is not finite BadInvalidArgument
with BadInvalidArgument in its InputArgumentResults. The machine is left as it was (no command
runs, no safe stop). A client names the argument from the per-argument results
(:func:`refusal_message`).
"""

from __future__ import annotations

import math
from typing import Any

from fogwind.opcua.model import Method
from fogwind.vocabulary import AXIS_NAMES, FAULT_KINDS, UNIT_NAMES, TensionState

#: the values an argument may take, by name (``method.argument`` where a name means different
#: things); "" (a String) and 0 (``ride``) stand for an absent optional argument
CHOICES: dict[str, tuple] = {
    "unit": UNIT_NAMES,
    "inject_fault.unit": UNIT_NAMES + ("",),
    "axes": ("all",) + AXIS_NAMES + ("",),
    "axis": AXIS_NAMES + ("",),
    "pose": ("payout", "ride"),
    "state": tuple(s.value for s in TensionState),
    "direction": (1, -1),
    "configuration": ("a", "b", "c", "d"),
    "kind": FAULT_KINDS,
    "ride": (0, 1, 2),
}


def _choices(method: Method, name: str) -> tuple | None:
    return CHOICES.get(f"{method.backend}.{name}", CHOICES.get(name)) if method.backend else None


def argument_problem(method: Method, index: int, variant: Any) -> tuple[int, str] | None:
    """(status code, why) when input ``index`` of ``method`` is not acceptable, else None."""
    from asyncua import ua

    arg = method.inputs[index]
    got = variant.VariantType.name   # the model's type names are OPC UA's (Double, String, ...)
    if got != arg.type or isinstance(variant.Value, list):
        return ua.StatusCodes.BadTypeMismatch, f"{arg.type} expected, got {got}"
    value = variant.Value
    if arg.type == "Double" and not math.isfinite(value) and not (arg.optional and math.isnan(value)):
        return ua.StatusCodes.BadInvalidArgument, f"a finite number expected, got {value}"
    choices = _choices(method, arg.name)
    if choices is not None and value not in choices:
        shown = ", ".join(repr(c) for c in choices if c not in ("", 0))
        return ua.StatusCodes.BadInvalidArgument, f"{value!r} is not one of {shown}"
    return None


def check_arguments(method: Method, inputs: list) -> Any:
    """None when ``inputs`` (Variants) fit ``method``'s signature; else the call's refusal."""
    from asyncua import ua

    result = ua.CallMethodResult()
    if len(inputs) != len(method.inputs):
        result.StatusCode = ua.StatusCode(ua.StatusCodes.BadArgumentsMissing if len(inputs) < len(method.inputs)
                                          else ua.StatusCodes.BadTooManyArguments)
        return result
    problems = [argument_problem(method, i, v) for i, v in enumerate(inputs)]
    if not any(problems):
        return None
    result.StatusCode = ua.StatusCode(ua.StatusCodes.BadInvalidArgument)
    result.InputArgumentResults = [ua.StatusCode(p[0] if p else ua.StatusCodes.Good) for p in problems]
    return result


def refusal_message(method: Method, result: Any, inputs: list) -> str:
    """One line for a call the server refused with a Bad status (a CallMethodResult), naming the
    arguments it refused and why, as far as this side can tell."""
    from asyncua import ua

    code = result.StatusCode
    text = f"{method.name}: the controller refused the call: {code.name}"
    bad = [(i, r) for i, r in enumerate(result.InputArgumentResults or []) if not r.is_good()]
    if bad:
        parts = []
        for i, r in bad:
            name = method.inputs[i].name if i < len(method.inputs) else f"#{i + 1}"
            why = argument_problem(method, i, inputs[i]) if i < min(len(method.inputs), len(inputs)) else None
            parts.append(f"{name}: {r.name}" + (f" ({why[1]})" if why else ""))
        text += " (" + "; ".join(parts) + ")"
    elif code.value in (ua.StatusCodes.BadArgumentsMissing, ua.StatusCodes.BadTooManyArguments):
        text += f" ({len(inputs)} arguments sent, it takes {len(method.inputs)}: " + \
                ", ".join(a.name for a in method.inputs) + ")"
    return text + "; nothing moved"


class CallRefused(Exception):
    """The server answered a method call with a Bad status (its one-line reading: :func:`refusal_message`)."""


async def call_method(parent: Any, method_id: Any, method: Method, inputs: list) -> list:
    """Call ``method`` (node ``method_id`` under ``parent``, an asyncua Node) with ``inputs``
    (Variants); its output values, or :class:`CallRefused` for a Bad status (a refused call,
    not a lost link: the per-argument results name what was refused)."""
    from asyncua import ua

    request = ua.CallMethodRequest()
    request.ObjectId, request.MethodId, request.InputArguments = parent.nodeid, method_id, list(inputs)
    result = (await parent.session.call([request]))[0]
    if not result.StatusCode.is_good():
        raise CallRefused(refusal_message(method, result, list(inputs)))
    return [v.Value for v in result.OutputArguments or []]

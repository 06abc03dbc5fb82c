"""Loading TOML parameter files into validated pydantic models.

Every error names the file and the dotted key, e.g.
``scenario.toml: plant.J_s: must be > 0 (got -1)``.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ConfigDict, ValidationError

from fogwind.errors import InputError

M = TypeVar("M", bound=BaseModel)


class StrictModel(BaseModel):
    """Base for parameter models: unknown keys are errors, values are validated on assignment."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True, frozen=False, allow_inf_nan=False)


def read_toml(path: str | Path) -> dict[str, Any]:
    """Read a TOML file; a missing file or a syntax error becomes one InputError line."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a directory, expected a TOML file") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read: {exc.strerror or exc.__class__.__name__}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise InputError(f"{path}:{line}:{col}: byte 0x{data[exc.start]:02x} is not UTF-8 text; "
                         "save the file as UTF-8") from None
    try:
        return tomllib.loads(text.removeprefix("\ufeff"))
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: TOML syntax error: {exc}") from None


#: unit suffixes of key names (``diameter_um``) and their scale, per quantity, for the hint that
#: a value was given in another unit of the same quantity
KEY_UNIT_SCALES = ({"um": 1e-6, "mm": 1e-3, "m": 1.0, "km": 1e3}, {"g": 1.0, "mg": 1e-3, "kg": 1e3},
                   {"s": 1.0, "ms": 1e-3}, {"hz": 1.0, "khz": 1e3})
_PYDANTIC_PREFIXES = ("Value error, ", "Assertion failed, ")


def _fields_at(model: type[BaseModel] | None, loc: tuple) -> list[str]:
    """The field names of the (nested) model table at ``loc`` (empty when unknown)."""
    for part in loc:
        if model is None:
            return []
        field = model.model_fields.get(str(part))
        sub = field.annotation if field is not None else None
        model = sub if isinstance(sub, type) and issubclass(sub, BaseModel) else None
    return list(model.model_fields) if model is not None else []


def _other_unit_hint(key: str, value: Any, err: dict) -> str:
    """``; did you give it in mm? 0.165 mm = 165 um`` when the value of a unit-suffixed key
    misses its range by a unit's scale and another unit of the quantity brings it inside."""
    ctx = err.get("ctx") or {}
    bound = next(((op, ctx[op]) for op in ("ge", "gt", "le", "lt") if op in ctx), None)
    if bound is None or isinstance(value, bool) or not isinstance(value, (int, float)) or "_" not in key:
        return ""
    suffix = key.rsplit("_", 1)[1].lower()
    for scales in KEY_UNIT_SCALES:
        if suffix not in scales:
            continue
        here = scales[suffix]
        op, limit = bound
        fits = {"ge": lambda x: x >= limit, "gt": lambda x: x > limit, "le": lambda x: x <= limit,
                "lt": lambda x: x < limit}[op]
        options = sorted((abs(math.log10(f / here)), u, value * f / here) for u, f in scales.items() if u != suffix)
        for _, unit, converted in options:
            if fits(converted):
                return f"; was it given in {unit}? {value:g} {unit} = {converted:g} {suffix}"
    return ""


def format_validation_error(source: str, exc: ValidationError, model: type[BaseModel] | None = None) -> str:
    """One line per problem: ``source: dotted.key: message``; joined with '; '.

    With the ``model`` validated, an unknown key names the nearest known key of its table
    ("did you mean ...?"), and the required key it misspelt is not reported a second time;
    pydantic's own wording ("Value error, ...") is not shown."""
    import difflib

    errors = exc.errors()
    meant: set[tuple] = set()
    hints: dict[int, str] = {}
    for i, err in enumerate(errors):
        if err["type"] == "extra_forbidden":
            near = difflib.get_close_matches(str(err["loc"][-1]), _fields_at(model, err["loc"][:-1]), n=1, cutoff=0.6)
            if near:
                hints[i] = f"; did you mean {near[0]!r}?"
                meant.add((*err["loc"][:-1], near[0]))
    parts = []
    for i, err in enumerate(errors):
        if err["type"] == "missing" and tuple(err["loc"]) in meant:
            continue
        loc = ".".join(str(p) for p in err["loc"]) or "<root>"
        msg = err["msg"]
        for prefix in _PYDANTIC_PREFIXES:
            msg = msg.removeprefix(prefix)
        if err["type"] == "extra_forbidden":
            msg = "unknown key" + hints.get(i, " (check the spelling; see the documented keys)")
        elif err["type"] == "missing":
            msg = "required key is missing"
        elif "input" in err and err["type"] not in ("missing",) and not isinstance(err["input"], dict):
            msg = f"{msg} (got {err['input']!r}{_other_unit_hint(str(err['loc'][-1]), err['input'], err)})"
        parts.append(f"{source}: {loc}: {msg}")
    return "; ".join(parts)


def validate(model: type[M], data: dict[str, Any], source: str) -> M:
    """Validate ``data`` as ``model``; errors become one InputError naming ``source`` and keys."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise InputError(format_validation_error(source, exc, model)) from None


def load_model(model: type[M], path: str | Path) -> M:
    """Read a TOML file and validate it as ``model``."""
    return validate(model, read_toml(path), str(path))


def merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    """``over`` merged into ``base`` table by table (a new dict; neither is changed)."""
    merged = dict(base)
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def with_values(obj: StrictModel, values: dict[str, Any], tables: tuple[str, ...], source: str) -> StrictModel:
    """A copy of ``obj`` with dotted keys inside its sub-models ``tables`` set
    (``{"plant.k1": 12.0}``); an unknown key or a value the table rejects is one InputError
    naming ``source`` and the key."""
    data: dict[str, dict[str, Any]] = {}
    for key, value in values.items():
        top, _, rest = key.partition(".")
        if top not in tables or not rest:
            raise InputError(f"{source}: {key}: only keys inside {', '.join(tables)} can be set")
        data[top] = with_value(data.get(top, getattr(obj, top).model_dump()), rest, value, f"{source}: {key}")
    return obj.model_copy(update={top: validate(type(getattr(obj, top)), d, f"{source} [{top}]")
                                  for top, d in data.items()})


def with_value(data: dict[str, Any], dotted: str, value: Any, source: str) -> dict[str, Any]:
    """Copy of the nested dict ``data`` with the existing key ``dotted`` (``a.b.c``) set to
    ``value``; an unknown key or a non-table on the way is one InputError naming ``source``."""
    head, _, rest = dotted.partition(".")
    if head not in data:
        raise InputError(f"{source}: unknown key {head!r}")
    out = dict(data)
    if rest:
        if not isinstance(data[head], dict):
            raise InputError(f"{source}: {head!r} is not a table")
        out[head] = with_value(data[head], rest, value, source)
    else:
        out[head] = value
    return out

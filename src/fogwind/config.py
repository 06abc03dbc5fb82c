"""Loading TOML parameter files into validated pydantic models.

Every error names the file and the dotted key, e.g.
``scenario.toml: plant.J_s: must be > 0 (got -1)``.
"""

from __future__ import annotations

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


def format_validation_error(source: str, exc: ValidationError) -> str:
    """One line per problem: ``source: dotted.key: message``; joined with '; '."""
    parts = []
    for err in exc.errors():
        loc = ".".join(str(p) for p in err["loc"]) or "<root>"
        msg = err["msg"]
        if err["type"] == "extra_forbidden":
            msg = "unknown key (check the spelling; see the documented keys)"
        elif err["type"] == "missing":
            msg = "required key is missing"
        elif "input" in err and err["type"] not in ("missing",) and not isinstance(err["input"], dict):
            msg = f"{msg} (got {err['input']!r})"
        parts.append(f"{source}: {loc}: {msg}")
    return "; ".join(parts)


def validate(model: type[M], data: dict[str, Any], source: str) -> M:
    """Validate ``data`` as ``model``; errors become one InputError naming ``source`` and keys."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise InputError(format_validation_error(source, exc)) from None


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

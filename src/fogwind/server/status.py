"""The status object and its changes: what a subscriber is sent.

The machine service publishes the whole status (a nested dict of JSON values; see
``docs/reference/api.md`` for every field) after each change it sees, at most at its
publish rate. A subscriber is sent only the fields that changed since what it was last
sent, as a nested dict of those leaves (``{"units": {"A": {"tension_g": 6.02}}}``); a leaf
that disappeared is sent as None. ``fields`` narrows a subscription to some top-level
objects or dotted paths (``["units", "run.turns"]``).
"""

from __future__ import annotations

from typing import Any, Iterable

#: the status object's top-level objects
OBJECTS = ("server", "machine", "units", "axes", "interpreter", "run", "job", "jobs", "resumable")


def flatten(obj: Any, prefix: str = "") -> dict[str, Any]:
    """``{"a": {"b": 1}}`` -> ``{"a.b": 1}``; lists and scalars are leaves, an empty dict has none."""
    if isinstance(obj, dict):
        out: dict[str, Any] = {}
        for k, v in obj.items():
            out.update(flatten(v, f"{prefix}.{k}" if prefix else str(k)))
        return out
    return {prefix: obj}


def unflatten(flat: dict[str, Any]) -> dict[str, Any]:
    """The inverse of :func:`flatten`."""
    out: dict[str, Any] = {}
    for path, value in flat.items():
        node = out
        *parents, leaf = path.split(".")
        for p in parents:
            if not isinstance(node.get(p), dict):
                node[p] = {}
            node = node[p]
        node[leaf] = value
    return out


def select(flat: dict[str, Any], fields: Iterable[str] | None) -> dict[str, Any]:
    """The leaves under any of ``fields`` (dotted prefixes; None: all)."""
    if fields is None:
        return flat
    prefixes = tuple(fields)
    return {k: v for k, v in flat.items() if any(k == p or k.startswith(p + ".") for p in prefixes)}


def changes(old: dict[str, Any], new: dict[str, Any]) -> dict[str, Any]:
    """The leaves of ``new`` that differ from ``old`` (flat dicts), and None for those gone.

    A leaf that became an object (``fault: None`` -> ``fault.kind: ...``) is sent as the
    object's leaves, an object that became a leaf as that leaf: neither also as gone."""
    out = {k: v for k, v in new.items() if k not in old or old[k] != v}
    parents = {k.rsplit(".", i)[0] for k in new for i in range(1, k.count(".") + 1)}
    for k in old:
        if k in new or k in parents:
            continue
        prefixes = [k.rsplit(".", i)[0] for i in range(1, k.count(".") + 1)]
        if not any(p in new for p in prefixes):
            out[k] = None
    return out


def unknown_fields(fields: Iterable[str]) -> list[str]:
    """The entries of a subscription's ``fields`` that name no top-level object."""
    return [f for f in fields if f.split(".", 1)[0] not in OBJECTS]

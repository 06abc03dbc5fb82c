"""Helpers shared by the CLI modules: JSON output, report folders, plotting backend."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import typer


def _default(obj: Any):
    try:
        import numpy as np
    except ImportError:  # pragma: no cover
        np = None
    if np is not None:
        if isinstance(obj, np.integer):
            return int(obj)
        if isinstance(obj, np.floating):
            return _finite(float(obj))
        if isinstance(obj, np.ndarray):
            return obj.tolist()
        if isinstance(obj, np.bool_):
            return bool(obj)
    if isinstance(obj, Path):
        return str(obj)
    if hasattr(obj, "to_json"):
        return obj.to_json()
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def _finite(x: float):
    return x if math.isfinite(x) else None


def to_json_text(payload: Any) -> str:
    """JSON text of a result; NaN/inf become null (strict JSON)."""
    return json.dumps(_sanitize(payload), default=_default, indent=2)


def _sanitize(obj: Any):
    if isinstance(obj, float):
        return _finite(obj)
    if isinstance(obj, dict):
        return {str(k): _sanitize(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_sanitize(v) for v in obj]
    return obj


def print_json(payload: Any) -> None:
    """Print ``payload`` as the CLI's JSON (:func:`to_json_text`) on stdout."""
    typer.echo(to_json_text(payload))


def use_agg() -> None:
    """Select the non-interactive matplotlib backend (no screen on these machines)."""
    import matplotlib

    matplotlib.use("Agg", force=True)


def ensure_dir(path: str | Path) -> Path:
    """``mkdir -p`` (:func:`fogwind.outputs.make_folder`: an OS error is one line naming the path)."""
    from fogwind.outputs import make_folder

    return make_folder(path)


def html_table(header: list[str], rows: list[list]) -> str:
    """An HTML table of report cells, escaped; floats shown with 4 significant digits."""
    import html

    def cell(v: Any) -> str:
        return html.escape(f"{v:.4g}" if isinstance(v, float) else str(v))

    head = "".join(f"<th>{cell(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{cell(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><tr>{head}</tr>{body}</table>"



def add_group(app, name: str, help: str, commands: dict) -> None:
    """Attach the command group ``fogwind NAME`` to ``app``: ``commands`` maps each command's
    name to its module-level function (in the order ``NAME --help`` lists them)."""
    group = typer.Typer(help=help, no_args_is_help=True)
    for command, function in commands.items():
        group.command(command)(function)
    app.add_typer(group, name=name)

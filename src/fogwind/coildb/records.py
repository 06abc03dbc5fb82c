"""A recorded run as a row of the coil database (:data:`fogwind.coildb.schema.COLUMNS`).

:func:`wind_row` reads a run folder (``run.json``, and ``summary.json`` when the wind wrote
it: a run killed before its summary is recorded with its outcome and no figures). The coil's
identity: its name, fiber lot and mandrel id from the coil spec the run kept (``[fiber] lot``,
``[mandrel] id``), the order number from the MES order (``parameters.order``), the operator
(given by the caller: the console's login; else ``parameters.order.operator``; else the user
the run's process ran as), the machine (a controller's ``opcua://HOST:PORT``, the twin as
``twin@HOST``). :func:`report_row` and :func:`yield_row` record ``fogwind report`` and
``fogwind yield`` / ``sweep`` the same way.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import re
import socket
import tomllib
from pathlib import Path
from typing import Any

from fogwind.coildb.schema import VERDICTS
from fogwind.errors import InputError

SUMMARY_JSON = "summary.json"
_USER_IN_URL = re.compile(r"^(opcua://)[^@/]*@")


def utc(text: str | None) -> _dt.datetime | None:
    """An ISO 8601 time as an aware UTC datetime (a time without a zone is taken as UTC)."""
    if not text:
        return None
    t = _dt.datetime.fromisoformat(str(text))
    return t.replace(tzinfo=_dt.timezone.utc) if t.tzinfo is None else t.astimezone(_dt.timezone.utc)


def now_utc() -> _dt.datetime:
    """The current time, aware UTC, to the second."""
    return _dt.datetime.now(_dt.timezone.utc).replace(microsecond=0)


def machine_name(backend: str | None, host: str | None) -> str:
    """The machine a run wound on: a controller's endpoint (its user dropped), else ``twin@HOST``."""
    if backend and backend.startswith("opcua://"):
        return _USER_IN_URL.sub(r"\1", backend)
    name = backend or "twin"
    return f"{name}@{host}" if host else name


def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"{path}: file not found") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"{path}: cannot read it as JSON ({exc})") from None


def spec_identity(spec: Any) -> dict:
    """``{"coil", "fiber_lot", "mandrel_id"}`` of a run.json ``spec`` record (its TOML text or table)."""
    table = spec if isinstance(spec, dict) else {}
    if isinstance(table.get("toml"), str):
        try:
            table = tomllib.loads(table["toml"])
        except tomllib.TOMLDecodeError:
            table = {}
    fiber, mandrel = table.get("fiber") or {}, table.get("mandrel") or {}
    return {"coil": table.get("name"), "fiber_lot": _text(fiber.get("lot")), "mandrel_id": _text(mandrel.get("id"))}


def _text(value: Any) -> str | None:
    return None if value is None else str(value)


def verdict_of(summary: dict | None, where: str | Path = SUMMARY_JSON) -> tuple[str | None, list]:
    """``(verdict, failed limits)`` of a run's summary: ``PASS`` / ``FAIL`` and the failed limits as
    the summary lists them, or ``(None, [])`` when it carries no ``verdict`` key. The key may hold
    the word itself (the failed limits then in ``failed_limits``) or a table with it (``verdict``,
    ``status`` or ``result``; a boolean ``passed`` or ``pass``) and its failed limits (``failures``,
    as the acceptance verdict writes them, or ``failed`` / ``failed_limits``). Another word is an
    InputError naming ``where`` (the summary file)."""
    value = (summary or {}).get("verdict")
    if value is None:
        return None, []
    failed: Any = (summary or {}).get("failed_limits")
    if isinstance(value, dict):
        failed = next((value[k] for k in ("failures", "failed", "failed_limits") if k in value), failed)
        word = value.get("verdict", value.get("status", value.get("result")))
        passed = value.get("passed", value.get("pass"))
        if word is None and isinstance(passed, bool):
            word = "PASS" if passed else "FAIL"
        value = word
    word = str(value).upper() if value is not None else None
    if word not in VERDICTS:
        raise InputError(f"{where}: verdict {value!r}: expected PASS or FAIL")
    if failed is None:
        return word, []
    return word, list(failed) if isinstance(failed, (list, tuple)) else [failed]


def _acceptance(summary: dict | None) -> dict | None:
    """What a verdict table says beside its word and failures (coil class, limits, not judged)."""
    verdict = (summary or {}).get("verdict")
    if not isinstance(verdict, dict):
        return None
    return {k: verdict[k] for k in ("coil_class", "limits", "not_judged") if k in verdict} or None


def tension_figures(summary: dict) -> dict:
    """The coil's tension figures from its summary's paying rows: ``mean_g`` (sample-weighted),
    ``std_g_max``, ``avg_std_g_max`` (the worst layer's raw and 50 ms averaged std), ``min_g`` [gf]."""
    try:   # the acceptance work moves paying_rows to the layer statistics; either home serves
        from fogwind.runlog.layer_stats import paying_rows
    except ImportError:
        from fogwind.program.summary import paying_rows

    rows = [r for r in paying_rows(summary) if r.get("n")]
    if not rows:
        return {"mean_g": None, "std_g_max": None, "avg_std_g_max": None, "min_g": None}
    n = sum(r["n"] for r in rows)
    stds = [r["avg_std_g"] for r in rows if r.get("avg_std_g") is not None]
    return {"mean_g": sum(r["mean_g"] * r["n"] for r in rows) / n, "std_g_max": max(r["std_g"] for r in rows),
            "avg_std_g_max": max(stds) if stds else None, "min_g": min(r["min_g"] for r in rows)}


def run_id_of(meta: dict, folder: Path) -> str:
    """A run folder's id: the one run.json carries, else one made of its start, program and name."""
    if meta.get("run_id"):
        return str(meta["run_id"])
    key = f"{meta.get('created_utc')}|{(meta.get('program') or {}).get('sha256')}|{folder.name}"
    return hashlib.sha256(key.encode()).hexdigest()[:32]


def wind_row(folder: str | Path, *, operator: str | None = None) -> dict:
    """The row of a wind's run folder (see the module docstring); a folder that is not one is an InputError."""
    folder = Path(folder)
    meta = _read_json(folder / "run.json")
    if not isinstance(meta, dict) or meta.get("format") != "fogwind-run":
        raise InputError(f"{folder / 'run.json'}: not a fogwind run folder's run.json")
    summary = _read_json(folder / SUMMARY_JSON) if (folder / SUMMARY_JSON).is_file() else None
    params, outcome = meta.get("parameters") or {}, meta.get("outcome") or {}
    order, program = params.get("order") or {}, meta.get("program") or {}
    coil = (summary or {}).get("coil") or {}
    verdict, failed = verdict_of(summary, folder / SUMMARY_JSON)
    layers_wound = coil.get("layers_wound")
    return {
        "run_id": run_id_of(meta, folder), "kind": "wind", "started_utc": utc(meta.get("created_utc")),
        "ended_utc": utc(outcome.get("ended_utc")), "recorded_utc": now_utc(),
        "machine": machine_name(params.get("backend"), meta.get("host")), "host": meta.get("host"),
        "folder": str(folder.resolve()), **spec_identity(meta.get("spec")),
        "spec_path": (meta.get("spec") or {}).get("path") if isinstance(meta.get("spec"), dict) else None,
        "program_path": program.get("path"), "program_sha256": program.get("sha256"),
        "order_number": _text(order.get("order_number")),
        "operator": operator or _text(order.get("operator")) or meta.get("user"),
        "outcome": outcome.get("status") or "killed", "commands_done": outcome.get("completed"),
        "commands_total": outcome.get("total") or program.get("commands"),
        "layers_wound": len(layers_wound) if isinstance(layers_wound, list) else None,
        "layers_planned": coil.get("layers_planned"), "turns": coil.get("turns"), "plan_turns": coil.get("plan_turns"),
        "wound_m": (coil.get("fiber") or {}).get("wound_m"), "defects": coil.get("defects_total"),
        **(tension_figures(summary) if summary else {}), "machine_time_s": outcome.get("t_end_s"),
        "software_version": meta.get("software_version"),
        "figures": {"breaks": len((summary or {}).get("breaks") or []),
                    "faults": [f.get("kind") for f in (summary or {}).get("faults") or []],
                    "defects_by_kind": coil.get("defects_by_kind"), "order": order or None,
                    "summary": summary is not None, "acceptance": _acceptance(summary)},
        "verdict": verdict, "failed_limits": failed,
    }


def report_row(source: str | Path, out: str | Path | None, payload: dict) -> dict:
    """The row of a ``fogwind report`` of ``source`` (a run folder or a DAQ CSV) written to ``out``."""
    from fogwind import __version__

    source = Path(source)
    wind = None
    if (source / "run.json").is_file():
        meta = _read_json(source / "run.json")
        wind = {"run_id": run_id_of(meta, source),
                "machine": machine_name((meta.get("parameters") or {}).get("backend"), meta.get("host")),
                **spec_identity(meta.get("spec"))}
    where = str(Path(out).resolve()) if out is not None else None
    key = f"report|{wind['run_id'] if wind else source.resolve()}|{where}"
    channels = {c.get("name"): {"mean_g": (c.get("raw") or {}).get("mean_g"), "std_g": (c.get("raw") or {}).get("std_g"),
                                "avg_std_g": (c.get("averaged") or {}).get("std_g")} for c in payload.get("channels") or []}
    return {"run_id": hashlib.sha256(key.encode()).hexdigest()[:32], "kind": "report", "started_utc": now_utc(),
            "recorded_utc": now_utc(), "machine": wind["machine"] if wind else "daq", "host": socket.gethostname(),
            "folder": where, "coil": (wind or {}).get("coil"), "fiber_lot": (wind or {}).get("fiber_lot"),
            "mandrel_id": (wind or {}).get("mandrel_id"), "outcome": "truncated" if payload.get("truncated") else "done",
            "source_run_id": wind["run_id"] if wind else None, "software_version": __version__,
            "figures": {"source": str(source.resolve()), "samples": payload.get("samples"),
                        "duration_s": payload.get("duration_s"), "channels": channels},
            "verdict": None, "failed_limits": []}


def yield_row(summary: dict, out: str | Path) -> dict:
    """The row of a ``fogwind yield`` or ``sweep`` study whose summary was written to ``out``."""
    from fogwind import __version__

    where = str(Path(out).resolve())
    host = socket.gethostname()
    designs = [{"design": g.get("design"), "runs": g.get("runs"), "yield": g.get("yield"),
                "failures": g.get("failures"), "diverged": g.get("diverged")} for g in summary.get("designs") or []]
    runs = sum(int(g["runs"] or 0) for g in designs)
    identity = _spec_file_identity(summary.get("spec"))
    return {"run_id": hashlib.sha256(f"yield|{host}|{where}".encode()).hexdigest()[:32], "kind": "yield",
            "started_utc": now_utc(), "recorded_utc": now_utc(), "machine": f"fast-path@{host}", "host": host,
            "folder": where, **identity, "spec_path": _text(summary.get("spec")),
            "outcome": str(summary.get("command") or "yield"), "software_version": __version__,
            "figures": {"runs": runs, "seed": summary.get("seed"), "limits": summary.get("limits"), "designs": designs},
            "verdict": None, "failed_limits": []}


def _spec_file_identity(spec: Any) -> dict:
    """:func:`spec_identity` of a coil spec file (its name alone when it cannot be read)."""
    if not spec:
        return {"coil": None, "fiber_lot": None, "mandrel_id": None}
    try:
        identity = spec_identity({"toml": Path(str(spec)).read_text(encoding="utf-8")})
    except (OSError, UnicodeDecodeError):
        identity = {"coil": None, "fiber_lot": None, "mandrel_id": None}
    return {**identity, "coil": identity["coil"] or Path(str(spec)).stem}

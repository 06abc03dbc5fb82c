"""Past runs in the server's ``runs/`` folder, and the ones a kill left to resume.

A run folder is listed from its ``run.json`` alone (cheap); a run with no outcome that
the server is not running was cut short by a kill (``SIGKILL``, a power cut): the
server offers to resume it from its last checkpoint (:func:`fogwind.program.run.resume_point`),
as ``fogwind wind --resume`` does. A killed run that had completed its last command is
only missing its summary and report: :func:`finish_completed` writes them.
"""

from __future__ import annotations

import json
from pathlib import Path

from fogwind.errors import FogwindError
from fogwind.runlog.schema import RUN_JSON


def _meta(folder: Path) -> dict | None:
    try:
        meta = json.loads((folder / RUN_JSON).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return meta if isinstance(meta, dict) else None


def describe(folder: Path, running: str | None = None) -> dict | None:
    """``{"id", "program", "created_utc", "outcome", "message", "completed", "total",
    "report", "resumable"}`` of a run folder (None if it is none); ``outcome`` is
    ``running`` for the run in progress, ``killed`` for one that never closed."""
    meta = _meta(folder)
    if meta is None:
        return None
    outcome = meta.get("outcome") or {}
    status = outcome.get("status") or ("running" if folder.name == running else "killed")
    return {"id": folder.name, "program": (meta.get("program") or {}).get("path"),
            "created_utc": meta.get("created_utc"), "outcome": status, "message": outcome.get("message", ""),
            "completed": outcome.get("completed"), "total": outcome.get("total"),
            "report": (folder / "report.html").is_file(),
            "resumable": status not in ("completed", "running")}


def list_runs(runs_dir: Path, running: str | None = None) -> list[dict]:
    """Every run folder under ``runs_dir``, newest first."""
    if not runs_dir.is_dir():
        return []
    rows = [describe(p, running) for p in runs_dir.iterdir() if p.is_dir()]
    return sorted((r for r in rows if r), key=lambda r: (r["created_utc"] or "", r["id"]), reverse=True)


def run_folder(runs_dir: Path, run_id: str) -> Path:
    """The folder of run ``run_id`` (a direct child of ``runs_dir``); FogwindError if there is none."""
    if not run_id or "/" in run_id or "\\" in run_id or run_id.startswith("."):
        raise FogwindError(f"run {run_id!r}: not a run name")
    folder = runs_dir / run_id
    if _meta(folder) is None:
        raise FogwindError(f"run {run_id!r}: no such run")
    return folder


def killed(runs_dir: Path, running: str | None = None) -> list[dict]:
    """The runs a kill cut short, newest first, each with where it would go on:
    ``checkpoint`` (label), ``seq``, ``t_s``, or ``problem`` (why it cannot resume)."""
    from fogwind.program.run import resume_point

    out = []
    for row in list_runs(runs_dir, running):
        if row["outcome"] != "killed":
            continue
        try:
            point = resume_point(runs_dir / row["id"])
            row.update(checkpoint=point.label, seq=point.seq, t_s=point.t_s, problem=None)
        except FogwindError as exc:
            row.update(checkpoint=None, seq=None, t_s=None, problem=str(exc))
        out.append(row)
    return out


def finish_completed(runs_dir: Path) -> list[str]:
    """Write the summary and report of every run that completed but was killed before them."""
    from fogwind.program.wind_report import REPORT_FILE, finish_run_folder

    done = []
    for row in list_runs(runs_dir):
        folder = runs_dir / row["id"]
        if row["outcome"] == "completed" and not (folder / REPORT_FILE).is_file():
            finish_run_folder(folder)
            done.append(row["id"])
    return done

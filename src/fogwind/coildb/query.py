"""Reading the coil database: the filters of ``fogwind coils list | export | spc``, a row shown,
the CSV export, and :func:`import_runs` (run folders read back in, idempotently).

Times are UTC. ``--since DATE`` keeps runs started on or after DATE (``YYYY-MM-DD`` or an ISO
time), ``--until DATE`` those started before the end of that day (or before that time).
"""

from __future__ import annotations

import csv
import datetime as _dt
import io
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import sqlalchemy as sa

from fogwind.coildb import schema
from fogwind.coildb.store import CoilStore
from fogwind.errors import InputError

#: the columns of ``fogwind coils list``: (header, column, format)
LIST_COLUMNS = (("id", "id", "{}"), ("started UTC", "started_utc", "{:%Y-%m-%d %H:%M}"), ("kind", "kind", "{}"),
                ("machine", "machine", "{}"), ("coil", "coil", "{}"), ("order", "order_number", "{}"),
                ("fiber lot", "fiber_lot", "{}"), ("operator", "operator", "{}"), ("outcome", "outcome", "{}"),
                ("turns", "turns", "{}"), ("defects", "defects", "{}"), ("mean g", "mean_g", "{:.2f}"),
                ("avg std g", "avg_std_g_max", "{:.3f}"), ("verdict", "verdict", "{}"))
KIND_CHOICES = (*schema.KINDS, "all")
VERDICT_CHOICES = (*schema.VERDICTS, "none")


@dataclass
class Filters:
    """What ``fogwind coils list`` keeps (None: any); ``kind``: wind, report, yield or all."""

    since: str | None = None
    until: str | None = None
    machine: str | None = None
    verdict: str | None = None
    order: str | None = None
    fiber_lot: str | None = None
    kind: str = "wind"

    def clauses(self) -> list[Any]:
        """The WHERE clauses (bad values are InputErrors naming the option)."""
        c = schema.runs.c
        out: list[Any] = []
        if self.kind not in KIND_CHOICES:
            raise InputError(f"--kind {self.kind!r}: choose one of {', '.join(KIND_CHOICES)}")
        if self.kind != "all":
            out.append(c.kind == self.kind)
        if self.since is not None:
            out.append(c.started_utc >= _time(self.since, "--since"))
        if self.until is not None:
            out.append(c.started_utc < _time(self.until, "--until", end_of_day=True))
        if self.verdict is not None:
            word = self.verdict.upper() if self.verdict.lower() != "none" else "none"
            if word not in VERDICT_CHOICES:
                raise InputError(f"--verdict {self.verdict!r}: choose PASS, FAIL or none")
            out.append(c.verdict.is_(None) if word == "none" else c.verdict == word)
        for value, column in ((self.machine, c.machine), (self.order, c.order_number), (self.fiber_lot, c.fiber_lot)):
            if value is not None:
                out.append(column.like(value.replace("*", "%"), escape="\\") if "*" in value else column == value)
        return out


def _time(text: str, option: str, end_of_day: bool = False) -> _dt.datetime:
    """A ``--since`` / ``--until`` value as aware UTC (a bare date: its start, or with ``end_of_day`` the next day's)."""
    try:
        if len(text) == 10:
            day = _dt.date.fromisoformat(text)
            t = _dt.datetime.combine(day + _dt.timedelta(days=1 if end_of_day else 0), _dt.time())
        else:
            t = _dt.datetime.fromisoformat(text)
    except ValueError:
        raise InputError(f"{option} {text!r}: not a date (YYYY-MM-DD) or time (YYYY-MM-DDTHH:MM, UTC)") from None
    # aware UTC: PostgreSQL compares instants; SQLite the UTC text its rows were stored as
    return t.replace(tzinfo=_dt.timezone.utc) if t.tzinfo is None else t.astimezone(_dt.timezone.utc)


def select(store: CoilStore, filters: Filters, limit: int | None = None) -> list[dict]:
    """The rows ``filters`` keep, oldest first (``limit``: the newest that many)."""
    if limit is not None and limit < 1:
        raise InputError(f"--limit {limit}: must be at least 1")
    rows = store.select(filters.clauses())
    return rows[-limit:] if limit is not None else rows


def find(store: CoilStore, ref: str) -> dict:
    """One row by its id or its run id (or a unique prefix of 6 or more of its characters)."""
    c = schema.runs.c
    if ref.isdigit():
        rows = store.select([c.id == int(ref)])
    elif len(ref) >= 6:
        rows = store.select([c.run_id.like(ref.replace("%", "").replace("_", "\\_") + "%", escape="\\")])
    else:
        raise InputError(f"coils show {ref!r}: give a row id or at least 6 characters of a run id")
    if not rows:
        raise InputError(f"coils show {ref!r}: no such run in the coil database")
    if len(rows) > 1:
        raise InputError(f"coils show {ref!r}: {len(rows)} runs match; give more of the run id")
    return rows[0]


def jsonable(row: dict) -> dict:
    """A row with its times as ISO 8601 text (for ``--json``)."""
    return {k: (v.isoformat() if isinstance(v, _dt.datetime) else v) for k, v in row.items()}


def _cell(value: Any, fmt: str) -> str:
    return "-" if value is None else fmt.format(value)


def render_list(rows: list[dict]) -> str:
    """``fogwind coils list``'s table: one line a run, columns aligned, then how many."""
    header = [h for h, _, _ in LIST_COLUMNS]
    body = [[_cell(r.get(col), fmt) for _, col, fmt in LIST_COLUMNS] for r in rows]
    widths = [max(len(x) for x in column) for column in zip(header, *body)]
    lines = ["  ".join(x.ljust(w) for x, w in zip(line, widths)).rstrip() for line in [header, *body]]
    return "\n".join(lines + [f"{len(rows)} run{'s' if len(rows) != 1 else ''}"])


def render_row(row: dict) -> str:
    """``fogwind coils show``: every field of one run, one per line."""
    data = jsonable(row)
    width = max(len(k) for k in data)
    return "\n".join(f"{k.ljust(width)}  {'-' if v is None else (json.dumps(v) if isinstance(v, (dict, list)) else v)}"
                     for k, v in data.items())


def to_csv(rows: list[dict]) -> str:
    """The rows as CSV: a header of every column (``id`` first), JSON fields as JSON text, times ISO 8601."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    columns = ("id", *schema.COLUMNS)
    writer.writerow(columns)
    for row in rows:
        data = jsonable(row)
        writer.writerow(["" if data.get(k) is None else json.dumps(data[k]) if isinstance(data[k], (dict, list))
                         else data[k] for k in columns])
    return out.getvalue()


def run_folders(paths: list[Path]) -> list[Path]:
    """The run folders ``paths`` name: each a run folder, or a folder of run folders (one level down)."""
    found: list[Path] = []
    for path in paths:
        if (path / "run.json").is_file():
            found.append(path)
        elif path.is_dir():
            inner = sorted(p for p in path.iterdir() if (p / "run.json").is_file())
            if not inner:
                raise InputError(f"{path}: neither a run folder (no run.json) nor a folder of run folders")
            found += inner
        else:
            raise InputError(f"{path}: no such folder")
    return found


def import_runs(store: CoilStore, paths: list[Path]) -> list[tuple[Path, int]]:
    """Record every run folder of ``paths`` (:func:`run_folders`); ``(folder, row id)`` each. A run
    already recorded keeps its row (its id), updated from the folder: importing twice changes nothing."""
    from fogwind.coildb.records import wind_row

    return [(folder, store.record(wind_row(folder))) for folder in run_folders(paths)]


def kinds_count(store: CoilStore) -> dict[str, int]:
    """How many rows of each kind the database holds."""
    c = schema.runs.c
    with store.engine.connect() as conn:
        return dict(conn.execute(sa.select(c.kind, sa.func.count()).group_by(c.kind)).all())

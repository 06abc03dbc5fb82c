"""Recording runs in the coil database without ever breaking or losing one.

A :class:`CoilRecorder` is made before a run (so a bad ``--db`` value is refused before
anything moves: one line naming the option) and records the run after it. Whatever goes
wrong then (the server unreachable, the file unwritable, a database newer than the code)
the run has completed and its folder is written: the recorder says so once on its warning
channel, naming the folder ``fogwind coils import`` recovers it from, and goes on (a
server's next job tries again; after a success a new failure warns again).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable

from fogwind.coildb.location import DbTarget, resolve
from fogwind.errors import FogwindError


def _stderr(message: str) -> None:
    """Say ``message`` on stderr (a closed stderr loses the warning, never the run)."""
    try:
        print(message, file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass


class CoilRecorder:
    """Records runs in one coil database (``target``), warning through ``warn`` (default: stderr)."""

    def __init__(self, target: DbTarget, warn: Callable[[str], None] = _stderr):
        self.target = target
        self.warn = warn
        self._store = None
        self._warned = False

    def record_wind(self, folder: str | Path | None, operator: str | None = None) -> int | None:
        """Record a wind's run folder (None: a run that wrote none, nothing to record); its row id or None."""
        if folder is None:
            return None
        from fogwind.coildb.records import wind_row

        return self._record(lambda: wind_row(folder, operator=operator), Path(folder))

    def record_report(self, source: Path, out: Path | None, payload: dict) -> int | None:
        """Record a ``fogwind report`` of ``source`` written to ``out``; its row id or None."""
        from fogwind.coildb.records import report_row

        return self._record(lambda: report_row(source, out, payload), out)

    def record_yield(self, summary: dict, out: Path) -> int | None:
        """Record a yield or sweep study (its summary, written to ``out``); its row id or None."""
        from fogwind.coildb.records import yield_row

        return self._record(lambda: yield_row(summary, out), out)

    def _record(self, make_row: Callable[[], dict], folder: Path | None) -> int | None:
        if self.target.url is None:
            return None
        try:
            row = make_row()
            if self._store is None:
                from fogwind.coildb.store import CoilStore

                self._store = CoilStore.open(self.target)
            row_id = self._store.record(row)
        except Exception as exc:  # noqa: BLE001 - a run is never broken by its record; the folder keeps it
            self._store = None
            if not self._warned:
                self._warned = True
                where = f"; {folder} keeps the run (fogwind coils import {folder})" if folder is not None else ""
                self.warn(f"fogwind: warning: not recorded in the coil database: {_reason(exc, self.target)}{where}")
            return None
        self._warned = False
        return row_id

    def close(self) -> None:
        """Release the database's connections."""
        if self._store is not None:
            self._store.close()
            self._store = None


def _reason(exc: BaseException, target: DbTarget) -> str:
    """One line: a FogwindError's own (it names the database), else the database and the error."""
    if isinstance(exc, FogwindError):
        return str(exc)
    from fogwind.coildb.store import _reason as db_reason

    return f"{target.shown()} ({target.source}): {type(exc).__name__}: {db_reason(exc)}"


def coil_recorder(db: str | None, *, state: Path | None = None, option: str = "--db",
                  warn: Callable[[str], None] = _stderr) -> CoilRecorder:
    """A recorder on the database ``db`` names (:func:`fogwind.coildb.location.resolve`); a bad value
    is an InputError now, before the run."""
    return CoilRecorder(resolve(db, state=state, option=option), warn)

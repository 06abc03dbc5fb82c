"""Made-up coil records for the database's tests (every column of a row, as the recorder writes it)."""

from __future__ import annotations

import datetime as dt

from fogwind.coildb.schema import COLUMNS

T0 = dt.datetime(2026, 11, 2, 8, 0, tzinfo=dt.timezone.utc)


def coil_row(k: int, **fields) -> dict:
    """Coil ``k``: started ``k`` hours after :data:`T0` on machine twin@a, its figures made from ``k``."""
    row = {c: None for c in COLUMNS}
    row.update(run_id=f"run-{k:06d}", kind="wind", started_utc=T0 + dt.timedelta(hours=k), machine="twin@a",
               coil="small", outcome="completed", turns=30, defects=k % 3, mean_g=6.0 + 0.01 * k,
               avg_std_g_max=0.3 + 0.001 * k, figures={"k": k}, failed_limits=[])
    row.update(fields)
    return row

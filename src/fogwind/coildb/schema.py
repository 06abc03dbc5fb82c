"""The coil database's tables at the head revision (SQLAlchemy Core).

One table, ``runs``: one row per recorded run, keyed by ``run_id`` (a run folder's, kept
when the folder is imported again or a resumed run is recorded again). ``kind`` says what
ran: ``wind`` (a coil wound on the twin or a controller: ``fogwind wind``, a job of
``fogwind serve``), ``report`` (``fogwind report`` of a run folder; ``source_run_id`` names
the wind) or ``yield`` (``fogwind yield`` / ``sweep``: its figures in ``figures``). The
coil's figures are the paying units' while they wind (the wind summary's per-layer rows):
``mean_g`` the sample-weighted mean tension, ``std_g_max`` / ``avg_std_g_max`` the worst
layer's raw and 50 ms averaged std, ``min_g`` the lowest sample [gram-force]. ``verdict`` is
``PASS``, ``FAIL`` or NULL (the run's summary carried none), ``failed_limits`` the limits it
failed (a JSON list, empty when none or no verdict).

The migrations (``migrations/versions``) build exactly these tables; a test compares them.
"""

from __future__ import annotations

import sqlalchemy as sa

metadata = sa.MetaData()

#: the kinds of run the database records
KINDS = ("wind", "report", "yield")
#: the verdicts a coil may carry (NULL: none was given)
VERDICTS = ("PASS", "FAIL")

runs = sa.Table(
    "runs", metadata,
    sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
    sa.Column("run_id", sa.String(64), nullable=False, unique=True),
    sa.Column("kind", sa.String(16), nullable=False),
    sa.Column("started_utc", sa.DateTime(timezone=True), nullable=False, index=True),
    sa.Column("ended_utc", sa.DateTime(timezone=True)),
    sa.Column("recorded_utc", sa.DateTime(timezone=True), nullable=False),
    sa.Column("machine", sa.String(200), nullable=False, index=True),
    sa.Column("host", sa.String(200)),
    sa.Column("folder", sa.Text),
    sa.Column("coil", sa.String(200)),
    sa.Column("spec_path", sa.Text),
    sa.Column("program_path", sa.Text),
    sa.Column("program_sha256", sa.String(64)),
    sa.Column("order_number", sa.String(200), index=True),
    sa.Column("operator", sa.String(200)),
    sa.Column("fiber_lot", sa.String(200), index=True),
    sa.Column("mandrel_id", sa.String(200)),
    sa.Column("outcome", sa.String(32)),
    sa.Column("commands_done", sa.Integer),
    sa.Column("commands_total", sa.Integer),
    sa.Column("layers_wound", sa.Integer),
    sa.Column("layers_planned", sa.Integer),
    sa.Column("turns", sa.Integer),
    sa.Column("plan_turns", sa.Integer),
    sa.Column("wound_m", sa.Float),
    sa.Column("defects", sa.Integer),
    sa.Column("mean_g", sa.Float),
    sa.Column("std_g_max", sa.Float),
    sa.Column("avg_std_g_max", sa.Float),
    sa.Column("min_g", sa.Float),
    sa.Column("machine_time_s", sa.Float),
    sa.Column("source_run_id", sa.String(64)),
    sa.Column("software_version", sa.String(40)),
    sa.Column("figures", sa.JSON, nullable=False),
    # revision 0002: the acceptance verdict
    sa.Column("verdict", sa.String(4), index=True),
    sa.Column("failed_limits", sa.JSON, nullable=False),
)

#: the columns a row carries, in the table's order (``id`` is the database's)
COLUMNS = tuple(c.name for c in runs.columns if c.name != "id")
#: the per-coil figures an SPC chart may plot (numeric columns of a wind)
FIGURES = ("mean_g", "std_g_max", "avg_std_g_max", "min_g", "defects", "turns", "wound_m", "machine_time_s")

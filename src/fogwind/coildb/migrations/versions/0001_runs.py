"""The runs table: one row per recorded wind, report or yield run.

Revision ID: 0001
Revises: (none)
"""

import sqlalchemy as sa
from alembic import op

revision = "0001"
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    """Create ``runs`` and its indexes."""
    op.create_table(
        "runs",
        sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
        sa.Column("run_id", sa.String(64), nullable=False, unique=True),
        sa.Column("kind", sa.String(16), nullable=False),
        sa.Column("started_utc", sa.DateTime(timezone=True), nullable=False),
        sa.Column("ended_utc", sa.DateTime(timezone=True)),
        sa.Column("recorded_utc", sa.DateTime(timezone=True), nullable=False),
        sa.Column("machine", sa.String(200), nullable=False),
        sa.Column("host", sa.String(200)),
        sa.Column("folder", sa.Text),
        sa.Column("coil", sa.String(200)),
        sa.Column("spec_path", sa.Text),
        sa.Column("program_path", sa.Text),
        sa.Column("program_sha256", sa.String(64)),
        sa.Column("order_number", sa.String(200)),
        sa.Column("operator", sa.String(200)),
        sa.Column("fiber_lot", sa.String(200)),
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
    )
    for column in ("started_utc", "machine", "order_number", "fiber_lot"):
        op.create_index(f"ix_runs_{column}", "runs", [column])


def downgrade() -> None:
    """Drop ``runs``."""
    op.drop_table("runs")

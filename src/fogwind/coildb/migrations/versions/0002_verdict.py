"""The acceptance verdict of a coil: ``verdict`` (PASS, FAIL or NULL) and its ``failed_limits``.

Revision ID: 0002
Revises: 0001
"""

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None


def upgrade() -> None:
    """Add the verdict columns; rows recorded before have no verdict and no failed limit."""
    op.add_column("runs", sa.Column("verdict", sa.String(4)))
    op.add_column("runs", sa.Column("failed_limits", sa.JSON, nullable=False, server_default=sa.text("'[]'")))
    op.create_index("ix_runs_verdict", "runs", ["verdict"])


def downgrade() -> None:
    """Drop the verdict columns."""
    op.drop_index("ix_runs_verdict", "runs")
    with op.batch_alter_table("runs") as batch:
        batch.drop_column("failed_limits")
        batch.drop_column("verdict")

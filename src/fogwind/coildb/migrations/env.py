"""Alembic's environment for the coil database: run on the connection :mod:`fogwind.coildb.store` passes.

Alembic executes this file while it migrates; imported otherwise (a tool walking the package)
it does nothing.
"""

from alembic import context


def run_migrations() -> None:
    """Run the pending migrations on the connection the caller put in the config's attributes."""
    context.configure(connection=context.config.attributes["connection"], target_metadata=None)
    with context.begin_transaction():
        context.run_migrations()


if getattr(context, "config", None) is not None:   # only while Alembic runs this environment
    run_migrations()

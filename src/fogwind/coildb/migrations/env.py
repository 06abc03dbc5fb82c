"""Alembic's environment for the coil database: run on the connection :mod:`fogwind.coildb.store` passes."""

from alembic import context

connection = context.config.attributes["connection"]
context.configure(connection=connection, target_metadata=None)
with context.begin_transaction():
    context.run_migrations()

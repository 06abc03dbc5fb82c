"""The coil database, open: created or upgraded on first use, rows recorded and read back.

:meth:`CoilStore.open` connects (SQLite: the file and its folder made when missing, WAL
journal, every transaction ``BEGIN IMMEDIATE`` so writers from several processes queue
behind a busy timeout instead of failing; PostgreSQL: psycopg 3, a connect timeout so an
unreachable server is an error, not a hang), then brings the schema to the head revision
with Alembic under a lock (PostgreSQL: an advisory transaction lock; SQLite: the immediate
transaction), so two processes opening a new database at once migrate it once. A database
whose revision this code does not know (written by a newer fogwind) is refused with one
line: :class:`CoilDbError`. :meth:`CoilStore.record` inserts a row or, for a ``run_id`` it
holds, updates it (an upsert: recording the same run again is idempotent).
"""

from __future__ import annotations

import datetime as _dt
from pathlib import Path
from typing import Any, Iterable

import sqlalchemy as sa

from fogwind.coildb import schema
from fogwind.coildb.location import DbTarget
from fogwind.errors import FogwindError

#: the package resource holding the Alembic scripts
SCRIPT_LOCATION = "fogwind.coildb:migrations"
#: PostgreSQL advisory lock key of a migration (any constant; "fogw" in ASCII)
MIGRATION_LOCK = 0x666F6777
SQLITE_BUSY_TIMEOUT_S = 60.0
PG_CONNECT_TIMEOUT_S = 10


class CoilDbError(FogwindError):
    """The coil database cannot be used: unreachable, unreadable, or newer than this fogwind."""


def alembic_config(connection: Any = None):
    """The Alembic config of the shipped scripts (``connection``: the one env.py runs on)."""
    from alembic.config import Config

    config = Config()
    config.set_main_option("script_location", SCRIPT_LOCATION)
    config.attributes["connection"] = connection
    return config


def head_revision() -> str:
    """The newest revision the shipped scripts know."""
    from alembic.script import ScriptDirectory

    return ScriptDirectory.from_config(alembic_config()).get_current_head()


def _engine(url: str) -> sa.Engine:
    if url.startswith("sqlite"):
        database = sa.engine.make_url(url).database
        Path(database).expanduser().parent.mkdir(parents=True, exist_ok=True)
        engine = sa.create_engine(url, connect_args={"timeout": SQLITE_BUSY_TIMEOUT_S}, poolclass=sa.pool.NullPool)

        @sa.event.listens_for(engine, "connect")
        def _connect(dbapi_connection, _record):   # the driver leaves transactions to us
            dbapi_connection.isolation_level = None
            dbapi_connection.execute("PRAGMA journal_mode=WAL")

        @sa.event.listens_for(engine, "begin")
        def _begin(connection):   # a writer's lock from the start: no deadlock between two upgraders
            connection.exec_driver_sql("BEGIN IMMEDIATE")

        return engine
    return sa.create_engine(url, connect_args={"connect_timeout": PG_CONNECT_TIMEOUT_S}, pool_pre_ping=True)


class CoilStore:
    """An open coil database (see the module docstring); use :meth:`open`."""

    def __init__(self, engine: sa.Engine, target: DbTarget):
        self.engine = engine
        self.target = target

    @classmethod
    def open(cls, target: DbTarget, *, migrate: bool = True) -> "CoilStore":
        """Connect to ``target`` and (``migrate``) bring its schema to the head revision."""
        if target.url is None:
            raise CoilDbError(f"{target.source}: the coil database is off")
        try:
            store = cls(_engine(target.url), target)
            if migrate:
                store.upgrade()
            return store
        except CoilDbError:
            raise
        except (sa.exc.SQLAlchemyError, OSError) as exc:
            raise CoilDbError(f"coil database {target.shown()} ({target.source}): {_reason(exc)}") from None

    def revision(self) -> str | None:
        """The database's current revision (None: no schema yet)."""
        from alembic.runtime.migration import MigrationContext

        with self.engine.connect() as conn:
            return MigrationContext.configure(conn).get_current_revision()

    def upgrade(self, revision: str = "head") -> None:
        """Bring the schema to ``revision`` (under the migration lock); refuse a database newer than the code."""
        from alembic import command
        from alembic.runtime.migration import MigrationContext
        from alembic.script import ScriptDirectory
        from alembic.util import CommandError

        with self.engine.begin() as conn:
            if conn.dialect.name == "postgresql":
                conn.execute(sa.text("SELECT pg_advisory_xact_lock(:key)"), {"key": MIGRATION_LOCK})
            current = MigrationContext.configure(conn).get_current_revision()
            config = alembic_config(conn)
            scripts = ScriptDirectory.from_config(config)
            try:
                known = current is None or scripts.get_revision(current) is not None
            except CommandError:
                known = False
            if not known:
                raise CoilDbError(f"coil database {self.target.shown()} ({self.target.source}) is at revision "
                                  f"{current}, newer than this fogwind knows (up to {scripts.get_current_head()}): "
                                  "upgrade fogwind to use it")
            if revision == "head" and current == scripts.get_current_head():
                return
            command.upgrade(config, revision)

    def record(self, row: dict) -> int:
        """Insert ``row`` (:data:`fogwind.coildb.schema.COLUMNS`), or update the row of its ``run_id``; its id."""
        values = {k: row.get(k) for k in schema.COLUMNS}
        values["figures"] = values["figures"] or {}
        values["failed_limits"] = values["failed_limits"] or []
        values["recorded_utc"] = values["recorded_utc"] or _dt.datetime.now(_dt.timezone.utc)
        with self.engine.begin() as conn:
            if conn.dialect.name == "postgresql":
                from sqlalchemy.dialects.postgresql import insert
            else:
                from sqlalchemy.dialects.sqlite import insert
            stmt = insert(schema.runs).values(**values)
            stmt = stmt.on_conflict_do_update(index_elements=["run_id"],
                                              set_={k: stmt.excluded[k] for k in schema.COLUMNS if k != "run_id"})
            conn.execute(stmt)
            return conn.execute(sa.select(schema.runs.c.id).where(schema.runs.c.run_id == values["run_id"])).scalar_one()

    def select(self, where: Iterable[Any] = (), order: str = "started_utc", limit: int | None = None) -> list[dict]:
        """Rows matching every clause of ``where``, oldest first by ``order`` (then id)."""
        query = sa.select(schema.runs).where(*where).order_by(schema.runs.c[order], schema.runs.c.id)
        if limit is not None:
            query = query.limit(limit)
        with self.engine.connect() as conn:
            return [_row(r._mapping) for r in conn.execute(query)]

    def count(self) -> int:
        """How many rows the database holds."""
        with self.engine.connect() as conn:
            return conn.execute(sa.select(sa.func.count()).select_from(schema.runs)).scalar_one()

    def close(self) -> None:
        """Release the connections."""
        self.engine.dispose()


def _row(mapping) -> dict:
    """A row as a dict, its times timezone-aware UTC (SQLite hands them back naive, PostgreSQL in
    the session's zone)."""
    out = dict(mapping)
    for key in ("started_utc", "ended_utc", "recorded_utc"):
        t = out.get(key)
        if isinstance(t, _dt.datetime):
            out[key] = t.replace(tzinfo=_dt.timezone.utc) if t.tzinfo is None else t.astimezone(_dt.timezone.utc)
    return out


def _reason(exc: BaseException) -> str:
    """The driver's one-line reason of a database error."""
    inner = getattr(exc, "orig", None) or exc
    text = str(inner).strip().splitlines()
    return text[0] if text else type(inner).__name__


def open_db(db: str | None) -> CoilStore:
    """The coil database a reading command names (``--db``, else as :func:`~fogwind.coildb.location.resolve`
    finds it), open and at the head revision; CoilDbError when it is off or cannot be used."""
    from fogwind.coildb.location import resolve

    return CoilStore.open(resolve(db))

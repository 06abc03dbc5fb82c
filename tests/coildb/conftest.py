"""Fixtures of the coil database's tests: a fresh database on SQLite and on a real PostgreSQL server."""

from __future__ import annotations

import itertools

import pytest

from tests.coildb.postgres import Cluster, postgres_missing

_names = itertools.count(1)


@pytest.fixture(scope="session")
def pg_cluster():
    """One throwaway PostgreSQL cluster for the session (skipped, with the reason, when none can run)."""
    reason = postgres_missing()
    if reason:
        pytest.skip(reason)
    cluster = Cluster().start()
    yield cluster
    cluster.stop()


@pytest.fixture(params=["sqlite", "postgresql"])
def db_url(request, tmp_path):
    """The URL of a fresh, empty coil database: an SQLite file, then a PostgreSQL database."""
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'coils.sqlite'}"
    cluster = request.getfixturevalue("pg_cluster")
    return cluster.create_database(f"coils_{next(_names)}")

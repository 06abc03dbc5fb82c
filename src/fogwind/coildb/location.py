"""Which coil database a command uses, as a SQLAlchemy URL.

In order: the command's ``--db``; the ``FOGWIND_DB`` environment variable; the ``[coils] db``
key of the user's fogwind config file (``$FOGWIND_CONFIG``, else
``$XDG_CONFIG_HOME/fogwind/config.toml``, else ``~/.config/fogwind/config.toml``); the default,
an SQLite file: ``coils.sqlite`` in ``fogwind serve``'s ``--state`` folder, or for the other
commands in the user's data folder (``$XDG_DATA_HOME/fogwind``, else ``~/.local/share/fogwind``).

A value is a file path or ``sqlite:///PATH`` (SQLite, embedded), ``postgresql://USER@HOST[:PORT]/DB``
(a factory's shared server, through psycopg 3), or ``off`` (record nothing). Anything else is
one :class:`~fogwind.errors.InputError` line naming where the value came from; a password in a
URL is never shown (:meth:`DbTarget.shown`).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from fogwind.errors import InputError

ENV_VAR = "FOGWIND_DB"
CONFIG_ENV_VAR = "FOGWIND_CONFIG"
DB_FILE = "coils.sqlite"
OFF = ("off", "none")
#: the option's help, the same on every command that records or reads the database
DB_HELP = (f"Coil database: a file path or sqlite:///PATH, postgresql://USER@HOST/DB, or off "
           f"(default: ${ENV_VAR}, the config file's [coils] db, else {DB_FILE} in the user's data folder).")
SERVE_DB_HELP = (f"Coil database the server records every job's run in (default: ${ENV_VAR}, the config "
                 f"file's [coils] db, else {DB_FILE} in the --state folder); off: none.")


@dataclass(frozen=True)
class DbTarget:
    """A resolved coil database: its SQLAlchemy URL (None: recording is off) and where it was named."""

    url: str | None
    source: str

    def shown(self) -> str:
        """The URL as a message may show it (its password hidden, the driver not named)."""
        if self.url is None:
            return "off"
        from sqlalchemy.engine import make_url

        url = make_url(self.url)
        return url.set(drivername=url.get_backend_name()).render_as_string(hide_password=True)


def data_dir() -> Path:
    """The user's fogwind data folder (``$XDG_DATA_HOME/fogwind`` or ``~/.local/share/fogwind``)."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "fogwind"


def config_file() -> Path:
    """The user's fogwind config file (see the module docstring)."""
    if os.environ.get(CONFIG_ENV_VAR):
        return Path(os.environ[CONFIG_ENV_VAR])
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "fogwind" / "config.toml"


def _configured() -> tuple[str, str] | None:
    """``(value, source)`` of the config file's ``[coils] db``, None without one."""
    from fogwind.config import read_toml

    path = config_file()
    if not path.is_file():
        return None
    coils = read_toml(path).get("coils")
    if coils is None or "db" not in coils:
        return None
    if not isinstance(coils, dict) or not isinstance(coils["db"], str):
        raise InputError(f"{path}: coils.db: must be a string (a file path or a database URL)")
    return coils["db"], f"{path}: coils.db"


def resolve(db: str | None, *, state: Path | None = None, option: str = "--db") -> DbTarget:
    """The coil database of a command: ``db`` (its ``option``), else the environment, the config
    file or the default (``state``: a server's state folder, else the user's data folder)."""
    if db is not None:
        value, source = db, option
    elif os.environ.get(ENV_VAR):
        value, source = os.environ[ENV_VAR], ENV_VAR
    else:
        value, source = _configured() or (str((state or data_dir()) / DB_FILE), "default")
    return DbTarget(to_url(value, source), source)


def to_url(value: str, source: str) -> str | None:
    """The SQLAlchemy URL of a ``--db`` value (None for ``off``); a bad one is one InputError naming ``source``."""
    from sqlalchemy.engine import make_url
    from sqlalchemy.exc import ArgumentError

    text = value.strip()
    if text.lower() in OFF:
        return None
    if not text:
        raise InputError(f"{source}: empty; give a file path, sqlite:///PATH, postgresql://USER@HOST/DB or off")
    if "://" not in text:
        return "sqlite:///" + str(Path(text).expanduser().resolve())
    try:
        url = make_url(text)
    except ArgumentError:
        raise InputError(f"{source}: {_hide(text)}: not a database URL "
                         "(sqlite:///PATH or postgresql://USER@HOST/DB)") from None
    if url.drivername in ("postgresql", "postgres", "postgresql+psycopg"):
        if not url.database:
            raise InputError(f"{source}: {url.render_as_string(hide_password=True)}: names no database "
                             "(postgresql://USER@HOST/DB)")
        return url.set(drivername="postgresql+psycopg").render_as_string(hide_password=False)
    if url.drivername == "sqlite":
        if not url.database or url.database == ":memory:":
            raise InputError(f"{source}: {text}: names no database file (sqlite:///PATH; a memory database "
                             "keeps no record)")
        return text
    raise InputError(f"{source}: {url.render_as_string(hide_password=True)}: the coil database is SQLite "
                     f"(a path or sqlite:///PATH) or PostgreSQL (postgresql://USER@HOST/DB), not {url.drivername}")


def _hide(text: str) -> str:
    """``text`` with anything between ``://`` and ``@`` (a user and password) elided."""
    head, sep, rest = text.partition("://")
    return head + sep + ("...@" + rest.split("@", 1)[1] if "@" in rest else rest)

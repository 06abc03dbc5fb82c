"""A throwaway PostgreSQL server for the coil database's tests: Debian's ``postgresql`` package.

``make test`` installs the package when it is missing (the Makefile's ``postgresql`` target);
:func:`postgres_missing` says why the PostgreSQL tests must be skipped (only when the server's
programs truly are not there). :class:`Cluster` makes a cluster in a fresh folder with
``initdb`` (as the ``postgres`` user when the tests run as root, which PostgreSQL refuses),
starts it on 127.0.0.1 on a free port with ``pg_ctl``, makes databases, and stops it.
"""

from __future__ import annotations

import glob
import os
import shutil
import socket
import subprocess
import tempfile
from pathlib import Path

from tests.hang_guard import HANG_GUARD_S

USER = "fogwind"


def bin_dir() -> Path | None:
    """The newest ``/usr/lib/postgresql/N/bin`` holding initdb, or None."""
    found = sorted(glob.glob("/usr/lib/postgresql/*/bin/initdb"), key=lambda p: int(Path(p).parts[-3]))
    return Path(found[-1]).parent if found else None


def postgres_missing() -> str | None:
    """Why the PostgreSQL tests cannot run, or None."""
    if bin_dir() is None:
        return ("Debian's postgresql is not installed and could not be (make test runs `apt-get install -y "
                "postgresql`; it needs root and Debian's package index; see postgresql-install.log)")
    if os.geteuid() == 0 and shutil.which("runuser") is None:
        return "running as root without runuser: PostgreSQL refuses to run as root"
    return None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Cluster:
    """A PostgreSQL cluster of its own, on 127.0.0.1 (see the module docstring)."""

    def __init__(self):
        self.bin = bin_dir()
        self.root = Path(tempfile.mkdtemp(prefix="fogwind-pg-"))
        self.data = self.root / "data"
        self.port = _free_port()
        self.as_root = os.geteuid() == 0
        if self.as_root:   # the server's own user must own its folder (and reach it)
            os.chmod(self.root, 0o755)
            shutil.chown(self.root, "postgres", "postgres")

    def _run(self, *args: str) -> subprocess.CompletedProcess:
        cmd = (["runuser", "-u", "postgres", "--"] if self.as_root else []) + list(args)
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=HANG_GUARD_S)
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}): {done.stderr or done.stdout}")
        return done

    def start(self) -> "Cluster":
        """initdb (trust on loopback, superuser ``fogwind``), then start and wait until it accepts."""
        self._run(str(self.bin / "initdb"), "-D", str(self.data), "-U", USER, "-A", "trust", "-E", "UTF8",
                  "--no-sync")
        self._run(str(self.bin / "pg_ctl"), "-D", str(self.data), "-l", str(self.root / "server.log"), "-w",
                  "-t", str(int(HANG_GUARD_S)), "-o",
                  f"-h 127.0.0.1 -p {self.port} -k {self.root} -c fsync=off -c max_connections=50",
                  "start")
        return self

    def url(self, database: str) -> str:
        """The URL of ``database`` on this cluster."""
        return f"postgresql://{USER}@127.0.0.1:{self.port}/{database}"

    def create_database(self, name: str) -> str:
        """Make an empty database; its URL."""
        self._run(str(self.bin / "createdb"), "-h", "127.0.0.1", "-p", str(self.port), "-U", USER, name)
        return self.url(name)

    def stop(self) -> None:
        """Stop the server (fast: its sessions ended) and remove its folder."""
        try:
            self._run(str(self.bin / "pg_ctl"), "-D", str(self.data), "-m", "fast", "-w",
                      "-t", str(int(HANG_GUARD_S)), "stop")
        finally:
            shutil.rmtree(self.root, ignore_errors=True)

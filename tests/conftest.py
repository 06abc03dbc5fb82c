"""Shared fixtures: running the CLI in-process and capturing its output."""

from __future__ import annotations

import json
import atexit
import os
import shutil
import tempfile
from dataclasses import dataclass

import pytest
from hypothesis import settings

# CI runs the property tests derandomized, so a landing never hinges on a lucky draw;
# locally they explore new examples on every run. No example is bounded in time, anywhere
# (a loaded machine is slow, not wrong: tests/hang_guard.py).
settings.register_profile("ci", derandomize=True, print_blob=True, deadline=None)
settings.register_profile("local", deadline=None)
settings.load_profile("ci" if os.environ.get("CI") else "local")

# Every wind, report and yield records its run in the coil database: the suite's go to a throwaway
# SQLite file, never to the user's data folder (tests of the default location unset this).
if "FOGWIND_DB" not in os.environ:
    _COILS = tempfile.mkdtemp(prefix="fogwind-test-coils-")
    atexit.register(shutil.rmtree, _COILS, ignore_errors=True)
    os.environ["FOGWIND_DB"] = os.path.join(_COILS, "coils.sqlite")


@dataclass
class CliResult:
    code: int
    out: str
    err: str

    def json(self):
        return json.loads(self.out)


@pytest.fixture
def cli(capsys):
    """``cli("coil", "plan", path, "--json")`` -> CliResult(code, out, err)."""
    from fogwind.cli import main

    def run(*args: str) -> CliResult:
        capsys.readouterr()
        code = main([str(a) for a in args])
        captured = capsys.readouterr()
        return CliResult(code, captured.out, captured.err)

    return run

"""Program tests run from this folder, so program paths (and messages) are relative."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.program.programs import HERE


@pytest.fixture
def in_programs(monkeypatch):
    monkeypatch.chdir(HERE)
    return HERE


SMALL_SPEC = Path(__file__).parent / "data" / "small_quadrupole.toml"  # ABBA, 8/7/8/7 turns


@pytest.fixture
def small(cli, tmp_path, monkeypatch):
    """The small coil's program, compiled from its spec (its '# coil spec:' header names it)."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "small.toml").write_text(SMALL_SPEC.read_text())
    assert cli("program", "small.toml", "--out", "small.wind").code == 0
    return "small.wind"

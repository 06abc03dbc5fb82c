"""Program tests run from this folder, so program paths (and messages) are relative."""

from __future__ import annotations

import pytest

from tests.program.programs import HERE


@pytest.fixture
def in_programs(monkeypatch):
    monkeypatch.chdir(HERE)
    return HERE

"""Coil test fixtures."""

from __future__ import annotations

from pathlib import Path

import pytest
import tomli_w


@pytest.fixture
def write_spec(tmp_path):
    """Write a spec dict to a TOML file and return its path."""

    def write(data: dict, name: str = "coil.toml") -> Path:
        path = tmp_path / name
        path.write_bytes(tomli_w.dumps(data).encode())
        return path

    return write

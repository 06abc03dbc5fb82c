"""The coil database guide's sessions print what the page shows (two winds on the twin, one with
its database unreachable, the import that recovers it, list, show, export, spc)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from tests.hang_guard import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[2]


def test_the_coil_database_guide_prints_what_it_shows():
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "guide_sessions.py"),
                           str(ROOT / "docs" / "guides" / "coil-database.md")],
                          capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert proc.returncode == 0, proc.stdout + proc.stderr

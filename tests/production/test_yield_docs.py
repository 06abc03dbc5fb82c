"""The yield guide's sessions print what the page shows, and the reference lists every column."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from fogwind.production import results
from fogwind.production.limits import YieldLimits
from tests.hang_guard import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_the_yield_guide_prints_what_it_shows():
    proc = subprocess.run([sys.executable, str(ROOT / "tools" / "guide_sessions.py"),
                           str(ROOT / "docs" / "guides" / "yield.md")],
                          capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_the_reference_lists_every_parquet_column():
    page = (ROOT / "docs" / "reference" / "yield.md").read_text()
    every = YieldLimits(max_defects=0, max_std_g=1, max_avg_std_g=1, max_shupe_dph=1)
    missing = [name for name in results.schema(None, every).names if f"`{name}`" not in page]
    assert missing == []

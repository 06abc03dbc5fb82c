"""The shell sessions the README and the getting-started guide show print what they show.

Each page's ``$`` sessions are run in a scratch folder by ``tools/guide_sessions.py`` (the
same tool a writer runs with ``--show`` to update a page) and compared line by line, so a
change of behaviour or of output that the pages do not follow fails here.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("guide_sessions", ROOT / "tools" / "guide_sessions.py")
guide_sessions = importlib.util.module_from_spec(_spec)
sys.modules["guide_sessions"] = guide_sessions   # its dataclasses look their module up
_spec.loader.exec_module(guide_sessions)


@pytest.mark.parametrize("page", guide_sessions.PAGES, ids=lambda p: p.name)
def test_the_page_prints_what_it_shows(page):
    steps = guide_sessions.parse(page.read_text())
    sessions = [s for s in steps if s.kind == "session"]
    assert sessions and sum(len(s.commands) for s in sessions) >= 3, f"{page.name}: no sessions found"
    problems = guide_sessions.run_page(page)
    assert problems == [], "\n".join(problems)


def test_a_wrong_output_is_reported(tmp_path):
    """Must-fail: a page that shows output its command does not print is a problem."""
    page = tmp_path / "page.md"
    page.write_text("```\n$ echo wound\nnot wound\n```\n")
    problems = guide_sessions.run_page(page)
    assert problems and "page.md" in problems[0]


def test_wildcards():
    assert guide_sessions.matches(["a", "...", "d"], ["a", "b", "c", "d"])
    assert guide_sessions.matches(["layer 1, ..."], ["layer 1, 3 turns"])
    assert not guide_sessions.matches(["layer 2, ..."], ["layer 1, 3 turns"])
    assert not guide_sessions.matches(["a", "d"], ["a", "b", "d"])

"""Both thesis reproductions, run once per test session (they take about half a minute)."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def chapter4(tmp_path_factory):
    from fogwind.tension.reproduce import reproduce_chapter4

    return reproduce_chapter4(tmp_path_factory.mktemp("ch4"))


@pytest.fixture(scope="session")
def section43(tmp_path_factory):
    from fogwind.analysis.reproduce import reproduce_section43

    return reproduce_section43(tmp_path_factory.mktemp("s43"))

"""Driving the console in a real browser: Playwright on Debian's chromium.

Playwright's own browser download does not work here; the project's set-up (``make
test``) installs Debian's ``chromium`` when it is missing, and these helpers launch it by
``executable_path``. :func:`chromium_missing` says why the browser tests must be skipped
(only when chromium truly could not be installed).
"""

from __future__ import annotations

import shutil
from contextlib import contextmanager
from pathlib import Path
from tests.hang_guard import HANG_GUARD_MS

CHROMIUM = Path("/usr/bin/chromium")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]


def chromium_missing() -> str | None:
    """Why the browser tests cannot run, or None."""
    try:
        import playwright  # noqa: F401
    except ImportError:
        return "the playwright package is not installed (pip install -e '.[test]')"
    if not CHROMIUM.is_file() or not shutil.which(str(CHROMIUM)):
        return (f"{CHROMIUM} is missing and could not be installed (make test runs "
                "`apt-get install -y chromium`; it needs root and Debian's package index)")
    return None


@contextmanager
def browser_page(width: int = 1400, height: int = 1000):
    """A fresh page of a headless chromium (closed after)."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=FLAGS)
        try:
            page = browser.new_page(viewport={"width": width, "height": height})
            yield page
        finally:
            browser.close()


def open_console(page, server) -> None:
    """Log in with a fresh one-time link (as an operator would click it) and wait for the console."""
    link = server.rpc("auth.issue", {"role": "operator"})["url"]
    page.goto(link)
    page.wait_for_function("document.getElementById('role').textContent === 'as operator'", timeout=HANG_GUARD_MS)


def load_program(page, wind: Path, spec: Path | None = None) -> None:
    """Load a program (and its coil spec) with the console's file chooser; wait for its check."""
    files = [str(wind)] + ([str(spec)] if spec else [])
    page.set_input_files("#upload", files)
    page.wait_for_function("document.getElementById('check-result').textContent.startsWith('checked')",
                           timeout=HANG_GUARD_MS)


def banner(page) -> str:
    return page.inner_text("#banner-state")


def wait_banner(page, state: str, timeout_ms: int = 120_000) -> None:
    page.wait_for_function(f"document.getElementById('banner-state').textContent === {state!r}", timeout=timeout_ms)

"""The console's accessibility in a real browser: axe-core (through axe-playwright-python, its
engine bundled, no network) finds no serious or critical violation at a phone's and a
desktop's width, light and dark, idle and after an emergency stop (fault panel and alarms
shown)."""

from __future__ import annotations

import pytest

from tests.server.browser import browser_page, chromium_missing, open_console, wait_banner

pytestmark = [pytest.mark.browser,
              pytest.mark.skipif(chromium_missing() is not None, reason=chromium_missing() or "")]


def _serious(page) -> list[tuple]:
    from axe_playwright_python.sync_playwright import Axe

    found = Axe().run(page).response["violations"]
    return [(v["id"], v["impact"], [n["target"] for n in v["nodes"][:5]]) for v in found
            if v["impact"] in ("serious", "critical")]


def test_no_serious_accessibility_violations(make_server):
    pytest.importorskip("axe_playwright_python")
    srv = make_server(speed="max")
    for width, height in ((390, 844), (1280, 900)):
        with browser_page(width, height) as page:
            open_console(page, srv)
            for dark in (False, True):
                page.evaluate(f"setTheme({str(dark).lower()})")
                assert _serious(page) == [], (width, dark)
    with browser_page(1280, 900) as page:
        open_console(page, srv)
        page.keyboard.press("Escape")
        wait_banner(page, "EMERGENCY STOP", 300_000)
        page.locator("#alarms").wait_for(state="visible", timeout=300_000)
        for dark in (False, True):
            page.evaluate(f"setTheme({str(dark).lower()})")
            assert _serious(page) == [], ("after the stop", dark)

"""The console's emergency stop in a real browser (Playwright driving Debian's chromium):
it reaches the machine while the same page's upload of a long program is being checked; it
is in view and on top at every width (390 px to 1920 px) and scroll position, with the key
Esc; pressed with no link to the server it raises an alarm that says the stop did not happen.
No test bounds a time: each waits for the event (with a generous hang guard)."""

from __future__ import annotations

import pytest

from tests.server.browser import browser_page, chromium_missing, open_console, wait_banner
from tests.server.test_estop import QUADRUPOLE_SPEC, quadrupole_upload, start_winding

pytestmark = [pytest.mark.browser,
              pytest.mark.skipif(chromium_missing() is not None, reason=chromium_missing() or "")]

GUARD_MS = 900_000
WIDTHS = [(390, 844), (768, 1024), (1280, 800), (1920, 1080)]


def test_the_estop_key_stops_the_machine_while_the_page_uploads_a_long_check(make_server, short, tmp_path):
    upload = quadrupole_upload()
    wind, spec = tmp_path / upload["name"], tmp_path / QUADRUPOLE_SPEC.name
    wind.write_text(upload["text"])
    spec.write_text(upload["spec_text"])
    srv = make_server(speed="1")
    with browser_page(1280, 900) as page:
        open_console(page, srv)
        start_winding(srv, short[0])
        page.set_input_files("#upload", [str(wind), str(spec)])    # the page's websocket sends job.upload
        srv.wait("the check in flight", lambda s: any(j["name"] == wind.name and j["state"] == "checking"
                                                      for j in s["jobs"]["list"]))
        page.keyboard.press("Escape")
        wait_banner(page, "EMERGENCY STOP", GUARD_MS)
        st = srv.wait("the shaft at rest", lambda s: s["machine"]["state"] == "estop"
                      and s["machine"]["shaft"]["speed_dps"] == 0.0)
        # the machine stopped while the page's check was still in flight
        assert any(j["name"] == wind.name and j["state"] == "checking" for j in st["jobs"]["list"])
        assert page.inner_text("#check-result").startswith("uploading and checking")
        page.wait_for_function("document.getElementById('check-result').textContent.startsWith('checked')",
                               timeout=GUARD_MS)
        assert page.locator("#estop-alarm").is_hidden()


def _estop_on_top(page) -> dict:
    return page.evaluate("""(() => {
        const b = document.getElementById('estop').getBoundingClientRect();
        const hit = document.elementFromPoint(b.left + b.width / 2, b.top + b.height / 2);
        return {left: b.left, top: b.top, right: b.right, bottom: b.bottom, w: innerWidth, h: innerHeight,
                onTop: !!hit && !!hit.closest('#estop'), pageWidth: document.documentElement.scrollWidth};
    })()""")


def test_the_estop_is_in_view_at_every_width_and_scroll_position_and_an_undelivered_stop_raises_an_alarm(
        make_server):
    srv = make_server(speed="max")
    for width, height in WIDTHS:
        with browser_page(width, height) as page:
            open_console(page, srv)
            for where in ("0", "document.body.scrollHeight / 2", "document.body.scrollHeight"):
                page.evaluate(f"window.scrollTo(0, {where})")
                box = _estop_on_top(page)
                assert box["onTop"], (width, where, box)
                assert 0 <= box["left"] and box["right"] <= width and 0 <= box["top"] and box["bottom"] <= height, box
                assert box["pageWidth"] <= width, (width, box)     # no column wider than the screen
    with browser_page(*WIDTHS[0]) as page:
        open_console(page, srv)
        page.evaluate("window.scrollTo(0, document.body.scrollHeight)")
        page.focus("#mdi")                                         # in a text field too
        page.keyboard.press("Escape")
        wait_banner(page, "EMERGENCY STOP", GUARD_MS)
        assert srv.status("machine")["machine"]["estop"] is True
        srv.kill()
        wait_banner(page, "RECONNECTING", GUARD_MS)
        page.click("#estop")
        alarm = page.locator("#estop-alarm")
        alarm.wait_for(state="visible", timeout=GUARD_MS)
        text = alarm.inner_text()
        assert "EMERGENCY STOP NOT DELIVERED" in text and "did not reach the machine server" in text
        assert "Use the machine's own emergency stop button now." in text
        box = page.evaluate("document.getElementById('estop-alarm').getBoundingClientRect().toJSON()")
        assert box["top"] >= 0 and box["bottom"] <= WIDTHS[0][1] and box["width"] >= WIDTHS[0][0] - 1
        assert _estop_on_top(page)["onTop"]                         # the button stays reachable to try again

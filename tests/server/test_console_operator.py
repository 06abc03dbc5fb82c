"""What an operator gets in the console besides the program (Playwright on Debian's chromium):
the readout of what the machine does (ETA as a time of day), the keys (Space pauses and
resumes, D switches dark and light, Esc stops), the alarms list with its acknowledgement and
its sound, the charts after a reload at idle, a refused empty jog, the command line's Enter
and history, signing out; a viewer's command buttons disabled with the reason."""

from __future__ import annotations

import re

import pytest

from tests.server.browser import browser_page, chromium_missing, open_console, wait_banner

pytestmark = [pytest.mark.browser,
              pytest.mark.skipif(chromium_missing() is not None, reason=chromium_missing() or "")]

GUARD_MS = 300_000


def _text(page, sel: str) -> str:
    return page.inner_text(sel)


def test_readout_keys_alarms_reload_jog_and_sign_out(make_server, short):
    srv = make_server(speed="1")
    job = srv.upload("short.wind", short[0])
    with browser_page(1280, 900) as page:
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        open_console(page, srv)
        srv.rpc("job.start", {"job": job["id"]})
        page.wait_for_function("document.getElementById('ro-layer').textContent === '1 of 2'", timeout=GUARD_MS)
        page.wait_for_function("document.getElementById('ro-eta').textContent.includes('(in ')", timeout=GUARD_MS)
        assert re.match(r"^\d{1,2}:\d\d( [AP]M)? \(in \d+ (s|min)\)$", _text(page, "#ro-eta")), _text(page, "#ro-eta")
        assert _text(page, "#ro-speed").endswith("deg/s") and _text(page, "#ro-radius").endswith("mm")
        page.click(".readout-box h2")                      # focus off the buttons: the keys are the page's
        page.keyboard.press(" ")
        wait_banner(page, "PAUSED", GUARD_MS)
        page.keyboard.press(" ")
        page.wait_for_function("['RUNNING', 'PAUSING'].includes(document.getElementById('banner-state').textContent)"
                               " || document.getElementById('banner-state').textContent === 'IDLE'", timeout=GUARD_MS)
        page.keyboard.press("d")
        assert page.evaluate("document.documentElement.classList.contains('dark')")
        page.keyboard.press("d")
        assert not page.evaluate("document.documentElement.classList.contains('dark')")
        # the stop raises an alarm that stays until it is acknowledged, with a sound
        page.keyboard.press("Escape")
        wait_banner(page, "EMERGENCY STOP", GUARD_MS)
        alarms = page.locator("#alarms")
        alarms.wait_for(state="visible", timeout=GUARD_MS)
        srv.wait_idle()                                    # the stopped job has closed its run folder
        page.wait_for_function("document.querySelectorAll('#alarm-list li').length >= 1", timeout=GUARD_MS)
        assert "emergency_stop" in alarms.inner_text() and "1 not acknowledged" in alarms.inner_text()
        assert page.locator("#alarm-list li").count() == 1              # one stop, one alarm
        assert "The emergency stop was pressed" in alarms.inner_text()
        assert int(page.evaluate("document.body.dataset.signals")) >= 1
        page.click("#alarm-list button.ack")
        assert "all acknowledged" in alarms.inner_text() and page.locator("#alarm-list button.ack").count() == 0
        page.wait_for_function("!document.getElementById('clear-faults').disabled", timeout=GUARD_MS)
        # a reload at idle: the charts show the history the server holds; the acknowledged alarm is kept
        page.reload()
        page.wait_for_function("document.getElementById('role').textContent === 'as operator'", timeout=GUARD_MS)
        page.wait_for_function("Chart.getChart('chart-tension').data.datasets[0].data.length > 10", timeout=GUARD_MS)
        assert "all acknowledged" in page.inner_text("#alarms") and page.locator("#alarm-list li").count() == 1
        # an empty jog step moves nothing and says so
        before = srv.status("axes")["axes"]
        page.fill("#jog-step", "")
        page.click("#jog-plus")
        assert "enter a step first" in _text(page, "#manual-result")
        assert srv.status("axes")["axes"] == before
        # a server message without its raw field path
        page.fill("#jog-step", "9999")
        page.click("#jog-plus")
        page.wait_for_function("document.getElementById('manual-result').textContent.includes('machine.jog: ')",
                               timeout=GUARD_MS)
        assert "params." not in _text(page, "#manual-result")
        # the command line: Enter runs it, up-arrow recalls it
        page.fill("#mdi", "set_tension A 7 g")
        page.press("#mdi", "Enter")
        page.wait_for_function("document.getElementById('manual-result').textContent === 'machine.command: done'",
                               timeout=GUARD_MS)
        assert srv.status("units")["units"]["A"]["set_tension_g"] == 7.0
        page.fill("#mdi", "")
        page.press("#mdi", "ArrowUp")
        assert page.input_value("#mdi") == "set_tension A 7 g"
        page.click("#logout")
        page.wait_for_selector("#login:not([hidden])", timeout=GUARD_MS)
        assert errors == []


def test_a_viewer_sees_the_command_buttons_disabled_with_the_reason(make_server):
    srv = make_server(speed="max")
    with browser_page(1280, 900) as page:
        page.goto(srv.rpc("auth.issue", {"role": "viewer"})["url"])
        page.wait_for_function("document.getElementById('role').textContent === 'as viewer'", timeout=GUARD_MS)
        for sel in ("#start", "#home", "#jog-plus", "#set-tension", "#mdi-run", "#clear-faults", "#check"):
            assert page.is_disabled(sel), sel
            assert page.get_attribute(sel, "title") == "needs the operator role (you are viewer)", sel
        assert page.is_disabled("#upload") and page.is_disabled("#mdi")

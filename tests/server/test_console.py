"""The console in a real browser (Playwright driving Debian's chromium) against a real server:
load a program, start it, see the tension plot move and the current line advance, pause
(within a layer), step, the emergency stop (at once, no question), the fault banner; the
login page; reconnecting by itself after the server was killed and started again, and
resuming the run from there."""

from __future__ import annotations

import pytest

from tests.server.browser import banner, browser_page, chromium_missing, load_program, open_console, wait_banner
from tests.hang_guard import HANG_GUARD_MS

pytestmark = [pytest.mark.browser,
              pytest.mark.skipif(chromium_missing() is not None, reason=chromium_missing() or "")]


def _points(page) -> int:
    return page.evaluate("Chart.getChart('chart-tension').data.datasets[0].data.length")


def _current_line(page) -> int | None:
    return page.evaluate("(() => { const li = document.querySelector('#listing li.current'); "
                         "return li ? Number(li.dataset.line) : null; })()")


def test_an_operator_runs_pauses_steps_and_stops_a_wind(make_server, short, tmp_path):
    text, spec = short
    (tmp_path / "short.wind").write_text(text)
    srv = make_server(speed="10")
    lines = text.splitlines()
    layer1 = next(i for i, l in enumerate(lines, start=1) if l.startswith("layer index=1"))
    with browser_page() as page:
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        open_console(page, srv)
        assert banner(page) == "IDLE"
        load_program(page, tmp_path / "short.wind", spec)
        assert page.locator("#listing li").count() == len(lines)
        page.check("input[name=mode][value=automatic]")
        page.click("#start")
        wait_banner(page, "RUNNING")
        # the current line advances: the start sublist's call, then layer 1
        page.wait_for_function("document.querySelector('#listing li.current') !== null", timeout=HANG_GUARD_MS)
        first = _current_line(page)
        page.wait_for_function(f"Number((document.querySelector('#listing li.current') || {{}}).dataset?.line) === {layer1}",
                               timeout=HANG_GUARD_MS)
        assert first < layer1
        # the tension plot moves: more points, later machine time
        n0 = _points(page)
        page.wait_for_function(f"Chart.getChart('chart-tension').data.datasets[0].data.length > {n0 + 5}", timeout=HANG_GUARD_MS)
        assert page.evaluate("Chart.getChart('chart-tension').data.datasets[2].data.at(-1).y") == 6.0  # the set point
        page.wait_for_function("document.getElementById('progress-text').textContent.includes('turn 2 of 8')",
                               timeout=HANG_GUARD_MS)
        page.click("#pause")
        wait_banner(page, "PAUSED")
        assert f"paused at short.wind:{layer1}:1 (layer)" in page.inner_text("#banner-text")
        assert _current_line(page) == layer1
        held = page.evaluate("Number(document.body.dataset.coilTurns)")
        assert 0 < held < 8                                             # the cross-section: part of layer 1
        page.screenshot(path=str(tmp_path / "paused.png"))
        page.click("#step")                                             # the rest of layer 1, then wait
        page.wait_for_function(f"Number((document.querySelector('#listing li.current') || {{}}).dataset?.line) === {layer1 + 1}",
                               timeout=HANG_GUARD_MS)
        wait_banner(page, "PAUSED")
        assert page.is_checked("input[name=mode][value=single]")
        assert page.evaluate("Number(document.body.dataset.coilTurns)") == 8
        # the emergency stop acts at once: no question comes between the button and the machine
        page.click("#estop")
        wait_banner(page, "EMERGENCY STOP")
        assert page.locator("#estop-alarm").is_hidden()
        fault = page.locator("#fault")
        assert fault.is_visible()
        assert "The emergency stop was pressed" in page.inner_text("#fault-what")
        assert "Clear faults" in page.inner_text("#fault-todo")
        page.wait_for_function("[...document.querySelectorAll('#runs tr')].some(tr => tr.textContent.includes('fault'))",
                               timeout=HANG_GUARD_MS)
        # enabled once the stopped job has closed its run folder (its summary and report written)
        page.click("#clear-faults", timeout=HANG_GUARD_MS)
        wait_banner(page, "IDLE")
        # while a stopped job still closes its folder the button waits (the server would refuse)
        fault_shown = "({what_happened: 'x', what_to_do: 'y', message: 'z'}, 'estop', %s)"
        assert page.evaluate(f"renderFault{fault_shown % repr('j1')}, $('clear-faults').disabled") is True
        assert page.evaluate(f"renderFault{fault_shown % 'null'}, $('clear-faults').disabled") is False
        page.evaluate("render()")
        assert not fault.is_visible()
        assert errors == []


def test_without_a_login_the_console_says_how_to_log_in(server):
    with browser_page() as page:
        page.goto(server.base + "/")
        page.wait_for_selector("#login:not([hidden])", timeout=HANG_GUARD_MS)
        assert "Open the login link" in page.inner_text("#login")
        page.goto(server.base + "/?token=not-a-valid-token-at-all")
        assert "not valid" in page.inner_text("body")


def test_the_console_reconnects_by_itself_after_a_kill_and_resumes_the_run(make_server, short, tmp_path):
    text, spec = short
    (tmp_path / "short.wind").write_text(text)
    srv = make_server(speed="10")
    with browser_page() as page:
        open_console(page, srv)
        load_program(page, tmp_path / "short.wind", spec)
        page.click("#start")
        srv.wait("the first checkpoint", lambda s: s["run"]["last_checkpoint"] == "layer 1", every=0.02)
        srv.kill()
        wait_banner(page, "RECONNECTING", HANG_GUARD_MS)
        again = make_server(speed="max", state=srv.state, port=srv.port)
        page.wait_for_function("document.getElementById('conn').textContent === 'connected'", timeout=HANG_GUARD_MS)
        # the job the tab showed is not on the new server: the tab says so instead of showing it
        page.wait_for_function("document.getElementById('check-result').textContent.includes('no longer on the server')",
                               timeout=HANG_GUARD_MS)
        assert page.locator("#listing li").count() == 0
        offer = page.locator("#resume-offer")
        offer.wait_for(state="visible", timeout=HANG_GUARD_MS)
        assert "cut short when the server stopped" in offer.inner_text() and "layer 1" in offer.inner_text()
        offer.locator("button").click()
        page.wait_for_function("[...document.querySelectorAll('#runs tr')].some(tr => "
                               "tr.textContent.includes('completed') && tr.querySelector('a'))", timeout=HANG_GUARD_MS)
        assert offer.is_hidden()
        assert again.status("run")["run"]["outcome"] == "completed"

"""The wind report in a real browser (Debian's chromium): self-contained, the verdict first, the record zoomable."""

from __future__ import annotations

import pytest

import numpy as np

from fogwind.program.wind_report import finish_run_folder
from tests.hang_guard import HANG_GUARD_MS
from tests.program.test_verdict import write_run
from tests.server.browser import browser_page, chromium_missing

pytestmark = [pytest.mark.browser, pytest.mark.slow,
              pytest.mark.skipif(chromium_missing() is not None, reason=chromium_missing() or "")]


def _open(page, path, requests: list[str], errors: list[str]) -> None:
    """Open ``path`` with every request routed: a file's goes on, any other is refused and kept."""

    def route(r):
        if r.request.url.startswith("file:"):
            r.continue_()
        else:
            requests.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(path.resolve().as_uri())


def _x_range(page) -> list[float]:
    return page.evaluate("[fogwindRecordChart.scales.x.min, fogwindRecordChart.scales.x.max]")


def test_the_wind_report_is_self_contained_opens_with_its_verdict_and_zooms(tmp_path):
    run = write_run(tmp_path / "run", lambda layer, t: 4.0 * np.sin(2 * np.pi * 100.0 * t) if layer == 2 else 0.0)
    _, report = finish_run_folder(run)
    requests, errors = [], []
    with browser_page() as page:
        _open(page, report, requests, errors)
        page.wait_for_function("window.fogwindRecordChart !== undefined", timeout=HANG_GUARD_MS)
        # the verdict comes first, then the coil's identity and the layers
        first = page.evaluate("document.querySelector('h1').nextElementSibling.id")
        assert first == "verdict"
        assert page.inner_text("#verdict").startswith("Verdict: FAIL")
        assert "max_std_g" in page.inner_text("#verdict") and "layer 2" in page.inner_text("#verdict")
        assert page.evaluate("[...document.images].every(i => i.src.startsWith('data:image/png;base64,'))")
        # the event tables are folded until opened
        details = page.locator("details", has_text="Tension-state transitions")
        assert details.evaluate("d => d.open") is False
        details.locator("summary").click()
        assert details.evaluate("d => d.open") is True
        # zoom: the wheel over the chart narrows the time axis about the pointer; a drag pans; double click resets
        chart = page.locator("#record-chart")
        chart.scroll_into_view_if_needed()
        box = chart.bounding_box()
        whole = _x_range(page)
        page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
        page.mouse.wheel(0, -400)
        page.wait_for_function(f"fogwindRecordChart.scales.x.max - fogwindRecordChart.scales.x.min < {whole[1] - whole[0]}",
                               timeout=HANG_GUARD_MS)
        zoomed = _x_range(page)
        assert whole[0] < zoomed[0] < zoomed[1] < whole[1]
        page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
        page.mouse.down()
        page.mouse.move(box["x"] + box["width"] / 4, box["y"] + box["height"] / 2, steps=5)
        page.mouse.up()
        panned = _x_range(page)
        assert panned[0] > zoomed[0] and panned[1] - panned[0] == pytest.approx(zoomed[1] - zoomed[0])
        chart.dblclick()
        assert _x_range(page) == pytest.approx(whole)
    assert requests == [] and errors == []


def test_the_tension_report_of_a_run_folder_is_self_contained_and_opens_with_the_verdict(tmp_path):
    from fogwind.analysis.record_report import report_record

    run = write_run(tmp_path / "run")
    finish_run_folder(run)
    rep = report_record(run, tmp_path / "rep")
    requests, errors = [], []
    with browser_page() as page:
        _open(page, tmp_path / "rep" / "report.html", requests, errors)
        page.wait_for_selector("#verdict", timeout=HANG_GUARD_MS)
        assert page.evaluate("document.querySelector('h1').nextElementSibling.id") == "verdict"
        assert page.inner_text("#verdict").startswith("Verdict: PASS")
        assert page.evaluate("[...document.images].every(i => i.src.startsWith('data:image/png;base64,'))")
        assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth")   # nothing too wide
    assert requests == [] and errors == []
    assert rep.payload["verdict"]["verdict"] == "PASS"

"""The console's Coil records (SPC) section in a real browser (Playwright on Debian's chromium):
the server's coil database listed, each machine's control chart drawn with its limits, the coil
outside them in red, the figure chosen from the page."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind.coildb.location import resolve
from fogwind.coildb.store import CoilStore
from tests.coildb.rows import coil_row
from tests.hang_guard import HANG_GUARD_MS
from tests.server.browser import browser_page, chromium_missing, open_console
from tests.server.harness import Server

pytestmark = [pytest.mark.browser,
              pytest.mark.skipif(chromium_missing() is not None, reason=chromium_missing() or "")]


def test_the_console_charts_the_coils_of_each_machine_and_marks_the_one_outside(tmp_path):
    url = f"sqlite:///{tmp_path / 'coils.sqlite'}"
    store = CoilStore.open(resolve(url))
    x = np.clip(np.random.default_rng(11).normal(0.35, 0.02, 24), 0.30, 0.40)
    x[17] = 0.55
    ids = [store.record(coil_row(k, avg_std_g_max=float(v), fiber_lot="L-7")) for k, v in enumerate(x)]
    store.record(coil_row(100, machine="opcua://127.0.0.1:4840", avg_std_g_max=0.4))
    srv = Server(tmp_path / "state", speed="max", extra=("--db", url))
    try:
        _check_the_page(srv, url, ids, tmp_path)
    finally:
        srv.stop()


def _check_the_page(srv, url: str, ids: list[int], tmp_path) -> None:
    with browser_page() as page:
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        open_console(page, srv)
        page.wait_for_function("document.querySelectorAll('#coils tr').length === 25", timeout=HANG_GUARD_MS)
        first = page.locator("#coils tr").first.inner_text()   # newest first: the controller's coil
        assert "opcua://127.0.0.1:4840" in first
        assert page.inner_text("#coils-db") == f"({url})"
        page.wait_for_function("Chart.getChart('chart-spc') !== undefined", timeout=HANG_GUARD_MS)
        labels = page.evaluate("Chart.getChart('chart-spc').data.datasets.map((d) => d.label)")
        assert "twin@a (g)" in labels and "opcua://127.0.0.1:4840 (g)" in labels
        assert any(label.startswith("twin@a UCL ") for label in labels)
        twin = "Chart.getChart('chart-spc').data.datasets.find((d) => d.label === 'twin@a (g)')"
        radii = page.evaluate(f"{twin}.pointRadius")
        points = page.evaluate(f"{twin}.data.map((p) => p.id)")
        assert points == ids
        assert [i for i, r in zip(points, radii) if r == 6] == [ids[17]]   # the coil outside the limits
        page.select_option("#coils-figure", "mean_g")
        page.wait_for_function("Chart.getChart('chart-spc').options.scales.y.title.text === 'mean_g (g)'",
                               timeout=HANG_GUARD_MS)
        assert errors == []
        page.screenshot(path=str(tmp_path / "console-coils.png"), full_page=True)

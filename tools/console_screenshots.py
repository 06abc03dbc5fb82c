"""Take the console's screenshots for docs/guides/console.md (Playwright on Debian's chromium).

    .venv/bin/python tools/console_screenshots.py [--out docs/guides/img]

Starts a real ``fogwind serve --speed 10`` on 127.0.0.1 in a temporary folder, logs in with
a one-time link, loads tests/server/data/short.wind (two layers of half A), starts it,
and shoots: the console winding layer 1 (``console-running.png``),
paused within the layer (``console-paused.png``), the fault banner and the alarm after the
emergency stop (``console-fault.png``), the past runs with their reports (``console-runs.png``),
the console at a phone's width, 390 x 844 (``console-phone.png``), and the alarm when the stop
cannot reach the server (``console-estop-alarm.png``).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.server.browser import browser_page, chromium_missing, load_program, open_console, wait_banner  # noqa: E402
from tests.server.harness import Server, short_program  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "guides" / "img")
    args = ap.parse_args()
    why = chromium_missing()
    if why:
        raise SystemExit(f"console_screenshots: {why}")
    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        text, spec = short_program(tmp)
        server = Server(tmp / "state", speed="10")
        try:
            with browser_page(1400, 1250) as page:
                open_console(page, server)
                load_program(page, tmp / "short.wind", spec)
                page.click("#start")
                wait_banner(page, "RUNNING")
                page.wait_for_function("document.getElementById('progress-text').textContent"
                                       ".includes('layer 1 of 2, turn 5 of 8')", timeout=120_000)
                page.wait_for_timeout(600)   # let the charts draw their last update
                page.screenshot(path=str(args.out / "console-running.png"))
                page.click("#pause")
                wait_banner(page, "PAUSED")
                page.wait_for_timeout(600)
                page.screenshot(path=str(args.out / "console-paused.png"))
                page.click("#estop")
                wait_banner(page, "EMERGENCY STOP")
                page.wait_for_function("[...document.querySelectorAll('#runs tr')].some("
                                       "tr => tr.textContent.includes('fault') && tr.querySelector('a'))",
                                       timeout=120_000)
                page.screenshot(path=str(args.out / "console-fault.png"))
                page.click("#clear-faults")
                wait_banner(page, "IDLE")
                page.locator("section.runs").screenshot(path=str(args.out / "console-runs.png"))
            with browser_page(390, 844) as page:
                open_console(page, server)
                page.wait_for_timeout(600)
                page.screenshot(path=str(args.out / "console-phone.png"))
                server.kill()
                wait_banner(page, "RECONNECTING")
                page.click("#estop")
                page.locator("#estop-alarm").wait_for(state="visible", timeout=60_000)
                page.screenshot(path=str(args.out / "console-estop-alarm.png"))
        finally:
            if server.proc.poll() is None:
                server.stop()
    for name in ("running", "paused", "fault", "runs", "phone", "estop-alarm"):
        print(args.out / f"console-{name}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""No test bounds wall-clock time: every wait in the suite is the one hang guard.

A number of seconds written into a test as a ``timeout=``, a deadline or an
``asyncio.wait_for`` bound is a race against the machine's load (a 20 s case bound and a 60 s
wait each failed a fresh clone on a loaded 2-core machine). Waits use
``tests.hang_guard.HANG_GUARD_S`` (or ``HANG_GUARD_MS``); a per-request timeout of a protocol
client may stay a literal only when it is at least :data:`MIN_REQUEST_TIMEOUT_S`.
"""

from __future__ import annotations

import re
from pathlib import Path

TESTS = Path(__file__).parent
MIN_REQUEST_TIMEOUT_S = 120.0
#: a literal number of seconds in a bounding position
PATTERNS = (
    re.compile(r"\btimeout(?:_s)?\s*(?::\s*float\s*)?=\s*([0-9][0-9_.]*)"),
    re.compile(r"monotonic\(\)\s*\+\s*([0-9][0-9_.]*)"),
    re.compile(r"asyncio\.wait_for\([^\n]*,\s*([0-9][0-9_.]*)\s*\)"),
    re.compile(r"\belapsed\w*\s*<=?\s*([0-9][0-9_.]*)"),
)


def time_bounds(text: str) -> list[tuple[int, str]]:
    """(line, text) of each literal time bound below the request minimum in ``text``."""
    found = []
    for n, line in enumerate(text.splitlines(), start=1):
        if line.lstrip().startswith("#"):
            continue
        for pattern in PATTERNS:
            for m in pattern.finditer(line):
                seconds = float(m.group(1).replace("_", ""))
                if "_000" in m.group(1) or "ms" in line[:m.start()].split("(")[-1]:
                    seconds /= 1000.0
                if seconds < MIN_REQUEST_TIMEOUT_S or pattern is not PATTERNS[0]:
                    found.append((n, line.strip()))
    return found


def test_no_test_bounds_wall_clock_time():
    offenders = []
    for path in sorted(TESTS.rglob("*.py")):
        if path.name in ("hang_guard.py", Path(__file__).name):
            continue
        offenders += [f"{path.relative_to(TESTS)}:{n}: {line}" for n, line in time_bounds(path.read_text())]
    assert not offenders, "literal time bounds (use tests.hang_guard.HANG_GUARD_S):\n" + "\n".join(offenders)


def test_a_time_bound_is_found():
    bad = ("proc.wait(timeout=10)\n"
           "deadline = time.monotonic() + 60\n"
           "asyncio.run(asyncio.wait_for(browse(), 60))\n"
           "assert elapsed < 0.2\n"
           "page.wait_for_function('x', timeout=60_000)\n")
    assert [n for n, _ in time_bounds(bad)] == [1, 2, 3, 4, 5]
    fine = ("proc.wait(timeout=HANG_GUARD_S)\n"
            "client = Client(url, timeout=120)\n"
            "# timeout=5 in a comment\n")
    assert time_bounds(fine) == []

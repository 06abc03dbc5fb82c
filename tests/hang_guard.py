"""The one hang guard of the test suite: how long a test waits for an event before it fails.

Tests never bound wall-clock time (speed is measured in ``benchmarks/``): a wait for an
event waits for the event, and this guard only stops a test that would otherwise hang the
suite. It is deliberately generous, so a loaded 2-core machine (CI, or a fresh clone beside
other work) passes where an idle one does; ``FOGWIND_TEST_HANG_GUARD_S`` overrides it.
pytest-timeout (``[tool.pytest.ini_options] timeout``) is the last guard for a whole test.
"""

import os

HANG_GUARD_S = float(os.environ.get("FOGWIND_TEST_HANG_GUARD_S", "900"))
#: the same in milliseconds, for Playwright's ``timeout=`` arguments
HANG_GUARD_MS = int(HANG_GUARD_S * 1000)

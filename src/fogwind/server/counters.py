"""The machine's life counters, kept in the server's state folder (``STATE/counters.json``).

``fogwind serve`` counts, over every server that ran on the same state folder:

* ``coils_wound``: runs that completed (a resumed run that completes counts once, when it does);
* ``coils_aborted``: runs that ended without completing (aborted, faulted, refused, in error);
* ``faults``: machine faults reported (in a run or between runs);
* ``machine_time_s``: the machine's running time [s]: the server's machine clock
  (:meth:`fogwind.server.machine.MachineService.clock_s`), advanced while the server runs.

The file is rewritten atomically (temporary file + rename) after each run, each fault, at most
every :data:`SAVE_EVERY_S` of wall time while the clock advances, and when the server stops: a
kill loses at most that much machine time, never a coil. A file that cannot be read (not JSON,
a missing or negative counter) is one :class:`~fogwind.errors.InputError` naming it: the
counters are never silently started again from zero.
"""

from __future__ import annotations

import json
import logging
import math
import threading
import time
from pathlib import Path

from fogwind.errors import FogwindError, InputError

log = logging.getLogger("fogwind.serve")

COUNTERS_FILE = "counters.json"
SAVE_EVERY_S = 10.0   # the most wall time between two saves while the machine clock advances [s]
FORMAT = "fogwind-counters"
COUNTS = ("coils_wound", "coils_aborted", "faults")


class MachineCounters:
    """The counters of the state folder ``state_dir`` (module docstring); thread-safe."""

    def __init__(self, state_dir: Path):
        self.path = Path(state_dir) / COUNTERS_FILE
        self.values = _load(self.path)
        self._clock_s: float | None = None   # the server clock last seen [s]
        self._saved_at = time.monotonic()
        self._lock = threading.Lock()

    def run_ended(self, outcome: str) -> None:
        """A run ended with ``outcome`` (``completed``: a coil wound; anything else: aborted)."""
        with self._lock:
            self.values["coils_wound" if outcome == "completed" else "coils_aborted"] += 1
        self.save()

    def fault(self) -> None:
        """The machine reported a fault."""
        with self._lock:
            self.values["faults"] += 1
        self.save()

    def advance(self, clock_s: float) -> None:
        """The server's machine clock reads ``clock_s`` [s]: add what it advanced since the last
        reading (a clock that went back, a new controller, only sets the new reading)."""
        with self._lock:
            last, self._clock_s = self._clock_s, float(clock_s)
            if last is not None and math.isfinite(clock_s) and clock_s > last:
                self.values["machine_time_s"] += clock_s - last
            due = time.monotonic() - self._saved_at >= SAVE_EVERY_S
        if due:
            self.save()

    def snapshot(self) -> dict:
        """The counters now: ``coils_wound``, ``coils_aborted``, ``faults``, ``machine_time_s`` [s]."""
        with self._lock:
            return dict(self.values)

    def save(self) -> None:
        """Write the file atomically; a failure (a full disk) is a warning in the server's log, the
        counts stay in memory and the next save tries again."""
        from fogwind.outputs import write_text

        with self._lock:
            payload = {"format": FORMAT, **self.values}
            self._saved_at = time.monotonic()
            try:
                write_text(self.path, json.dumps(payload, indent=2) + "\n")
            except (OSError, FogwindError) as exc:
                log.warning("%s: the machine counters could not be saved (%s); trying again at the next save",
                            self.path, exc)


def _load(path: Path) -> dict:
    """The counters in ``path`` (zero when there is no file); a damaged file is an InputError."""
    if not path.exists():
        return {**{k: 0 for k in COUNTS}, "machine_time_s": 0.0}
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise InputError(f"{path}: the machine counters cannot be read ({exc}); restore the file from a "
                         "backup or move it away to count from zero") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise InputError(f"{path}: not a fogwind counters file (format {FORMAT!r}); restore it or move it away")
    out: dict = {}
    for key in COUNTS + ("machine_time_s",):
        value = data.get(key)
        ok = isinstance(value, int) and not isinstance(value, bool) if key in COUNTS else \
            isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
        if not ok or value < 0:
            raise InputError(f"{path}: key {key}: {value!r} is not a count (a whole number >= 0"
                             f"{'' if key in COUNTS else ', seconds'}); restore the file or move it away")
        out[key] = value if key in COUNTS else float(value)
    return out

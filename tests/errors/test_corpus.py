"""Every malformed input of the corpus (tests/errors/make_corpus.py): its exit code, one line, no
traceback, the file / line:col / key / option it names; a case that hangs is stopped by the hang guard.

Each case runs in-process (``fogwind.cli.main``) in its own empty folder, under a SIGALRM
hang guard (tests/hang_guard.py): a case that hangs fails, it does not hang the suite; no case is
bounded in time.
The cases marked ``subprocess`` also run as real ``python -m fogwind`` processes (hard
timeout, real stderr, real exit code), so the in-process harness cannot hide a traceback
printed by the interpreter itself.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.errors.make_corpus import RUN, Case, all_cases
from tests.hang_guard import HANG_GUARD_S

CASE_BOUND_S = HANG_GUARD_S   # in-process, per case (SIGALRM): a hang guard, not a speed bound
SUBPROCESS_BOUND_S = HANG_GUARD_S  # a real process also imports fogwind and its dependencies
ROOT = Path(__file__).resolve().parents[2]

CASES = all_cases()


class CaseTimeout(Exception):
    pass


def _alarm(signum, frame):
    raise CaseTimeout(f"the case took longer than its {CASE_BOUND_S} s bound")


def make_run_folder(folder: Path) -> dict:
    """A small, valid, completed run folder (2 s of signals, a layer, a checkpoint); returns run.json."""
    from fogwind.program.checker import check_text
    from fogwind.program.run_folder import program_parameters, program_record
    from fogwind.runlog import RunWriter

    checked = check_text("set_tension A 6 g\ncheckpoint \"start\"\n", "p.wind", machine=None)
    w = RunWriter(folder, program=program_record(checked), parameters={"program": program_parameters(checked)},
                  flush_rows=500, part_rows=500)
    t = np.arange(1000) / 500.0
    w.append(t_s=t, tension_a_g=6.0 + 0.01 * np.sin(t), tension_b_g=20.0, dancer_a_m=0.0, dancer_b_m=0.0,
             spool_a_rads=0.0, spool_b_rads=0.0, shaft_deg=t * 30.0, layer=1, turn=(t > 0.5).astype(np.int32),
             state_a=2, state_b=0)
    w.event("program.command", 0.0, seq=0, command="set_tension", where="p.wind:1:1", via=[], params={})
    w.close("completed", "", completed=2, total=2, last_checkpoint=None)
    return json.loads((folder / "run.json").read_text())


def _materialize(case: Case, where: Path) -> None:
    if case.run_folder:
        meta = make_run_folder(where / case.run_folder)
        events = (where / case.run_folder / "events.jsonl").read_text()
    for rel, data in case.files.items():
        p = where / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        if data == "RATE0":
            data = json.dumps({**meta, "sample_rate_hz": 0})
        elif data == "KILLED":
            data = json.dumps({**meta, "outcome": None})
        elif isinstance(data, str) and data.startswith("EVENTS\n"):
            data = events + data[len("EVENTS\n"):]
        p.write_bytes(data if isinstance(data, bytes) else data.encode("utf-8"))
    for rel, size in case.sparse.items():
        with open(where / rel, "wb") as fh:
            fh.truncate(size)
    for rel in case.delete:
        (where / rel).unlink()


def _check_output(case: Case, code: int, out: str, err: str) -> None:
    assert "Traceback" not in out + err, f"a traceback:\n{err}"
    assert code == case.code, f"exit {code}, expected {case.code}; stderr: {err!r}"
    if case.code == 0:
        text = out
    else:
        lines = [l for l in err.splitlines() if l.strip()]
        assert len(lines) == case.lines, f"expected {case.lines} error line(s), got {len(lines)}:\n{err}"
        text = lines[-1]
    for name in case.names:
        assert name in text, f"{name!r} not named in {text!r}"


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.name)
def test_case(case: Case, tmp_path, monkeypatch, capsys):
    from fogwind.cli import main

    monkeypatch.chdir(tmp_path)
    _materialize(case, tmp_path)
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, CASE_BOUND_S)
    try:
        code = main(list(case.argv))
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    captured = capsys.readouterr()
    _check_output(case, code, captured.out, captured.err)


@pytest.mark.parametrize("case", [c for c in CASES if c.subprocess], ids=lambda c: c.name)
def test_case_as_a_process(case: Case, tmp_path):
    _materialize(case, tmp_path)
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    proc = subprocess.run([sys.executable, "-m", "fogwind", *case.argv], cwd=tmp_path, capture_output=True,
                          text=True, timeout=SUBPROCESS_BOUND_S, stdin=subprocess.DEVNULL, env=env)
    _check_output(case, proc.returncode, proc.stdout, proc.stderr)


def test_the_corpus_is_large_and_covers_every_kind():
    from collections import Counter

    counts = Counter(c.category for c in CASES)
    assert len(CASES) >= 200
    assert set(counts) == {"program", "spec", "scenario", "daq", "run_folder", "cli"}
    assert all(n >= 10 for n in counts.values()), counts
    assert all(c.names or c.code == 0 or c.name.startswith("cli_run_to_spool") for c in CASES)

"""Run folders: round trip, crash safety under SIGKILL, truncated folders."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from fogwind.errors import InputError
from fogwind.runlog import SIGNAL_COLUMNS, RunReader, RunWriter


def block(t0: float, n: int, rate: float = 500.0) -> dict:
    t = t0 + np.arange(n) / rate
    return dict(
        t_s=t,
        tension_a_g=6.0 + np.sin(t),
        tension_b_g=np.zeros(n),
        dancer_a_m=1e-3 * np.cos(t),
        dancer_b_m=0.0,
        spool_a_rads=5.0,
        spool_b_rads=0.0,
        shaft_deg=90.0 * t,
        layer=1,
        turn=(90.0 * t // 360).astype(int) + 1,
        state_a=2,
        state_b=3,
    )


def test_round_trip_rows_events_outcome(tmp_path):
    run = tmp_path / "run"
    with RunWriter(run, spec={"name": "tiny"}, program="wind 1", parameters={"tension_g": 6}, part_rows=1000) as w:
        for k in range(7):  # 7 blocks of 333 rows -> 2331 rows: parts of 1000, 1000, 331
            w.append(**block(k * 333 / 500, 333))
            w.event("tick", k * 333 / 500, k=k)
    r = RunReader(run)
    assert r.notes == [] and not r.truncated
    assert r.outcome["status"] == "completed" and r.outcome["rows"] == 2331
    assert r.part_rows() == [1000, 1000, 331]
    sig = r.read_signals()
    expected = {k: np.concatenate([np.broadcast_to(block(i * 333 / 500, 333)[k], (333,)) for i in range(7)]) for k in SIGNAL_COLUMNS}
    for name in SIGNAL_COLUMNS:
        np.testing.assert_allclose(sig[name], expected[name], rtol=1e-6, atol=1e-7, err_msg=name)
    assert [e["k"] for e in r.events()] == list(range(7))
    meta = json.loads((run / "run.json").read_text())
    assert meta["spec"] == {"name": "tiny"} and meta["parameters"]["tension_g"] == 6
    assert not list((run / "signals").glob("tail-*"))


def test_exception_inside_block_records_error_outcome(tmp_path):
    with pytest.raises(RuntimeError):
        with RunWriter(tmp_path / "r") as w:
            w.append(**block(0.0, 10))
            raise RuntimeError("servo fault")
    r = RunReader(tmp_path / "r")
    assert r.outcome["status"] == "error" and "servo fault" in r.outcome["message"]
    assert r.read_signals()["t_s"].size == 10


def test_writer_refuses_bad_blocks(tmp_path):
    w = RunWriter(tmp_path / "r")
    with pytest.raises(ValueError, match="missing columns"):
        w.append(t_s=[0.0])
    w.append(**block(0.0, 5))
    with pytest.raises(ValueError, match="increase"):
        w.append(**block(0.0, 5))
    w.close()


_CHILD = textwrap.dedent(
    """
    import sys, time, numpy as np
    sys.path.insert(0, {tests!r})
    from test_runlog import block
    from fogwind.runlog import RunWriter
    w = RunWriter({run!r}, part_rows=2000)
    k = 0
    while True:
        w.append(**block(k * 100 / 500, 100))
        w.event("block", k * 100 / 500, k=k)
        if k == 57:
            print("ready", flush=True)
        k += 1
        time.sleep(0.002)
    """
)


def test_sigkill_loses_at_most_one_second_and_no_event(tmp_path):
    run = tmp_path / "killed"
    code = _CHILD.format(tests=str(Path(__file__).parent), run=str(run))
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "ready"
    time.sleep(0.3)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    r = RunReader(run)
    assert r.truncated and any("no outcome" in n for n in r.notes)
    events = r.events()
    t = r.read_signals()["t_s"]
    assert len(events) >= 58
    # every event's block was appended before the event was written; at most 500 rows
    # (1 s at 500 Hz) of them may be missing from the signals
    last_event_end = events[-1]["t_s"] + 100 / 500
    assert t.size > 0
    assert last_event_end - (t[-1] + 1 / 500) <= 1.0 + 1e-9
    np.testing.assert_allclose(np.diff(t), 1 / 500, rtol=1e-6)  # nothing duplicated or lost inside
    assert [e["k"] for e in events] == list(range(len(events)))


def test_truncated_tail_and_torn_event_are_read_up_to_the_cut(tmp_path):
    run = tmp_path / "r"
    w = RunWriter(run, part_rows=1000, flush_rows=100)
    w.append(**block(0.0, 1500))
    w.event("a", 0.0)
    # simulate a kill: no close; cut the tail file inside its last batch and tear the events
    w._tail_file.flush()
    tail = next((run / "signals").glob("tail-*.arrows"))
    data = tail.read_bytes()
    tail.write_bytes(data[:-300])
    with (run / "events.jsonl").open("a") as fh:
        fh.write('{"t_s": 1.0, "ki')
    r = RunReader(run)
    t = r.read_signals()["t_s"]
    assert 1000 < t.size < 1500 and t.size % 100 == 0
    assert [e["kind"] for e in r.events()] == ["a"]
    text = " ".join(r.notes)
    assert "no outcome" in text and "truncated after" in text and "torn last event" in text
    assert r.damage == []  # what a kill leaves is truncation, not damage


def test_unreadable_part_ends_signals_there(tmp_path):
    run = tmp_path / "r"
    with RunWriter(run, part_rows=500) as w:
        w.append(**block(0.0, 1500))
    part1 = run / "signals" / "part-000001.parquet"
    part1.write_bytes(part1.read_bytes()[:100])
    r = RunReader(run)
    assert r.read_signals()["t_s"].size == 500
    assert any("part-000001" in n and "unreadable" in n for n in r.notes)
    assert len(r.damage) == 1 and "part-000001" in r.damage[0]  # no crash leaves a part like this


def test_not_a_run_folder(tmp_path):
    with pytest.raises(InputError, match="run.json"):
        RunReader(tmp_path)
    (tmp_path / "run.json").write_text("{nope")
    with pytest.raises(InputError, match="not valid JSON"):
        RunReader(tmp_path)


@pytest.mark.parametrize("after", [None, 3.0, 1.5, 0.5])
def test_resume_after_a_kill_continues_the_same_folder(tmp_path, after):
    run = tmp_path / "r"
    w = RunWriter(run, parameters={"tension_g": 6}, part_rows=1000, flush_rows=100)
    w.append(**block(0.0, 2550))  # parts 0, 1 and a tail of 500 flushed rows (50 pending: lost)
    w.event("checkpoint", 3.0, layer=1)
    w._tail_file.flush()
    with (run / "events.jsonl").open("a") as fh:
        fh.write('{"t_s": 5.0, "kind": "fa')  # torn by the kill
    w2 = RunWriter.resume(run, after_t_s=after, part_rows=1000, flush_rows=100)
    kept = w2.rows_written
    expected_kept = 2500 if after is None else int(after * 500) + 1
    assert kept == expected_kept
    t_next = (kept) / 500
    w2.event("resumed", t_next)
    w2.append(**block(t_next, 700))
    w2.close("completed")
    r = RunReader(run)
    assert r.notes == []
    t = r.read_signals()["t_s"]
    assert t.size == kept + 700
    np.testing.assert_allclose(np.diff(t), 1 / 500, rtol=1e-6)
    assert [e["kind"] for e in r.events()] == ["checkpoint", "resumed"]
    assert r.meta["resumes"][0]["after_t_s"] == after and r.outcome["rows"] == kept + 700


def test_resume_a_closed_run(tmp_path):
    run = tmp_path / "r"
    with RunWriter(run, part_rows=1000) as w:
        w.append(**block(0.0, 1200))
    with RunWriter.resume(run, part_rows=1000) as w2:
        w2.append(**block(1200 / 500, 300))
    t = RunReader(run).read_signals()["t_s"]
    assert t.size == 1500 and np.all(np.diff(t) > 0)

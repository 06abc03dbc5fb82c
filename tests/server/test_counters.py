"""The machine's life counters: kept across servers in the state folder, written atomically, and a
damaged file is one clear error naming it (never counted again from zero)."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind.errors import InputError
from fogwind.server.counters import COUNTERS_FILE, MachineCounters


def test_counts_survive_a_new_instance_on_the_same_folder(tmp_path):
    c = MachineCounters(tmp_path)
    assert c.snapshot() == {"coils_wound": 0, "coils_aborted": 0, "faults": 0, "machine_time_s": 0.0}
    assert not (tmp_path / COUNTERS_FILE).exists()   # nothing written until there is something to count
    c.run_ended("completed")
    c.run_ended("aborted")
    c.run_ended("fault")
    c.fault()
    c.advance(10.0)     # the first reading only sets where the clock is
    c.advance(70.0)
    c.save()
    again = MachineCounters(tmp_path)
    assert again.snapshot() == {"coils_wound": 1, "coils_aborted": 2, "faults": 1, "machine_time_s": 60.0}
    again.advance(0.0)    # a new server's clock starts at zero: nothing is lost, nothing added
    again.advance(5.0)
    assert again.snapshot()["machine_time_s"] == 65.0
    assert [p.name for p in tmp_path.iterdir()] == [COUNTERS_FILE]   # no temporary file left behind


@settings(max_examples=50, deadline=None)
@given(st.lists(st.floats(min_value=0.0, max_value=1e6, allow_nan=False), min_size=1, max_size=30))
def test_machine_time_is_the_sum_of_the_clocks_advances(readings):
    """Whatever the clock does (a restart goes back to 0), the counter adds exactly its forward steps."""
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as d:
        c = MachineCounters(Path(d))
        for r in readings:
            c.advance(r)
        expected = sum(max(0.0, b - a) for a, b in zip(readings, readings[1:]))
        assert c.snapshot()["machine_time_s"] == pytest.approx(expected, rel=1e-12, abs=1e-9)


@pytest.mark.parametrize("text, words", [
    ("{not json", ["cannot be read"]),
    ('{"format": "fogwind-counters", "coils_wound": -1, "coils_aborted": 0, "faults": 0, "machine_time_s": 0}',
     ["coils_wound", "-1"]),
    ('{"format": "fogwind-counters", "coils_wound": 3, "coils_aborted": 0, "faults": 0}', ["machine_time_s"]),
    ('{"format": "fogwind-counters", "coils_wound": 2.5, "coils_aborted": 0, "faults": 0, "machine_time_s": 1}',
     ["coils_wound", "2.5"]),
    ('{"coils_wound": 3}', ["not a fogwind counters file"]),
    ("[]", ["not a fogwind counters file"]),
])
def test_a_damaged_file_is_one_error_naming_it_and_is_left_as_it_was(tmp_path, text, words):
    path = tmp_path / COUNTERS_FILE
    path.write_text(text)
    with pytest.raises(InputError) as err:
        MachineCounters(tmp_path)
    message = str(err.value)
    assert str(path) in message and "\n" not in message
    for w in words:
        assert w in message, message
    assert path.read_text() == text   # never overwritten with zeros


def test_the_file_is_json_with_its_format(tmp_path):
    c = MachineCounters(tmp_path)
    c.run_ended("completed")
    data = json.loads((tmp_path / COUNTERS_FILE).read_text())
    assert data == {"format": "fogwind-counters", "coils_wound": 1, "coils_aborted": 0, "faults": 0,
                    "machine_time_s": 0.0}


def test_a_save_that_fails_is_a_warning_and_the_counts_stay(tmp_path, caplog):
    c = MachineCounters(tmp_path)
    (tmp_path / COUNTERS_FILE).mkdir()   # the file cannot be written now (as on a full disk)
    c.run_ended("completed")
    assert c.snapshot()["coils_wound"] == 1 and "could not be saved" in caplog.text
    (tmp_path / COUNTERS_FILE).rmdir()
    c.save()
    assert json.loads((tmp_path / COUNTERS_FILE).read_text())["coils_wound"] == 1

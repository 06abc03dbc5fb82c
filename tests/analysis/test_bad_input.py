"""Bad input: one message naming the file (and row or column), exit code 2, no traceback."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind.runlog import RunWriter


def _one_line_error(res, *needles):
    assert res.code == 2, (res.out, res.err)
    lines = [ln for ln in res.err.splitlines() if ln.strip()]
    assert len(lines) == 1 and "Traceback" not in res.err, res.err
    for n in needles:
        assert n in lines[0], (n, lines[0])
    return lines[0]


def test_no_tension_column(cli, tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("t_s,voltage\n0,1\n0.002,2\n")
    _one_line_error(cli("report", p, "--no-html"), str(p), "no tension column", "voltage")


def test_text_in_numeric_column_names_row_and_column(cli, tmp_path):
    p = tmp_path / "x.csv"
    rows = "".join(f"{i / 500},{6.0 + 0.01 * i}\n" for i in range(200))
    p.write_text("t_s,tension_g\n" + rows + "0.4,six\n" + rows)
    _one_line_error(cli("report", p, "--no-html"), f"{p}:202", "tension_g", "'six'")


def test_text_far_into_a_big_file_is_found(cli, tmp_path):
    p = tmp_path / "big.csv"
    n = 300_000
    body = "\n".join(f"{i * 0.002:.3f},6.0" for i in range(n))
    p.write_text("t_s,tension_g\n" + body + "\n1e9,oops\n")
    _one_line_error(cli("report", p, "--no-html"), f"{p}:{n + 2}", "'oops'")


def test_sample_rate_zero(cli, tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("tension_g\n6\n6.1\n")
    _one_line_error(cli("report", p, "--rate", "0", "--no-html"), "sample rate must be > 0")
    p.write_text("# sample_rate_hz = 0\ntension_g\n6\n6.1\n")
    _one_line_error(cli("report", p, "--no-html"), str(p), "sample rate must be > 0")
    p.write_text("t_s,tension_g\n1,6\n1,6.1\n1,6\n")
    _one_line_error(cli("report", p, "--no-html"), str(p), "t_s", "sample rate would be zero")


def test_no_rate_no_time(cli, tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("tension_g\n6\n6.1\n")
    _one_line_error(cli("report", p, "--no-html"), str(p), "--rate")


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n"])
def test_empty_file(cli, tmp_path, text):
    p = tmp_path / "empty.csv"
    p.write_text(text)
    _one_line_error(cli("report", p, "--no-html"), str(p), "empty file")


def test_header_only(cli, tmp_path):
    p = tmp_path / "h.csv"
    p.write_text("t_s,tension_g\n")
    _one_line_error(cli("report", p, "--no-html"), str(p), "no data rows")


def test_counts_without_calibration(cli, tmp_path):
    p = tmp_path / "c.csv"
    p.write_text("t_s,adc_counts\n0,32768\n0.002,32770\n")
    _one_line_error(cli("report", p, "--no-html"), str(p), "--gain")


def test_missing_file_and_plain_directory(cli, tmp_path):
    _one_line_error(cli("report", tmp_path / "nope.csv", "--no-html"), "nope.csv", "not found")
    _one_line_error(cli("report", tmp_path, "--no-html"), str(tmp_path), "run folder")


def _killed_run(folder, seconds=7.2):
    """A run folder as a killed writer leaves it: parts, an unfinished tail, no outcome."""
    w = RunWriter(folder, parameters={"tension_g": 6.0}, part_rows=1000)
    n = int(seconds * 500)
    t = np.arange(n) / 500
    w.append(t_s=t, tension_a_g=6 + 0.1 * np.sin(2 * np.pi * 17.03 * t), tension_b_g=0.0, dancer_a_m=0.0,
             dancer_b_m=0.0, spool_a_rads=1.0, spool_b_rads=0.0, shaft_deg=90 * t, layer=1, turn=1,
             state_a=2, state_b=3)
    w.event("start", 0.0)
    w._tail_file.flush()  # what the OS has after the kill
    return n


def test_truncated_run_folder_is_analysed_up_to_its_end_and_says_so(cli, tmp_path):
    run = tmp_path / "run"
    n = _killed_run(run)
    tail = next((run / "signals").glob("tail-*.arrows"))
    tail.write_bytes(tail.read_bytes()[:-200])  # cut inside the last batch
    res = cli("report", run, "--json", "--no-html")
    assert res.code == 0, res.err
    d = res.json()
    assert d["truncated"] is True
    notes = " ".join(d["record"]["notes"])
    assert "no outcome" in notes and "truncated after" in notes
    samples = d["channels"][0]["raw"]["n"]
    assert 1000 <= samples < n and samples % 500 == 0
    res = cli("report", run, "--no-html")
    assert "truncated" in res.out


def test_run_folder_without_run_json(cli, tmp_path):
    run = tmp_path / "run"
    _killed_run(run)
    (run / "run.json").unlink()
    _one_line_error(cli("report", run, "--no-html"), "run.json")


def test_run_folder_with_no_signals_at_all(cli, tmp_path):
    run = tmp_path / "run"
    RunWriter(run)
    _one_line_error(cli("report", run, "--no-html"), str(run), "no samples", "no outcome")


def test_row_with_missing_column(cli, tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("t_s,tension_g\n0,6\n0.002,6.1\n0.004\n0.006,6\n")
    _one_line_error(cli("report", p, "--no-html"), f"{p}:4", "expected 2 columns, found 1")


def test_bad_option_values(cli, tmp_path):
    p = tmp_path / "x.csv"
    p.write_text("t_s,tension_g\n0,6\n0.002,6.1\n")
    _one_line_error(cli("report", p, "--band", "0", "--no-html"), "--band")
    _one_line_error(cli("report", p, "--column", "nope", "--no-html"), str(p), "no column 'nope'")


def _closed_run(folder, parts=3):
    """A cleanly closed run folder of ``parts`` Parquet parts (1000 rows each)."""
    with RunWriter(folder, parameters={"tension_g": 6.0}, part_rows=1000) as w:
        n = 1000 * parts
        t = np.arange(n) / 500
        w.append(t_s=t, tension_a_g=6.0 + 0.01 * np.sin(t), tension_b_g=0.0, dancer_a_m=0.0, dancer_b_m=0.0,
                 spool_a_rads=1.0, spool_b_rads=0.0, shaft_deg=90 * t, layer=1, turn=1, state_a=2, state_b=3)
    return sorted((folder / "signals").glob("part-*.parquet"))


@pytest.mark.parametrize("html", [False, True], ids=["--no-html", "with the report (and the wound coil)"])
@pytest.mark.parametrize("which", [0, 1], ids=["first part", "a middle part"])
def test_corrupt_parquet_part_is_one_line_naming_it(cli, tmp_path, which, html):
    run = tmp_path / "run"
    part = _closed_run(run)[which]
    part.write_bytes(part.read_bytes()[:300])  # parts are written whole: no crash leaves this
    res = cli("report", run, "--out", tmp_path / "rep", *([] if html else ["--no-html"]))
    _one_line_error(res, str(part), "not a readable Parquet part", "damaged")
    assert not (tmp_path / "rep" / "report.html").exists()


def test_missing_or_foreign_parquet_part_is_one_line_naming_it(cli, tmp_path):
    import pyarrow as pa
    import pyarrow.parquet as pq

    run = tmp_path / "run"
    parts = _closed_run(run)
    parts[1].unlink()
    _one_line_error(cli("report", run), str(run / "signals"), "part 000001 is missing", "damaged")
    pq.write_table(pa.table({"t_s": [0.0, 0.002]}), parts[1])
    _one_line_error(cli("report", run), str(parts[1]), "no column tension_a_g", "damaged")


def test_empty_signals_dir_is_one_line(cli, tmp_path):
    run = tmp_path / "run"
    for part in _closed_run(run):
        part.unlink()
    assert (run / "signals").is_dir() and not any((run / "signals").iterdir())
    _one_line_error(cli("report", run, "--out", tmp_path / "rep"), str(run), "no samples")


def test_layer_event_without_its_parameters_is_one_line(cli, tmp_path):
    run = tmp_path / "run"
    _closed_run(run, parts=1)
    with (run / "events.jsonl").open("a") as fh:
        fh.write('{"t_s": 1.0, "kind": "program.command", "seq": 4, "command": "layer"}\n')
    _one_line_error(cli("report", run, "--out", tmp_path / "rep"), str(run / "events.jsonl"), "seq 4",
                    "lacks params index, unit, turns")

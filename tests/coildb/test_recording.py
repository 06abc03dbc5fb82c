"""Every run is recorded, and recording never breaks or loses one: ``fogwind wind`` on the twin with
the database unreachable (the wind completes, one warning; ``fogwind coils import`` recovers it,
idempotently, on SQLite and on PostgreSQL), a wind recorded as it ends (identity from the spec: fiber
lot, mandrel id; operator; machine), a job of ``fogwind serve`` (the console login's role), the
verdict a summary carries, and where the database is by default."""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from fogwind.coildb.location import resolve
from fogwind.coildb.store import CoilStore
from tests.hang_guard import HANG_GUARD_S
from tests.program.conftest import SMALL_SPEC

ROOT = Path(__file__).resolve().parents[2]
LOT, MANDREL = "F-2026-117", "M-0042"


def _fogwind(*args, cwd: Path, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "fogwind", *map(str, args)], cwd=cwd, capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(ROOT / "src"), **(env or {})}, timeout=HANG_GUARD_S)


def _closed_port() -> int:
    """A port on 127.0.0.1 nobody listens on (bound, then closed)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def lot_coil(tmp_path_factory) -> Path:
    """The small coil's spec with a fiber lot and a mandrel id, and its program (in one folder)."""
    folder = tmp_path_factory.mktemp("coil")
    text = SMALL_SPEC.read_text().replace("[fiber]\n", f'[fiber]\nlot = "{LOT}"\n').replace(
        "[mandrel]\n", f'[mandrel]\nid = "{MANDREL}"\n')
    (folder / "small.toml").write_text(text)
    done = _fogwind("program", "small.toml", "--out", "small.wind", cwd=folder)
    assert done.returncode == 0, done.stderr
    return folder


@pytest.fixture(scope="module")
def unrecorded_wind(lot_coil) -> tuple[Path, subprocess.CompletedProcess]:
    """A wind of the small coil while its coil database (a PostgreSQL URL) is unreachable."""
    url = f"postgresql://fogwind@127.0.0.1:{_closed_port()}/coils"
    done = _fogwind("wind", "small.wind", "--out", "run-offline", "--unattended", "--db", url, cwd=lot_coil)
    return lot_coil / "run-offline", done


def test_a_wind_completes_when_its_database_is_unreachable_and_says_so_once(unrecorded_wind):
    run, done = unrecorded_wind
    assert done.returncode == 0, done.stderr
    assert "small.wind: completed, 47/47 commands" in done.stdout
    warnings = [line for line in done.stderr.splitlines() if "coil database" in line]
    assert len(warnings) == 1, done.stderr
    assert warnings[0].startswith("fogwind: warning: not recorded in the coil database: coil database ")
    assert "127.0.0.1" in warnings[0] and f"fogwind coils import {run.name}" in warnings[0]
    assert "Traceback" not in done.stderr
    assert (run / "summary.json").is_file() and (run / "report.html").is_file()
    assert json.loads((run / "run.json").read_text())["outcome"]["status"] == "completed"


def test_the_import_recovers_the_unrecorded_wind_once(unrecorded_wind, db_url, cli):
    run, _ = unrecorded_wind
    first = cli("coils", "import", run, "--db", db_url, "--json")
    assert first.code == 0, first.err
    again = cli("coils", "import", run.parent, "--db", db_url, "--json")   # a folder of run folders, again
    assert again.code == 0 and again.json() == first.json()
    rows = CoilStore.open(resolve(db_url)).select()
    assert len(rows) == 1
    row = rows[0]
    meta = json.loads((run / "run.json").read_text())
    assert row["run_id"] == meta["run_id"] and row["id"] == first.json()[0]["id"]
    assert (row["coil"], row["fiber_lot"], row["mandrel_id"]) == ("small-quadrupole", LOT, MANDREL)
    assert row["machine"] == f"twin@{socket.gethostname()}" and row["operator"] == meta["user"]
    assert (row["outcome"], row["turns"], row["plan_turns"], row["layers_wound"]) == ("completed", 30, 30, 4)
    summary = json.loads((run / "summary.json").read_text())
    paying = [r for r in summary["layers"] if r["state"] == "ACTIVE" and r["winding"] and r["layer"] > 0]
    assert row["avg_std_g_max"] == pytest.approx(max(r["avg_std_g"] for r in paying))
    assert row["mean_g"] == pytest.approx(sum(r["mean_g"] * r["n"] for r in paying) / sum(r["n"] for r in paying))
    assert row["defects"] == summary["coil"]["defects_total"]
    assert summary["verdict"]["verdict"] == "PASS"   # the acceptance verdict the wind wrote, recorded
    assert (row["verdict"], row["failed_limits"]) == ("PASS", [])


def test_a_wind_is_recorded_as_it_ends(lot_coil, tmp_path):
    url = f"sqlite:///{tmp_path / 'coils.sqlite'}"
    done = _fogwind("wind", "small.wind", "--out", "run-online", "--unattended", cwd=lot_coil, env={"FOGWIND_DB": url})
    assert done.returncode == 0 and "coil database" not in done.stderr, done.stderr
    (row,) = CoilStore.open(resolve(url)).select()
    assert row["folder"] == str((lot_coil / "run-online").resolve()) and row["fiber_lot"] == LOT
    assert row["program_path"] == "small.wind" and row["kind"] == "wind"
    listed = _fogwind("coils", "list", "--db", url, "--fiber-lot", LOT, cwd=lot_coil)
    assert listed.returncode == 0 and f"small-quadrupole  -      {LOT}" in listed.stdout and "1 run" in listed.stdout


def test_a_bad_database_url_refuses_the_wind_before_anything_moves(lot_coil):
    done = _fogwind("wind", "small.wind", "--out", "run-never", "--db", "mysql://me@db/coils", cwd=lot_coil)
    assert done.returncode == 2 and not (lot_coil / "run-never").exists()
    assert done.stderr.strip().splitlines() == ["fogwind: error: --db: mysql://me@db/coils: the coil database is "
                                                "SQLite (a path or sqlite:///PATH) or PostgreSQL "
                                                "(postgresql://USER@HOST/DB), not mysql"]


def test_the_verdict_a_summary_carries_is_recorded(unrecorded_wind, tmp_path, cli):
    run, _ = unrecorded_wind
    failed = [{"limit": "max_defects", "bound": 0, "value": 3, "unit": "", "where": {"layer": 2, "turn": 7},
               "places": [], "text": "3 placement defects (limit 0)"}]
    acceptance = {"verdict": "FAIL", "passed": False, "coil_class": "tactical", "limits": {"max_defects": 0},
                  "failures": failed, "not_judged": []}   # the shape the acceptance verdict writes
    copies = {}
    for name, verdict in (("fail", acceptance), ("pass", "PASS")):
        copy = shutil.copytree(run, tmp_path / name)
        meta = json.loads((copy / "run.json").read_text())
        meta["run_id"] = f"copy-{name}"
        (copy / "run.json").write_text(json.dumps(meta))
        summary = json.loads((copy / "summary.json").read_text())
        (copy / "summary.json").write_text(json.dumps({**summary, "verdict": verdict}))
        copies[name] = copy
    url = f"sqlite:///{tmp_path / 'coils.sqlite'}"
    assert cli("coils", "import", copies["fail"], copies["pass"], run, "--db", url).code == 0
    rows = {r["run_id"]: r for r in CoilStore.open(resolve(url)).select()}
    assert (rows["copy-fail"]["verdict"], rows["copy-fail"]["failed_limits"]) == ("FAIL", failed)
    assert rows["copy-fail"]["figures"]["acceptance"] == {"coil_class": "tactical", "limits": {"max_defects": 0},
                                                          "not_judged": []}
    assert (rows["copy-pass"]["verdict"], rows["copy-pass"]["failed_limits"]) == ("PASS", [])
    assert rows[json.loads((run / "run.json").read_text())["run_id"]]["verdict"] == "PASS"   # the wind's own
    listed = cli("coils", "list", "--db", url, "--verdict", "FAIL", "--json").json()
    assert [r["run_id"] for r in listed] == ["copy-fail"]


def test_a_run_folder_of_an_older_fogwind_gets_a_stable_id(unrecorded_wind, tmp_path, cli):
    run = shutil.copytree(unrecorded_wind[0], tmp_path / "old")
    meta = json.loads((run / "run.json").read_text())
    for key in ("run_id", "host", "user"):
        meta.pop(key)
    (run / "run.json").write_text(json.dumps(meta))
    url = f"sqlite:///{tmp_path / 'coils.sqlite'}"
    ids = [cli("coils", "import", run, "--db", url, "--json").json()[0]["id"] for _ in range(2)]
    (row,) = CoilStore.open(resolve(url)).select()
    assert ids == [row["id"]] * 2 and len(row["run_id"]) == 32 and row["machine"] == "twin" and row["operator"] is None


def test_a_job_of_the_server_is_recorded_with_the_console_role_that_started_it(tmp_path):
    from tests.server.harness import Server, short_program

    (tmp_path / "short").mkdir()
    text, _ = short_program(tmp_path / "short")
    url = f"sqlite:///{tmp_path / 'serve-coils.sqlite'}"
    server = Server(tmp_path / "state", speed="max", extra=("--db", url))
    try:
        job = server.upload("short.wind", text)
        server.rpc("job.start", {"job": job["id"]})
        server.wait("the job to end", lambda s: s["job"] is None and s["run"]["job"] == job["id"] and s["run"]["outcome"])
        run = server.rpc("job.get", {"job": job["id"]})["result"]["run"]
        view = server.rpc("coils.spc", {"figure": "mean_g"})   # the console's coil section
        bad = server.call("coils.spc", {"figure": "colour"})
    finally:
        assert server.stop() == 0
    (row,) = CoilStore.open(resolve(url)).select()
    assert row["folder"] == str(Path(run).resolve()) and row["operator"] == "console engineer"
    assert row["outcome"] == "completed" and row["machine"] == f"twin@{socket.gethostname()}"
    assert view["db"] == url and [c["id"] for c in view["coils"]] == [row["id"]]
    (chart,) = view["charts"]
    assert (chart["machine"], chart["n"], chart["center"], chart["ucl"]) == (row["machine"], 1, row["mean_g"], None)
    assert bad["error"]["code"] == -32602 and "figure" in bad["error"]["message"]


def test_the_database_is_found_where_the_docs_say(tmp_path, monkeypatch):
    monkeypatch.delenv("FOGWIND_DB", raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    monkeypatch.setenv("FOGWIND_CONFIG", str(tmp_path / "config.toml"))
    default = resolve(None)
    assert (default.url, default.source) == (f"sqlite:///{tmp_path / 'data' / 'fogwind' / 'coils.sqlite'}", "default")
    assert resolve(None, state=tmp_path / "serve").url == f"sqlite:///{tmp_path / 'serve' / 'coils.sqlite'}"
    (tmp_path / "config.toml").write_text('[coils]\ndb = "postgresql://fab@db.factory/coils"\n')
    configured = resolve(None)
    assert configured.url == "postgresql+psycopg://fab@db.factory/coils"
    assert configured.source == f"{tmp_path / 'config.toml'}: coils.db"
    monkeypatch.setenv("FOGWIND_DB", "off")
    assert resolve(None).url is None
    assert resolve("postgresql://fab:secret@db/coils").shown() == "postgresql://fab:***@db/coils"


@pytest.mark.parametrize("value, needle", [
    ("postgresql://fab:secret@db", "--db: postgresql://fab:***@db: names no database"),
    ("sqlite://", "--db: sqlite://: names no database file"),
    ("http://db/coils", "--db: http://db/coils: the coil database is SQLite"),
    ("", "--db: empty"),
])
def test_a_bad_database_value_is_one_line_naming_the_option_never_its_password(cli, value, needle):
    r = cli("coils", "list", "--db", value)
    assert r.code == 2 and needle in r.err and "secret" not in r.err and len(r.err.strip().splitlines()) == 1


def test_a_report_and_a_yield_study_are_recorded_with_the_coil_they_are_of(unrecorded_wind, lot_coil, tmp_path):
    run, _ = unrecorded_wind
    url = f"sqlite:///{tmp_path / 'coils.sqlite'}"
    report = _fogwind("report", run, "--out", tmp_path / "report", "--db", url, cwd=lot_coil)
    assert report.returncode == 0 and "coil database" not in report.stderr, report.stderr
    study = _fogwind("yield", "small.toml", "--runs", "2", "--workers", "0", "--out", tmp_path / "yield",
                     "--max-defects", "0", "--db", url, cwd=lot_coil)
    assert study.returncode == 0 and "coil database" not in study.stderr, study.stderr
    rows = {r["kind"]: r for r in CoilStore.open(resolve(url)).select([])}
    assert set(rows) == {"report", "yield"}
    rep, yld = rows["report"], rows["yield"]
    assert rep["source_run_id"] == json.loads((run / "run.json").read_text())["run_id"]
    assert (rep["coil"], rep["fiber_lot"], rep["folder"]) == ("small-quadrupole", LOT, str((tmp_path / "report").resolve()))
    assert set(rep["figures"]["channels"]) == {"tension_a_g", "tension_b_g"}
    assert (yld["coil"], yld["fiber_lot"], yld["mandrel_id"]) == ("small-quadrupole", LOT, MANDREL)
    summary = json.loads((tmp_path / "yield" / "summary.json").read_text())
    assert yld["figures"]["runs"] == 2 and yld["figures"]["designs"][0]["yield"] == summary["designs"][0]["yield"]
    listed = _fogwind("coils", "list", "--db", url, "--kind", "all", "--json", cwd=lot_coil)
    assert sorted(r["kind"] for r in json.loads(listed.stdout)) == ["report", "yield"]


def test_a_controller_is_named_by_its_endpoint_without_its_user():
    from fogwind.coildb.records import machine_name

    assert machine_name("opcua://operator@10.0.0.5:4840/winder", "vm") == "opcua://10.0.0.5:4840/winder"
    assert machine_name("twin", "vm") == "twin@vm" and machine_name(None, None) == "twin"


def test_a_server_whose_database_is_unreachable_runs_its_jobs_and_warns_once(tmp_path):
    from tests.server.harness import Server, short_program

    (tmp_path / "short").mkdir()
    text, _ = short_program(tmp_path / "short")
    url = f"postgresql://fogwind@127.0.0.1:{_closed_port()}/coils"
    server = Server(tmp_path / "state", speed="max", extra=("--db", url))
    try:
        outcomes = []
        for _ in range(2):
            job = server.upload("short.wind", text)
            server.rpc("job.start", {"job": job["id"]})
            st = server.wait("the job to end", lambda s: s["job"] is None and s["run"]["job"] == job["id"]
                             and s["run"]["outcome"])
            outcomes.append(st["run"]["outcome"])
        view = server.call("coils.spc", {})
    finally:
        assert server.stop() == 0
    assert outcomes == ["completed", "completed"]
    warnings = [line for line in server.err if "not recorded in the coil database" in line]
    assert len(warnings) == 1, server.err
    assert "127.0.0.1" in warnings[0] and "fogwind coils import" in warnings[0]
    assert view["error"]["code"] == -32013 and "coils.spc: coil database postgresql://" in view["error"]["message"]
    runs = sorted((tmp_path / "state" / "runs").iterdir())
    assert len(runs) == 2 and all((r / "summary.json").is_file() for r in runs)


def test_a_faulted_wind_whose_output_reader_left_is_recorded(lot_coil, tmp_path):
    url = f"sqlite:///{tmp_path / 'coils.sqlite'}"
    wind = (f"{sys.executable} -m fogwind wind small.wind --out {tmp_path / 'run-fault'} --unattended "
            "--fault fiber_break:A@120 | head -1")
    done = subprocess.run(["bash", "-c", wind], cwd=lot_coil, capture_output=True, text=True, timeout=HANG_GUARD_S,
                          env={**os.environ, "PYTHONPATH": str(ROOT / "src"), "FOGWIND_DB": url})
    assert done.stdout.startswith("small.wind: fault, "), done.stdout + done.stderr
    (row,) = CoilStore.open(resolve(url)).select()
    assert (row["outcome"], row["figures"]["faults"]) == ("fault", ["fiber_break"])
    assert row["commands_done"] < row["commands_total"] == 47 and row["layers_wound"] < 4


@pytest.mark.parametrize("summary, expected", [
    ({}, (None, [])),
    ({"verdict": None}, (None, [])),
    ({"verdict": "pass"}, ("PASS", [])),
    ({"verdict": "FAIL", "failed_limits": ["max_defects"]}, ("FAIL", ["max_defects"])),
    ({"verdict": {"passed": False, "failures": [{"limit": "max_std_g"}]}}, ("FAIL", [{"limit": "max_std_g"}])),
    ({"verdict": {"status": "PASS", "failed": []}}, ("PASS", [])),
])
def test_the_verdict_is_read_from_the_shapes_a_summary_may_carry(summary, expected):
    from fogwind.coildb.records import verdict_of

    assert verdict_of(summary) == expected


def test_a_verdict_that_is_neither_pass_nor_fail_is_refused_naming_it():
    from fogwind.coildb.records import verdict_of
    from fogwind.errors import InputError

    with pytest.raises(InputError, match="summary.json: verdict 'MAYBE': expected PASS or FAIL"):
        verdict_of({"verdict": "MAYBE"})

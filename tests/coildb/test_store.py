"""The coil database on SQLite and on a real PostgreSQL server: migrations, upserts, concurrent writers,
the filters and the CSV export."""

from __future__ import annotations

import csv
import datetime as dt
import io
import subprocess
import sys
from pathlib import Path

import pytest
import sqlalchemy as sa

from fogwind.coildb import schema
from fogwind.coildb.location import DbTarget, resolve
from fogwind.coildb.query import Filters, select, to_csv
from fogwind.coildb.store import CoilDbError, CoilStore, head_revision
from tests.coildb.rows import T0, coil_row
from tests.hang_guard import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[2]


def _target(url: str) -> DbTarget:
    return resolve(url, option="test")


def _open(url: str) -> CoilStore:
    return CoilStore.open(_target(url))


def test_a_new_database_is_created_at_the_head_revision_with_the_schema_the_code_reads(db_url):
    store = _open(db_url)
    assert store.revision() == head_revision() == "0002"
    inspector = sa.inspect(store.engine)
    columns = {c["name"] for c in inspector.get_columns("runs")}
    assert columns == {c.name for c in schema.runs.columns}
    indexed = {tuple(i["column_names"]) for i in inspector.get_indexes("runs")}
    assert {("started_utc",), ("machine",), ("order_number",), ("fiber_lot",), ("verdict",)} <= indexed
    assert store.count() == 0
    _open(db_url)   # opening again migrates nothing and loses nothing
    assert store.revision() == "0002"


def test_a_database_of_the_previous_revision_is_upgraded_and_keeps_its_rows(db_url):
    store = CoilStore.open(_target(db_url), migrate=False)
    store.upgrade("0001")
    assert store.revision() == "0001"
    old = {k: v for k, v in coil_row(1, order_number="MES-7").items() if k not in ("verdict", "failed_limits")}
    old["recorded_utc"] = T0
    with store.engine.begin() as conn:   # written by the code of revision 0001: no verdict columns
        conn.execute(sa.table("runs", *[sa.column(k) for k in old]).insert().values(
            **{**old, "figures": '{"k": 1}'}))
    upgraded = _open(db_url)
    assert upgraded.revision() == "0002"
    (row,) = upgraded.select()
    assert (row["run_id"], row["order_number"], row["verdict"], row["failed_limits"]) == ("run-000001", "MES-7", None, [])
    assert row["started_utc"] == T0 + dt.timedelta(hours=1)


def test_a_database_newer_than_the_code_is_refused_with_one_line(db_url, cli):
    store = _open(db_url)
    with store.engine.begin() as conn:
        conn.execute(sa.text("UPDATE alembic_version SET version_num = '0099'"))
    with pytest.raises(CoilDbError, match="revision 0099, newer than this fogwind knows .up to 0002.: upgrade fogwind"):
        _open(db_url)
    r = cli("coils", "list", "--db", db_url)
    assert r.code == 2 and r.out == "" and len(r.err.strip().splitlines()) == 1 and "newer than this fogwind" in r.err
    assert "Traceback" not in r.err


def test_recording_a_run_again_updates_its_row_in_place(db_url):
    store = _open(db_url)
    first = store.record(coil_row(1))
    again = store.record(coil_row(1, verdict="FAIL", failed_limits=[{"limit": "max_defects", "layer": 3}]))
    assert first == again and store.count() == 1
    (row,) = store.select()
    assert row["verdict"] == "FAIL" and row["failed_limits"] == [{"limit": "max_defects", "layer": 3}]
    assert row["started_utc"] == T0 + dt.timedelta(hours=1) and row["started_utc"].tzinfo is not None


WRITER = """
import sys
from fogwind.coildb.location import resolve
from fogwind.coildb.store import CoilStore
from tests.coildb.rows import coil_row

url, who, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
store = CoilStore.open(resolve(url, option="writer " + who))   # both open a database nobody migrated yet
for k in range(n):
    store.record(coil_row(k, run_id=f"{who}-{k:03d}", machine="twin@" + who))
print("done", who)
"""


def test_two_processes_writing_at_once_lose_nothing(db_url):
    procs = [subprocess.Popen([sys.executable, "-c", WRITER, db_url, who, "50"], cwd=ROOT, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for who in ("a", "b")]
    outs = [p.communicate(timeout=HANG_GUARD_S) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    rows = _open(db_url).select()
    assert len(rows) == 100
    assert len({r["id"] for r in rows}) == 100 and len({r["run_id"] for r in rows}) == 100
    assert {r["run_id"] for r in rows} == {f"{w}-{k:03d}" for w in "ab" for k in range(50)}
    assert sum(r["machine"] == "twin@a" for r in rows) == sum(r["machine"] == "twin@b" for r in rows) == 50


def _filled(db_url) -> CoilStore:
    store = _open(db_url)
    for k in range(1, 13):
        store.record(coil_row(k, machine="twin@a" if k % 2 else "opcua://10.0.0.5:4840",
                              verdict=("PASS", "FAIL", None)[k % 3], order_number=f"MES-{k // 4}",
                              fiber_lot="L-22" if k <= 6 else "L-23", operator="ana"))
    store.record(coil_row(99, kind="yield", machine="fast-path@a"))
    return store


def _ks(rows) -> list[int]:
    return [int(r["run_id"].split("-")[1]) for r in rows]


def test_the_filters_keep_what_they_name(db_url):
    store = _filled(db_url)
    assert _ks(select(store, Filters())) == list(range(1, 13))   # winds only, oldest first
    assert _ks(select(store, Filters(kind="all"))) == [*range(1, 13), 99]
    assert _ks(select(store, Filters(kind="yield"))) == [99]
    assert _ks(select(store, Filters(machine="twin@a"))) == [1, 3, 5, 7, 9, 11]
    assert _ks(select(store, Filters(machine="opcua://*"))) == [2, 4, 6, 8, 10, 12]
    assert _ks(select(store, Filters(verdict="PASS"))) == [3, 6, 9, 12]
    assert _ks(select(store, Filters(verdict="fail"))) == [1, 4, 7, 10]
    assert _ks(select(store, Filters(verdict="none"))) == [2, 5, 8, 11]
    assert _ks(select(store, Filters(order="MES-1"))) == [4, 5, 6, 7]
    assert _ks(select(store, Filters(fiber_lot="L-23", verdict="PASS"))) == [9, 12]
    # T0 is 2026-11-02 08:00 UTC and coil k started k hours later: 2026-11-02 runs 1..15
    assert _ks(select(store, Filters(since="2026-11-02T12:00"))) == list(range(4, 13))
    assert _ks(select(store, Filters(until="2026-11-02T12:00"))) == [1, 2, 3]
    assert _ks(select(store, Filters(since="2026-11-02", until="2026-11-02"))) == list(range(1, 13))
    assert _ks(select(store, Filters(since="2026-11-03"))) == []
    assert _ks(select(store, Filters(since="2026-11-02T10:00+02:00", until="2026-11-02T13:30+02:00"))) == [1, 2, 3]
    assert _ks(select(store, Filters(), limit=2)) == [11, 12]


@pytest.mark.parametrize("filters, needle", [
    (Filters(since="2026-13-01"), "--since '2026-13-01': not a date"),
    (Filters(until="yesterday"), "--until 'yesterday': not a date"),
    (Filters(verdict="maybe"), "--verdict 'maybe': choose PASS, FAIL or none"),
    (Filters(kind="coil"), "--kind 'coil': choose one of wind, report, yield, all"),
])
def test_a_bad_filter_is_one_line_naming_its_option(tmp_path, filters, needle):
    store = _open(f"sqlite:///{tmp_path / 'c.sqlite'}")
    with pytest.raises(Exception, match=needle.replace("(", r"\(").replace(")", r"\)")):
        select(store, filters)


def test_the_csv_export_holds_every_column_of_the_rows_kept(db_url, cli, tmp_path):
    store = _filled(db_url)
    rows = select(store, Filters(fiber_lot="L-22"))
    table = list(csv.DictReader(io.StringIO(to_csv(rows))))
    assert list(table[0]) == ["id", *schema.COLUMNS]
    assert [t["run_id"] for t in table] == [r["run_id"] for r in rows] == [f"run-{k:06d}" for k in range(1, 7)]
    assert table[0]["started_utc"] == "2026-11-02T09:00:00+00:00" and table[0]["figures"] == '{"k": 1}'
    assert table[0]["verdict"] == "FAIL" and table[1]["verdict"] == "" and table[0]["failed_limits"] == "[]"
    assert float(table[2]["mean_g"]) == pytest.approx(6.03)
    out = tmp_path / "coils.csv"
    r = cli("coils", "export", "--db", db_url, "--fiber-lot", "L-22", "--out", out)
    assert r.code == 0 and r.out.strip() == f"{out}: 6 runs"
    assert out.read_text() == to_csv(rows)
    listed = cli("coils", "list", "--db", db_url, "--verdict", "PASS", "--json")
    assert [row["run_id"] for row in listed.json()] == [f"run-{k:06d}" for k in (3, 6, 9, 12)]

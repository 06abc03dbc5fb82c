"""CLI: ``fogwind coils list | show | export | import | spc``: the coil database."""

from __future__ import annotations

from pathlib import Path
from typing import List, Optional

import typer

from fogwind.coildb.location import DB_HELP

COILS_HELP = ("The coil database: every wind, report and yield run recorded (SQLite by default, PostgreSQL "
              "for a factory); list, show, export, import run folders, SPC charts.")
_DB = typer.Option(None, "--db", help=DB_HELP)
_SINCE = typer.Option(None, "--since", help="Runs started on or after this date (YYYY-MM-DD or an ISO time, UTC).")
_UNTIL = typer.Option(None, "--until", help="Runs started up to the end of this date (or before this time, UTC).")
_MACHINE = typer.Option(None, "--machine", help="Runs of this machine (twin@HOST, opcua://HOST:PORT; * matches any text).")
_VERDICT = typer.Option(None, "--verdict", help="Coils with this verdict: PASS, FAIL or none.")
_ORDER = typer.Option(None, "--order", help="Coils of this order number (the MES order; * matches any text).")
_LOT = typer.Option(None, "--fiber-lot", help="Coils wound from this fiber lot ([fiber] lot of the spec).")
_KIND = typer.Option("wind", "--kind", help="Which runs: wind, report, yield or all.")


def _filters(since, until, machine, verdict, order, fiber_lot, kind):
    from fogwind.coildb.query import Filters

    return Filters(since, until, machine, verdict, order, fiber_lot, kind)


def list_command(db: Optional[str] = _DB, since: Optional[str] = _SINCE, until: Optional[str] = _UNTIL,
                 machine: Optional[str] = _MACHINE, verdict: Optional[str] = _VERDICT, order: Optional[str] = _ORDER,
                 fiber_lot: Optional[str] = _LOT, kind: str = _KIND,
                 limit: Optional[int] = typer.Option(None, "--limit", help="Only the newest this many."),
                 json_output: bool = typer.Option(False, "--json", help="Print [{id, run_id, kind, started_utc, ...}].")):
    """List the recorded runs, oldest first: machine, coil, order, fiber lot, operator, figures, verdict."""
    from fogwind.coildb.query import jsonable, render_list, select
    from fogwind.coildb.store import open_db

    rows = select(open_db(db), _filters(since, until, machine, verdict, order, fiber_lot, kind), limit)
    if json_output:
        from fogwind.cli_support import print_json

        print_json([jsonable(r) for r in rows])
    else:
        typer.echo(render_list(rows))


def show(ref: str = typer.Argument(..., help="The run's row id, or its run id (6 characters or more)."),
         db: Optional[str] = _DB, json_output: bool = typer.Option(False, "--json", help="Print the row as JSON.")):
    """Every recorded field of one run."""
    from fogwind.coildb.query import find, jsonable, render_row
    from fogwind.coildb.store import open_db

    row = find(open_db(db), ref)
    if json_output:
        from fogwind.cli_support import print_json

        print_json(jsonable(row))
    else:
        typer.echo(render_row(row))


def export(out: Optional[Path] = typer.Option(None, "--out", help="CSV file to write (default: print it)."),
           db: Optional[str] = _DB, since: Optional[str] = _SINCE, until: Optional[str] = _UNTIL,
           machine: Optional[str] = _MACHINE, verdict: Optional[str] = _VERDICT, order: Optional[str] = _ORDER,
           fiber_lot: Optional[str] = _LOT, kind: str = _KIND):
    """Export the runs the filters keep as CSV: every column, JSON fields as JSON text."""
    from fogwind.coildb.query import select, to_csv
    from fogwind.coildb.store import open_db

    rows = select(open_db(db), _filters(since, until, machine, verdict, order, fiber_lot, kind))
    if out is None:
        typer.echo(to_csv(rows), nl=False)
        return
    from fogwind.outputs import file_target, write_text

    write_text(file_target(out), to_csv(rows), "--out")
    typer.echo(f"{out}: {len(rows)} run{'s' if len(rows) != 1 else ''}")


def import_command(runs: List[Path] = typer.Argument(..., help="Run folders, or folders of run folders."),
                   db: Optional[str] = _DB,
                   json_output: bool = typer.Option(False, "--json", help="Print [{folder, id}].")):
    """Read run folders into the coil database (again: a run already there keeps its row, updated)."""
    from fogwind.coildb.query import import_runs
    from fogwind.coildb.store import open_db

    done = import_runs(open_db(db), runs)
    if json_output:
        from fogwind.cli_support import print_json

        print_json([{"folder": str(folder), "id": row_id} for folder, row_id in done])
        return
    for folder, row_id in done:
        typer.echo(f"{folder}: coil {row_id}")
    typer.echo(f"{len(done)} run folder{'s' if len(done) != 1 else ''} imported")


def spc(out: Optional[Path] = typer.Option(None, "--out", help="Write the control charts to this PNG."),
        figure: str = typer.Option("avg_std_g_max", "--figure", help="The per-coil figure: mean_g, std_g_max, "
                                   "avg_std_g_max, min_g, defects, turns, wound_m, machine_time_s."),
        db: Optional[str] = _DB, since: Optional[str] = _SINCE, until: Optional[str] = _UNTIL,
        machine: Optional[str] = _MACHINE, order: Optional[str] = _ORDER, fiber_lot: Optional[str] = _LOT,
        json_output: bool = typer.Option(False, "--json", help="Print [{machine, figure, center, ucl, lcl, ...}].")):
    """SPC: each machine's individuals / moving-range control chart of a per-coil figure, limits from the data."""
    from fogwind.coildb.query import select
    from fogwind.coildb.spc import charts, plot, render
    from fogwind.coildb.store import open_db

    found = charts(select(open_db(db), _filters(since, until, machine, None, order, fiber_lot, "wind")), figure)
    if out is not None:
        plot(found, out)
    if json_output:
        from fogwind.cli_support import print_json

        print_json([c.to_json() for c in found])
        return
    typer.echo(render(found) + (f"\nchart: {out}" if out is not None else ""))


def register(app: typer.Typer) -> None:
    """Add the ``fogwind coils`` group to the root CLI."""
    from fogwind.cli_support import add_group

    add_group(app, "coils", COILS_HELP, {"list": list_command, "show": show, "export": export,
                                         "import": import_command, "spc": spc})

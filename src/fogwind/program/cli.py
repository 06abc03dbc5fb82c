"""CLI of the command language: ``fogwind commands | check | program | wind``.

Exit codes: 0 done; 2 the program (or a file, a key) has errors, or the machine
refused a command; 4 a fault stopped the run; 130 the operator aborted.
"""

from __future__ import annotations

import math
import signal
import sys
from contextlib import contextmanager, nullcontext
from pathlib import Path
from typing import Optional

import typer

from fogwind.coildb.location import DB_HELP
from fogwind.errors import InputError

EXIT_BAD_PROGRAM = 2
EXIT_FAULT = 4
EXIT_ABORTED = 130


def _print_diagnostics(diagnostics) -> None:
    for d in diagnostics:
        typer.echo(str(d), err=True)


def _fail_if_errors(diagnostics, json_output: bool, payload: dict, note: str | None = None) -> None:
    """Print every diagnostic (and ``note``: how many more were found) and exit 2, if there is any."""
    if not diagnostics:
        return
    if json_output:
        from fogwind.cli_support import print_json

        print_json(payload)
    _print_diagnostics(diagnostics)
    if note:
        typer.echo(note, err=True)
    raise typer.Exit(EXIT_BAD_PROGRAM)


@contextmanager
def _reported(json_output: bool):
    """Program errors (:class:`~fogwind.program.preflight.ProgramErrors`) printed, exit 2."""
    from fogwind.program.preflight import ProgramErrors

    try:
        yield
    except ProgramErrors as exc:
        _fail_if_errors(exc.diagnostics, json_output, exc.payload, exc.note)


OPCUA_SECURITY_HELP = ("With --backend opcua://USER@HOST:PORT: the security folder of fogwind opcua-setup "
                       "(Basic256Sha256 SignAndEncrypt; the password in FOGWIND_OPCUA_PASSWORD).")
MACHINE_HELP = "Machine parameter TOML the twin runs (default: the shipped one; e.g. from `fogwind tension tune`)."


def commands(
    name: Optional[str] = typer.Argument(None, help="Show one command (or standard sublist) in detail."),
    json_output: bool = typer.Option(False, "--json", help="Print {commands: [...], sublists: [...]}."),
):
    """List every program command with its parameters, units, ranges and help, and the standard sublists."""
    from fogwind.program.checker import standard_library
    from fogwind.program.commands import REGISTRY

    subs = standard_library()
    sublists = [{"name": s.name, "params": [p.name for p in s.params], "help": s.doc,
                 "file": s.pos.file} for s in subs.values()]
    if name is not None and name not in REGISTRY and name not in subs:
        raise InputError(f"commands: no command or standard sublist named {name!r}")
    if json_output:
        from fogwind.cli_support import print_json

        cmds = [c.to_json() for c in REGISTRY.values() if name in (None, c.name)]
        print_json({"commands": cmds, "sublists": [s for s in sublists if name in (None, s["name"])]})
        return
    for kind in ("execution", "parameter", "program"):
        specs = [c for c in REGISTRY.values() if c.kind == kind and name in (None, c.name)]
        if not specs:
            continue
        typer.echo(f"{kind} commands:")
        for spec in specs:
            typer.echo(f"  {spec.name:<12} {spec.help}")
            for p in spec.params:
                opt = "" if p.required else " (optional)"
                typer.echo(f"      {p.name}=<{p.describe()}>{opt}  {p.help}")
    shown = [s for s in sublists if name in (None, s["name"])]
    if shown:
        typer.echo("standard sublists (call NAME key=value ...):")
        for s in shown:
            typer.echo(f"  {s['name']}({', '.join(s['params'])})  {s['help']}")


def check(
    program: Path = typer.Argument(..., help="The .wind program to check."),
    backend: Optional[str] = typer.Option(None, "--backend", help="Dry-run machine: twin (default when present) or record."),
    machine: Optional[Path] = typer.Option(None, "--machine", help=MACHINE_HELP),
    no_dry_run: bool = typer.Option(False, "--no-dry-run", help="Static check only."),
    json_output: bool = typer.Option(False, "--json", help="Print {program, ok, steps, dry_run, errors, more_errors}."),
    opcua_security: Optional[Path] = typer.Option(None, "--opcua-security", help=OPCUA_SECURITY_HELP),
):
    """Check a whole program before any motion: syntax, units, ranges, references, then a dry run.

    Every error is printed as ``file:line:col: message``; exit code 2 if there is any.
    """
    from fogwind.program.preflight import check_program_file

    with _reported(json_output):
        report = check_program_file(program, backend, machine, no_dry_run, opcua_security)
    if json_output:
        from fogwind.cli_support import print_json

        print_json(report.payload)
        return
    name = report.dry_run
    dry = {None: "dry run skipped (--no-dry-run)" if no_dry_run else "dry run skipped (no machine twin in this build)",
           "record": "dry run on the call recorder",
           "twin": "dry run on the twin: no refusals"}.get(name, f"dry run on the twin ({name}'s machine): no refusals")
    typer.echo(f"{program}: ok, {report.payload['steps']} commands; {dry}")


def program(
    spec: Path = typer.Argument(..., help="Coil spec (.toml) or a wind plan (.json from `fogwind coil plan --json`)."),
    out: Optional[Path] = typer.Option(None, "--out", help="Write the program here (default: print it)."),
    pattern: Optional[str] = typer.Option(None, "--pattern", help="Override the spec's pattern."),
    speed: Optional[float] = typer.Option(None, "--speed", help="Winding speed, dps (default 90, or the "
                                          "coil's limit where that is lower; more is refused)."),
    slow_speed: Optional[float] = typer.Option(None, "--slow-speed", help="Slow-zone speed, dps (default 60, the "
                                               "thesis machine's; at most the winding speed)."),
    tension: Optional[float] = typer.Option(None, "--tension", help="Tension set point, g (default: the spec's)."),
    json_output: bool = typer.Option(False, "--json", help="Print {program, layers, swaps, commands, text}."),
):
    """Compile a wind plan into a readable, editable program: layer by layer, swaps through the standard sublist."""
    from fogwind.program.build import build_program

    built = build_program(spec, out, pattern=pattern, speed_dps=speed, slow_speed_dps=slow_speed, tension_g=tension)
    if not built.checked.ok:  # a compiled program must check; anything else is refused, not written
        _print_diagnostics(built.checked.diagnostics)
        raise typer.Exit(EXIT_BAD_PROGRAM)
    if json_output:
        from fogwind.cli_support import print_json

        print_json({"program": str(out) if out else None, "layers": built.layers, "swaps": built.swaps,
                    "commands": len(built.checked.steps), "text": built.text})
    elif out is None:
        typer.echo(built.text, nl=False)
    else:
        typer.echo(f"{out}: {built.layers} layers, {built.swaps} swaps, {len(built.checked.steps)} commands")


def wind(
    program: Optional[Path] = typer.Argument(None, help="The .wind program to run (not with --resume)."),
    backend: Optional[str] = typer.Option(None, "--backend", help="twin (default when present), record, or "
                                          "opcua://HOST:PORT (a controller serving the winder model, e.g. fogwind softplc)."),
    machine: Optional[Path] = typer.Option(None, "--machine", help=MACHINE_HELP + " Not with --resume: "
                                           "a resumed run goes on with the machine it started on."),
    single: bool = typer.Option(False, "--single", help="Single-command mode: confirm each command at the terminal."),
    run_to: Optional[str] = typer.Option(None, "--run-to", help="Run automatically to LINE (or FILE:LINE), then ask."),
    fault: list[str] = typer.Option([], "--fault", help="Inject a fault on the twin: KIND@TIME or KIND:TARGET@TIME (s)."),
    out: Optional[Path] = typer.Option(None, "--out", help="Run folder (default runs/NAME-UTC); twin only."),
    spec: Optional[Path] = typer.Option(None, "--spec", help="Coil spec (.toml) of the program, for the placement "
                                        "defects and cross-section (default: the program's '# coil spec:' line)."),
    resume: Optional[Path] = typer.Option(None, "--resume", help="Go on with a faulted or killed run from its last checkpoint, in its folder."),
    events: Optional[Path] = typer.Option(None, "--events", help="Append every program event as a JSON line to this file."),
    no_dry_run: bool = typer.Option(False, "--no-dry-run", help="Skip the dry run (the program was just checked)."),
    unattended: bool = typer.Option(False, "--unattended", help="Nobody at the terminal: pause commands only log."),
    json_output: bool = typer.Option(False, "--json", help="Print {program, backend, outcome, completed, total, errors, run, ..., splices, verdict}."),
    opcua_security: Optional[Path] = typer.Option(None, "--opcua-security", help=OPCUA_SECURITY_HELP),
    db: Optional[str] = typer.Option(None, "--db", help=DB_HELP),
):
    """Check a program (statically and by a dry run), then run it on the machine, writing a run folder
    (recorded in the coil database: ``fogwind coils``)."""
    from fogwind.coildb.recording import coil_recorder
    from fogwind.program.preflight import prepare_wind

    coils = coil_recorder(db)   # a bad --db is refused before anything moves
    with _reported(json_output):
        job = prepare_wind(program, backend=backend, machine=machine, run_to=run_to, fault=fault, out=out, spec=spec,
                           resume=resume, events=events, no_dry_run=no_dry_run, opcua_security=opcua_security)
    if job.finished is not None:   # --resume of a completed run: only its summary and report were missing
        coils.record_wind(job.finished["run"])
        _print_finished(job.finished, json_output)
        return
    interactive = not unattended and sys.stdin.isatty()
    if single and not interactive:
        raise InputError("wind --single: needs an operator at a terminal (stdin is not one)")
    result, payload = _run_at_terminal(job, single=single, interactive=interactive, json_output=json_output,
                                       events=events)
    try:
        if json_output:
            from fogwind.cli_support import print_json

            print_json(payload)
        else:
            _print_wind(job, result, payload)
    finally:   # recorded even when the output's reader went away; an unreachable database warns once
        coils.record_wind(job.folder)
    _print_diagnostics(result.diagnostics)
    code = {"completed": 0, "stopped": 0, "refused": EXIT_BAD_PROGRAM, "fault": EXIT_FAULT,
            "aborted": EXIT_ABORTED}[result.outcome]
    if code:
        raise typer.Exit(code)


def _run_at_terminal(job, *, single: bool, interactive: bool, json_output: bool, events: Optional[Path]):
    """Run a prepared wind with the terminal as its operator (and a progress bar); ``(result, payload)``.

    Ctrl-C pauses (an operator answers); with nobody there it, and a SIGTERM always, aborts:
    a running wind holds at the twin's next safe point (else the interpreter stops before the
    next command), the interpreter brings the machine to its safe state and the run folder
    gets its outcome, summary and report like any other run.
    """
    from fogwind.program.interpreter import RunControl
    from fogwind.program.preflight import event_log, is_machine
    from fogwind.program.run import Session, execute, outcome_payload
    from fogwind.program.terminal import TerminalOperator

    control = RunControl()
    point = job.point
    progress = None if single or json_output else _Progress(job.checked.steps, point.seq + 1 if point else 0)
    operator = TerminalOperator(hold=progress.held if progress else nullcontext) if interactive else None
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    with event_log(events) as log:
        sinks = [log] if log else []
        if progress:
            sinks.append(progress.on_event)
        sinks.append(_tell_unattended_pauses)
        session = Session(job.backend, "single" if single else "automatic", operator, control, job.run_to, job.faults,
                          job.folder, sinks, [progress.on_signals] if progress and is_machine(job.backend) else [],
                          spec=job.spec, machine_file=job.machine_file, security=job.security)
        signal.signal(signal.SIGINT, (lambda *_: control.request_pause()) if interactive
                      else (lambda *_: control.request_abort()))
        signal.signal(signal.SIGTERM, lambda *_: control.request_abort())
        try:
            with progress or nullcontext():
                result, machine = execute(job.checked, session, point)
        finally:
            for s, handler in previous.items():
                signal.signal(s, handler)
    return result, {**job.base, **outcome_payload(result, machine, job.folder, job.resumed_from)}


def _print_wind(job, result, payload: dict) -> None:
    """The text summary of a wind: outcome, each layer's tension, faults, breaks, the coil, the report,
    then its splices and verdict (PASS or FAIL, each failed limit and where)."""
    where = f"; run folder {job.folder}" if job.folder else ""
    typer.echo(f"{job.label}: {result.outcome}, {result.completed}/{result.total} commands, "
               f"machine time {payload['machine_time_s']:.1f} s{where}")
    rows = payload["tension_by_layer"] or []
    profiled = len({r["set_point_g"] for r in rows}) > 1   # a tension profile: say each layer's set point
    for r in rows:
        avg = "-" if r["avg_std_g"] is None else f"{r['avg_std_g']:.2f}"
        at = f" (set {r['set_point_g']:g} g)" if profiled and r["set_point_g"] is not None else ""
        typer.echo(f"  layer {r['layer']:>3} unit {r['unit']}: load cell {r['mean_g']:.2f} g{at}, std {r['std_g']:.2f} g "
                   f"raw / {avg} g over 50 ms [{r['min_g']:.2f}, {r['max_g']:.2f}]")
    for f in payload.get("faults") or []:
        typer.echo(f"  fault: {f['kind']} at t={f['t_s']:.1f} s"
                   + (f" during {f['command']}" if f["command"] else "")
                   + (f"; safe state reached at t={f['safe_s']:.1f} s" if f["safe_s"] is not None else ""))
    for b in payload["breaks"] or []:
        typer.echo(f"  break: {b['previous_outcome']} ({b['message'] or 'no message'}); "
                   f"went on from checkpoint {b['checkpoint']!r} at t={b['t_s']:.1f} s")
    coil = payload["coil"]
    if coil:
        from fogwind.program.wound_coil import describe

        typer.echo(f"  coil: {describe(coil)}"
                   + (f"; cross-section {Path(job.folder) / coil['cross_section']}" if coil["cross_section"] else ""))
    if payload["report"]:
        typer.echo(f"  report: {payload['report']}")
    if payload.get("verdict"):
        from fogwind.program.verdict import verdict_lines

        for line in verdict_lines(payload):
            typer.echo(line)


def _print_finished(payload: dict, json_output: bool) -> None:
    if json_output:
        from fogwind.cli_support import print_json

        print_json(payload)
    else:
        from fogwind.program.verdict import verdict_lines

        typer.echo(f"{payload['run']}: the run had completed; wrote its summary and report ({payload['report']})")
        for line in verdict_lines(payload):
            typer.echo(line)


def _tell_unattended_pauses(event: dict) -> None:
    """A ``pause`` command nobody is there to confirm is said on stderr, not skipped without a word."""
    if event.get("event") == "pause" and event.get("attended") is False:
        typer.echo(f"{event['where']}: pause {event['reason']!r}: nobody at the terminal; "
                   "logged, not waited for", err=True)


class _Progress:
    """A rich progress bar over the program's turns: layer, turn, ETA.

    Program events move it layer by layer; on the twin its signals move it turn by
    turn within a layer.
    """

    def __init__(self, steps, start_at: int = 0):
        from rich.console import Console
        from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

        console = Console(stderr=True)   # stdout carries the wind's results
        self.turns = {s.seq: (s.params["turns"], s.params["index"]) for s in steps[start_at:] if s.name == "layer"}
        self.total = sum(t for t, _ in self.turns.values()) or 1
        self.bar = Progress(TextColumn("{task.description}"), BarColumn(),
                            TextColumn("{task.completed:.0f}/{task.total:.0f} turns"), TimeRemainingColumn(),
                            console=console, transient=True,   # the summary lines replace it at the end
                            disable=not console.is_terminal)   # live on a terminal only, never in a pipe
        self.task = self.bar.add_task("winding", total=self.total)
        self.layer: int | None = None   # seq of the layer being wound
        self.done = 0.0                 # turns of finished layers
        self.in_layer = 0.0             # turns of the current layer so far
        self._theta: float | None = None

    def __enter__(self):
        self.bar.__enter__()
        return self

    def __exit__(self, *exc):
        return self.bar.__exit__(*exc)

    @contextmanager
    def held(self):
        """Stop the live display while the operator answers at the terminal."""
        self.bar.stop()
        try:
            yield
        finally:
            self.bar.start()

    def _show(self) -> None:
        turns, index = self.turns[self.layer] if self.layer is not None else (0, None)
        turn = min(int(self.in_layer) + 1, turns)
        desc = f"layer {index}, turn {turn}/{turns}" if index is not None else "winding"
        self.bar.update(self.task, completed=self.done + self.in_layer, description=desc)

    def on_event(self, event: dict) -> None:
        if self.layer is not None and event["event"] in ("command", "run_end"):
            if event["event"] == "run_end" and event["outcome"] != "completed":
                return
            self.done += self.turns[self.layer][0]
            self.layer, self.in_layer = None, 0.0
        if event["event"] == "command" and event["seq"] in self.turns:
            self.layer, self.in_layer, self._theta = event["seq"], 0.0, None
        self._show()

    def on_signals(self, block: dict) -> None:
        theta = block["theta_rad"]
        if self.layer is None or len(theta) == 0:
            self._theta = None
            return
        start = self._theta if self._theta is not None else float(theta[0])
        self.in_layer = min(self.in_layer + abs(float(theta[-1]) - start) / (2 * math.pi),
                            self.turns[self.layer][0])
        self._theta = float(theta[-1])
        self._show()


def register(app: typer.Typer) -> None:
    """Add the program commands to the root CLI."""
    app.command("commands")(commands)
    app.command("check")(check)
    app.command("program")(program)
    app.command("wind")(wind)

"""CLI of the command language: ``fogwind commands | check | program | wind``.

Exit codes: 0 done; 2 the program (or a file, a key) has errors, or the machine
refused a command; 4 a fault stopped the run; 130 the operator aborted.
"""

from __future__ import annotations

import json
import math
import signal
import sys
from contextlib import contextmanager, nullcontext
from datetime import datetime, timezone
from pathlib import Path
from typing import Optional

import typer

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


def _dry_run(checked, backend_name: str, machine_file: Optional[dict] = None):
    """Run the checked program on a fresh backend in dry-run mode; the refusals found."""
    from fogwind.program.run import dry_run

    # a controller dry-runs on the twin with the controller's machine configuration (_machine_file)
    return dry_run(checked, "twin" if _is_machine(backend_name) else backend_name, machine_file)


def _machine_of(backend: Optional[str], machine_file: Optional[dict] = None):
    """What the static check knows of the machine that will run the program: the shipped
    machine (or ``machine_file``'s) for the twin, nothing for the call recorder (it is no machine)."""
    from fogwind.program.checker import SHIPPED

    if not _is_machine(backend):
        return None
    if machine_file is None:
        return SHIPPED
    from fogwind.machine.envelope import machine_envelope
    from fogwind.machine.params import machine_params_of

    return machine_envelope(machine_params_of(machine_file))


def _is_machine(backend: Optional[str]) -> bool:
    """The twin or a controller (``opcua://HOST:PORT``, the shipped machine behind it): a run folder is written."""
    from fogwind.opcua.endpoint import is_opcua

    return backend == "twin" or is_opcua(backend)


def _machine_file(path: Optional[Path], backend: Optional[str], security: Optional[Path] = None) -> Optional[dict]:
    """The machine file the check and the dry run use: the ``--machine`` file's record (validated),
    or None (the shipped one); a controller's own (read from it, and agreeing with ``--machine``)."""
    from fogwind.machine.params import machine_file_record
    from fogwind.opcua.endpoint import is_opcua

    if is_opcua(backend):
        from fogwind.opcua.configuration import read_configuration

        return read_configuration(backend, machine_file_record(path) if path is not None else None, security)
    if path is None:
        return None
    if backend != "twin":
        raise InputError(f"--machine {path}: only the twin runs a machine file (--backend twin), or a controller "
                         "checks it against its own (--backend opcua://...)")
    return machine_file_record(path)


MACHINE_HELP = "Machine parameter TOML the twin runs (default: the shipped one; e.g. from `fogwind tension tune`)."


def _choose_backend(requested: Optional[str]) -> Optional[str]:
    from fogwind.program.backends import BACKENDS, twin_available

    if requested is None:
        return "twin" if twin_available() else None
    from fogwind.opcua.endpoint import is_opcua, parse_endpoint

    if is_opcua(requested):
        return str(parse_endpoint(requested))
    if requested not in BACKENDS:
        raise InputError(f"--backend {requested!r}: choose one of {', '.join(BACKENDS)} or opcua://HOST:PORT")
    return requested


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
):
    """Check a whole program before any motion: syntax, units, ranges, references, then a dry run.

    Every error is printed as ``file:line:col: message``; exit code 2 if there is any.
    """
    from fogwind.program.checker import check_program

    name = None if no_dry_run and backend is None else _choose_backend(backend)
    machine_file = _machine_file(machine, name or _choose_backend(None))
    checked = check_program(program, machine=_machine_of(name or _choose_backend(None), machine_file))
    payload = {"program": str(program), "ok": checked.ok, "steps": len(checked.steps), "dry_run": None,
               "errors": [d.to_json() for d in checked.diagnostics], "more_errors": checked.more_errors}
    _fail_if_errors(checked.diagnostics, json_output, payload, checked.more_errors_note())
    name = None if no_dry_run else name
    refusals = _dry_run(checked, name, machine_file) if name else []
    payload.update(dry_run=name or "skipped", ok=not refusals, errors=[d.to_json() for d in refusals])
    _fail_if_errors(refusals, json_output, payload)
    if json_output:
        from fogwind.cli_support import print_json

        print_json(payload)
        return
    dry = {None: "dry run skipped (--no-dry-run)" if no_dry_run else "dry run skipped (no machine twin in this build)",
           "record": "dry run on the call recorder",
           "twin": "dry run on the twin: no refusals"}.get(name, f"dry run on the twin ({name}'s machine): no refusals")
    typer.echo(f"{program}: ok, {len(checked.steps)} commands; {dry}")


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
    from fogwind.program.checker import check_text
    from fogwind.program.compile import (THESIS_SLOW_SPEED_DPS, WindingParameters, compile_plan,
                                         parameters_from_spec, spool_of, winding_speed)

    for option, value, command in (("--speed", speed, "speed"), ("--slow-speed", slow_speed, "slow_speed"),
                                   ("--tension", tension, "set_tension")):
        _option_in_range(option, value, command)
    if out is not None:
        from fogwind.outputs import file_target

        file_target(out, "--out")
    plan, coil_spec, title = _load_plan(spec, pattern)
    params = parameters_from_spec(coil_spec, plan, tension_g=tension)
    limit = _speed_limit(plan, params, coil_spec)
    v = winding_speed(speed, limit)
    params = parameters_from_spec(coil_spec, plan, speed_dps=v, tension_g=tension,
                                  slow_speed_dps=slow_speed if slow_speed is not None else min(THESIS_SLOW_SPEED_DPS, v),
                                  accel_dps2=min(WindingParameters().accel_dps2, limit.accel_dps2)
                                  if limit is not None and limit.accel_dps2 is not None else None)
    text = compile_plan(plan, params, title=title, source=str(spec),
                        spec_path=str(spec) if coil_spec is not None else "", spool=spool_of(plan, coil_spec),
                        speed_limit=limit)
    checked = check_text(text, str(out or "<compiled>"))
    if not checked.ok:  # a compiled program must check; anything else is refused, not written
        _print_diagnostics(checked.diagnostics)
        raise typer.Exit(EXIT_BAD_PROGRAM)
    if out is not None:
        from fogwind.outputs import write_text

        write_text(out, text, "--out")
    swaps = sum(1 for a, b in zip(plan.layers, plan.layers[1:]) if a.half != b.half)
    if json_output:
        from fogwind.cli_support import print_json

        print_json({"program": str(out) if out else None, "layers": len(plan.layers), "swaps": swaps,
                    "commands": len(checked.steps), "text": text})
    elif out is None:
        typer.echo(text, nl=False)
    else:
        typer.echo(f"{out}: {len(plan.layers)} layers, {swaps} swaps, {len(checked.steps)} commands")


def _option_in_range(option: str, value: Optional[float], command: str) -> None:
    """Refuse an option value the program command it becomes would refuse (one line naming the option)."""
    if value is None:
        return
    from fogwind.program.commands import REGISTRY

    param = REGISTRY[command].param("value")
    if not math.isfinite(value):
        raise InputError(f"{option} {value}: must be a finite number of {param.unit}")
    if value < param.minimum or value > param.maximum:
        raise InputError(f"{option} {value:g}: must lie in {param.minimum:g}..{param.maximum:g} {param.unit} "
                         f"(the range of the {command} command)")


def _speed_limit(plan, params, coil_spec=None):
    """The plan's wind-speed limit on the shipped machine and unit model (None without the
    machine package), at the outermost layer the wind lays (with the coil spec: the
    placement's rest layers included): :func:`~fogwind.program.compile.envelope_speed_limit`."""
    try:
        from fogwind.machine.envelope import machine_envelope
    except ImportError:
        return None
    from fogwind.program.compile import envelope_speed_limit
    from fogwind.program.wound_coil import placed_top

    return envelope_speed_limit(plan, params.tension_g, machine_envelope(),
                                placed_top(coil_spec, plan) if coil_spec is not None else None,
                                dict(params.layer_tensions_g))


def _load_plan(path: Path, pattern: Optional[str]):
    """(plan, coil spec or None, title) from a coil spec TOML or a plan JSON."""
    try:
        from fogwind.coil.plan import WindPlan, build_plan
        from fogwind.coil.spec import load_spec
    except ImportError:
        raise InputError("program: the coil planner (fogwind.coil) is not in this build") from None
    if path.suffix == ".json":
        try:
            data = json.loads(path.read_text())
        except FileNotFoundError:
            raise InputError(f"{path}: file not found") from None
        except json.JSONDecodeError as exc:
            raise InputError(f"{path}:{exc.lineno}:{exc.colno}: JSON syntax error: {exc.msg}") from None
        if pattern:
            raise InputError("program: --pattern needs a coil spec (.toml), not a plan")
        return WindPlan.from_json(data, str(path)), None, path.stem
    spec = load_spec(path)
    if pattern:
        spec = spec.with_pattern(pattern)
    return build_plan(spec), spec, getattr(spec, "name", path.stem)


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
    json_output: bool = typer.Option(False, "--json", help="Print {program, backend, outcome, completed, total, errors, run, ...}."),
    opcua_security: Optional[Path] = typer.Option(None, "--opcua-security", help="With --backend opcua://USER@HOST:PORT: "
                                                  "the security folder of fogwind opcua-setup (Basic256Sha256 "
                                                  "SignAndEncrypt; the password in FOGWIND_OPCUA_PASSWORD)."),
):
    """Check a program (statically and by a dry run), then run it on the machine, writing a run folder."""
    from fogwind.program.checker import check_program
    from fogwind.program.interpreter import RunControl, RunTo
    from fogwind.program.run import Session, execute, parse_faults, resume_point
    from fogwind.program.terminal import TerminalOperator

    name = _choose_backend(backend)
    if opcua_security is not None and (name is None or not name.startswith("opcua://")):
        raise InputError("--opcua-security: only with --backend opcua://USER@HOST:PORT")
    if name is None:
        raise InputError("wind: the machine twin is not in this build; use --backend record")
    if (program is None) == (resume is None):
        raise InputError("wind: give a PROGRAM, or --resume RUN (not both)")
    if resume is not None and out is not None:
        raise InputError("wind --resume: the run goes on in its own folder; --out is not used with it")
    if resume is not None and machine is not None:
        raise InputError(f"--machine {machine}: not with --resume (the run goes on with the machine file it "
                         "started on, kept in its run.json)")
    machine_file = _machine_file(machine, name, opcua_security)
    target = RunTo.parse(run_to) if run_to else None
    from fogwind.outputs import file_target, folder_target

    if events is not None:
        file_target(events, "--events")
    if resume is not None and _finish_if_only_reports_missing(resume, json_output):
        return
    point = resume_point(resume) if resume else None
    label = str(program) if program else point.program_path
    folder = None
    if _is_machine(name):   # checked before the check and the dry run, not after them
        folder = resume or out or Path("runs") / f"{Path(label).stem}-{datetime.now(timezone.utc):%Y%m%dT%H%M%SZ}"
        if resume is None:
            folder_target(folder, "--out", new=True)
    checked = point.checked() if point else check_program(program, machine=_machine_of(name, machine_file))
    base = {"program": label, "backend": name}
    _fail_if_errors(checked.diagnostics, json_output,
                    {**base, "outcome": "invalid", "errors": [d.to_json() for d in checked.diagnostics],
                     "more_errors": checked.more_errors}, checked.more_errors_note())
    if target is not None:
        problem = target.refusal(checked, point.seq if point else -1)
        if problem:
            raise InputError(f"--run-to {run_to}: {problem}")
    faults = parse_faults(fault) if fault else []
    spec_rec = None
    if point is None and _is_machine(name):
        from fogwind.program.wound_coil import spec_from_program, spec_record

        spec_path = spec or spec_from_program(checked.files[checked.path].lines, Path(label))
        spec_rec = spec_record(spec_path) if spec_path else None
    elif spec is not None:
        raise InputError("wind --spec: not with --resume (the run folder keeps its spec) or --backend record")
    if not no_dry_run and point is None:
        refusals = _dry_run(checked, name, machine_file)
        _fail_if_errors(refusals, json_output, {**base, "outcome": "invalid",
                                                "errors": [d.to_json() for d in refusals]})
    interactive = not unattended and sys.stdin.isatty()
    if single and not interactive:
        raise InputError("wind --single: needs an operator at a terminal (stdin is not one)")
    control = RunControl()
    progress = None if single or json_output else _Progress(checked.steps, point.seq + 1 if point else 0)
    log = open(events, "a", encoding="utf-8") if events else None
    sinks = []
    if log:
        sinks.append(lambda e: (log.write(json.dumps(e) + "\n"), log.flush()))
    if progress:
        sinks.append(progress.on_event)
    sinks.append(_tell_unattended_pauses)
    operator = TerminalOperator(hold=progress.held if progress else nullcontext) if interactive else None
    session = Session(name, "single" if single else "automatic", operator, control, target, faults, folder, sinks,
                      [progress.on_signals] if progress and _is_machine(name) else [], spec=spec_rec,
                      machine_file=machine_file, security=opcua_security)
    # Ctrl-C pauses (an operator answers); with nobody there it, and a SIGTERM always, aborts:
    # a running wind holds at the twin's next safe point (else the interpreter stops before the
    # next command), the interpreter brings the machine to its safe state and
    # the run folder gets its outcome, summary and report like any other run
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    signal.signal(signal.SIGINT, (lambda *_: control.request_pause()) if interactive
                  else (lambda *_: control.request_abort()))
    signal.signal(signal.SIGTERM, lambda *_: control.request_abort())
    try:
        with progress or nullcontext():
            result, machine = execute(checked, session, point)
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
        if log:
            log.close()
    from fogwind.program.run import outcome_payload

    payload = {**base, **outcome_payload(result, machine, folder, str(resume) if resume else None)}
    if json_output:
        from fogwind.cli_support import print_json

        print_json(payload)
    else:
        where = f"; run folder {folder}" if folder else ""
        typer.echo(f"{label}: {result.outcome}, {result.completed}/{result.total} commands, "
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
                       + (f"; cross-section {Path(folder) / coil['cross_section']}" if coil["cross_section"] else ""))
        if payload["report"]:
            typer.echo(f"  report: {payload['report']}")
    _print_diagnostics(result.diagnostics)
    code = {"completed": 0, "stopped": 0, "refused": EXIT_BAD_PROGRAM, "fault": EXIT_FAULT,
            "aborted": EXIT_ABORTED}[result.outcome]
    if code:
        raise typer.Exit(code)


def _finish_if_only_reports_missing(folder: Path, json_output: bool) -> bool:
    """A run that completed but was killed before its summary and report: write them, say so.

    Returns True when that was all ``--resume`` had to do (the run has nothing left to wind).
    """
    from fogwind.program.wind_report import REPORT_FILE, finish_run_folder
    from fogwind.runlog import RunReader, is_run_folder

    if not is_run_folder(folder):
        return False
    outcome = RunReader(folder).meta.get("outcome") or {}
    if outcome.get("status") != "completed":
        return False
    if (folder / "summary.json").is_file() and (folder / REPORT_FILE).is_file():
        return False   # complete: resume_point says there is nothing to resume
    summary, report_path = finish_run_folder(folder)
    if json_output:
        from fogwind.cli_support import print_json

        print_json({"run": str(folder), "outcome": "completed", "finished": True, "report": str(report_path),
                    "breaks": summary["breaks"], "faults": summary["faults"]})
    else:
        typer.echo(f"{folder}: the run had completed; wrote its summary and report ({report_path})")
    return True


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

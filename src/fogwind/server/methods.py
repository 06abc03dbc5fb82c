"""The API's methods: name (``area.verb``), the role each needs, its params, what it does.

Each method's params are a pydantic model (named params, no extra keys, strict types;
user-facing names carry their unit); ``docs/reference/api.md`` documents every one with
its result and examples. The handlers are thin: the work is the machine service's
(:mod:`fogwind.server.machine`), run off the event loop when it blocks.
"""

from __future__ import annotations

import asyncio
from typing import Any, Literal, Optional

from pydantic import BaseModel, ConfigDict, Field, field_validator

from fogwind.errors import FogwindError
from fogwind.server.auth import ROLES, allows
from fogwind.server.history import SIGNALS
from fogwind.server.jobs import program_name
from fogwind.server.machine_errors import MachineError
from fogwind.server.rpc import Method, RpcError
from fogwind.server.status import flatten, select, unflatten, unknown_fields
from fogwind.vocabulary import AXIS_NAMES, AxisName, TensionStateName, UnitName

Unit = UnitName
Axis = AxisName
TensionState = TensionStateName
Mode = Literal["automatic", "single"]
METHODS: dict[str, Method] = {}


class Params(BaseModel):
    """Base of every method's parameters: unknown keys, wrong types and non-finite numbers refused."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False)


class NoParams(Params):
    """A method without parameters."""


class JobRef(Params):
    """``job``: a job id."""

    job: str = Field(min_length=1, max_length=40)


def method(name: str, role: str | None, params: type[Params] = NoParams, *, motion: bool = False,
           websocket_only: bool = False):
    """Register an async handler ``(ctx, conn, params) -> result`` as API method ``name``."""
    def register(fn):
        METHODS[name] = Method(name, role, params, _mapped(fn), (fn.__doc__ or "").strip(), motion, websocket_only)
        return fn
    return register


def _mapped(fn):
    """Machine-service and user errors as JSON-RPC errors."""
    async def call(ctx, conn, p):
        try:
            return await fn(ctx, conn, p)
        except MachineError as exc:
            raise RpcError(exc.code, str(exc), exc.data) from None
        except FogwindError as exc:
            raise RpcError("refused", str(exc)) from None
    return call


async def _off_loop(fn, *args):
    """Run a blocking call in a worker thread (not the event loop, not the machine thread)."""
    return await asyncio.get_running_loop().run_in_executor(None, fn, *args)


# ================================================================ server, auth
@method("server.info", None)
async def server_info(ctx, conn, p):
    """The server's version and speed, the caller's role, and every method with the role it needs."""
    _, status = ctx.service.snapshot()
    return {"version": status.get("server", {}).get("version"), "speed": ctx.service.speed_name,
            "role": conn.role, "roles": list(ROLES),
            "methods": [{"name": m.name, "role": m.role, "doc": m.doc.splitlines()[0] if m.doc else ""}
                        for m in METHODS.values()]}


class LoginParams(Params):
    """``token``: the login token `fogwind serve` printed or an engineer issued."""

    token: str = Field(max_length=200)   # any string: a wrong one, short or long, is unauthorized (-32001)


@method("auth.login", None, LoginParams)
async def auth_login(ctx, conn, p):
    """Exchange a one-time login token (or check a session token): the session token and its role.
    On a websocket the connection has that role from then on."""
    got = ctx.tokens.login(p.token)
    if got is None:
        raise RpcError("unauthorized", "token: not a valid login or session token (it may have been used)",
                       {"field": "params.token"})
    session, role = got
    conn.role, conn.token = role, session
    return {"session": session, "role": role}


@method("auth.logout", "viewer")
async def auth_logout(ctx, conn, p):
    """Forget this connection's session token."""
    gone = ctx.tokens.logout(conn.token) if conn.token else False
    conn.role, conn.token = None, None
    return {"logged_out": gone}


class IssueParams(Params):
    """``role``: the role of the token to issue."""

    role: Literal["viewer", "operator", "engineer"]


@method("auth.issue", "operator", IssueParams)
async def auth_issue(ctx, conn, p):
    """A one-time login link for a role no higher than the caller's (to hand to a colleague)."""
    if not allows(conn.role, p.role):
        raise RpcError("forbidden", f"role: you ({conn.role}) cannot issue a token for {p.role}",
                       {"field": "params.role", "needs": p.role})
    token = ctx.tokens.issue_login(p.role)
    return {"token": token, "role": p.role, "url": ctx.login_url(token)}


# ================================================================ status, history
class QueryParams(Params):
    """``fields``: the status fields to return (dotted names; None: all)."""

    fields: Optional[list[str]] = Field(default=None, max_length=50)

    @field_validator("fields")
    @classmethod
    def _known(cls, v):
        bad = unknown_fields(v or [])
        if bad:
            raise ValueError(f"{bad[0]!r} names no status object")
        return v


@method("status.query", "viewer", QueryParams)
async def status_query(ctx, conn, p):
    """The whole status object (or the ``fields`` asked for)."""
    version, status = ctx.service.snapshot()
    return {"version": version, "status": unflatten(select(flatten(status), p.fields))}


class SubscribeParams(QueryParams):
    """A status subscription: ``fields``, ``rate_hz`` [Hz, <= 20], signal ``history`` with ``max_points``."""

    rate_hz: float = Field(default=10.0, gt=0, le=20)
    history: bool = False
    max_points: int = Field(default=50, ge=10, le=5000)


@method("status.subscribe", "viewer", SubscribeParams, websocket_only=True)
async def status_subscribe(ctx, conn, p):
    """Subscribe to status changes: ``status.update`` notifications with only the changed fields,
    at most ``rate_hz`` a second (and, with ``history``, the new history samples)."""
    return ctx.broadcaster.subscribe(conn, p.fields, p.rate_hz, p.history, p.max_points)


class UnsubscribeParams(Params):
    """``subscription``: the id :func:`subscribe` returned."""

    subscription: int


@method("status.unsubscribe", "viewer", UnsubscribeParams, websocket_only=True)
async def status_unsubscribe(ctx, conn, p):
    """End a subscription."""
    if conn.subscriptions.pop(p.subscription, None) is None:
        raise RpcError("not_found", f"subscription: no subscription {p.subscription}", {"field": "params.subscription"})
    return {"unsubscribed": p.subscription}


class HistoryParams(Params):
    """Signal history: ``signals`` (None: all), ``since_t_s`` [s of machine time], ``max_points``."""

    signals: Optional[list[Literal[SIGNALS]]] = None  # type: ignore[valid-type]
    since_t_s: Optional[float] = None
    max_points: int = Field(default=2000, ge=10, le=20000)


@method("history.query", "viewer", HistoryParams)
async def history_query(ctx, conn, p):
    """The history of the displayed signals (display rate, last 30 min of machine time)."""
    signals = tuple(dict.fromkeys(["t_s", *(p.signals or SIGNALS)]))
    out = ctx.service.history.query(p.since_t_s, signals, p.max_points)
    return {"rate_hz": ctx.service.history.rate_hz, **out}


# ================================================================ jobs
@method("job.list", "viewer")
async def job_list(ctx, conn, p):
    """Every job (uploaded programs and their runs), and the queue."""
    _, status = ctx.service.snapshot()
    return status.get("jobs", {"list": [], "queued": []})


@method("job.get", "viewer", JobRef)
async def job_get(ctx, conn, p):
    """One job with its program text, its layers (for the cross-section) and its result."""
    return ctx.service.job(p.job).to_json(with_text=True)


class UploadParams(Params):
    """A program upload: its ``name``, ``text`` (at most 1 MiB) and the coil spec it winds (``spec_name``)."""

    name: str = Field(min_length=1, max_length=80)
    text: str = Field(max_length=1 << 20)
    spec_name: Optional[str] = Field(default=None, min_length=1, max_length=80)
    spec_text: Optional[str] = Field(default=None, max_length=1 << 20)
    check: bool = True


@method("job.upload", "operator", UploadParams, motion=True)
async def job_upload(ctx, conn, p):
    """Upload a program (and the coil spec its ``# coil spec:`` line names) as a new job; checked unless ``check`` is false."""
    if (p.spec_text is None) != (p.spec_name is None):
        field = "params.spec_text" if p.spec_text is None else "params.spec_name"
        raise RpcError("invalid_params", f"{field}: give spec_name and spec_text together", {"field": field})
    for field, value, suffix in (("name", p.name, ".wind"), ("spec_name", p.spec_name, ".toml")):
        try:
            if value is not None:
                program_name(value, f"params.{field}", suffix)
        except FogwindError as exc:
            raise RpcError("invalid_params", str(exc), {"field": f"params.{field}"}) from None
    job = ctx.service.upload(p.name, p.text, p.spec_name, p.spec_text)
    if p.check:
        await _off_loop(ctx.service.check, job.id)
    return job.to_json()


@method("job.check", "operator", JobRef)
async def job_check(ctx, conn, p):
    """Check a job's program: statically, then a dry run on the twin; every problem as file:line:col."""
    return await _off_loop(ctx.service.check, p.job)


class StartParams(JobRef):
    """Start a job: ``mode`` (automatic or single) and an optional ``run_to`` line."""

    mode: Mode = "automatic"
    run_to: Optional[str] = Field(default=None, max_length=300)


@method("job.start", "operator", StartParams, motion=True)
async def job_start(ctx, conn, p):
    """Queue a job to run (checked first if it was not); it starts when the machine is free."""
    job = await _off_loop(lambda: ctx.service.start_job(p.job, p.mode, p.run_to, by=conn.role))
    return job.to_json()


@method("job.remove", "operator", JobRef)
async def job_remove(ctx, conn, p):
    """Remove a job that is not running (and take it off the queue)."""
    ctx.service.remove(p.job)
    return {"removed": p.job}


@method("job.pause", "operator", motion=True)
async def job_pause(ctx, conn, p):
    """Pause the running job now: a wind holds at the next safe point (within the layer), then it waits."""
    return ctx.service.pause().to_json()


@method("job.resume", "operator", motion=True)
async def job_resume(ctx, conn, p):
    """Go on with the paused job, in automatic mode."""
    return ctx.service.answer("continue", "job.resume").to_json()


@method("job.step", "operator", motion=True)
async def job_step(ctx, conn, p):
    """Paused: run the next command (or the rest of the held one), then wait again (single mode).
    Running: stop before the next command."""
    return ctx.service.step().to_json()


class RunToParams(Params):
    """Run on to ``line`` (1-based) of ``file`` (None: the program)."""

    line: int = Field(ge=1)
    file: Optional[str] = Field(default=None, max_length=300)


@method("job.run_to", "operator", RunToParams, motion=True)
async def job_run_to(ctx, conn, p):
    """Run automatically to the first command on ``line`` (of ``file``, default the program), then wait."""
    return ctx.service.run_to(p.line, p.file).to_json()


class ModeParams(Params):
    """``mode``: automatic or single."""

    mode: Mode


@method("job.set_mode", "operator", ModeParams, motion=True)
async def job_set_mode(ctx, conn, p):
    """Automatic or single mode, from the next command on."""
    return ctx.service.set_mode(p.mode).to_json()


@method("job.abort", "operator", motion=True)
async def job_abort(ctx, conn, p):
    """Abort the running job: a wind holds at the next safe point, the machine goes to its safe
    state, the run folder gets its outcome, summary and report."""
    return ctx.service.abort().to_json()


# ================================================================ runs
@method("runs.list", "viewer")
async def runs_list(ctx, conn, p):
    """The past runs (run folders under runs/), newest first, with their outcome and report."""
    from fogwind.server.runs import list_runs

    running = ctx.service.current.run if ctx.service.current else None
    rows = await _off_loop(list_runs, ctx.service.runs_dir, running)
    return {"runs": [{**r, "report_url": f"/runs/{r['id']}/report.html" if r["report"] else None} for r in rows]}


class RunRef(Params):
    """``run``: a run folder's name."""

    run: str = Field(min_length=1, max_length=200)


class CoilsParams(Params):
    """``figure``: the per-coil figure charted; ``limit``: the newest this many winds."""

    figure: Literal["mean_g", "std_g_max", "avg_std_g_max", "min_g", "defects", "turns", "wound_m",
                    "machine_time_s"] = "avg_std_g_max"
    limit: int = Field(default=50, ge=1, le=1000)


@method("coils.spc", "viewer", CoilsParams)
async def coils_spc(ctx, conn, p):
    """The coil database's newest winds and each machine's individuals / moving-range chart of a figure."""
    from fogwind.coildb.spc import console_view

    recorder = ctx.service.coil_recorder
    if recorder is None or recorder.target.url is None:
        raise RpcError("not_found", "coils.spc: this server records no coil database (fogwind serve --db off)")
    try:
        return await _off_loop(console_view, recorder.target, p.figure, p.limit)
    except FogwindError as exc:   # the database unreachable or newer than the server: said, not raised
        raise RpcError("not_found", f"coils.spc: {exc}") from None


@method("runs.get", "viewer", RunRef)
async def runs_get(ctx, conn, p):
    """One run: its listing, its summary (summary.json) and the links to its report and cross-section."""
    import json

    from fogwind.server.runs import describe, run_folder

    try:
        folder = run_folder(ctx.service.runs_dir, p.run)
    except FogwindError as exc:
        raise RpcError("not_found", str(exc), {"field": "params.run"}) from None
    row = describe(folder, ctx.service.current.run if ctx.service.current else None)
    summary_file = folder / "summary.json"
    summary = json.loads(summary_file.read_text()) if summary_file.is_file() else None
    return {**row, "summary": summary,
            "report_url": f"/runs/{p.run}/report.html" if row["report"] else None,
            "cross_section_url": f"/runs/{p.run}/cross_section.png" if (folder / "cross_section.png").is_file() else None}


@method("runs.resume", "operator", RunRef, motion=True)
async def runs_resume(ctx, conn, p):
    """Go on with a killed (or faulted, aborted) run from its last checkpoint, in its folder (queued)."""
    job = await _off_loop(lambda: ctx.service.resume_run(p.run, by=conn.role))
    return job.to_json()


# ================================================================ machine
async def _manual(ctx, conn, line: str) -> dict:
    fut = ctx.service.manual(line, conn.role)
    return await asyncio.wrap_future(fut)


class HomeParams(Params):
    """``axes``: all, or one axis."""

    axes: Literal[("all", *AXIS_NAMES)] = "all"  # type: ignore[valid-type]


@method("machine.home", "operator", HomeParams, motion=True)
async def machine_home(ctx, conn, p):
    """Home the axes (all, or one)."""
    return await _manual(ctx, conn, "home" if p.axes == "all" else f"home axes={p.axes}")


class JogParams(Params):
    """Jog one ``axis`` by ``distance_mm`` (x, y, z) or ``angle_deg`` (a, b)."""

    axis: Axis
    distance_mm: Optional[float] = Field(default=None, ge=-500, le=500)
    angle_deg: Optional[float] = Field(default=None, ge=-360, le=360)


@method("machine.jog", "operator", JogParams, motion=True)
async def machine_jog(ctx, conn, p):
    """Move one axis by ``distance_mm`` (x, y, z) or ``angle_deg`` (a, b) from where it is."""
    linear = p.axis in ("x", "y", "z")
    given, missing = ("distance_mm", "angle_deg") if linear else ("angle_deg", "distance_mm")
    value = getattr(p, given)
    if value is None or getattr(p, missing) is not None:
        raise RpcError("invalid_params", f"params.{given}: axis {p.axis} jogs by {given}"
                       + (f", not {missing}" if getattr(p, missing) is not None else ""), {"field": f"params.{given}"})
    _, status = ctx.service.snapshot()
    here = status["axes"][p.axis]["position"]
    target = here + value
    return await _manual(ctx, conn, f"move {p.axis}={target!r} {'mm' if linear else 'deg'}")


class PositionParams(Params):
    """Carry ``unit`` to ``pose``: payout or ride."""

    unit: Unit
    pose: Literal["payout", "ride"]


@method("machine.position", "operator", PositionParams, motion=True)
async def machine_position(ctx, conn, p):
    """Carry a supply unit to its payout pose or its ride clamp."""
    return await _manual(ctx, conn, f"position unit={p.unit} pose={p.pose}")


class SetTensionParams(Params):
    """Set ``unit``'s tension set point ``tension_g`` [g]."""

    unit: Unit
    tension_g: float


@method("machine.set_tension", "operator", SetTensionParams, motion=True)
async def machine_set_tension(ctx, conn, p):
    """A supply unit's tension set point [g] (the program command ``set_tension``)."""
    return await _manual(ctx, conn, f"set_tension unit={p.unit} value={p.tension_g!r} g")


class TensionStateParams(Params):
    """Set ``unit``'s tension-control ``state``."""

    unit: Unit
    state: TensionState


@method("machine.tension_state", "operator", TensionStateParams, motion=True)
async def machine_tension_state(ctx, conn, p):
    """A supply unit's tension-control state (transitions out of order are refused)."""
    return await _manual(ctx, conn, f"tension unit={p.unit} state={p.state}")


class CommandParams(Params):
    """``line``: one program command line, run as a manual command."""

    line: str = Field(min_length=1, max_length=500)

    @field_validator("line")
    @classmethod
    def _one_line(cls, v):
        if "\n" in v or "\r" in v:
            raise ValueError("one line: no line breaks")
        return v


@method("machine.command", "operator", CommandParams, motion=True)
async def machine_command(ctx, conn, p):
    """One line of the command language (``fogwind commands`` lists them), as a one-line program.
    ``gains`` and ``fault`` need the engineer role."""
    return await _manual(ctx, conn, p.line)


@method("machine.clear_faults", "operator", motion=True)
async def machine_clear_faults(ctx, conn, p):
    """Clear the machine's faults (and the emergency stop) once it is at rest; the axes must be homed again."""
    return await asyncio.wrap_future(ctx.service.clear_faults())


@method("machine.estop", "operator", motion=True)
async def machine_estop(ctx, conn, p):
    """Emergency stop, accepted in every state: the shaft stops at once, both units OFF with their
    brakes on, the axes disabled; a running job ends with the fault."""
    return ctx.service.estop()


class GainsParams(Params):
    """``unit``'s loop-2 gains: ``kp`` (dimensionless), ``ki`` [1/s], ``kd`` [s] (None keeps)."""

    unit: Unit
    kp: float = Field(ge=0, le=10000)
    ki: Optional[float] = Field(default=None, ge=0, le=100000)
    kd: Optional[float] = Field(default=None, ge=0, le=1000)


@method("machine.set_gains", "engineer", GainsParams, motion=True)
async def machine_set_gains(ctx, conn, p):
    """A supply unit's tension-loop PID gains (the program command ``gains``)."""
    line = f"gains unit={p.unit} kp={p.kp!r}" + "".join(f" {k}={v!r}" for k, v in (("ki", p.ki), ("kd", p.kd))
                                                          if v is not None)
    return await _manual(ctx, conn, line)


class FeedforwardParams(Params):
    """Switch ``unit``'s feedforward ``on`` or off."""

    unit: Unit
    on: bool


@method("machine.set_feedforward", "engineer", FeedforwardParams, motion=True)
async def machine_set_feedforward(ctx, conn, p):
    """Switch a supply unit's feedforward on or off."""
    return await asyncio.wrap_future(ctx.service.engineer("set_feedforward", unit=p.unit, on=p.on))


class UnitParams(Params):
    """``unit``: A or B."""

    unit: Unit


@method("machine.calibrate_ride", "engineer", UnitParams, motion=True)
async def machine_calibrate_ride(ctx, conn, p):
    """The open-loop ride calibration of a clamped unit in RIDE_PREP (thesis 3.5): its fit."""
    return await asyncio.wrap_future(ctx.service.engineer("calibrate_ride", unit=p.unit))


def method_table() -> dict[str, Any]:
    """name -> {role, params (JSON schema), doc}, for the docs' reference and ``server.info``."""
    return {m.name: {"role": m.role, "params": m.params.model_json_schema(), "doc": m.doc} for m in METHODS.values()}

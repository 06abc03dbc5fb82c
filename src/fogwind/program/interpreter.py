"""Run checked steps on a backend: automatic and single mode, pause, resume, abort, run-to-line.

The interpreter only executes what the checker produced (a program is checked
whole before anything moves). Each step calls its backend method with SI
parameters. Around that it keeps the run's control flow:

- automatic mode runs the steps one after another; a pause request (the operator's
  Ctrl-C, :meth:`RunControl.request_pause`) stops at the next safe point (a machine
  that can hold a running wind holds it there and calls :meth:`Interpreter.hold_point`;
  otherwise before the next step) and asks the operator what to do;
- single mode asks the operator before every step;
- run-to-line runs automatically up to the first step written on that line, then
  hands over to the operator (or stops, when nobody is at the terminal);
- abort brings the machine to its safe state (``Backend.safe_stop``).

A machine refusal or fault becomes a :class:`Diagnostic` at the command that caused
it (``file:line:col: command: refused: reason``). Every step, mode change, pause,
refusal and fault is an event passed to ``events`` (a callable taking a dict), in
the order it happened; the run folder and the golden tests are built from them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Literal, Protocol

from fogwind.errors import FogwindError
from fogwind.machine.backend import CommandAborted, MachineFault
from fogwind.program.checker import STDLIB_PREFIX, CheckedProgram, Step
from fogwind.program.nodes import Diagnostic

Mode = Literal["automatic", "single"]
Outcome = Literal["completed", "aborted", "refused", "fault", "stopped"]
EventSink = Callable[[dict], None]


@dataclass
class RunTo:
    """Stop target: the first step written on ``line`` of ``file`` (None: the main program)."""

    line: int
    file: str | None = None

    @classmethod
    def parse(cls, text: str) -> "RunTo":
        """``"42"`` or ``"path/prog.wind:42"``."""
        file, _, line = text.rpartition(":")
        if not line.isdigit() or int(line) < 1:
            raise FogwindError(f"--run-to {text!r}: expected LINE or FILE:LINE with LINE >= 1")
        return cls(int(line), file or None)

    def _matches(self, file: str, main: str) -> bool:
        if self.file is None:
            return file == main
        return file == self.file or file.endswith("/" + self.file)

    def refusal(self, program: CheckedProgram, after_seq: int = -1) -> str | None:
        """Why this target cannot stop the run, or None: it must name a line of one of the
        program's files that has a command still to run (after step ``after_seq``).

        A target on a comment, a blank line or past the end of the file would never be
        reached, and the run would wind on to the end: on a machine that is a full wind
        the operator did not ask for.
        """
        files = [f for f in program.files if self._matches(f, program.path)]
        if not files:
            return (f"no file {self.file!r} in this program (its files: {', '.join(program.files)})")
        file = files[0]
        lines = program.files[file].lines
        where = f"{file}:{self.line}"
        if self.line > len(lines):
            return f"line {self.line} is past the end of {file} ({len(lines)} lines)"
        ahead = sorted({p.line for s in program.steps[after_seq + 1:] for p in (s.pos,) + s.stack if p.file == file})
        if self.line in ahead:
            return None
        text = lines[self.line - 1].strip()
        what = ("is a comment" if text.startswith("#") else "is blank" if not text
                else "has no command left to run" if after_seq >= 0 else "has no command")
        before = [n for n in ahead if n < self.line][-1:]
        after = [n for n in ahead if n > self.line][:1]
        near = before + after
        hint = (f"; the nearest command lines are {' and '.join(str(n) for n in near)}" if len(near) == 2
                else f"; the nearest command line is {near[0]}" if near else "; no command is left to run")
        return f"{where} {what}{hint}"

    def reached(self, step: Step, main: str) -> bool:
        """The run has reached the target line at ``step`` (in ``main`` or a file it calls)."""
        places = (step.pos,) + step.stack
        if self.file is None:
            return any(p.file == main and p.line == self.line for p in places)
        return any(p.line == self.line and (p.file == self.file or p.file.endswith("/" + self.file))
                   for p in places)


class Operator(Protocol):
    """Who confirms steps at the terminal.

    ``ask`` returns one of ``"step"`` (run this command, then ask again),
    ``"continue"`` (run on automatically), ``"abort"``, or ``"run_to:LINE"``. It may raise
    :class:`~fogwind.machine.backend.MachineFault` when the machine faulted while it
    waited for the answer (an emergency stop): the run ends with that fault at the step.
    """

    def ask(self, step: Step, reason: str, default: str) -> str:
        """What to do at ``step`` (``reason``: why it asks): ``step``, ``continue``, ``abort`` or
        ``run_to:LINE``; ``default`` if unsure."""

    def tell(self, text: str) -> None:
        """Show the operator ``text`` (a program ``message``)."""


@dataclass
class RunControl:
    """Requests from outside the step loop (signal handlers, other threads, tests)."""

    pause_requested: bool = False
    abort_requested: bool = False
    mode_requested: Mode | None = None   # taken at the next step (then None)

    def request_pause(self) -> None:
        """Hold the run at the next safe point (between commands, or within a wind)."""
        self.pause_requested = True

    def request_abort(self) -> None:
        """Abort the run at the next safe point; the machine goes to its safe state."""
        self.abort_requested = True

    def request_mode(self, mode: Mode) -> None:
        """Automatic or single mode from the next step on."""
        self.mode_requested = mode

    def hold_wanted(self) -> bool:
        """True while a pause or an abort waits: a machine holds a running command at its next safe point."""
        return self.pause_requested or self.abort_requested


@dataclass
class RunResult:
    """How a run ended: outcome, steps completed, the diagnostics, the last checkpoint."""

    outcome: Outcome
    completed: int
    total: int
    diagnostics: list[Diagnostic] = field(default_factory=list)
    last_checkpoint: int | None = None
    stopped_at: int | None = None

    def to_json(self) -> dict:
        return {"outcome": self.outcome, "completed": self.completed, "total": self.total,
                "errors": [d.to_json() for d in self.diagnostics],
                "last_checkpoint": self.last_checkpoint, "stopped_at": self.stopped_at}


def refusal_diagnostic(step: Step, exc: Exception, kind: str = "refused") -> Diagnostic:
    """``file:line:col: command: refused: reason``.

    A step of a standard sublist is reported at the operator's own line that called
    it (the library is not theirs to edit), naming the library line; a step of the
    operator's own block is reported where it is written, naming the call site.
    """
    if step.pos.file.startswith(STDLIB_PREFIX):
        sites = [p for p in step.stack if not p.file.startswith(STDLIB_PREFIX)]
        if sites:
            return Diagnostic(sites[-1], f"{step.name}: {kind}: {exc} (at {step.pos})")
    via = f" (via {', '.join(str(p) for p in step.stack)})" if step.stack else ""
    return Diagnostic(step.pos, f"{step.name}: {kind}: {exc}{via}")


class Interpreter:
    """Execute the steps of a checked program on ``backend``.

    Parameters
    ----------
    program
        A program that passed :func:`fogwind.program.checker.check_program`.
    backend
        Anything with the methods of :class:`fogwind.machine.backend.Backend`.
    mode
        ``"automatic"`` or ``"single"``.
    operator
        Who answers in single mode, at pauses and at ``pause`` commands; None means
        an unattended run (single mode and run-to-line then stop instead of asking).
    events
        Called with each event dict, in order.
    run_to
        Run automatically up to this line, then ask the operator (or stop).
    control
        Requests from outside the step loop (pause, abort, a change of mode); default a
        fresh :class:`RunControl`.
    continue_on_refusal
        Dry run: record a refusal and go on with the next step (the machine moved
        nothing, so its state is still consistent); ``fault`` commands are skipped
        (a fault is a test of the machine's safe state, not an interlock to find).
    start_at
        Index of the first step to run (resume after a checkpoint).
    """

    def __init__(self, program: CheckedProgram, backend: Any, *, mode: Mode = "automatic",
                 operator: Operator | None = None, events: EventSink | None = None,
                 run_to: RunTo | None = None, control: RunControl | None = None,
                 continue_on_refusal: bool = False, start_at: int = 0):
        if not program.ok:
            raise FogwindError("interpreter: the program has errors; run `fogwind check` first")
        self.program = program
        self.backend = backend
        self.mode: Mode = mode
        self.operator = operator
        self.events = events or (lambda e: None)
        self.run_to = run_to
        self.control = control or RunControl()
        self.continue_on_refusal = continue_on_refusal
        self.start_at = start_at
        self._step: Step | None = None   # the step the backend is running

    # events --------------------------------------------------------------------
    def _now(self) -> float:
        try:
            return float(self.backend.now())
        except (AttributeError, TypeError):
            return 0.0

    def _emit(self, event: str, **data: Any) -> None:
        self.events({"event": event, "t": round(self._now(), 6), **data})

    def _set_mode(self, mode: Mode, seq: int) -> None:
        if mode != self.mode:
            self.mode = mode
            self._emit("mode", seq=seq, mode=mode)

    # operator ------------------------------------------------------------------
    def _consult(self, step: Step, reason: str, default: str) -> str:
        """Ask the operator; returns "run" or "abort" and updates mode / run-to."""
        answer = self.operator.ask(step, reason, default) if self.operator else "abort"
        while answer.startswith("run_to:"):
            try:
                target = RunTo.parse(answer.split(":", 1)[1])
                problem = target.refusal(self.program, step.seq - 1)
            except FogwindError as exc:
                problem = str(exc)
            if problem is None:
                break
            self.operator.tell(f"cannot run to {answer.split(':', 1)[1]}: {problem}")
            answer = self.operator.ask(step, reason, default)
        if answer.startswith("run_to:"):
            self.run_to = target
            self._emit("run_to", seq=step.seq, line=self.run_to.line, file=self.run_to.file)
            self._set_mode("automatic", step.seq)
            return "run"
        if answer == "continue":
            self._set_mode("automatic", step.seq)
            return "run"
        if answer == "step":
            self._set_mode("single", step.seq)
            return "run"
        return "abort"

    def hold_point(self, done: dict) -> bool:
        """The machine held the running step at a safe point on a pause or abort request
        (``done``: what it did and has left, :data:`~fogwind.machine.backend.HoldHandler`):
        True to go on with the rest of the step, False to abort. A pause asks the operator,
        as between steps (nobody there: the run aborts)."""
        step = self._step
        if self.control.abort_requested or step is None:
            return False
        self.control.pause_requested = False
        self._emit("pause", seq=step.seq, where=str(step.pos), reason="operator", within=step.name,
                   **{k: v for k, v in done.items() if k != "action"})
        if self._consult(step, "paused", "continue") != "run":
            return False
        self._emit("resume", seq=step.seq, mode=self.mode)
        return True

    def _gate(self, step: Step) -> str:
        """Before a step: "run", "abort" or "stop" (unattended stop point reached)."""
        if self.control.abort_requested:
            return "abort"
        if self.control.mode_requested is not None:
            mode, self.control.mode_requested = self.control.mode_requested, None
            self._set_mode(mode, step.seq)
        if self.run_to is not None and self.run_to.reached(step, self.program.path):
            target, self.run_to = self.run_to, None
            self._emit("pause", seq=step.seq, where=str(step.pos), reason=f"reached line {target.line}")
            if self.operator is None:
                return "stop"
            self._set_mode("single", step.seq)
            return self._consult(step, f"reached line {target.line}", "step")
        if self.control.pause_requested:
            self.control.pause_requested = False
            self._emit("pause", seq=step.seq, where=str(step.pos), reason="operator")
            verdict = self._consult(step, "paused", "continue")
            if verdict == "run":
                self._emit("resume", seq=step.seq, mode=self.mode)
            return verdict
        if self.mode == "single":
            if self.operator is None:
                return "stop"
            return self._consult(step, "single", "step")
        return "run"

    # steps ---------------------------------------------------------------------
    def _program_command(self, step: Step) -> str:
        """``pause`` and ``message``: "run" or "abort"."""
        if step.name == "message":
            self._emit("message", seq=step.seq, text=step.params["text"])
            if self.operator:
                self.operator.tell(step.params["text"])
            return "run"
        message = step.params.get("message") or "operator check"
        self._emit("pause", seq=step.seq, where=str(step.pos), reason=message, attended=self.operator is not None)
        if self.operator is None:
            return "run"
        verdict = self._consult(step, f"pause: {message}", "continue" if self.mode == "automatic" else "step")
        if verdict == "run":
            self._emit("resume", seq=step.seq, mode=self.mode)
        return verdict

    def run(self) -> RunResult:
        """Execute the steps from ``start_at``; never raises for refusals or faults."""
        steps = self.program.steps
        result = RunResult("completed", self.start_at, len(steps))
        self._emit("run_start", program=self.program.path, mode=self.mode, steps=len(steps),
                   start_at=self.start_at)
        for step in steps[self.start_at:]:
            try:
                verdict = self._gate(step)
            except MachineFault as exc:   # the machine faulted while the operator was asked (an emergency stop)
                diag = refusal_diagnostic(step, exc, "fault")
                result.diagnostics.append(diag)
                self._emit("fault", seq=step.seq, where=str(step.pos), message=str(diag))
                result.outcome, result.stopped_at = "fault", step.seq
                break
            if verdict in ("abort", "stop"):
                result.outcome = "aborted" if verdict == "abort" else "stopped"
                result.stopped_at = step.seq
                break
            self._emit("command", seq=step.seq, command=step.name, where=str(step.pos),
                       via=[str(p) for p in step.stack], params=step.params)
            if self.continue_on_refusal and step.name == "fault":
                self._emit("skipped", seq=step.seq, reason="dry run: faults are not injected")
                result.completed = step.seq + 1
                continue
            if step.spec.backend_method is None:
                if self._program_command(step) == "abort":
                    result.outcome, result.stopped_at = "aborted", step.seq
                    break
                result.completed = step.seq + 1
                continue
            try:
                self._step = step
                getattr(self.backend, step.spec.backend_method)(**step.params)
            except CommandAborted:
                result.outcome, result.stopped_at = "aborted", step.seq
                break
            except MachineFault as exc:
                diag = refusal_diagnostic(step, exc, "fault")
                result.diagnostics.append(diag)
                self._emit("fault", seq=step.seq, where=str(step.pos), message=str(diag))
                result.outcome, result.stopped_at = "fault", step.seq
                break
            except FogwindError as exc:
                diag = refusal_diagnostic(step, exc)
                result.diagnostics.append(diag)
                self._emit("refused", seq=step.seq, where=str(step.pos), message=str(diag))
                if self.continue_on_refusal:
                    continue
                result.outcome, result.stopped_at = "refused", step.seq
                break
            result.completed = step.seq + 1
            if step.name == "checkpoint":
                result.last_checkpoint = step.seq
                self._emit("checkpoint", seq=step.seq, label=step.params["label"])
        else:
            if result.diagnostics:
                result.outcome = "refused"
        if result.outcome == "aborted":
            try:
                self.backend.safe_stop("operator abort")
            except MachineFault as exc:   # a fault (an emergency stop) during the stop: the machine is safe
                step = self.program.steps[result.stopped_at]
                diag = refusal_diagnostic(step, exc, "fault")
                result.diagnostics.append(diag)
                self._emit("fault", seq=step.seq, where=str(step.pos), message=str(diag))
            self._emit("abort", seq=result.stopped_at)
        self._emit("run_end", outcome=result.outcome, completed=result.completed)
        return result

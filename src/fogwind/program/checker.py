"""Static check of a program and its expansion into the flat list of steps to execute.

Everything that can be known without a machine is checked here, for the whole
program, before anything moves: syntax (from the parser), command names, parameter
names, values, units and ranges, sublist references and their arguments, the call
nesting limit and recursion. Every problem is a :class:`Diagnostic`
(``file:line:col: message``); all of them are reported, not only the first.

Sublists: ``call NAME`` runs a named block (``sub NAME(...) ... end``) of the file
that makes the call, or else of the standard library (``lib/*.wind``);
``call "path.wind"`` runs another file's top level, its ``$names`` bound to the
call's keyword arguments. Arguments are substituted as written, so a bad value
passed to a block is reported at the call, where it was written.
"""

from __future__ import annotations

import difflib
import functools
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from fogwind import limits, units
from fogwind.program.commands import REGISTRY, CommandSpec, lookup
from fogwind.program.nodes import Arg, Call, Command, Diagnostic, Pos, ProgramFile, Statement, SubDef, Value
from fogwind.program.parser import parse_file, parse_text

MAX_CALL_DEPTH = int(limits.limit("program_call_depth"))
MAX_STEPS = int(limits.limit("program_steps"))
STDLIB_PREFIX = "fogwind:lib/"


@dataclass(frozen=True)
class Step:
    """One command ready to execute: its spec, its parameters in SI, where it was written.

    ``stack`` holds the positions of the calls it was reached through, outermost first.
    """

    seq: int
    spec: CommandSpec
    params: dict[str, Any]
    pos: Pos
    text: str
    stack: tuple[Pos, ...] = ()

    @property
    def name(self) -> str:
        """The command's name."""
        return self.spec.name

    def to_json(self) -> dict:
        return {"seq": self.seq, "command": self.spec.name, "where": str(self.pos),
                "params": self.params, "via": [str(p) for p in self.stack]}


@dataclass
class CheckedProgram:
    """The outcome of the static check: the steps, and every problem found."""

    path: str
    steps: list[Step] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    files: dict[str, ProgramFile] = field(default_factory=dict)
    more_errors: int = 0  # problems found past the limit program_errors_shown (counted, not listed)

    @property
    def ok(self) -> bool:
        """No diagnostic: the program may run."""
        return not self.diagnostics

    def more_errors_note(self) -> str | None:
        """``"... and N more errors (...)"`` when the list was cut at the limit, else None."""
        if not self.more_errors:
            return None
        shown = int(limits.limit("program_errors_shown"))
        return (f"{self.path}: ... and {self.more_errors} more errors not shown "
                f"(limit program_errors_shown = {shown}; fix these first)")

    def lines(self) -> dict[str, list[str]]:
        """File name -> its source lines (for messages that quote a line)."""
        return {name: f.lines for name, f in self.files.items()}


@functools.cache
def standard_library() -> dict[str, SubDef]:
    """The named blocks shipped in ``fogwind/program/lib/*.wind``, by name."""
    subs: dict[str, SubDef] = {}
    for entry in sorted(resources.files("fogwind.program").joinpath("lib").iterdir(), key=lambda e: e.name):
        if entry.name.endswith(".wind"):
            parsed = parse_text(entry.read_text(), STDLIB_PREFIX + entry.name)
            if parsed.errors:  # a shipped library that does not parse is a packaging bug
                raise RuntimeError("; ".join(str(e) for e in parsed.errors))
            subs.update(parsed.subs)
    return subs


def _units_written_apart(args: tuple[Arg, ...], spec: CommandSpec) -> list[Arg]:
    """``args`` with a number followed by a bare word that is no unit fogwind knows, for a
    parameter that needs a unit (``speed 90 DPS``, ``set_tension A 8 kg``), read as one
    quantity: its unit is then reported as unknown (with a suggestion) instead of as a
    missing unit and a stray word. A word that is a valid value of the next parameter
    (``layer 1 A ...``) is left alone."""
    out: list[Arg] = []
    positional = 0
    i = 0
    while i < len(args):
        arg = args[i]
        param = spec.param(arg.key) if arg.key is not None else (
            spec.params[positional] if positional < len(spec.params) else None)
        if arg.key is None:
            positional += 1
        nxt = args[i + 1] if i + 1 < len(args) else None
        if (param is not None and param.kind == "quantity" and arg.value.kind == "number" and nxt is not None
                and nxt.key is None and nxt.value.kind == "word" and nxt.value.pos.line == arg.value.pos.line
                and units.dimension_of(nxt.value.text) is None and not _fits_next(spec, positional, nxt)):
            v = arg.value
            out.append(Arg(arg.key, Value("quantity", f"{v.text} {nxt.value.text}", v.pos, v.number,
                                          nxt.value.text), arg.pos))
            i += 2
            continue
        out.append(arg)
        i += 1
    return out


def _fits_next(spec: CommandSpec, positional: int, arg: Arg) -> bool:
    """True when ``arg`` (a word) is an accepted value of the next positional parameter."""
    if positional >= len(spec.params):
        return False
    p = spec.params[positional]
    return p.kind == "text" or (p.kind == "choice" and arg.value.text in (p.choices or {}))


class _Checker:
    def __init__(self, main: str):
        self.main = main
        self.result = CheckedProgram(main)
        self._seen: set[int] = set()
        self._static_done: set[int] = set()
        self.cap = int(limits.limit("program_errors_shown"))

    # diagnostics ---------------------------------------------------------------
    def error(self, pos: Pos, message: str, key: tuple | None = None) -> None:
        """Report a problem once (``key`` defaults to position and message)."""
        key = hash(key or (pos, message))  # the hash only: a file of bad lines keeps no copy of each
        if key not in self._seen:
            self._seen.add(key)
            if len(self.result.diagnostics) < self.cap:
                self.result.diagnostics.append(Diagnostic(pos, message))
            else:
                self.result.more_errors += 1

    def sorted_diagnostics(self) -> list[Diagnostic]:
        return sorted(self.result.diagnostics,
                      key=lambda d: (d.pos.file != self.main, d.pos.file, d.pos.line, d.pos.col))

    # files ---------------------------------------------------------------------
    def load(self, path: Path, display: str, text: str | None = None) -> ProgramFile:
        """Parse a file once (or ``text`` standing for it), reporting its syntax errors."""
        if display not in self.result.files:
            parsed = parse_text(text, display) if text is not None else parse_file(path, display)
            self.result.files[display] = parsed
            for d in parsed.errors:
                self.error(d.pos, d.message)
            self.result.more_errors += parsed.more_errors
            for sub in parsed.subs.values():
                self.check_sub_statically(sub, parsed)
        return self.result.files[display]

    # statements ----------------------------------------------------------------
    def check_sub_statically(self, sub: SubDef, owner: ProgramFile) -> None:
        """Check a block's body once, without arguments: names, constants and $references."""
        if id(sub) in self._static_done:
            return
        self._static_done.add(id(sub))
        names = [p.name for p in sub.params]
        for i, p in enumerate(sub.params):
            if p.name in names[:i]:
                self.error(p.pos, f"block {sub.name!r}: parameter {p.name!r} is listed twice")
            if p.default is not None and p.default.kind == "ref":
                self.error(p.default.pos, f"block {sub.name!r}: a default value cannot be a $reference")
        for st in sub.body:
            for arg in st.args:
                if arg.value.kind == "ref" and arg.value.text not in names:
                    self.error(arg.value.pos, f"unknown argument ${arg.value.text}: block {sub.name!r} has "
                               + (f"parameters {', '.join(names)}" if names else "no parameters"))
            if isinstance(st, Command):
                self.read_command(st, env=None)
            else:
                self.resolve_call(st, owner)

    def read_command(self, cmd: Command, env: dict[str, Value] | None) -> dict[str, Any] | None:
        """Parameters of ``cmd`` in SI, or None if it has an error (reported).

        ``env`` binds ``$names`` to the values a call passed; None means "not
        bound" (the static pass over a block body), in which case ``$names`` are
        not read and the cross-parameter check is skipped.
        """
        spec = lookup(cmd.name)
        if spec is None:
            near = difflib.get_close_matches(cmd.name, list(REGISTRY) + ["call", "sub"], n=1)
            hint = f" (did you mean {near[0]!r}?)" if near else "; `fogwind commands` lists them"
            self.error(cmd.pos, f"unknown command {cmd.name!r}{hint}")
            return None
        ok = True
        unbound = False
        values: dict[str, Any] = {}
        positional = 0
        for arg in _units_written_apart(cmd.args, spec):
            if arg.key is None:
                if positional >= len(spec.params):
                    self.error(arg.pos, f"{spec.name}: too many values; usage: {spec.usage()}")
                    ok = False
                    continue
                param = spec.params[positional]
                positional += 1
            else:
                param = spec.param(arg.key)
                if param is None:
                    known = ", ".join(p.name for p in spec.params) or "none"
                    self.error(arg.pos, f"{spec.name}: unknown parameter {arg.key!r}; its parameters: {known}")
                    ok = False
                    continue
            if param.name in values:
                self.error(arg.pos, f"{spec.name}: {param.name} is given twice")
                ok = False
                continue
            value, ref = arg.value, None
            if value.kind == "ref":
                ref = value.text
                if env is None or ref not in env:
                    values[param.name] = None
                    unbound = True
                    continue
                value = env[ref]
            si, problem = param.read(value)
            if problem and ref is None:
                self.error(value.pos, f"{spec.name}: {param.name} {problem}")
                ok = False
            elif problem:
                # one report per bad argument, however often the block uses it
                self.error(value.pos, f"argument {ref} {problem} (used as {spec.name} {param.name} at {cmd.pos})",
                           key=(value.pos, "argument"))
                ok = False
            values[param.name] = si
        for param in spec.params:
            if param.required and param.name not in values:
                self.error(cmd.pos, f"{spec.name}: missing {param.name}=<{param.describe()}>; usage: {spec.usage()}")
                ok = False
            values.setdefault(param.name, None)
        if ok and not unbound and spec.check is not None:
            problem = spec.check(values)
            if problem:
                self.error(cmd.pos, f"{spec.name}: {problem}")
                ok = False
        return values if ok and not unbound else None

    def resolve_call(self, call: Call, owner: ProgramFile) -> tuple[str, SubDef | ProgramFile] | None:
        """The block or file a call names, or None (reported)."""
        if call.is_file:
            base = Path(owner.path).parent if not owner.path.startswith(STDLIB_PREFIX) else Path(".")
            path = base / call.target
            display = str(path)
            if not path.is_file():
                self.error(call.pos, f"call: program file {call.target!r} not found (looked for {display})")
                return None
            return display, self.load(path, display)
        if call.target in owner.subs:
            return call.target, owner.subs[call.target]
        lib = standard_library()
        if call.target in lib:
            return call.target, lib[call.target]
        names = sorted(set(owner.subs) | set(lib))
        near = difflib.get_close_matches(call.target, names, n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else (f"; known blocks: {', '.join(names)}" if names else "")
        self.error(call.pos, f"call: no block named {call.target!r}{hint}")
        return None

    def bind_arguments(self, call: Call, name: str, callee: SubDef | ProgramFile,
                       env: dict[str, Value] | None) -> dict[str, Value] | None:
        """The callee's ``$name -> value`` bindings for this call, or None (reported)."""
        ok = True
        bound: dict[str, Value] = {}
        if isinstance(callee, SubDef):
            params = [p.name for p in callee.params]
            defaults = {p.name: p.default for p in callee.params if p.default is not None}
        else:
            params = sorted({a.value.text for st in callee.body for a in st.args if a.value.kind == "ref"})
            defaults = {}
        positional = 0
        for arg in call.args:
            key = arg.key
            if key is None:
                if not isinstance(callee, SubDef) or positional >= len(params):
                    what = f"block {name!r}" if isinstance(callee, SubDef) else f"file {name!r} (pass key=value)"
                    self.error(arg.pos, f"call: too many values for {what}")
                    ok = False
                    continue
                key = params[positional]
                positional += 1
            if key not in params:
                listed = ", ".join(params) if params else "none"
                self.error(arg.pos, f"call: {name!r} has no parameter {key!r}; its parameters: {listed}")
                ok = False
                continue
            if key in bound:
                self.error(arg.pos, f"call: argument {key!r} is given twice")
                ok = False
                continue
            value = arg.value
            if value.kind == "ref":
                if env is None or value.text not in env:
                    if env is not None:
                        self.error(value.pos, f"call: ${value.text} is not defined here")
                    ok = False
                    continue
                value = env[value.text]
            bound[key] = value
        for key in params:
            if key not in bound:
                if key in defaults:
                    bound[key] = defaults[key]
                else:
                    self.error(call.pos, f"call: {name!r} needs argument {key}=<value>")
                    ok = False
        return bound if ok else None

    def expand(self, body: list[Statement] | tuple[Statement, ...], owner: ProgramFile,
               env: dict[str, Value] | None, stack: tuple[tuple[str, Pos], ...]) -> None:
        """Append the steps of ``body`` (with ``env`` bound) to the result."""
        for st in body:
            if len(self.result.steps) > MAX_STEPS:
                self.error(st.pos, f"program expands to more than {MAX_STEPS} commands, above the limit "
                                   "program_steps; split it or lower the repetition")
                return
            if isinstance(st, Command):
                for arg in st.args:
                    if arg.value.kind == "ref" and (env is None or arg.value.text not in env) and not stack:
                        self.error(arg.value.pos, f"${arg.value.text} is not defined here "
                                                  "(a $name is an argument of a block or of a called file)")
                values = self.read_command(st, env)
                if values is not None:
                    self.result.steps.append(Step(len(self.result.steps), lookup(st.name), values, st.pos,
                                                  st.text, tuple(p for _, p in stack)))
                continue
            resolved = self.resolve_call(st, owner)
            if resolved is None:
                continue
            name, callee = resolved
            chain = [n for n, _ in stack]
            if name in chain:
                loop = " -> ".join(chain[chain.index(name):] + [name])
                self.error(st.pos, f"call: recursive call {loop}; a block may not call itself")
                continue
            if len(stack) >= MAX_CALL_DEPTH:
                self.error(st.pos, f"call: sublists nested deeper than {MAX_CALL_DEPTH}, the limit program_call_depth "
                                   f"({' -> '.join(chain + [name])})")
                continue
            bound = self.bind_arguments(st, name, callee, env)
            if bound is None:
                continue
            if isinstance(callee, SubDef):
                home = owner if callee is owner.subs.get(name) else ProgramFile(callee.pos.file)
                self.expand(callee.body, home, bound, stack + ((name, st.pos),))
            else:
                self.expand(callee.body, callee, bound, stack + ((name, st.pos),))


SHIPPED = "shipped"  # check against the shipped machine (fogwind.machine), when this build has it


def shipped_machine():
    """The shipped machine's envelope, or None in a build without ``fogwind.machine``."""
    try:
        from fogwind.machine.envelope import machine_envelope
    except ImportError:
        return None
    return _shipped_envelope(machine_envelope)


@functools.cache
def _shipped_envelope(factory):
    return factory()


def _finish(checker: _Checker, main: ProgramFile, machine: Any) -> CheckedProgram:
    checker.expand(main.body, main, None, ())
    if not checker.result.diagnostics:
        envelope = shipped_machine() if machine == SHIPPED else machine
        if envelope is not None:
            from fogwind.program.machine_check import machine_diagnostics

            for d in machine_diagnostics(checker.result.steps, envelope):
                checker.error(d.pos, d.message)
    result = checker.result
    result.diagnostics = checker.sorted_diagnostics()
    if result.diagnostics:
        result.steps = []
    return result


def check_program(path: str | Path, machine: Any = SHIPPED) -> CheckedProgram:
    """Parse and check a program file and everything it calls; expand it into steps.

    ``machine``: the :class:`~fogwind.machine.envelope.MachineEnvelope` the program's
    layers, speeds and accelerations are checked against (default: the shipped
    machine; None: no machine check).
    """
    checker = _Checker(str(path))
    return _finish(checker, checker.load(Path(path), str(path)), machine)


def check_text(text: str, file: str = "<program>", machine: Any = SHIPPED) -> CheckedProgram:
    """Check program text (tests, generated programs); calls to files resolve from the cwd."""
    checker = _Checker(file)
    return _finish(checker, checker.load(Path(file), file, text), machine)

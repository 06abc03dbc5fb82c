"""The syntax tree of a command list, every node with its ``file:line:col``.

A parsed ``.wind`` file is a :class:`ProgramFile`: its top-level statements
(commands and calls, in order) and its named blocks (``sub NAME(...) ... end``).
Nothing here knows what a command means; that is :mod:`fogwind.program.commands`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Union

from fogwind.errors import FogwindError


@dataclass(frozen=True, order=True, slots=True)
class Pos:
    """A place in a program file; ``line`` and ``col`` count from 1."""

    file: str
    line: int
    col: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.col}"


@dataclass(frozen=True, slots=True)
class Diagnostic:
    """One problem found in a program: where, and what is wrong (one line)."""

    pos: Pos
    message: str

    def __str__(self) -> str:
        return f"{self.pos}: {self.message}"

    def to_json(self) -> dict:
        return {"file": self.pos.file, "line": self.pos.line, "col": self.pos.col, "message": self.message}


class ProgramError(FogwindError):
    """A program was refused; carries every diagnostic, one ``file:line:col: message`` per line."""

    def __init__(self, diagnostics: list[Diagnostic]):
        self.diagnostics = list(diagnostics)
        super().__init__("\n".join(str(d) for d in self.diagnostics))


ValueKind = Literal["quantity", "number", "word", "string", "ref"]


@dataclass(frozen=True, slots=True)
class Value:
    """A literal as written.

    ``quantity``: ``number`` with ``unit`` (``6 g``); ``number``: a bare number;
    ``word``: a name such as ``A`` or ``ACTIVE`` (in ``text``); ``string``: the
    unquoted text; ``ref``: a sublist argument ``$name`` (name in ``text``, no ``$``).
    """

    kind: ValueKind
    text: str
    pos: Pos
    number: float | None = None
    unit: str | None = None

    def show(self) -> str:
        """The value as an operator would write it."""
        if self.kind == "quantity":
            return f"{_fmt(self.number)} {self.unit}"
        if self.kind == "number":
            return _fmt(self.number)
        if self.kind == "string":
            return '"' + self.text.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if self.kind == "ref":
            return "$" + self.text
        return self.text


def _fmt(x: float | None) -> str:
    if x is None:
        return "?"
    if float(x).is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(float(x))


@dataclass(frozen=True, slots=True)
class Arg:
    """One argument: ``key=value`` (``key`` set) or a positional ``value`` (``key`` None)."""

    key: str | None
    value: Value
    pos: Pos


@dataclass(frozen=True, slots=True)
class Command:
    """An execution or parameter command as written: ``NAME arg...``."""

    name: str
    args: tuple[Arg, ...]
    pos: Pos
    text: str = ""


@dataclass(frozen=True, slots=True)
class Call:
    """``call TARGET arg...``: a named block (``is_file`` False) or another file."""

    target: str
    is_file: bool
    args: tuple[Arg, ...]
    pos: Pos
    text: str = ""


Statement = Union[Command, Call]


@dataclass(frozen=True, slots=True)
class Param:
    """A block parameter, with its default value if it has one."""

    name: str
    default: Value | None
    pos: Pos


@dataclass(frozen=True, slots=True)
class SubDef:
    """``sub NAME(params) ... end``: a named, reusable block of statements."""

    name: str
    params: tuple[Param, ...]
    body: tuple[Statement, ...]
    pos: Pos
    doc: str = ""


@dataclass
class ProgramFile:
    """One parsed file: top-level statements, named blocks, and the syntax errors found."""

    path: str
    body: list[Statement] = field(default_factory=list)
    subs: dict[str, SubDef] = field(default_factory=dict)
    errors: list[Diagnostic] = field(default_factory=list)
    lines: list[str] = field(default_factory=list)
    more_errors: int = 0  # syntax errors past the limit program_errors_shown (counted, not kept)

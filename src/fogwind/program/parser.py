"""Parse ``.wind`` text into :mod:`fogwind.program.nodes`, every node with ``file:line:col``.

Parsing only reads the text: it does not know commands, units or ranges (the
checker does). A syntax error does not stop the parse: the offending line is
reported, blanked, and the rest of the file is parsed again, so one pass reports
every syntax error of a file.
"""

from __future__ import annotations

import functools
import re
from importlib import resources
from pathlib import Path

from lark import Lark, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from fogwind import units
from fogwind.program.nodes import Arg, Call, Command, Diagnostic, Param, Pos, ProgramFile, SubDef, Value

MAX_SYNTAX_ERRORS = 50

_TERMINAL_NAMES = {
    "NAME": "a name",
    "QUANTITY": "a number with a unit",
    "NUMBER": "a number",
    "STRING": "a quoted string",
    "REF": "a $argument",
    "_NL": "end of line",
    "EQUAL": "'='",
    "LPAR": "'('",
    "RPAR": "')'",
    "COMMA": "','",
    "END": "'end'",
    "SUB": "'sub'",
    "CALL": "'call'",
    "$END": "end of file",
    "VALUE": "a value",
}
_VALUE_TERMINALS = {"NAME", "QUANTITY", "NUMBER", "STRING", "REF"}


@functools.cache
def _lark() -> Lark:
    symbols = sorted({s for table in units.QUANTITY_UNITS.values() for s in table}, key=len, reverse=True)
    alternatives = "|".join(re.escape(s).replace("/", r"\/") for s in symbols)
    text = resources.files("fogwind.program").joinpath("grammar.lark").read_text()
    return Lark(text.replace("__UNITS__", alternatives), parser="lalr", propagate_positions=True,
                maybe_placeholders=True)


_QUANTITY = re.compile(r"([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)[ \t]*(.+)")


class _ToNodes(Transformer):
    """Lark tree -> nodes. ``file`` names the source in every position."""

    def __init__(self, file: str, lines: list[str]):
        super().__init__()
        self.file = file
        self.lines = lines

    def _pos(self, tok_or_meta) -> Pos:
        return Pos(self.file, tok_or_meta.line, tok_or_meta.column)

    def _text(self, line: int) -> str:
        return self.lines[line - 1].strip() if 0 < line <= len(self.lines) else ""

    # values ---------------------------------------------------------------
    def quantity(self, children):
        (tok,) = children
        m = _QUANTITY.fullmatch(str(tok))
        return Value("quantity", str(tok), self._pos(tok), float(m.group(1)), m.group(2))

    def number(self, children):
        (tok,) = children
        return Value("number", str(tok), self._pos(tok), float(tok))

    def word(self, children):
        (tok,) = children
        return Value("word", str(tok), self._pos(tok))

    def string(self, children):
        (tok,) = children
        raw = str(tok)[1:-1]
        return Value("string", re.sub(r"\\(.)", r"\1", raw), self._pos(tok))

    def ref(self, children):
        (tok,) = children
        return Value("ref", str(tok)[1:], self._pos(tok))

    # arguments and statements -------------------------------------------------
    def keyword_arg(self, children):
        key, value = children
        return Arg(str(key), value, self._pos(key))

    def positional_arg(self, children):
        (value,) = children
        return Arg(None, value, value.pos)

    def target(self, children):
        (tok,) = children
        return tok

    @v_args(meta=True)
    def command(self, meta, children):
        name, *args = children
        return Command(str(name), tuple(args), self._pos(name), self._text(name.line))

    @v_args(meta=True)
    def call(self, meta, children):
        target, *args = children
        is_file = target.type == "STRING"
        name = str(target)[1:-1] if is_file else str(target)
        return Call(name, is_file, tuple(args), self._pos(meta), self._text(meta.line))

    def param(self, children):
        name, default = children
        return Param(str(name), default, self._pos(name))

    @v_args(meta=True)
    def sub_def(self, meta, children):
        name, *rest = children
        params = tuple(c for c in rest if isinstance(c, Param))
        body = tuple(c for c in rest if isinstance(c, (Command, Call)))
        return SubDef(str(name), params, body, self._pos(meta), _doc_above(self.lines, meta.line))

    def start(self, children):
        return list(children)


def _doc_above(lines: list[str], line: int) -> str:
    """The comment block directly above ``line`` (1-based), without the '#'."""
    doc: list[str] = []
    i = line - 2
    while i >= 0 and lines[i].strip().startswith("#"):
        doc.insert(0, lines[i].strip().lstrip("#").strip())
        i -= 1
    return " ".join(d for d in doc if d)


def _describe(exc: UnexpectedInput) -> str:
    if isinstance(exc, UnexpectedCharacters):
        return f"syntax error: unexpected character {exc.char!r}"
    if isinstance(exc, UnexpectedToken):
        tok = exc.token
        got = "end of line" if tok.type == "_NL" else ("end of file" if tok.type == "$END" else repr(str(tok)))
        names = {t for t in exc.expected if not t.startswith("__")}
        if _VALUE_TERMINALS <= names:
            names = (names - _VALUE_TERMINALS) | {"VALUE"}
        expected = sorted(_TERMINAL_NAMES.get(t, t) for t in names)
        hint = f"; expected {', '.join(expected)}" if expected and len(expected) <= 6 else ""
        return f"syntax error: unexpected {got}{hint}"
    return "syntax error: unexpected end of file"


def _unclosed_sub(lines: list[str]) -> int | None:
    """Line (1-based) of the last ``sub`` header whose block has no ``end``."""
    open_line = None
    for i, text in enumerate(lines, start=1):
        word = text.split("#", 1)[0].strip().split("(", 1)[0].split()
        if word and word[0] == "sub":
            open_line = i
        elif word and word[0] == "end":
            open_line = None
    return open_line


def parse_text(text: str, file: str = "<program>") -> ProgramFile:
    """Parse program text; syntax errors are collected in ``ProgramFile.errors``, never raised."""
    lines = text.splitlines()
    program = ProgramFile(path=file, lines=lines)
    work = list(lines)
    while True:
        try:
            tree = _lark().parse("\n".join(work) + "\n")
            break
        except UnexpectedInput as exc:
            at_eof = isinstance(exc, UnexpectedEOF) or (
                isinstance(exc, UnexpectedToken) and exc.token.type == "$END")
            if at_eof:
                sub_line = _unclosed_sub(work)
                if sub_line is not None and sub_line <= len(lines):
                    col = len(work[sub_line - 1]) - len(work[sub_line - 1].lstrip()) + 1
                    diag = Diagnostic(Pos(file, sub_line, col), "block has no 'end'")
                    if diag not in program.errors and len(program.errors) < MAX_SYNTAX_ERRORS:
                        program.errors.append(diag)
                        work = work + ["end"]  # close it and parse on for further errors
                        continue
                else:
                    program.errors.append(Diagnostic(Pos(file, max(len(lines), 1), 1), _describe(exc)))
                return program
            line = min(max(exc.line, 1), len(work))
            if line > len(lines) or not work[line - 1].strip():
                return program
            if work[line - 1] not in ("end", "sub _broken_%d()" % line):
                program.errors.append(Diagnostic(Pos(file, line, max(exc.column, 1)), _describe(exc)))
            if len(program.errors) >= MAX_SYNTAX_ERRORS:
                return program
            first = work[line - 1].split("#", 1)[0].split("(", 1)[0].split()[:1]
            # blank the line; but a blanked 'end' or 'sub' header would unbalance the blocks,
            # so those are replaced by a bare one first (and blanked if that fails too)
            if first == ["end"] and work[line - 1] != "end":
                work[line - 1] = "end"
            elif first == ["sub"] and work[line - 1] != "sub _broken_%d()" % line:
                work[line - 1] = "sub _broken_%d()" % line
            else:
                work[line - 1] = ""
    statements = _ToNodes(file, lines).transform(tree)
    for st in statements:
        if isinstance(st, SubDef):
            if st.name.startswith("_broken_"):
                continue
            if st.name in program.subs:
                first = program.subs[st.name].pos
                program.errors.append(Diagnostic(st.pos, f"block {st.name!r} is already defined at {first}"))
            else:
                program.subs[st.name] = st
        else:
            program.body.append(st)
    program.errors.sort(key=lambda d: (d.pos.line, d.pos.col))
    return program


def parse_file(path: str | Path, display: str | None = None) -> ProgramFile:
    """Parse a file; a missing or unreadable file is a single diagnostic at line 1."""
    path = Path(path)
    name = display or str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return ProgramFile(path=name, errors=[Diagnostic(Pos(name, 1, 1), "file not found")])
    except (IsADirectoryError, UnicodeDecodeError, PermissionError) as exc:
        return ProgramFile(path=name, errors=[Diagnostic(Pos(name, 1, 1), f"cannot read program: {exc.__class__.__name__}")])
    return parse_text(text, name)



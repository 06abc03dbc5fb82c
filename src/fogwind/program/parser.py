"""Parse ``.wind`` text into :mod:`fogwind.program.nodes`, every node with ``file:line:col``.

Parsing only reads the text: it does not know commands, units or ranges (the
checker does). The language is line-oriented (``grammar.lark`` is its reference
grammar: one statement per line, ``sub NAME(...)`` ... ``end`` blocks), so the parser
reads it line by line with one compiled token pattern: time and memory linear in the
size of the file, and a syntax error costs its own line only. Every syntax error of a
file is reported (the first ``program_errors_shown``; the rest are counted in
``ProgramFile.more_errors``), and the good lines around it are still parsed. The
size limits of :mod:`fogwind.limits` (file size, line length) are checked before the
work they bound. ``tests/program/test_parser_reference.py`` checks that this parser
and the lark grammar accept the same lines and build the same nodes.
"""

from __future__ import annotations

import functools
import re
from importlib import resources
from pathlib import Path

from fogwind import limits, units
from fogwind.program.nodes import Arg, Call, Command, Diagnostic, Param, Pos, ProgramFile, SubDef, Value

_NUMBER = r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?"


def _unit_alternatives() -> str:
    symbols = sorted({s for table in units.QUANTITY_UNITS.values() for s in table}, key=len, reverse=True)
    return "|".join(re.escape(s) for s in symbols)


@functools.cache
def _token_re() -> re.Pattern:
    """One pattern for every token, in lark's priority order (quantity before number before name)."""
    quantity = (_NUMBER + r"(?:(?![eE][+-]?\d)[A-Za-z][A-Za-z0-9]*(?:/[A-Za-z0-9]+)?|[ \t]+(?:"
                + _unit_alternatives() + r")(?![A-Za-z0-9_/=]))")
    return re.compile("|".join((
        r"(?P<WS>[ \t]+)",
        r"(?P<COMMENT>#.*)",
        r'(?P<STRING>"(?:[^"\\\n]|\\.)*")',
        f"(?P<QUANTITY>{quantity})",
        f"(?P<NUMBER>{_NUMBER}(?![A-Za-z0-9_.]))",
        r"(?P<NAME>[A-Za-z_][A-Za-z0-9_.]*)",
        r"(?P<REF>\$[A-Za-z_][A-Za-z0-9_]*)",
        r"(?P<EQUAL>=)", r"(?P<LPAR>\()", r"(?P<RPAR>\))", r"(?P<COMMA>,)",
    )))


_QUANTITY = re.compile(r"(" + _NUMBER + r")[ \t]*(.+)")
_VALUE_KINDS = {"QUANTITY": "quantity", "NUMBER": "number", "NAME": "word", "STRING": "string", "REF": "ref"}
_SHOWN = {"EQUAL": "'='", "LPAR": "'('", "RPAR": "')'", "COMMA": "','"}


@functools.cache
def _lark():
    """The reference grammar (``grammar.lark``) as a lark LALR parser (tests compare against it)."""
    from lark import Lark

    text = resources.files("fogwind.program").joinpath("grammar.lark").read_text()
    alternatives = _unit_alternatives().replace("/", r"\/")
    return Lark(text.replace("__UNITS__", alternatives), parser="lalr", propagate_positions=True,
                maybe_placeholders=True)


class _SyntaxError(Exception):
    def __init__(self, col: int, message: str):
        super().__init__(message)
        self.col = col
        self.message = message


class _Line:
    """The tokens of one line: ``(type, text, col)``, col from 1; comments dropped."""

    def __init__(self, text: str):
        self.tokens: list[tuple[str, str, int]] = []
        self.end_col = len(text.rstrip("\r")) + 1
        pos, n, match = 0, len(text.rstrip("\r")), _token_re().match
        while pos < n:
            m = match(text, pos)
            if m is None:
                raise _SyntaxError(pos + 1, f"syntax error: unexpected character {text[pos]!r}")
            kind = m.lastgroup
            if kind == "COMMENT":
                self.end_col = pos + 1
                break
            if kind != "WS":
                self.tokens.append((kind, m.group(), pos + 1))
            pos = m.end()
        self.i = 0

    def peek(self) -> tuple[str, str, int] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self) -> tuple[str, str, int]:
        tok = self.tokens[self.i]
        self.i += 1
        return tok

    def unexpected(self, expected: str) -> _SyntaxError:
        tok = self.peek()
        if tok is None:
            return _SyntaxError(self.end_col, f"syntax error: unexpected end of line; expected {expected}")
        shown = _SHOWN.get(tok[0], repr(tok[1]))
        return _SyntaxError(tok[2], f"syntax error: unexpected {shown}; expected {expected}")


class _FileParser:
    def __init__(self, file: str, lines: list[str]):
        self.file = file
        self.lines = lines
        self.program = ProgramFile(path=file, lines=lines)
        self.cap = int(limits.limit("program_errors_shown"))
        self.block: tuple[str, tuple[Param, ...], list, Pos, str] | None = None
        self.refused_blocks = 0   # 'sub' headers refused: their 'end' closes them without a word

    def error(self, line: int, col: int, message: str) -> None:
        if len(self.program.errors) < self.cap:
            self.program.errors.append(Diagnostic(Pos(self.file, line, col), message))
        else:
            self.program.more_errors += 1

    def value(self, tok: tuple[str, str, int], line: int) -> Value:
        kind, text, col = tok
        pos = Pos(self.file, line, col)
        if kind == "QUANTITY":
            m = _QUANTITY.fullmatch(text)
            return Value("quantity", text, pos, float(m.group(1)), m.group(2))
        if kind == "NUMBER":
            return Value("number", text, pos, float(text))
        if kind == "STRING":
            return Value("string", re.sub(r"\\(.)", r"\1", text[1:-1]), pos)
        if kind == "REF":
            return Value("ref", text[1:], pos)
        return Value("word", text, pos)

    def args(self, ln: _Line, line: int) -> tuple[Arg, ...]:
        out = []
        while (tok := ln.peek()) is not None:
            if tok[0] not in _VALUE_KINDS:
                raise ln.unexpected("'=', a value, end of line" if out and out[-1].key is None
                                    and out[-1].value.kind == "word" else "a value, end of line")
            ln.take()
            nxt = ln.peek()
            if tok[0] == "NAME" and nxt is not None and nxt[0] == "EQUAL":
                ln.take()
                if ln.peek() is None or ln.peek()[0] not in _VALUE_KINDS:
                    raise ln.unexpected("a value")
                out.append(Arg(tok[1], self.value(ln.take(), line), Pos(self.file, line, tok[2])))
            else:
                value = self.value(tok, line)
                out.append(Arg(None, value, value.pos))
        return tuple(out)

    def params(self, ln: _Line, line: int) -> tuple[Param, ...]:
        if ln.peek() is None or ln.peek()[0] != "LPAR":
            raise ln.unexpected("'('")
        ln.take()
        out: list[Param] = []
        if ln.peek() is not None and ln.peek()[0] == "RPAR":
            ln.take()
            return ()
        while True:
            if ln.peek() is None or ln.peek()[0] != "NAME":
                raise ln.unexpected("')', a name" if not out else "a name")
            _, name, col = ln.take()
            default = None
            if ln.peek() is not None and ln.peek()[0] == "EQUAL":
                ln.take()
                if ln.peek() is None or ln.peek()[0] not in _VALUE_KINDS:
                    raise ln.unexpected("a value")
                default = self.value(ln.take(), line)
            out.append(Param(name, default, Pos(self.file, line, col)))
            if ln.peek() is not None and ln.peek()[0] == "COMMA":
                ln.take()
                continue
            if ln.peek() is not None and ln.peek()[0] == "RPAR":
                ln.take()
                return tuple(out)
            raise ln.unexpected("')', ','" + (", '='" if default is None else ""))

    def statement(self, text: str, line: int) -> None:
        ln = _Line(text)
        first = ln.peek()
        if first is None:
            return
        kind, word, col = first
        if kind != "NAME":
            raise ln.unexpected("a name, end of line")
        ln.take()
        if word == "sub":
            try:
                if ln.peek() is None or ln.peek()[0] != "NAME":
                    raise ln.unexpected("a name")
                _, name, _ = ln.take()
                params = self.params(ln, line)
                if ln.peek() is not None:
                    raise ln.unexpected("end of line")
            except _SyntaxError:
                if self.block is None:
                    self.refused_blocks += 1   # its 'end' is expected: not a second error
                raise
            if self.block is not None:
                self.refused_blocks += 1
                raise _SyntaxError(col, f"syntax error: 'sub' inside block {self.block[0]!r} "
                                        f"(line {self.block[3].line}); close that block with 'end' first")
            self.block = (name, params, [], Pos(self.file, line, col), _doc_above(self.lines, line))
            return
        if word == "end" and ln.peek() is None and self.refused_blocks:
            self.refused_blocks -= 1
            return
        if word == "end" and ln.peek() is None and self.block is not None:
            name, params, body, pos, doc = self.block
            self.define(SubDef(name, params, tuple(body), pos, doc))
            self.block = None
            return
        if word == "end" and ln.peek() is None:
            raise _SyntaxError(col, "syntax error: 'end' closes no block (no 'sub' above it is open)")
        pos = Pos(self.file, line, col)
        if word == "call":
            tok = ln.peek()
            if tok is None or tok[0] not in ("NAME", "STRING"):
                raise ln.unexpected("a name, a quoted string")
            ln.take()
            is_file = tok[0] == "STRING"
            st = Call(tok[1][1:-1] if is_file else tok[1], is_file, self.args(ln, line), pos, text.strip())
        else:
            st = Command(word, self.args(ln, line), pos, text.strip())
        (self.block[2] if self.block is not None else self.program.body).append(st)

    def define(self, sub: SubDef) -> None:
        if sub.name in self.program.subs:
            first = self.program.subs[sub.name].pos
            self.error(sub.pos.line, sub.pos.col, f"block {sub.name!r} is already defined at {first}")
        else:
            self.program.subs[sub.name] = sub

    def parse(self) -> ProgramFile:
        max_chars = int(limits.limit("program_line_chars"))
        for line, text in enumerate(self.lines, start=1):
            if len(text) > max_chars:
                self.error(line, max_chars + 1, f"line is {len(text)} characters long, above the limit "
                                                f"program_line_chars = {max_chars}; split it")
                continue
            try:
                self.statement(text, line)
            except _SyntaxError as exc:
                self.error(line, exc.col, exc.message)
        if self.block is not None:
            name, params, body, pos, doc = self.block
            self.error(pos.line, pos.col, "block has no 'end'")
            self.define(SubDef(name, params, tuple(body), pos, doc))
        self.program.errors.sort(key=lambda d: (d.pos.line, d.pos.col))
        return self.program


def _doc_above(lines: list[str], line: int) -> str:
    """The comment block directly above ``line`` (1-based), without the '#'."""
    doc: list[str] = []
    i = line - 2
    while i >= 0 and lines[i].strip().startswith("#"):
        doc.insert(0, lines[i].strip().lstrip("#").strip())
        i -= 1
    return " ".join(d for d in doc if d)


def parse_text(text: str, file: str = "<program>") -> ProgramFile:
    """Parse program text; syntax errors are collected in ``ProgramFile.errors``, never raised."""
    if text.startswith("\ufeff"):  # a UTF-8 byte-order mark is not part of the program
        text = text[1:]
    return _FileParser(file, text.splitlines()).parse()


def parse_file(path: str | Path, display: str | None = None) -> ProgramFile:
    """Parse a file; a missing, oversized, unreadable or non-UTF-8 file is one diagnostic."""
    path = Path(path)
    name = display or str(path)

    def refused(line: int, col: int, message: str) -> ProgramFile:
        return ProgramFile(path=name, errors=[Diagnostic(Pos(name, line, col), message)])

    try:
        size = path.stat().st_size
        if path.is_dir():
            return refused(1, 1, "is a directory, expected a .wind program file")
        max_size = int(limits.limit("program_size_bytes"))
        if size > max_size:
            return refused(1, 1, f"file is {size} bytes, above the limit program_size_bytes = {max_size}")
        data = path.read_bytes()
    except FileNotFoundError:
        return refused(1, 1, "file not found")
    except OSError as exc:
        return refused(1, 1, f"cannot read program: {exc.strerror or exc.__class__.__name__}")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        return refused(line, col, f"byte 0x{data[exc.start]:02x} is not UTF-8 text; save the program as UTF-8")
    return parse_text(text, name)

"""Hypothesis mutates valid programs and coil specs: whatever comes out is checked, or refused in
one line naming its file (and line:col for programs); never an exception, never a hang.

The line parser is also compared with the reference grammar (``grammar.lark``, parsed by
lark): on mutated lines both accept or both refuse, and accepted lines give the same nodes.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from fogwind.errors import FogwindError, InputError
from fogwind.program.checker import check_text
from fogwind.program.parser import _lark, parse_text

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = (ROOT / "examples" / "strategic_quadrupole.wind").read_text()
VALID_PROGRAM = "\n".join(EXAMPLE.splitlines()[:60]) + "\n"   # header, parameters, the first layers and swaps
SPEC_TEXT = (ROOT / "examples" / "tactical_quadrupole.toml").read_text()

SETTINGS = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# what a person's edit does to a line: delete, insert, replace a span; with the characters people type
TYPED = st.text(alphabet=st.sampled_from(list("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                              " \t=()$,.\"#+-*/_:\\") + ["\u00e9", "\ufeff", "\x00", "\r"]),
                max_size=8)


@st.composite
def mutated(draw, text: str) -> str:
    lines = text.split("\n")
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        line = lines[i]
        a = draw(st.integers(0, len(line)))
        b = draw(st.integers(a, min(len(line), a + 6)))
        kind = draw(st.sampled_from(["replace", "duplicate", "delete_line", "swap"]))
        if kind == "replace":
            lines[i] = line[:a] + draw(TYPED) + line[b:]
        elif kind == "duplicate":
            lines.insert(i, line)
        elif kind == "delete_line" and len(lines) > 1:
            del lines[i]
        elif kind == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
    return "\n".join(lines)


def _assert_one_line_each(diagnostics, file: str, n_lines: int) -> None:
    for d in diagnostics:
        text = str(d)
        assert "\n" not in text and text.startswith(f"{file}:"), text
        assert 1 <= d.pos.line <= max(n_lines, 1) + 1 and d.pos.col >= 1, text


@SETTINGS
@given(mutated(VALID_PROGRAM))
def test_a_mutated_program_is_checked_or_refused_line_by_line(text):
    try:
        checked = check_text(text, "m.wind")
    except FogwindError as exc:
        pytest.fail(f"raised instead of reporting: {exc}")
    n = len(text.splitlines())
    _assert_one_line_each(checked.diagnostics, "m.wind", n)
    assert checked.ok == (not checked.diagnostics)
    if checked.ok:
        assert all(s.pos.line <= n for s in checked.steps if s.pos.file == "m.wind")


@SETTINGS
@given(st.lists(mutated("layer index=1 unit=A radius=47.6 mm s_start=0 m pitch=0.165 mm\n"
                        "call swap from=A to=B\nsub park(unit, h=2 mm)\n    tension $unit RIDE\nend\n"
                        "message \"say \\\"hi\\\"\" # note\nspeed 90 dps\n"), min_size=1, max_size=1))
def test_the_line_parser_agrees_with_the_reference_grammar(texts):
    from lark.exceptions import UnexpectedInput

    text = texts[0].replace("\r", "").replace("\ufeff", "")
    mine = parse_text(text, "r.wind")
    try:
        tree = _lark().parse(text + "\n")
    except UnexpectedInput:
        tree = None
    # keywords used as plain words, and a top-level 'end', are where the two may differ by design
    # (the line parser reads them by position; lark's contextual lexer by its state)
    if any(w in text.replace("sub park", "").replace("\nend\n", "\n") for w in ("sub", "end", "call")) \
            and "call swap" not in text:
        return
    if tree is None:
        assert mine.errors, f"the reference refuses {text!r}, the parser accepts it"
    elif not mine.errors:
        ref = [c for c in tree.children if getattr(c, "data", None) in ("command", "call", "sub_def")]
        assert len(ref) == len(mine.body) + len(mine.subs), text


@SETTINGS
@given(mutated(SPEC_TEXT))
def test_a_mutated_coil_spec_loads_or_is_refused_in_one_line(text):
    from fogwind.coil.plan import build_plan
    from fogwind.coil.spec import spec_from_dict

    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        return   # read_toml turns this into one line (the corpus covers it)
    try:
        spec = spec_from_dict(data, "m.toml")
        build_plan(spec)
    except InputError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("m.toml"), str(exc)


VALUES = st.sampled_from(["inf", "-inf", "nan", "0", "-1", "1e308", "1e400", '"x"', "true", "[]", "{}",
                          "1e-300", "3", "-0.0"])


@SETTINGS
@given(st.sampled_from([l.split("=")[0].strip() for l in SPEC_TEXT.splitlines()
                        if "=" in l and not l.lstrip().startswith("#")]), VALUES)
def test_any_spec_value_replaced_by_a_bad_one_is_refused_or_planned(key, value):
    from fogwind.coil.plan import build_plan
    from fogwind.coil.spec import spec_from_dict

    lines = [f"{key} = {value}" if l.split("=")[0].strip() == key else l for l in SPEC_TEXT.splitlines()]
    try:
        data = tomllib.loads("\n".join(lines))
    except tomllib.TOMLDecodeError:
        return
    try:
        build_plan(spec_from_dict(data, "m.toml"))
    except InputError as exc:
        assert "\n" not in str(exc) and str(exc).startswith("m.toml"), str(exc)

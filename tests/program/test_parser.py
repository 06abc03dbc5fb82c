"""Parsing: positions, quantities, comments, blocks, and every syntax error reported."""

from __future__ import annotations

from fogwind.program.nodes import Call, Command, Pos
from fogwind.program.parser import parse_text


def test_positions_and_values():
    p = parse_text("# head\n  speed 90 dps   # comment\nmove x=12.5mm y=-3 mm\ncall swap from=A to=B\n", "t.wind")
    assert not p.errors
    speed, move, call = p.body
    assert isinstance(speed, Command) and speed.pos == Pos("t.wind", 2, 3)
    (arg,) = speed.args
    assert arg.key is None and arg.value.kind == "quantity" and arg.value.number == 90 and arg.value.unit == "dps"
    assert arg.value.pos == Pos("t.wind", 2, 9)
    x, y = move.args
    assert (x.key, x.value.number, x.value.unit, x.pos.col, x.value.pos.col) == ("x", 12.5, "mm", 6, 8)
    assert (y.value.number, y.value.unit) == (-3.0, "mm")
    assert isinstance(call, Call) and call.target == "swap" and not call.is_file


def test_numbers_exponents_and_units_are_not_confused():
    p = parse_text("n 1e3 2.5e-3m 4 deg/s2 7 A\n")
    values = [a.value for a in p.body[0].args]
    assert [(v.kind, v.number, v.unit) for v in values[:3]] == [
        ("number", 1000.0, None), ("quantity", 0.0025, "m"), ("quantity", 4.0, "deg/s2")]
    # "A" is not a unit: 7 and A are two values
    assert [(v.kind, v.text) for v in values[3:]] == [("number", "7"), ("word", "A")]


def test_blocks_with_defaults_and_doc():
    p = parse_text("# Park a unit.\nsub park(unit, h=2 mm)\n    tension $unit RIDE\nend\n")
    sub = p.subs["park"]
    assert [x.name for x in sub.params] == ["unit", "h"] and sub.params[1].default.number == 2
    assert sub.doc == "Park a unit." and sub.body[0].args[0].value.kind == "ref"


def test_every_syntax_error_is_reported_with_its_position():
    p = parse_text("home\nmove x=\ntension (A)\ndwell 1 s\nspeed = 3\n", "b.wind")
    assert [(e.pos.line, e.pos.col) for e in p.errors] == [(2, 8), (3, 9), (5, 7)]
    assert all(e.message.startswith("syntax error") for e in p.errors)
    # the good lines are still parsed
    assert [c.name for c in p.body] == ["home", "dwell"]


def test_unclosed_block_and_strings():
    p = parse_text('sub a()\n  home\nmessage "say \\"hi\\""\n', "u.wind")
    assert [str(e) for e in p.errors] == ["u.wind:1:1: block has no 'end'"]
    p = parse_text('message "say \\"hi\\""\n')
    assert p.body[0].args[0].value.text == 'say "hi"'


def test_empty_and_comment_only_programs():
    for text in ("", "\n\n", "# only a comment", "   \t\n# x\n"):
        p = parse_text(text)
        assert not p.errors and not p.body

"""Every command's and group's ``--help`` renders, and the brackets in its help texts survive.

The CLI is walked as built (every command and group, hidden aliases too); each one's
``--help`` is rendered as a user sees it (rich panels, 100 columns). A help text is plain
text: a unit or placeholder in brackets (``[g]``, ``[dB]``, ``[limits]``, ``[/PATH]``) must
appear in the output as written, never read as rich markup (dropped, or a MarkupError)."""

from __future__ import annotations

import re

import click
import pytest
import typer
from typer.testing import CliRunner

from fogwind.cli import app

BRACKETED = re.compile(r"\[[^\[\]\s]{1,40}\]")


def _tree() -> list[tuple[list[str], click.Command]]:
    root = typer.main.get_command(app)
    out: list[tuple[list[str], click.Command]] = []

    def walk(cmd: click.Command, path: list[str]) -> None:
        out.append((path, cmd))
        if isinstance(cmd, click.Group):
            ctx = click.Context(cmd)
            for name in cmd.list_commands(ctx):
                walk(cmd.get_command(ctx, name), [*path, name])

    walk(root, [])
    return out


TREE = _tree()


def _squeezed(text: str) -> str:
    """``text`` without whitespace and the panels' box drawing (rich wraps and boxes the help)."""
    return re.sub(r"[\s\u2500-\u257f]", "", text)


def test_the_walk_reaches_every_command_and_group():
    names = {" ".join(p) for p, _ in TREE}
    assert {"serve", "yield", "wind", "check", "coil", "coil design", "tension simulate", "calibrate ride"} <= names


@pytest.mark.parametrize("path", [p for p, _ in TREE], ids=[" ".join(p) or "fogwind" for p, _ in TREE])
def test_help_renders_and_keeps_its_bracketed_units(path):
    cmd = dict((tuple(p), c) for p, c in TREE)[tuple(path)]
    result = CliRunner().invoke(app, [*path, "--help"], env={"COLUMNS": "100", "NO_COLOR": "1"}, prog_name="fogwind")
    assert result.exit_code == 0, (path, result.output, result.exception)
    shown = _squeezed(result.output)
    texts = [cmd.help or ""] + [getattr(p, "help", None) or "" for p in cmd.params]
    for text in texts:
        for token in BRACKETED.findall(text):
            assert token in shown, (path, token, result.output)

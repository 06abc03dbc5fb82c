"""The one fogwind CLI. Each area registers its commands from its own ``cli`` module.

Errors a user can fix (:class:`fogwind.errors.FogwindError`) print one line and exit
with their code (2 for bad input); they never show a traceback. Area modules import
their heavy dependencies (numba, matplotlib) inside the command functions so that
``fogwind --help`` stays fast.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path
from typing import Optional

import click
import typer
import typer.core

from fogwind import __version__
from fogwind.errors import FogwindError

class _PipelineOrder(typer.core.TyperGroup):
    """Lists the commands in :data:`HELP_PANELS` order (others after them)."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        """The command names, in the pipeline's order."""
        order = list(HELP_PANELS)
        return sorted(super().list_commands(ctx), key=lambda n: order.index(n) if n in order else len(order))


app = typer.Typer(
    cls=_PipelineOrder,
    name="fogwind",
    help="Automated FOG coil winding: coil design, tension control and the machine's digital twin.",
    no_args_is_help=True,
    add_completion=True,     # --install-completion / --show-completion for bash, zsh, fish
    pretty_exceptions_enable=False,
)


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"fogwind {__version__}")
        raise typer.Exit()


def _root(version_flag: bool = typer.Option(False, "--version", is_eager=True, callback=_print_version,
                                            help="Print the software version and exit.")) -> None:
    """Automated FOG coil winding: coil design, tension control and the machine's digital twin."""


def _plain_help_text() -> None:
    """Every command's and option's help is plain text, never rich markup: units and placeholders
    in brackets (``[g]``, ``[dB]``, ``[/PATH]``) are shown as written (rich read them as tags and
    dropped them, or raised a MarkupError). Typer (pinned) renders every help text of every
    command and group through ``rich_utils._make_rich_text``; the text is escaped on its way
    there, so the help panels stay and no help text can be read as markup."""
    from rich.markup import escape
    from typer import rich_utils

    make = rich_utils._make_rich_text
    if getattr(make, "plain_text", False):
        return

    def plain(*, text: str, style: str = "", markup_mode):
        return make(text=escape(text) if markup_mode == "rich" else text, style=style, markup_mode=markup_mode)

    plain.plain_text = True
    rich_utils._make_rich_text = plain


_plain_help_text()


# name -> "module:function"; the function takes (out: Path) and returns a result
# object with .to_json() and .render_text().
REPRODUCTIONS = {
    "chapter4": "fogwind.tension.reproduce:reproduce_chapter4",
    "section4.3": "fogwind.analysis.reproduce:reproduce_section43",
    "control": "fogwind.tension.control_comparison:reproduce_control",
    "validation": "fogwind.tension.predictive:reproduce_validation",
}


def _load(target: str):
    module, func = target.split(":")
    return getattr(importlib.import_module(module), func)


def version(json_output: bool = typer.Option(False, "--json", help="Print {\"version\"}.")):
    """Print the software version."""
    if json_output:
        from fogwind.cli_support import print_json

        print_json({"version": __version__})
    else:
        typer.echo(__version__)


def reproduce(
    name: str = typer.Argument(..., help=f"One of: {', '.join(REPRODUCTIONS)}"),
    out: Optional[Path] = typer.Option(None, "--out", help="Report folder (default reports/NAME)."),
    json_output: bool = typer.Option(False, "--json", help="Print the case table as JSON."),
    draws: Optional[int] = typer.Option(None, "--draws", help="control only: machine draws from the model's "
                                        "posterior and [uncertainty] (default 100)."),
    workers: Optional[int] = typer.Option(None, "--workers", help="control only: processes running the draws "
                                          "(default 2; 0 or 1: in this process)."),
):
    """Run one of the thesis's reproductions on the twin and write its report."""
    if name not in REPRODUCTIONS:
        raise FogwindError(f"reproduce: unknown name {name!r}; choose one of {', '.join(REPRODUCTIONS)}")
    from fogwind.errors import InputError
    from fogwind.outputs import folder_target

    options = {k: v for k, v in (("draws", draws), ("workers", workers)) if v is not None}
    if options and name != "control":
        raise InputError(f"--{next(iter(options))}: only `fogwind reproduce control` takes it")
    if options.get("workers", 0) < 0:
        raise InputError(f"--workers {workers}: must be 0 or more")
    out = folder_target(out or Path("reports") / name)
    result = _load(REPRODUCTIONS[name])(out, **options)
    if json_output:
        from fogwind.cli_support import print_json

        print_json(result.to_json())
    else:
        typer.echo(result.render_text())


def register(root: typer.Typer) -> None:
    """Add the root's own commands (``reproduce``, ``version``) to ``root``."""
    root.command("reproduce")(reproduce)
    root.command("version")(version)


#: The area CLI modules, each with a ``register(app)`` that attaches its commands (the one
#: registration style, held by tests/test_cli_shape.py)
AREA_CLI_MODULES = (
    "fogwind.tension.cli",
    "fogwind.coil.cli",
    "fogwind.machine.cli",
    "fogwind.program.cli",
    "fogwind.analysis.cli",
    "fogwind.server.cli",
    "fogwind.production.cli",
    "fogwind.opcua.cli",
    "fogwind.coildb.cli",
)


def _register_areas() -> None:
    for module in AREA_CLI_MODULES:
        try:
            mod = importlib.import_module(module)
        except ModuleNotFoundError as exc:
            if exc.name == module:
                continue
            raise
        mod.register(app)


#: ``fogwind --help`` groups the commands by what a user does, panels in the pipeline's
#: order (:class:`_PipelineOrder`), commands in each in the order they are used; hidden
#: aliases (``simulate``, now ``tension simulate``) have none
HELP_PANELS = {
    "coil": "Design a coil",
    "program": "Program and wind", "commands": "Program and wind", "check": "Program and wind",
    "wind": "Program and wind",
    "serve": "Operate the machine", "calibrate": "Operate the machine",
    "softplc": "Operate the machine", "opcua-setup": "Operate the machine",
    "report": "Read the records", "coils": "Read the records",
    "tension": "Tension control",
    "yield": "Production: yield and sweeps", "sweep": "Production: yield and sweeps",
    "reproduce": "The thesis", "version": "The thesis",
}


def _group_help() -> None:
    """Put every top-level command and group in its :data:`HELP_PANELS` panel."""
    for info in [*app.registered_commands, *app.registered_groups]:
        name = info.name or (info.callback.__name__ if getattr(info, "callback", None) else None)
        if name in HELP_PANELS:
            info.rich_help_panel = HELP_PANELS[name]


app.callback()(_root)   # the root's own options (--version)
register(app)
_register_areas()
_group_help()


def main(argv: list[str] | None = None) -> int:
    """Entry point: run the CLI, turning user errors into one line and an exit code."""
    try:
        rv = app(args=argv, prog_name="fogwind", standalone_mode=False)
        return int(rv or 0)
    except FogwindError as exc:
        click.echo(f"fogwind: error: {exc}", err=True)
        return exc.exit_code
    except click.exceptions.Exit as exc:
        return exc.exit_code
    except click.exceptions.Abort:
        click.echo("fogwind: aborted", err=True)
        return 130
    except click.UsageError as exc:   # one line, like every other error: the command, what, where to look
        where = exc.ctx.command_path if exc.ctx is not None else "fogwind"
        click.echo(f"fogwind: error: {where}: {exc.format_message()} (see {where} --help)", err=True)
        return 2
    except click.ClickException as exc:
        click.echo(f"fogwind: error: {exc.format_message()}", err=True)
        return 2
    except BrokenPipeError:
        return 0
    except OSError as exc:  # an output the helper did not see coming: still one line naming the path
        where = exc.filename or "fogwind"
        click.echo(f"fogwind: error: {where}: {exc.strerror or exc.__class__.__name__}", err=True)
        return 2


def _entry() -> None:
    sys.exit(main())


if __name__ == "__main__":
    _entry()

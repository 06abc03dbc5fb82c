"""The CLI's shape: one registration style and thin commands over library functions.

The one registration style: every command is a plain module-level function of a CLI module
(``src/fogwind/cli.py``, ``src/fogwind/*/cli.py``), never decorated; each CLI module's
``register(app)`` is the only code that registers: ``app.command("NAME")(function)`` for a
top-level command, ``add_group(app, "NAME", HELP, {"command": function, ...})``
(:func:`fogwind.cli_support.add_group`) for a group, names and functions written out.

Thin: a CLI module defines no pydantic model and imports none of matplotlib, numpy, pandas,
pyarrow, scipy, csv, json, tomllib or tomli_w (plots, arrays and file formats live in the
library; ``--json`` output goes through :func:`fogwind.cli_support.print_json`), and no
command function's body (after its docstring) is longer than :data:`MAX_COMMAND_LINES` lines.

Each rule is checked on the real tree and, once, on a made-up module that breaks it, so a
rule that could not fail would show here.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "fogwind"

#: the longest a command function's body may be, docstring excluded [lines]: parse the
#: options, call one library function, render its result
MAX_COMMAND_LINES = 40

#: what a CLI module must not import (module-level or inside a function)
LIBRARY_ONLY = ("matplotlib", "numpy", "pandas", "pyarrow", "scipy", "csv", "json", "tomllib", "tomli_w", "pydantic")

REGISTERING = ("command", "add_typer", "callback", "group")


def cli_modules() -> list[Path]:
    """Every CLI module: the root and each area's ``cli.py`` (found, not listed)."""
    return [PACKAGE / "cli.py", *sorted(PACKAGE.glob("*/cli.py")), *sorted(PACKAGE.glob("**/*_cli.py"))]


def _is_registering_call(node: ast.AST) -> bool:
    """``X.command(...)``, ``X.add_typer(...)``, ``X.callback(...)`` or ``X.group(...)``."""
    return (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
            and node.func.attr in REGISTERING)


def _is_typer(node: ast.AST) -> bool:
    """A ``typer.Typer(...)`` call."""
    return (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "Typer"
            and isinstance(node.func.value, ast.Name) and node.func.value.id == "typer")


def _literal_name(call: ast.Call, keyword: str) -> bool:
    if call.args and isinstance(call.args[0], ast.Constant) and isinstance(call.args[0].value, str):
        return True
    return any(k.arg == keyword and isinstance(k.value, ast.Constant) for k in call.keywords)


def _add_group_commands(call: ast.Call, line: str, functions: set[str], problems: list[str]) -> list[str]:
    """The functions of an ``add_group(app, "NAME", HELP, {"cmd": function, ...})`` call."""
    if len(call.args) != 4 or not (isinstance(call.args[1], ast.Constant) and isinstance(call.args[1].value, str)) \
            or not isinstance(call.args[3], ast.Dict):
        problems.append(f"{line}: add_group(app, \"NAME\", HELP, {{\"command\": function, ...}}) with literals")
        return []
    names = []
    for key, value in zip(call.args[3].keys, call.args[3].values):
        if not (isinstance(key, ast.Constant) and isinstance(key.value, str)):
            problems.append(f"{line}: a group command without a literal name")
        if not (isinstance(value, ast.Name) and value.id in functions):
            problems.append(f"{line}: {ast.unparse(value)} is not a module-level function of this module")
            continue
        names.append(value.id)
    return names


def registrations(tree: ast.Module, where: str) -> tuple[list[str], list[str]]:
    """``(command function names, problems)`` of one CLI module's AST."""
    problems: list[str] = []
    functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    register = next((n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == "register"), None)
    allowed: set[int] = set()   # ids of the registering calls register makes
    commands: list[str] = []
    if register is None:
        problems.append(f"{where}: no module-level register(app)")
    else:
        body = register.body[1:] if ast.get_docstring(register) else register.body
        for stmt in body:
            line = f"{where}:{stmt.lineno}"
            if isinstance(stmt, ast.ImportFrom):
                continue
            call = stmt.value if isinstance(stmt, ast.Expr) else None
            if (isinstance(call, ast.Call) and _is_registering_call(call.func) and call.func.func.attr == "command"
                    and len(call.args) == 1 and isinstance(call.args[0], ast.Name)):
                name = call.args[0].id
                allowed.add(id(call.func))
                if not _literal_name(call.func, "name"):
                    problems.append(f"{line}: {name} registered without a literal command name")
                if name not in functions:
                    problems.append(f"{line}: {name} is not a module-level function of this module")
                commands.append(name)
                continue
            if isinstance(call, ast.Call) and isinstance(call.func, ast.Name) and call.func.id == "add_group":
                commands += _add_group_commands(call, line, functions, problems)
                continue
            problems.append(f"{line}: register may only attach commands (app.command(\"NAME\")(function)) "
                            "and groups (add_group(app, \"NAME\", HELP, {\"command\": function, ...}))")
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for deco in node.decorator_list:
                if _is_registering_call(deco) or (isinstance(deco, ast.Attribute) and deco.attr in REGISTERING):
                    problems.append(f"{where}:{node.lineno}: {node.name} registered by a decorator")
        if _is_registering_call(node) and id(node) not in allowed and node.func.attr in ("command", "add_typer"):
            problems.append(f"{where}:{node.lineno}: .{node.func.attr}(...) outside register(app)")
        if _is_typer(node) and where != "fogwind/cli.py":
            problems.append(f"{where}:{node.lineno}: typer.Typer(...) in an area module (groups: add_group)")
    return commands, problems


def thinness(tree: ast.Module, where: str, commands: list[str]) -> list[str]:
    """What makes one CLI module more than a thin layer over the library."""
    problems = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            for name in names:
                if name.split(".")[0] in LIBRARY_ONLY:
                    problems.append(f"{where}:{node.lineno}: imports {name} (library work: move it out of the CLI)")
        if isinstance(node, ast.ClassDef):
            bases = [ast.unparse(b) for b in node.bases]
            if any(b.endswith("Model") for b in bases):
                problems.append(f"{where}:{node.lineno}: {node.name} is a model ({', '.join(bases)}): "
                                "models live in the library")
    defs = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    for name in commands:
        fn = defs.get(name)
        if fn is None:
            continue
        body = fn.body[1:] if ast.get_docstring(fn) else fn.body
        lines = body[-1].end_lineno - body[0].lineno + 1 if body else 0
        if lines > MAX_COMMAND_LINES:
            problems.append(f"{where}:{fn.lineno}: command {name} has a {lines}-line body "
                            f"(more than {MAX_COMMAND_LINES}: move its work into a library function)")
    return problems


def _check(path: Path) -> list[str]:
    where = path.relative_to(PACKAGE.parent).as_posix()
    tree = ast.parse(path.read_text(encoding="utf-8"))
    commands, problems = registrations(tree, where)
    return problems + thinness(tree, where, commands)


def test_every_area_cli_module_is_registered():
    from fogwind import cli

    found = {p.relative_to(PACKAGE.parent).with_suffix("").as_posix().replace("/", ".") for p in cli_modules()}
    assert found == {"fogwind.cli", *cli.AREA_CLI_MODULES}


def test_every_command_is_registered_one_way_and_is_thin():
    problems = [p for path in cli_modules() for p in _check(path)]
    assert problems == [], "\n".join(problems)


def test_every_command_of_the_cli_is_a_module_level_function_of_a_cli_module():
    """The built CLI agrees with the source rules: each command (hidden ones too) runs a
    module-level function of a CLI module, registered under an explicit name."""
    from fogwind import cli

    modules = {"fogwind.cli", *cli.AREA_CLI_MODULES}
    seen = []

    def walk(typer_app, path):
        for info in typer_app.registered_commands:
            fn = info.callback
            seen.append(f"{path} {info.name}")
            assert info.name, f"{path}: {fn.__name__} registered without a name"
            assert fn.__module__ in modules and fn.__qualname__ == fn.__name__, (
                f"{path} {info.name}: {fn.__module__}.{fn.__qualname__} is not a module-level function of a CLI module")
        for group in typer_app.registered_groups:
            walk(group.typer_instance, f"{path} {group.name}")

    walk(cli.app, "fogwind")
    assert {"fogwind simulate", "fogwind tension simulate", "fogwind tension batch", "fogwind coil plan",
            "fogwind program", "fogwind version"} <= set(seen)


def test_simulate_is_the_same_command_in_the_tension_group_and_as_a_hidden_alias():
    from fogwind import cli

    top = {i.name: i for i in cli.app.registered_commands}
    tension = next(g.typer_instance for g in cli.app.registered_groups if g.name == "tension")
    grouped = {i.name: i for i in tension.registered_commands}
    assert top["simulate"].callback is grouped["simulate"].callback
    assert top["simulate"].hidden and not grouped["simulate"].hidden


def test_the_rules_can_fail():
    bad = '''
import typer
import numpy as np
from pydantic import BaseModel

group = typer.Typer()


class Grid(BaseModel):
    x: int


@group.command()
def decorated():
    pass


def long_one():
    """Doc."""
''' + "    x = 1\n" * (MAX_COMMAND_LINES + 1) + '''

def register(app):
    inner = typer.Typer()

    @inner.command("nested")
    def nested():
        pass

    app.command()(decorated)
    app.add_typer(inner)
    add_group(app, "g", "help", {"long": long_one, "lambda": lambda: None, name: decorated})
    add_group(app, group_name, "help", {})
    print("registering")
'''
    tree = ast.parse(bad)
    commands, problems = registrations(tree, "bad.py")
    problems += thinness(tree, "bad.py", commands)
    text = "\n".join(problems)
    for needle in ("decorated registered by a decorator", "nested registered by a decorator",
                   "register may only attach commands", "typer.Typer(...) in an area module",
                   "decorated registered without a literal command name", ".add_typer(...) outside register",
                   "lambda: None is not a module-level function", "a group command without a literal name",
                   "add_group(app, \"NAME\", HELP", "imports numpy", "imports pydantic", "Grid is a model",
                   "command long_one has a"):
        assert needle in text, (needle, text)
    good = '''
import typer


def one():
    """Doc."""
    typer.echo("one")


def register(app):
    """Doc."""
    from fogwind.cli_support import add_group

    add_group(app, "g", "Help.", {"one": one})
    app.command("one", hidden=True)(one)
'''
    tree = ast.parse(good)
    commands, problems = registrations(tree, "good.py")
    assert (commands, problems + thinness(tree, "good.py", commands)) == (["one", "one"], [])

"""The docs stay true to the code: the generated reference pages are up to date, cover every
CLI command, program command and TOML key, and the README stays a short door.

The site itself is built with ``mkdocs build --strict`` by ``make docs`` (run by ``make test``).
"""

from __future__ import annotations

import importlib.util
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = ROOT / "docs" / "reference"
REGENERATE = "regenerate them: .venv/bin/python tools/gen_reference.py (or make docs), then commit"


def _load_generator():
    spec = importlib.util.spec_from_file_location("gen_reference", ROOT / "tools" / "gen_reference.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["gen_reference"] = module
    spec.loader.exec_module(module)
    return module


gen = _load_generator()


@pytest.fixture(scope="module")
def fresh(tmp_path_factory) -> Path:
    """The reference pages regenerated from the code now, in a temporary folder."""
    out = tmp_path_factory.mktemp("reference")
    gen.write(out)
    return out


def _pages(folder: Path) -> dict[str, str]:
    return {name: (folder / name).read_text() for name in gen.PAGES}


def test_committed_reference_pages_are_up_to_date(fresh):
    stale = gen.stale(REFERENCE, _pages(fresh))
    assert stale == [], f"docs/reference/{', '.join(stale)} differ from the code; {REGENERATE}"


def test_the_staleness_check_fails_on_an_edited_or_missing_page(fresh, tmp_path):
    shutil.copytree(fresh, tmp_path / "ref")
    edited = tmp_path / "ref" / "coil-spec.md"
    edited.write_text(edited.read_text().replace("nominal coated diameter", "nominal diameter"))
    (tmp_path / "ref" / "cli.md").unlink()
    assert gen.stale(tmp_path / "ref", _pages(fresh)) == ["cli.md", "coil-spec.md"]


def test_generated_pages_say_they_are_generated(fresh):
    for name, text in _pages(fresh).items():
        first = text.splitlines()[:5]
        assert first[0].startswith("# ") and gen.HEADER in first and gen.NOTE in first, name


def test_every_public_cli_command_has_its_section(fresh):
    import click
    import typer

    from fogwind.cli import app

    text = (fresh / "cli.md").read_text()
    headings = {line.split("`")[1] for line in text.splitlines() if line.startswith("#") and "`" in line}
    expected = set()

    def walk(cmd, path):
        expected.add(path)
        if isinstance(cmd, click.Group):
            for name in cmd.list_commands(click.Context(cmd)):
                sub = cmd.get_command(click.Context(cmd), name)
                if not sub.hidden:
                    walk(sub, f"{path} {name}")

    walk(typer.main.get_command(app), "fogwind")
    assert len(expected) > 15   # the walk itself found the commands
    assert expected - headings == set(), "commands missing from docs/reference/cli.md"
    for path in ("fogwind wind", "fogwind coil plan", "fogwind tension batch"):
        assert path in headings
    # every option of a command is in its table
    section = text.split("`fogwind wind`", 1)[1].split("\n## ", 1)[0]
    for option in ("--resume", "--run-to", "--fault", "--single", "--unattended", "--json"):
        assert f"`{option}" in section, option


def test_every_program_command_and_parameter_is_in_the_language_page(fresh):
    from fogwind.program.checker import standard_library
    from fogwind.program.commands import REGISTRY

    text = (fresh / "program-language.md").read_text()
    for spec in REGISTRY.values():
        assert f"### `{spec.name}`" in text
        section = text.split(f"### `{spec.name}`", 1)[1].split("\n### ", 1)[0]
        for p in spec.params:
            assert f"| `{p.name}` |" in section, f"{spec.name}.{p.name}"
    for name in standard_library():
        assert f"| `{name}` |" in text


def _fields(model):
    """Every (table, key) of a pydantic model, as the reference pages name them."""
    out = []
    for table, m, _ in gen.key_tables(model):
        out += [(table.rstrip("."), n) for n, f in m.model_fields.items() if not gen._is_table(f.annotation)]
    return out


@pytest.mark.parametrize("page, model_path", [
    ("coil-spec.md", "fogwind.coil.spec:CoilSpec"),
    ("machine-file.md", "fogwind.machine.params:MachineParams"),
    ("scenario.md", "fogwind.tension.simulate:Scenario"),
    ("unit-model-file.md", "fogwind.tension.unit_model:SupplyUnitModel"),
])
def test_every_toml_key_is_in_its_page(fresh, page, model_path):
    import importlib

    module, name = model_path.split(":")
    model = getattr(importlib.import_module(module), name)
    text = (fresh / page).read_text()
    fields = _fields(model)
    assert len(fields) > 10
    for table, key in fields:
        heading = f"## `[{table}]`" if table else "## The "
        assert heading in text, table
        section = text.split(heading, 1)[1].split("\n## ", 1)[0]
        assert f"| `{key}` |" in section, f"{page}: {table}.{key}"


def test_machine_file_page_shows_the_shipped_values_and_units(fresh):
    text = (fresh / "machine-file.md").read_text()
    assert "| `max_speed_dps` | number | deg/s | > 0 | required | 300 |" in text
    assert "| `min_tension_g` | number | g (gram-force) | > 0 | required | 0.5 | *below this the fiber counts as slack*" in text


def test_a_keys_unit_is_its_descriptions_before_its_suffix():
    """``J_s`` is the supply spool's inertia [kg m^2] (its ``_s`` names the spool, not seconds)."""
    assert gen._unit_of("J_s", "supply spool inertia [kg m^2]", None) == "kg m^2"
    assert gen._unit_of("r_s", "supply spool radius [m]", None) == "m"
    assert gen._unit_of("decay_s", "ring-down time constant", None) == "s"
    assert gen._unit_of("limit_g", "largest correction [g]", None) == "g (gram-force)"


def test_the_readme_is_a_short_door():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 200, f"README.md has {len(lines)} lines; documentation goes in docs/"
    assert "make run" in "\n".join(lines) and "make test" in "\n".join(lines) and "make docs" in "\n".join(lines)

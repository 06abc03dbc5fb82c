"""The foundation: CLI entry, error reporting, config loading, units."""

from __future__ import annotations

import math

import pytest
from pydantic import Field

from fogwind import units
from fogwind.config import StrictModel, load_model
from fogwind.errors import InputError


def test_version_json(cli):
    res = cli("version", "--json")
    assert res.code == 0
    assert res.json()["version"]


def test_unknown_reproduction_is_one_line_exit_2(cli):
    res = cli("reproduce", "nonsense")
    assert res.code == 2
    assert "unknown name 'nonsense'" in res.err
    assert "Traceback" not in res.err


def test_unit_round_trips():
    assert units.n_to_gf(units.gf_to_n(6.0)) == pytest.approx(6.0)
    assert units.gf_to_n(1.0) == pytest.approx(9.80665e-3)
    assert units.in_to_m(0.81) == pytest.approx(0.020574)
    assert units.dps_to_rads(180.0) == pytest.approx(math.pi)


class _Inner(StrictModel):
    inertia: float = Field(gt=0)


class _Outer(StrictModel):
    plant: _Inner


def test_config_errors_name_file_and_key(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text("[plant]\ninertia = -1\n")
    with pytest.raises(InputError, match=r"s.toml: plant.inertia: .*greater than 0"):
        load_model(_Outer, p)
    p.write_text("[plant]\ninertia = 1\nbogus = 2\n")
    with pytest.raises(InputError, match=r"plant.bogus: unknown key"):
        load_model(_Outer, p)
    p.write_text("[plant\n")
    with pytest.raises(InputError, match=r"TOML syntax error"):
        load_model(_Outer, p)


def test_every_top_level_command_has_a_help_panel_in_pipeline_order():
    """``fogwind --help`` groups the commands by what a user does: a new command must name its
    panel in fogwind.cli.HELP_PANELS, and the panels come in the pipeline's order. A hidden
    alias (``simulate``: ``tension simulate``) is in no panel."""
    import click
    import typer.main

    from fogwind.cli import HELP_PANELS, app

    group = typer.main.get_command(app)
    ctx = click.Context(group)
    names = [n for n in group.list_commands(ctx) if not group.get_command(ctx, n).hidden]
    assert "simulate" in group.list_commands(ctx) and "simulate" not in names
    assert set(names) == set(HELP_PANELS), set(names) ^ set(HELP_PANELS)
    panels = list(dict.fromkeys(HELP_PANELS[n] for n in names))
    assert panels[0] == "Design a coil" and panels[1] == "Program and wind" and panels[-1] == "The thesis"
    assert all(group.get_command(click.Context(group), n).rich_help_panel == HELP_PANELS[n] for n in names)


def test_version_option_prints_the_version(cli):
    from fogwind import __version__

    result = cli("--version")
    assert result.code == 0 and result.out.strip() == f"fogwind {__version__}"
    assert cli("version").out.strip() == __version__

"""One range check for every value that becomes a program command's parameter."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from fogwind.errors import InputError
from fogwind.program.command_ranges import check_in_range
from fogwind.program.commands import REGISTRY

SPEC = str(Path(__file__).resolve().parents[2] / "examples" / "strategic_quadrupole.toml")


@pytest.mark.parametrize("command, param", [("speed", "value"), ("slow_speed", "value"), ("set_tension", "value"),
                                            ("jog_zone", "angle")])
def test_the_range_is_the_commands_own(command, param):
    p = REGISTRY[command].param(param)
    check_in_range("--x", p.minimum, command, param)
    check_in_range("--x", p.maximum, command, param)
    check_in_range("--x", None, command, param)   # not given: nothing to check
    for bad in (p.minimum - 1e-9 * max(1.0, abs(p.minimum)) - 1e-12, p.maximum * (1 + 1e-9) + 1e-12):
        with pytest.raises(InputError, match=rf"^--x {bad:g}: must lie in {p.minimum:g}\.\.{p.maximum:g} "
                                             rf"{p.unit} \(the range of the {command} command\)$"):
            check_in_range("--x", bad, command, param)
    for bad in (math.nan, math.inf, -math.inf):
        with pytest.raises(InputError, match=rf"^--x {bad}: must be a finite number of {p.unit}$"):
            check_in_range("--x", bad, command, param)


def test_the_cli_options_and_the_yield_design_refuse_with_the_same_line(cli, tmp_path):
    """`fogwind program --speed` and a yield study's design (production.design.design_of) go
    through the one check: the same line for the same value."""
    from fogwind.coil.spec import load_spec
    from fogwind.production.design import design_of

    spec = SPEC
    res = cli("program", spec, "--speed", "400")
    assert res.code == 2
    with pytest.raises(InputError) as err:
        design_of(load_spec(spec), speed_dps=400.0)
    assert res.err.strip() == f"fogwind: error: {err.value}"


def test_the_program_and_the_yield_design_choose_the_same_winding(cli, tmp_path):
    """The speed limit and parameter choice is one function (program.compile.choose_parameters):
    the compiled program's parameter commands are the yield design's."""
    from fogwind.coil.spec import load_spec
    from fogwind.production.design import design_of

    spec = SPEC
    res = cli("program", spec, "--tension", "5", "--json")
    assert res.code == 0, res.err
    lines = res.json()["text"].splitlines()
    design = design_of(load_spec(spec), tension_g=5.0)
    assert f"speed {design.speed_dps:g} dps" in lines
    assert f"slow_speed {design.slow_speed_dps:g} dps" in lines
    assert f"accel {design.accel_dps2:g} deg/s2" in lines

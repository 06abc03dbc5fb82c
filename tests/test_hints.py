"""Bad input names the fix: the nearest key, pattern, controller or unit, never a wrong one,
and never pydantic's own wording."""

from __future__ import annotations

import pytest

SPEC = """name = "x"
[fiber]
{fiber}
length_m = 60
[mandrel]
inner_diameter_mm = 40
width_mm = 8
flange_height_mm = 4
[winding]
pattern = "{pattern}"
tension_g = 6
"""


def _plan(cli, tmp_path, fiber="diameter_um = 165", pattern="quadrupole"):
    path = tmp_path / "c.toml"
    path.write_text(SPEC.format(fiber=fiber, pattern=pattern))
    result = cli("coil", "plan", str(path))
    assert result.code == 2 and "Traceback" not in result.err
    lines = result.err.strip().splitlines()
    assert len(lines) == 1
    return lines[0]


def test_a_misspelt_key_names_the_key_it_meant_once(cli, tmp_path):
    line = _plan(cli, tmp_path, fiber="diamter_um = 165")
    assert "fiber.diamter_um: unknown key; did you mean 'diameter_um'?" in line
    assert "required key is missing" not in line   # the same mistake is not reported twice


def test_a_far_unknown_key_gets_no_guess(cli, tmp_path):
    line = _plan(cli, tmp_path, fiber="diameter_um = 165\ncolour = 3")
    assert "fiber.colour: unknown key (check the spelling" in line and "did you mean" not in line


def test_a_misspelt_pattern_is_suggested_without_pydantic_wording(cli, tmp_path):
    line = _plan(cli, tmp_path, pattern="quadropole")
    assert "unknown pattern 'quadropole' (did you mean 'quadrupole'?)" in line
    assert "Value error" not in line


@pytest.mark.parametrize("value, unit", [("0.165", "mm"), ("0.000165", "m")])
def test_a_value_in_another_unit_names_that_unit(cli, tmp_path, value, unit):
    line = _plan(cli, tmp_path, fiber=f"diameter_um = {value}")
    assert f"was it given in {unit}? {float(value):g} {unit} = 165 um" in line


def test_a_prefixed_unit_is_not_corrected_to_its_base(cli, tmp_path):
    prog = tmp_path / "p.wind"
    prog.write_text("set_tension A 6 mg\nset_tension B 6 gg\n")
    result = cli("check", str(prog), "--no-dry-run")
    assert result.code == 2
    mg, gg = [line for line in result.err.splitlines() if "set_tension" in line]
    assert "did you mean 'g'" not in mg and "'mg' is 'g' with the prefix 'm': write the value in g" in mg
    assert "did you mean 'g'?" in gg


def test_a_misspelt_controller_set_is_suggested():
    from fogwind.tension.unit_model import load_unit_model

    with pytest.raises(ValueError, match=r"no controller set 'fogwind_f' \(did you mean 'fogwind_ff'\?\)"):
        load_unit_model().with_controller("fogwind_f")

"""The coil CLI: JSON outputs, the stable plan schema, pictures, and bad input."""

import copy
import json

import pytest
import tomllib

from fogwind.coil.accounting import FIBER_KEYS
from fogwind.coil.plan import LAYER_KEYS, WindPlan

from coilspecs import STRATEGIC, TACTICAL, small_spec_dict


def test_plan_json_schema(cli):
    res = cli("coil", "plan", STRATEGIC, "--json")
    assert res.code == 0, res.err
    data = res.json()
    assert set(data) == {"fiber_length_m", "layers", "fiber"}
    assert data["fiber_length_m"] == 1000.0
    assert [tuple(layer) for layer in data["layers"]] == [LAYER_KEYS] * 35  # 32 whole, 3 partial
    assert tuple(data["fiber"]) == FIBER_KEYS
    f = data["fiber"]
    assert f["wound_m"] + sum(f["leads_m"].values()) + sum(f["left_on_spools_m"].values()) == pytest.approx(1000.0)
    assert abs(f["turns_vs_budget_pct"]) < 0.5
    res = cli("coil", "plan", STRATEGIC, "--json", "--turns")
    data = res.json()
    assert len(data["turns"]) == sum(layer["turns"] for layer in data["layers"])
    assert WindPlan.from_json(data).to_json(turns=True) == data


def test_plan_pattern_override(cli):
    data = cli("coil", "plan", TACTICAL, "--json", "--pattern", "ABBABAAB").json()
    assert "".join(layer["half"] for layer in data["layers"]).startswith("ABBABAAB")
    data = cli("coil", "plan", TACTICAL, "--json", "--pattern", "helical").json()
    assert {layer["half"] for layer in data["layers"]} == {"A"}
    assert data["layers"][1]["radius_m"] - data["layers"][0]["radius_m"] == pytest.approx(245e-6, rel=1e-6)


def test_design_json(cli):
    res = cli("coil", "design", STRATEGIC, "--json")
    assert res.code == 0, res.err
    d = res.json()
    assert d["layers"] == 35 and d["turns_per_layer"] == [100, 99, 2, 1]
    assert d["max_layers"] == 38 and d["winding_height_mm"] < d["flange_height_mm"]
    assert tuple(d["fiber"]) == FIBER_KEYS and abs(d["fiber"]["turns_vs_budget_pct"]) < 0.5
    for r in d["placement"].values():
        assert tuple(r["fiber"]) == FIBER_KEYS
        assert r["fiber"]["wound_m"] <= d["fiber"]["length_m"] - 2 * d["fiber"]["lead_length_m"]
    assert d["configurations"] == ["a", "d"]
    # 32 whole layers and 3 partial ones holding 4 turns: the partial layers add height, not fill
    assert 0.82 < d["fill_factor"] < 0.9069
    assert d["placement"]["adaptive"]["defects_total"] == 0
    assert d["placement"]["fixed"]["defects_total"] > 0
    assert sum(d["fiber_per_layer_m"]) + d["transitions_m"] + sum(d["leads_m"].values()) == pytest.approx(1000.0)
    assert "strategic-1km-quadrupole" in cli("coil", "design", STRATEGIC).out


def test_thermal_json_compare(cli):
    res = cli("coil", "thermal", STRATEGIC, "--json", "--compare", "--rate", "2", "--field", "1e-3 * x / W")
    assert res.code == 0, res.err
    d = res.json()
    assert d["rate_k_per_min"] == 2.0
    assert d["fields"] == ["radial", "axial", "one-sided", "user1"]
    names = [p["pattern"] for p in d["patterns"]]
    assert names == ["quadrupole", "orthocyclic", "dipole", "octupole", "reverse-octupole"]
    one = cli("coil", "thermal", STRATEGIC, "--json", "--rate", "1").json()
    q2 = d["patterns"][0]["results"]["radial"]["rate_error_dph"]
    q1 = one["patterns"][0]["results"]["radial"]["rate_error_dph"]
    assert q2 == pytest.approx(2 * q1, rel=1e-12)  # linear in the field amplitude


def test_place_json(cli):
    d = cli("coil", "place", TACTICAL, "--json", "--variation", "0").json()
    assert d["variation_pct"] == 0
    for r in d["results"].values():
        assert r["defects_total"] == 0 and r["turns"] == r["plan_turns"]


def test_render_svg_and_png(cli, tmp_path):
    svg, png = tmp_path / "c.svg", tmp_path / "c.png"
    res = cli("coil", "render", STRATEGIC, "--out", svg, "--out", png, "--layers", "1:8", "--turns", "1:20",
              "--number", "midpoint", "--json")
    assert res.code == 0, res.err
    info = res.json()
    assert info["turns_drawn"] == 8 * 20 - 4 and info["numbers_drawn"] == info["turns_drawn"]
    assert svg.read_text().lstrip().startswith("<?xml") and png.read_bytes()[:4] == b"\x89PNG"
    for colour in ("shupe", "defects"):
        out = tmp_path / f"{colour}.png"
        assert cli("coil", "render", TACTICAL, "--out", out, "--color", colour).code == 0
        assert out.stat().st_size > 1000


def edit(data, dotted, value):
    data = copy.deepcopy(data)
    section, key = dotted.split(".")
    data[section][key] = value
    return data


BAD = [
    ("mandrel.width_mm", 0.3, "mandrel.width_mm: 0.3 mm is smaller than two fibers"),
    ("fiber.length_m", 5000.0, "fiber.length_m: fiber too long for the flanges"),
    ("winding.pattern", "ABXA", "winding.pattern: unknown pattern letter 'X' at position 3"),
    ("winding.layers", 6, "fiber.length_m: 25 m fills 13 layers of the quadrupole pattern, more than winding.layers = 6"),
    ("fiber.diameter_tolerance_pct", -1.0, "fiber.diameter_tolerance_pct: Input should be greater than or equal to 0"),
    ("winding.jog_zone_deg", 50.0, "winding.jog_zone_deg: Input should be less than or equal to 40"),
    ("mandrel.colour", "red", "mandrel.colour: unknown key"),
    ("fiber.length_m", "long", "fiber.length_m: Input should be a valid number"),
]


@pytest.mark.parametrize("key, value, message", BAD)
@pytest.mark.parametrize("command", ["design", "plan", "thermal", "render"])
def test_bad_input_is_one_line_naming_the_key(cli, write_spec, key, value, message, command):
    path = write_spec(edit(small_spec_dict(), key, value))
    res = cli("coil", command, path, "--json")
    assert res.code == 2
    assert "Traceback" not in res.err and res.out == ""
    lines = res.err.strip().splitlines()
    assert len(lines) == 1 and str(path) in lines[0] and message in lines[0], lines


def test_bad_options(cli):
    assert "--pattern: unknown pattern letter 'Q'" in cli("coil", "plan", STRATEGIC, "--pattern", "ABQA").err
    assert cli("coil", "thermal", STRATEGIC, "--field", "os.system('x')").code == 2
    assert "--rate: must be > 0" in cli("coil", "thermal", STRATEGIC, "--rate", "0").err
    assert "--out" in cli("coil", "render", STRATEGIC, "--out", "x.pdf").err
    assert "--layers" in cli("coil", "render", STRATEGIC, "--layers", "5:2").err
    assert cli("coil", "plan", "/nonexistent.toml").code == 2
    assert cli("coil", "place", STRATEGIC, "--strategy", "magic").code == 2


def test_examples_are_valid_toml_with_the_documented_keys():
    for path in (STRATEGIC, TACTICAL):
        data = tomllib.loads(path.read_text())
        assert {"fiber", "mandrel", "winding"} <= set(data)
    assert json.dumps(small_spec_dict())


def test_thermal_plot_and_design_lead_exits(cli, tmp_path):
    out = tmp_path / "thermal.png"
    assert cli("coil", "thermal", TACTICAL, "--compare", "--plot", out).code == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    assert "--plot" in cli("coil", "thermal", TACTICAL, "--plot", tmp_path / "x.txt").err
    d = cli("coil", "design", STRATEGIC, "--json").json()
    # the quadrupole's whole layers end with 31 (B) and 32 (A) at flange 0; then A winds 2 turns
    # on layer 33 from flange 0 and leaves at the second, B 1 turn on 34 and 1 on 35 in the pocket
    assert d["lead_exits"]["A"] == {"layer": 33, "flange": None, "x_m": pytest.approx(1.5 * 165e-6)}
    assert d["lead_exits"]["B"] == {"layer": 35, "flange": "x=0", "x_m": pytest.approx(0.5 * 165e-6)}
    single = cli("coil", "design", TACTICAL, "--json", "--pattern", "orthocyclic").json()
    # the lead and half the less-than-a-turn rest at each end
    ends = single["leads_m"]
    assert ends["end1_inner"] == pytest.approx(ends["end2_outer"]) and 0.5 <= ends["end1_inner"] < 0.5 + 0.08
    assert set(single["lead_exits"]) == {"end1_inner", "end2_outer"}


def test_place_options(cli):
    d = cli("coil", "place", TACTICAL, "--json", "--strategy", "fixed", "--seed", "4", "--correlation-length", "20").json()
    assert set(d["results"]) == {"fixed"}
    r = d["results"]["fixed"]
    assert r["seed"] == 4 and r["correlation_length_m"] == 20
    assert r["defects_total"] == sum(r["defects_by_kind"].values())
    assert cli("coil", "place", TACTICAL, "--variation", "40").code == 2
    assert cli("coil", "place", TACTICAL, "--correlation-length", "0").code == 2

"""Compiling a wind plan into a program: readable, checks clean, and winds the plan exactly."""

from __future__ import annotations

import json
import math
from pathlib import Path
from types import SimpleNamespace

import pytest

from fogwind.errors import InputError
from fogwind.program.checker import check_program, check_text
from fogwind.program.compile import WindingParameters, compile_plan, layer_commands, spool_of

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE_SPEC = ROOT / "examples" / "strategic_quadrupole.toml"
EXAMPLE_PROGRAM = ROOT / "examples" / "strategic_quadrupole.wind"


def _layer(index, half, config, direction, turns, r, s0, s1):
    return SimpleNamespace(index=index, half=half, configuration=config, direction=direction, turns=turns,
                           radius_m=r, s_start_m=s0, s_end_m=s1)


def _dipole():
    return SimpleNamespace(fiber_length_m=2.0, layers=[
        _layer(1, "A", "a", "+x", 3, 0.05, 0.0, -0.94), _layer(2, "B", "d", "+x", 3, 0.05, 0.0, 0.94),
        _layer(3, "A", "a", "-x", 2, 0.0501, -0.94, -1.0)])


def test_layers_swaps_and_parameters_in_order():
    text = compile_plan(_dipole(), WindingParameters(speed_dps=60, tension_g=4.5))
    lines = [l for l in text.splitlines() if l and not l.startswith("#")]
    assert lines[:6] == ["speed 60 dps", "slow_speed 60 dps", "accel 480 deg/s2", "jog_zone 25 deg",
                         "set_tension A 4.5 g", "set_tension B 4.5 g"]
    body = [l.split()[0] if not l.startswith("call") else l for l in lines[6:]]
    assert body == ["call start active=A", "layer", "checkpoint", "call first_swap from=A to=B", "layer",
                    "checkpoint", "call swap from=B to=A", "layer", "checkpoint", "call finish active=A riding=B"]
    checked = check_text(text, "d.wind", machine=None)  # the order of commands, not the machine
    assert checked.ok, checked.diagnostics
    layers = layer_commands(checked.steps)
    assert [(l["index"], l["unit"], l["direction"], l["turns"]) for l in layers] == [
        (1, "A", 1, 3), (2, "B", 1, 3), (3, "A", -1, 2)]
    assert layers[2]["radius"] == pytest.approx(0.0501) and layers[1]["s_end"] == pytest.approx(0.94)


def test_bad_plans_are_refused_with_a_reason():
    with pytest.raises(InputError, match="no layers"):
        compile_plan(SimpleNamespace(fiber_length_m=1.0, layers=[]))
    with pytest.raises(InputError, match="layer 1: half 'C'"):
        compile_plan(SimpleNamespace(fiber_length_m=1.0, layers=[_layer(1, "C", "a", "+x", 1, 0.05, 0, -1)]))
    with pytest.raises(InputError, match="direction 'up'"):
        compile_plan(SimpleNamespace(fiber_length_m=1.0, layers=[_layer(1, "A", "a", "up", 1, 0.05, 0, -1)]))


coil_plan = pytest.importorskip("fogwind.coil.plan")
coil_spec = pytest.importorskip("fogwind.coil.spec")


def test_example_quadrupole_round_trips_to_0p1_um():
    plan = coil_plan.build_plan(coil_spec.load_spec(EXAMPLE_SPEC))
    checked = check_text(compile_plan(plan), "q.wind", machine=None)  # the round trip, not the machine
    assert checked.ok, checked.diagnostics[:3]
    layers = layer_commands(checked.steps)
    assert len(layers) == len(plan.layers)
    for seg, cmd in zip(plan.layers, layers):
        assert (cmd["index"], cmd["unit"], cmd["configuration"], cmd["turns"]) == (
            seg.index, seg.half, seg.configuration, seg.turns)
        assert cmd["direction"] == (1 if seg.direction == "+x" else -1)
        for key in ("radius", "s_start", "s_end"):
            assert cmd[key] == pytest.approx(getattr(seg, key + "_m"), abs=1e-7)
        x0, x1 = seg.x_start_m, seg.x_end_m
        if seg.turns == 1:  # a one-turn partial layer (the example's 34 and 35) has no pitch
            assert "pitch" not in cmd or cmd["pitch"] is None
        else:
            assert cmd["pitch"] * (seg.turns - 1) == pytest.approx(abs(x1 - x0), abs=1e-7 * seg.turns)
    swap_calls = {s.stack[0] for s in checked.steps if s.pos.file.endswith("swap.wind")}
    assert len(swap_calls) == len(plan.swaps)


def test_shipped_example_program_is_the_compiled_plan():
    spec = coil_spec.load_spec(EXAMPLE_SPEC)
    plan = coil_plan.build_plan(spec)
    shipped = check_program(EXAMPLE_PROGRAM)
    assert shipped.ok
    # as `fogwind program` compiles it: on the spec's spool (its width gives each layer's x_start)
    fresh = check_text(compile_plan(plan, spool=spool_of(plan, spec)), "q.wind")
    assert layer_commands(shipped.steps) == layer_commands(fresh.steps), (
        "examples/strategic_quadrupole.wind is stale: regenerate it with "
        "`fogwind program examples/strategic_quadrupole.toml --out examples/strategic_quadrupole.wind`")


def test_program_cli(cli, tmp_path):
    out = tmp_path / "q.wind"
    res = cli("program", EXAMPLE_SPEC, "--out", out, "--json", "--tension", "5")
    assert res.code == 0, res.err
    data = res.json()
    # 32 whole layers and the partial period A 2 turns, B 1 + 1 turn: one swap more
    assert data["program"] == str(out) and data["layers"] == 35 and data["swaps"] == 17
    assert "set_tension A 5 g" in out.read_text() and data["text"] == out.read_text()
    plan_json = tmp_path / "plan.json"  # the schema of `fogwind coil plan --json`
    plan_json.write_text(json.dumps(coil_plan.build_plan(coil_spec.load_spec(EXAMPLE_SPEC)).to_json()))
    res = cli("program", plan_json)
    assert res.code == 0 and res.out.count("\nlayer index=") == 35
    bad = tmp_path / "bad.json"
    bad.write_text("{\"fiber_length_m\": 1, \"layers\": [{}]}")
    res = cli("program", bad)
    assert res.code == 2 and "layers[0]: missing key" in res.err


def test_compiled_program_mounts_the_coils_spool_at_the_thesis_speed(cli, tmp_path):
    """The spec's mandrel becomes the program's ``spool``; the thesis machine holds the
    thesis's 90 dps and the shaft's 480 deg/s2 on it, so no limit comment; a speed above the
    shaft's own limit is refused naming the option and that limit."""
    plan = coil_plan.build_plan(coil_spec.load_spec(EXAMPLE_SPEC))
    out = tmp_path / "q.wind"
    assert cli("program", EXAMPLE_SPEC, "--out", out).code == 0
    lines = out.read_text().splitlines()
    assert "spool radius=47.5 mm flange=5.5 mm width=16.53 mm" in lines
    assert lines.index("spool radius=47.5 mm flange=5.5 mm width=16.53 mm") < lines.index("call start active=A")
    assert {"speed 90 dps", "slow_speed 60 dps", "accel 480 deg/s2"} <= set(lines)
    assert not any(l.startswith(("# speed:", "# accel:")) for l in lines)
    res = cli("program", EXAMPLE_SPEC, "--speed", "350")
    assert res.code == 2 and res.err.strip() == ("fogwind: error: --speed 350 dps: above 300 dps, the main "
                                                 "shaft's own limit (300 dps); wind at 300 dps or less")
    res = cli("program", EXAMPLE_SPEC, "--speed", "30")          # slower: as asked, the slow zone no faster
    assert res.code == 0 and {"speed 30 dps", "slow_speed 30 dps"} <= set(res.out.splitlines())
    # a plan without its spec: the spool at the innermost layer's radius, the machine's flange
    plan_json = tmp_path / "plan.json"
    plan_json.write_text(json.dumps(plan.to_json()))
    res = cli("program", plan_json)
    assert res.code == 0 and f"spool radius={plan.layers[0].radius_m * 1e3:.4f} mm" in res.out.splitlines()


def test_a_machine_that_holds_less_sets_the_programs_speed_and_acceleration_and_says_why():
    """On a machine whose unit model holds less (the rotational reading of the pulley drag,
    2e-4 N m s: 31.6 mm/s of fiber; a loop 1 ten times weaker) the speed is the drag's limit at
    the outer layer (rounded down) and the acceleration the loops' limit there, each explained
    in a comment, and a faster requested speed is refused with the drag's reason."""
    from fogwind.machine.envelope import machine_envelope
    from fogwind.program.compile import envelope_speed_limit, winding_speed
    from fogwind.tension.unit_model import load_unit_model

    plan = coil_plan.build_plan(coil_spec.load_spec(EXAMPLE_SPEC))
    outer = max(plan.layers, key=lambda l: l.radius_m)
    thesis = load_unit_model()
    loop1 = thesis.controller.loop1
    model = load_unit_model(overrides={"plant": {"B_rd": 2e-4}, "controller": {"loop1": {
        "kp": 0.1 * loop1.kp, "ki": 0.1 * loop1.ki, "kd": 0.1 * loop1.kd}}})
    machine = machine_envelope(unit_model=model)
    limit = envelope_speed_limit(plan, 6.0, machine)
    assert limit.layer == outer.index and not limit.by_shaft
    assert limit.speed_dps == math.floor(machine.max_speed_dps(outer.radius_m, 6.0))
    assert 34.0 <= limit.speed_dps < 35.0          # 31.6 mm/s on the 52.4 mm outer layer
    assert limit.accel_dps2 == math.floor(machine.max_accel_dps2(outer.radius_m, limit.speed_dps, 6.0)) < 480.0
    v = winding_speed(None, limit)
    assert v == limit.speed_dps
    text = compile_plan(plan, WindingParameters(speed_dps=v, slow_speed_dps=v, accel_dps2=limit.accel_dps2),
                        speed_limit=limit)
    lines = text.splitlines()
    assert f"speed {v:g} dps" in lines and f"accel {limit.accel_dps2:g} deg/s2" in lines
    assert any(l.startswith(f"# speed: {v:g} dps") and f"layer {outer.index}" in l and "pulley drag" in l
               for l in lines)
    assert any(l.startswith(f"# accel: {limit.accel_dps2:g} deg/s2") and "tension loops" in l for l in lines)
    with pytest.raises(InputError, match=rf"^--speed 90 dps: above {v:g} dps, the fastest the machine holds at "
                                         rf"layer {outer.index} .*pulley drag .*\(or raise the tension set point\)$"):
        winding_speed(90.0, limit)
    assert envelope_speed_limit(plan, 10.0, machine).speed_dps > v   # more tension, more room


def test_a_small_coil_keeps_the_thesis_speed(cli, tmp_path):
    """Where the radius allows it (a 12 mm mandrel: limit about 135 dps) the program winds at 90 dps."""
    text = EXAMPLE_SPEC.read_text().replace("inner_diameter_mm = 95.0", "inner_diameter_mm = 24.0").replace(
        "length_m = 1000.0", "length_m = 40.0")
    spec = tmp_path / "tiny.toml"
    spec.write_text(text)
    res = cli("program", spec)
    assert res.code == 0, res.err
    lines = res.out.splitlines()
    assert "spool radius=12 mm flange=5.5 mm width=16.53 mm" in lines and "speed 90 dps" in lines and "# speed:" not in res.out

"""The twin winds between the coil's flanges: the spec's width reaches the twin, every
layer runs from the flange on its start side to the other, the guide wheel keeps its
geometric clearance to the flanges (and is refused where it does not fit), and the 5 km
example's program runs on the twin's dry run (a few of its layers, inner and outer)."""

from __future__ import annotations

import math
import re
from pathlib import Path
from types import SimpleNamespace

import pytest

twin_module = pytest.importorskip("fogwind.machine.twin")

from fogwind.coil import plan as coil_plan  # noqa: E402
from fogwind.coil import spec as coil_spec  # noqa: E402
from fogwind.machine.geometry import TOUCH_TOL_M  # noqa: E402
from fogwind.machine.interlocks import path_clearance  # noqa: E402
from fogwind.program.checker import check_text  # noqa: E402
from fogwind.program.compile import Spool, WindingParameters, compile_plan, spool_of  # noqa: E402
from fogwind.program.interpreter import Interpreter  # noqa: E402
from fogwind.program.machine_link import MachineLink  # noqa: E402

from tests.program.test_twin import PITCH_M, small_quadrupole  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SPEC_5KM = ROOT / "examples" / "strategic_5km_quadrupole.toml"
SLOW = WindingParameters(speed_dps=35, accel_dps2=150)


def _run(text: str):
    checked = check_text(text, "t.wind")
    assert checked.ok, [str(d) for d in checked.diagnostics]
    twin = twin_module.Twin(tension_model="equilibrium")
    result = Interpreter(checked, MachineLink(twin), continue_on_refusal=False).run()
    return result, twin


def _layer_lines(text: str) -> list[dict[str, float]]:
    """direction, turns, pitch [mm], x_start [mm] of every ``layer`` line."""
    out = []
    for line in text.splitlines():
        if line.startswith("layer "):
            kv = dict(re.findall(r"(\w+)=([-+\w.]+)", line))
            out.append({"direction": int(kv["direction"]), "turns": int(kv["turns"]),
                        "pitch": float(kv["pitch"]), "x_start": float(kv["x_start"])})
    return out


def _wheel_keep(twin) -> float:
    """How far the guide wheel's centre stays from a flange face below the flange tops [m]:
    its half thickness + the path checker's clearance of the carried unit's parts (+ the
    touch tolerance), recomputed here from the geometry."""
    parts = twin.shape.boxes({"x": 0.0, "y": 0.0, "z": 0.0, "a": 0.0, "b": 0.0}, with_unit=True)
    keep = twin.shape.wheel_half_length + path_clearance(parts) + TOUCH_TOL_M
    assert keep == pytest.approx(twin.wheel_keep()) and 1.5e-3 < keep < 2e-3   # 1 mm + ~0.72 mm
    return keep


def _on_flanges(plan, d: float = 165e-6):
    """``plan`` with every turn centre half a fiber ``d`` [m] in from flange 0's face."""
    for layer in plan.layers:
        layer.x_start_m += 0.5 * d
        layer.x_end_m += 0.5 * d
    return plan


def _winds(twin) -> list[dict]:
    return [e for e in twin.sink.events if e["kind"] == "wind"]


def test_the_specs_width_reaches_the_twin_and_places_its_flanges():
    spec = coil_spec.load_spec(SPEC_5KM)
    plan = coil_plan.build_plan(spec)
    text = compile_plan(plan, SLOW, spool=spool_of(plan, spec))
    assert "spool radius=37.25 mm flange=14 mm width=24.995 mm" in text.splitlines()
    head = "\n".join(l for l in text.splitlines() if l.startswith("spool ")) + "\n"
    result, twin = _run(head)
    assert result.outcome == "completed"
    assert twin.shaft.half_width == pytest.approx(0.0124975)
    assert twin.shaft.flange_radius == pytest.approx(0.05125)
    boxes = {b.name: b for b in twin.obstacles()}
    f1, f2 = boxes["flange 1"], boxes["flange 2"]
    assert f1.center[0] + f1.half[0] == pytest.approx(-0.0124975)   # flange 1's face
    assert f2.center[0] - f2.half[0] == pytest.approx(0.0124975)    # flange 2's face
    assert f1.half[1] == f2.half[1] == pytest.approx(0.05125)
    (event,) = [e for e in twin.sink.events if e["kind"] == "spool"]
    assert event["width_mm"] == pytest.approx(24.995) and event["half_width_mm"] == pytest.approx(12.4975)


def test_a_layer_runs_from_its_start_flange_to_the_other():
    """Flanges lower than the wheel's gap: the wheel passes over them and lays every turn
    where the plan puts it, first turn against the start flange, last against the other."""
    plan = _on_flanges(small_quadrupole(turns=6))
    width = 5 * PITCH_M + 165e-6   # the turns' centres span 5 pitches; half a fiber each side
    text = compile_plan(plan, SLOW, spool=Spool(0.0475, 0.003, width_m=width))
    result, twin = _run(text)
    assert result.outcome == "completed", [str(d) for d in result.diagnostics]
    hw = 0.5 * width * 1e3
    winds = _winds(twin)
    assert len(winds) == 4
    for line, wind in zip(_layer_lines(text), winds):
        start_face = -hw if line["direction"] > 0 else hw
        assert wind["x_start_mm"] == pytest.approx(line["x_start"]) == pytest.approx(
            start_face + line["direction"] * 0.0825, abs=1e-9)
        assert wind["x_end_mm"] == pytest.approx(-start_face - line["direction"] * 0.0825, abs=1e-9)
        assert wind["lead_mm"] == 0.0
    assert [l["direction"] for l in _layer_lines(text)] == [1, 1, -1, -1]   # ABBA: each half reverses
    assert twin.axes["x"].position == pytest.approx(winds[-1]["x_end_mm"] * 1e-3, abs=1e-6)


def test_below_the_flange_tops_the_wheel_stops_its_clearance_from_each_flange():
    """Flanges above the wheel's tip: the wheel traverses from its reach at the start flange
    to its reach at the other; the free span bridges the lead to the turn at the flange."""
    plan = _on_flanges(small_quadrupole(turns=40))
    width = 39 * PITCH_M + 165e-6
    text = compile_plan(plan, SLOW, spool=Spool(0.0475, 0.014, width_m=width))
    result, twin = _run(text)
    assert result.outcome == "completed", [str(d) for d in result.diagnostics]
    keep = _wheel_keep(twin) * 1e3
    hw = 0.5 * width * 1e3
    for line, wind in zip(_layer_lines(text), _winds(twin)):
        d = line["direction"]
        assert wind["x_start_mm"] == pytest.approx(-d * (hw - keep), abs=2e-6)
        assert wind["x_end_mm"] == pytest.approx(d * (hw - keep), abs=2e-6)
        assert wind["lead_mm"] == pytest.approx(keep - 0.0825, abs=1e-6)
        assert wind["fleet_angle_deg"] == pytest.approx(math.degrees(math.atan2(keep - 0.0825, 5.0)), abs=1e-6)


@pytest.mark.parametrize("fits", [False, True])
def test_a_spool_too_narrow_for_the_guide_wheel_is_refused(fits):
    """Width below twice the wheel's clearance (half thickness + path clearance) with flanges
    above its tip: refused at the ``spool`` line naming the wheel, nothing moved; just wider
    than that it winds."""
    probe = twin_module.Twin()
    keep = _wheel_keep(probe)
    width = 2 * keep * (1.05 if fits else 0.95)
    plan = small_quadrupole(turns=2)
    text = compile_plan(plan, SLOW, spool=Spool(0.0475, 0.014, width_m=width))
    result, twin = _run(text)
    if fits:
        assert result.outcome == "completed", [str(d) for d in result.diagnostics]
        return
    assert result.outcome == "refused"
    (diag,) = result.diagnostics
    line = text.splitlines().index(next(l for l in text.splitlines() if l.startswith("spool "))) + 1
    msg = str(diag)
    assert msg.startswith(f"t.wind:{line}:1: spool: refused: spool hub 47.5 mm flange 14 mm width "
                          f"{width * 1e3:g} mm: the guide wheel cannot reach between the flanges: at r = 47.500 mm "
                          "its tip is 9.00 mm below the flange tops")
    assert f"its centre must keep {keep * 1e3:.2f} mm" in msg and f"only {width * 1e3:g} mm apart" in msg
    assert twin.shaft.angle == 0.0 and twin.shaft.half_width == pytest.approx(twin.p.shaft.spool_half_width_mm * 1e-3)


def test_turns_beyond_a_flange_are_refused():
    plan = small_quadrupole(turns=10)
    text = compile_plan(plan, SLOW, spool=Spool(0.0475, 0.003, width_m=5 * PITCH_M))  # 9 pitches do not fit
    result, twin = _run(text)
    assert result.outcome == "refused"
    assert "lies beyond flange" in str(result.diagnostics[0]) and twin.shaft.angle == 0.0


def _wind_5km_layers(first: int, last: int):
    """Layers ``first..last`` of the 5 km example's program on the twin, as a run resumed
    after layer ``first - 1`` would wind them (its spool mounted, the coil built so far)."""
    spec = coil_spec.load_spec(SPEC_5KM)
    plan = coil_plan.build_plan(spec)
    some = SimpleNamespace(fiber_length_m=plan.fiber_length_m,
                           layers=[l for l in plan.layers if first <= l.index <= last])
    spool = spool_of(plan, spec)
    text = compile_plan(some, WindingParameters(speed_dps=27, accel_dps2=150), spool=spool)
    checked = check_text(text, "t.wind")
    assert checked.ok, [str(d) for d in checked.diagnostics]
    twin = twin_module.Twin(tension_model="equilibrium")
    link = MachineLink(twin)
    twin.load_spool(spool.radius_m * 1e3, spool.flange_m * 1e3, spool.width_m * 1e3)
    r1 = plan.layers[0].radius_m
    if first > 1:
        before = plan.layers[first - 2]
        link.first_radius_m, link.last_radius_m = r1, before.radius_m
        twin.set_coil_build((before.radius_m - r1 + (before.radius_m - plan.layers[first - 3].radius_m)) * 1e3)
    result = Interpreter(checked, link).run()
    assert result.outcome == "completed", [str(d) for d in result.diagnostics]
    return some.layers, _winds(twin)


@pytest.mark.parametrize("first,last", [(1, 4), (84, 89)])
def test_the_5km_example_winds_inner_and_outer_layers_on_the_dry_run(first, last):
    """Layers 1-4 (the wheel below the 14 mm flanges) and 84-89 (it passes over them; from
    layer 85 on the twin used to refuse): no refusals; every layer goes flange to flange."""
    layers, winds = _wind_5km_layers(first, last)
    assert len(winds) == len(layers)
    hw = 12.4975
    for layer, wind in zip(layers, winds):
        d = 1 if layer.direction == "+x" else -1
        assert d * (wind["x_end_mm"] - wind["x_start_mm"]) > 2 * hw - 4.0   # flange to flange
        turn_first = layer.x_start_m * 1e3 - hw
        turn_last = layer.x_end_m * 1e3 - hw
        assert wind["lead_mm"] == pytest.approx(max(abs(wind["x_start_mm"] - turn_first),
                                                    abs(wind["x_end_mm"] - turn_last)), abs=1e-6)
    leads = [w["lead_mm"] for w in winds]
    if first == 1:
        assert min(leads) > 1.0   # inner layers: the wheel stops its clearance short of the flange
    else:
        assert leads[-4:] == [0.0] * 4   # outer layers: it passes over the flanges

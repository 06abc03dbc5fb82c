"""Wind plan: continuity, configurations, crossovers, fiber accounting, schema, refusals."""

import json
import math
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind.coil.plan import LAYER_KEYS, WindPlan, build_plan
from fogwind.coil.spec import load_spec
from fogwind.errors import InputError

from coilspecs import STRATEGIC, small_spec


@pytest.fixture(scope="module")
def strategic_plan():
    return build_plan(load_spec(STRATEGIC))


def check_continuity(plan, spec):
    """Each half is one line: a layer starts at the flange where the half's last one ended,
    its fiber range continues the half's (plus the climb), and directions alternate."""
    last = {}
    for seg in plan.layers:
        prev = last.get(seg.half)
        if prev is None:
            assert seg.start_flange == "x=0"
            if not plan.single_ended:
                assert seg.s_start_m == pytest.approx(math.copysign(seg.radius_m - plan.layers[0].radius_m, seg.s_end_m), abs=1e-12)
        else:
            assert seg.start_flange == prev.end_flange
            climb = seg.radius_m - prev.radius_m
            assert abs(seg.s_start_m - prev.s_end_m) == pytest.approx(climb, abs=1e-12)
        last[seg.half] = seg
    sl = plan.layer_slices()
    for seg in plan.layers:
        x = plan.turns.x_m[sl[seg.index]]
        s = plan.turns.s_m[sl[seg.index]]
        step = np.diff(x)
        assert np.all(step > 0) if seg.direction == "+x" else np.all(step < 0)
        # |s| grows along the winding within the layer; every turn has the sign of its half
        grow = np.diff(s) * (1 if seg.half == "B" or plan.single_ended else -1)
        assert np.all(grow > 0)
        if not plan.single_ended:
            assert np.all(np.sign(s) == (1 if seg.half == "B" else -1))


def test_quadrupole_plan_layers_configurations_and_swaps(strategic_plan):
    p = strategic_plan
    assert p.layer_string == "ABBA" * 8
    assert {seg.configuration for seg in p.layers if seg.half == "A"} == {"a"}
    assert {seg.configuration for seg in p.layers if seg.half == "B"} == {"d"}
    assert [seg.direction for seg in p.layers[:8]] == ["+x", "+x", "-x", "-x", "+x", "+x", "-x", "-x"]
    assert len(p.swaps) == 16  # A->B after 1, B->A after 3, ... (32 layers, 8 periods, 2 per period)
    assert p.swaps[0].after_layer == 1 and p.swaps[0].to_half == "B"
    check_continuity(p, None)


def test_crossovers_at_the_flanges(strategic_plan):
    c = strategic_plan.crossovers
    assert (c[0].layer, c[0].half, c[0].flange, c[0].over_layers) == (2, "B", "x=0", (1,))
    assert (c[1].layer, c[1].half, c[1].flange, c[1].over_layers) == (4, "A", "x=W", (2, 3))
    assert (c[2].layer, c[2].half, c[2].flange, c[2].over_layers) == (6, "B", "x=0", (4, 5))
    pitch = math.sqrt(3) / 2 * 165e-6
    assert c[1].climb_m == pytest.approx(3 * pitch)


@pytest.mark.parametrize("pattern", ["dipole", "quadrupole", "octupole", "reverse-octupole", "orthocyclic", "helical", "ABABBABA"])
def test_continuity_and_fiber_accounting(pattern):
    spec = load_spec(STRATEGIC).with_pattern(pattern)
    plan = build_plan(spec)
    check_continuity(plan, spec)
    leads = plan.leads_m()
    assert all(v >= spec.fiber.lead_length_m - 1e-9 for v in leads.values())
    # fiber conservation: turns + climbs + leads = fiber length
    turns = float(np.sum(plan.turns.length_m))
    transitions = 0.0
    last_r = {}
    for seg in plan.layers:
        transitions += seg.radius_m - last_r.get(seg.half, plan.layers[0].radius_m)
        last_r[seg.half] = seg.radius_m
    assert turns + transitions + sum(leads.values()) == pytest.approx(spec.fiber.length_m, rel=1e-12)
    assert transitions > 0
    # each half's turns lie within its share of the fiber
    assert np.all(np.abs(plan.turns.s_m) < spec.fiber.length_m / 2)


def test_layer_turn_counts_follow_the_geometry(strategic_plan):
    assert [seg.turns for seg in strategic_plan.layers[:4]] == [100, 99, 100, 99]
    assert strategic_plan.total_turns == 16 * 199


def test_schema_is_exact_and_round_trips(strategic_plan):
    data = json.loads(json.dumps(strategic_plan.to_json(turns=True)))
    assert set(data) == {"fiber_length_m", "layers", "turns"}
    assert all(tuple(layer) == LAYER_KEYS for layer in data["layers"])
    assert all(set(t) == {"layer", "x_m", "r_m", "s_m"} for t in data["turns"])
    back = WindPlan.from_json(data)
    assert back.layers == strategic_plan.layers  # x_start_m/x_end_m come back from the turns
    assert strategic_plan.layers[2].x_start_m > strategic_plan.layers[2].x_end_m  # layer 3 runs -x
    for name in ("layer", "x_m", "r_m", "s_m", "length_m"):
        np.testing.assert_allclose(getattr(back.turns, name), getattr(strategic_plan.turns, name), rtol=1e-12)
    assert back.to_json(turns=True) == data
    assert back.crossovers == strategic_plan.crossovers and back.swaps == strategic_plan.swaps
    assert set(strategic_plan.to_json()) == {"fiber_length_m", "layers"}


def test_without_turns_the_axial_ends_are_unknown(strategic_plan):
    back = WindPlan.from_json(strategic_plan.to_json())
    assert math.isnan(back.layers[0].x_start_m)
    assert [l.to_json() for l in back.layers] == [l.to_json() for l in strategic_plan.layers]


def test_from_json_names_missing_keys(strategic_plan):
    with pytest.raises(InputError, match=r"layers\[0\]: missing key\(s\) turns"):
        WindPlan.from_json({"fiber_length_m": 1.0, "layers": [{k: 1 for k in LAYER_KEYS if k != "turns"}]})
    data = strategic_plan.to_json(turns=True)
    with pytest.raises(InputError, match="missing key 'fiber_length_m'"):
        WindPlan.from_json({"layers": data["layers"]})
    broken = {**data, "turns": [{**data["turns"][0], "layer": 99}] + data["turns"][1:]}
    with pytest.raises(InputError, match="layer 99 is not in layers"):
        WindPlan.from_json(broken)
    with pytest.raises(InputError, match="3183 turns listed"):
        WindPlan.from_json({**data, "turns": data["turns"][1:]})
    with pytest.raises(InputError, match="missing key 'x_m'"):
        WindPlan.from_json({**data, "turns": [{"layer": 1}]})


def test_refusals_name_the_key_and_the_fix():
    with pytest.raises(InputError, match=r"winding\.layers: 6 layers cannot be used by the quadrupole pattern.*use 4 or 8"):
        build_plan(small_spec(winding__layers=6))
    with pytest.raises(InputError, match=r"fiber\.length_m: fiber too long for the flanges.*shorten fiber\.length_m to"):
        build_plan(small_spec(fiber__length_m=2000.0))
    with pytest.raises(InputError, match=r"fiber\.length_m: .* too short for one period"):
        build_plan(small_spec(fiber__length_m=5.0))
    with pytest.raises(InputError, match=r"winding\.layers: 8 layers leave .* unwound"):
        build_plan(small_spec(winding__layers=8))
    with pytest.raises(InputError, match=r"fiber\.length_m: .* too short for winding\.layers = 16"):
        build_plan(small_spec(winding__layers=16))
    with pytest.raises(InputError, match=r"winding\.layers: 40 layers need"):
        build_plan(small_spec(winding__layers=40))


def test_explicit_layer_count_that_matches_the_fiber_is_used():
    auto = build_plan(small_spec())
    explicit = build_plan(small_spec(winding__layers=len(auto.layers)))
    assert explicit.layers == auto.layers


def test_cw_sense_uses_configurations_b_and_c():
    plan = build_plan(small_spec(winding__half_a_rotation="cw"))
    assert {seg.configuration for seg in plan.layers} == {"b", "c"}


def test_single_ended_plan_runs_from_end_one():
    spec = small_spec(winding__pattern="orthocyclic")
    plan = build_plan(spec)
    assert plan.single_ended and set(plan.layer_string) == {"A"}
    assert plan.layers[0].s_start_m == pytest.approx(-spec.fiber.length_m / 2 + spec.fiber.lead_length_m)
    assert np.all(np.diff(plan.turns.s_m) > 0)


@settings(max_examples=25, deadline=None)
@given(
    n_turns=st.integers(4, 40),
    layers_fit=st.integers(1, 5),
    pattern=st.sampled_from(["dipole", "quadrupole", "octupole", "orthocyclic", "helical"]),
)
def test_any_plan_is_continuous_and_within_the_fiber(n_turns, layers_fit, pattern):
    d = 200.0
    spec = small_spec(
        mandrel__width_mm=n_turns * d * 1e-3 + 0.01,
        mandrel__flange_height_mm=20.0,
        fiber__length_m=50.0 * layers_fit,
        winding__pattern=pattern,
    )
    try:
        plan = build_plan(spec)
    except InputError as exc:
        msg = str(exc)
        if "too long for the flanges" in msg:  # the suggested length must then be accepted
            m = re.search(r"shorten fiber\.length_m to ([0-9.]+) m \((\d+) layers\)", msg)
            fixed = small_spec(
                mandrel__width_mm=spec.mandrel.width_mm, mandrel__flange_height_mm=20.0,
                fiber__length_m=float(m.group(1)) + 0.05, winding__pattern=pattern,
            )
            assert len(build_plan(fixed).layers) == int(m.group(2))
        else:
            assert "too short for one period" in msg
        return
    check_continuity(plan, spec)
    assert len(plan.layers) % len(spec.pattern.period) == 0
    assert all(v >= spec.fiber.lead_length_m - 1e-9 for v in plan.leads_m().values())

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
    """Each half is one line: a layer starts where its half's fiber is (the midpoint at x = 0
    for the first layers, else within two diameters of the half's last turn: at the flange
    it reached, or over the edge of a partial layer), its fiber range continues the half's
    (plus the climb), and directions alternate."""
    last = {}
    d = spec.fiber_diameter_m if spec is not None else 165e-6
    for seg in plan.layers:
        prev = last.get(seg.half)
        if prev is None:
            assert seg.direction == "+x" and seg.x_start_m <= 1.5 * d
            if not plan.single_ended:
                assert seg.s_start_m == pytest.approx(math.copysign(seg.radius_m - plan.layers[0].radius_m, seg.s_end_m), abs=1e-12)
        else:
            assert seg.direction != prev.direction
            assert abs(seg.x_start_m - prev.x_end_m) <= 2.01 * d + 1e-12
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
    # 8 whole periods (32 layers), then the 0.9 m per half they leave: a partial period in the
    # pattern's order: A 2 turns on layer 33, B 1 turn over them (the groove between) and its
    # last turn back on layer 35 (over its own turn, in the flange pocket)
    assert p.layer_string == "ABBA" * 8 + "ABB"
    assert [seg.turns for seg in p.layers[32:]] == [2, 1, 1]
    assert {seg.configuration for seg in p.layers if seg.half == "A"} == {"a"}
    assert {seg.configuration for seg in p.layers if seg.half == "B"} == {"d"}
    assert [seg.direction for seg in p.layers[:8]] == ["+x", "+x", "-x", "-x", "+x", "+x", "-x", "-x"]
    assert len(p.swaps) == 17  # A->B after 1, B->A after 3, ... (2 per period), and A->B after 33
    assert p.swaps[0].after_layer == 1 and p.swaps[0].to_half == "B"
    check_continuity(p, load_spec(STRATEGIC))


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
    # what the leads hold beyond the minimum is less than a turn (plus its climb) per end
    assert all(v - spec.fiber.lead_length_m < 1.2 * plan.turns.length_m.max() for v in leads.values())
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
    assert strategic_plan.total_turns == 16 * 199 + 4


def test_schema_is_exact_and_round_trips(strategic_plan):
    data = json.loads(json.dumps(strategic_plan.to_json(turns=True)))
    assert set(data) == {"fiber_length_m", "layers", "fiber", "turns"}
    assert all(tuple(layer) == LAYER_KEYS for layer in data["layers"])
    assert all(set(t) == {"layer", "x_m", "r_m", "s_m"} for t in data["turns"])
    back = WindPlan.from_json(data)
    assert back.layers == strategic_plan.layers  # x_start_m/x_end_m come back from the turns
    assert strategic_plan.layers[2].x_start_m > strategic_plan.layers[2].x_end_m  # layer 3 runs -x
    for name in ("layer", "x_m", "r_m", "s_m", "length_m"):
        np.testing.assert_allclose(getattr(back.turns, name), getattr(strategic_plan.turns, name), rtol=1e-12)
    assert back.to_json(turns=True) == data
    assert back.crossovers == strategic_plan.crossovers and back.swaps == strategic_plan.swaps
    assert set(strategic_plan.to_json()) == {"fiber_length_m", "layers", "fiber"}
    assert back.lead_m == strategic_plan.lead_m == 1.0  # read back from "fiber"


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
    with pytest.raises(InputError, match="3187 turns listed"):
        WindPlan.from_json({**data, "turns": data["turns"][1:]})
    with pytest.raises(InputError, match="missing key 'x_m'"):
        WindPlan.from_json({**data, "turns": [{"layer": 1}]})


def test_refusals_name_the_key_and_the_fix():
    # the small coil's 25 m fill 13 layers (12 whole, A's last turn on the 13th); winding.layers must agree
    assert [seg.turns for seg in build_plan(small_spec()).layers][-2:] == [19, 1]
    with pytest.raises(InputError, match=r"fiber\.length_m: 25 m fills 13 layers of the quadrupole pattern, more than "
                                         r"winding\.layers = 6; fiber\.length_m = [0-9.]+ m fills 6 layers whole: "
                                         r"shorten fiber\.length_m, or use winding\.layers = 13"):
        build_plan(small_spec(winding__layers=6))
    # 15 layers end ..ABB: B has one layer more than A, so no fiber fills them whole with equal halves
    with pytest.raises(InputError, match=r"winding\.layers: 15 layers of the quadrupole pattern: fiber\.length_m = "
                                         r"[0-9.]+ to [0-9.]+ m gives 15 layers, but fiber\.length_m = 25 fills 13"):
        build_plan(small_spec(winding__layers=15))
    with pytest.raises(InputError, match=r"fiber\.length_m: fiber too long for the flanges.*shorten fiber\.length_m to"):
        build_plan(small_spec(fiber__length_m=2000.0))
    with pytest.raises(InputError, match=r"fiber\.length_m: 1\.05 m is too short to wind one turn of each half"):
        build_plan(small_spec(fiber__length_m=1.05))
    with pytest.raises(InputError, match=r"winding\.layers: 40 layers need"):
        build_plan(small_spec(winding__layers=40))
    # a dipole's B half is a turn per period short: no fiber fills 6 layers whole, a range gives 6
    with pytest.raises(InputError, match=r"fiber\.length_m = [0-9.]+ to [0-9.]+ m gives 6 layers"):
        build_plan(small_spec(winding__layers=6, winding__pattern="dipole"))


@pytest.mark.parametrize("pattern, layers", [("quadrupole", 6), ("quadrupole", 15), ("dipole", 6), ("octupole", 9)])
def test_the_lengths_a_refusal_suggests_are_accepted(pattern, layers):
    msg = str(pytest.raises(InputError, build_plan, small_spec(winding__layers=layers, winding__pattern=pattern)).value)
    whole = re.search(r"fiber\.length_m = ([0-9.]+) m fills \d+ layers whole", msg)
    lengths = [float(whole.group(1))] if whole else [
        float(v) for v in re.search(r"fiber\.length_m = ([0-9.]+) to ([0-9.]+) m gives", msg).groups()]
    for length in lengths:
        plan = build_plan(small_spec(fiber__length_m=length, winding__layers=layers, winding__pattern=pattern))
        assert len(plan.layers) == layers
        if whole:  # every layer whole, less than a turn left per spool
            assert all(seg.turns >= 19 for seg in plan.layers)
            assert max(plan.fiber_account().left_on_spools_m.values()) < plan.turns.length_m.max()


def test_a_fiber_shorter_than_one_period_winds_a_partial_period():
    plan = build_plan(small_spec(winding__pattern="reverse-octupole", fiber__length_m=15.0))
    assert plan.layer_string == "ABBABAABBAABABBA"[: len(plan.layers)] and len(plan.layers) < 16
    assert plan.fiber_account().turns_vs_budget_pct > -1.0  # 14 m, turns of 0.1 m: the rest is under a turn per half


def test_explicit_layer_count_that_matches_the_fiber_is_used():
    auto = build_plan(small_spec())
    explicit = build_plan(small_spec(winding__layers=len(auto.layers)))
    assert explicit.layers == auto.layers


def test_cw_sense_uses_configurations_b_and_c():
    plan = build_plan(small_spec(winding__half_a_rotation="cw"))
    assert {seg.configuration for seg in plan.layers} == {"b", "c"}


def test_single_ended_plan_runs_from_end_one_centred_on_the_wound_fiber():
    spec = small_spec(winding__pattern="orthocyclic")
    plan = build_plan(spec)
    assert plan.single_ended and set(plan.layer_string) == {"A"}
    wound = plan.wound_length_m("A")
    assert plan.layers[0].s_start_m == pytest.approx(-wound / 2, abs=1e-12)
    assert plan.layers[-1].s_end_m == pytest.approx(wound / 2, abs=1e-12)
    # both ends keep the lead; the less-than-a-turn rest is shared between them
    lead = spec.fiber.lead_length_m
    ends = plan.leads_m()
    assert ends["end1_inner"] == pytest.approx(ends["end2_outer"]) and ends["end1_inner"] >= lead
    assert 2 * (ends["end1_inner"] - lead) < plan.turns.length_m.max()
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
        assert "too long for the flanges" in msg  # the suggested length must then be accepted
        m = re.search(r"shorten fiber\.length_m to ([0-9.]+) m \((\d+) layers\)", msg)
        fixed = small_spec(
            mandrel__width_mm=spec.mandrel.width_mm, mandrel__flange_height_mm=20.0,
            fiber__length_m=float(m.group(1)), winding__pattern=pattern,
        )
        assert len(build_plan(fixed).layers) <= int(m.group(2))
        return
    check_continuity(plan, spec)
    assert all(v >= spec.fiber.lead_length_m - 1e-9 for v in plan.leads_m().values())

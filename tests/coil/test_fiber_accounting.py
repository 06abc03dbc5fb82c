"""Fiber accounting of wind plans: every pattern winds its fiber less the leads, s spans the wound fiber.

Issue 10 item 5. Property tests over patterns and coils (fiber diameter, length, width,
mandrel, lead, flange margin): the turns add up to L - 2 leads within 0.5 % on coils whose
halves hold at least 200 turns (every FOG coil: one turn is then at most 0.5 % of a half),
and on any coil each spool keeps less than two turns beyond its lead; s runs from -Lw/2 to
+Lw/2 of the wound fiber; both halves of a symmetric pattern wind equal lengths from the
midpoint (within a turn) in the pattern's layer order; partial layers lie on what they
need below; a coil the flanges cannot hold is refused naming fiber.length_m.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from fogwind.coil.accounting import FIBER_KEYS
from fogwind.coil.geometry import CoilGeometry
from fogwind.coil.layout import lay_out_layers
from fogwind.coil.plan import build_plan
from fogwind.coil.spec import spec_from_dict
from fogwind.errors import InputError

PATTERNS = ["orthocyclic", "helical", "dipole", "quadrupole", "octupole", "reverse-octupole", "ABABBABA", "AABB"]


def coil(pattern, d_um, turns, margin, inner_mm, length_m, lead_m, flange_mm=None, winding_type="orthocyclic"):
    """A coil spec; the flanges hold the fiber unless ``flange_mm`` is given."""
    width_mm = (turns + margin) * d_um * 1e-3
    if flange_mm is None:  # the fiber's layers at the loosest (helical) pitch, and room for rest layers
        layers = length_m / (turns * math.pi * inner_mm * 1e-3) + 24
        flange_mm = layers * d_um * 1e-3 * 1.2
    return spec_from_dict({
        "name": "prop",
        "fiber": {"diameter_um": d_um, "length_m": length_m, "lead_length_m": lead_m, "diameter_tolerance_pct": 0.0},
        "mandrel": {"inner_diameter_mm": inner_mm, "width_mm": width_mm, "flange_height_mm": flange_mm},
        "winding": {"pattern": pattern, "type": winding_type},
    }, "prop.toml")


coils = dict(
    pattern=st.sampled_from(PATTERNS),
    d_um=st.floats(80.0, 250.0),
    turns=st.integers(20, 200),
    margin=st.floats(0.0, 0.95),
    inner_mm=st.floats(20.0, 120.0),
    length_m=st.floats(100.0, 3000.0),
    lead_m=st.floats(0.2, 3.0),
    winding_type=st.sampled_from(["orthocyclic", "helical"]),
)


def wound_by_half(plan) -> dict[str, float]:
    return {h: plan.wound_length_m(h) for h in sorted(set(plan.layer_string))}


@settings(max_examples=150, deadline=None)
@given(**coils)
@example(pattern="dipole", d_um=165.0, turns=100, margin=0.18, inner_mm=95.0, length_m=1000.0, lead_m=1.0,
         winding_type="orthocyclic")  # the strategic coil as a dipole: B's surplus goes to a rest layer
@example(pattern="AABB", d_um=195.2, turns=144, margin=0.53, inner_mm=86.9, length_m=146.6, lead_m=1.53,
         winding_type="orthocyclic")  # needs the band: A's second layer ends where B's first must start
# Found by hypothesis: a flange pocket's hump (0.375 d) or sag (0.75 d) over 150 layers is tenths of a
# metre; a plan that kept it back on the spool, or left the sag's savings there, left > 2 turns
@example(pattern="orthocyclic", d_um=80.0, turns=20, margin=0.375, inner_mm=20.0, length_m=387.0, lead_m=1.0,
         winding_type="orthocyclic")
@example(pattern="orthocyclic", d_um=80.0, turns=20, margin=0.75, inner_mm=20.0, length_m=100.0, lead_m=1.0,
         winding_type="orthocyclic")
def test_turns_add_up_to_the_fiber_less_its_leads_and_s_spans_the_wound_fiber(
        pattern, d_um, turns, margin, inner_mm, length_m, lead_m, winding_type):
    spec = coil(pattern, d_um, turns, margin, inner_mm, length_m, lead_m, winding_type=winding_type)
    plan = build_plan(spec)
    account = plan.fiber_account()
    f = account.to_json()
    assert tuple(f) == FIBER_KEYS
    ell = float(plan.turns.length_m.max())  # the longest turn (outermost layer)
    single = plan.single_ended
    budget = length_m - 2 * lead_m
    share = budget if single else budget / 2.0
    # conservation: wound + leads + left on the spools = the fiber, and nothing eats into a lead
    assert f["wound_m"] + sum(f["leads_m"].values()) + sum(f["left_on_spools_m"].values()) == pytest.approx(length_m)
    assert min(f["left_on_spools_m"].values()) > -1e-9
    # each spool keeps less than two turns beyond its lead (mostly less than one)
    assert max(f["left_on_spools_m"].values()) < 2 * ell
    # 0.5 %: wherever a half holds 200 turns (a turn is then at most 0.5 % of it)
    if share >= 200 * ell:
        assert abs(f["turns_vs_budget_pct"]) < 0.5
    # s from -Lw/2 to +Lw/2 of the wound fiber (symmetric: within half the halves' difference)
    wound = f["wound_m"]
    s_lo = min(min(seg.s_start_m, seg.s_end_m) for seg in plan.layers)
    s_hi = max(max(seg.s_start_m, seg.s_end_m) for seg in plan.layers)
    halves = wound_by_half(plan)
    if single:
        assert s_lo == pytest.approx(-wound / 2, abs=1e-9) and s_hi == pytest.approx(wound / 2, abs=1e-9)
    else:
        # both halves equal from the midpoint, within a turn (plus climbs)
        assert abs(halves["A"] - halves["B"]) < 2 * ell
        assert abs(s_lo + wound / 2) < ell and abs(s_hi - wound / 2) < ell
        assert s_lo == pytest.approx(-halves["A"]) and s_hi == pytest.approx(halves["B"])
    assert np.all(np.abs(plan.turns.s_m) < length_m / 2 - lead_m + 1e-9)


@settings(max_examples=100, deadline=None)
@given(**coils)
def test_partial_layers_end_the_coil_in_the_patterns_order_and_lie_on_what_they_need(
        pattern, d_um, turns, margin, inner_mm, length_m, lead_m, winding_type):
    spec = coil(pattern, d_um, turns, margin, inner_mm, length_m, lead_m, winding_type=winding_type)
    geom = CoilGeometry.from_spec(spec)
    budget = ({"A": length_m - 2 * lead_m} if spec.pattern.single_ended
              else {"A": length_m / 2 - lead_m, "B": length_m / 2 - lead_m})
    layout = lay_out_layers(geom, spec.pattern.period, budget, geom.max_layers)
    d = geom.fiber_diameter_m
    period = spec.pattern.period
    in_order = [layer for layer in layout.layers if not layer.rest]
    # the layers in the pattern's order (rest layers and a balanced section's swaps marked apart)
    assert all(layer.half == period[(layer.index - 1) % len(period)] for layer in in_order)
    assert [layer.index for layer in layout.layers] == list(range(1, len(layout.layers) + 1))
    # whole layers, then the partial ones: a whole layer never lies on a partial one
    for below, above in zip(layout.layers, layout.layers[1:]):
        if not below.whole:
            assert not above.whole
        # every turn above lies within the extent of the turns below (a staircase at free edges)
        assert above.x_m.min() > below.x_m.min() - d - 1e-12 and above.x_m.max() < below.x_m.max() + d + 1e-12
    # each half's layers continue where it is: within two diameters of its last turn
    last: dict[str, float] = {}
    for layer in layout.layers:
        if layer.half in last:
            assert abs(layer.x_m[0] - last[layer.half]) <= 2.01 * d + 1e-12
        last[layer.half] = float(layer.x_m[-1])


def test_the_example_ends_in_a_partial_period_in_the_patterns_order():
    from coilspecs import STRATEGIC
    from fogwind.coil.spec import load_spec

    plan = build_plan(load_spec(STRATEGIC))
    # 8 whole ABBA periods leave 0.9 m per half: the 9th period's A B B, partial
    assert plan.layer_string == "ABBA" * 8 + "ABB"
    assert [seg.turns for seg in plan.layers[-3:]] == [2, 1, 1]
    f = plan.fiber_account().to_json()
    assert all(v < 0.33 for v in f["left_on_spools_m"].values())  # under a turn of the outer layer
    assert f["turns_vs_budget_pct"] == pytest.approx(-0.046, abs=0.001)


@pytest.mark.parametrize("pattern", PATTERNS)
def test_a_fiber_the_mandrel_cannot_hold_is_refused_naming_the_key(pattern):
    spec = coil(pattern, 165.0, 100, 0.18, 95.0, 1000.0, 1.0, flange_mm=2.0)
    with pytest.raises(InputError) as info:
        build_plan(spec)
    msg = str(info.value)
    assert msg.startswith("prop.toml: fiber.length_m: fiber too long for the flanges: 1000 m needs")
    assert "\n" not in msg and "mandrel.flange_height_mm = 2 holds" in msg


def test_the_cli_refuses_a_fiber_the_mandrel_cannot_hold_in_one_line(cli, write_spec):
    from coilspecs import small_spec_dict

    data = small_spec_dict()
    data["fiber"]["length_m"] = 500.0
    path = write_spec(data)
    for args in (("coil", "plan", path, "--json"), ("program", path)):
        res = cli(*args)
        assert res.code == 2 and res.out == "" and "Traceback" not in res.err
        lines = res.err.strip().splitlines()
        assert len(lines) == 1 and f"{path}: fiber.length_m: fiber too long for the flanges" in lines[0]


@settings(max_examples=40, deadline=None)
@given(pattern=st.sampled_from(PATTERNS), length_m=st.floats(30.0, 400.0))
def test_more_fiber_never_winds_less(pattern, length_m):
    """Monotone accounting: 1 m more fiber winds at least as much (less a turn of granularity)."""
    a = build_plan(coil(pattern, 200.0, 40, 0.3, 40.0, length_m, 0.5, flange_mm=40.0))
    b = build_plan(coil(pattern, 200.0, 40, 0.3, 40.0, length_m + 1.0, 0.5, flange_mm=40.0))
    ell = float(b.turns.length_m.max())
    assert b.fiber_account().wound_m > a.fiber_account().wound_m + 1.0 - 4 * ell

"""Shupe integral: a closed-form case, linearity, and the cancellation properties."""

import math

import numpy as np
import pytest

from fogwind import units
from fogwind.coil.fields import WindingExtent, builtin_field, expression_field
from fogwind.coil.plan import build_plan
from fogwind.coil.spec import load_spec
from fogwind.coil.thermal import shupe_coefficient, shupe_integral, shupe_rate, thermal_report
from fogwind.errors import InputError

from coilspecs import STRATEGIC, small_spec

RATE = 1.0 / 60.0  # 1 K/min


def one_layer_spec(n=20, d_um=200.0):
    """Single-ended orthocyclic coil of exactly one layer, width exactly n d."""
    d = d_um * 1e-6
    r = 0.015 + d / 2
    arc = r * math.radians(25)
    ell = 2 * math.pi * r + math.hypot(arc, d) - arc
    spec = small_spec(
        winding__pattern="orthocyclic",
        mandrel__width_mm=n * d_um * 1e-3,
        mandrel__flange_height_mm=d_um * 1e-3 * 1.5,
        fiber__length_m=n * ell + 1.0 + 1e-6,
        fiber__diameter_um=d_um,
    )
    return spec, ell


def test_closed_form_single_layer_axial_gradient():
    """One layer of N turns, W = N d, field a (x - W/2)/W: sum 2 s_i l dT_i = a l^2 (N^2 - 1) / 6."""
    n = 20
    spec, ell = one_layer_spec(n)
    plan = build_plan(spec)
    assert len(plan.layers) == 1 and plan.total_turns == n
    ext = WindingExtent.of_plan(plan, spec.fiber_diameter_m, spec.width_m)
    field = builtin_field("axial", ext, RATE)
    assert shupe_integral(plan, field) == pytest.approx(RATE * ell**2 * (n * n - 1) / 6.0, rel=1e-9)
    f = spec.fiber
    k = f.effective_index * (f.dn_dT_per_K + f.effective_index * f.expansion_per_K) / (f.length_m * 2 * plan.layers[0].radius_m)
    assert shupe_coefficient(spec, plan) == pytest.approx(k, rel=1e-12)
    assert shupe_rate(spec, plan, field) == pytest.approx(k * RATE * ell**2 * (n * n - 1) / 6.0, rel=1e-9)


def test_uniform_rate_over_a_single_ended_coil_closed_form():
    """Constant dT/dt = c over the wound part z1..z2: integral = c [(z2^2 - z1^2) - L (z2 - z1)]."""
    spec = small_spec(winding__pattern="orthocyclic")
    plan = build_plan(spec)
    length = spec.fiber.length_m
    z1 = plan.layers[0].s_start_m + length / 2
    z2 = plan.layers[-1].s_end_m + length / 2
    # the climbs between layers are not turns: subtract their (tiny) contribution exactly
    climbs = 0.0
    for prev, seg in zip(plan.layers, plan.layers[1:]):
        za, zb = prev.s_end_m + length / 2, seg.s_start_m + length / 2
        climbs += (zb**2 - za**2) - length * (zb - za)
    expected = RATE * ((z2**2 - z1**2) - length * (z2 - z1) - climbs)
    got = shupe_integral(plan, lambda r, x: np.full(np.shape(r), RATE))
    assert got == pytest.approx(expected, rel=1e-9)


def test_integral_is_linear_in_the_field():
    spec = load_spec(STRATEGIC)
    plan = build_plan(spec)
    ext = WindingExtent.of_plan(plan, spec.fiber_diameter_m, spec.width_m)
    f, g = builtin_field("radial", ext, RATE), builtin_field("axial", ext, RATE)
    combo = shupe_integral(plan, lambda r, x: 2.0 * f(r, x) - 3.0 * g(r, x))
    assert combo == pytest.approx(2 * shupe_integral(plan, f) - 3 * shupe_integral(plan, g), rel=1e-9)


def test_user_expression_matches_the_builtin_field():
    spec = load_spec(STRATEGIC)
    plan = build_plan(spec)
    ext = WindingExtent.of_plan(plan, spec.fiber_diameter_m, spec.width_m)
    user = expression_field(f"{RATE!r} * (r - (r_in + r_out) / 2) / (r_out - r_in)", ext)
    assert shupe_integral(plan, user) == pytest.approx(shupe_integral(plan, builtin_field("radial", ext, RATE)), rel=1e-12)


@pytest.mark.parametrize("text", ["__import__('os')", "r.real", "open('x')", "y + 1", "lambda: 1"])
def test_user_expression_rejects_anything_else(text):
    with pytest.raises(InputError, match="--field"):
        expression_field(text, WindingExtent(0.01, 0.02, 0.01))


def whole_period_spec():
    """The strategic coil with the fiber its 32 whole quadrupole layers take: whole periods of every
    compared pattern (the 1000 m of the example add a partial period of 4 turns at the outside)."""
    spec = load_spec(STRATEGIC)
    plan = build_plan(spec)
    wound = max(abs(seg.s_end_m) for seg in plan.layers if seg.index <= 32)
    length = 2 * (wound + spec.fiber.lead_length_m)
    return spec.model_copy(update={"fiber": spec.fiber.model_copy(update={"length_m": length})})


@pytest.fixture(scope="module")
def compared():
    """The pattern comparison on whole periods: what each pattern cancels."""
    spec = whole_period_spec()
    report = thermal_report(spec, compare=True)
    out = {p.pattern: p.results for p in report.patterns}
    assert [p.layers for p in report.patterns if p.pattern != "dipole"] == [32] * 4  # no partial layer
    return out


@pytest.fixture(scope="module")
def compared_example():
    """The same comparison on the example's 1000 m (a partial period at the outside)."""
    report = thermal_report(load_spec(STRATEGIC), compare=True)
    return {p.pattern: p.results for p in report.patterns}


def dph(compared, pattern, field):
    return abs(compared[pattern][field].rate_error_dph)


def test_symmetric_patterns_are_orders_of_magnitude_below_single_ended(compared):
    single = dph(compared, "orthocyclic", "radial")
    assert single > 10.0  # deg/h per K/min: a single-ended 1 km coil
    for pattern in ("quadrupole", "octupole", "reverse-octupole"):
        assert dph(compared, pattern, "radial") < single / 100.0


def test_quadrupole_cancels_the_radial_term_dipole_leaves(compared):
    assert dph(compared, "quadrupole", "radial") < dph(compared, "dipole", "radial") / 10.0
    # the quadrupole's remainder is the per-period offset (one layer pitch); the octupole
    # pairs opposite offsets and removes it as well
    assert dph(compared, "octupole", "radial") < dph(compared, "quadrupole", "radial") / 100.0


def test_reverse_octupole_also_cancels_the_axial_term(compared):
    assert dph(compared, "reverse-octupole", "axial") < dph(compared, "octupole", "axial") / 10.0
    assert dph(compared, "reverse-octupole", "axial") < dph(compared, "quadrupole", "axial") / 1000.0
    assert dph(compared, "reverse-octupole", "one-sided") < dph(compared, "octupole", "one-sided") / 10.0


def test_a_partial_final_period_costs_the_octupoles_their_higher_order_cancellation(compared, compared_example):
    # the example's last 0.9 m per half (A 2 turns on layer 33, B 1 turn each on 34 and 35) pair
    # fiber at |s| = 498.8 m one and two pitches apart: more than the whole octupole periods leave
    for pattern in ("octupole", "reverse-octupole"):
        assert dph(compared_example, pattern, "radial") > 10 * dph(compared, pattern, "radial")
        # yet still an order of magnitude below the quadrupole, whose own residual dominates there
        assert dph(compared_example, pattern, "radial") < dph(compared_example, "quadrupole", "radial") / 10.0
    assert dph(compared_example, "quadrupole", "radial") == pytest.approx(dph(compared, "quadrupole", "radial"), rel=0.2)


def test_asymmetric_length_and_grade(compared):
    quad = compared["quadrupole"]["radial"]
    single = compared["orthocyclic"]["radial"]
    assert 0 < quad.asymmetric_length_m < single.asymmetric_length_m < 1000.0
    assert single.grade == "tactical"
    assert compared["reverse-octupole"]["axial"].grade == "strategic"


def test_radial_error_of_a_single_ended_coil_matches_the_continuum_estimate():
    """Continuum: dT/dt = a span (z - L/2) / L_w over the wound length L_w gives a span L_w^2 / 6."""
    spec = load_spec(STRATEGIC).with_pattern("orthocyclic")
    plan = build_plan(spec)
    ext = WindingExtent.of_plan(plan, spec.fiber_diameter_m, spec.width_m)
    got = shupe_integral(plan, builtin_field("radial", ext, RATE))
    # radius grows ~linearly with z, so dT/dt ~ a (z - L/2)/L_w * (layers-1) pitch / thickness
    wound = float(np.sum(plan.turns.length_m))
    span = (plan.turns.r_m.max() - plan.turns.r_m.min()) / (ext.r_out - ext.r_in)
    estimate = RATE * span * wound**2 / 6.0
    assert got == pytest.approx(estimate, rel=0.05)
    assert units.rads_to_dph(shupe_rate(spec, plan, builtin_field("radial", ext, RATE))) > 0

"""Placement model: landing rules, zero defects without variation, the adaptive target."""

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from fogwind.coil.geometry import POCKET_OPEN, CoilGeometry
from fogwind.coil.placement import POCKET_MARGIN, AdaptivePitch, CoilBuild, FixedPitch, wind
from fogwind.coil.plan import build_plan
from fogwind.coil.profile import DiameterProfile
from fogwind.coil.spec import load_spec
from fogwind.errors import InputError

from coilspecs import STRATEGIC, TACTICAL, small_spec

D = 200e-6


def build(n=10, margin=0.1):
    geom = CoilGeometry(D, 0.015, (n + margin) * D, 5e-3, "orthocyclic")
    return CoilBuild(geom, gap_tolerance=0.5, climb_tolerance=0.2)


def test_flat_layer_rules_seated_climb_gap_wedge():
    b = build()
    b.start_layer(1, "+x")
    first = b.place(D / 2, D)
    assert first.kind == "seated" and first.x_m == pytest.approx(D / 2) and first.r_m == pytest.approx(0.015 + D / 2)
    # sent 0.1 d too close: rolls back into contact
    assert b.place(1.4 * D, D).x_m == pytest.approx(1.5 * D)
    # sent 0.3 d into the previous turn: climbs onto it, does not lie in the layer
    climb = b.place(2.2 * D, D)
    assert climb.kind == "climb" and climb.r_m > first.r_m
    assert b.leading_edge_x() == pytest.approx(2 * D)
    # sent 0.7 d beyond contact: a gap the next layer falls into
    gap = b.place(3.2 * D, D)
    assert gap.kind == "gap" and gap.x_m == pytest.approx(3.2 * D)
    # driven into the far flange
    assert b.place(10.5 * D, D).kind == "wedge"


def test_groove_sites_climb_and_skipped_site():
    b = build()
    b.start_layer(1, "+x")
    for k in range(10):
        b.place((k + 0.5) * D, D)
    assert b.finish_layer() == []
    b.start_layer(2, "-x")  # back from the far flange
    assert b.free_sites() == 9  # grooves between 10 turns; both pockets closed (margin 0.1 d)
    seat = b.place(9 * D, D)
    assert seat.kind == "seated" and seat.x_m == pytest.approx(9 * D)
    assert seat.r_m == pytest.approx(0.015 + D / 2 + math.sqrt(3) / 2 * D)
    assert b.place(8.9 * D, D).kind == "climb"  # nearest groove is the taken one
    skipped = b.place(7 * D, D)  # passes over the groove at 8 d
    assert skipped.kind == "gap" and skipped.gaps_x == (pytest.approx(8 * D),)
    left = b.finish_layer()
    assert len(left) == 6  # grooves 6 d .. 1 d never filled


def test_wide_groove_makes_the_next_turn_fall():
    b = build()
    b.start_layer(1, "+x")
    b.place(0.5 * D, D)
    b.place(2.4 * D, D)  # gap of 0.9 d
    b.finish_layer()
    b.start_layer(2, "-x")
    assert b.place(1.45 * D, D).kind == "fall"


def test_a_partial_layer_gives_a_flange_pocket_only_where_its_turns_reach_the_flange():
    b = build(n=10, margin=0.1)
    b.start_layer(1, "+x", (np.arange(3, 10) + 0.5) * D)  # a partial layer from 3.5 d
    for k in range(3, 10):
        b.place((k + 0.5) * D, D)
    b.finish_layer()
    b.start_layer(2, "-x", np.arange(9, 3, -1) * D)  # grooves 9 d .. 4 d
    for k in range(9, 3, -1):
        assert b.place(k * D, D).kind == "seated"
    b.finish_layer()
    # its plan (as adaptive pitch starts a partial layer where its half's fiber is) says it starts at
    # the flange's end site, but the layer below leaves it no site before 4.5 d (grooves 4.5 d .. 8.5 d,
    # and the pocket at flange W, 0.6 d from the end turn below)
    b.start_layer(3, "+x", np.array([0.5 * D]))
    assert b.free_sites() == 6 and b.next_site_u() == pytest.approx(4.5 * D)
    for k in range(4, 9):
        assert b.place((k + 0.5) * D, D).kind == "seated"
    b.finish_layer()
    b.start_layer(4, "-x")
    assert b.free_sites() == 4  # the grooves 8 d .. 5 d; no pocket at flange 0, 4.5 d from the end turn


def test_take_back_undoes_the_last_turn():
    b = build()
    b.start_layer(1, "+x")
    b.place(D / 2, D)
    before = (b.leading_edge_u(), b.max_overlap_m)
    b.place(1.45 * D, D)
    b.take_back()
    assert (b.leading_edge_u(), b.max_overlap_m) == before
    assert b.place(1.5 * D, D).x_m == pytest.approx(1.5 * D)


def test_adaptive_turns_around_by_edge_correction():
    b = build(n=10, margin=0.1)
    strat = AdaptivePitch(0.0, np.random.default_rng(0))
    b.start_layer(1, "+x")
    turns = 0
    while (x := strat.guide(b, turns, 0.95 * D)) is not None:
        assert b.place(x, 0.95 * D).kind == "seated"
        turns += 1
    assert turns == 10  # thin fiber keeps the nominal lattice (10 turns, small gaps)
    b.finish_layer()
    b.start_layer(2, "-x")
    n2 = 0
    while (x := strat.guide(b, n2, 1.05 * D)) is not None:
        assert b.place(x, 1.05 * D).kind == "seated"
        n2 += 1
    assert n2 == 9


class BiasedCamera:
    """A stand-in for the noise generator: every measurement reads ``bias`` sigma high."""

    def __init__(self, bias):
        self.bias = bias

    def normal(self, mean, sigma):
        return mean + self.bias * sigma


def test_adaptive_keeps_an_exactly_full_layer_despite_a_fat_diameter_estimate():
    # 22 turns fill the layer exactly. Every measurement reads 0.9 sigma high, inside the
    # 3 sigma / sqrt(5) error of the 5-turn running mean: 22 x 1.35 um = 30 um exceeds the
    # 20 um squeeze, so counting with the estimate alone finds room for 21 and spreads a
    # phantom spare of nearly a whole diameter: the layer shifts and its 22nd turn is lost.
    noise = 1.5e-6
    b = build(n=22, margin=0.0)
    strat = AdaptivePitch(noise, BiasedCamera(0.9))
    b.start_layer(1, "+x")
    xs = []
    while (x := strat.guide(b, len(xs), D)) is not None:
        land = b.place(x, D)
        assert land.kind == "seated"
        xs.append(land.x_m)
    assert len(xs) == 22
    np.testing.assert_allclose(xs, (np.arange(22) + 0.5) * D, atol=3 * noise)


def test_profile_is_bounded_seeded_and_correlated():
    p1 = DiameterProfile.random(2000.0, 165e-6, 0.1, 5.0, seed=3)
    p2 = DiameterProfile.random(2000.0, 165e-6, 0.1, 5.0, seed=3)
    np.testing.assert_array_equal(p1.diameter_m, p2.diameter_m)
    u = p1.diameter_m / 165e-6 - 1
    assert u.max() <= 0.1 + 1e-12 and u.min() >= -0.1 - 1e-12
    assert u.max() > 0.09 and u.min() < -0.09  # reaches the bounds now and then
    step = p1.z_m[1] - p1.z_m[0]
    lag = int(round(5.0 / step))
    g = u - u.mean()
    rho = np.dot(g[:-lag], g[lag:]) / np.dot(g, g)
    assert 0.2 < rho < 0.55  # exp(-1) = 0.37 at one correlation length (clipping lowers it a bit)
    assert not np.array_equal(p1.diameter_m, DiameterProfile.random(2000.0, 165e-6, 0.1, 5.0, seed=4).diameter_m)


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(3, 30),
    margin=st.floats(0.0, 0.8),
    pattern=st.sampled_from(["quadrupole", "dipole", "orthocyclic", "helical", "octupole", "reverse-octupole",
                             "AABB"]),
    noise=st.floats(0.0, 2.0),
    layers=st.floats(2.0, 12.0),
)
# Found by hypothesis: a running-mean diameter 1.3 um (2 sigma) fat counted 21 turns where 22
# fit exactly, and adaptive pitch spread the phantom spare, shifting the layer by 19 um.
@example(n=22, margin=0.0, pattern="helical", noise=1.5, layers=8.0)
# Found by hypothesis: without noise, a 0.375 d margin opens the plan's flange pocket
# (POCKET_OPEN = 0.35 d) and adaptive pitch must leave it open, not spread it.
@example(n=3, margin=0.375, pattern="quadrupole", noise=0.0, layers=8.0)
@example(n=10, margin=0.35, pattern="orthocyclic", noise=0.0, layers=8.0)
# Found by hypothesis: a partial layer ending one site short of the flange leaves no pocket there
@example(n=8, margin=0.0, pattern="quadrupole", noise=0.0, layers=10.5)
# Found by hypothesis: a dipole's B half, a turn per period shorter, winds its rest first
@example(n=8, margin=0.0, pattern="dipole", noise=0.0, layers=3.5)
@example(n=12, margin=0.0, pattern="AABB", noise=0.0, layers=2.0)
# Found by hypothesis: a 0.375 d margin opens the plan's pocket, but with 1 um camera noise it is
# within POCKET_MARGIN sigmas of closing, so adaptive pitch spreads it (by design) and the next
# layer's first turn seats in a groove instead: 107 um off the plan, no defect
@example(n=11, margin=0.375, pattern="orthocyclic", noise=1.0, layers=2.0)
# Found by hypothesis: the pocket turns (0.375 d margin) and those over them sit higher than the
# lattice; the plan did not budget that hump and fixed pitch ran out a turn early (156 of 157)
@example(n=14, margin=0.375, pattern="dipole", noise=0.0, layers=12.0)
# Found by hypothesis: a rest layer started over a one-turn top layer, with no groove to hold it
@example(n=8, margin=0.25, pattern="octupole", noise=0.0, layers=11.0)
# Found by hypothesis: the pocket's estimate carried the diameter estimate's error over ten turns
# (4.5 um at 1 um camera noise), so a pocket 2 sigma clear of the band was judged closed and spread
@example(n=11, margin=0.40625, pattern="orthocyclic", noise=1.0, layers=2.0)
@example(n=11, margin=0.4375, pattern="orthocyclic", noise=2.0, layers=2.0)
# Found by hypothesis: a partial layer's start site at the flange vouched for a flange the layer never reached
# (the layer below stopped 3 d short), so the layer above took a pocket there and its turn fell
@example(n=14, margin=0.375, pattern="AABB", noise=1.0, layers=11.5)
# Found by a random search of this domain: a half's last turn landed higher, so longer, than the one before, and
# the budget was checked with the one before's length: the half wound 10 um into its lead
@example(n=3, margin=0.45, pattern="reverse-octupole", noise=0.0, layers=8.5)
# Found by a random search of this domain: B's fiber has no support over A's one-turn top layer, so
# the plan leaves it 1.98 turns, and its low pocket turns (0.84 d from the end turn below) save 2.4 mm more
@example(n=29, margin=0.34375, pattern="octupole", noise=0.0, layers=8.24520476237743)
# Found so too: the same with wide even-layer pockets (0.66 d and 0.77 d), their turns and those above low
@example(n=6, margin=0.65625, pattern="quadrupole", noise=0.0, layers=10.255763484131343)
@example(n=6, margin=0.7692558861442771, pattern="octupole", noise=0.25, layers=10.25)
def test_zero_variation_gives_zero_defects_for_both_strategies(n, margin, pattern, noise, layers):
    """``layers``: about that many layers' worth of fiber (partial layers at the end)."""
    try:
        spec = small_spec(
            mandrel__width_mm=(n + margin) * 0.2, mandrel__flange_height_mm=20.0,
            fiber__length_m=layers * n * 0.1, winding__pattern=pattern,
            placement__camera_noise_um=noise,
        )
        plan = build_plan(spec)
    except InputError as exc:  # leads longer than the fiber, or not a turn for each half
        assert "use up the whole fiber" in str(exc) or "too short to wind one turn" in str(exc)
        return
    constant = DiameterProfile.constant(spec.fiber.length_m, spec.fiber_diameter_m)
    fixed = wind(spec, plan, "fixed", constant)
    assert fixed.defect_count == 0, fixed.defects[:3]
    # the plan's nominal lattice; a flange-pocket turn really rests against the flange (<= margin away)
    np.testing.assert_allclose(fixed.x_m, plan.turns.x_m, atol=margin * D + 1e-12)
    if margin == 0:  # with a margin the flange-pocket turns (and those above them) sit a little lower
        np.testing.assert_allclose(fixed.r_m, plan.turns.r_m, rtol=1e-9)
    adaptive = wind(spec, plan, "adaptive", constant)
    assert adaptive.defect_count == 0, adaptive.defects[:3]
    # camera noise may cost a turn on a layer with no spare width; never more. Beyond
    # 0.75 d of margin adaptive pitch spreads the margin instead of leaving a pocket. A half's
    # last layer takes what the half's earlier layers did not (it winds the rest of the fiber).
    last = {seg.half: seg.index for seg in plan.layers}
    if margin < 0.7:
        assert all(abs(a - p) <= (1 if noise else 0)
                   for seg, a, p in zip(plan.layers, adaptive.layer_turns, adaptive.plan_layer_turns)
                   if seg.index != last[seg.half])
    # the fiber is wound: the plan leaves less than two turns per spool, and a wind only what its
    # turns are shorter than the lattice's beyond that (turns sitting low in a wide flange pocket,
    # and those over them: the plan lays every turn at its layer's lattice radius, and a half whose
    # partial top layer the other half's gives no support cannot wind that fiber). (With camera noise
    # adaptive pitch may leave a flange pocket empty on every layer; on these few-turn coils the turns
    # it saves may not fit over the narrow partial layers at the top: they stay on the spools, counted.)
    ell = plan.turns.length_m.max()
    assert max(plan.fiber_account().left_on_spools_m.values()) < 2 * ell
    for run in (fixed, adaptive) if noise == 0 else (fixed,):
        shorter = shorter_than_lattice_m(spec, run)
        assert all(left < 2 * ell + shorter[h] for h, left in run.account.left_on_spools_m.items() if h in shorter)
    for run in (fixed, adaptive):
        f = run.account.to_json()
        assert f["wound_m"] + sum(f["leads_m"].values()) + sum(f["left_on_spools_m"].values()) == pytest.approx(
            spec.fiber.length_m, rel=1e-12)
        assert min(f["left_on_spools_m"].values()) > -1e-9  # never into the leads
    # adaptive pitch leaves the plan's open flange pocket only with POCKET_MARGIN camera sigmas
    # to spare; in the band below that it spreads the spare and the layer above moves off the plan
    pocket_closed = POCKET_OPEN <= margin < POCKET_OPEN + POCKET_MARGIN * noise * 1e-6 / D
    if adaptive.layer_turns == adaptive.plan_layer_turns and not adaptive.rest_layers and not pocket_closed:
        # a spread spare is at most the margin; each turn is aimed 3 sigma into contact, so it
        # lands beyond contact only on a > 3 sigma reading, and 8 sigma bounds those offsets
        np.testing.assert_allclose(adaptive.x_m, plan.turns.x_m, atol=margin * D + 8 * noise * 1e-6 + 1e-12)


def shorter_than_lattice_m(spec, run) -> dict[str, float]:
    """Per half, how much fiber ``run``'s turns that sit below their layer's lattice radius save, m."""
    geom = CoilGeometry.from_spec(spec)
    half_of = {layer.level: layer.half for layer in run.layers}
    saved = np.maximum(geom.turn_length(geom.layer_radius(run.layer)) - geom.turn_length(run.r_m), 0.0)
    halves = np.array([half_of[int(level)] for level in run.layer])
    return {h: float(saved[halves == h].sum()) for h in set(half_of.values())}


@pytest.fixture(scope="module")
def example_runs():
    spec = load_spec(STRATEGIC)
    plan = build_plan(spec)
    return spec, plan, {s: wind(spec, plan, s) for s in ("adaptive", "fixed")}


def test_target_example_adaptive_zero_defects_fixed_not(example_runs):
    spec, plan, runs = example_runs
    assert spec.fiber.diameter_tolerance_pct == 10.0
    d = runs["adaptive"].diameter_m / spec.fiber_diameter_m - 1
    assert d.max() > 0.08 and d.min() < -0.08  # the fiber really varies by about +-10 %
    assert runs["adaptive"].defect_count == 0
    assert runs["fixed"].defect_count > 10
    assert runs["fixed"].defects_by_kind()["climb"] > 0
    assert runs["adaptive"].settings["max_neighbour_overlap_um"] <= 0.2 * spec.fiber.diameter_um + 1e-9


def test_defects_are_located(example_runs):
    spec, plan, runs = example_runs
    top = max(layer.index for layer in runs["fixed"].layers)  # rest layers may follow the plan's
    assert top <= CoilGeometry.from_spec(spec).max_layers
    for d in runs["fixed"].defects:
        assert 1 <= d.layer <= top
        assert d.turn >= 1
        assert 0.0 <= d.x_m <= spec.width_m
        assert abs(d.s_m) < spec.fiber.length_m / 2


def test_adaptive_holds_for_other_seeds_and_the_tactical_coil():
    for path, seed in ((STRATEGIC, 7), (TACTICAL, 2)):
        spec = load_spec(path).with_placement(seed=seed)
        plan = build_plan(spec)
        assert wind(spec, plan, "adaptive").defect_count == 0


def test_step_wise_fixed_pitch_follows_the_plan():
    spec = small_spec()
    plan = build_plan(spec)
    geom = CoilGeometry.from_spec(spec)
    b, strat = CoilBuild(geom), FixedPitch()
    for seg, sl in zip(plan.layers[:4], plan.layer_slices().values()):
        b.start_layer(seg.index, seg.direction)
        xs = [b.place(strat.guide(b, k, geom.fiber_diameter_m), geom.fiber_diameter_m).x_m for k in range(seg.turns)]
        np.testing.assert_allclose(xs, plan.turns.x_m[sl], atol=spec.width_m - 20 * geom.fiber_diameter_m + 1e-12)
        assert b.finish_layer() == []


@pytest.mark.parametrize("margin, hump", [(0.375, 1), (0.45, 1), (0.25, 0), (0.6, -1)])
def test_the_plan_lays_the_turns_a_flange_pocket_lifts_where_they_rest(margin, hump):
    """A pocket narrower than half a diameter lifts its turn and those over it (a hump), a wider one
    lowers them; the plan lays them where the nominal fiber rests and budgets their fiber, so fixed
    pitch on nominal fiber winds exactly the plan and leaves less than a turn on each spool."""
    from fogwind.coil.placement import nominal_excess_m

    spec = small_spec(mandrel__width_mm=(14 + margin) * 0.2, mandrel__flange_height_mm=20.0,
                      fiber__length_m=12 * 14 * 0.1, winding__pattern="dipole")
    plan = build_plan(spec)
    geom = CoilGeometry.from_spec(spec)
    lift = plan.turns.r_m - geom.layer_radius(plan.turns.layer)
    if hump > 0:
        assert lift.max() > 10e-6 and lift.min() > -1e-12   # tens of um higher, never lower
    elif hump < 0:
        assert lift.min() < -1e-6 and lift.max() < 1e-12
    else:
        assert np.abs(lift).max() < 1e-12
    fixed = wind(spec, plan, "fixed", DiameterProfile.constant(spec.fiber.length_m, spec.fiber_diameter_m))
    assert fixed.layer_turns == fixed.plan_layer_turns and fixed.defect_count == 0
    if hump:   # with a pocket, the plan is the coil wound as planned, turn for turn
        assert max(abs(v) for v in nominal_excess_m(spec, plan).values()) < 1e-12
        np.testing.assert_allclose(fixed.r_m, plan.turns.r_m, rtol=0, atol=1e-12)
    else:      # without, the lattice; an end turn by a flange may sit lower (shorter), never higher
        assert max(nominal_excess_m(spec, plan).values()) <= 1e-12
    left = fixed.account.left_on_spools_m
    for half in ("A", "B"):
        if hump:
            assert fixed.account.wound_by_spool_m[half] == pytest.approx(plan.wound_length_m(half), abs=1e-9)
        assert 0.0 <= left[half] < plan.turns.length_m.max()

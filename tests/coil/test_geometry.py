"""Geometry against hand-computed cases."""

import math

import numpy as np
import pytest

from fogwind.coil.geometry import ORTHOCYCLIC_FILL_LIMIT, CoilGeometry

D = 200e-6
R0 = 0.015


def ortho(width=4.02e-3, height=3e-3):
    return CoilGeometry(D, R0, width, height, "orthocyclic", math.radians(25))


def test_orthocyclic_counts_positions_and_radii():
    g = ortho()
    assert g.turns_per_layer_max == 20  # floor(4.02 / 0.2)
    assert g.flange_margin_m == pytest.approx(20e-6)
    assert list(g.layer_turns([1, 2, 3, 4])) == [20, 19, 20, 19]
    assert g.layer_pitch_m == pytest.approx(math.sqrt(3) / 2 * D)
    assert g.layer_radius(1) == pytest.approx(R0 + D / 2)
    assert g.layer_radius(3) == pytest.approx(R0 + D / 2 + 2 * math.sqrt(3) / 2 * D)
    np.testing.assert_allclose(g.turn_positions(1)[:3], [100e-6, 300e-6, 500e-6])
    np.testing.assert_allclose(g.turn_positions(2)[:2], [200e-6, 400e-6])  # nested in the grooves
    assert g.turn_positions(2)[-1] == pytest.approx(19 * D)


def test_exact_width_gives_n_turns():
    assert CoilGeometry(D, R0, 20 * D, 1e-3).turns_per_layer_max == 20


def test_orthocyclic_turn_length_includes_the_jog_step():
    g = ortho()
    r = R0 + D / 2
    arc = r * math.radians(25)
    assert g.turn_length(r) == pytest.approx(2 * math.pi * r + math.sqrt(arc**2 + D**2) - arc)
    assert g.turn_length(r) - 2 * math.pi * r == pytest.approx(D**2 / (2 * arc), rel=1e-3)


def test_max_layers_against_flange_height():
    # free height 3 mm - 0.2 mm = 2.8 mm; pitch 0.1732 mm -> 16 steps -> 17 layers
    assert ortho().max_layers == 17
    assert CoilGeometry(D, R0, 4e-3, 3e-3, "helical").max_layers == 15  # 2.8/0.2 + 1
    assert ortho(height=0.15e-3).max_layers == 0


def test_helical_geometry():
    g = CoilGeometry(D, R0, 4.02e-3, 3e-3, "helical")
    assert list(g.layer_turns([1, 2, 3])) == [20, 20, 20]
    assert g.layer_radius(2) - g.layer_radius(1) == pytest.approx(D)
    r = float(g.layer_radius(1))
    assert g.turn_length(r) == pytest.approx(math.hypot(2 * math.pi * r, D))


def test_fill_factor_hand_computed_and_limit():
    g = ortho()
    # two layers: 39 turns of area pi d^2/4 in width 4.02 mm x height (pitch + d)
    expected = 39 * math.pi * D**2 / 4 / (4.02e-3 * (math.sqrt(3) / 2 * D + D))
    assert g.fill_factor(2) == pytest.approx(expected)
    big = CoilGeometry(D, R0, 1000 * D, 1.0, "orthocyclic")
    assert big.fill_factor(2000) == pytest.approx(ORTHOCYCLIC_FILL_LIMIT, rel=2e-3)
    assert big.fill_factor(2000) < ORTHOCYCLIC_FILL_LIMIT
    helical = CoilGeometry(D, R0, 1000 * D, 1.0, "helical")
    assert helical.fill_factor(1000) == pytest.approx(math.pi / 4, rel=1e-3)


def test_wide_margin_gives_the_even_layers_a_pocket_turn():
    g = ortho(width=20.45 * D)  # margin 0.45 d >= 0.35 d
    assert g.even_layer_pocket
    assert list(g.layer_turns([1, 2, 3])) == [20, 20, 20]
    x2 = g.turn_positions(2)
    assert x2[-1] == pytest.approx(20.45 * D - D / 2) and x2[-2] == pytest.approx(19 * D)
    assert not ortho(width=20.3 * D).even_layer_pocket

"""The fiber-path what-if: the machine twin's supply units on the section-4.3 model."""

import numpy as np
import pytest

from fogwind import units
from fogwind.analysis.sensors import load_calibration
from fogwind.machine import fiber_path_whatif as W
from fogwind.machine import tension_link as tl
from fogwind.machine.wind_limits import drag_g


def test_context_swaps_the_model_and_restores_it():
    original, steps = tl.KernelTension, tl.SERVO_RAMP_STEPS
    k = load_calibration().fiber_path.stiffness_Npm
    with W.section43_supply_units(stiff=True, gains="experiment", noise="section43", ramp_steps=2000):
        m = tl.make_tension_model(None, units.gf_to_n(6.0))
        assert m.plant.k1 == m.plant.k2 == k
        assert tl.SERVO_RAMP_STEPS == 2000
        assert isinstance(m.noise, W.Section43Noise)
        m.configure({"loop1_kp": 99.0})
        assert m.cfg.loop1.kp == load_calibration().experiment.gains["loop1_kp"]
        assert m.tension_N() == pytest.approx(units.gf_to_n(6.0))   # starts at its steady state
    assert tl.KernelTension is original and tl.SERVO_RAMP_STEPS == steps
    assert tl.make_tension_model(None, 0.05).plant.k1 == pytest.approx(12.57)


def test_context_rejects_unknown_choices():
    with pytest.raises(ValueError):
        with W.section43_supply_units(gains="tuned"):
            pass


def test_section43_noise_at_rest_matches_the_thesis_std_and_ignores_block_edges():
    cal = load_calibration()
    a = W.Section43Noise(1e-3, 0, 0.0128, cal)
    b = W.Section43Noise(1e-3, 0, 0.0128, cal)
    whole = a.samples(20_000)
    parts = np.concatenate([b.samples(n) for n in (1234, 8766, 10_000)])
    np.testing.assert_allclose(whole, parts, rtol=0, atol=1e-15)
    assert units.n_to_gf(whole.std()) == pytest.approx(0.07, abs=0.004)   # thesis Fig. 4.16


def test_section43_noise_grows_with_shaft_speed():
    cal = load_calibration()
    n = W.Section43Noise(1e-3, 0, 0.0128, cal)
    n.fiber_speed = np.full(20_000, units.dps_to_rads(90.0) * 0.0128)
    spinning = units.n_to_gf(n.samples(20_000).std())
    # at rest 0.07 g; spinning (0.154 g) plus the winding vibration (0.639 g) at 90 dps
    assert spinning == pytest.approx(np.hypot(0.1544, cal.winding.vibration_std_g), rel=0.1)


def test_pulley_drag_limit_does_not_depend_on_the_fiber_stiffness():
    r = W.speed_limit_check(6.0)
    assert r["stiff_k_Npm"] > 100 * r["soft_k_Npm"]
    assert r["soft_segment1_g"] == pytest.approx(r["stiff_segment1_g"], abs=1e-9)
    assert r["soft_segment1_g"] == pytest.approx(6.0 - drag_g(units.mm_to_m(r["fiber_speed_mm_s"])), abs=1e-9)


def test_machine_gains_diverge_on_the_stiff_path_and_the_experiment_gains_wind():
    bad = W.winding_case(stiff=True, gains="machine", noise="band", turns=20)
    # tuned for the soft springs: the loops ring up, the fiber goes slack (90 turns: the kernel diverges)
    assert bad["min_g"] < 0.5 and bad["segment1_min_g"] < 0.5 and bad["std_g"] > 5.0
    good = W.winding_case(stiff=True, gains="experiment", noise="band", turns=20)
    assert good["fault"] is None
    assert good["mean_g"] == pytest.approx(6.0, abs=0.1)
    assert 0.3 < good["std_g"] < 1.5          # far above the soft plant's ~0.1 g
    assert good["segment1_min_g"] > units.n_to_gf(0.0) + 0.5   # never slack
    soft = W.winding_case(stiff=False, gains="machine", noise="band", turns=20)
    assert soft["fault"] is None and soft["std_g"] < 0.2

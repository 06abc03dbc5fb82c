"""Sagnac scale factor, Earth-rate phase, grades, attenuation."""

import math

import pytest

from fogwind import optics, units


def test_phase_of_n_turns_equals_the_length_diameter_form():
    r, n, lam = 0.05, 1000, 1.55e-6
    area = n * math.pi * r * r
    rate = units.dph_to_rads(1.0)
    by_area = optics.sagnac_phase(area, rate, lam)
    by_length = optics.scale_factor(n * 2 * math.pi * r, 2 * r, lam) * rate
    assert by_area == pytest.approx(by_length, rel=1e-12)
    assert optics.sagnac_path_difference(area, rate) * 2 * math.pi / lam == pytest.approx(by_area, rel=1e-12)


def test_single_loop_phase_from_the_thesis():
    # thesis 1.2: "a single optical loop ... gives a phase shift of 3e-13 rad at 0.01 deg/h".
    # Eq. 2 gives that for a loop of about 9 mm diameter at 0.85 um; a 10 cm loop gives 3.8e-11 rad.
    assert optics.sagnac_phase(math.pi * 4.5e-3**2, units.dph_to_rads(0.01), 0.85e-6) == pytest.approx(3e-13, rel=0.1)
    assert optics.sagnac_phase(math.pi * 0.05**2, units.dph_to_rads(0.01), 0.85e-6) == pytest.approx(3.7e-11, rel=0.05)


def test_earth_rate_phase():
    s = optics.scale_factor(1000.0, 0.1, 1.55e-6)
    assert s == pytest.approx(2 * math.pi * 100 / (1.55e-6 * units.C0))
    assert optics.earth_rate_phase(1000.0, 0.1, 1.55e-6) == pytest.approx(s * units.dph_to_rads(15.041067))


@pytest.mark.parametrize("drift, grade", [(0.005, "strategic"), (0.05, "navigation"), (0.5, "intermediate"),
                                          (1.0, "tactical"), (30.0, "tactical"), (-0.005, "strategic")])
def test_grades(drift, grade):
    assert optics.grade(drift) == grade


def test_attenuation():
    assert optics.attenuation_db(1.0, 0.5) == pytest.approx(3.0103, rel=1e-4)
    assert optics.output_power(1.0, optics.attenuation_db(1.0, 0.25)) == pytest.approx(0.25)
    with pytest.raises(ValueError):
        optics.attenuation_db(0.0, 1.0)

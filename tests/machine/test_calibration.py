"""Open-loop ride calibration and ``fogwind calibrate ride`` (thesis 3.5)."""

from __future__ import annotations

import pytest

from fogwind.machine.ride_calibration import THESIS_ACCURACY_G, THESIS_REPEATABILITY_G, calibrate_ride


@pytest.mark.parametrize("unit", ["A", "B"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_repeatability_and_accuracy_meet_the_thesis(params, unit, seed):
    rep = calibrate_ride(params, unit, seed=seed, with_residuals=False)
    assert rep.repeatability_g <= THESIS_REPEATABILITY_G
    assert rep.accuracy_g <= THESIS_ACCURACY_G
    sp = rep.set_points_g
    assert all(b - a == pytest.approx(1.0) for a, b in zip(sp, sp[1:]))      # 1 g apart
    # the fit recovers the unit's dancer motor gain
    assert rep.fit.gain_g_per_cmd == pytest.approx(params.units[unit].dancer_motor_gain_g_per_cmd, rel=0.03)


def test_wrong_channel_calibration_misses_the_accuracy(params):
    """Calibrated through the other channel's thermal compensation, the fit is offset."""
    rep = calibrate_ride(params, "A", "B", seed=0, with_residuals=False)
    assert rep.accuracy_g > 2 * THESIS_ACCURACY_G


def test_uncalibrated_nominal_command_is_worse(params):
    from fogwind.machine.dancer_motor import ideal_tension_g

    cal = params.units["A"]
    errors = [abs(ideal_tension_g(cal, t / 1.0) - t) for t in params.ride_calibration.set_points_g]
    assert max(errors) > THESIS_ACCURACY_G    # command = tension (gain 1 assumed): off


def test_cli_json_keys(cli, tmp_path):
    png = tmp_path / "ride.png"
    res = cli("calibrate", "ride", "--unit", "B", "--json", "--plot", png)
    assert res.code == 0, res.err
    data = res.json()
    assert set(data) == {"unit", "channel", "plant", "fit", "repeatability", "accuracy", "residuals", "plot"}
    assert data["repeatability"]["plus_minus_g"] <= 0.1 and data["accuracy"]["max_abs_error_g"] <= 0.4
    assert {r["speed_dps"] for r in data["residuals"]} == {60.0, 270.0}
    assert png.stat().st_size > 10_000


def test_cli_text_and_bad_input(cli, tmp_path):
    res = cli("calibrate", "ride")
    assert res.code == 0 and "repeatability at 6 g" in res.out
    bad = tmp_path / "m.toml"
    bad.write_text("[shaft]\nmax_speed_dps = -1\n")
    res = cli("calibrate", "ride", "--machine", bad)
    assert res.code == 2 and str(bad) in res.err and "Traceback" not in res.err
    res = cli("calibrate", "ride", "--unit", "C")
    assert res.code == 2 and "--unit must be A or B" in res.err


def test_kernel_plant_calibration_is_bounded_by_the_dancer_friction(params):
    """On the tension kernel the braked dancer sticks within its coulomb band: a resting
    tension within +-F_c/2 of half the motor force, so no open-loop error exceeds F_c."""
    from fogwind import units
    from fogwind.machine.tension_link import chapter4_calibration

    plant, _ = chapter4_calibration()
    rep = calibrate_ride(params, "A", seed=0, with_residuals=False, plant="kernel")
    assert rep.plant == "kernel"
    assert rep.accuracy_g <= units.n_to_gf(plant.coulomb_friction_N)
    assert all(params.tension.min_tension_g < v for v in rep.accuracy_values_g)

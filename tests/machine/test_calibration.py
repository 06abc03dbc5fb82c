"""Open-loop ride calibration and ``fogwind calibrate ride`` (thesis 3.5), on the twin's
tension kernel (the supply-unit model's dancer coulomb friction) unless a test says otherwise."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from fogwind import units
from fogwind.machine.dancer_motor import ideal_tension_g
from fogwind.machine.ride_calibration import (THESIS_ACCURACY_G, THESIS_REPEATABILITY_G, RidePlant,
                                              calibrate_ride)
from fogwind.tension.unit_model import load_unit_model

import numpy as np


def friction_g() -> float:
    """The kernel's dancer coulomb friction as a tension band width [g] (force / 2 each way)."""
    return units.n_to_gf(load_unit_model().plant.coulomb_friction_N)


def with_ride_calibration(params, **update):
    return params.model_copy(update={"ride_calibration": params.ride_calibration.model_copy(update=update)})


def with_unit(params, unit, **update):
    return params.model_copy(update={"units": {**params.units, unit: params.units[unit].model_copy(update=update)}})


@pytest.mark.parametrize("unit", ["A", "B"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_kernel_calibration_meets_the_thesis(params, unit, seed):
    rep = calibrate_ride(params, unit, seed=seed, with_residuals=False)
    assert rep.plant == "kernel" and rep.approach == "ramp"
    assert rep.repeatability_g <= THESIS_REPEATABILITY_G
    assert rep.accuracy_g <= THESIS_ACCURACY_G
    sp = rep.set_points_g
    assert all(b - a == pytest.approx(1.0) for a, b in zip(sp, sp[1:]))      # 1 g apart
    # the fit recovers the unit's dancer-motor gain and carries the friction offset:
    # approached from above, the braked dancer rests at the top edge of its stick band
    assert rep.fit.gain_g_per_cmd == pytest.approx(params.units[unit].dancer_motor_gain_g_per_cmd, rel=0.03)
    assert rep.fit.offset_g == pytest.approx(friction_g() / 2, abs=0.25)   # (+ the cogging's mean)
    assert rep.accuracy_g <= THESIS_ACCURACY_G


@settings(max_examples=15, deadline=None)
@given(st.lists(st.floats(3.5, 11.0), min_size=1, max_size=5))
def test_ramped_approach_ends_at_the_band_edge_whatever_came_before(params, commands):
    """Physics of the approach: each trial's true resting tension is the motor force / 2
    plus half the friction band (the dancer crept down to it), independent of history."""
    su = RidePlant(params, "A", "A", np.random.default_rng(0))
    cal = params.units["A"]
    offsets = []
    for c in commands:
        true, _ = su.trial(c)
        offsets.append(true - ideal_tension_g(cal, c))
    # near the kinetic edge of the stick band and below its breakaway edge (the creep may
    # overshoot the kinetic edge: 0.1 g at the shipped levels); what came before moves it only
    # within the breakaway's share of the band, (F_s - F_c) / 2
    fs_g = friction_g() * load_unit_model().plant.static_friction_ratio
    assert max(offsets) - min(offsets) < (fs_g - friction_g()) / 2 + 0.03
    assert friction_g() / 2 - 0.15 <= min(offsets) and max(offsets) <= fs_g / 2 + 0.03
    assert su.dancer_extent_m < load_unit_model().plant.travel_max - 1e-3      # never leaning on an end stop


def test_step_approach_lands_anywhere_in_the_band(params):
    """The thesis's literal 'motor off, then the command' on the kernel: the resting
    tension depends on the step, so the fitted line cannot be inverted to +-0.4 g."""
    rep = calibrate_ride(params, "A", seed=0, with_residuals=False, approach="step")
    assert rep.approach == "step"
    assert rep.accuracy_g > THESIS_ACCURACY_G
    assert rep.accuracy_g <= friction_g() / 2 + 0.5     # but bounded by the band (+ cogging)


@pytest.mark.parametrize("fraction", [0.2, 0.4])
def test_approach_shorter_than_the_band_misses(params, fraction):
    """From well under the band width (the model's breakaway friction) above, the dancer need
    not break away."""
    from_g = fraction * friction_g()
    rep = calibrate_ride(with_ride_calibration(params, approach_from_g=from_g), "A", seed=0, with_residuals=False)
    assert rep.accuracy_g > THESIS_ACCURACY_G


def test_without_cogging_the_procedure_is_exact(params):
    """The accuracy figure is the motor's cogging (a twin constant) that a line cannot
    follow: without it the friction-aware procedure is accurate to a few tens of mg (where in
    the breakaway's band the dancer comes to rest is what is left)."""
    rep = calibrate_ride(with_unit(params, "A", dancer_motor_cogging_g=0.0), "A", seed=0, with_residuals=False)
    assert rep.accuracy_g < 0.05 and rep.fit.rms_g < 0.05


def test_equilibrium_plant_has_no_friction_offset(params):
    """The twin's friction-free dry-run model: same fit but for the friction offset."""
    eq = calibrate_ride(params, "B", seed=0, with_residuals=False, plant="equilibrium")
    kn = calibrate_ride(params, "B", seed=0, with_residuals=False, plant="kernel")
    assert kn.fit.offset_g - eq.fit.offset_g == pytest.approx(friction_g() / 2, abs=0.05)
    assert eq.fit.gain_g_per_cmd == pytest.approx(kn.fit.gain_g_per_cmd, abs=0.01)
    assert eq.accuracy_g <= THESIS_ACCURACY_G


def test_wrong_channel_calibration_misses_the_accuracy(params):
    """Calibrated through the other channel's thermal compensation, the fit is offset."""
    rep = calibrate_ride(params, "A", "B", seed=0, with_residuals=False)
    assert rep.accuracy_g > 2 * THESIS_ACCURACY_G


def test_uncalibrated_nominal_command_is_worse(params):
    cal = params.units["A"]
    errors = [abs(ideal_tension_g(cal, t / 1.0) - t) for t in params.ride_calibration.set_points_g]
    assert max(errors) > THESIS_ACCURACY_G    # command = tension (gain 1 assumed): off


def test_cli_json_keys(cli, tmp_path):
    png = tmp_path / "ride.png"
    res = cli("calibrate", "ride", "--unit", "B", "--json", "--plot", png)
    assert res.code == 0, res.err
    data = res.json()
    assert set(data) == {"unit", "channel", "plant", "approach", "duration_s", "fit", "repeatability",
                         "accuracy", "residuals", "plot"}
    assert data["plant"] == "kernel" and data["approach"] == "ramp"
    assert data["repeatability"]["plus_minus_g"] <= 0.1 and data["accuracy"]["max_abs_error_g"] <= 0.4
    assert len(data["accuracy"]["load_cell_g"]) == len(data["accuracy"]["set_points_g"])
    assert {r["speed_dps"] for r in data["residuals"]} == {60.0, 270.0}
    assert png.stat().st_size > 10_000


def test_cli_step_approach(cli):
    res = cli("calibrate", "ride", "--approach", "step", "--json")
    assert res.code == 0, res.err
    assert res.json()["accuracy"]["max_abs_error_g"] > 0.4


def test_cli_text_and_bad_input(cli, tmp_path):
    res = cli("calibrate", "ride")
    assert res.code == 0 and "repeatability at 6 g" in res.out and "kernel plant" in res.out
    bad = tmp_path / "m.toml"
    bad.write_text("[shaft]\nmax_speed_dps = -1\n")
    res = cli("calibrate", "ride", "--machine", bad)
    assert res.code == 2 and str(bad) in res.err and "Traceback" not in res.err
    res = cli("calibrate", "ride", "--unit", "C")
    assert res.code == 2 and "--unit must be A or B" in res.err
    res = cli("calibrate", "ride", "--plant", "static")
    assert res.code == 2 and "--plant must be kernel or equilibrium" in res.err
    res = cli("calibrate", "ride", "--approach", "dither")
    assert res.code == 2 and "--approach must be ramp or step" in res.err
    from fogwind.machine.params import default_machine_path

    toml = tmp_path / "dither.toml"
    toml.write_text(default_machine_path().read_text().replace('approach = "ramp"', 'approach = "dither"'))
    res = cli("calibrate", "ride", "--machine", toml)
    assert res.code == 2 and "ride_calibration.approach" in res.err and "Traceback" not in res.err

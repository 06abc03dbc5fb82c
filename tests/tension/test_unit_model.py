"""The one supply-unit model: its file and profiles, the physics it settles, and its
injection into every caller (the twin, its dry run, scenarios)."""

from __future__ import annotations

from fogwind.tension.plant import NO_GUIDE_WHEEL

import math

import numpy as np
import pytest

from fogwind import units
from fogwind.errors import InputError
from fogwind.tension import kernel as K
from fogwind.tension.unit_model import load_unit_model, model_tables, shipped_models

EXAMPLE_R = 0.0475   # examples/strategic_quadrupole.toml: the 95 mm mandrel
SPEED_90 = units.dps_to_rads(90.0)


def test_profiles_are_one_machine_with_and_without_its_measured_disturbances():
    assert "thesis" in shipped_models()
    machine = load_unit_model("thesis", "machine")
    ideal = load_unit_model("thesis", "idealized")
    assert machine.disturbances.enabled and not ideal.disturbances.enabled
    # everything else is the same model: loops, gains, sensors, the thesis's noise, and the plant
    # but for the thesis's listed simplifications (4.1: stiff segment 3, negligible guide wheel;
    # its SIMULINK supply spool had viscous friction only)
    for table in ("controller", "sensors", "noise"):
        assert getattr(machine, table) == getattr(ideal, table), table
    assert machine.plant.guide_wheel_dynamic and not ideal.plant.guide_wheel_dynamic
    simplified = machine.plant.model_copy(update={**NO_GUIDE_WHEEL, "supply_coulomb_Nm": 0.0})
    assert simplified == ideal.plant
    assert machine.disturbances.model_copy(update={"enabled": False}) == ideal.disturbances


def test_the_scenarios_of_both_reproductions_run_that_one_model():
    from fogwind.tension.simulate import load_scenario

    ch4 = load_scenario("slowzone_friction_noise").unit_model()
    s43 = load_scenario("pid_slowzone").unit_model()
    machine = load_unit_model("thesis", "machine")
    assert ch4.controller == s43.controller == machine.controller
    assert s43.plant == machine.plant
    assert ch4.plant == load_unit_model("thesis", "idealized").plant


@pytest.mark.parametrize("text,match", [
    ("[plantt]\nk1 = 1.0\n", r"m\.toml: plantt: unknown table"),
    ("[plant]\nk1 = -1.0\n", r"m\.toml \[profiles\.machine\]: plant\.k1: Input should be greater than 0"),
    ("[plant]\nc1 = -0.1\n", r"plant\.c1: Input should be greater than or equal to 0"),
    ("[controller.loop2]\nkp = 1\nout_min = -1\nout_max = 1\nfilter_hz = 600.0\n",
     r"controller: Value error, loop2\.filter_hz \(600 Hz\) must be below half the sample rate"),
    ("[plant]\nk1 = 1.0\n[profiles.machine.plant]\nkk = 2\n", r"plant\.kk: unknown key"),
])
def test_bad_model_files_name_the_file_profile_and_key(tmp_path, text, match):
    path = tmp_path / "m.toml"
    path.write_text(text + ("" if "profiles.machine" in text else "[profiles.machine]\n"))
    with pytest.raises(InputError, match=match):
        load_unit_model(path, "machine")


def test_a_profile_the_file_does_not_define_is_named(tmp_path):
    path = tmp_path / "m.toml"
    path.write_text("[plant]\nk1 = 1.0\n[profiles.idealized]\n")
    with pytest.raises(InputError, match=r"m\.toml: profiles\.machine: no such profile \(profiles: idealized\)"):
        load_unit_model(path, "machine")
    with pytest.raises(InputError, match=r"nowhere\.toml: no such model file"):
        model_tables(tmp_path / "nowhere.toml")


# --- the physics ---------------------------------------------------------------------

def test_pulley_drag_is_the_thesis_matrix_reading_and_negligible():
    """B_rd as the printed A matrix places it: R10 on the fiber speed, i.e. 2e-4 r_d^2 on
    the pulley's rotation; at 90 dps on the example coil the strands differ by < 0.01 g."""
    p = load_unit_model().plant
    assert p.B_rd == pytest.approx(2e-4 * p.r_d**2, rel=1e-3)
    split_g = units.n_to_gf(p.B_rd * SPEED_90 * EXAMPLE_R / p.r_d**2)
    assert split_g < 0.01


def _constant_speed_record(model, seconds=12.0, speed=SPEED_90 * EXAMPLE_R):
    plant, cfg = model.plant.model_copy(update={"coulomb_friction_N": 0.0}), model.controller
    n = int(round(seconds / cfg.dt))
    ramp = np.minimum(np.arange(n) * cfg.dt / 0.2, 1.0)
    f_p = speed * np.r_[np.zeros(500), ramp[: n - 500]]
    c = K.controller_array(cfg, plant, tension_limit_N=2.0, decimation=1)
    x = K.initial_state(plant, units.gf_to_n(6.0), 0.0, gain1=cfg.gain1)
    out = K.output_buffer(n, 1)
    rows, div = K.step_closed_loop(x, plant.to_array(), c, K.settings_array(tension_set_N=units.gf_to_n(6.0)),
                                   f_p, np.zeros(n), np.zeros(n), out)
    assert div < 0
    return plant, f_p, out[:rows]


def test_load_cell_strand_and_the_thesis_strand_differ_by_the_pulleys_equation():
    """fogwind's T_f is segment 2 (the load cell's); the thesis's C reads segment 1. In
    steady winding T2 - T1 = B_rd F_p / r_d^2; while the fiber accelerates the pulley's
    inertia adds J_d a / r_d^2 (0.4 g at 480 dps^2 on the example coil)."""
    model = load_unit_model()
    plant, f_p, rec = _constant_speed_record(model)
    steady = slice(len(f_p) - 2000, len(f_p))
    split = rec[steady, K.O_TTRUE] - rec[steady, K.O_T1]
    np.testing.assert_allclose(split.mean(), plant.B_rd * f_p[-1] / plant.r_d**2, rtol=0.05, atol=1e-7)
    ramp = slice(500, 700)   # the 0.2 s start ramp: the product fiber accelerates at speed / 0.2 s
    inertial = plant.J_d * (f_p[-1] / 0.2) / plant.r_d**2
    peak = np.abs(rec[ramp, K.O_TTRUE] - rec[ramp, K.O_T1]).max()
    assert 0.3 * inertial < peak < 2.0 * inertial   # the dancer's motion adds to the pulley's acceleration


def test_soft_path_keeps_shaft_vibration_out_of_the_true_tension():
    """The reason the 59.62 Hz line is a measurement disturbance: through the soft, damped
    path, 1 g of tension at 60 Hz would need the product fiber to swing ~0.3 mm."""
    import control

    from fogwind.tension.plant import linear_matrices

    A, B, C, D = linear_matrices(load_unit_model().plant)
    g = control.ss(A, B, C, D)
    w = 2 * math.pi * 59.62
    t_per_mps = abs(g(1j * w)[0, 2])               # N of tension per m/s of fiber speed
    swing_m = units.gf_to_n(1.0) / t_per_mps / w   # amplitude of the fiber's motion for 1 g
    assert swing_m > 0.2e-3


def test_fiber_path_damping_damps_every_plant_mode():
    from fogwind.tension.plant import linear_matrices

    A, *_ = linear_matrices(load_unit_model().plant)
    ev = [e for e in np.linalg.eigvals(A) if abs(e.imag) > 1e-6]
    assert ev and min(-e.real / abs(e) for e in ev) > 0.05
    undamped = load_unit_model().plant.model_copy(update={"c1": 0.0, "c2": 0.0})
    ev0 = [e for e in np.linalg.eigvals(linear_matrices(undamped)[0]) if abs(e.imag) > 1e-6]
    assert min(-e.real / abs(e) for e in ev0) < 0.01   # without the coating's loss: nearly undamped


# --- injection ---------------------------------------------------------------------------

def test_twin_runs_the_model_it_is_given(params=None):
    from fogwind.machine.params import load_machine_params
    from fogwind.machine.twin import Twin

    params = load_machine_params()
    heavy = load_unit_model(overrides={"plant": {"coulomb_friction_N": 0.05}})
    tw = Twin(params, unit_model=heavy)
    for u in tw.units.values():
        assert u.model.plant.coulomb_friction_N == 0.05
        assert u.model.p[K.pl.P_FC] == 0.05
    dry = Twin(params, tension_model="equilibrium", unit_model=heavy)
    eq = dry.units["A"].model
    assert eq.geometry == (heavy.plant.probe_position, heavy.plant.probe_preload_N, heavy.plant.probe_stiffness,
                           heavy.plant.travel_min, heavy.plant.k1, heavy.plant.r_s)

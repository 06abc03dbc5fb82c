"""The supply-unit model's mechanisms (issue 20): each one shown to act as its physics says,
with a check that fails when the mechanism is taken out."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fogwind import units
from fogwind.tension import kernel as K
from fogwind.tension.simulate import load_scenario, run_scenario
from fogwind.tension.unit_model import load_unit_model, model_priors

T_SET = units.gf_to_n(6.0)


def _line_g(t, g, f0=59.62, half_width=2.0, after_s=1.0):
    """Amplitude [g] of the ``f0`` line in record ``g`` after ``after_s``."""
    sel = t > after_s
    x = g[sel] - g[sel].mean()
    spec = np.abs(np.fft.rfft(x)) * 2 / x.size
    f = np.fft.rfftfreq(x.size, t[1] - t[0])
    return float(np.sqrt(np.sum(spec[np.abs(f - f0) < half_width] ** 2)))


# --- 1. the main shaft's resonance reaches the coil as real tension ------------------------------

def test_the_shaft_line_is_in_the_coil_side_tension_and_goes_with_the_mode():
    """With fiber attached, the 59.62 Hz line is in what the coil receives (segment 3), not
    only in the reading; without the shaft mode it is gone from the coil, and the reading
    keeps only the sensor's own (no-fiber) tone."""
    sc = load_scenario("pid_constant")
    res = run_scenario(sc)
    coil = _line_g(res.t, res.coil_tension_g())
    reading = _line_g(res.t, res.load_cell_g())
    assert coil > 1.0 and reading > 1.0
    # the reading averages the two strands at the guide wheel: about half the coil's line
    w = sc.plant.load_cell_coil_weight
    assert reading == pytest.approx(w * coil, rel=0.25)
    still = run_scenario(sc.with_values({"disturbances.shaft_mode.rms_urad": 0.0}))
    assert _line_g(still.t, still.coil_tension_g()) < 0.05   # (the dancer's stick-slip is broadband)
    sensor_tone = sc.disturbances.load_cell.tone_59_g + sc.disturbances.spinning.resonance_g  # no-fiber records
    assert _line_g(still.t, still.load_cell_g()) < 1.5 * sensor_tone


def test_the_reading_is_the_solved_target_and_the_coil_receives_more():
    """At the commissioned values the mode's excitation was solved so the reading's raw std is
    the thesis's 1.53 g (Fig. 4.19, consumed); the coil-side raw std is what the model predicts
    from it. (The calibration now samples the excitation: tests/tension/commissioned.py.)"""
    from tests.tension.commissioned import COMMISSIONED

    m = run_scenario(load_scenario("pid_constant").with_values(COMMISSIONED)).metrics
    assert m["std_measured_g"] == pytest.approx(1.53, rel=0.03)
    assert m["std_coil_g"] > m["std_measured_g"]
    assert m["mean_coil_g"] == pytest.approx(6.0, abs=0.2)


def test_idealized_conditions_take_the_thesis_assumption_coil_equals_load_cell_segment():
    """Chapter 4 (the thesis's SIMULINK assumptions: segment 3 stiff, guide wheel negligible):
    the coil receives exactly the load cell's segment tension."""
    res = run_scenario(load_scenario("slowzone_friction_noise"))
    assert not res.scenario.plant.guide_wheel_dynamic
    np.testing.assert_array_equal(res.signals["tension_coil_N"], res.signals["tension_N"])


def test_the_guide_wheel_inertia_carries_the_acceleration_between_the_strands():
    """While the fiber accelerates, segment 3 carries segment 2's tension plus the force that
    accelerates the guide wheel's rim: T3 - T2 = (J_g / r_g^2) a (+ its drag)."""
    model = load_unit_model()
    plant = model.plant.model_copy(update={"coulomb_friction_N": 0.0})
    cfg = model.controller
    n, dt = 3000, cfg.dt
    a = 0.3   # m/s^2: 480 dps^2 on a 36 mm coil
    f_p = np.r_[np.zeros(500), a * dt * np.arange(1, 1001), np.full(1500, a * dt * 1000)]
    c = K.controller_array(cfg, plant, decimation=1)
    x = K.initial_state(plant, T_SET, gain1=cfg.gain1)
    out = K.output_buffer(n, 1)
    rows, div = K.step_closed_loop(x, plant.to_array(), c, K.settings_array(tension_set_N=T_SET),
                                   f_p, np.zeros(n), np.zeros(n), out)
    assert div < 0
    ramp = slice(800, 1500)   # well inside the ramp (the wheel's own 56 Hz mode rung down)
    diff = out[ramp, K.O_TCOIL] - out[ramp, K.O_TTRUE]
    m_g = plant.guide_wheel_inertia / plant.guide_wheel_radius ** 2
    b_g = plant.guide_wheel_drag_Nms / plant.guide_wheel_radius ** 2
    expect = m_g * a + b_g * f_p[ramp].mean()
    # (10 %: the wheel and the fiber path exchange T2 and the rim speed once per 1 ms period)
    assert diff.mean() == pytest.approx(expect, rel=0.1)
    assert diff.mean() > 0.5 * units.gf_to_n(0.1)   # a real share of the thesis's 6 g
    steady = slice(2800, 3000)
    drag = plant.guide_wheel_drag_Nms * f_p[-1] / plant.guide_wheel_radius ** 2
    assert (out[steady, K.O_TCOIL] - out[steady, K.O_TTRUE]).mean() == pytest.approx(drag, abs=1e-6)


# --- the load cell reads only the sensor noise the thesis measured without fiber -----------------

@pytest.mark.parametrize("name, thesis_g", [("noise_rest", 0.07), ("noise_spinning", 0.1544)])
def test_without_fiber_the_load_cell_reads_the_thesis_noise(name, thesis_g):
    m = run_scenario(load_scenario(name)).metrics
    assert m["std_measured_g"] == pytest.approx(thesis_g, rel=0.05)
    assert m["std_coil_g"] == 0.0   # nothing is wound


# --- 2. friction: breakaway on the dancer, and dither -------------------------------------------

def _dancer_pushed(delta_N, seconds=0.5):
    """The dancer at rest (spool braked, loops off) with ``delta_N`` more dancer force than
    the fiber balances: the record."""
    plant = load_unit_model("thesis", "idealized").plant
    cfg = load_unit_model().controller
    n = int(round(seconds / cfg.dt))
    x = K.initial_state(plant, T_SET, gain1=cfg.gain1)
    x[K.K_FMODE] = K.pl.FRICTION_STICK
    flags = K.settings_array(loop1=False, loop2=False, brake=True, dancer_bias_N=2 * T_SET + delta_N)
    out = K.output_buffer(n, 1)
    c = K.controller_array(cfg, plant, decimation=1)
    rows, div = K.step_closed_loop(x, plant.to_array(), c, flags, np.zeros(n), np.zeros(n), np.zeros(n), out)
    assert div < 0
    return plant, out[:rows]


def test_breakaway_friction_sticks_below_the_static_level_and_slides_above():
    plant, _ = _dancer_pushed(0.0)
    fc, fs = plant.coulomb_friction_N, plant.coulomb_friction_N * plant.static_friction_ratio
    assert fs > 1.1 * fc
    _, held = _dancer_pushed(0.5 * (fc + fs))         # above the kinetic level, below the static
    assert np.all(held[:, K.O_VD] == 0.0)
    assert np.abs(held[:, K.O_FFRIC]).max() > fc       # friction holds more than it slides with
    _, moved = _dancer_pushed(1.1 * fs)               # above the static level: it breaks away
    sliding = moved[:, K.O_VD] != 0.0
    assert sliding.any() and moved[:, K.O_XD].max() > 1e-5
    np.testing.assert_allclose(np.abs(moved[sliding, K.O_FFRIC]), fc, rtol=1e-9)  # kinetic while sliding


def test_noise_dithers_the_breakaway_friction_as_in_the_thesis():
    """Figs 4.7/4.8: with friction, the load-cell noise lowers the std (dither), over noise
    realisations; the benefit grows with the breakaway above the kinetic level."""
    def stds(ratio):
        over = {"plant.static_friction_ratio": ratio}
        alone = run_scenario(load_scenario("slowzone_friction").with_values(over)).metrics["std_g"]
        noisy = [run_scenario(load_scenario("slowzone_friction_noise").with_values(over), seed_offset=s).metrics["std_g"]
                 for s in range(3)]
        return alone, noisy
    alone, noisy = stds(load_unit_model().plant.static_friction_ratio)
    assert max(noisy) < alone
    plain_alone, plain_noisy = stds(1.0)
    strong_alone, strong_noisy = stds(2.0)
    assert (strong_alone - np.mean(strong_noisy)) > 2 * (plain_alone - np.mean(plain_noisy))


def test_supply_spool_friction_is_held_by_the_steady_supply_torque():
    """In steady winding the supply motor holds the fiber, its viscous drag and its coulomb
    friction: E_s = B_rs w_s + tau_cs - r_s T1."""
    plant = load_unit_model().plant
    assert plant.supply_coulomb_Nm > 0
    v = 0.06
    _, e_s, _ = K.pl.steady_state(plant, T_SET, v)
    w_s = v / plant.r_s
    t1 = T_SET - plant.B_rd * (v / plant.r_d) / plant.r_d
    assert e_s == pytest.approx(plant.B_rs * w_s + plant.supply_coulomb_Nm - plant.r_s * t1, rel=1e-12)


# --- 3. the analog feedforward, tuned by the thesis's rule ----------------------------------------

def test_the_potentiometer_sits_at_the_least_transients():
    """The shipped analog gain is where the thesis's rule puts it: the tension transients are
    larger on both sides of it (same noise, loop gains unchanged)."""
    from fogwind.tension.commissioning import transient_error_g

    sc = load_scenario("ff_slowzone")
    g0 = sc.controller.feedforward.analog_gain

    def err(g):
        return transient_error_g(run_scenario(sc.with_values({"controller.feedforward.analog_gain": g})))
    e0 = err(g0)
    assert err(g0 - 0.15) > e0 and err(g0 + 0.15) > e0
    assert err(0.0) > e0   # the feedforward does lower the transients


def test_the_tuning_rule_finds_the_least_of_its_grid():
    from fogwind.tension.commissioning import tune_analog_gain

    t = tune_analog_gain("ff_slowzone", grid=(0.0, 0.5, 1.0, 1.5), refine=2)
    i = int(np.argmin(t.errors_g))
    assert t.grid[0] < t.gain < t.grid[-1]
    assert abs(t.gain - t.grid[i]) <= 0.25 + 1e-9
    assert min(t.errors_g) < t.errors_g[0]


def test_the_theta_command_carries_the_theta_loops_own_work():
    """What the analog circuit reads: the command holds the axis's friction at speed and the
    ride clamps' unbalance, not only the acceleration (thesis 4.3.3)."""
    from fogwind.tension.machine_disturbances import ThetaAxisMotion

    ax = load_unit_model().disturbances.theta_axis
    n, dt = 20_000, 1e-3
    w = np.full(n + 1, units.dps_to_rads(90.0))
    th = w[:n] * dt * np.arange(n)
    _, _, cmd, _ = ThetaAxisMotion(ax, dt, 0.0, w[0]).advance(th, w[:n], w[n])
    steady = cmd[4000:20000]   # four whole revolutions (4 s each): the unbalance averages out
    assert steady.mean() == pytest.approx(ax.viscous_Nms * w[0] + ax.coulomb_Nm, rel=0.05)
    assert 0.5 * (steady.max() - steady.min()) == pytest.approx(ax.unbalance_Nm, rel=0.1)


# --- 4. loops a commissioning engineer leaves ---------------------------------------------------

def test_the_shipped_loops_have_the_margins_of_a_tuned_loop():
    from fogwind.tension.loop_design import analyse

    m = load_unit_model()
    a = analyse(m.plant, m.controller)
    assert a.stable and a.loop1_alone_stable   # loop 1 is tuned first, alone
    for loop in (a.loop1, a.loop2):
        assert loop.modulus_margin >= 0.5      # |S| <= 2
        assert loop.gain_margin_db >= 6.0
        assert loop.phase_margin_deg >= 30.0


def test_no_gain_sits_on_its_priors_bounds():
    m = load_unit_model()
    priors = model_priors()
    for key in ("controller.loop1.kd", "controller.loop2.kd", "controller.loop2.filter_hz", "controller.loop2.kp"):
        lo, hi = priors[key].bounds()
        value = getattr(getattr(m.controller, key.split(".")[1]), key.split(".")[2])
        assert lo * 1.05 < value < hi / 1.05, key
    assert m.controller.loop2.filter_hz < 0.5 * 0.5 / m.controller.dt   # well below Nyquist


def test_every_calibrated_parameter_has_a_prior_with_a_source_and_a_default_inside_it():
    sc = load_scenario("pid_constant")
    for key, prior in model_priors().items():
        assert prior.source and prior.unit is not None
        top, *rest = key.split(".")
        value = getattr(sc, top)
        for part in rest:
            value = getattr(value, part)
        lo, hi = prior.bounds()
        assert lo <= value <= hi, (key, value, lo, hi)
    assert "disturbances.fiber.vibration_std_g" not in model_priors()   # the painted line is gone
    assert not math.isnan(sc.disturbances.shaft_mode.rms_urad)

"""The riding unit's fiber-break monitor at high shaft speed: no false trip on a healthy
fiber (the slack level allows for the eq.-5 residual), a break still caught within the
debounce (the collapse test), and a refusal where the collapse test could miss one."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind import units
from fogwind.machine import faults as fl
from fogwind.machine import sequences
from fogwind.machine.refusals import FaultStop, Refusal
from fogwind.machine.ride import residual_amplitude_g

SET_G = 20.0   # the paying unit's set tension: the pulley-drag limit then allows 300 dps on the hub


def _b_riding_off(params):
    """A pays out in ACTIVE (20 g), B rides clamp 2 in OFF (3 g)."""
    from conftest import make_ready

    tw = make_ready(params)
    tw.set_tension("A", SET_G)
    return tw


def _a_riding_active(params):
    """B pays out in ACTIVE (20 g), A rides clamp 1 in RIDE_ACTIVE (6 g ride tension)."""
    from conftest import make_ready

    tw = make_ready(params)
    sequences.swap(tw, "A", 1, "B", 2)
    tw.set_tension("B", SET_G)
    return tw


def _sample_s(params, tw):
    return params.tension.control_period_s * tw.decim


@pytest.mark.parametrize("speed", [200.0, 250.0, 300.0])
def test_healthy_fiber_riding_in_ride_active_never_trips(params, spin_signals, speed):
    """Unit A rides in RIDE_ACTIVE while the shaft spins up to 200-300 dps, dwells there for
    several ripple periods and stops: no fault; its reading stays within the residual bound
    B(w) of the true tension at every sample."""
    tw = _a_riding_active(params)
    sig = spin_signals(tw, speed, 3.0)
    assert tw.fault is None and tw.status()["units"]["A"]["state"] == "RIDE_ACTIVE"
    bound = fl.ride_residual_bound_g(sig["shaft_dps"], params.ride_load_cell, params.faults)
    dip = sig["tension_A_g"] - sig["load_cell_A_g"]
    assert np.all(dip <= bound)


@pytest.mark.parametrize("speed", [200.0, 250.0, 300.0])
def test_healthy_fiber_riding_in_off_never_trips_or_is_refused(params, spin_signals, snapshot_of, speed):
    """Unit B rides in OFF (3.00 g): at 200 dps its reading dips under min_tension_g (the old
    fixed slack level tripped there) yet nothing trips; where the collapse test's floor
    T_c(w) exceeds its 3 g (300 dps) the spin is refused, naming the unit, speed and tension,
    and nothing changes."""
    tw = _b_riding_off(params)
    hold = units.n_to_gf(tw.units["B"].model.tension_N())
    floor = fl.ride_break_floor_g(speed, params.ride_load_cell, params.faults, _sample_s(params, tw))
    if hold < floor:
        before = snapshot_of(tw)
        with pytest.raises(Refusal, match=rf"riding unit B holds {hold:.2f} g \(OFF\); at {speed:g} dps.*"
                                          rf"needs at least {floor:.2f} g"):
            tw.spin(speed)
        assert snapshot_of(tw) == before
    else:
        sig = spin_signals(tw, speed, 3.0)
        assert tw.fault is None
        steady = sig["shaft_dps"] >= speed - 1e-9
        if speed == 200.0:
            assert sig["load_cell_B_g"][steady].min() < params.tension.min_tension_g
    assert (hold < floor) == (speed == 300.0)


def test_the_fixed_slack_level_trips_on_the_healthy_riding_fiber(params, monkeypatch):
    """Must fail: without the residual allowance (bound 0: the slack level is min_tension_g
    again) the healthy riding OFF fiber of B trips the fiber-break monitor at 200 dps."""
    monkeypatch.setattr(fl, "ride_residual_bound_g", lambda w, ride, p: np.zeros_like(np.asarray(w, float)))
    tw = _b_riding_off(params)
    with pytest.raises(FaultStop) as exc:
        tw.spin(200.0)
        tw.dwell(3.0)
    assert exc.value.report["kind"] == "fiber_break" and exc.value.report["target"] == "B"


# breaks at four phases of the ripple (period 360 / (2 w): 0.72 s at 250 dps, 0.9 s at 200)
BREAK_CASES = [("A", 250.0, d) for d in (0.1, 0.28, 0.46, 0.64)] + [("B", 200.0, d) for d in (0.1, 0.33, 0.55, 0.78)]


@pytest.mark.parametrize(("unit", "speed", "delay_s"), BREAK_CASES)
def test_break_on_the_riding_unit_at_speed_is_caught_within_the_debounce(params, unit, speed, delay_s):
    """A break on riding unit A (RIDE_ACTIVE) at 250 dps, or on B riding in OFF (3 g, just
    above its floor T_c = 2.87 g) at 200 dps, where the slack level is below zero, is caught
    as a fiber break within the debounce plus two samples at four phases of the ripple."""
    tw = _a_riding_active(params) if unit == "A" else _b_riding_off(params)
    tw.spin(speed)
    t_fault = tw.time_s + delay_s
    tw.inject_fault("fiber_break", at_s=t_fault, target=unit)
    with pytest.raises(FaultStop) as exc:
        tw.dwell(2.0)
    rep = exc.value.report
    assert rep["kind"] == "fiber_break" and rep["target"] == unit
    latency = rep["detected_s"] - t_fault
    assert 0.0 <= latency <= params.faults.detect_fiber_break_s + 2 * _sample_s(params, tw), latency
    assert rep["within_bound"]


def test_residual_bound_and_floor_figures(params):
    """B(w) = r(w) + 3 sigma and T_c(w) at the speeds the docs quote; both grow with speed;
    the speed a 3 g OFF unit is allowed is where T_c crosses 3 g."""
    ride, fp = params.ride_load_cell, params.faults
    sigma = fl.ride_noise_std_g(ride)
    assert sigma == pytest.approx(math.hypot(0.07, 0.10))
    assert fl.ride_residual_bound_g(0.0, ride, fp) == pytest.approx(3 * sigma)
    assert fl.ride_residual_bound_g(300.0, ride, fp) == pytest.approx(2.07 * 3.0**0.3 + 3 * sigma)
    floors = [fl.ride_break_floor_g(w, ride, fp, 0.002) for w in (0.0, 150.0, 250.0, 300.0)]
    assert floors == sorted(floors)
    assert [round(f, 2) for f in floors] == [2.52, 2.76, 2.99, 3.12]
    v = fl.ride_break_max_speed_dps(3.0, 300.0, ride, fp, 0.002)
    assert fl.ride_break_floor_g(v, ride, fp, 0.002) == pytest.approx(3.0, abs=1e-9)
    assert fl.ride_break_max_speed_dps(3.5, 300.0, ride, fp, 0.002) == 300.0
    assert fl.ride_break_max_speed_dps(2.0, 300.0, ride, fp, 0.002) == 0.0


@settings(max_examples=60, deadline=None)
@given(speed=st.floats(10.0, 300.0), phase=st.floats(0.0, 2 * math.pi), extra=st.floats(0.01, 10.0),
       at=st.integers(20, 900))
def test_collapse_floor_is_the_noise_free_worst_case(params, speed, phase, extra, at):
    """Noise-free ripple ``r(w) sin(2 theta + phase)``: a break from ``T = drop + swing +
    extra`` (swing = 2 r(w) sin(omega tau)) is marked by the collapse test for the whole
    debounce after the break, at any phase; ``T`` below ``drop + swing`` is missed at the
    worst phase (the swing is the exact worst case, so the floor's noise term is the margin)."""
    ride, fp = params.ride_load_cell, params.faults
    sample_s = 0.002
    lag = fl.collapse_lag(fp, sample_s)
    need = max(1, math.ceil(fp.detect_fiber_break_s / sample_s))
    r = float(residual_amplitude_g(speed, ride))
    w = math.radians(speed)
    swing = 2 * r * math.sin(w * lag * sample_s)
    noise_margin = fl.ride_break_floor_g(speed, ride, fp, sample_s) - fp.fiber_break_drop_g - swing
    assert noise_margin == pytest.approx(3 * math.sqrt(2) * fl.ride_noise_std_g(ride))
    t = np.arange(1000) * sample_s

    def caught(tension_g, ph):
        sig = tension_g + r * np.sin(2 * w * t + ph)
        sig[at:] -= tension_g
        mask, _ = fl.collapse_mask(sig, np.zeros(0), lag, fp.fiber_break_drop_g)
        return bool(mask[at:at + need].all())

    assert caught(fp.fiber_break_drop_g + swing + extra, phase)
    # worst phase for the first sample after the break: sin rises by the full 2 sin(w tau)
    # from sample at - lag to sample at (phase 0 half-way between: -w tau at sample at - lag)
    worst = -w * lag * sample_s - 2 * w * (at - lag) * sample_s
    assert not caught(fp.fiber_break_drop_g + 0.5 * swing, worst)

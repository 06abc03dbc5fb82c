"""The discrete PID: limits, anti-windup, derivative filter; the feedforward torque."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind.tension import control as ctl


def run_pid(gains, setpoints, measurements, offset=0.0, dt=1e-3):
    """Drive pid_step over sequences; return outputs and integrator values."""
    integ = deriv = 0.0
    y_prev = measurements[0]
    us, integs = [], []
    for sp, y in zip(setpoints, measurements):
        u, integ, deriv, y_prev = ctl.pid_step(*gains, integ, deriv, y_prev, sp, y, offset, dt)
        us.append(u)
        integs.append(integ)
    return np.array(us), np.array(integs)


def gains(kp=0.0, ki=0.0, kd=0.0, tf=0.0, umin=-1.0, umax=1.0, tt=0.0):
    return (kp, ki, kd, tf, umin, umax, tt)


def test_proportional_and_offset():
    u, _ = run_pid(gains(kp=2.0), [1.0] * 3, [0.75] * 3, offset=0.1)
    np.testing.assert_allclose(u, 0.1 + 2.0 * 0.25)


@given(st.floats(-100, 100), st.floats(0, 50))
@settings(max_examples=50, deadline=None)
def test_output_always_within_limits(err, kp):
    u, _ = run_pid(gains(kp=kp, ki=10.0, umin=-0.3, umax=0.5), [err] * 20, [0.0] * 20)
    assert np.all(u <= 0.5) and np.all(u >= -0.3)


def test_clamping_anti_windup_stops_the_integrator_and_recovers_at_once():
    g = gains(kp=1.0, ki=100.0, umin=-1.0, umax=1.0)
    sp = [10.0] * 500 + [-0.5] * 5
    u, integ = run_pid(g, sp, [0.0] * len(sp))
    assert np.all(u[:500] == 1.0)
    assert abs(integ[499]) < 1.0 + 1e-9  # it stopped integrating once saturated
    # with the error reversed the output leaves saturation on the very next sample
    assert u[500] < 1.0
    # without anti-windup the integrator would have grown to ki * 10 * 0.5 s = 500
    assert integ[499] < 0.01 * 500


def test_back_calculation_bounds_the_integrator():
    g = gains(kp=1.0, ki=100.0, umin=-1.0, umax=1.0, tt=0.01)
    u, integ = run_pid(g, [10.0] * 2000, [0.0] * 2000)
    # steady state of I' = ki e + (u - v)/tt with v = kp e + I: I = ki e tt + u - kp e
    assert integ[-1] == pytest.approx(100.0 * 10.0 * 0.01 + 1.0 - 10.0, rel=1e-3)


def test_filtered_derivative_on_measurement():
    kd, tf, dt = 0.5, 4e-3, 1e-3
    meas = [0.0, 1.0] + [1.0] * 10
    u, _ = run_pid(gains(kd=kd, tf=tf, umin=-100, umax=100), [0.0] * len(meas), meas, dt=dt)
    assert u[0] == 0.0
    assert u[1] == pytest.approx(-kd / (tf + dt))  # backward Euler of -kd s/(tf s + 1)
    ratio = u[3] / u[2]
    assert ratio == pytest.approx(tf / (tf + dt))  # decays with the filter pole
    # a set-point step gives no derivative kick
    u2, _ = run_pid(gains(kd=kd, tf=tf, umin=-100, umax=100), [0.0, 1.0, 1.0], [0.0] * 3, dt=dt)
    np.testing.assert_allclose(u2, 0.0)


def test_gain_validation_rejects_crossed_limits():
    with pytest.raises(Exception, match="out_min"):
        ctl.PIDGains(kp=1.0, out_min=1.0, out_max=-1.0)


def test_feedforward_torque_is_the_inertial_torque():
    J_s, r_s, J_d, r_d = 9e-5, 0.02, 1.6e-6, 0.0127
    assert ctl.feedforward_torque_per_accel(J_s, r_s, J_d, r_d) == pytest.approx(J_s / r_s + r_s * J_d / r_d**2)


def test_acceleration_estimates():
    dt = 1e-3
    v = np.arange(10) * 0.002  # 2 m/s^2
    a = ctl.fiber_acceleration_from_profile(v, dt)
    np.testing.assert_allclose(a[:-1], 2.0)
    u = np.full(5, 0.1)
    np.testing.assert_allclose(ctl.fiber_acceleration_from_theta_command(u, 0.02, 0.01), 0.1 / 0.02 * 0.01)

"""The twin's feedforward signals: the speed-profile source differentiates the commanded
shaft rates (what the motion controller executes), never the axis's actual, vibrating motion."""

from __future__ import annotations

import numpy as np

from fogwind.machine.twin import Twin
from fogwind.tension.control import fiber_acceleration_from_profile


def test_the_profile_feedforward_follows_the_commanded_speed_not_the_actual():
    twin = Twin()
    model = twin.state.unit_model
    assert model.controller.feedforward.source == "profile"   # the base controller's software feedforward
    dt, r = twin.state.dt, twin.state.shaft.coil_radius
    t = np.arange(500) * dt
    w_ref = np.minimum(t * 2.0, 1.5)                           # a ramp to 1.5 rad/s, then constant
    actual = w_ref + 0.01 * np.sin(2 * np.pi * 59.62 * t)      # the shaft's resonance on top
    ff = twin.stepper.feedforward(r * actual, None, model, w_ref)
    np.testing.assert_allclose(ff, fiber_acceleration_from_profile(r * w_ref, dt), rtol=0, atol=1e-15)
    # the actual motion's derivative would carry the resonance: about 2 pi 59.62 x 0.01 r of it
    vib = fiber_acceleration_from_profile(r * actual, dt) - ff
    assert np.std(vib) > 1.0 * r
    assert twin.stepper.feedforward(np.zeros(500), None, model, w_ref) is None   # not paying out: none

"""What the supply unit can follow: tension response to a fiber-speed disturbance.

A disturbance of the product fiber's speed (the product spool's surface, ``F_p``) at
frequency ``f`` makes the load-cell tension oscillate. :func:`fiber_speed_response`
measures that amplitude on the twin (the section-4.3 supply unit with the machine's
gains, coulomb friction off so the response is linear, no noise), once with PID alone
and once with the ideal feedforward: the exact fiber acceleration, the best any
feedforward derived from the theta motor command could do. It tells which
disturbances a feedforward can cancel (``ff_over_pid`` well below 1) and how fast the
fiber would have to move to make a given tension fluctuation (``speed_for_1g_mmps``).
Units: Hz, g, mm/s.
"""

from __future__ import annotations

import numpy as np

from fogwind import units

FREQS_HZ = (1.0, 2.0, 5.0, 10.0, 16.0, 20.0, 30.0, 59.62)
RAMP_S = 1.0  # the disturbance fades in (raised cosine) so it excites no start transient
WINDING_SETTLE_S = 4.0  # discarded before the amplitude is measured
MEASURE_S = 4.0  # Hann-windowed: a lightly damped mode elsewhere does not leak in


def fiber_speed_response(freqs_hz=FREQS_HZ, cal=None, *, amplitude_mps: float = 1e-3,
                         gains: dict[str, float] | None = None,
                         fiber_stiffness_Npm: float | None = None) -> list[dict]:
    """Tension amplitude per fiber-speed amplitude at each frequency, PID and ideal FF.

    ``fiber_stiffness_Npm`` replaces both segments' stiffness (a what-if; default: the
    calibration's ``[fiber_path]`` if it has one, else the plant's, the thesis's 12.57 N/m).

    Returns one ``{"freq_hz", "pid_g_per_mmps", "ff_g_per_mmps", "ff_over_pid",
    "speed_for_1g_mmps"}`` per frequency (the last: the fiber-speed amplitude that makes
    a 1 g tension amplitude under PID).
    """
    from fogwind.analysis.experiments43 import machine_scenario
    from fogwind.analysis.sensors import load_calibration
    from fogwind.tension import kernel as K

    cal = cal or load_calibration()
    sc = machine_scenario(cal, gains)
    update = {"coulomb_friction_N": 0.0}
    if fiber_stiffness_Npm is None and cal.fiber_path is not None:
        fiber_stiffness_Npm = cal.fiber_path.stiffness_Npm
    if fiber_stiffness_Npm is not None:
        update.update(k1=fiber_stiffness_Npm, k2=fiber_stiffness_Npm)
    plant = sc.plant.model_copy(update=update)
    c = K.controller_array(sc.controller, plant, decimation=1)
    dt = sc.controller.dt
    n0, n1 = int(round(WINDING_SETTLE_S / dt)), int(round((WINDING_SETTLE_S + MEASURE_S) / dt))
    t = np.arange(n1) * dt
    ramp = 0.5 - 0.5 * np.cos(np.pi * np.clip(t / RAMP_S, 0.0, 1.0))
    hann = np.hanning(n1 - n0)
    set_n = units.gf_to_n(cal.experiment.set_point_g)
    v0 = units.dps_to_rads(cal.experiment.speed_dps) * sc.profile.winding_radius_m
    rows = []
    for f in freqs_hz:
        w = 2 * np.pi * f
        f_p = v0 + amplitude_mps * ramp * np.sin(w * t)
        accel = np.gradient(f_p, dt)
        amp = []
        for ff_on in (False, True):
            x = K.initial_state(plant, set_n, v0, gain1=sc.controller.gain1)
            out = K.output_buffer(n1, 1)
            got, diverged = K.step_closed_loop(x, plant.to_array(), c, K.settings_array(tension_set_N=set_n, feedforward=ff_on),
                                        f_p, accel, np.zeros(n1), out)
            if diverged >= 0:
                from fogwind.errors import DivergenceError

                raise DivergenceError(f"fiber-speed response at {f:g} Hz: the loop diverged at t = {(diverged + 1) * dt:.3f} s")
            tension = units.n_to_gf(out[n0:got, K.O_TTRUE])
            phasor = 2 * np.sum((tension - tension.mean()) * hann * np.exp(-1j * w * t[n0:got])) / hann.sum()
            amp.append(float(abs(phasor)) / (amplitude_mps * 1e3))
        rows.append({"freq_hz": float(f), "pid_g_per_mmps": amp[0], "ff_g_per_mmps": amp[1],
                     "ff_over_pid": amp[1] / amp[0], "speed_for_1g_mmps": 1.0 / amp[0]})
    return rows

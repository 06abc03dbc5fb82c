"""The thesis's section-4.3 experiments on the twin: records at 500 Hz for 10 s.

Each case is a shipped scenario (``tension/scenarios/<case>.toml``, conditions
``tension/conditions/section43.toml``) on the one supply-unit model in its machine
profile: the same model and gains as the chapter-4 reproduction and the machine twin,
with the machine's measured disturbances on (:mod:`fogwind.tension.machine_disturbances`).

==============  ====================================================================
noise_rest      load cell at rest, no fiber (Fig. 4.16)
noise_spinning  main shaft spinning at 90 dps, no fiber (Fig. 4.17)
noise_jog       spinning + a jog of the supply unit each revolution, no fiber (Fig. 4.18)
pid_constant    winding at constant speed, PID (Fig. 4.19)
pid_slowzone    winding with the slow zone, PID (Fig. 4.20)
ff_constant     constant speed, PID + feedforward from the theta motor command (Fig. 4.22)
ff_slowzone     slow zone, PID + that feedforward (Fig. 4.23)
==============  ====================================================================

The record is the measured (load-cell) tension, as the thesis's DAQ recorded it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fogwind import units

NOISE_CASES = ("noise_rest", "noise_spinning", "noise_jog")
WIND_CASES = ("pid_constant", "pid_slowzone", "ff_constant", "ff_slowzone")
CASES = NOISE_CASES + WIND_CASES
DAQ_RATE_HZ = 500.0   # thesis 4.3: 500 Hz for 10 s
BLOCK_S = 0.05        # thesis 4.3: averages over 50 ms


@dataclass
class CaseRecord:
    """One experiment's record at the DAQ rate."""

    name: str
    t_s: np.ndarray
    tension_g: np.ndarray  # what the DAQ records: measured load-cell tension
    shaft_deg: np.ndarray
    set_point_g: float
    jog_zone_deg: tuple[float, float]
    true_tension_g: np.ndarray | None = None  # the plant's tension (twin only)
    notes: list[str] = field(default_factory=list)


def run_case(name: str, *, seed_offset: int = 0, values: dict[str, float] | None = None) -> CaseRecord:
    """Run one case (module table) and return its 500 Hz record. ``seed_offset``: another
    noise realisation; ``values``: dotted model keys set first
    (:meth:`~fogwind.tension.simulate.Scenario.with_values`)."""
    from fogwind.tension.simulate import load_scenario, run_scenario

    if name not in CASES:
        raise ValueError(f"unknown case {name!r}; cases: {', '.join(CASES)}")
    sc = load_scenario(name)
    if values:
        sc = sc.with_values(values, f"section 4.3 case {name}")
    res = run_scenario(sc, raise_on_divergence=False, seed_offset=seed_offset)
    notes = [] if res.diverged_at_s is None else [f"the loop diverged at t = {res.diverged_at_s:.3f} s"]
    theta, _ = sc.profile.angular_speed(sc.n_steps, sc.controller.dt)
    rows = res.t.shape[0]
    shaft_deg = np.rad2deg(theta[::sc.decimation][:rows])
    set_point = units.n_to_gf(sc.tension) if sc.fiber else 0.0
    zone = (sc.profile.jog_start_deg, sc.profile.jog_start_deg + sc.profile.jog_zone_deg)
    true = units.n_to_gf(res.signals["tension_N"]) if sc.fiber else None
    return CaseRecord(name, res.t, units.n_to_gf(res.signals["tension_meas_N"]), shaft_deg, set_point, zone, true,
                      notes)

"""Automatic tuning of a unit's tension loop: identify on the machine, design with python-control.

The procedure uses only what a machine's backend gives (:class:`ExcitationBackend`): it
commands the dancer motor's force and reads the load cell, with loop 1 (dancer position
-> supply torque) closed at its gains and loop 2 open, while the machine winds at a
constant speed (so the dancer moves and its coulomb friction slips, as when winding).
On the twin the backend is :class:`TwinExcitation` (the unit model's kernel with every
measured disturbance on); a real machine would implement the same two methods.

1. Identify. The dancer force is ``gain1 T_set`` plus a multisine: :data:`N_LINES`
   log-spaced harmonics of ``1 / PERIOD_S`` between :data:`F_MIN_HZ` and :data:`F_MAX_HZ`,
   Schroeder phases, total rms ``excitation_g``. After :data:`SETTLE_PERIODS` periods, the
   load cell's and the command's spectra over :data:`AVERAGE_PERIODS` whole periods give
   the frequency response ``P(f) = T_meas / E_d`` at each line (noise and the
   measurement lines average out; nothing else is used).
2. Design. For each candidate loop-2 proportional gain (the controller set's filters,
   notch and integral time kept), the open loop ``L = C2(e^{j w dt}) P(f)`` on the
   identified points (python-control ``frd``) gives margins; the largest gain whose
   modulus margin ``min |1 + L|`` is at least ``min_modulus_margin`` and whose gain margin
   is at least ``min_gain_margin_db`` is chosen, among those whose closed loop is stable on
   the unit model's linearization (the identified lines cannot see below ``F_MIN_HZ``).
3. Check. The chosen gains on the model's linearization
   (:func:`fogwind.tension.loop_design.analyse`), reported beside the identified margins.

Units: SI inside, grams in the user-facing keys.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import control as ct
import numpy as np

from fogwind import units
from fogwind.tension.control import ControllerConfig
from fogwind.tension.loop_design import analyse, loop_tf, margins_from_response
from fogwind.tension.unit_model import SupplyUnitModel

PERIOD_S = 2.0
F_MIN_HZ = 0.5
F_MAX_HZ = 40.0
N_LINES = 40
SETTLE_PERIODS = 1
AVERAGE_PERIODS = 4
KP_CANDIDATES = tuple(np.round(np.geomspace(1.0, 30.0, 31), 3))


class ExcitationBackend(Protocol):
    """What identification needs from a machine: apply a dancer-force sequence (one value
    per control period [N], loop 2 open, loop 1 closed, winding at constant speed) and
    return the load cell's reading per period [N]."""

    dt: float

    def excite(self, dancer_force_N: np.ndarray) -> np.ndarray:
        """Apply ``dancer_force_N`` [N], one value per control period; the load cell's reading per period [N]."""


class TwinExcitation(ExcitationBackend):
    """:class:`ExcitationBackend` on the twin's kernel: the unit model winding at
    ``speed_dps`` on radius ``radius_m`` at ``tension_N``, its machine disturbances on
    (seed ``seed_offset``)."""

    def __init__(self, unit_model: SupplyUnitModel, *, speed_dps: float = 90.0, radius_m: float = 0.0391,
                 tension_N: float = units.gf_to_n(6.0), seed_offset: int = 0):
        self.model = unit_model
        self.dt = unit_model.controller.dt
        self.speed_dps, self.radius_m, self.tension_N, self.seed = speed_dps, radius_m, tension_N, seed_offset

    def excite(self, dancer_force_N: np.ndarray) -> np.ndarray:
        from fogwind.tension import kernel as K
        from fogwind.tension.machine_disturbances import LoadCellDisturbance, ThetaAxisMotion

        m, dt = self.model, self.dt
        u = np.asarray(dancer_force_N, dtype=float)
        n = u.shape[0]
        w = units.dps_to_rads(self.speed_dps)
        omega_ref = np.full(n + 1, w)
        theta_ref = w * dt * np.arange(n + 1)
        d = m.disturbances
        if d.enabled:
            _, omega, _, mode_rate = ThetaAxisMotion(d.theta_axis, dt, 0.0, w, mode=d.shaft_mode, seed=d.seed,
                                                     seed_offset=self.seed).advance(theta_ref[:n], omega_ref[:n], w)
            noise = LoadCellDisturbance(d, dt, seed_offset=self.seed).samples(omega, theta_ref[:n], jogging=False)
            omega = omega + mode_rate   # the fiber's end moves with the shaft mode too
        else:
            omega, noise = omega_ref[:n], np.zeros(n)
        f_p = omega * self.radius_m
        s = m.sensors
        c = K.controller_array(m.controller, m.plant, daq_lsb_N=s.daq_lsb_N(), daq_range_N=s.daq_range_N(),
                               encoder_lsb_m=s.encoder_lsb_m(m.plant.arm_length), decimation=1)
        x = K.initial_state(m.plant, self.tension_N, float(f_p[0]), gain1=m.controller.gain1)
        flags = K.settings_array(loop1=True, loop2=False, tension_set_N=self.tension_N)
        out = K.output_buffer(n, 1)
        ff = np.zeros(n)
        rows = 0
        for k0 in range(0, n, 2):   # the command held 2 ms: the lines stay far below its zero at 500 Hz
            k1 = min(n, k0 + 2)
            flags[K.F_BIAS_D] = u[k0]
            r, div = K.step_closed_loop(x, m.plant.to_array(), c, flags, f_p[k0:k1], ff[k0:k1], noise[k0:k1],
                                        out[rows:])
            rows += r
            if div >= 0:
                from fogwind.errors import DivergenceError

                raise DivergenceError(f"identification: the unit left its range at t = {(k0 + div + 1) * dt:.3f} s "
                                      "(lower the excitation)")
        return out[:rows, K.O_TMEAS]


def multisine(dt: float, rms_N: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One period of the excitation: ``(signal [N] per step, line frequencies [Hz], their
    bin indices)``; Schroeder phases, rms ``rms_N``. Each command is held 2 steps."""
    n = int(round(PERIOD_S / dt))
    kmin, kmax = int(math.ceil(F_MIN_HZ * PERIOD_S)), int(F_MAX_HZ * PERIOD_S)
    bins = np.unique(np.round(np.geomspace(kmin, kmax, N_LINES)).astype(int))
    t = np.arange(n) * dt
    phases = -math.pi * np.arange(1, bins.size + 1) * np.arange(bins.size) / bins.size
    sig = np.sum([np.cos(2 * math.pi * (b / PERIOD_S) * t + ph) for b, ph in zip(bins, phases)], axis=0)
    sig = np.repeat(sig[::2], 2)[:n]
    sig *= rms_N / sig.std()
    return sig, bins / PERIOD_S, bins


@dataclass
class Identification:
    """The identified frequency response ``T_meas / E_d`` (loop 1 closed) at ``freq_hz``."""

    freq_hz: np.ndarray
    response: np.ndarray
    excitation_rms_N: float

    def frd(self) -> ct.FrequencyResponseData:
        """The response as python-control frequency-response data (frequencies in rad/s)."""
        return ct.frd(self.response, 2.0 * math.pi * self.freq_hz)


def identify(backend: ExcitationBackend, unit_model: SupplyUnitModel, tension_N: float,
             excitation_g: float = 4.0) -> Identification:
    """Step 1 of the module notes on ``backend``."""
    dt = backend.dt
    period, freq, bins = multisine(dt, units.gf_to_n(excitation_g))
    total = SETTLE_PERIODS + AVERAGE_PERIODS
    u = unit_model.controller.gain1 * tension_N + np.tile(period, total)
    y = backend.excite(u)
    n = period.size
    keep = slice(SETTLE_PERIODS * n, total * n)
    U = np.fft.rfft(u[keep].reshape(AVERAGE_PERIODS, n), axis=1).mean(axis=0)
    Y = np.fft.rfft(y[keep].reshape(AVERAGE_PERIODS, n), axis=1).mean(axis=0)
    return Identification(freq, Y[bins] / U[bins], units.gf_to_n(excitation_g))


@dataclass
class TuneResult:
    """The design: chosen loop-2 gains, margins on the identified response and on the model."""

    controller: ControllerConfig
    gains: dict[str, float]
    identified: dict
    model: dict
    candidates: list[dict]
    identification: Identification

    def to_json(self) -> dict:
        return {"gains": self.gains, "identified_margins": self.identified, "model_analysis": self.model,
                "candidates": self.candidates,
                "identification": {"lines": int(self.identification.freq_hz.size),
                                   "f_min_hz": float(self.identification.freq_hz.min()),
                                   "f_max_hz": float(self.identification.freq_hz.max()),
                                   "excitation_rms_g": units.n_to_gf(self.identification.excitation_rms_N)}}


def design(ident: Identification, cfg: ControllerConfig, *, min_modulus_margin: float = 0.4,
           min_gain_margin_db: float = 6.0, plant=None) -> tuple[ControllerConfig, list[dict]]:
    """Step 2 of the module notes: the largest loop-2 ``kp`` meeting the margins (its
    integral time ``kp / ki`` kept). With ``plant`` (the unit model's), a candidate must
    also give a stable linearized closed loop: the identified lines start at
    :data:`F_MIN_HZ` and cannot see a slower instability. Raises ValueError when no
    candidate meets them."""
    dt = cfg.dt
    ti = cfg.loop2.kp / cfg.loop2.ki if cfg.loop2.ki > 0 else None
    rows, best = [], None
    for kp in KP_CANDIDATES:
        g = cfg.loop2.model_copy(update={"kp": float(kp), "ki": float(kp / ti) if ti else 0.0})
        c = ct.frequency_response(loop_tf(g, dt), 2.0 * math.pi * ident.freq_hz).complex
        m = margins_from_response(ident.freq_hz, np.asarray(c).reshape(-1) * ident.response)
        ok = m.modulus_margin >= min_modulus_margin and m.gain_margin_db >= min_gain_margin_db
        model_stable = None
        if ok and plant is not None:
            model_stable = analyse(plant, cfg.model_copy(update={"loop2": g})).stable
            ok = model_stable
        rows.append({"kp": float(kp), "ki": g.ki, **m.to_json(), "model_stable": model_stable, "meets": bool(ok)})
        if ok:
            best = g
    if best is None:
        raise ValueError(f"no loop-2 gain in {KP_CANDIDATES[0]}-{KP_CANDIDATES[-1]} meets modulus margin "
                         f">= {min_modulus_margin} and gain margin >= {min_gain_margin_db} dB on the identified plant")
    return cfg.model_copy(update={"loop2": best}), rows


def tune(unit_model: SupplyUnitModel, backend: ExcitationBackend, tension_N: float, *, excitation_g: float = 4.0,
         min_modulus_margin: float = 0.4, min_gain_margin_db: float = 6.0) -> TuneResult:
    """Identify on ``backend``, design, check on the model (steps 1-3 of the module notes)."""
    ident = identify(backend, unit_model, tension_N, excitation_g)
    cfg, rows = design(ident, unit_model.controller, min_modulus_margin=min_modulus_margin,
                       min_gain_margin_db=min_gain_margin_db, plant=unit_model.plant)
    chosen = next(r for r in reversed(rows) if r["meets"])
    gains = {"loop2_kp": cfg.loop2.kp, "loop2_ki": cfg.loop2.ki}
    return TuneResult(cfg, gains, {k: chosen[k] for k in ("gain_margin_db", "phase_margin_deg", "crossover_hz",
                                                           "modulus_margin")},
                      analyse(unit_model.plant, cfg).to_json(), rows, ident)

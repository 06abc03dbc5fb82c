"""A supply unit: its tension-control state, its tension dynamics and its load cell.

Where the unit is (carried by the positioning system, clamped on the shaft) and how it
is wired are the twin's business; the unit knows its own calibration (load-cell
thermal compensation, tuned gains, dancer motor), its current state and settings,
the ride calibration fitted for it, and any load-cell fault injected on it.
"""

from __future__ import annotations

import math

import numpy as np

from fogwind import units
from fogwind.machine.params import MachineParams, UnitCalibration
from fogwind.machine.ride import compensation_eq5, guide_wheel_load_g
from fogwind.machine.ride_calibration import RideFit
from fogwind.machine.tension_link import make_tension_model, state_phases
from fogwind.machine.unit_settings import Phase, UnitSettings
from fogwind.machine.tension_states import TensionState, check_transition
from fogwind.tension.controller_sets import BASE_CONTROLLER
from fogwind.tension.machine_disturbances import LoadCellDisturbance
from fogwind.tension.unit_model import SupplyUnitModel

LOAD_CELL_FAULTS = ("stuck", "nan", "saturation")


class SupplyUnit:
    """One supply unit, ``"A"`` or ``"B"``.

    Attributes
    ----------
    state : TensionState
        Current tension-control state (starts in OFF).
    settings : UnitSettings
        The controller settings in force now (the hold phase of ``state``, or an entry phase).
    coupled : bool
        Held by the positioning-system coupler.
    clamp : int or None
        Ride clamp (1, 2) holding it.
    """

    def __init__(self, name: str, params: MachineParams, rng: np.random.Generator, unit_model: SupplyUnitModel,
                 model: str = "kernel", seed_offset: int = 0):
        self.name = name
        self.params = params
        self.unit_model = unit_model
        self.cal: UnitCalibration = params.units[name]
        self.rng = rng
        self.state = TensionState.OFF
        self.controller = self.cal.controller or BASE_CONTROLLER   # the controller set it runs
        self.set_tension_g = params.tension.set_tension_g
        self.ride_tension_g = params.tension.ride_tension_g
        self.feedforward = False
        self.gain_overrides: dict[str, float] = {}
        self.ride_fit: RideFit | None = None
        off_bias_t = units.gf_to_n(self.cal.off_dancer_bias_g) / 2.0
        self.model = make_tension_model(unit_model, params.tension, off_bias_t, kind=model,
                                        seed=int(rng.integers(1 << 31)))
        # the load cell's reading: the machine's measured disturbances (the twin says which
        # act); its jog angle is the twin's jog zone start, theta = 0
        self.disturbance = LoadCellDisturbance(unit_model.disturbances, params.tension.control_period_s,
                                               jog_start_deg=0.0, seed_offset=seed_offset)
        self.settings = UnitSettings()
        self.settings = self.phases(TensionState.OFF, self.cal)[-1].settings
        self.coupled = False
        self.clamp: int | None = None
        self.load_cell_fault: str | None = None
        self.stuck_value_g = 0.0
        self.jammed = False           # supply spool jammed (the dancer_end_stop fault)

    # --- state machine -----------------------------------------------------------------
    def phases(self, state: TensionState, channel_cal: UnitCalibration) -> list[Phase]:
        """Entry and hold phases of ``state`` run through the channel calibration ``channel_cal``."""
        ride_g = None
        if state == TensionState.RIDE_PREP:      # the dancer horizontal at the ride tension: the
            ride_g = self.ride_tension_g         # braked dancer's travel is centred on it
        if state == TensionState.RIDE_ACTIVE:
            ride_g = self.open_loop_tension_g(channel_cal)
        return state_phases(state, channel_cal, self.params.tension, self.unit_model.plant,
                            set_tension_g=self.set_tension_g,
                            ride_command_g=ride_g, feedforward=self.feedforward,
                            held_bias_N=self.settings.dancer_bias_N, ride_approach=self.params.ride_calibration)

    def switch_controller(self, name: str, unit_model: SupplyUnitModel) -> None:
        """Run controller set ``name`` (``unit_model``: the unit model with it) from the next
        block; the tension model keeps its physical state (:meth:`TensionModel.switch_controller`)
        and the settings in force are those of the present state."""
        self.unit_model = unit_model
        self.controller = name
        self.model.switch_controller(unit_model)

    def configure_channel(self, channel_cal: UnitCalibration) -> None:
        """Run the loops with ``channel_cal``'s gains (plus overrides) and thermal compensation."""
        w = self.params.wiring
        err_g = (self.cal.load_cell_offset_at(w.ambient_temp_c, w.reference_temp_c)
                 - channel_cal.load_cell_offset_at(w.ambient_temp_c, w.reference_temp_c))
        self.model.configure({**channel_cal.gains(), **self.gain_overrides}, units.gf_to_n(err_g))

    def check(self, new: TensionState) -> None:
        """Raise :class:`~fogwind.machine.refusals.TensionStateError` unless the unit may change to
        ``new``."""
        check_transition(self.name, self.state, new)

    def open_loop_tension_g(self, channel_cal: UnitCalibration) -> float:
        """Tension-equivalent of the dancer force the RIDE_ACTIVE open-loop command makes [g].

        The command comes from the ride calibration fit (uncalibrated: the nominal gain
        of the channel's unit); the dancer motor that executes it is this unit's
        (gain and cogging, :func:`~fogwind.machine.dancer_motor.ideal_tension_g`). Where
        the dancer then sticks is the tension model's business (the kernel's friction).
        """
        from fogwind.machine.dancer_motor import ideal_tension_g

        if self.ride_fit is not None:
            cmd = self.ride_fit.command_for(self.ride_tension_g)
        else:
            cmd = self.ride_tension_g / channel_cal.dancer_motor_gain_g_per_cmd
        return ideal_tension_g(self.cal, cmd)

    # --- load cell ---------------------------------------------------------------------
    def measured_g(self, reading_g: np.ndarray, theta: np.ndarray | None = None,
                   w_dps: np.ndarray | None = None) -> np.ndarray:
        """Load-cell tension as the controller on its channel reads it [g].

        ``reading_g``: the tension model's compensated reading (true tension + this unit's
        thermal offset - the channel's compensation + the load cell's disturbances, what
        loop 2 sees). Rotating with the shaft, the guide-wheel load is added and the
        channel's eq.-5 compensation subtracted; then any injected load-cell fault.
        """
        meas = np.asarray(reading_g, dtype=float)
        if theta is not None and w_dps is not None:
            rp = self.params.ride_load_cell
            meas = meas + guide_wheel_load_g(theta, w_dps, rp) - compensation_eq5(theta, w_dps, rp)
        return self.apply_load_cell_fault(meas)

    def apply_load_cell_fault(self, meas: np.ndarray) -> np.ndarray:
        """The reading ``meas`` [g] as an injected load-cell fault leaves it (NaN, full scale, or frozen)."""
        fs = self.params.faults.load_cell_full_scale_g
        if self.load_cell_fault == "nan":
            return np.full_like(meas, math.nan)
        if self.load_cell_fault == "saturation":
            return np.full_like(meas, fs)
        if self.load_cell_fault == "stuck":
            return np.full_like(meas, self.stuck_value_g)
        return np.clip(meas, -fs, fs)

    # --- checkpoint ------------------------------------------------------------------------
    def snapshot(self) -> dict:
        """The unit's state as JSON-able data (restore with :meth:`restore`)."""
        return {
            "state": self.state.value, "settings": self.settings.as_kwargs(), "coupled": self.coupled,
            "clamp": self.clamp, "set_tension_g": self.set_tension_g, "ride_tension_g": self.ride_tension_g,
            "feedforward": self.feedforward, "controller": self.controller, "gain_overrides": dict(self.gain_overrides),
            "ride_fit": None if self.ride_fit is None else self.ride_fit.to_json(),
            "model": self.model.snapshot(), "disturbance": self.disturbance.snapshot(),
        }

    def restore(self, snap: dict) -> None:
        """Put the unit back into a :meth:`snapshot`."""
        self.state = TensionState(snap["state"])
        self.settings = UnitSettings(**snap["settings"])
        self.coupled, self.clamp = snap["coupled"], snap["clamp"]
        self.set_tension_g, self.ride_tension_g = snap["set_tension_g"], snap["ride_tension_g"]
        self.feedforward = snap["feedforward"]
        self.gain_overrides = dict(snap["gain_overrides"])
        rf = snap["ride_fit"]
        self.ride_fit = None if rf is None else RideFit(rf["gain_g_per_cmd"], rf["offset_g"], rf["rms_g"])
        self.model.restore(snap["model"])
        if "disturbance" in snap:
            self.disturbance.restore(snap["disturbance"])
        self.load_cell_fault = None

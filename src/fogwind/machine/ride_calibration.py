"""Open-loop ride tension control: calibrate the dancer motor against the load cell.

Thesis 3.5: with the unit stationary and braked, apply dancer-motor commands, read the
load cell, fit tension against command; in RIDE_ACTIVE apply the command the fit gives
for the wanted tension. The thesis's figures: repeatability +-0.1 g (trials at one set
point), accuracy +-0.4 g over set points 1 g apart.

The trials run on the twin's own tension physics (:class:`RidePlant`: the compiled
kernel on the supply-unit model by default, with its dancer coulomb friction), from the
RIDE_PREP state the machine calibrates in. Every trial applies its command by the
approach of :mod:`~fogwind.machine.ride_approach` (the same one RIDE_ACTIVE uses), so
the braked dancer ends at the same edge of its stick band each time and the fitted
offset carries that friction offset. The dancer motor executing a command is the
unit's own (:func:`~fogwind.machine.dancer_motor.ideal_tension_g`: gain and cogging).

The load cell is read through the channel the unit is wired to, so a unit on the
wrong channel is calibrated with the other unit's thermal compensation (and the test
of that case shows the accuracy it costs). Repeatability and accuracy are judged on
the TRUE tension (what the fiber feels); the fit only ever sees the load-cell reading.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fogwind import units
from fogwind.machine.dancer_motor import ideal_tension_g
from fogwind.machine.params import MachineParams
from fogwind.machine.ride import residual_study
from fogwind.machine.ride_approach import ride_active_phases
from fogwind.machine.tension_link import expand_phase, make_tension_model, state_phases
from fogwind.machine.tension_states import TensionState
from fogwind.tension.machine_disturbances import LoadCellDisturbance
from fogwind.tension.unit_model import SupplyUnitModel, load_unit_model

THESIS_REPEATABILITY_G = 0.1
THESIS_ACCURACY_G = 0.4
LOAD_CELL_NOISE_G = 0.07   # thesis 4.3.1: load-cell noise at rest (std)


@dataclass(frozen=True)
class RideFit:
    """Linear open-loop calibration ``tension_g = gain * command + offset``."""

    gain_g_per_cmd: float
    offset_g: float
    rms_g: float

    def command_for(self, tension_g: float) -> float:
        """The open-loop command that gives ``tension_g`` [g] by this fit (command units)."""
        return (tension_g - self.offset_g) / self.gain_g_per_cmd

    def to_json(self) -> dict:
        return {"gain_g_per_cmd": self.gain_g_per_cmd, "offset_g": self.offset_g, "rms_g": self.rms_g}


PLANTS = ("kernel", "equilibrium")


@dataclass
class RideCalibrationReport:
    """Fit, trials and (optionally) the ride load-cell residual study of one calibration.

    ``*_values_g``: true resting tension of each trial; ``*_load_cell_g``: the averaged
    load-cell reading of the same trial (through the unit's channel) [g].
    """

    unit: str
    channel: str
    fit: RideFit
    repeat_set_point_g: float
    repeat_values_g: list[float]
    set_points_g: list[float]
    accuracy_values_g: list[float]
    residuals: list[dict] = field(default_factory=list)
    plant: str = "kernel"
    approach: str = "ramp"
    repeat_load_cell_g: list[float] = field(default_factory=list)
    accuracy_load_cell_g: list[float] = field(default_factory=list)
    duration_s: float = 0.0

    @property
    def repeatability_g(self) -> float:
        """Half the spread of the repeated trials (the thesis's +-)."""
        v = np.asarray(self.repeat_values_g)
        return float(0.5 * (v.max() - v.min()))

    @property
    def accuracy_g(self) -> float:
        """Largest |measured - desired| over the set points."""
        return float(np.max(np.abs(np.asarray(self.accuracy_values_g) - np.asarray(self.set_points_g))))

    def to_json(self) -> dict:
        return {
            "unit": self.unit,
            "channel": self.channel,
            "plant": self.plant,
            "approach": self.approach,
            "duration_s": self.duration_s,
            "fit": self.fit.to_json(),
            "repeatability": {"set_point_g": self.repeat_set_point_g, "values_g": self.repeat_values_g,
                              "load_cell_g": self.repeat_load_cell_g,
                              "plus_minus_g": self.repeatability_g,
                              "std_g": float(np.std(self.repeat_values_g)),
                              "thesis_plus_minus_g": THESIS_REPEATABILITY_G},
            "accuracy": {"set_points_g": self.set_points_g, "measured_g": self.accuracy_values_g,
                         "load_cell_g": self.accuracy_load_cell_g,
                         "errors_g": [m - s for m, s in zip(self.accuracy_values_g, self.set_points_g)],
                         "max_abs_error_g": self.accuracy_g, "thesis_plus_minus_g": THESIS_ACCURACY_G},
            "residuals": self.residuals,
        }

    def render_text(self) -> str:
        lines = [f"ride calibration of unit {self.unit} (channel {self.channel}, {self.plant} plant, "
                 f"{self.approach} approach, {self.duration_s:.0f} s)",
                 f"  fit: tension = {self.fit.gain_g_per_cmd:.4f} g/cmd * command + {self.fit.offset_g:+.4f} g"
                 f" (rms {self.fit.rms_g:.3f} g)",
                 f"  repeatability at {self.repeat_set_point_g:g} g over {len(self.repeat_values_g)} trials: "
                 f"+-{self.repeatability_g:.3f} g (thesis +-{THESIS_REPEATABILITY_G} g)",
                 f"  accuracy over {len(self.set_points_g)} set points 1 g apart: max error "
                 f"{self.accuracy_g:.3f} g (thesis +-{THESIS_ACCURACY_G} g)"]
        for r in self.residuals:
            lines.append(f"  ride load cell at {r['speed_dps']:g} dps: residual +-{r['eq4_peak_g']:.2f} g after eq. 4, "
                         f"+-{r['eq5_peak_g']:.2f} g after eq. 5")
        return "\n".join(lines)


class RidePlant:
    """A stationary unit in the ride clamp, on the twin's tension physics.

    ``plant``: the tension model (``"kernel"``: the compiled kernel with the chapter-4
    dancer friction, as the twin runs by default; ``"equilibrium"``: the twin's
    friction-free dry-run model). ``cal`` is the unit's own physics (its dancer motor,
    its load-cell offset), ``channel_cal`` the calibration of the channel it is wired to
    (gains, and the thermal compensation applied to the reading). The unit starts as
    the twin leaves it in RIDE (on the 20 g spring probe, braked) and is brought to
    RIDE_PREP by the twin's own phases, at ``[ride_calibration] prep_tension_g``.
    """

    def __init__(self, params: MachineParams, unit: str, channel: str, rng: np.random.Generator,
                 plant: str = "kernel", unit_model: SupplyUnitModel | None = None):
        if plant not in PLANTS:
            raise ValueError(f"unknown plant {plant!r} ({', '.join(PLANTS)})")
        self.params = params
        self.cal, self.channel_cal = params.units[unit], params.units[channel]
        self.rc = params.ride_calibration
        self.rng = rng
        w = params.wiring
        self.comp_error_g = (self.cal.load_cell_offset_at(w.ambient_temp_c, w.reference_temp_c)
                             - self.channel_cal.load_cell_offset_at(w.ambient_temp_c, w.reference_temp_c))
        t = params.tension
        um = unit_model if unit_model is not None else load_unit_model()
        self.plant = um.plant
        self.model = make_tension_model(um, t, units.gf_to_n(self.cal.ride_spring_tension_g), kind=plant,
                                        seed=int(rng.integers(1 << 31)))
        self.model.configure(self.channel_cal.gains(), units.gf_to_n(self.comp_error_g))
        # the stationary load cell reads its rest noise (the shaft does not turn)
        self.load_cell = LoadCellDisturbance(um.disturbances, t.control_period_s, seed_offset=int(rng.integers(1 << 16)))
        self.elapsed_s = 0.0
        self.dancer_extent_m = 0.0   # largest |dancer position| in the trials [m] (off the end stops)
        self.settings = None
        self.run(state_phases(TensionState.RIDE, self.channel_cal, t, self.plant))
        # RIDE_PREP at prep_tension_g fixes the braked loop length with the dancer
        # horizontal there: the trials' dancer travel is centred on the swept range
        self.run(state_phases(TensionState.RIDE_PREP, self.channel_cal, t, self.plant,
                              ride_command_g=self.rc.prep_tension_g))
        self.dancer_extent_m = 0.0

    def _hold(self, settings, seconds: float, decimation: int = 1):
        n = int(round(seconds / self.model.dt))
        self.elapsed_s += n * self.model.dt
        zero = np.zeros(n)
        blk = self.model.advance(settings, zero, decimation, disturbance=self.load_cell.samples(zero, zero, spinning=False,
                                                                                              jogging=False))
        if blk.dancer_trace_m.shape[0]:
            self.dancer_extent_m = max(self.dancer_extent_m, float(np.abs(blk.dancer_trace_m).max()))
        return blk

    def run(self, phases) -> None:
        """Run every phase but the last (as the twin does), then stay in the last one."""
        for phase in phases[:-1]:
            hold = self.model.holding_commands(True if self.settings is None else self.settings.brake)
            for ph in expand_phase(phase, hold, self.model.dancer_m()):
                self.settings = ph.settings
                self._hold(ph.settings, ph.duration_s)
        self.settings = phases[-1].settings

    def trial(self, command: float) -> tuple[float, float]:
        """Apply ``command`` by the configured approach; (true resting tension, averaged
        load-cell reading) [g] over ``average_s`` after ``settle_s``."""
        self.run(ride_active_phases(ideal_tension_g(self.cal, command), self.rc,
                                    self.channel_cal.off_dancer_bias_g / 2.0))
        self._hold(self.settings, self.rc.settle_s)
        blk = self._hold(self.settings, self.rc.average_s, decimation=2)   # 500 Hz, as the DAQ
        true = units.n_to_gf(blk.trace_N)
        reading = units.n_to_gf(blk.meas_trace_N)   # compensated through the channel, with its noise
        return float(np.mean(true)), float(np.mean(reading))


def fit_line(commands, tensions_g) -> RideFit:
    """Least-squares line ``tension = gain * command + offset`` [g]."""
    c = np.asarray(commands, float)
    t = np.asarray(tensions_g, float)
    gain, offset = np.polyfit(c, t, 1)
    rms = float(np.sqrt(np.mean((gain * c + offset - t) ** 2)))
    return RideFit(float(gain), float(offset), rms)


def calibrate_ride(params: MachineParams, unit: str, channel: str | None = None, *,
                   seed: int | None = None, with_residuals: bool = True,
                   plant: str = "kernel", approach: str | None = None,
                   unit_model: SupplyUnitModel | None = None) -> RideCalibrationReport:
    """Run the open-loop ride calibration of ``unit`` wired to ``channel`` (default: its own).

    Sweep ``[ride_calibration] commands`` and fit the load cell; then ``trials`` trials
    at ``repeat_set_point_g`` (repeatability) and one per ``set_points_g`` (accuracy),
    each with the command the fit gives. ``plant``: see :class:`RidePlant`;
    ``approach``: overrides ``[ride_calibration] approach`` (``"ramp"``, ``"step"``).
    """
    channel = channel or unit
    if approach is not None:
        params = params.model_copy(update={"ride_calibration": params.ride_calibration.model_copy(
            update={"approach": approach})})
    rc = params.ride_calibration
    rng = np.random.default_rng(rc.seed if seed is None else seed)
    su = RidePlant(params, unit, channel, rng, plant, unit_model)
    readings = [su.trial(c)[1] for c in rc.commands]
    fit = fit_line(rc.commands, readings)
    repeat = [su.trial(fit.command_for(rc.repeat_set_point_g)) for _ in range(rc.trials)]
    accuracy = [su.trial(fit.command_for(t)) for t in rc.set_points_g]
    residuals = residual_study(params.ride_load_cell, seed=rc.seed) if with_residuals else []
    return RideCalibrationReport(unit, channel, fit, rc.repeat_set_point_g, [r[0] for r in repeat],
                                 list(rc.set_points_g), [a[0] for a in accuracy], residuals, plant, rc.approach,
                                 [r[1] for r in repeat], [a[1] for a in accuracy], su.elapsed_s)

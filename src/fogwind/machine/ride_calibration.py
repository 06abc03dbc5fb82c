"""Open-loop ride tension control: calibrate the dancer motor against the load cell.

Thesis 3.5: with the unit stationary, sweep dancer-motor commands (motor switched off
before each trial), read the compensated load cell, fit tension against command; in
RIDE_ACTIVE apply the command the fit gives for the wanted tension. The thesis's
figures: repeatability +-0.1 g (trials at one set point), accuracy +-0.4 g over set
points 1 g apart.

The load cell is read through the channel the unit is wired to, so a unit on the
wrong channel is calibrated with the other unit's thermal compensation (and the test
of that case shows the accuracy it costs).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fogwind.machine.dancer_motor import resting_tension_g
from fogwind.machine.params import MachineParams, UnitCalibration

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
        return (tension_g - self.offset_g) / self.gain_g_per_cmd

    def to_json(self) -> dict:
        return {"gain_g_per_cmd": self.gain_g_per_cmd, "offset_g": self.offset_g, "rms_g": self.rms_g}


@dataclass
class RideCalibrationReport:
    unit: str
    channel: str
    fit: RideFit
    repeat_set_point_g: float
    repeat_values_g: list[float]
    set_points_g: list[float]
    accuracy_values_g: list[float]
    residuals: list[dict] = field(default_factory=list)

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
            "fit": self.fit.to_json(),
            "repeatability": {"set_point_g": self.repeat_set_point_g, "values_g": self.repeat_values_g,
                              "plus_minus_g": self.repeatability_g,
                              "std_g": float(np.std(self.repeat_values_g)),
                              "thesis_plus_minus_g": THESIS_REPEATABILITY_G},
            "accuracy": {"set_points_g": self.set_points_g, "measured_g": self.accuracy_values_g,
                         "errors_g": [m - s for m, s in zip(self.accuracy_values_g, self.set_points_g)],
                         "max_abs_error_g": self.accuracy_g, "thesis_plus_minus_g": THESIS_ACCURACY_G},
            "residuals": self.residuals,
        }

    def render_text(self) -> str:
        lines = [f"ride calibration of unit {self.unit} (channel {self.channel})",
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


class StationaryRideUnit:
    """A braked, stationary unit in the ride clamp as the calibration sees it.

    ``cal`` is the unit's own physics; ``channel_cal`` the calibration of the channel it
    is wired to (its thermal compensation is the one applied to the reading).
    """

    def __init__(self, cal: UnitCalibration, channel_cal: UnitCalibration, temp_c: float, ref_c: float,
                 rng: np.random.Generator, samples: int):
        self.cal, self.channel_cal = cal, channel_cal
        self.rng = rng
        self.samples = samples
        self.comp_error_g = cal.load_cell_offset_at(temp_c, ref_c) - channel_cal.load_cell_offset_at(temp_c, ref_c)

    def trial(self, command: float) -> tuple[float, float]:
        """Motor off, then on at ``command``: (true resting tension, averaged reading) [g]."""
        true = resting_tension_g(self.cal, command, self.rng)
        noise = self.rng.normal(0.0, LOAD_CELL_NOISE_G, self.samples).mean()
        return true, true + self.comp_error_g + noise


def fit_line(commands, tensions_g) -> RideFit:
    c = np.asarray(commands, float)
    t = np.asarray(tensions_g, float)
    gain, offset = np.polyfit(c, t, 1)
    rms = float(np.sqrt(np.mean((gain * c + offset - t) ** 2)))
    return RideFit(float(gain), float(offset), rms)


def calibrate_ride(params: MachineParams, unit: str, channel: str | None = None, *,
                   seed: int | None = None, with_residuals: bool = True) -> RideCalibrationReport:
    """Run the open-loop ride calibration of ``unit`` wired to ``channel`` (default: its own).

    Accuracy is judged on the TRUE tension the open-loop command produces (what the
    fiber feels); the fit itself only ever sees the load-cell reading.
    """
    from fogwind.machine.ride import residual_study

    channel = channel or unit
    rc = params.ride_calibration
    rng = np.random.default_rng(rc.seed if seed is None else seed)
    samples = max(1, int(rc.average_s * params.ride_load_cell.sample_rate_hz))
    su = StationaryRideUnit(params.units[unit], params.units[channel], params.wiring.ambient_temp_c,
                            params.wiring.reference_temp_c, rng, samples)
    readings = [su.trial(c)[1] for c in rc.commands]
    fit = fit_line(rc.commands, readings)
    repeat = [su.trial(fit.command_for(rc.repeat_set_point_g))[0] for _ in range(rc.trials)]
    accuracy = [su.trial(fit.command_for(t))[0] for t in rc.set_points_g]
    residuals = residual_study(params.ride_load_cell, seed=rc.seed) if with_residuals else []
    return RideCalibrationReport(unit, channel, fit, rc.repeat_set_point_g, repeat, list(rc.set_points_g),
                                 accuracy, residuals)

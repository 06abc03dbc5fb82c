"""Machine parameters: validated models of ``data/machine.toml``.

Keys carry their user-facing unit (mm, deg, dps, g, s); properties give SI values.
:func:`load_machine_params` reads the shipped file or a user's copy; a bad key or
value is one :class:`~fogwind.errors.InputError` line naming the file and key.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Literal

from pydantic import Field, model_validator

from fogwind import units
from fogwind.config import StrictModel, load_model, read_toml, validate
from fogwind.vocabulary import AXIS_NAMES, UNIT_NAMES, AxisName, UnitName


class AxisParams(StrictModel):
    """One positioning axis. Linear: mm, mm/s, mm/s^2. Rotary: deg, dps, dps^2."""

    kind: Literal["linear", "rotary"]
    travel_min: float
    travel_max: float
    max_speed: float = Field(gt=0)
    max_accel: float = Field(gt=0)
    home: float
    encoder: Literal["linear", "rotary"] = "linear"
    backlash_um: float = Field(0.0, ge=0)

    @model_validator(mode="after")
    def _check_travel(self):
        if not self.travel_min < self.travel_max:
            raise ValueError(f"travel_min ({self.travel_min}) must be below travel_max ({self.travel_max})")
        if not self.travel_min <= self.home <= self.travel_max:
            raise ValueError(f"home ({self.home}) must lie within the travel")
        return self

    @property
    def scale(self) -> float:
        """User unit -> SI factor (mm -> m, deg -> rad)."""
        return units.mm_to_m(1.0) if self.kind == "linear" else units.deg_to_rad(1.0)


class ShaftParams(StrictModel):
    """Main shaft limits and the default product spool (mandrel hub and flanges) [dps, mm].

    The spool is the default only: a program that winds a coil mounts its own
    (:meth:`fogwind.machine.twin.Twin.load_spool`, the program's ``spool`` command).
    """

    max_speed_dps: float = Field(gt=0)
    max_accel_dps2: float = Field(gt=0)
    hub_radius_mm: float = Field(gt=0)
    flange_radius_mm: float = Field(gt=0)
    spool_half_width_mm: float = Field(gt=0)


class RideClampParams(StrictModel):
    """Ride clamps: lead-screw drive, where they sit on the shaft, the PCB contact range [mm]."""

    lead_pitch_mm: float = Field(gt=0)
    motor_speed_rpm: float = Field(gt=0)
    stroke_mm: float = Field(gt=0)
    center_x_mm: tuple[float, float]
    half_width_mm: float = Field(gt=0)
    hub_radius_mm: float = Field(gt=0)
    dock_offset_mm: float = Field(ge=0)
    pcb_min_mm: float = Field(gt=0)
    pcb_max_mm: float = Field(gt=0)

    @property
    def stroke_time_s(self) -> float:
        """Time the lead screw takes to close (or open) the clamp [s]."""
        return self.stroke_mm / (self.lead_pitch_mm * self.motor_speed_rpm / 60.0)


class UnitGeometry(StrictModel):
    """Box dimensions of a supply unit and the coupler [mm] (see :mod:`fogwind.machine.geometry`)."""

    half_length_mm: float = Field(gt=0)
    depth_mm: float = Field(gt=0)
    half_height_mm: float = Field(gt=0)
    head_depth_mm: float = Field(gt=0)
    active_gap_mm: float = Field(gt=0)
    wheel_half_thickness_mm: float = Field(1.0, gt=0)   # the thin guide wheel, along the shaft axis


#: the names of a unit's loop gains (the PID gains of its two control loops)
GAIN_KEYS = ("loop1_kp", "loop1_ki", "loop1_kd", "loop2_kp", "loop2_ki", "loop2_kd")


class UnitCalibration(StrictModel):
    """What belongs to one physical supply unit (and to its control channel)."""

    load_cell_offset_g: float
    load_cell_tempco_g_per_K: float
    # the unit's own loop gains over the unit model's (thesis: each unit keeps its tuned
    # gains on its own control channel); None: the model's
    loop1_kp: float | None = Field(None, ge=0)
    loop1_ki: float | None = Field(None, ge=0)
    loop1_kd: float | None = Field(None, ge=0)
    loop2_kp: float | None = Field(None, ge=0)
    loop2_ki: float | None = Field(None, ge=0)
    loop2_kd: float | None = Field(None, ge=0)
    # the unit model's named controller set this unit runs ([controllers.NAME] of the model
    # file, e.g. "fogwind_ff"); None: the model's base controller (the thesis's PID)
    controller: str | None = None
    off_dancer_bias_g: float = Field(gt=0)
    passive_tension_g: float = Field(gt=0)
    ride_spring_tension_g: float = Field(gt=0)
    dancer_motor_gain_g_per_cmd: float = Field(gt=0)
    dancer_motor_cogging_g: float = Field(ge=0)

    def gains(self) -> dict[str, float]:
        """The unit's own gains (only those it sets; the rest are the unit model's)."""
        return {k: getattr(self, k) for k in GAIN_KEYS if getattr(self, k) is not None}

    def load_cell_offset_at(self, temp_c: float, ref_c: float) -> float:
        """Offset of this unit's load cell at ``temp_c`` [g] (what its compensation removes)."""
        return self.load_cell_offset_g + self.load_cell_tempco_g_per_K * (temp_c - ref_c)


class TensionParams(StrictModel):
    """``[tension]``: set, ride and limit tensions [g], settle and dry-run time constants and the control
    period [s]."""

    set_tension_g: float = Field(gt=0)
    ride_tension_g: float = Field(gt=0)
    set_tension_min_g: float = Field(gt=0)
    set_tension_max_g: float = Field(gt=0)
    min_tension_g: float = Field(gt=0)
    max_tension_g: float = Field(gt=0)
    spool_side_margin_g: float = Field(1.5, ge=0)  # spool side kept this far above min_tension_g (wind_limits.py)
    settle_s: float = Field(gt=0)
    time_constant_s: float = Field(gt=0)
    control_period_s: float = Field(gt=0)

    @model_validator(mode="after")
    def _check_band(self):
        if not (self.min_tension_g < self.set_tension_min_g <= self.set_tension_g <= self.set_tension_max_g
                < self.max_tension_g and self.set_tension_min_g <= self.ride_tension_g <= self.set_tension_max_g):
            raise ValueError("need min_tension_g < set_tension_min_g <= set_tension_g, ride_tension_g "
                             "<= set_tension_max_g < max_tension_g")
        return self


class RideLoadCellParams(StrictModel):
    """``[ride_load_cell]``: the ride load cell's eq.-5 terms, the 2-theta ripple its compensation leaves
    and its noise [g], its sample rate [Hz]."""

    m_g: float
    c_g_per_dps2: float
    k_g_per_dps: float
    ripple_g: float = Field(ge=0)
    ripple_exponent: float = Field(gt=0)
    noise_std_g: float = Field(ge=0)
    sample_rate_hz: float = Field(gt=0)


class RideCalibrationParams(StrictModel):
    """``[ride_calibration]``: the open-loop ride calibration's commands, trials, set points [g] and
    approach."""

    commands: list[float] = Field(min_length=2)
    trials: int = Field(ge=2)
    set_points_g: list[float] = Field(min_length=2)
    repeat_set_point_g: float = Field(gt=0)
    prep_tension_g: float = Field(gt=0)
    approach: Literal["ramp", "step"] = "ramp"
    approach_from_g: float = Field(gt=0)
    approach_s: float = Field(gt=0)
    approach_steps: int = Field(ge=1)
    approach_pre_s: float = Field(gt=0)
    settle_s: float = Field(ge=0)
    average_s: float = Field(gt=0)
    seed: int = 0


class WiringParams(StrictModel):
    """``[wiring]``: DIO start-up and relay-board clean-up times [s], the z slip [mm], temperatures [degC]."""

    dio_flash_s: float = Field(gt=0)
    z_slip_mm: float = Field(ge=0)
    discharge_s: float = Field(gt=0)
    ambient_temp_c: float
    reference_temp_c: float


class FaultParams(StrictModel):
    """``[faults]``: each monitor's debounce [s], thresholds [g] and the brake's engagement time [s]."""

    detect_nan_s: float = Field(ge=0)
    detect_saturation_s: float = Field(ge=0)
    detect_stuck_s: float = Field(ge=0)
    detect_fiber_break_s: float = Field(ge=0)
    fiber_break_drop_g: float = Field(gt=0, description="riding unit: a load-cell drop this fast and this large is a break [g]")
    ride_noise_sigmas: float = Field(3.0, gt=0, description="riding unit: noise stds in its residual bound (faults.py)")
    detect_end_stop_s: float = Field(ge=0)
    detect_detection_lost_s: float = Field(ge=0)
    detect_drive_fault_s: float = Field(ge=0)
    detect_estop_s: float = Field(ge=0)
    brake_engage_s: float = Field(ge=0)
    load_cell_full_scale_g: float = Field(gt=0)


class MachineParams(StrictModel):
    """The whole machine file (``machine.toml``): axes, shaft, clamps, units, tension, ride, wiring,
    faults."""

    axes: dict[AxisName, AxisParams]
    shaft: ShaftParams
    ride_clamp: RideClampParams
    supply_unit: UnitGeometry
    units: dict[UnitName, UnitCalibration]
    tension: TensionParams
    ride_load_cell: RideLoadCellParams
    ride_calibration: RideCalibrationParams
    wiring: WiringParams
    faults: FaultParams

    @model_validator(mode="after")
    def _complete(self):
        missing = [a for a in AXIS_NAMES if a not in self.axes]
        if missing:
            raise ValueError(f"axes: missing {', '.join(missing)}")
        if set(self.units) != set(UNIT_NAMES):
            raise ValueError("units: need exactly A and B")
        return self


def default_machine_path() -> Path:
    """The shipped ``machine/data/machine.toml``."""
    return Path(str(resources.files("fogwind.machine") / "data" / "machine.toml"))


def load_machine_params(path: str | Path | None = None) -> MachineParams:
    """Load machine parameters (default: the shipped ``data/machine.toml``)."""
    return load_model(MachineParams, Path(path) if path is not None else default_machine_path())


def machine_file_record(path: str | Path) -> dict:
    """``{"path", "toml"}`` of a machine file given by the user (``--machine``), validated
    (an error names the file and key): what run.json keeps, so a resumed run goes on with the
    very machine it started on even if the file changed since."""
    validate(MachineParams, read_toml(path), str(path))   # a missing file, bad TOML or a bad key: one line
    return {"path": str(path), "toml": Path(path).read_text(encoding="utf-8")}


def machine_params_of(record: dict) -> MachineParams:
    """The machine parameters of a :func:`machine_file_record` (from a run.json)."""
    import tomllib

    source = str(record.get("path", "machine file"))
    try:
        data = tomllib.loads(record["toml"])
    except (KeyError, TypeError, tomllib.TOMLDecodeError) as exc:
        from fogwind.errors import InputError

        raise InputError(f"{source} (kept in run.json): unreadable machine file record: {exc}") from None
    return validate(MachineParams, data, source)

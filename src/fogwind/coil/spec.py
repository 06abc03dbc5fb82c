"""CoilSpec: what a process engineer writes in a coil TOML file.

Keys carry their unit (``diameter_um``, ``width_mm``...). Loading validates every
value; an error names the file, the dotted key and what to change. SI conversions
are properties (``fiber_diameter_m`` ...), through :mod:`fogwind.units`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal, Optional

from pydantic import Field, PrivateAttr, field_validator

from fogwind import units
from fogwind.coil.acceptance import AcceptanceLimits, AcceptanceSpec
from fogwind.coil.patterns import Pattern, parse_pattern
from fogwind.coil.tension_profile import TensionProfileSpec
from fogwind.config import StrictModel, read_toml, validate
from fogwind.errors import InputError, did_you_mean


def _record_text(value: str | None) -> str | None:
    """A coil record's text key (``[fiber] lot``, ``[mandrel] id``): 1 to 200 characters, not blank."""
    if value is not None and not 0 < len(value.strip()) <= 200:
        raise ValueError("give 1 to 200 characters (not blank)")
    return value


class FiberSpec(StrictModel):
    """The optical fiber (coated)."""

    diameter_um: float = Field(ge=20, le=2000, description="nominal coated diameter, um (20-2000: the smallest bare fibers to thick coatings)")
    diameter_tolerance_pct: float = Field(
        10.0, ge=0, le=30, description="+- variation of the diameter along the fiber, % of nominal"
    )
    length_m: float = Field(gt=0, description="total fiber length, m")

    @field_validator("length_m")
    @classmethod
    def _within_limit(cls, v: float) -> float:
        from fogwind import limits

        top = limits.limit("fiber_length_m")
        if v > top:   # checked before the planner does work that grows with the turns
            raise ValueError(limits.LIMITS["fiber_length_m"].message(f"{v:g} m"))
        return v
    wavelength_nm: float = Field(1550.0, gt=0, description="source wavelength in vacuum, nm")
    effective_index: float = Field(1.46, gt=1, lt=3, description="effective group index n")
    dn_dT_per_K: float = Field(1.0e-5, description="thermo-optic coefficient dn/dT, 1/K")
    expansion_per_K: float = Field(5.5e-7, description="thermal expansion coefficient alpha, 1/K")
    attenuation_db_per_km: float = Field(0.5, ge=0, description="fiber loss, dB/km")
    lead_length_m: float = Field(1.0, ge=0, description="minimum free lead at each fiber end, m")
    lot: Optional[str] = Field(None, description="the fiber's lot (its supplier's batch; 1-200 characters): "
                                                 "recorded with the coil in the coil database")
    _lot_length = field_validator("lot")(lambda v: _record_text(v))


class MandrelSpec(StrictModel):
    """The product spool (mandrel) the coil is wound on."""

    inner_diameter_mm: float = Field(gt=0, description="diameter of the winding surface, mm")
    width_mm: float = Field(gt=0, description="winding width between the flanges, mm")
    flange_height_mm: float = Field(gt=0, description="flange height above the winding surface, mm")
    id: Optional[str] = Field(None, description="the mandrel's own id (its serial; 1-200 characters): "
                                                "recorded with the coil in the coil database")
    _id_length = field_validator("id")(lambda v: _record_text(v))

    @field_validator("inner_diameter_mm", "width_mm", "flange_height_mm")
    @classmethod
    def _within_limit(cls, v: float) -> float:
        from fogwind import limits

        if v > limits.limit("mandrel_mm"):   # 1e308 mm would overflow the turn and layer counts
            raise ValueError(limits.LIMITS["mandrel_mm"].message(f"{v:g} mm"))
        return v


class WindingSpec(StrictModel):
    """Pattern and winding parameters."""

    pattern: str = Field("quadrupole", description="pattern name or layer string such as ABBA")
    type: Literal["orthocyclic", "helical"] = "orthocyclic"
    jog_zone_deg: float = Field(25.0, ge=15, le=40, description="orthocyclic jog zone angle, deg")
    tension_g: float = Field(6.0, gt=0, le=100, description="winding tension, gram-force")
    tension_profile: Optional[TensionProfileSpec] = Field(
        None, description="tension along the pack, by layer or radius (replaces tension_g layer by layer)")
    layers: Optional[int] = Field(None, gt=0, description="layer count; default: as many as the fiber fills")
    controller: Optional[str] = Field(
        None, description="controller set both supply units run (a [controllers.NAME] of the shipped unit model, or "
                          "thesis_pid); the compiled program switches them before the start; default: the machine "
                          "file's")
    feedforward: bool = Field(False, description="the compiled program switches both units' tension feedforward on")
    half_a_rotation: Literal["ccw", "cw"] = Field(
        "ccw", description="product-spool rotation sense while spool A pays out (B uses the other)"
    )

    @field_validator("pattern")
    @classmethod
    def _known_pattern(cls, value: str) -> str:
        parse_pattern(value)
        return value

    @field_validator("controller")
    @classmethod
    def _known_controller(cls, value: str | None) -> str | None:
        from fogwind.tension.controller_sets import controller_set_names

        if value is not None and value not in controller_set_names():
            raise ValueError(f"no controller set {value!r}{did_you_mean(value, controller_set_names())} "
                             f"(sets: {', '.join(controller_set_names())})")
        return value


class PlacementSpec(StrictModel):
    """Fiber placement model: diameter profile, camera, landing tolerances."""

    strategy: Literal["adaptive", "fixed"] = "adaptive"
    correlation_length_m: float = Field(5.0, gt=0, description="correlation length of the diameter profile, m")
    seed: int = Field(1, ge=0, description="seed of the diameter profile and camera noise")
    camera_noise_um: float = Field(1.0, ge=0, description="1-sigma error of the measured fiber edge, um")
    gap_tolerance: float = Field(0.5, gt=0, lt=1, description="largest gap between neighbours the next layer bridges, fraction of the diameter")
    climb_tolerance: float = Field(0.2, gt=0, lt=1, description="largest overlap that still rolls into place, fraction")


class CoilSpec(StrictModel):
    """A coil: fiber, mandrel, winding pattern and placement parameters."""

    name: str = "coil"
    fiber: FiberSpec
    mandrel: MandrelSpec
    winding: WindingSpec = WindingSpec()
    placement: PlacementSpec = PlacementSpec()
    acceptance: AcceptanceSpec = AcceptanceSpec()
    _source: str = PrivateAttr("<spec>")

    # --- SI views -------------------------------------------------------------------
    @property
    def source(self) -> str:
        """File the spec came from (used in error messages)."""
        return self._source

    @property
    def fiber_diameter_m(self) -> float:
        """Fiber (coating) diameter [m]."""
        return units.um_to_m(self.fiber.diameter_um)

    @property
    def wavelength_m(self) -> float:
        """Optical wavelength [m]."""
        return units.nm_to_m(self.fiber.wavelength_nm)

    @property
    def inner_radius_m(self) -> float:
        """Mandrel (winding-surface) radius [m]."""
        return units.mm_to_m(self.mandrel.inner_diameter_mm) / 2.0

    @property
    def width_m(self) -> float:
        """Winding width between the flanges [m]."""
        return units.mm_to_m(self.mandrel.width_mm)

    @property
    def flange_height_m(self) -> float:
        """Flange height above the mandrel [m]."""
        return units.mm_to_m(self.mandrel.flange_height_mm)

    @property
    def jog_zone_rad(self) -> float:
        """Jog-zone width [rad]."""
        return units.deg_to_rad(self.winding.jog_zone_deg)

    @property
    def pattern(self) -> Pattern:
        """The winding pattern, parsed (:func:`~fogwind.coil.patterns.parse_pattern`)."""
        return parse_pattern(self.winding.pattern)

    @property
    def winding_type(self) -> str:
        """Winding type: fixed by a single-ended pattern, else ``winding.type``."""
        return self.pattern.winding_type or self.winding.type

    def acceptance_limits(self) -> AcceptanceLimits:
        """The limits the wound coil is judged against: ``[acceptance]``'s coil class with its
        overrides (:mod:`fogwind.coil.acceptance`; the slack bound a fraction of ``winding.tension_g``)."""
        return self.acceptance.limits(self.winding.tension_g)

    def error(self, key: str, message: str) -> InputError:
        """An InputError naming this spec's file and ``key``."""
        return InputError(f"{self.source}: {key}: {message}")

    def with_pattern(self, pattern: str | None, keep_layers: bool = False) -> "CoilSpec":
        """A copy with ``winding.pattern`` replaced (validated); ``layers`` dropped unless kept."""
        if pattern is None:
            return self
        try:
            parse_pattern(pattern)
        except ValueError as exc:
            raise InputError(f"--pattern: {exc}") from None
        winding = self.winding.model_copy(update={"pattern": pattern, "layers": self.winding.layers if keep_layers else None})
        spec = self.model_copy(update={"winding": winding})
        spec._source = self._source
        return spec

    def with_placement(self, **changes) -> "CoilSpec":
        """A copy with placement parameters replaced."""
        spec = self.model_copy(update={"placement": self.placement.model_copy(update=changes)})
        spec._source = self._source
        return spec


def check_spec(spec: CoilSpec) -> None:
    """Cross-key checks pydantic cannot express per field; raise InputError naming the key."""
    d_mm = spec.fiber.diameter_um * 1e-3
    if spec.mandrel.width_mm < 2 * d_mm:
        raise spec.error(
            "mandrel.width_mm",
            f"{spec.mandrel.width_mm:g} mm is smaller than two fibers (2 x {spec.fiber.diameter_um:g} um = "
            f"{2 * d_mm:g} mm); widen mandrel.width_mm to at least {2 * d_mm:g} mm or use a thinner fiber",
        )
    if spec.mandrel.flange_height_mm < d_mm:
        raise spec.error(
            "mandrel.flange_height_mm",
            f"{spec.mandrel.flange_height_mm:g} mm does not hold one layer of {spec.fiber.diameter_um:g} um fiber; "
            f"raise it to at least {d_mm:g} mm",
        )
    if 2 * spec.fiber.lead_length_m >= spec.fiber.length_m:
        raise spec.error(
            "fiber.lead_length_m",
            f"two leads of {spec.fiber.lead_length_m:g} m use up the whole fiber ({spec.fiber.length_m:g} m); "
            "shorten fiber.lead_length_m",
        )


def spec_from_dict(data: dict, source: str = "<spec>") -> CoilSpec:
    """Validate a parsed TOML table as a CoilSpec (errors name ``source`` and the key)."""
    spec = validate(CoilSpec, data, source)
    spec._source = source
    check_spec(spec)
    return spec


def load_spec(path: str | Path) -> CoilSpec:
    """Read and validate a coil TOML file."""
    return spec_from_dict(read_toml(path), str(path))

"""A coil design on a machine: what ``fogwind program`` would compile, as the fast path winds it.

:func:`design_of` reads the coil spec, the machine file and the supply-unit model, and
chooses the winding parameters exactly as ``fogwind program`` does: the tension from the
option or the spec, the speed from the option or the thesis's 90 dps where the machine's
envelope holds it (:func:`fogwind.program.compile.winding_speed`, a speed above the limit
is refused), the slow-zone speed 60 dps (at most the speed), the acceleration the loops
hold, the jog zone from the spec. Each supply unit runs the unit model with its own
gains from the machine file (``[units.A]`` ``loop1_kp`` ...).

Values outside the program commands' ranges are refused with one line naming the option
(the same ranges ``fogwind commands`` lists).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fogwind.errors import InputError
from fogwind.vocabulary import UNIT_NAMES
from fogwind.production.fast_wind import Design

#: option -> the program command whose range it must keep
OPTION_COMMANDS = {"--speed": ("speed", "value"), "--slow-speed": ("slow_speed", "value"),
                   "--tension": ("set_tension", "value"), "--jog-zone": ("jog_zone", "angle")}


def unit_of(unit_model, params, unit: str, gains: dict[str, float] | None, machine_path: Path | None):
    """The model supply unit ``unit`` runs, as the twin builds it: the controller set its
    machine-file entry selects (``units.X.controller``), then its own gains, then ``gains``
    (a sweep's). The fast path does not run learning control (its per-layer window stands
    for every later turn of the layer, which learning changes): a unit set to it is refused."""
    where = f"{machine_path or 'machine file'}: units.{unit}.controller"
    cal = params.units[unit]
    try:
        model = unit_model.with_controller(cal.controller)
    except ValueError as exc:
        raise InputError(f"{where}: {exc}") from None
    if model.controller.learning.enabled:
        raise InputError(f"{where}: {cal.controller!r} runs learning control, which the yield's fast path does not "
                         "model (fogwind wind runs it on the twin); choose a set without it")
    try:
        return model.with_gains({**cal.gains(), **(gains or {})})
    except ValueError as exc:
        raise InputError(f"gains: {exc}") from None


def design_of(spec: Any, *, machine_path: Path | None = None, model: str | Path = "thesis",
              model_profile: str | None = "machine", speed_dps: float | None = None,
              slow_speed_dps: float | None = None, tension_g: float | None = None,
              jog_zone_deg: float | None = None, gains: dict[str, float] | None = None,
              feedforward: bool = False, label: str = "", parameters: dict | None = None,
              where: str = "") -> Design:
    """The :class:`Design` of coil ``spec`` (a :class:`~fogwind.coil.spec.CoilSpec`) on the
    machine of ``machine_path`` (default: the shipped one) with the unit ``model`` in
    ``model_profile``. ``gains`` (``loop1_kp`` ...) override both units' gains (a sweep's
    design question); ``where`` prefixes the options in messages (a sweep point)."""
    from fogwind.coil.plan import build_plan
    from fogwind.machine.envelope import machine_envelope
    from fogwind.machine.params import load_machine_params
    from fogwind.program.command_ranges import check_in_range
    from fogwind.program.compile import choose_parameters
    from fogwind.tension.unit_model import load_unit_model

    for option, value in (("--speed", speed_dps), ("--slow-speed", slow_speed_dps), ("--tension", tension_g),
                          ("--jog-zone", jog_zone_deg)):
        check_in_range(f"{where}{option}", value, *OPTION_COMMANDS[option])
    params = load_machine_params(machine_path)
    unit_model = load_unit_model(model, model_profile)
    plan = build_plan(spec)
    winding, _ = choose_parameters(plan, spec, machine_envelope(params, unit_model), speed_dps=speed_dps,
                                   slow_speed_dps=slow_speed_dps, tension_g=tension_g, where=where)
    if winding.slow_speed_dps > winding.speed_dps:
        raise InputError(f"{where}--slow-speed {winding.slow_speed_dps:g}: above the winding speed "
                         f"{winding.speed_dps:g} dps")
    models = {u: unit_of(unit_model, params, u, gains, machine_path) for u in UNIT_NAMES}
    return Design(spec=spec, unit_models=models, speed_dps=winding.speed_dps, slow_speed_dps=winding.slow_speed_dps,
                  jog_zone_deg=float(jog_zone_deg if jog_zone_deg is not None else spec.winding.jog_zone_deg),
                  accel_dps2=winding.accel_dps2, tension_g=float(winding.tension_g),
                  layer_tensions_g=dict(winding.layer_tensions_g),
                  feedforward=feedforward, label=label,
                  parameters=dict(parameters or {}))

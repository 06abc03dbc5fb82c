"""Tune one supply unit of a machine file on the twin and write the tuned copy
(``fogwind tension tune``).

:func:`tune_machine_file` identifies the unit's tension loop on the twin
(:class:`fogwind.tension.autotune.TwinExcitation`), designs loop 2 on it
(:func:`fogwind.tension.autotune.tune`: margins from python-control), and writes the machine
file with the unit's new ``loop2_kp``/``loop2_ki`` (and its controller set) to ``out``, which
is read back as a machine file before it is reported.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Optional


@dataclass(frozen=True)
class TunedMachine:
    """What a tune wrote: the source and tuned files, the unit, its controller set, the
    :class:`~fogwind.tension.autotune.TuneResult` and the ``--json`` payload."""

    source: Path
    out: Path
    unit: str
    controller: Optional[str]
    result: object
    payload: dict


def tune_machine_file(machine: Optional[Path], out: Path, unit: str = "A", controller: Optional[str] = None, *,
                      excitation_g: float = 4.0, min_modulus_margin: float = 0.4, min_gain_margin_db: float = 6.0,
                      seed: int = 0) -> TunedMachine:
    """Tune ``unit`` (A or B) of ``machine`` (default: the shipped file) and write the result to ``out``.

    ``excitation_g``: multisine rms on the dancer force [gram-force], in (0, 20];
    ``min_modulus_margin``: the design's least ``|1 + L|``, in (0, 1]; ``min_gain_margin_db``:
    its least gain margin [dB]; ``seed``: the identification run's noise seed. Bad values are
    one line naming the option (:class:`~fogwind.errors.InputError`).
    """
    import tomli_w

    from fogwind import units
    from fogwind.config import read_toml
    from fogwind.errors import InputError
    from fogwind.machine.params import default_machine_path, load_machine_params
    from fogwind.outputs import file_target, write_text
    from fogwind.tension.autotune import TwinExcitation, tune
    from fogwind.tension.unit_model import load_unit_model
    from fogwind.vocabulary import UNIT_NAMES

    if unit not in UNIT_NAMES:
        raise InputError(f"tension tune: --unit must be A or B (got {unit!r})")
    for opt, v, lo, hi in (("--excitation-g", excitation_g, 0.0, 20.0), ("--min-modulus-margin", min_modulus_margin, 0.0, 1.0)):
        if not lo < v <= hi:
            raise InputError(f"tension tune: {opt} must be in ({lo:g}, {hi:g}] (got {v:g})")
    file_target(out, "--out", suffixes=(".toml",))
    src = Path(machine) if machine is not None else default_machine_path()
    params = load_machine_params(src)
    cset = controller if controller is not None else params.units[unit].controller
    try:
        model = load_unit_model().with_controller(cset).with_gains(params.units[unit].gains())
    except ValueError as exc:
        raise InputError(f"{src}: units.{unit}.controller: {exc}") from None
    tension_N = units.gf_to_n(params.tension.set_tension_g)
    try:
        res = tune(model, TwinExcitation(model, tension_N=tension_N, seed_offset=seed), tension_N,
                   excitation_g=excitation_g, min_modulus_margin=min_modulus_margin,
                   min_gain_margin_db=min_gain_margin_db)
    except ValueError as exc:
        raise InputError(f"tension tune: {exc}") from None
    data = read_toml(src)
    data["units"][unit].update({k: round(float(v), 6) for k, v in res.gains.items()})
    if cset is not None:
        data["units"][unit]["controller"] = cset
    write_text(out, tomli_w.dumps(data))
    load_machine_params(out)   # what was written reads back as a machine file
    payload = {"machine": str(src), "out": str(out), "unit": unit, "controller": cset, **res.to_json()}
    return TunedMachine(src, out, unit, cset, res, payload)

"""The names of the controller sets a unit can run, read without loading the unit model.

A controller set is a partial ``[controller]`` table of the unit model file
(``[controllers.NAME]``, :mod:`fogwind.tension.unit_model`); :data:`BASE_CONTROLLER` names
the model's own ``[controller]`` (in the shipped model the thesis's PID, gains fitted to
its machine). The machine file (``units.X.controller``) and the program command
``controller UNIT NAME`` take these names; the command language reads them from here, a
light import (the model's validation pulls the compiled kernel in).
"""

from __future__ import annotations

import functools
import tomllib
from importlib import resources

#: the name of a unit model's own ``[controller]`` (the thesis's PID in the shipped model)
BASE_CONTROLLER = "thesis_pid"


@functools.cache
def controller_set_names(model: str = "thesis") -> tuple[str, ...]:
    """:data:`BASE_CONTROLLER` and the ``[controllers.NAME]`` of the shipped model ``model``, in file order."""
    text = (resources.files("fogwind.tension") / "models" / f"{model}.toml").read_text(encoding="utf-8")
    return (BASE_CONTROLLER, *tomllib.loads(text).get("controllers", {}))

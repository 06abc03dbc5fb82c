"""The twin's sensors: the shipped calibration (``sensors.toml``) and what it defines."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

from fogwind.analysis.spectra import SpectralLine

CALIBRATION_FILE = "sensors.toml"


def calibration_path() -> Path:
    return Path(str(resources.files("fogwind.analysis").joinpath(CALIBRATION_FILE)))


@lru_cache(maxsize=1)
def _raw_calibration() -> dict[str, Any]:
    from fogwind.config import read_toml

    return read_toml(calibration_path())


def spectral_lines() -> list[SpectralLine]:
    """The machine's known spectral lines, for labelling peaks."""
    return [SpectralLine(float(d["freq_hz"]), str(d["label"])) for d in _raw_calibration()["spectral_lines"]]

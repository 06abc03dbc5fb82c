"""The largest inputs fogwind accepts, as data: one table, checked before work starts.

Each :class:`Limit` has a name (used in messages and in ``docs/reference/errors.md``),
a value in the unit its name carries, and what it bounds. Code that reads user input
calls :func:`check` (or reads ``LIMITS[name].value``) *before* it does the work the
input would cost, so an input past a limit is one line naming the limit, never a
run that grows without bound. Program-size limits bound the parse; fiber length bounds
the coil planner; expression limits bound ``--field``; sample count and value range
bound DAQ files and run folders.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from fogwind.errors import InputError


@dataclass(frozen=True)
class Limit:
    """One limit: ``name`` (carries its unit), ``value`` (in that unit), what it bounds, why."""

    name: str
    value: float
    bounds: str
    why: str

    def message(self, got: str) -> str:
        """``"<got>: above the limit fiber_length_m = 20000 (the fiber length of a coil spec)"``."""
        return f"{got}, above the limit {self.name} = {_fmt(self.value)} ({self.bounds})"


def _fmt(x: float) -> str:
    return f"{int(x):,}".replace(",", "_") if float(x).is_integer() and abs(x) >= 1e4 else f"{x:g}"


LIMITS: dict[str, Limit] = {limit.name: limit for limit in (
    Limit("fiber_length_m", 20_000.0, "the fiber length of a coil spec",
          "FOG coils use up to a few km; the planner's memory grows with the turns"),
    Limit("mandrel_mm", 2_000.0, "each mandrel dimension of a coil spec (diameter, width, flange height), mm",
          "FOG mandrels are tens of mm; the turn and layer counts grow with them"),
    Limit("program_size_bytes", 64 * 2**20, "the size of one .wind program file",
          "the compiled 32-layer example is 9 kB, about 290 bytes a layer"),
    Limit("program_line_chars", 4096, "the length of one program line",
          "the longest line of the compiled example is 212 characters"),
    Limit("program_steps", 1_000_000, "commands one program expands to (sublists included)",
          "the compiled 32-layer example expands to 285 commands"),
    Limit("program_call_depth", 8, "how deep sublist calls may nest",
          "the standard sublists nest 2 deep"),
    Limit("program_errors_shown", 100, "errors printed for one program (the rest are counted)",
          "a file of bad lines would otherwise print one line per line"),
    Limit("expression_chars", 200, "the length of a --field expression",
          "a field is a short formula of r and x"),
    Limit("expression_exponent", 64, "the largest constant exponent in a --field expression",
          "9**9**9 has a billion digits; physical fields need small powers"),
    Limit("expression_nodes", 200, "operators, names and numbers in a --field expression",
          "bounds the time one evaluation takes"),
    Limit("daq_samples", 2_000_000_000, "samples (rows) of one DAQ file or run folder",
          "a 24-hour wind at 500 Hz is 43 million rows"),
    Limit("daq_file_bytes", 200 * 2**30, "the size of one DAQ CSV file",
          "the sample count at about 100 bytes a row"),
    Limit("tension_value_g", 100_000.0, "the magnitude of a tension sample or set point, gram-force",
          "a load cell reads under 1 kg; squares of larger values lose the mg resolution"),
)}


def limit(name: str) -> float:
    """The value of limit ``name``."""
    return LIMITS[name].value


def check(name: str, value: float, where: str) -> None:
    """Raise one :class:`InputError` line if ``value`` is not finite or exceeds limit ``name``.

    ``where`` names the file and key (or option) the value came from, e.g.
    ``"coil.toml: fiber.length_m"``.
    """
    lim = LIMITS[name]
    if isinstance(value, float) and not math.isfinite(value):
        raise InputError(f"{where}: {value!r} is not a finite number")
    if abs(value) > lim.value:
        raise InputError(f"{where}: {lim.message(f'{value:g}')}")


def check_finite(value: float, where: str) -> float:
    """``value`` if it is a finite number, else one :class:`InputError` naming ``where``."""
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        raise InputError(f"{where}: must be a finite number (got {value!r})")
    return float(value)


def table_markdown() -> str:
    """The limits as a Markdown table (the errors reference page is checked against it)."""
    rows = ["| limit | value | bounds | why |", "|---|---|---|---|"]
    rows += [f"| `{x.name}` | {_fmt(x.value)} | {x.bounds} | {x.why} |" for x in LIMITS.values()]
    return "\n".join(rows)

"""The one place unit conversions live. SI inside: N, m, s, rad, kg.

"Grams" of tension means gram-force (9.80665e-3 N), as on the thesis's load cells.
"""

from __future__ import annotations

import functools
import math

G0 = 9.80665  # standard gravity, m/s^2
GF_N = G0 * 1e-3  # one gram-force in newtons
INCH_M = 0.0254
DEG_RAD = math.pi / 180.0
UM_M = 1e-6
C0 = 299_792_458.0  # speed of light in vacuum, m/s
EARTH_RATE_DPH = 15.041067  # sidereal Earth rate, deg/h


def gf_to_n(grams_force):
    """Gram-force -> newton."""
    return grams_force * GF_N


def n_to_gf(newtons):
    """Newton -> gram-force."""
    return newtons / GF_N


def in_to_m(inches):
    """Inches -> metres."""
    return inches * INCH_M


def m_to_in(metres):
    """Metres -> inches."""
    return metres / INCH_M


def deg_to_rad(deg):
    """Degrees -> radians."""
    return deg * DEG_RAD


def rad_to_deg(rad):
    """Radians -> degrees."""
    return rad / DEG_RAD


def dps_to_rads(dps):
    """Degrees per second -> rad/s."""
    return dps * DEG_RAD


def rads_to_dps(rads):
    """rad/s -> deg/s."""
    return rads / DEG_RAD


def dph_to_rads(dph):
    """Degrees per hour -> rad/s."""
    return dph * DEG_RAD / 3600.0


def rads_to_dph(rads):
    """rad/s -> deg/h (gyroscope drift)."""
    return rads / DEG_RAD * 3600.0


def um_to_m(um):
    """Micrometres -> metres."""
    return um * UM_M


def m_to_um(m):
    """Metres -> micrometres."""
    return m / UM_M


def g_to_kg(grams_mass):
    """Gram (mass) -> kilogram."""
    return grams_mass * 1e-3


def mm_to_m(mm):
    """Millimetre -> metre."""
    return mm * 1e-3


def m_to_mm(m):
    """Metre -> millimetre."""
    return m * 1e3


def s_to_h(s):
    """Second -> hour."""
    return s / 3600.0


# --- quantities written with their unit in user files ("6 g", "10 s", "90 dps") ----------
QUANTITY_UNITS = {
    "force": {"g": GF_N, "gf": GF_N, "mN": 1e-3, "N": 1.0},
    "time": {"s": 1.0, "ms": 1e-3, "min": 60.0, "h": 3600.0},
    "frequency": {"Hz": 1.0, "kHz": 1e3},
    "length": {"m": 1.0, "mm": 1e-3, "um": UM_M, "in": INCH_M},
    "angular_speed": {"dps": DEG_RAD, "rad/s": 1.0, "rpm": 2.0 * math.pi / 60.0, "deg/s": DEG_RAD},
    "angle": {"deg": DEG_RAD, "rad": 1.0, "rev": 2.0 * math.pi},
    "angular_acceleration": {"deg/s2": DEG_RAD, "dps/s": DEG_RAD, "rad/s2": 1.0},
    "linear_speed": {"mm/s": 1e-3, "m/s": 1.0},
}


def to_si(value: float, symbol: str) -> float:
    """``value`` written in unit ``symbol`` (any unit of QUANTITY_UNITS) -> SI."""
    for table in QUANTITY_UNITS.values():
        if symbol in table:
            return value * table[symbol]
    raise KeyError(symbol)


def dimension_of(symbol: str) -> str | None:
    """The dimension (key of QUANTITY_UNITS) of a unit symbol, or None if unknown."""
    for dim, table in QUANTITY_UNITS.items():
        if symbol in table:
            return dim
    return None


#: SI prefixes: a symbol that is a known unit with one of these before it is another scale of
#: that unit (``mg``, ``kN``), never a misspelling to correct
SI_PREFIXES = ("m", "k", "u", "µ", "n", "M", "G", "c", "d", "p")


def prefixed_unit(symbol: str) -> tuple[str, str] | None:
    """``(prefix, unit)`` when ``symbol`` is an SI prefix before a known unit (``"mg"`` ->
    ``("m", "g")``) that is not itself a known unit; else None."""
    known = {s for t in QUANTITY_UNITS.values() for s in t}
    if len(symbol) > 1 and symbol[0] in SI_PREFIXES and symbol[1:] in known and symbol not in known:
        return symbol[0], symbol[1:]
    return None


@functools.cache
def suggest_unit(symbol: str, dimension: str | None = None) -> str | None:
    """The unit symbol ``symbol`` was probably meant to be, or None.

    Units are matched case-sensitively everywhere (``mN`` is not ``MN``); this only
    suggests: the same letters in another case (``DPS`` -> ``dps``), else the closest
    spelling, among the units of ``dimension`` (all units when None or when none fits).
    """
    import difflib

    tables = [QUANTITY_UNITS[dimension]] if dimension else []
    tables.append({s: f for t in QUANTITY_UNITS.values() for s, f in t.items()})
    for table in tables:
        same_letters = [s for s in table if s.lower() == symbol.lower() and s != symbol]
        if same_letters:
            return same_letters[0]   # 'MN' for 'mN': the case is the mistake
    if prefixed_unit(symbol):
        return None   # 'mg' is milli-'g': another scale, not a misspelling of 'g'
    for table in tables:
        near = difflib.get_close_matches(symbol, list(table), n=1, cutoff=0.6)
        if near and near[0] != symbol:
            return near[0]
    return None


def parse_quantity(value, dimension: str) -> float:
    """``"6 g"`` -> 0.0588... (SI). A bare number is rejected: the unit is required.

    ``dimension`` is a key of :data:`QUANTITY_UNITS`. Raises ``ValueError`` with a
    message naming the accepted units (the config layer turns it into one line naming
    the file and key).
    """
    table = QUANTITY_UNITS[dimension]
    accepted = ", ".join(table)
    if isinstance(value, bool) or not isinstance(value, str):
        raise ValueError(f"missing unit: write the {dimension} as a string with a unit, e.g. \"{value} {next(iter(table))}\" (units: {accepted})")
    text = value.strip()
    i = len(text)
    while i > 0 and not (text[i - 1].isdigit() or text[i - 1] == "."):
        i -= 1
    number, unit = text[:i].strip(), text[i:].strip()
    if not unit:
        raise ValueError(f"missing unit in {value!r} (units: {accepted})")
    if unit not in table:
        near = suggest_unit(unit, dimension)
        hint = f"; did you mean {near!r}?" if near else ""
        raise ValueError(f"unknown {dimension} unit {unit!r} in {value!r} (units: {accepted}){hint}")
    try:
        magnitude = float(number)
    except ValueError:
        raise ValueError(f"not a number: {value!r}") from None
    if not math.isfinite(magnitude):
        raise ValueError(f"not a finite number: {value!r}")
    return magnitude * table[unit]


MM_M = 1e-3
NM_M = 1e-9


def nm_to_m(nm):
    """Nanometres -> metres."""
    return nm * NM_M


def k_per_min_to_k_per_s(k_per_min):
    """Temperature rate K/min -> K/s."""
    return k_per_min / 60.0

"""Winding patterns: which supply spool (A or B) winds each layer.

A pattern is a layer string of the letters ``A`` and ``B`` read from the mandrel
outwards (layer 1 first), repeated period by period; a plan's last period may be partial
(:mod:`fogwind.coil.layout`). ``A`` is fiber end 1 (negative
distance from the midpoint), ``B`` fiber end 2. Single-ended patterns (helical,
orthocyclic) wind the whole fiber from one spool, end 1 at the mandrel.
"""

from __future__ import annotations

from dataclasses import dataclass

from fogwind.errors import did_you_mean

#: Named symmetric patterns: one period of their layer string (REFERENCE.md, Patterns).
SYMMETRIC = {
    "dipole": "AB",
    "quadrupole": "ABBA",
    "octupole": "ABBABAAB",  # reverse-quadrupole pairs (US5475774)
    "reverse-octupole": "ABBABAABBAABABBA",  # 16 layers (US5475774)
}
#: Aliases accepted for the named patterns.
ALIASES = {"reverse-quadrupole": "octupole", "reverse-quadrupole-pairs": "octupole"}
#: Single-ended patterns and the winding type each implies.
SINGLE_ENDED = {"helical": "helical", "orthocyclic": "orthocyclic"}

PATTERN_NAMES = tuple(SINGLE_ENDED) + tuple(SYMMETRIC)


@dataclass(frozen=True)
class Pattern:
    """A winding pattern.

    Attributes
    ----------
    name : str
        Pattern name, or ``"custom"`` for a user layer string.
    period : str
        One period of the layer string (``"A"`` for single-ended patterns).
    winding_type : str or None
        ``"helical"``/``"orthocyclic"`` if the pattern fixes the winding type (the
        single-ended patterns), else None (the spec's ``winding.type`` applies).
    """

    name: str
    period: str
    winding_type: str | None = None

    @property
    def single_ended(self) -> bool:
        """The pattern winds from one supply unit only (no ``B`` layer)."""
        return "B" not in self.period

    def layer_string(self, layers: int) -> str:
        """The first ``layers`` letters of the repeated layer string (a partial last period allowed)."""
        p = len(self.period)
        return (self.period * (layers // p + 1))[:layers]


def parse_pattern(text: str) -> Pattern:
    """Pattern from a name or a custom layer string such as ``"ABBABAAB"``.

    Raises
    ------
    ValueError
        Unknown name, a letter other than A/B (position named), or a layer string
        that does not use both spools.
    """
    key = text.strip().lower()
    key = ALIASES.get(key, key)
    if key in SINGLE_ENDED:
        return Pattern(key, "A", SINGLE_ENDED[key])
    if key in SYMMETRIC:
        return Pattern(key, SYMMETRIC[key])
    letters = text.strip().replace(" ", "").upper()
    if not letters:
        raise ValueError(f"empty pattern; use one of {', '.join(PATTERN_NAMES)} or a layer string such as ABBA")
    if not letters.isalpha() or len(letters) < 2 or 2 * sum(ch in "AB" for ch in letters) < len(letters):
        raise ValueError(
            f"unknown pattern {text!r}{did_you_mean(key, PATTERN_NAMES)}; use one of {', '.join(PATTERN_NAMES)} "
            "or a layer string of A and B such as ABBA"
        )
    for pos, ch in enumerate(letters, start=1):
        if ch not in "AB":
            raise ValueError(
                f"unknown pattern letter {ch!r} at position {pos} of {text!r}; a layer string uses only A "
                f"(fiber end 1) and B (fiber end 2), or name one of {', '.join(PATTERN_NAMES)}"
            )
    if "A" not in letters or "B" not in letters:
        raise ValueError(
            f"layer string {text!r} uses only one spool; a symmetric pattern needs both A and B "
            "(for a single-ended coil use 'orthocyclic' or 'helical')"
        )
    if letters.count("A") != letters.count("B"):
        raise ValueError(
            f"layer string {text!r} has {letters.count('A')} A layers and {letters.count('B')} B layers per period; "
            "both halves hold half the fiber, so use as many A layers as B layers"
        )
    if letters[0] != "A":
        raise ValueError(f"layer string {text!r} must start with A (layer 1 is wound from spool A)")
    return Pattern("custom", letters)

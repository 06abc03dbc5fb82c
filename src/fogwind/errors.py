"""Errors a user can fix: bad files, bad keys, impossible values.

Every such error carries one line naming the file (and key, line or column) and
what would fix it. The CLI prints it without a traceback and exits with code 2.
"""

from __future__ import annotations


class FogwindError(Exception):
    """Base of all errors fogwind reports to a user."""

    exit_code = 2


class InputError(FogwindError):
    """Bad user input: a file, a key, a value. Message names where and what to change."""


class DivergenceError(FogwindError):
    """A simulation left its physical range (e.g. unstable gains); names the time it happened."""

    exit_code = 3


def did_you_mean(word: str, choices) -> str:
    """``" (did you mean 'quadrupole'?)"`` for the nearest of ``choices`` to a misspelt
    ``word``, or ``""`` when none is near (difflib's ratio at least 0.6)."""
    import difflib

    near = difflib.get_close_matches(str(word), [str(c) for c in choices], n=1, cutoff=0.6)
    return f" (did you mean {near[0]!r}?)" if near and near[0] != word else ""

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

"""The one way the CLI writes files and folders: checked before any work, written atomically.

Every output a command writes goes through here:

- :func:`file_target` / :func:`folder_target` check a target *before* the command
  does its work, leaving nothing behind: the right kind (a file where a file goes, a
  folder where a folder goes, no file in the way of a parent folder), and writable, by
  creating and removing a probe file in the nearest existing folder (as root,
  ``os.access`` says yes to ``/proc``; only a real write tells); missing folders are
  made when the first file is written;
- :func:`write_text`, :func:`write_bytes` and :func:`atomic` write through a temporary
  file in the target's folder and rename it into place, so a reader never sees half a
  file and a failed write leaves the old file (or none);
- :func:`save_figure` is :func:`atomic` for a matplotlib figure;
- every ``OSError`` becomes one :class:`~fogwind.errors.InputError` line naming the
  path and the option it came from (exit code 2).
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from fogwind.errors import InputError


def os_error(path: str | Path, exc: OSError, option: str | None = None) -> InputError:
    """One line for an OS error on ``path``: ``--out /proc/x: cannot write: Permission denied``."""
    where = f"{option} {path}" if option else str(path)
    reason = exc.strerror or exc.__class__.__name__
    return InputError(f"{where}: cannot write: {reason}")


def _nearest_existing(folder: Path, option: str | None, shown: Path) -> Path:
    """The nearest existing folder at or above ``folder``; a file in the way is one line."""
    for p in [folder, *folder.parents]:
        if p.exists():
            if not p.is_dir():
                what = f"{p} is a file, not a folder" if p != shown else "is a file, not a folder"
                raise InputError(f"{option + ' ' if option else ''}{shown}: {what}")
            return p
    return Path(".")


def _make_parents(folder: Path, option: str | None, shown: Path | None = None) -> None:
    _nearest_existing(folder, option, shown or folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise os_error(shown or folder, exc, option) from None


def _probe(folder: Path, option: str | None, shown: Path) -> None:
    """Create and remove a file in the nearest existing folder at or above ``folder`` (nothing
    is left behind): the only test of writability that holds for root (``os.access`` says
    yes to ``/proc``)."""
    base = _nearest_existing(folder, option, shown)
    try:
        fd, name = tempfile.mkstemp(prefix=".fogwind-probe-", dir=base)
        os.close(fd)
        os.unlink(name)
    except OSError as exc:
        raise os_error(shown, exc, option) from None


def file_target(path: str | Path, option: str | None = "--out", *, overwrite: bool = True,
                suffixes: tuple[str, ...] | None = None) -> Path:
    """Check that ``path`` can be written as a file (parents created); returns it as a Path.

    ``suffixes`` (e.g. ``(".png", ".svg")``) restricts the file name's extension;
    ``overwrite=False`` refuses an existing file.
    """
    path = Path(path)
    name = f"{option + ' ' if option else ''}{path}"
    if suffixes is not None and path.suffix.lower() not in suffixes:
        raise InputError(f"{name}: use a file name ending in {' or '.join(suffixes)}")
    if path.is_dir():
        raise InputError(f"{name}: is a folder; give a file name")
    if path.exists() and not overwrite:
        raise InputError(f"{name}: already exists; give a new file name")
    if path.exists() and not path.is_file():
        raise InputError(f"{name}: is not a regular file")
    _probe(path.parent if str(path.parent) else Path("."), option, path)
    return path


def folder_target(path: str | Path, option: str | None = "--out", *, new: bool = False) -> Path:
    """Check that ``path`` can be written as a folder (created if missing); returns it as a Path.

    ``new=True`` refuses a folder that already holds files (a run folder is never
    written over: a run goes on in its folder only through ``--resume``).
    """
    path = Path(path)
    name = f"{option + ' ' if option else ''}{path}"
    if path.exists() and not path.is_dir():
        raise InputError(f"{name}: is a file, not a folder")
    if new and path.is_dir() and any(path.iterdir()):
        raise InputError(f"{name}: already exists and is not empty; give a new folder "
                         "(or go on with a run in it with --resume)")
    _probe(path, option, path)
    return path


def current_umask() -> int:
    """The process's file-mode creation mask (read without changing it where the OS tells it)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError, IndexError):
        pass
    mask = os.umask(0o022)   # no /proc: the classic read-and-restore
    os.umask(mask)
    return mask


@contextmanager
def atomic(path: str | Path, option: str | None = None) -> Iterator[Path]:
    """A temporary path beside ``path`` to write; renamed onto ``path`` when the block succeeds.

    The file gets the mode a plain ``open(path, "w")`` would give it (0666 less the umask),
    not the temporary file's private 0600."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    _make_parents(folder, option, path)
    try:
        fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp" + path.suffix, dir=folder)
        os.fchmod(fd, 0o666 & ~current_umask())
        os.close(fd)
    except OSError as exc:
        raise os_error(path, exc, option) from None
    tmp = Path(tmp_name)
    try:
        yield tmp
        os.replace(tmp, path)
    except OSError as exc:
        raise os_error(path, exc, option) from None
    finally:
        if tmp.exists():
            tmp.unlink()


def write_bytes(path: str | Path, data: bytes, option: str | None = None) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file + rename)."""
    with atomic(path, option) as tmp:
        with tmp.open("wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
    return Path(path)


def write_text(path: str | Path, text: str, option: str | None = None) -> Path:
    """Write UTF-8 ``text`` to ``path`` atomically (temporary file + rename)."""
    return write_bytes(path, text.encode("utf-8"), option)


def save_figure(fig, path: str | Path, option: str | None = None, **savefig_kw) -> Path:
    """``fig.savefig`` to ``path`` atomically; the format follows ``path``'s extension."""
    path = Path(path)
    fmt = savefig_kw.pop("format", None) or (path.suffix.lstrip(".").lower() or None)
    with atomic(path, option) as tmp:
        fig.savefig(tmp, format=fmt, **savefig_kw)
    return path


def make_folder(path: str | Path, option: str | None = None) -> Path:
    """``mkdir -p`` with OS errors as one line naming the path."""
    path = Path(path)
    _make_parents(path, option)
    return path

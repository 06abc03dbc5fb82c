"""The one output helper: targets checked before work (nothing left behind), atomic writes, one-line OS errors."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from fogwind.errors import InputError
from fogwind.outputs import atomic, file_target, folder_target, write_text


def test_targets_are_checked_without_leaving_anything(tmp_path):
    target = tmp_path / "new" / "deeper" / "x.wind"
    assert file_target(target) == target
    assert not (tmp_path / "new").exists()            # the check made no folder
    assert list(tmp_path.iterdir()) == []              # and left no probe file
    assert folder_target(tmp_path / "run", new=True) == tmp_path / "run" and not (tmp_path / "run").exists()


@pytest.mark.parametrize("make, target, words", [
    (lambda d: (d / "f").write_text(""), "f/x.wind", "f is a file, not a folder"),
    (lambda d: (d / "dir").mkdir(), "dir", "is a folder; give a file name"),
    (lambda d: None, "/proc/fogwind/x.wind", "cannot write"),
])
def test_a_bad_file_target_is_one_line_naming_the_option(tmp_path, make, target, words):
    make(tmp_path)
    path = target if target.startswith("/") else tmp_path / target
    with pytest.raises(InputError) as err:
        file_target(path, "--out")
    assert str(err.value).startswith(f"--out {path}:") and words in str(err.value)


def test_a_run_folder_is_never_written_over(tmp_path):
    (tmp_path / "run").mkdir()
    folder_target(tmp_path / "run", new=True)          # empty: fine
    (tmp_path / "run" / "run.json").write_text("{}")
    with pytest.raises(InputError, match="already exists and is not empty"):
        folder_target(tmp_path / "run", "--out", new=True)
    with pytest.raises(InputError, match="is a file, not a folder"):
        folder_target(tmp_path / "run" / "run.json")


def test_writes_are_atomic_a_failed_write_keeps_the_old_file(tmp_path):
    path = tmp_path / "summary.json"
    write_text(path, "old")
    with pytest.raises(RuntimeError):
        with atomic(path) as tmp:
            tmp.write_text("half")
            raise RuntimeError("the writer died")
    assert path.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]   # no temporary left
    write_text(path, "new")
    assert path.read_text() == "new"


def test_an_os_error_while_writing_is_one_line(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    full = folder / "x.txt"
    os.symlink("/proc/self/nonexistent/place", folder / "link")
    with pytest.raises(InputError, match=r"cannot write"):
        write_text(Path(folder / "link") / "x.txt", "text", "--out")
    assert not full.exists()


@pytest.mark.parametrize("mask", [0o022, 0o077])
def test_every_file_of_a_wind_honours_the_umask(tmp_path, cli, mask):
    """A run folder, its report and a compiled program get 0666 less the umask, as `open()` would
    give them (the atomic writer's temporary file is 0600; that must not leak into the result)."""
    import os

    from tests.server.harness import SHORT

    previous = os.umask(mask)
    try:
        assert cli("wind", str(SHORT), "--out", str(tmp_path / "run")).code == 0
        assert cli("program", "examples/strategic_quadrupole.toml", "--out", str(tmp_path / "q.wind")).code == 0
    finally:
        os.umask(previous)
    files = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert len(files) > 5
    modes = {str(p.relative_to(tmp_path)): oct(p.stat().st_mode & 0o777) for p in files}
    assert set(modes.values()) == {oct(0o666 & ~mask)}, modes

"""The program's ``# coil spec:`` line: written relative to the program's folder, read back the
same way by check, wind and the server, never relative to the working directory; a program
without any command is refused by check and wind."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from fogwind.errors import InputError
from fogwind.program.wound_coil import spec_from_program

SMALL = Path(__file__).parent / "data" / "small_quadrupole.toml"


def test_relative_paths_are_relative_to_the_programs_folder(tmp_path, monkeypatch):
    (tmp_path / "base").mkdir()
    (tmp_path / "progs").mkdir()
    (tmp_path / "base" / "c.toml").write_text("x")
    prog = tmp_path / "progs" / "p.wind"
    assert spec_from_program(["# coil spec: ../base/c.toml"], prog) == tmp_path / "progs" / "../base/c.toml"
    # a file of that name in the working directory is never taken
    monkeypatch.chdir(tmp_path)
    (tmp_path / "c.toml").write_text("x")
    with pytest.raises(InputError, match="relative to the program's folder"):
        spec_from_program(["# coil spec: c2/c.toml"], prog)
    # the file name beside the program (a program kept or uploaded with its spec)
    (tmp_path / "progs" / "c.toml").write_text("x")
    assert spec_from_program(["# coil spec: elsewhere/c.toml"], prog) == tmp_path / "progs" / "c.toml"
    assert spec_from_program([f"# coil spec: {tmp_path / 'base' / 'c.toml'}"], prog) == tmp_path / "base" / "c.toml"


def test_compiled_program_finds_its_spec_from_any_working_directory(tmp_path, cli, monkeypatch):
    (tmp_path / "specs").mkdir()
    spec = tmp_path / "specs" / "small.toml"
    shutil.copy(SMALL, spec)
    out = tmp_path / "programs" / "small.wind"
    out.parent.mkdir()
    monkeypatch.chdir(tmp_path)
    assert cli("program", "specs/small.toml", "--out", str(out)).code == 0
    assert "# coil spec: ../specs/small.toml" in out.read_text()
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    assert cli("check", str(out), "--no-dry-run").code == 0
    spec.rename(tmp_path / "specs" / "moved.toml")
    for command in (("check", str(out), "--no-dry-run"), ("wind", str(out), "--out", str(tmp_path / "run"))):
        result = cli(*command)
        assert result.code == 2, result.err
        lines = result.err.strip().splitlines()
        assert len(lines) == 1 and f"{out}:" in lines[0] and "'# coil spec: ../specs/small.toml'" in lines[0]
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("text", ["", "# comments only\n\n# nothing else\n"])
def test_a_program_without_a_command_is_refused(tmp_path, cli, text):
    prog = tmp_path / "empty.wind"
    prog.write_text(text)
    for command in (("check", str(prog)), ("wind", str(prog), "--out", str(tmp_path / "run"))):
        result = cli(*command)
        assert result.code == 2
        assert result.err.strip() == f"fogwind: error: {prog}: no command in the program (empty or comments only): " \
                                     "nothing to check or wind"
    assert not (tmp_path / "run").exists()

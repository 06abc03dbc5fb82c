"""A slow zone is slower than the winding speed: a faster one is refused before a program is written."""

from __future__ import annotations

from pathlib import Path

SMALL_SPEC = Path(__file__).parent / "data" / "small_quadrupole.toml"


def test_a_slow_speed_above_the_winding_speed_is_refused_naming_both(cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("small.toml").write_text(SMALL_SPEC.read_text())
    res = cli("program", "small.toml", "--speed", "90", "--slow-speed", "120", "--out", "p.wind")
    assert res.code == 2 and not Path("p.wind").exists()
    (line,) = res.err.strip().splitlines()
    assert "--slow-speed 120 dps: above the winding speed 90 dps" in line and "Traceback" not in res.err
    # equal is allowed (no slow zone), and so is slower
    assert cli("program", "small.toml", "--speed", "90", "--slow-speed", "90", "--out", "q.wind").code == 0
    assert cli("program", "small.toml", "--speed", "90", "--slow-speed", "30", "--out", "r.wind").code == 0
    assert "slow_speed 30 dps" in Path("r.wind").read_text()

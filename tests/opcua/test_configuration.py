"""The controller's machine configuration: the check and the dry run before a controller run use the
machine file the controller serves (``MachineConfiguration``), not the host's; a configuration that
cannot be read, does not match its version, or disagrees with ``--machine`` is one line, exit 2."""

from __future__ import annotations

import asyncio
import re

import pytest

from fogwind.machine.params import default_machine_path
from fogwind.opcua.configuration import config_version
from tests.opcua.conftest import SHORT, PlcThread

SPEED_REFUSAL = "4:1: speed: 90 dps is above the main shaft's 60 dps"


def _slow_machine(tmp_path):
    """The shipped machine file with the main shaft limited to 60 dps (the short program winds at 90)."""
    text, n = re.subn(r"(?m)^max_speed_dps = 300\.0", "max_speed_dps = 60.0", default_machine_path().read_text())
    assert n == 1
    path = tmp_path / "slow.toml"
    path.write_text(text)
    return path


@pytest.fixture
def slow_plc(tmp_path):
    p = PlcThread(speed=None, machine=_slow_machine(tmp_path)).start()
    yield p
    p.stop()


def _one_line(res, *words):
    assert res.code == 2, (res.code, res.out, res.err)
    lines = [line for line in res.err.splitlines() if line.strip()]
    assert len(lines) == 1 and "Traceback" not in res.err, res.err
    for w in words:
        assert w in lines[0], lines[0]


def test_the_controller_serves_its_machine_file_with_its_version(plc):
    nodes = plc.plc.nodes.variables
    toml = asyncio.run_coroutine_threadsafe(nodes["MachineConfiguration/Toml"].read_value(), plc.loop).result(10)
    version = asyncio.run_coroutine_threadsafe(nodes["MachineConfiguration/Version"].read_value(), plc.loop).result(10)
    assert toml == default_machine_path().read_text() and version == config_version(toml)


def test_the_check_and_the_wind_use_the_controllers_machine(cli, tmp_path, plc, slow_plc):
    """Must-fail: the same program passes on a controller with the shipped machine and is refused,
    before anything moves, on one whose shaft is slower; the host's own machine file is not used."""
    assert cli("check", SHORT, "--backend", plc.url).code == 0
    res = cli("check", SHORT, "--backend", slow_plc.url)
    assert res.code == 2 and res.err.strip().endswith(SPEED_REFUSAL), res.err
    res = cli("wind", SHORT, "--backend", slow_plc.url, "--out", tmp_path / "run", "--unattended")
    assert res.code == 2 and SPEED_REFUSAL in res.err, res.err
    assert not (tmp_path / "run" / "events.jsonl").exists()
    assert slow_plc.plc.event_seq == 0   # the controller did nothing


def test_a_machine_file_that_disagrees_with_the_controllers(cli, tmp_path, plc):
    res = cli("wind", SHORT, "--backend", plc.url, "--machine", _slow_machine(tmp_path), "--out", tmp_path / "run",
              "--unattended")
    _one_line(res, "--machine", "disagrees with the machine configuration of the controller", plc.url)
    same = tmp_path / "same.toml"
    same.write_text(default_machine_path().read_text())
    assert cli("check", SHORT, "--backend", plc.url, "--machine", same, "--no-dry-run").code == 0


def test_a_configuration_that_does_not_match_its_version(cli, tmp_path, plc):
    node = plc.plc.nodes.variables["MachineConfiguration/Version"]
    asyncio.run_coroutine_threadsafe(node.write_value("0" * 64), plc.loop).result(10)
    res = cli("wind", SHORT, "--backend", plc.url, "--out", tmp_path / "run", "--unattended")
    _one_line(res, "--backend", plc.url, "does not match its version")
    node = plc.plc.nodes.variables["MachineConfiguration/Toml"]
    asyncio.run_coroutine_threadsafe(node.write_value(""), plc.loop).result(10)
    res = cli("check", SHORT, "--backend", plc.url)
    _one_line(res, "--backend", plc.url, "serves no machine configuration")

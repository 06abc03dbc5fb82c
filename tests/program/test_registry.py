"""The command registry: one entry per command, consistent with the Backend protocol."""

from __future__ import annotations

import inspect

import pytest

from fogwind.machine.backend import Backend
from fogwind.program.checker import standard_library
from fogwind.program.commands import REGISTRY, CommandSpec, ParamSpec, register
from fogwind.program.nodes import Pos, Value
from fogwind.program.recorder import RecordingBackend


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_backend_method_takes_exactly_the_command_parameters(name):
    spec = REGISTRY[name]
    assert spec.help and all(p.help for p in spec.params)
    if spec.backend_method is None:
        assert spec.kind == "program"
        return
    method = getattr(Backend, spec.backend_method)
    params = [p for p in inspect.signature(method).parameters if p != "self"]
    assert params == [p.name for p in spec.params]


def test_registry_covers_the_issue_commands():
    execution = {n for n, s in REGISTRY.items() if s.kind == "execution"}
    parameter = {n for n, s in REGISTRY.items() if s.kind == "parameter"}
    assert {"home", "move", "wind", "layer", "tension", "clamp", "unclamp", "couple", "decouple",
            "brake", "dwell", "checkpoint", "fault"} <= execution
    assert {"speed", "slow_speed", "accel", "jog_zone", "set_tension", "gains"} <= parameter
    assert "swap" in standard_library()


def test_ranges_are_ordered_and_units_known():
    from fogwind import units

    for spec in REGISTRY.values():
        for p in spec.params:
            if p.minimum is not None and p.maximum is not None:
                assert p.minimum < p.maximum, (spec.name, p.name)
            if p.kind == "quantity":
                assert p.unit in units.QUANTITY_UNITS[p.dimension]


def test_registering_a_name_twice_is_refused():
    with pytest.raises(ValueError, match="registered twice"):
        register(CommandSpec("home", "execution", "again", (), "home"))


def test_read_converts_to_si_and_names_the_problem():
    p = ParamSpec("value", "quantity", "t", "force", "g", 0.5, 50.0)
    pos = Pos("f", 1, 1)
    si, problem = p.read(Value("quantity", "6 g", pos, 6.0, "g"))
    assert problem is None and si == pytest.approx(6 * 9.80665e-3)
    si, problem = p.read(Value("quantity", "0.1 N", pos, 0.1, "N"))
    assert problem is None and si == pytest.approx(0.1)  # 10.2 g: inside the range
    assert "above the maximum 50 g" in p.read(Value("quantity", "1 N", pos, 1.0, "N"))[1]
    assert "without a unit" in p.read(Value("number", "6", pos, 6.0))[1]


def test_recorder_implements_every_backend_method():
    backend = RecordingBackend()
    assert isinstance(backend, Backend)
    for name, _ in inspect.getmembers(Backend, inspect.isfunction):
        if not name.startswith("_"):
            assert callable(getattr(backend, name))


def test_commands_cli_lists_every_command_and_sublist(cli):
    res = cli("commands", "--json")
    assert res.code == 0
    data = res.json()
    assert {c["name"] for c in data["commands"]} == set(REGISTRY)
    swap = next(s for s in data["sublists"] if s["name"] == "swap")
    assert swap["params"] == ["from", "to"] and "ride" in swap["help"]
    text = cli("commands").out
    for name in REGISTRY:
        assert f"  {name} " in text
    one = cli("commands", "jog_zone")
    assert "15..40 deg" in one.out and "  speed " not in one.out
    assert cli("commands", "nonsense").code == 2

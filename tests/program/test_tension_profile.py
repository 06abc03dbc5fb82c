"""A tension profile along the pack: in the coil spec, in the compiled program, held by the loops.

``[winding.tension_profile]`` (:mod:`fogwind.coil.tension_profile`) gives the set tension by
layer or by radius; the compiler writes a ``set_tension`` of the paying unit before each
layer whose tension changes; the twin winds each layer at its own set point and the
summary reports it.
"""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fogwind.coil.spec import spec_from_dict
from fogwind.coil.tension_profile import TensionProfileSpec, layer_tensions_g
from fogwind.errors import InputError
from fogwind.program.checker import check_text
from fogwind.program.compile import WindingParameters, compile_plan, parameters_from_spec, plan_speed_limit

from tests.program.conftest import SMALL_SPEC

try:
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python < 3.11
    import tomli as tomllib


def _plan():
    layers = [SimpleNamespace(index=i, half=h, configuration="a" if h == "A" else "d", direction="+x" if i % 2 else "-x",
                              turns=3, radius_m=0.05 + 0.0002 * (i - 1), s_start_m=0.0, s_end_m=0.1)
              for i, h in enumerate("ABBA", start=1)]
    return SimpleNamespace(fiber_length_m=1.0, layers=layers)


def _spec(profile: dict | None, **winding):
    data = tomllib.loads(SMALL_SPEC.read_text())
    data["winding"].update(winding)
    if profile is not None:
        data["winding"]["tension_profile"] = profile
    return spec_from_dict(data, "coil.toml")


@given(points=st.lists(st.tuples(st.integers(1, 60), st.floats(0.5, 50.0)), min_size=1, max_size=6,
                       unique_by=lambda p: p[0]).map(sorted),
       layer=st.integers(1, 80))
def test_the_profile_interpolates_between_its_points_and_holds_outside(points, layer):
    profile = TensionProfileSpec(by="layer", points=points)
    g = profile.tension_g(layer, 0.05)
    xs, gs = zip(*points)
    assert min(gs) - 1e-9 <= g <= max(gs) + 1e-9
    if layer <= xs[0]:
        assert g == pytest.approx(gs[0])
    elif layer >= xs[-1]:
        assert g == pytest.approx(gs[-1])
    for x, v in points:   # through every point
        assert profile.tension_g(x, 0.05) == pytest.approx(v)


def test_by_radius_reads_the_layer_radius_in_mm():
    profile = TensionProfileSpec(by="radius_mm", points=[(50.0, 8.0), (50.6, 5.0)])
    assert profile.tension_g(99, 0.0503) == pytest.approx(6.5)   # halfway in radius, whatever the index
    assert [g for _, g in layer_tensions_g(profile, _plan().layers)] == [8.0, 7.0, 6.0, 5.0]


@pytest.mark.parametrize("profile, key, words", [
    ({"by": "layer", "points": [[4, 8.0], [1, 5.0]]}, "winding.tension_profile.points", "does not increase"),
    ({"by": "layer", "points": [[1, 8.0], [1, 5.0]]}, "winding.tension_profile.points", "does not increase"),
    ({"by": "layer", "points": []}, "winding.tension_profile.points", "at least 1"),
    ({"by": "layer", "points": [[1, 0.0]]}, "winding.tension_profile.points", "must lie in (0, 100]"),
    ({"by": "layer", "points": [[1, float("nan")]]}, "winding.tension_profile.points", "finite"),
    ({"by": "turn", "points": [[1, 6.0]]}, "winding.tension_profile.by", "'layer' or 'radius_mm'"),
    ({"points": [[1, 6.0]]}, "winding.tension_profile.by", "required"),
    ({"by": "layer", "points": [[1, 6.0]], "tension": 3}, "winding.tension_profile.tension", ""),
])
def test_a_bad_profile_names_the_file_and_key(profile, key, words):
    with pytest.raises(InputError) as err:
        _spec(profile)
    assert str(err.value).startswith(f"coil.toml: {key}") and words in str(err.value)


def test_a_profile_outside_the_set_tension_range_is_refused_naming_the_key():
    spec = _spec({"by": "layer", "points": [[1, 0.2], [4, 5.0]]})
    with pytest.raises(InputError, match=r"coil.toml: winding.tension_profile: layer 1 at 0.2: must lie in 0.5..50 g"):
        parameters_from_spec(spec, _plan())


def test_the_program_sets_each_layers_tension_before_it():
    spec = _spec({"by": "layer", "points": [[1, 8.0], [4, 5.0]]})
    params = parameters_from_spec(spec, _plan())
    assert params.layer_tensions_g == ((1, 8.0), (2, 7.0), (3, 6.0), (4, 5.0))
    text = compile_plan(_plan(), params)
    lines = [l for l in text.splitlines() if l and not l.startswith("#")]
    # each unit starts at its first layer's tension; B changes between its layers 2 and 3 (at
    # rest, ACTIVE), A before the swap that makes it pay out layer 4 (riding)
    assert lines[4:6] == ["set_tension A 8 g", "set_tension B 7 g"]
    order = [l.split()[0] if l.startswith(("layer", "checkpoint")) else l for l in lines[6:]]
    assert order == ["call start active=A", "layer", "checkpoint", "call first_swap from=A to=B", "layer",
                     "checkpoint", "set_tension B 6 g", "layer", "checkpoint", "set_tension A 5 g",
                     "call swap from=B to=A", "layer", "checkpoint", "call finish active=A riding=B"]
    assert "# tension profile: 6 g from layer 3 on (was 7 g)" in text
    assert check_text(text, "p.wind", machine=None).ok


def test_without_a_profile_or_with_tension_given_every_layer_winds_at_one_tension():
    plain = compile_plan(_plan(), parameters_from_spec(_spec(None, tension_g=6.0), _plan()))
    flat = compile_plan(_plan(), parameters_from_spec(_spec({"by": "layer", "points": [[1, 6.0]]}, tension_g=6.0),
                                                        _plan()))
    assert [l for l in flat.splitlines() if not l.startswith("#")] == \
           [l for l in plain.splitlines() if not l.startswith("#")]   # a flat profile: the same commands
    overridden = parameters_from_spec(_spec({"by": "layer", "points": [[1, 8.0], [4, 5.0]]}), _plan(), tension_g=4.0)
    assert overridden.layer_tensions_g == () and overridden.layer_tension_g(3) == 4.0


def test_the_speed_limit_binds_at_the_layer_with_the_least_room():
    """Speed limit ~ tension / radius here: the outermost layer is not the binding one when
    an inner layer winds at a much lower tension."""
    def limit_at(r, t_g):
        return 100.0 * t_g / (r * 100.0)

    plan = _plan()
    plain = plan_speed_limit(plan, 6.0, limit_at, 2.0)
    assert plain.layer == 4
    profiled = plan_speed_limit(plan, 6.0, limit_at, 2.0, layer_tensions_g={1: 8.0, 2: 3.0, 3: 6.0, 4: 6.0})
    assert (profiled.layer, profiled.tension_g) == (2, 3.0) and profiled.speed_dps < plain.speed_dps


def test_the_twin_holds_each_layers_set_point(cli, tmp_path, monkeypatch):
    """End to end on the small coil: 8 -> 5 g decreasing outward; every layer's mean within
    0.1 g of its own set point, which the summary and the wind's --json name."""
    monkeypatch.chdir(tmp_path)
    text = SMALL_SPEC.read_text() + '\n[winding.tension_profile]\nby = "layer"\npoints = [[1, 8.0], [4, 5.0]]\n'
    (tmp_path / "small.toml").write_text(text)
    assert cli("program", "small.toml", "--out", "small.wind").code == 0
    result = cli("wind", "small.wind", "--out", "run", "--json")
    assert result.code == 0, result.err
    rows = result.json()["tension_by_layer"]
    assert [(r["layer"], r["set_point_g"]) for r in rows] == [(1, 8.0), (2, 7.0), (3, 6.0), (4, 5.0)]
    for r in rows:
        assert abs(r["mean_g"] - r["set_point_g"]) < 0.1, r
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    paying = [r for r in summary["layers"] if r["state"] == "ACTIVE" and r["winding"] and r["layer"] > 0]
    assert [r["set_point_g"] for r in paying] == [8.0, 7.0, 6.0, 5.0]
    assert "set point g" in (tmp_path / "run" / "report.html").read_text()

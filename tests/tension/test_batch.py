"""The parallel batch runner: same numbers as single runs, divergence, grids, CLI."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind.errors import DivergenceError, InputError
from fogwind.tension import batch
from fogwind.tension.simulate import kernel_inputs, load_scenario, run_scenario


def short(name: str, seconds: float = 3.0):
    return load_scenario(name).model_copy(update={"duration": seconds})


def with_gains(sc, loop: str, **gains):
    ctrl = sc.controller.model_copy(update={loop: getattr(sc.controller, loop).model_copy(update=gains)})
    return sc.model_copy(update={"controller": ctrl})


def assert_same_metrics(row: np.ndarray, single: dict) -> None:
    for j, name in enumerate(batch.METRIC_NAMES[:-1]):
        assert row[j] == pytest.approx(single[name], rel=1e-9, abs=1e-9), name


@pytest.mark.parametrize("name", ["constant", "slowzone_friction_noise"])
def test_grid_points_match_single_runs(name):
    sc = short(name)
    axes = {"controller.loop2.kp": [1.5, 2.8], "controller.loop1.kd": [0.03, 0.053]}
    res = batch.run_grid(sc, axes)
    assert res.n_scenarios == 4 and res.n_diverged == 0
    for label, row in zip(res.labels, res.metrics):
        single = run_scenario(with_gains(with_gains(sc, "loop2", kp=label["controller.loop2.kp"]),
                                         "loop1", kd=label["controller.loop1.kd"]))
        assert_same_metrics(row, single.metrics)
        assert math.isnan(row[batch.M_DIVERGED])


@settings(max_examples=8, deadline=None)
@given(kp=st.floats(0.2, 1.5), ki=st.floats(0.0, 8.0), friction=st.booleans())
def test_random_loop1_gains_match_single_runs(kp, ki, friction):
    sc = short("slowzone_friction_noise", 2.0).model_copy(update={"friction": friction})
    res = batch.run_grid(sc, {"controller.loop1.kp": [kp], "controller.loop1.ki": [ki]})
    try:
        single = run_scenario(with_gains(sc, "loop1", kp=kp, ki=ki))
    except DivergenceError:
        assert not math.isnan(res.metrics[0, batch.M_DIVERGED])
        return
    assert_same_metrics(res.metrics[0], single.metrics)


def test_unstable_gains_are_reported_as_divergence_with_the_time():
    # a dancer motor without its force limit, so the unstable point runs away instead of saturating;
    # a 24 Hz load-cell low-pass, whose lag makes kp = 80 unstable (the shipped 140 Hz one keeps it stable)
    sc = short("constant", 4.0).with_values({"controller.loop2.out_min": -50.0, "controller.loop2.out_max": 50.0,
                                              "controller.loop2.filter_hz": 23.81})
    res = batch.run_grid(sc, {"controller.loop2.kp": [3.5, 80.0]})
    good, bad = res.metrics
    assert math.isnan(good[batch.M_DIVERGED]) and np.isfinite(good[: batch.M_DIVERGED]).all()
    assert np.isnan(bad[: batch.M_DIVERGED]).all()
    with pytest.raises(DivergenceError) as exc:
        run_scenario(with_gains(sc, "loop2", kp=80.0))
    assert f"t = {bad[batch.M_DIVERGED]:.3f} s" in str(exc.value)
    assert res.n_diverged == 1
    assert res.best() == 0


def test_results_do_not_depend_on_workers_chunking_blocks_or_order():
    sc = short("slowzone_friction_noise", 2.0)
    labels, x0, p, c, sh = batch.grid_scenarios(sc, {"controller.loop2.kp": [1.0, 2.0, 3.0, 4.0],
                                                     "controller.loop2.ki": [0.5, 1.75, 3.0]})
    args = (sh.flags, sh.f_p, sh.ff, sh.noise)
    kw = {"tension_set_N": sh.tension_N, "band_N": sh.band_N, "motion_start_s": sh.motion_start_s}
    a = batch.run_batch(x0, p, c, *args, chunk=1, workers=2, **kw).metrics
    b = batch.run_batch(x0, p, c, *args, chunk=256, block_steps=777, workers=1, **kw).metrics
    rev = batch.run_batch(x0[::-1], p[::-1], c[::-1], *args, chunk=5, **kw).metrics[::-1]
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, rev)
    assert len({tuple(r) for r in a}) == len(a)  # the gains do change the result


def test_grid_order_last_axis_fastest():
    labels = batch.expand_grid({"controller.loop1.kp": [1, 2], "controller.loop2.kp": [3, 4, 5]})
    assert [(d["controller.loop1.kp"], d["controller.loop2.kp"]) for d in labels] == [
        (1, 3), (1, 4), (1, 5), (2, 3), (2, 4), (2, 5)]


@pytest.mark.parametrize("key, values, needle", [
    ("profile.speed_dps", [60.0], "grid.profile.speed_dps"),
    ("controller.loop1.kq", [1.0], "kq"),
    ("controller.loop1.kp", [-1.0], "kp"),
    ("plant.J_s", [-1e-5], "J_s"),
])
def test_bad_grid_keys_and_values_are_input_errors(key, values, needle):
    with pytest.raises(InputError) as exc:
        batch.grid_scenarios(short("constant", 1.0), {key: values}, source="g.toml")
    msg = str(exc.value)
    assert "g.toml" in msg and needle in msg and "\n" not in msg


# --- CLI -------------------------------------------------------------------------------------


@pytest.fixture
def batch_cli(cli):
    """The ``tension batch`` command, registered on the root CLI by ``fogwind.cli``."""
    return cli


def write_grid(tmp_path, body: str):
    (tmp_path / "short.toml").write_text('conditions = "chapter4"\nduration = "2 s"\nfriction = true\n'
                                         '[noise]\nenabled = true\n[profile]\nslow_zone = true\n')
    path = tmp_path / "grid.toml"
    path.write_text(body)
    return path


def test_cli_batch_json_and_report(batch_cli, tmp_path):
    grid = write_grid(tmp_path, 'scenario = "short.toml"\n[grid]\n"controller.loop2.kp" = [2.0, 2.8]\n'
                                '"controller.loop1.kp" = { start = 0.5, stop = 0.9, num = 3 }\n')
    res = batch_cli("tension", "batch", grid, "--out", tmp_path / "rep", "--json", "--no-progress", "--top", "2")
    assert res.code == 0, res.err
    data = res.json()
    assert data["n_scenarios"] == 6 and data["duration_s"] == pytest.approx(2.0)
    assert data["scenario"] == "short" and len(data["top"]) == 2
    assert data["top"][0]["std_g"] <= data["top"][1]["std_g"]
    assert data["best"]["std_g"] == data["top"][0]["std_g"]
    for f in ("batch.csv", "batch.json", "batch.png"):
        assert (tmp_path / "rep" / f).stat().st_size > 0
    assert len((tmp_path / "rep" / "batch.csv").read_text().splitlines()) == 7


@pytest.mark.parametrize("body, needle", [
    ('scenario = "short.toml"\n[grid]\n"profile.speed_dps" = [60.0]\n', "grid.profile.speed_dps"),
    ('scenario = "short.toml"\nthreads = 4\n[grid]\n"controller.loop1.kp" = [1.0]\n', "threads"),
    ('scenario = "short.toml"\n[grid]\n"controller.loop1.kp" = { start = 0, stop = 1, num = 0 }\n', "num"),
    ('scenario = "nope.toml"\n[grid]\n"controller.loop1.kp" = [1.0]\n', "nope.toml"),
])
def test_cli_batch_bad_input_is_one_line_exit_2(batch_cli, tmp_path, body, needle):
    grid = write_grid(tmp_path, body)
    res = batch_cli("tension", "batch", grid, "--out", tmp_path / "rep", "--no-progress")
    assert res.code == 2
    lines = res.err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in res.err


def test_broadcast_inputs_do_not_trigger_a_second_kernel_compile():
    """run_batch copies read-only/broadcast inputs so the kernel keeps one signature."""
    from fogwind.tension import kernel as kn

    k = kernel_inputs(short("constant", 0.2))
    ro = [np.broadcast_to(a, a.shape) for a in (k.x0, k.p, k.c, k.flags, k.f_p, k.ff, k.noise)]
    assert not ro[1].flags.writeable
    kn.step_closed_loop(k.x0.copy(), k.p, k.c, k.flags, k.f_p, k.ff, k.noise, kn.output_buffer(len(k.f_p), 1))
    before = len(kn.step_closed_loop.signatures)  # the writable-array signature exists now
    res = batch.run_batch(*ro, tension_set_N=k.tension_N, workers=1)
    assert res.n_scenarios == 1 and np.isfinite(res.metrics[0, batch.M_STD])
    assert len(kn.step_closed_loop.signatures) == before

"""Learning control over turns on the machine twin (issue 14): the repetitive learner of
:mod:`fogwind.tension.learning` in the paying unit's tension link.

What it must do on the twin: take the once-per-rev component of the measured tension
down over the first turns of a layer, below the same loops without learning; forget at a
layer change; clear the bins a speed change touches; keep its correction within its
limit; come back exactly from a snapshot (a monitor's rollback, a checkpoint).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind import units
from fogwind.machine.params import load_machine_params
from fogwind.machine.twin import Twin
from fogwind.program.checker import check_text
from fogwind.program.interpreter import Interpreter
from fogwind.program.machine_link import MachineLink
from fogwind.tension.learning import LearningConfig
from fogwind.tension.unit_model import load_unit_model

SHORT = Path(__file__).resolve().parents[1] / "server" / "data" / "short.wind"   # 2 layers of A: 8 and 7 turns
HARMONICS = (1, 2, 3)   # the once-per-rev component: the first turn harmonics


def _params_with(controller):
    p = load_machine_params()
    unit_a = p.units["A"].model_copy(update={"controller": controller})
    return p.model_copy(update={"units": {**p.units, "A": unit_a}})


def _run(text: str, controller: str | None, unit_model=None):
    """Run ``text`` on a twin with unit A on ``controller``; (twin, signals by name, events)."""
    signals = []
    twin = Twin(params=_params_with(controller), signal_sink=signals.append, unit_model=unit_model)
    result = Interpreter(check_text(text, "prog.wind"), MachineLink(twin)).run()
    assert result.outcome == "completed", result
    sig = {k: np.concatenate([np.atleast_1d(np.asarray(s[k], float)) for s in signals]) for k in signals[0]}
    return twin, sig, list(twin.sink.events)


def once_per_rev_by_layer(sig: dict, name: str = "load_cell_A_g") -> list[list[float]]:
    """Per wind (a layer: the shaft turns from rest to rest) and per turn of it, the amplitude
    [g] of the turn harmonics 1-3 of ``name`` over the shaft angle (noise of the 1.5 g raw
    load cell adds about 0.03 g over a turn's 2000 samples)."""
    moving = sig["shaft_dps"] > 1.0
    edges = np.flatnonzero(np.diff(np.concatenate([[0], moving.astype(int), [0]])))
    out = []
    for a, b in zip(edges[::2], edges[1::2]):
        th, v = sig["theta_rad"][a:b], sig[name][a:b]
        turn = np.floor((th - th[0]) / (2 * math.pi)).astype(int)
        amps = []
        for j in range(int(turn.max())):   # whole turns (the last one's deceleration dropped)
            m = turn == j
            x = v[m] - v[m].mean()
            amps.append(math.sqrt(sum(abs(2 * np.mean(x * np.exp(-1j * k * th[m]))) ** 2 for k in HARMONICS)))
        out.append(amps)
    return out


@pytest.fixture(scope="module")
def short_winds():
    """short.wind (slow zone, no feedforward) with unit A on fogwind_learning and on
    fogwind_ff: the same loops, notch and feedforward source, learning off."""
    model = load_unit_model()
    same = model.controllers["fogwind_learning"].model_copy(update={"learning": LearningConfig()})
    assert same == model.controllers["fogwind_ff"]   # the comparison is learning alone
    text = SHORT.read_text()
    return {name: _run(text, name) for name in ("fogwind_learning", "fogwind_ff")}


def test_the_once_per_rev_error_falls_over_the_first_turns_of_each_layer(short_winds):
    """Turn 1 (the first whole one) of each layer carries the slow zone's once-per-rev error
    (about 0.1 g); with learning it is down to under 60 % of that by turns 3-5 and under
    60 % of the same loops without learning, which keep it; each layer starts afresh."""
    on = once_per_rev_by_layer(short_winds["fogwind_learning"][1])
    off = once_per_rev_by_layer(short_winds["fogwind_ff"][1])
    assert [len(t) for t in on] == [len(t) for t in off] == [7, 6]
    for layer_on, layer_off in zip(on, off):
        late_on, late_off = np.mean(layer_on[3:6]), np.mean(layer_off[3:6])
        assert layer_on[1] == pytest.approx(layer_off[1], rel=0.25)   # nothing learned yet: as without
        assert late_on < 0.6 * layer_on[1]                            # learned within a few turns
        assert late_off > 0.8 * layer_off[1]                          # without learning it stays
        assert late_on < 0.6 * late_off


def test_the_memory_is_cleared_at_each_layer_change_and_logged(short_winds):
    twin, _, events = short_winds["fogwind_learning"]
    resets = [e for e in events if e["kind"] == "learning_reset"]
    # after layer 1 and after layer 2 the coil build changes: what A learned (turns, the
    # largest correction) is logged and gone
    assert [e["unit"] for e in resets] == ["A", "A"]
    assert all(e["reason"].startswith("coil build") and e["turns"] >= 5 and 0 < e["max_correction_g"] for e in resets)
    learner = twin.units["A"].model.learner
    assert not learner.learned and not np.any(learner.u) and learner.turns == 0
    assert twin.units["B"].model.learner is None   # B runs the thesis's PID
    assert not [e for e in short_winds["fogwind_ff"][2] if e["kind"] == "learning_reset"]


def test_a_wind_with_learning_keeps_the_tension_in_its_band_with_no_break(short_winds):
    twin, sig, events = short_winds["fogwind_learning"]
    assert not [e for e in events if e["kind"] in ("fault_onset", "fault", "refusal")]
    assert not twin.units["A"].model.broken
    winding = sig["shaft_dps"] > 1.0
    p = twin.p.tension
    assert p.min_tension_g < sig["tension_A_g"][winding].min() and sig["tension_A_g"][winding].max() < p.max_tension_g


def _winds(speeds_dps):
    """Unit A started ACTIVE (the standard start), then 3 turns at each speed (no slow zone,
    no layer change between them)."""
    lines = ["spool radius=47.5 mm flange=3 mm width=1.37 mm", "accel 114 deg/s2", "set_tension A 6 g",
             "call start active=A"]
    for v in speeds_dps:
        lines += [f"speed {v} dps", f"slow_speed {v} dps", "wind turns=3 direction=+1"]
    return "\n".join(lines) + "\n"


def test_a_speed_change_clears_the_bins_learned_at_the_old_speed():
    """3 turns at 90 dps, then 3 more at 90 (rest to rest: only the ramps' bins are relearned)
    or at 45 dps (every bin is cleared and learned afresh at 45)."""
    bins = load_unit_model().controllers["fogwind_learning"].learning.bins_per_rev
    same, _, _ = _run(_winds([90, 90]), "fogwind_learning")
    slower, _, _ = _run(_winds([90, 45]), "fogwind_learning")
    lr_same, lr_slow = same.units["A"].model.learner, slower.units["A"].model.learner
    assert lr_same.learned and lr_slow.learned
    assert lr_same.cleared_bins < bins / 2          # the two ramps and the stop
    assert lr_slow.cleared_bins >= bins             # every bin saw the new speed
    learned_at = units.rads_to_dps(lr_slow.speed)   # the last wind's speed (its stop ramp's for a few bins)
    assert np.all(np.isfinite(learned_at)) and np.all(learned_at < 46.0)   # nothing from 90 dps is left
    assert np.median(learned_at) == pytest.approx(45.0, rel=0.02)


def test_the_learned_correction_stays_within_its_limit():
    """A limit of 0.03 g, below what the slow zone's error asks for: the memory is clipped at it."""
    model = load_unit_model()
    sets = dict(model.controllers)
    sets["fogwind_learning"] = sets["fogwind_learning"].model_copy(
        update={"learning": sets["fogwind_learning"].learning.model_copy(update={"limit_g": 0.03})})
    tight = model.model_copy(update={"controllers": sets})
    twin, _, _ = _run(_winds([90]).replace("slow_speed 90 dps", "slow_speed 60 dps\njog_zone 25 deg"),
                      "fogwind_learning", unit_model=tight)
    u_g = units.n_to_gf(np.abs(twin.units["A"].model.learner.u))
    assert u_g.max() == pytest.approx(0.03, rel=1e-9)   # it reached the limit, and no further
    assert np.all(u_g <= 0.03 * (1 + 1e-12))


def test_a_snapshot_brings_the_learning_back_exactly():
    """Learn over 3 turns, snapshot (through JSON, as a checkpoint stores it), advance 2 s,
    rewind, advance again: the same tension and the same memory, to the bit."""
    from fogwind.machine.tension_link import KernelTension
    from fogwind.machine.unit_settings import UnitSettings

    um = load_unit_model().with_controller("fogwind_learning")
    t_set = units.gf_to_n(6.0)
    model = KernelTension(um, t_set, seed=3)
    settings = UnitSettings(loop1=True, loop2=True, brake=False, supply_bias_Nm=-t_set * um.plant.r_s,
                            tension_set_N=t_set)
    dt, r = model.dt, 0.0476
    w = np.full(int(12.0 / dt), units.dps_to_rads(90.0))   # steady 90 dps
    theta = np.cumsum(w) * dt

    def block(k0, k1):
        # a once-per-rev load-cell error of 0.3 g: something to learn
        dist = units.gf_to_n(0.3) * np.sin(theta[k0:k1])
        return model.advance(settings, r * w[k0:k1], 2, disturbance=dist, theta=theta[k0:k1], omega=w[k0:k1])

    for k in range(0, 10000, 1000):
        block(k, k + 1000)
    assert model.learner.turns >= 2 and model.learner.learned
    snap = json.loads(json.dumps(model.snapshot()))
    first = block(10000, 12000)
    u_first = model.learner.u.copy()
    model.restore(snap, keep_clock=False)
    again = block(10000, 12000)
    np.testing.assert_array_equal(first.trace_N, again.trace_N)
    np.testing.assert_array_equal(u_first, model.learner.u)


@given(errors_g=st.lists(st.floats(-20.0, 20.0), min_size=50, max_size=600),
       speed_dps=st.floats(0.0, 200.0), limit_g=st.floats(0.01, 3.0), gain=st.floats(0.05, 1.0))
@settings(max_examples=60, deadline=None)
def test_property_the_memory_never_leaves_its_limit_and_nothing_applies_below_min_speed(errors_g, speed_dps,
                                                                                       limit_g, gain):
    """Whatever the errors the learner is fed (up to 10 x its limit), every correction it holds
    or applies is within +-limit_g, and below min_speed_dps it applies none."""
    from fogwind.tension.learning import RepetitiveLearner

    cfg = LearningConfig(enabled=True, bins_per_rev=12, learning_gain=gain, limit_g=limit_g, forgetting=1.0)
    lr = RepetitiveLearner(cfg)
    w = units.dps_to_rads(speed_dps)
    theta = 0.0
    for e in errors_g:
        c = lr.correction(theta, w)
        assert abs(units.n_to_gf(c)) <= limit_g * (1 + 1e-12)
        if speed_dps < cfg.min_speed_dps:
            assert c == 0.0
        lr.observe(theta, w, units.gf_to_n(e))
        theta += 2 * math.pi / 36
    assert np.all(np.abs(units.n_to_gf(lr.u)) <= limit_g * (1 + 1e-12))
    if speed_dps < cfg.min_speed_dps:
        assert not lr.learned

"""Every fault kind reaches the safe state within its bound, is logged, and the machine
can resume from its last checkpoint."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind.machine.faults import FAULT_KINDS, parse_fault
from fogwind.machine.refusals import FaultStop, Refusal

CASES = {
    "fiber_break": ("A", "fiber_break"),
    "load_cell_stuck": ("A", "load_cell_stuck"),
    "load_cell_nan": ("A", "load_cell_nan"),
    "load_cell_saturation": ("A", "load_cell_saturation"),
    "dancer_end_stop": ("A", None),        # jammed spool: the dancer is pulled up; tension may trip first
    "detection_lost": ("B", "detection_lost"),
    "axis_drive_fault": ("x", "axis_drive_fault"),
    "emergency_stop": (None, "emergency_stop"),
}


def test_cases_cover_every_kind():
    assert set(CASES) == set(FAULT_KINDS)


@pytest.mark.parametrize("kind", list(CASES))
def test_fault_during_winding_reaches_the_safe_state(ready, params, kind):
    tw = ready
    target, expect = CASES[kind]
    cp = tw.checkpoint("layer 0")
    json.dumps(cp)                                   # a checkpoint is plain data
    t_fault = tw.time_s + 3.0
    tw.inject_fault(kind, at_s=t_fault, target=target)
    with pytest.raises(FaultStop) as exc:
        tw.wind(20, 90, pitch_mm=0.15)
    rep = exc.value.report
    if expect is not None:
        assert rep["kind"] == expect
    else:
        assert rep["kind"] in ("dancer_end_stop", "over_tension")
    assert rep["onset_s"] >= t_fault - 1e-9
    assert rep["within_bound"] and 0 <= rep["time_to_safe_s"] <= rep["bound_s"]
    # the safe state: shaft at rest, every unit OFF with its bias and its brake on
    assert tw.shaft.speed == 0.0
    for u in tw.units.values():
        assert u.state.value == "OFF" and u.settings.brake and u.settings.dancer_bias_N > 0
    kinds = tw.sink.kinds()
    assert kinds[-2:] == ["fault", "safe_state"] and "fault_onset" in kinds
    assert tw.sink.events[-2]["fault"] == rep["kind"]
    # faulted: nothing moves until the fault is cleared
    with pytest.raises(Refusal, match="not cleared"):
        tw.move({"y": 150})
    # the fiber never went over the maximum before the safe state (a break is slack by definition)
    hi = max(r["max_g"] for r in tw.tension_record) if tw.tension_record else 0.0
    assert hi < params.tension.max_tension_g
    # resume: clear, restore the checkpoint, home what lost homing, wind again
    tw.clear_faults()
    tw.restore(cp)
    assert tw.status()["units"]["A"]["state"] == "ACTIVE" and tw.units["B"].clamp == 2
    tw.wind(1, 90)
    assert tw.fault is None


def test_drive_fault_loses_homing_and_estop_disables_every_drive(ready):
    ready.inject_fault("axis_drive_fault", target="y")
    with pytest.raises(FaultStop):
        ready.dwell(0.5)
    assert not ready.axes["y"].homed and ready.axes["y"].faulted
    ready.clear_faults()
    with pytest.raises(Refusal, match="axis y not homed"):
        ready.move({"y": 150})
    ready.inject_fault("emergency_stop")
    with pytest.raises(FaultStop) as exc:
        ready.dwell(0.5)
    assert exc.value.report["time_to_safe_s"] <= exc.value.report["bound_s"]
    assert not any(ax.enabled for ax in ready.axes.axes.values())


def test_fault_during_a_move_stops_the_axes_on_the_path(ready):
    tw = ready
    tw.inject_fault("axis_drive_fault", at_s=tw.time_s + 0.3, target="z")
    with pytest.raises(FaultStop):
        tw.move({"y": 150, "z": 50})
    y = tw.axes["y"].encoder_reading
    assert 0.1178 < y < 0.150                       # stopped part way, on the straight line
    z = tw.axes["z"].encoder_reading
    assert (y - 0.1178) / (0.150 - 0.1178) == pytest.approx(z / 0.050, rel=1e-6)


def test_parse_fault_spec():
    assert parse_fault("fiber_break@12.5") == ("fiber_break", 12.5, None)
    assert parse_fault("axis_drive_fault:y@3") == ("axis_drive_fault", 3.0, "y")
    with pytest.raises(Refusal, match="unknown kind"):
        parse_fault("meteor@1")
    with pytest.raises(Refusal, match="not a number"):
        parse_fault("fiber_break@soon")


def _riding_twin(params):
    """Unit B pays out in ACTIVE, unit A rides clamp 1 in RIDE_ACTIVE (its load cell reads
    the rotating guide wheel, eq.-5 compensated)."""
    from conftest import make_ready
    from fogwind.machine import sequences

    tw = make_ready(params)
    sequences.swap(tw, "A", 1, "B", 2)
    assert tw.status()["units"]["A"]["state"] == "RIDE_ACTIVE" and tw.units["A"].clamp == 1
    tw.wind(3, 90, pitch_mm=0.15)
    return tw


def _break_report(tw, target: str, delay_s: float) -> tuple[dict, float]:
    t_fault = tw.time_s + delay_s
    tw.inject_fault("fiber_break", at_s=t_fault, target=target)
    with pytest.raises(FaultStop) as exc:
        tw.wind(20, 90, pitch_mm=0.15)
    return exc.value.report, t_fault


# the ride load cell's eq.-5 residual is a 2-theta ripple: one period is 2 s at 90 dps;
# these delays put the break at four phases of it
RIPPLE_PHASES_S = (0.3, 0.8, 1.3, 1.8)


@pytest.mark.parametrize("delay_s", RIPPLE_PHASES_S)
@pytest.mark.parametrize("target", ["A", "B"])
def test_fiber_break_is_caught_as_promptly_on_the_riding_unit_as_on_the_paying_one(params, target, delay_s):
    """A break on the riding unit A (or the paying unit B) is detected as a fiber break
    within the slack debounce plus two signal samples of the break, whatever the phase of
    the ride ripple; before the collapse test it took the end-stop monitor ~0.12 s."""
    tw = _riding_twin(params)
    rep, t_fault = _break_report(tw, target, delay_s)
    fp = params.faults
    sample_s = params.tension.control_period_s * tw.decim
    assert rep["kind"] == "fiber_break" and rep["target"] == target
    assert rep["onset_s"] == pytest.approx(t_fault, abs=sample_s)
    latency = rep["detected_s"] - t_fault
    assert 0.0 <= latency <= fp.detect_fiber_break_s + 2 * sample_s, latency
    assert rep["within_bound"]


def test_without_the_collapse_test_the_riding_break_is_caught_late(params, monkeypatch):
    """The comparison has teeth: with the collapse test off (drop threshold out of reach; and
    the speed check that relies on it, which would otherwise refuse the wind) the ripple keeps
    the riding unit's reading above the slack level after the break at some phase, and the
    break is caught much later (by the end-stop monitor or a late slack) than the debounce
    plus two samples the collapse test takes."""
    from fogwind.machine import twin_checks

    slow = params.model_copy(update={"faults": params.faults.model_copy(update={"fiber_break_drop_g": 1e9})})
    with pytest.raises(Refusal, match="riding unit A holds .* collapse test needs"):
        _riding_twin(slow)
    monkeypatch.setattr(twin_checks, "ride_break_detection", lambda st, speed_dps: None)
    latencies = []
    for delay_s in RIPPLE_PHASES_S:
        rep, t_fault = _break_report(_riding_twin(slow), "A", delay_s)
        latencies.append(rep["detected_s"] - t_fault)
    prompt = params.faults.detect_fiber_break_s + 2 * params.tension.control_period_s * 2
    assert max(latencies) > 4 * prompt, latencies


def test_riding_unit_collapse_test_does_not_trip_without_a_break(params):
    """No false fiber break from the riding unit's ripple: spin-up to 140 dps (just under the pulley-drag limit of
    141.6 dps on the 12.8 mm hub), a dwell there (the ripple grows with speed), the stop, and winding at 90 dps, all
    without a fault."""
    tw = _riding_twin(params)
    tw.spin(140.0)
    tw.dwell(3.0)
    tw.stop_shaft()
    tw.wind(10, 90, pitch_mm=0.15)
    assert tw.fault is None
    assert tw.status()["units"]["A"]["state"] == "RIDE_ACTIVE"


def test_collapse_mask_marks_a_drop_for_lag_samples_and_is_block_invariant():
    """A step down by more than the threshold marks exactly ``lag`` samples; a ramp and
    noise below the threshold mark none; splitting the signal into blocks (history carried)
    gives the same mask."""
    from fogwind.machine.faults import collapse_mask

    rng = np.random.default_rng(3)
    n, lag = 400, 10
    ripple = 2.0 * np.sin(np.linspace(0.0, 6.0, n)) + rng.normal(0.0, 0.1, n)
    sig = 6.0 + ripple
    sig[250:] -= 6.0                                  # the break at sample 250
    mask, _ = collapse_mask(sig, np.zeros(0), lag, 2.0)
    assert np.flatnonzero(mask).tolist() == list(range(250, 250 + lag))
    assert not collapse_mask(6.0 + ripple, np.zeros(0), lag, 2.0)[0].any()
    parts, hist = [], np.zeros(0)
    for chunk in np.array_split(sig, [7, 120, 251, 255, 399]):
        m, hist = collapse_mask(chunk, hist, lag, 2.0)
        parts.append(m)
    np.testing.assert_array_equal(np.concatenate(parts), mask)
    nan_sig = sig.copy()
    nan_sig[255] = np.nan
    assert not collapse_mask(nan_sig, np.zeros(0), lag, 2.0)[0][255]


@settings(max_examples=60, deadline=None)
@given(tension_g=st.floats(4.0, 20.0), ripple_g=st.floats(0.0, 3.5), speed_dps=st.floats(0.0, 300.0),
       phase=st.floats(0.0, 6.3), at=st.integers(0, 1999), cut=st.integers(1, 1999))
def test_collapse_mask_property(tension_g, ripple_g, speed_dps, phase, at, cut):
    """Any tension of 4-20 g riding on a 2-theta ripple up to 3.5 g at up to 300 dps, plus
    the load-cell noise (0.07 g): without a break nothing is marked; a break at sample
    ``at`` marks exactly the ``lag`` samples from it on, however the signal is cut in blocks.
    Margin: the ripple changes by at most 0.73 g in 20 ms, the noise difference is 0.1 g std."""
    from fogwind.machine.faults import collapse_mask

    n, lag, dt = 2000, 10, 0.002                       # 500 Hz, 20 ms
    t = np.arange(n) * dt
    rng = np.random.default_rng(at)
    ripple = ripple_g * np.sin(2.0 * np.radians(speed_dps) * t + phase) + rng.normal(0.0, 0.07, n)
    whole = tension_g + ripple
    assert not collapse_mask(whole, np.zeros(0), lag, 2.0)[0].any()
    broken = whole.copy()
    broken[at:] -= tension_g
    m1, hist = collapse_mask(broken[:cut], np.zeros(0), lag, 2.0)
    m2, _ = collapse_mask(broken[cut:], hist, lag, 2.0)
    marked = np.flatnonzero(np.concatenate([m1, m2]))
    # (the first ``lag`` samples of a run have nothing to compare with)
    assert marked.tolist() == list(range(max(at, lag), min(at + lag, n)))


def _first_run_loop(mask, length, carried=0):
    """The debounce's definition, one sample at a time (the reference for the vectorized one)."""
    if not any(mask):
        return -1, 0
    run = carried
    for i, m in enumerate(mask):
        run = run + 1 if m else 0
        if run >= max(length, 1):
            return i, run
    return -1, run


@settings(max_examples=300, deadline=None)
@given(mask=st.lists(st.booleans(), max_size=60), length=st.integers(0, 12), carried=st.integers(0, 15))
def test_first_run_is_the_sample_by_sample_debounce(mask, length, carried):
    from fogwind.machine.faults import first_run

    assert first_run(np.array(mask, dtype=bool), length, carried) == _first_run_loop(mask, length, carried)

"""The twin as a whole: the Backend protocol on it, a full swap cycle, events, signals, checkpoints."""

from __future__ import annotations

import json

import numpy as np
import pytest

from fogwind.machine.backend import Backend
from fogwind.machine.events import ListSink
from fogwind.machine.twin import Twin
from fogwind.program.machine_link import MachineLink


def test_the_twin_implements_the_backend_protocol_through_its_link(params):
    import inspect

    link = MachineLink(Twin(params), power_on=False)
    assert isinstance(link, Backend)
    for name, member in inspect.getmembers(Backend, inspect.isfunction):
        if not name.startswith("_"):
            assert name in vars(MachineLink), f"{name}: MachineLink must define it (not inherit the stub)"
            impl = getattr(link, name)
            assert callable(impl), name
            assert list(inspect.signature(impl).parameters) == list(inspect.signature(member).parameters)[1:], name


def test_quadrupole_swap_cycle(ready, params, do_swap):
    """Layer A, swap, layers B, swap, layer A: tension in band throughout, every event logged."""
    tw = ready
    sig = []
    tw.signal_sink = sig.append
    tw.wind(3.0, 90, pitch_mm=0.2)
    do_swap(tw, "A", 1, "B", 2)
    assert tw.active_unit() == "B" and tw.riding_units() == ["A"]
    assert tw.units["A"].state.value == "RIDE_ACTIVE"
    tw.wind(2.0, 90, pitch_mm=-0.2)
    do_swap(tw, "B", 2, "A", 1)
    assert tw.active_unit() == "A" and tw.riding_units() == ["B"]
    tw.wind(1.0, 90)
    lo, hi = params.tension.min_tension_g, params.tension.max_tension_g
    assert all(lo < r["min_g"] <= r["max_g"] < hi for r in tw.tension_record)
    kinds = tw.sink.kinds()
    for k in ("dio_flash", "home", "move", "tension_state", "clamp", "decouple", "couple", "unclamp", "wind"):
        assert k in kinds, k
    assert "refusal" not in kinds and "fault" not in kinds
    times = [e["time_s"] for e in tw.sink.events]
    assert times == sorted(times)
    # 500 Hz signals, both units, contiguous in time
    t = np.concatenate([s["t_s"] for s in sig])
    assert np.allclose(np.diff(t), 0.002, atol=1e-9)
    for key in ("tension_A_g", "tension_B_g", "load_cell_A_g", "load_cell_B_g", "dancer_A_mm", "dancer_B_mm",
                "theta_rad", "shaft_dps"):
        assert sum(s[key].shape[0] for s in sig) == t.shape[0]
    wound = np.concatenate([s["shaft_dps"] for s in sig])
    assert np.sum(wound) * 0.002 / 360.0 == pytest.approx(6.0, abs=0.01)


def test_checkpoint_round_trip_is_json_and_exact(ready):
    cp = ready.checkpoint("after layer 0")
    text = json.dumps(cp)
    ready.wind(2, 90)
    ready.restore(json.loads(text))
    cp2 = ready.checkpoint("again")
    cp2["label"], cp2["time_s"] = cp["label"], cp["time_s"]
    from fogwind.tension.kernel import K_STEP

    expected = json.loads(text)
    for n in ("A", "B"):     # the kernel's step counter keeps running: time goes on
        assert cp2["units"][n]["model"]["state"][K_STEP] > expected["units"][n]["model"]["state"][K_STEP]
        cp2["units"][n]["model"]["state"][K_STEP] = expected["units"][n]["model"]["state"][K_STEP]
    assert cp2 == expected


def test_events_go_to_any_sink(params):
    class Counter:
        def __init__(self):
            self.n = 0

        def emit(self, event):
            assert {"time_s", "kind"} <= set(event)
            json.dumps(event)
            self.n += 1

    c = Counter()
    tw = Twin(params, sink=c)
    tw.power_on(previous_cleanup=True)
    tw.home()
    assert c.n >= 2
    assert isinstance(Twin(params).sink, ListSink)


def test_equilibrium_model_runs_the_same_swap(params, do_swap):
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from conftest import make_ready

    tw = make_ready(params, model="equilibrium")
    tw.wind(2.0, 90)
    do_swap(tw, "A", 1, "B", 2)
    tw.wind(1.0, 90)
    assert tw.units["B"].model.snapshot()["model"] == "equilibrium"
    assert tw.status()["units"]["B"]["tension_g"] == pytest.approx(params.tension.set_tension_g, abs=0.1)


def test_backlash_option_shows_as_placement_error(params):
    p = params.model_copy(deep=True)
    p.axes["x"] = p.axes["x"].model_copy(update={"encoder": "rotary"})
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from conftest import make_ready

    tw = make_ready(p)
    tw.wind(2, 90, pitch_mm=0.2)
    tw.wind(2, 90, pitch_mm=-0.2)       # reversal at the flange
    err = tw.sink.of_kind("wind")[-1]["x_placement_error_um"]
    assert abs(err) == pytest.approx(0.5 * p.axes["x"].backlash_um)


def test_disabling_a_drive_loses_its_homing(ready):
    ready.set_drive("y", False)
    ready.set_drive("y", True)
    with pytest.raises(Exception, match="axis y not homed"):
        ready.move({"y": 150})
    ready.home(["y"])
    ready.move({"y": 150})
    assert ready.sink.of_kind("drive")[0]["homed"] is False


def test_ride_calibration_on_the_twin_feeds_ride_active(ready, params, do_swap, spin_signals):
    """Calibrated in RIDE_PREP on the unit's own physics (the kernel, with its dancer
    friction), RIDE_ACTIVE enters by the same approach and holds each asked tension
    to the thesis's +-0.4 g, stationary and riding on the spinning shaft."""
    do_swap(ready, "A", 1, "B", 2)           # B pays out, A rides on clamp 1
    ready.set_tension_state("A", "RIDE")
    ready.set_tension_state("A", "RIDE_PREP")
    t0 = ready.time_s
    out = ready.calibrate_ride("A")
    assert out["channel"] == "A" and out["plant"] == "kernel" and out["fit"]["gain_g_per_cmd"] > 0
    assert ready.time_s - t0 == pytest.approx(out["duration_s"], abs=0.01)   # the machine time it took
    assert ready.units["A"].ride_fit is not None
    for ride_g in (4.0, 14.0, 20.0, 9.0):
        ready.set_ride_tension("A", ride_g)      # before RIDE_PREP, which lowers the dancer at it
        ready.set_tension_state("A", "RIDE")
        ready.set_tension_state("A", "RIDE_PREP")
        ready.set_tension_state("A", "RIDE_ACTIVE")
        assert abs(ready.status()["units"]["A"]["tension_g"] - ride_g) <= 0.4
    sig = spin_signals(ready, 60, 3.0)
    assert np.abs(sig["tension_A_g"] - 9.0).max() <= 0.4


def test_uncalibrated_ride_active_carries_the_friction_offset(ready, params, park):
    """Without a calibration the nominal command leaves the dancer's friction offset
    (about +F_c / 2 on the kernel: 0.82 g with the calibrated 0.0161 N) in the held tension."""
    from fogwind import units
    from fogwind.tension.unit_model import load_unit_model

    park(ready, "A", 1)
    assert ready.units["A"].ride_fit is None
    half_band_g = units.n_to_gf(load_unit_model().plant.coulomb_friction_N) / 2
    assert ready.status()["units"]["A"]["tension_g"] - params.tension.ride_tension_g > 0.75 * half_band_g

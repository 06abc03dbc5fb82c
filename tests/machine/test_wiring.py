"""Slip rings, relay board, detection jumper, start-up flash and clean-up (thesis 3.2, 3.3)."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind import units
from fogwind.machine.refusals import Refusal
from fogwind.machine.twin import Twin
from fogwind.machine.wiring import MODULES, UNUSED, RelayBoard


def test_relay_board_routes_each_unit_to_its_own_channel():
    b = RelayBoard(powered=True)
    assert (b.channel_of("ring1", None), b.channel_of("ring2", None)) == ("A", "B")
    assert b.channel_of("head", "ring2") == "A" and b.channel_of("head", "ring1") == "B"
    b.set_ride_swap(True)
    assert all(b.coils[m] for m in MODULES) and b.consistent()   # one activation, both modules
    assert (b.channel_of("ring1", None), b.channel_of("ring2", None)) == ("B", "A")
    assert b.channel_of("head", "ring2") == "B"
    assert 2 * 8 == 16  # two modules x four SPDT relays x two channels each


def test_relays_need_board_power():
    with pytest.raises(RuntimeError, match="no power"):
        RelayBoard(powered=False).set_ride_swap(True)


def test_unit_on_the_wrong_channel_runs_with_the_other_compensation_and_gains(params):
    """Both relay modules switch together, so a wrong routing puts BOTH units on the
    other's channel: A's loops run with B's gains (here B has tuned its own over the unit
    model's), and B's reading gets A's thermal compensation, so the OFF tension of 3 g
    reads as almost nothing and the slack monitor stops the machine although the fiber
    is taut."""
    from fogwind.machine.refusals import FaultStop
    from tests.machine.conftest import make_ready

    own = params.units["B"].model_copy(update={"loop2_kp": 0.9 * 0.32, "loop1_ki": 1.2 * 0.3})
    params = params.model_copy(update={"units": {**params.units, "B": own}})
    ready = make_ready(params)
    ready.set_ride_relays(True)
    assert ready.channel_of("A") == "B" and ready.channel_of("B") == "A"
    samples = []
    ready.signal_sink = lambda s: samples.append(s)
    with pytest.raises(FaultStop) as exc:
        ready.dwell(1.0)
    a = ready.units["A"]
    assert a.model.cfg.loop2.kp == params.units["B"].loop2_kp
    assert a.model.cfg.loop1.ki == params.units["B"].loop1_ki
    rep = exc.value.report
    assert rep["kind"] == "fiber_break" and rep["target"] == "B"
    w = params.wiring
    err = (params.units["B"].load_cell_offset_at(w.ambient_temp_c, w.reference_temp_c)
           - params.units["A"].load_cell_offset_at(w.ambient_temp_c, w.reference_temp_c))
    true_b = np.concatenate([s["tension_B_g"] for s in samples])
    read_b = np.concatenate([s["load_cell_B_g"] for s in samples])
    assert true_b.min() > params.tension.min_tension_g          # the fiber was never slack
    assert np.mean(read_b - true_b) == pytest.approx(err, abs=0.05)


def test_winding_on_the_wrong_channel_is_refused(ready, snapshot_of):
    ready.set_ride_relays(True)
    before = snapshot_of(ready)
    with pytest.raises(Refusal, match=r"^wind 1 turns at 90 dps: unit A is on channel B: wrong load-cell compensation and gains$"):
        ready.wind(1, 90)
    assert snapshot_of(ready) == before


def test_ride_prep_on_the_wrong_channel_is_refused(ready, snapshot_of, park):
    tw = ready
    park(tw, "A", 1, ride_active=False)
    tw.set_ride_relays(True)             # ring 1 -> channel B
    before = snapshot_of(tw)
    with pytest.raises(Refusal, match="unit A is on channel B: wrong load-cell compensation and gains"):
        tw.set_tension_state("A", "RIDE_PREP")
    assert snapshot_of(tw) == before
    tw.set_ride_relays(False)
    tw.set_tension_state("A", "RIDE_PREP")
    assert tw.units["A"].state.value == "RIDE_PREP"


def test_relays_refused_under_active_ride_control(ready, park):
    tw = ready
    park(tw, "A", 1, ride_active=False)
    tw.set_tension_state("A", "RIDE_PREP")
    with pytest.raises(Refusal, match="ride relays on: unit A is in RIDE_PREP"):
        tw.set_ride_relays(True)


def test_detection_jumper_shorts_the_input_when_clamped(ready):
    assert ready.detected(2) and not ready.detected(1)
    assert ready.wiring.detection_input(2, "B") is False     # active low: shorted to ground
    ready.wiring.jumper_ok["B"] = False
    assert not ready.detected(2)


def test_start_up_flash_releases_z_after_an_unclean_stop(params):
    tw = Twin(params)
    tw.power_on(previous_cleanup=True)
    tw.home()
    z0 = tw.axes["z"].position
    info = tw.power_on(previous_cleanup=False)   # the program restarts after a crash
    assert info["z_slipped"] and info["board_live"]
    assert not tw.axes["z"].homed
    assert tw.axes["z"].position == pytest.approx(z0 - units.mm_to_m(params.wiring.z_slip_mm))
    assert all(tw.axes[n].homed for n in "xyab")
    with pytest.raises(Refusal, match="axis z not homed"):
        tw.move({"z": 10})
    assert tw.sink.of_kind("dio_flash")[-1]["z_slipped"] is True


def test_clean_up_discharges_the_board_so_the_next_flash_is_harmless(params):
    tw = Twin(params)
    tw.power_on(previous_cleanup=True)
    tw.home()
    info = tw.cleanup()
    assert info["relays_pulsed"] == list(UNUSED) and len(UNUSED) == 2
    assert not tw.wiring.board.powered and not tw.wiring.board.charged
    assert info["discharge_s"] >= 1.0
    again = tw.power_on()           # the board state says: cleaned up
    assert not again["z_slipped"] and tw.axes["z"].homed
    with pytest.raises(Refusal, match="not initialised"):
        Twin(params).move({"x": 1})

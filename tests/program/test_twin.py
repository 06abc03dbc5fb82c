"""Programs on the machine twin: a small symmetric coil end to end, refusals, faults.

These run the standard sublists (start, swap, finish) against the twin's own
interlocks and tension-state rules, so a sublist the machine would refuse fails here.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

twin_module = pytest.importorskip("fogwind.machine.twin")

from fogwind.program.checker import SHIPPED, check_text  # noqa: E402
from fogwind.program.compile import compile_plan  # noqa: E402
from fogwind.program.interpreter import Interpreter  # noqa: E402
from fogwind.program.machine_link import MachineLink  # noqa: E402
from fogwind.tension.unit_model import load_unit_model  # noqa: E402

PITCH_M = 165e-6


def small_quadrupole(turns=12):
    """ABBA: 4 layers of a few turns (plan schema of fogwind.coil)."""
    layers, s = [], {"A": 0.0, "B": 0.0}
    dirs = {"A": "+x", "B": "+x"}
    for i, half in enumerate("ABBA", start=1):
        sign = -1 if half == "A" else 1
        r = 0.0476 + (i - 1) * 143e-6
        length = turns * 2 * 3.14159 * r
        span = (turns - 1) * PITCH_M
        layers.append(SimpleNamespace(index=i, half=half, configuration="a" if half == "A" else "d",
                                      direction=dirs[half], turns=turns, radius_m=r,
                                      s_start_m=s[half], s_end_m=s[half] + sign * length,
                                      x_start_m=0.0 if dirs[half] == "+x" else span,
                                      x_end_m=span if dirs[half] == "+x" else 0.0))
        s[half] += sign * length
        dirs[half] = "-x" if dirs[half] == "+x" else "+x"
    return SimpleNamespace(fiber_length_m=2.0, layers=layers)


def _run(text, machine=SHIPPED, unit_model=None, **kw):
    """Check ``text`` (against ``machine``; None: the coil's layers lie off the machine's own
    spool, which only the twin's interlocks, not its geometry, are tested with) and run it
    on a twin with ``unit_model`` (default the shipped one)."""
    checked = check_text(text, "t.wind", machine=machine)
    assert checked.ok, [str(d) for d in checked.diagnostics]
    twin = twin_module.Twin(unit_model=unit_model)
    link = MachineLink(twin)
    events: list[dict] = []
    result = Interpreter(checked, link, events=events.append, **kw).run()
    return result, twin, link, events


def test_small_quadrupole_winds_end_to_end_with_tension_kept():
    result, twin, link, _ = _run(compile_plan(small_quadrupole()), machine=None)
    assert result.outcome == "completed", [str(d) for d in result.diagnostics]
    assert result.completed == result.total
    kinds = [e["kind"] for e in twin.sink.events]
    assert kinds.count("wind") == 4  # ABBA: two swaps, each parks one unit and fetches the other
    assert kinds.count("clamp") == kinds.count("unclamp") == 2
    status = twin.status()
    assert {u["state"] for u in status["units"].values()} == {"OFF"}
    assert status["shaft"]["speed_dps"] == 0.0
    # the fiber never went slack nor over the configured maximum, in any action of the run
    p = twin.p.tension
    winding = [r for r in twin.tension_record if r["action"].startswith("wind")]
    assert winding and all(r["min_g"] > p.min_tension_g and r["max_g"] < p.max_tension_g for r in winding)
    # 4 layers of 12 turns at 90 dps, plus swaps: machine time well above the winding time alone
    assert link.now() > 4 * 12 * 4.0


def test_twin_refusal_names_the_line_and_nothing_moves():
    program = ("home\n"
               "layer index=1 unit=A configuration=a direction=+1 turns=5 radius=47.6 mm s_start=0 m "
               "s_end=-1.5 m pitch=0.165 mm\n")
    checked = check_text(program, "r.wind", machine=None)
    twin = twin_module.Twin()
    link = MachineLink(twin)
    Interpreter(check_text("home\n", "h.wind"), link).run()
    before = twin.status()
    result = Interpreter(checked, link).run()
    after = twin.status()
    assert result.outcome == "refused"
    (diag,) = result.diagnostics
    assert str(diag).startswith("r.wind:2:1: layer: refused: wind 5 turns at 90 dps: active unit A is in OFF")
    assert after["axes"] == before["axes"] and after["shaft"]["theta_deg"] == before["shaft"]["theta_deg"]


def test_refusal_inside_the_standard_swap_is_reported_at_the_call():
    # swapping before the run started: B is riding in OFF, so the swap's RIDE for A comes first and
    # is refused (A is OFF: OFF -> RIDE is not a transition)
    result, *_ = _run("home\ncall swap from=A to=B\n")
    assert result.outcome == "refused"
    assert str(result.diagnostics[0]).startswith("t.wind:2:1: tension: refused: tension A RIDE: transition OFF -> RIDE")
    assert "(at fogwind:lib/swap.wind:" in str(result.diagnostics[0])


def test_fault_from_a_program_line_reaches_the_safe_state():
    text = compile_plan(small_quadrupole(turns=6))
    lines = text.splitlines()
    at = lines.index('checkpoint "layer 1"') + 1
    lines.insert(at, "fault fiber_break")
    result, twin, link, events = _run("\n".join(lines) + "\n", machine=None)
    assert result.outcome == "fault" and result.last_checkpoint is not None
    (diag,) = result.diagnostics
    assert "fault: fault fiber_break" in diag.message
    report = link.last_fault
    assert report["time_to_safe_s"] <= report["bound_s"]
    assert {u["state"] for u in twin.status()["units"].values()} == {"OFF"}
    assert link.snapshot["label"] == "layer 1"


def test_a_restored_twin_keeps_the_500_hz_sample_grid():
    """Restored in a fresh twin (a resumed run), the signals go on on the same 2 ms grid,
    even from a checkpoint taken an odd number of 1 ms control periods in."""
    import numpy as np

    first, second = [], []
    twin = twin_module.Twin(tension_model="equilibrium", signal_sink=lambda s: first.append(s["t_s"]))
    twin.power_on()
    twin.dwell(0.011)
    link = MachineLink(twin, power_on=False)
    link.checkpoint("odd")
    snap = link.snapshot
    assert snap["step"] % 2 == 1
    twin.dwell(0.01)
    fresh = twin_module.Twin(tension_model="equilibrium", signal_sink=lambda s: second.append(s["t_s"]))
    fresh.restore(snap)
    fresh.dwell(0.01)
    np.testing.assert_allclose(np.concatenate(second), np.concatenate(first)[-len(np.concatenate(second)):])


def _fiber_speeds(twin):
    """Spy on the fiber speed [m/s] the twin hands the paying unit's tension model while the
    shaft turns: (coil build [m], shaft rates, fiber speeds)."""
    seen = []
    real = twin.stepper.fiber_speed

    def spy(name, omega):
        out = real(name, omega)
        if name == twin.active_unit() and omega.size and omega.max() > 0:
            seen.append((twin.shaft.coil_build, np.array(omega), np.array(out)))
        return out

    twin.stepper.fiber_speed = spy
    return seen


def test_the_programs_spool_reaches_the_twin_and_sets_the_fiber_speed():
    """``spool`` mounts the coil's mandrel: fiber speed = omega (hub + build) at the coil's
    radius on every layer (build = layer radius - first layer radius)."""
    from fogwind.program.compile import Spool, WindingParameters

    plan = small_quadrupole(turns=2)
    text = compile_plan(plan, WindingParameters(speed_dps=35, accel_dps2=150), spool=Spool(0.0475, 0.003))
    assert "spool radius=47.5 mm flange=3 mm" in text.splitlines()
    checked = check_text(text, "t.wind")
    # without the theta axis's unbalance wobble the shaft turns exactly at its speed profile
    twin = twin_module.Twin(tension_model="equilibrium", unit_model=load_unit_model().without_disturbances())
    seen = _fiber_speeds(twin)
    result = Interpreter(checked, MachineLink(twin)).run()
    assert result.outcome == "completed", [str(d) for d in result.diagnostics]
    assert twin.shaft.hub_radius == pytest.approx(0.0475)
    assert [e["hub_radius_mm"] for e in twin.sink.events if e["kind"] == "spool"] == [pytest.approx(47.5)]
    builds = sorted({round(b, 9) for b, _, _ in seen})
    assert builds == pytest.approx([l.radius_m - plan.layers[0].radius_m for l in plan.layers], abs=1e-9)
    for build, omega, fiber in seen:
        np.testing.assert_allclose(fiber, omega * (0.0475 + build))
    assert max(o.max() for _, o, _ in seen) == pytest.approx(np.radians(35))


def test_a_program_without_a_spool_winds_on_the_machine_default():
    result, twin, link, _ = _run("home\ncall start active=A\nwind turns=0.5 direction=+1\n"
                                 "call finish active=A riding=B\n")
    assert result.outcome == "completed", [str(d) for d in result.diagnostics]
    assert twin.shaft.hub_radius == pytest.approx(twin.p.shaft.hub_radius_mm * 1e-3) == pytest.approx(0.0128)
    assert not [e for e in twin.sink.events if e["kind"] == "spool"]


def test_too_fast_for_the_coils_radius_is_refused_at_the_layer_line():
    """A machine whose pulley drag holds less (the rotational reading, 2e-4 N m s: at most
    38.1 dps on the 47.5 mm coil at 6 g): the static check against its envelope and its twin
    refuse the same layer line with the same limit, before the shaft turns."""
    from fogwind.machine.envelope import machine_envelope
    from fogwind.program.compile import Spool, WindingParameters

    drag = load_unit_model(overrides={"plant": {"B_rd": 2e-4}})
    text = compile_plan(small_quadrupole(turns=2), WindingParameters(speed_dps=60, accel_dps2=150),
                        spool=Spool(0.0475, 0.003))
    line = text.splitlines().index(next(l for l in text.splitlines() if l.startswith("layer index=1"))) + 1
    assert check_text(text, "t.wind").ok            # the shipped machine holds 60 dps there
    # the static check knows the same limit (one range, one place) and refuses the same line first
    static = check_text(text, "t.wind", machine=machine_envelope(unit_model=drag))
    assert [str(d) for d in static.diagnostics][0].startswith(
        f"t.wind:{line}:1: layer 1: speed at t.wind:") and "at most 38.1 dps" in str(static.diagnostics[0])
    result, twin, _, _ = _run(text, machine=None, unit_model=drag)
    assert result.outcome == "refused"
    (diag,) = result.diagnostics
    assert str(diag).startswith(f"t.wind:{line}:1: layer: refused: wind 2 turns at 60 dps: the spool-side fiber "
                                "would be left with")
    assert str(diag).endswith("on the 47.5 mm coil radius), under its 2 g floor; at 6 g wind at most 38.1 dps")
    assert twin.shaft.angle == 0.0   # nothing turned

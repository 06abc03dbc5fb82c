"""The status object the machine service publishes, built from the service's state and its
machine's (:mod:`fogwind.server.served_machine`); its fields: ``docs/reference/api.md``."""

from __future__ import annotations

import math
import time
from typing import Any

from fogwind import __version__
from fogwind.server import fault_advice


def machine_state(service: Any) -> str:
    """``estop``, ``fault``, ``stopping``, ``paused``, ``pausing``, ``running`` or ``idle``
    (``service``: the :class:`~fogwind.server.machine.MachineService`)."""
    self, machine = service, service.machine
    if machine.estop_stopped():
        return "estop"
    if machine.fault() is not None:
        return "fault"
    if self._stopping or self._estop_pending():
        return "stopping"
    if self.current is not None:
        if self.operator is not None and self.operator.waiting:
            return "paused"
        if self.control is not None and self.control.hold_wanted():
            return "pausing"
        return "running"
    return "idle"

def build_status(service: Any) -> dict:
    """The whole status object (``docs/reference/api.md``) of ``service`` (the
    :class:`~fogwind.server.machine.MachineService`) and its machine now."""
    self, machine = service, service.machine
    st = machine.status()
    sig = self._signals_last
    state = machine_state(service)
    # while a command advances the machine (and as a stop brakes it) the shaft's speed is the encoder's
    # last sample (the machine's own status holds the commanded speed); held (paused) or idle, the machine's
    shaft_dps = st["shaft"]["speed_dps"] if state in ("paused", "idle") \
        else sig.get("shaft_dps", st["shaft"]["speed_dps"])
    fault = self._fault
    report = machine.fault()
    if fault is None and report is not None:
        fault = {**fault_advice.advice(report.get("kind", "?"), report.get("target")),
                 "message": report.get("message") or "", "t_s": report.get("detected_s"),
                 "safe_s": report.get("safe_s")}
    units = {}
    for n, u in st["units"].items():
        units[n] = {"state": u["state"], "tension_g": _r(u["tension_g"], 3),
                    "load_cell_g": _r(sig.get(f"load_cell_{n}_g"), 3), "dancer_mm": _r(u["dancer_mm"], 3),
                    "set_tension_g": _r(u["set_tension_g"], 3), "coupled": u["coupled"],
                    "clamp": u["clamp"], "brake": u["brake"], "channel": u["channel"]}
    axes = {n: {"position": _r(a["position"], 3), "homed": a["homed"], "fault": a["faulted"],
                "enabled": a["enabled"]} for n, a in st["axes"].items()}
    run = self._run
    done = run["turns_done"] + (run["layer_turns_done"] if run["layer"] is not None else 0.0)
    total = run["turns_total"] or 0
    progress = min(1.0, done / total) if total else None
    started = run["started_machine_s"]
    elapsed = machine.time_s() - started if started is not None and self.current is not None else None
    eta = elapsed * (1 - progress) / progress if elapsed and progress and progress > 0.01 else None
    speed = self.pacer.speed
    with self._lock:
        jobs = [j.to_json() for j in self.jobs.values()]
        queued = list(self.queue)
        current = self.current.id if self.current else None
    return {
        "server": {"version": __version__, "speed": self.speed_name, "started_utc": self.started_utc,
                   "published_unix": round(time.time(), 3)},
        "machine": {"state": state, "message": self._message, "time_s": _r(self.clock_s(), 2),
                    "powered": st["powered"], "estop": st["estop"], "fault": fault,
                    "shaft": {"theta_deg": _r(st["shaft"]["theta_deg"] % 360.0, 1),
                              "speed_dps": _r(shaft_dps, 2),
                              "coil_build_mm": _r(st["shaft"]["coil_build_mm"], 4),
                              "coil_radius_mm": _r(st["shaft"]["coil_radius_mm"], 4)},
                    "log": list(self.log)[-20:], "identification": machine.identification(),
                    "counters": self.counters.snapshot(), "next_order": dict(self.next_order)},
        "units": units,
        "axes": axes,
        "interpreter": dict(self._interp),
        "run": {"id": run["id"], "job": run["job"], "order": run["order"], "progress": _r(progress, 4), "turns": _r(done, 2),
                "turns_total": total, "layer": run["layer"], "layers": run["layers"],
                "layer_turns": run["layer_turns"],
                "layer_turns_done": _r(run["layer_turns_done"], 2) if run["layer"] is not None else None,
                "eta_s": _r(eta, 1), "eta_wall_s": _r(eta / speed, 1) if eta is not None and speed else None,
                "machine_time_s": _r(machine.time_s(), 2) if run["id"] else None,
                "outcome": run["outcome"], "last_checkpoint": run["last_checkpoint"]},
        "job": current,
        "jobs": {"list": jobs, "queued": queued},
        "resumable": list(self.resumable),
    }


def _r(value: float | None, digits: int) -> float | None:
    """Rounded for the status (a change smaller than this is no change); None stays None."""
    if value is None or not math.isfinite(value):
        return None
    return round(float(value), digits)

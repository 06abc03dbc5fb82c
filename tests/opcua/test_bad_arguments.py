"""Bad method arguments from any client: a status code naming the argument, the machine untouched;
a refused call is a refusal in fogwind's client (not a lost link); a run whose start is refused
keeps the real outcome in its run folder and prints it with --json."""

from __future__ import annotations

import asyncio
import json
import logging

import pytest
from asyncua import Client, ua

from fogwind.machine.backend import MachineRefusal
from fogwind.opcua.model import NAMESPACE_URI, STATUS_REFUSED
from fogwind.opcua.softplc import SoftPlc
from tests.opcua.conftest import SHORT, PlcThread

V = ua.Variant
BAD = ua.StatusCodes


async def _call(url: str, method: str, *inputs):
    async with Client(url, timeout=120) as client:
        ns = (await client.get_namespace_array()).index(NAMESPACE_URI)
        request = ua.CallMethodRequest()
        request.ObjectId = ua.NodeId("Winder.Commands", ns)
        request.MethodId = ua.NodeId(f"Winder.Commands.{method}", ns)
        request.InputArguments = list(inputs)
        return (await client.uaclient.call([request]))[0]


@pytest.mark.parametrize("method, inputs, status, per_argument", [
    ("Dwell", [V("x", ua.VariantType.String)], BAD.BadInvalidArgument, [BAD.BadTypeMismatch]),
    ("Dwell", [V(float("inf"), ua.VariantType.Double)], BAD.BadInvalidArgument, [BAD.BadInvalidArgument]),
    ("SetBrake", [V("Q", ua.VariantType.String), V(True, ua.VariantType.Boolean)], BAD.BadInvalidArgument,
     [BAD.BadInvalidArgument, BAD.Good]),
    ("SetBrake", [V("A", ua.VariantType.String), V(1, ua.VariantType.Int32)], BAD.BadInvalidArgument,
     [BAD.Good, BAD.BadTypeMismatch]),
    ("WindTurns", [V(3.0, ua.VariantType.Double), V(2, ua.VariantType.Int32), V(0.0, ua.VariantType.Double)],
     BAD.BadInvalidArgument, [BAD.Good, BAD.BadInvalidArgument, BAD.Good]),   # direction is +1 or -1
    ("Dwell", [], BAD.BadArgumentsMissing, []),
    ("SetBrake", [V("A", ua.VariantType.String)], BAD.BadArgumentsMissing, []),
    ("Dwell", [V(1.0, ua.VariantType.Double), V(2.0, ua.VariantType.Double)], BAD.BadTooManyArguments, []),
    ("PowerOn", [V(1.0, ua.VariantType.Double)], BAD.BadTooManyArguments, []),
])
def test_a_bad_argument_is_a_status_code_and_the_machine_is_untouched(plc, caplog, method, inputs, status,
                                                                        per_argument):
    before = list(plc.plc.events)
    with caplog.at_level(logging.ERROR, logger="asyncua"):
        result = asyncio.run(asyncio.wait_for(_call(plc.url.replace("opcua:", "opc.tcp:") + "/fogwind/", method,
                                                    *inputs), 60))
    assert result.StatusCode.value == status, result.StatusCode
    assert [r.value for r in result.InputArgumentResults][:len(per_argument)] == per_argument
    assert plc.plc.events == before   # no command ran: no safe stop, no event
    assert plc.on_twin(lambda: plc.plc.twin.status()["fault"]) is None
    assert not [r for r in caplog.records if "Traceback" in r.getMessage() or r.exc_info], caplog.text


def test_fogwinds_client_reports_a_refused_call_as_a_refusal_naming_the_argument(plc):
    from fogwind.opcua.client import open_controller

    backend = open_controller(plc.url)
    try:
        backend.power_on()
        with pytest.raises(MachineRefusal) as refused:
            backend.set_brake("Q", True)
        text = str(refused.value)
        assert text.startswith("SetBrake: the controller refused the call: BadInvalidArgument (unit: BadInvalidArgument")
        assert "'Q' is not one of 'A', 'B'" in text and "lost" not in text
        backend.dwell(0.1)   # the link is fine: the next call runs
        assert not backend.link_error
    finally:
        backend.close()


class InterlockedPlc(SoftPlc):
    """A controller whose start-up interlock refuses PowerOn and Restore (a guard door open)."""

    def _execute(self, method, kwargs):
        if method.name in ("PowerOn", "Restore"):
            return [STATUS_REFUSED, f"{method.name}: refused: the guard door is open", float(self.twin.time_s),
                    self.event_seq, self.signal_seq, ""]
        return super()._execute(method, kwargs)


def test_a_refused_power_on_is_the_runs_outcome_in_the_folder_and_in_json(cli, tmp_path):
    plc = PlcThread(speed=None, plc_class=InterlockedPlc).start()
    try:
        run = tmp_path / "run"
        res = cli("wind", SHORT, "--backend", plc.url, "--out", run, "--no-dry-run", "--unattended", "--json")
        assert res.code == 2, res.err
        payload = json.loads(res.out)
        assert payload["outcome"] == "refused" and payload["completed"] == 0
        assert "the guard door is open" in payload["errors"][0]["message"]
        outcome = json.loads((run / "run.json").read_text())["outcome"]
        assert outcome["status"] == "refused" and "the guard door is open" in outcome["message"]
        assert "Traceback" not in res.err and "lost" not in res.err
    finally:
        plc.stop()


def test_a_refused_restore_keeps_the_runs_fault_record(cli, tmp_path):
    """A faulted run (twin) resumed on a controller that refuses Restore: the folder keeps its fault,
    with its message, and can still be resumed."""
    run = tmp_path / "run"
    res = cli("wind", SHORT, "--fault", "fiber_break@55", "--out", run, "--no-dry-run", "--unattended")
    assert res.code != 0, res.err
    before = json.loads((run / "run.json").read_text())["outcome"]
    assert before["status"] == "fault" and before["message"]
    plc = PlcThread(speed=None, plc_class=InterlockedPlc).start()
    try:
        res = cli("wind", "--resume", run, "--backend", plc.url, "--unattended", "--json")
        assert res.code == 2, res.err
        assert json.loads(res.out)["outcome"] == "refused"
        after = json.loads((run / "run.json").read_text())["outcome"]
        assert after["status"] == "fault"
        assert after["message"].startswith(before["message"]) and "the guard door is open" in after["message"]
    finally:
        plc.stop()

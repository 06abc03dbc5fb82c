"""The pieces under the subscriptions, without a server: status diffs (applied to what a
subscriber has, they give the new status), the history's display-rate ring buffers, the
tokens and the Origin check, the fault advice for every kind the machine detects."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fogwind.machine.faults import FAULT_KINDS
from fogwind.server.auth import Tokens, allows, origin_allowed
from fogwind.server.fault_advice import ADVICE, advice
from fogwind.server.history import History
from fogwind.server.status import changes, flatten, unflatten

leaf = st.one_of(st.none(), st.integers(-3, 3), st.text("ab", max_size=2), st.lists(st.integers(0, 2), max_size=2))
status = st.recursive(leaf, lambda inner: st.dictionaries(st.sampled_from("xyz"), inner, max_size=3), max_leaves=12)


def _merge(target: dict, diff: dict) -> None:
    """What the console does with a ``status.update`` (console.js ``merge``)."""
    for k, v in diff.items():
        if v is None:
            target.pop(k, None)
        elif isinstance(v, dict):
            if not isinstance(target.get(k), dict):
                target[k] = {}
            _merge(target[k], v)
        else:
            target[k] = v


def _prune(obj):
    """The status as the console holds it: None leaves and empty objects are absent."""
    if isinstance(obj, dict):
        out = {k: _prune(v) for k, v in obj.items()}
        return {k: v for k, v in out.items() if v is not None and v != {}}
    return obj


@settings(max_examples=300, deadline=None)
@given(st.dictionaries(st.sampled_from("abc"), status, max_size=3),
       st.dictionaries(st.sampled_from("abc"), status, max_size=3))
def test_the_changes_applied_to_the_old_status_give_the_new(old, new):
    have = _prune(unflatten(flatten(old))) or {}
    diff = unflatten(changes(flatten(old), flatten(new)))
    _merge(have, diff)
    assert _prune(have) == (_prune(unflatten(flatten(new))) or {})


def test_only_changed_leaves_are_sent():
    old = flatten({"units": {"A": {"tension_g": 6.0, "state": "ACTIVE"}}, "run": {"turns": 3}})
    new = flatten({"units": {"A": {"tension_g": 6.1, "state": "ACTIVE"}}, "run": {"turns": 3}})
    assert changes(old, new) == {"units.A.tension_g": 6.1}
    assert changes(new, new) == {}


def test_the_history_keeps_one_sample_per_display_period_for_its_length():
    h = History(rate_hz=10.0, seconds=60.0)
    t0 = 0.0
    for _ in range(200):                                   # 200 blocks of 1 s at 500 Hz: 200 s of machine time
        t = t0 + np.arange(500) / 500.0
        h.add_block(t, {"tension_A_g": np.sin(t), "set_A_g": 6.0})
        t0 += 1.0
    assert h.seq == 2000
    out = h.query()
    assert len(out["t_s"]) == 600 and out["from_seq"] == 1400    # the last 60 s only
    assert out["t_s"][0] == pytest.approx(140.0) and out["t_s"][-1] == pytest.approx(199.9)
    assert np.allclose(np.diff(out["t_s"]), 0.1)
    assert out["set_A_g"] == [6.0] * 600 and out["dancer_A_mm"] == [None] * 600   # one value a block; absent
    assert out["tension_A_g"][0] == pytest.approx(math.sin(140.0), abs=1e-4)
    new = h.since(1990)
    assert new["seq"] == 2000 and len(new["t_s"]) == 10
    thin = h.since(0, max_points=50)
    assert len(thin["t_s"]) == 50 and thin["t_s"][-1] == pytest.approx(199.9)


def test_a_block_split_anywhere_samples_the_same():
    whole, split = History(), History()
    t = np.arange(2000) / 500.0
    whole.add_block(t, {"shaft_dps": t})
    for a, b in ((0, 7), (7, 333), (333, 1001), (1001, 2000)):
        split.add_block(t[a:b], {"shaft_dps": t[a:b]})
    assert whole.query() == split.query()


def test_tokens_and_roles(tmp_path):
    tokens = Tokens(tmp_path)
    login = tokens.issue_login("operator")
    assert tokens.role_of(login) is None                  # a login token is no session
    session, role = tokens.login(login)
    assert role == "operator" and tokens.role_of(session) == "operator"
    assert tokens.login(login) is None                    # good once
    assert Tokens(tmp_path).role_of(session) == "operator"  # kept across a restart
    assert (tmp_path / "sessions.json").stat().st_mode & 0o077 == 0
    assert session not in (tmp_path / "sessions.json").read_text()   # only its hash is kept
    assert tokens.logout(session) and tokens.role_of(session) is None
    assert allows("engineer", "operator") and not allows("viewer", "operator") and not allows(None, "viewer")
    assert allows(None, None)


@pytest.mark.parametrize("origin, host, ok", [
    (None, "127.0.0.1:8765", True), ("http://127.0.0.1:8765", "127.0.0.1:8765", True),
    ("http://localhost:8765", "127.0.0.1:8765", False), ("http://evil.example", "127.0.0.1:8765", False),
    ("null", "127.0.0.1:8765", False), ("file://", "127.0.0.1:8765", False)])
def test_the_origin_must_be_the_servers_own(origin, host, ok):
    assert origin_allowed(origin, host) is ok


def test_every_fault_kind_has_advice():
    for kind in (*FAULT_KINDS, "over_tension"):
        assert kind in ADVICE
        a = advice(kind, "A")
        assert "stopped the shaft" in a["what_happened"]
        assert "Clear faults" in a["what_to_do"] and "{target}" not in a["what_happened"] + a["what_to_do"]


def test_another_address_than_loopback_is_warned_about():
    from fogwind.server.app import ServerConfig, listen_warning

    assert ServerConfig(state_dir=None).host == "127.0.0.1" and listen_warning("127.0.0.1") is None
    warning = listen_warning("0.0.0.0")
    assert warning.startswith("warning: listening on 0.0.0.0") and "not only on this machine" in warning

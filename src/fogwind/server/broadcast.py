"""Subscriptions: each subscriber gets the status fields that changed, at a bounded rate.

The machine thread publishes a new status version and calls :meth:`Broadcaster.changed`
(thread-safe). One task per subscription waits for a version newer than the one it last
sent, waits out its period (``1 / rate_hz`` since its last message), and sends a
``status.update`` notification with only the changed fields (and, for a history
subscription, the samples added since, thinned to ``max_points``). A version published
for an event (a command starts, a pause, a fault, a manual command's effect: the
service's ``event_version``) does not wait out the period, only :data:`MIN_GAP_S` since
the last message: the signals stream at the subscriber's rate, a change of state goes out
at once. Subscribers that were sent the same versions share one encoded message.
"""

from __future__ import annotations

import asyncio
import itertools
import json
import logging
import time
from dataclasses import dataclass, field
from typing import Any

from fogwind.server.rpc import Connection
from fogwind.server.status import changes, flatten, select, unflatten

log = logging.getLogger("fogwind.serve")
MIN_GAP_S = 0.02   # never two updates to one subscriber closer than this (an event's at most 50 a second)


@dataclass(eq=False)
class Subscription:
    id: int
    conn: Connection
    fields: tuple[str, ...] | None
    period_s: float
    history: bool
    max_points: int
    version: int = 0
    event_version: int = 0                      # the last event version it was sent
    sent: dict = field(default_factory=dict)   # the flat status it was last sent
    history_seq: int = 0
    last_sent: float = 0.0
    task: asyncio.Task | None = None


class Broadcaster:
    """Sends ``status.update`` notifications to every subscription (see module docstring)."""

    def __init__(self, service):
        self.service = service
        self._ids = itertools.count(1)
        self._cond: asyncio.Condition | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._flat: tuple[int, dict] = (-1, {})
        self._cache: dict[tuple, str] = {}
        self._cache_version = -1
        self.subscriptions: set[Subscription] = set()

    def bind(self, loop: asyncio.AbstractEventLoop) -> None:
        """Run the broadcasts on the server's event ``loop``."""
        self._loop = loop
        self._cond = asyncio.Condition()

    def changed(self) -> None:
        """A new status version (any thread)."""
        if self._loop is not None and not self._loop.is_closed():
            try:
                self._loop.call_soon_threadsafe(lambda: asyncio.ensure_future(self._wake()))
            except RuntimeError:   # the loop is closing
                pass

    async def _wake(self) -> None:
        async with self._cond:
            self._cond.notify_all()

    def _flat_status(self) -> tuple[int, dict]:
        version, status = self.service.snapshot()
        if self._flat[0] != version:
            self._flat = (version, flatten(status))
        return self._flat

    def subscribe(self, conn: Connection, fields, rate_hz: float, history: bool, max_points: int) -> dict:
        """Subscribe ``conn`` to the status ``fields`` (None: all) at ``rate_hz`` [Hz], with signal
        ``history`` of up to ``max_points`` samples; returns the first update."""
        version, flat = self._flat_status()
        sub = Subscription(next(self._ids), conn, tuple(fields) if fields else None, 1.0 / rate_hz, history,
                           max_points, version=version, event_version=min(self.service.event_version, version),
                           sent=select(flat, fields), last_sent=time.monotonic())
        out: dict[str, Any] = {"subscription": sub.id, "version": version, "status": unflatten(sub.sent)}
        if history:
            hist = self.service.history.query(max_points=None)
            sub.history_seq = hist["seq"]
            out["history"] = hist
        conn.subscriptions[sub.id] = sub
        self.subscriptions.add(sub)
        sub.task = asyncio.ensure_future(self._pump(sub))
        return out

    def drop(self, conn: Connection) -> None:
        """End every subscription of ``conn`` (it closed)."""
        for sub in list(conn.subscriptions.values()):
            self.subscriptions.discard(sub)
            if sub.task:
                sub.task.cancel()
        conn.subscriptions.clear()

    async def _pump(self, sub: Subscription) -> None:
        try:
            while sub.id in sub.conn.subscriptions:
                async with self._cond:
                    await self._cond.wait_for(lambda: self.service.version > sub.version
                                              or sub.id not in sub.conn.subscriptions)
                if sub.id not in sub.conn.subscriptions:
                    return
                gap = MIN_GAP_S if self.service.event_version > sub.event_version else sub.period_s
                wait = sub.last_sent + gap - time.monotonic()
                if wait > 0:
                    await asyncio.sleep(wait)
                try:
                    message = self._message(sub)
                except Exception:  # noqa: BLE001 - a bug here must not end the subscription silently
                    log.error("status.update for subscription %s failed", sub.id, exc_info=True)
                    message = None
                sub.last_sent = time.monotonic()
                if message is not None and sub.conn.send is not None:
                    await sub.conn.send(message)
        except (asyncio.CancelledError, ConnectionError, RuntimeError):
            return
        finally:
            self.subscriptions.discard(sub)

    def _message(self, sub: Subscription) -> str | None:
        """The encoded notification for ``sub`` (shared by subscribers in the same place), or None."""
        version, flat = self._flat_status()
        if version != self._cache_version:
            self._cache, self._cache_version = {}, version
        hist_seq = self.service.history.seq if sub.history else 0
        key = (sub.fields, sub.version, sub.history, sub.history_seq, hist_seq, sub.max_points)
        mine = select(flat, sub.fields)
        if key not in self._cache:
            diff = changes(sub.sent, mine)
            # "subscription" first: the placeholder is replaced per subscriber below
            params: dict[str, Any] = {"subscription": 0, "version": version, "changes": unflatten(diff)}
            if sub.history and hist_seq > sub.history_seq:
                params["history"] = self.service.history.since(sub.history_seq, max_points=sub.max_points)
            if not diff and "history" not in params:
                self._cache[key] = ""
            else:
                self._cache[key] = json.dumps({"jsonrpc": "2.0", "method": "status.update", "params": params},
                                              separators=(",", ":"))
        text = self._cache[key]
        sub.sent, sub.version, sub.history_seq = mine, version, hist_seq
        sub.event_version = min(self.service.event_version, version)
        if not text:
            return None
        return text.replace('"subscription":0', f'"subscription":{sub.id}', 1)

"""Who may do what: roles, tokens, the one-time login link, the Origin check.

Roles, each with everything the one before it may do:

- ``viewer``: status, history, programs and past runs (read only);
- ``operator``: programs (upload, check, start, pause, resume, step, abort), manual
  commands (home, jog, set tension, tension state), the emergency stop;
- ``engineer``: loop gains, ride calibration, feedforward, fault injection.

A request with no valid token has no role. Tokens are random (``secrets``), 32 bytes,
URL-safe. A *login token* is good once: exchanging it (``auth.login``, or opening the
console's login link ``/?token=...``) gives a *session token* of its role, which the
browser keeps as an HttpOnly, SameSite=Strict cookie. Session tokens are kept (as
SHA-256 hashes, file mode 0600) in the server's state folder, so a console reconnects by
itself after the server restarts.
"""

from __future__ import annotations

import hashlib
import json
import os
import secrets
import threading
import time
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

ROLES = ("viewer", "operator", "engineer")
COOKIE = "fogwind_session"
SESSIONS_FILE = "sessions.json"
LINKS_FILE = "login_links.json"   # one-time links issued from the command line for the running server
SERVER_FILE = "server.json"       # the running server's address (written at start, removed at the end)
LINK_TTL_S = 3600.0               # a link issued from the command line is good for an hour


def role_rank(role: str | None) -> int:
    """0 for no role, then 1, 2, 3 for viewer, operator, engineer."""
    return ROLES.index(role) + 1 if role in ROLES else 0


def allows(role: str | None, needed: str | None) -> bool:
    """True when ``role`` may call a method that needs ``needed`` (None: anyone)."""
    return needed is None or role_rank(role) >= role_rank(needed)


def _digest(token: str) -> str:
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


class Tokens:
    """The login and session tokens of one server (thread-safe).

    Parameters
    ----------
    folder : Path or None
        Where session tokens are kept across restarts (None: in memory only).
    """

    def __init__(self, folder: Path | None = None):
        self._lock = threading.Lock()
        self._login: dict[str, str] = {}     # digest -> role, good once
        self._sessions: dict[str, dict] = {}  # digest -> {"role", "created"}
        self._file = folder / SESSIONS_FILE if folder is not None else None
        if self._file is not None and self._file.is_file():
            try:
                data = json.loads(self._file.read_text(encoding="utf-8"))
                self._sessions = {k: v for k, v in data.get("sessions", {}).items()
                                  if isinstance(v, dict) and v.get("role") in ROLES}
            except (OSError, ValueError):
                self._sessions = {}

    def issue_login(self, role: str) -> str:
        """A new one-time login token for ``role``."""
        if role not in ROLES:
            raise ValueError(f"unknown role {role!r}")
        token = secrets.token_urlsafe(32)
        with self._lock:
            self._login[_digest(token)] = role
        return token

    def login(self, token: str) -> tuple[str, str] | None:
        """(session token, role) for a login token (used up) or a session token (kept); None if neither.
        A login token issued from the command line (:func:`issue_link`) is taken from the folder's
        links file."""
        d = _digest(token)
        with self._lock:
            role = self._login.pop(d, None)
            if role is None and self._file is not None:
                role = _take_link(self._file.parent, d)
            if role is None:
                sess = self._sessions.get(d)
                return (token, sess["role"]) if sess else None
            session = secrets.token_urlsafe(32)
            self._sessions[_digest(session)] = {"role": role, "created": time.time()}
            self._save()
        return session, role

    def role_of(self, token: str | None) -> str | None:
        """The role of a session token, None for anything else (a login token must be exchanged first)."""
        if not token:
            return None
        with self._lock:
            sess = self._sessions.get(_digest(token))
        return sess["role"] if sess else None

    def logout(self, token: str) -> bool:
        """End the session of ``token``; False if there was none."""
        with self._lock:
            gone = self._sessions.pop(_digest(token), None) is not None
            if gone:
                self._save()
        return gone

    def _save(self) -> None:
        if self._file is None:
            return
        tmp = self._file.with_suffix(".tmp")
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump({"sessions": self._sessions}, fh)
        os.replace(tmp, self._file)


def _links(folder: Path, change) -> Any:
    """Read the links file of ``folder``, let ``change(links)`` edit it, write it back (under a file
    lock: the server takes links while the command line adds them); ``change``'s result."""
    import fcntl

    folder.mkdir(parents=True, exist_ok=True)
    path = folder / LINKS_FILE
    with open(folder / (LINKS_FILE + ".lock"), "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            links = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}
        except (OSError, ValueError):
            links = {}
        now = time.time()
        links = {k: v for k, v in links.items() if isinstance(v, dict) and v.get("role") in ROLES
                 and now - float(v.get("created", 0)) < LINK_TTL_S}
        out = change(links)
        tmp = path.with_suffix(".tmp")
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(links, fh)
        os.replace(tmp, path)
    return out


def _take_link(folder: Path, digest: str) -> str | None:
    """The role of the command-line link ``digest`` (used up), or None."""
    if not (folder / LINKS_FILE).is_file():
        return None
    got = _links(folder, lambda links: links.pop(digest, None))
    return got["role"] if got else None


def issue_link(folder: Path, role: str) -> str:
    """A one-time login link of ``role`` for the server running on state folder ``folder``
    (``fogwind serve --login-link ROLE``): its URL. An InputError when no server runs there."""
    from fogwind.errors import InputError

    if role not in ROLES:
        raise InputError(f"--login-link {role!r}: choose one of {', '.join(ROLES)}")
    try:
        server = json.loads((folder / SERVER_FILE).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise InputError(f"--state {folder}: no fogwind serve is running on it (start it first; "
                         f"it writes {folder / SERVER_FILE})") from None
    token = secrets.token_urlsafe(32)
    _links(folder, lambda links: links.__setitem__(_digest(token), {"role": role, "created": time.time()}))
    return f"{server['url']}/?token={token}"


def origin_allowed(origin: str | None, host: str | None, extra: tuple[str, ...] = ()) -> bool:
    """A websocket (or POST) from a browser page must come from this server's own pages.

    ``origin``: the request's Origin header (None: not a browser, allowed); ``host``: its
    Host header. Allowed: an Origin whose host:port is the Host the request was sent to,
    or one listed in ``extra`` (``--allow-origin``)."""
    if origin is None:
        return True
    if origin in extra:
        return True
    if origin == "null" or not host:
        return False
    parts = urlsplit(origin)
    if parts.scheme not in ("http", "https") or not parts.netloc:
        return False
    return parts.netloc.lower() == host.lower()

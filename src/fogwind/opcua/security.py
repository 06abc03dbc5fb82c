"""OPC UA security for the hardware path: Basic256Sha256 SignAndEncrypt, certificates, users.

``fogwind opcua-setup DIR --user NAME`` (:func:`setup`) writes a security folder:

* ``server/cert.der``, ``server/key.pem``: the controller's (the soft PLC's) application
  certificate and key, self-signed for ``urn:fogwind:softplc`` on 127.0.0.1 / localhost;
* ``client/cert.der``, ``client/key.pem``: fogwind's (the supervising host's), for
  ``urn:fogwind:host``; ``server/trusted/`` holds the client certificates the server trusts
  (a copy of fogwind's);
* ``users.json``: the user names allowed to connect, each with a PBKDF2-SHA256 hash of its
  password (never the password).

The certificates are made by asyncua's generator on the ``cryptography`` package, valid for a
year. A secured server (:func:`secure_server`) offers only Basic256Sha256 SignAndEncrypt, trusts
only the client certificate of its folder, and accepts only user-name identities whose password
matches: no anonymous session at all, so no anonymous write. A secured client
(:func:`secure_client`) trusts only the server certificate of its folder. The password comes from
the ``FOGWIND_OPCUA_PASSWORD`` environment variable (never from a command line, where ``ps`` shows it).
"""

from __future__ import annotations

import asyncio
import hashlib
import hmac
import json
import os
import secrets
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from fogwind.errors import InputError

SERVER_URI = "urn:fogwind:softplc"
CLIENT_URI = "urn:fogwind:host"
PASSWORD_ENV = "FOGWIND_OPCUA_PASSWORD"
PBKDF2_ITERATIONS = 200_000


@dataclass(frozen=True)
class SecurityFolder:
    """The files of a security folder (module docstring)."""

    folder: Path

    @property
    def server_cert(self) -> Path:
        """The controller's certificate (DER)."""
        return self.folder / "server" / "cert.der"

    @property
    def server_key(self) -> Path:
        """The controller's private key (PEM)."""
        return self.folder / "server" / "key.pem"

    @property
    def client_cert(self) -> Path:
        """fogwind's certificate (DER)."""
        return self.folder / "client" / "cert.der"

    @property
    def client_key(self) -> Path:
        """fogwind's private key (PEM)."""
        return self.folder / "client" / "key.pem"

    @property
    def trusted(self) -> Path:
        """The folder of client certificates the server trusts (a copy of fogwind's)."""
        return self.folder / "server" / "trusted"

    @property
    def users(self) -> Path:
        """The users file (names and PBKDF2-SHA256 password hashes)."""
        return self.folder / "users.json"


def password_hash(password: str, salt: bytes, iterations: int = PBKDF2_ITERATIONS) -> str:
    """PBKDF2-SHA256 of ``password`` with ``salt``, hex."""
    return hashlib.pbkdf2_hmac("sha256", password.encode(), salt, iterations).hex()


def setup(folder: Path, user: str, password: str) -> SecurityFolder:
    """Write the certificates, keys and ``users.json`` (adding ``user``) into ``folder``."""
    from cryptography.x509.oid import ExtendedKeyUsageOID
    from asyncua.crypto.cert_gen import setup_self_signed_certificate

    files = SecurityFolder(Path(folder))
    for sub in ("server", "client"):
        (files.folder / sub).mkdir(parents=True, exist_ok=True)

    async def make() -> None:
        await setup_self_signed_certificate(files.server_key, files.server_cert, SERVER_URI, "localhost",
                                            [ExtendedKeyUsageOID.SERVER_AUTH], {"organizationName": "fogwind"})
        await setup_self_signed_certificate(files.client_key, files.client_cert, CLIENT_URI, "localhost",
                                            [ExtendedKeyUsageOID.CLIENT_AUTH], {"organizationName": "fogwind"})

    asyncio.run(make())
    files.trusted.mkdir(exist_ok=True)
    (files.trusted / "fogwind-host.der").write_bytes(files.client_cert.read_bytes())
    for key in (files.server_key, files.client_key):
        key.chmod(0o600)
    users = json.loads(files.users.read_text()) if files.users.exists() else {}
    salt = secrets.token_bytes(16)
    users[user] = {"salt": salt.hex(), "iterations": PBKDF2_ITERATIONS, "pbkdf2_sha256": password_hash(password, salt)}
    files.users.write_text(json.dumps(users, indent=2) + "\n")
    files.users.chmod(0o600)
    return files


def open_folder(folder: Path, option: str) -> SecurityFolder:
    """A security folder :func:`setup` wrote; a missing file is an InputError naming ``option``."""
    files = SecurityFolder(Path(folder))
    for path in (files.server_cert, files.server_key, files.client_cert, files.client_key, files.users):
        if not path.is_file():
            raise InputError(f"{option} {folder}: no {path.relative_to(files.folder)} (write the folder with "
                             "fogwind opcua-setup)")
    return files


def password_from_env(option: str) -> str:
    """The password in :data:`PASSWORD_ENV`; unset is an InputError naming ``option``."""
    password = os.environ.get(PASSWORD_ENV)
    if not password:
        raise InputError(f"{option}: set the user's password in the {PASSWORD_ENV} environment variable")
    return password


class PasswordUsers:
    """asyncua's user manager: a user of ``users.json`` with its password, or nobody (anonymous refused)."""

    def __init__(self, users_file: Path):
        self.users = json.loads(Path(users_file).read_text())

    def get_user(self, iserver: Any, username: str | None = None, password: str | None = None,
                 certificate: Any = None) -> Any:
        """asyncua's question: the User for these credentials, or None (refused)."""
        from asyncua.crypto.permission_rules import User, UserRole

        entry = self.users.get(username or "")
        if entry is None or password is None:
            return None
        given = password_hash(password if isinstance(password, str) else password.decode(),
                              bytes.fromhex(entry["salt"]), int(entry["iterations"]))
        if not hmac.compare_digest(given, entry["pbkdf2_sha256"]):
            return None
        return User(role=UserRole.User, name=username)


async def secure_server(server: Any, files: SecurityFolder) -> None:
    """Basic256Sha256 SignAndEncrypt only, the folder's certificate, its client trusted, users by password."""
    from asyncua import ua
    from asyncua.crypto.permission_rules import SimpleRoleRuleset
    from asyncua.crypto.truststore import TrustStore
    from asyncua.crypto.validator import CertificateValidator

    await server.set_application_uri(SERVER_URI)
    await server.load_certificate(str(files.server_cert))
    await server.load_private_key(str(files.server_key))
    server.set_security_policy([ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt],
                               permission_ruleset=SimpleRoleRuleset())
    server.set_identity_tokens([ua.UserNameIdentityToken])
    trust = TrustStore([files.trusted], [])
    await trust.load()
    server.set_certificate_validator(CertificateValidator(trust_store=trust))


async def secure_client(client: Any, files: SecurityFolder, user: str, password: str) -> None:
    """The client's side: its certificate and key, the server's certificate, the user's name and password."""
    from asyncua import ua
    from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

    client.application_uri = CLIENT_URI
    client.set_user(user)
    client.set_password(password)
    await client.set_security(SecurityPolicyBasic256Sha256, str(files.client_cert), str(files.client_key),
                              server_certificate=str(files.server_cert),
                              mode=ua.MessageSecurityMode.SignAndEncrypt)

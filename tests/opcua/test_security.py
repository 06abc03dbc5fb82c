"""Security on loopback: Basic256Sha256 SignAndEncrypt with the certificates fogwind opcua-setup
writes, user authentication by password, no anonymous session; a certificate or password that
does not match is one line and exit 2."""

from __future__ import annotations

import json

import pytest

from fogwind.opcua.security import PASSWORD_ENV, open_folder
from tests.opcua.conftest import SHORT, PlcThread
from tests.hang_guard import HANG_GUARD_S


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    """Two security folders (their certificates differ), user 'winder' in the first."""
    from fogwind.opcua.security import setup

    base = tmp_path_factory.mktemp("security")
    return setup(base / "plant", "winder", "s3cret"), setup(base / "other", "winder", "s3cret")


@pytest.fixture(scope="module")
def secured(folders):
    p = PlcThread(speed=None, security=folders[0]).start()
    yield p
    p.stop()


def _wind(cli, tmp_path, url, *extra):
    return cli("wind", SHORT, "--backend", url, "--out", tmp_path / "run", "--no-dry-run", "--unattended", *extra)


def _one_line(res, *words):
    lines = [line for line in res.err.splitlines() if line.strip()]
    assert res.code == 2 and len(lines) == 1 and "Traceback" not in res.err, res.err
    for w in words:
        assert w in lines[0], lines[0]


def test_setup_writes_certificates_keys_and_a_password_hash(cli, tmp_path, monkeypatch):
    monkeypatch.setenv(PASSWORD_ENV, "not-in-the-file")
    res = cli("opcua-setup", tmp_path / "sec", "--user", "winder")
    assert res.code == 0, res.err
    files = open_folder(tmp_path / "sec", "--security")
    users = json.loads(files.users.read_text())
    assert set(users) == {"winder"} and "not-in-the-file" not in files.users.read_text()
    from cryptography import x509

    cert = x509.load_der_x509_certificate(files.server_cert.read_bytes())
    uris = cert.extensions.get_extension_for_class(x509.SubjectAlternativeName).value.get_values_for_type(
        x509.UniformResourceIdentifier)
    assert uris == ["urn:fogwind:softplc"]
    assert (files.server_key.stat().st_mode & 0o077) == 0   # the keys are the owner's only


def test_a_secured_wind_completes(cli, tmp_path, monkeypatch, folders, secured):
    monkeypatch.setenv(PASSWORD_ENV, "s3cret")
    url = f"opcua://winder@127.0.0.1:{secured.port}"
    res = _wind(cli, tmp_path, url, "--opcua-security", folders[0].folder)
    assert res.code == 0, res.err
    assert "completed, 16/16 commands" in res.out


def test_a_wrong_password_is_refused(cli, tmp_path, monkeypatch, folders, secured):
    monkeypatch.setenv(PASSWORD_ENV, "guess")
    res = _wind(cli, tmp_path, f"opcua://winder@127.0.0.1:{secured.port}", "--opcua-security", folders[0].folder)
    _one_line(res, "--backend", "cannot connect", "BadUserAccessDenied")


def test_no_anonymous_session(cli, tmp_path, secured):
    """Without security and without a user: the server offers no endpoint for it."""
    res = _wind(cli, tmp_path, f"opcua://127.0.0.1:{secured.port}")
    _one_line(res, "--backend", "cannot connect")


def test_a_certificate_that_does_not_match(cli, tmp_path, monkeypatch, folders, secured):
    """Another folder's certificates: the server does not trust the client's, nor it the server's."""
    monkeypatch.setenv(PASSWORD_ENV, "s3cret")
    res = _wind(cli, tmp_path, f"opcua://winder@127.0.0.1:{secured.port}", "--opcua-security", folders[1].folder)
    _one_line(res, "--backend", "cannot connect", "certificates of --opcua-security")


def test_security_needs_a_user_and_a_folder(cli, tmp_path, monkeypatch, folders, secured):
    monkeypatch.setenv(PASSWORD_ENV, "s3cret")
    _one_line(_wind(cli, tmp_path, f"opcua://127.0.0.1:{secured.port}", "--opcua-security", folders[0].folder),
              "--backend", "USER@HOST:PORT")
    _one_line(_wind(cli, tmp_path, f"opcua://winder@127.0.0.1:{secured.port}", "--opcua-security",
                    tmp_path / "nothing"), "--opcua-security", "opcua-setup")
    monkeypatch.delenv(PASSWORD_ENV)
    _one_line(_wind(cli, tmp_path, f"opcua://winder@127.0.0.1:{secured.port}", "--opcua-security",
                    folders[0].folder), "--opcua-security", PASSWORD_ENV)


def test_an_encrypted_anonymous_session_cannot_write(folders, secured):
    """The right certificates but no user: no session, so no write (the heartbeat stays as it was)."""
    import asyncio

    from asyncua import Client, ua
    from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

    files = folders[0]

    async def anonymous():
        client = Client(f"opc.tcp://127.0.0.1:{secured.port}/fogwind/", timeout=120)
        client.application_uri = "urn:fogwind:host"
        await client.set_security(SecurityPolicyBasic256Sha256, str(files.client_cert), str(files.client_key),
                                  server_certificate=str(files.server_cert), mode=ua.MessageSecurityMode.SignAndEncrypt)
        try:
            await client.connect()
        except Exception as exc:
            return exc
        try:
            ns = (await client.get_namespace_array()).index("urn:fogwind:winder")
            await client.get_node(ua.NodeId("Winder.Heartbeat.Counter", ns)).write_value(ua.Variant(7, ua.VariantType.UInt32))
        except Exception as exc:
            return exc
        finally:
            await client.disconnect()
        return None

    refused = asyncio.run(asyncio.wait_for(anonymous(), HANG_GUARD_S))
    assert refused is not None, "an anonymous session wrote the heartbeat"
    node = secured.plc.nodes.variables["Heartbeat/Counter"]
    assert asyncio.run_coroutine_threadsafe(node.read_value(), secured.loop).result(10) != 7


def test_a_secured_controllers_configuration_is_read_for_the_check(cli, monkeypatch, folders, secured):
    """``fogwind check --backend opcua://USER@... --opcua-security``: the check reads the secured
    controller's machine configuration; without the folder there is no session to read it on."""
    monkeypatch.setenv(PASSWORD_ENV, "s3cret")
    url = f"opcua://winder@127.0.0.1:{secured.port}"
    res = cli("check", SHORT, "--backend", url, "--opcua-security", folders[0].folder)
    assert res.code == 0, res.err
    assert "no refusals" in res.out
    _one_line(cli("check", SHORT, "--backend", url), "--backend")
    _one_line(cli("check", SHORT, "--opcua-security", folders[0].folder), "--opcua-security", "only with")

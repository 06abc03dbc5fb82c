"""The API reference documents every method (with its role) and every error code the server has."""

from __future__ import annotations

import re
from pathlib import Path

from fogwind.server.methods import METHODS
from fogwind.server.rpc import CODES

DOC = Path(__file__).resolve().parents[2] / "docs" / "reference" / "api.md"


def _sections() -> dict[str, str]:
    text = DOC.read_text()
    parts = re.split(r"^### `([a-z_.]+)`\n", text, flags=re.M)
    return dict(zip(parts[1::2], parts[2::2]))


def test_every_method_has_a_section_naming_its_role_and_params():
    sections = _sections()
    assert set(sections) == set(METHODS), set(sections) ^ set(METHODS)
    for name, m in METHODS.items():
        role = m.role or "none"
        assert f"Role: {role}" in sections[name], name
        for param in m.params.model_fields:
            assert f"`{param}`" in sections[name], (name, param)


def test_every_error_code_is_in_the_table():
    text = DOC.read_text()
    for name, code in CODES.items():
        assert re.search(rf"^\| {code} \| {name} \|", text, flags=re.M), (name, code)

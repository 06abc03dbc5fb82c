"""docs/reference/errors.md lists the limits exactly as fogwind.limits has them."""

from pathlib import Path

from fogwind.limits import LIMITS, table_markdown

DOC = Path(__file__).resolve().parents[1] / "docs" / "reference" / "errors.md"


def test_the_errors_page_has_the_limits_table():
    text = DOC.read_text()
    assert table_markdown() in text, "regenerate the table: python -c 'from fogwind.limits import table_markdown; print(table_markdown())'"
    assert all(f"`{name}`" in text for name in LIMITS)

from fogwind.cli import _entry

_entry()

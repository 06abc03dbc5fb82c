"""Which reader opens a path: a fogwind run folder or a DAQ CSV export.

The readers (:class:`~fogwind.analysis.run_record.RunRecord`,
:class:`~fogwind.analysis.daq_csv.DaqCsvRecord`) serve the chunks of
:mod:`fogwind.analysis.records`; this module only chooses between them.
"""

from __future__ import annotations

from pathlib import Path

from fogwind.analysis.daq_csv import DaqCsvRecord
from fogwind.analysis.records import Record
from fogwind.analysis.run_record import RunRecord
from fogwind.errors import InputError
from fogwind.runlog import is_run_folder


def open_record(path: str | Path, **options) -> Record:
    """Open a run folder or a DAQ CSV export (see :func:`fogwind.analysis.daq_csv.DaqCsvRecord`)."""
    p = Path(path)
    if is_run_folder(p):
        return RunRecord(p, set_point_g=options.get("set_point_g"))
    if p.is_dir():
        raise InputError(f"{p}: a directory without run.json is not a fogwind run folder")
    if not p.exists():
        raise InputError(f"{p}: file not found")
    return DaqCsvRecord(p, **options)

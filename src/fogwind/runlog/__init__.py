"""Run folders: run.json, signals in Parquet parts, events.jsonl (see :mod:`.schema`)."""

from fogwind.runlog.reader import RunReader, is_run_folder
from fogwind.runlog.schema import SIGNAL_COLUMNS, TENSION_STATES
from fogwind.runlog.writer import RunWriter

__all__ = ["RunReader", "RunWriter", "SIGNAL_COLUMNS", "TENSION_STATES", "is_run_folder"]

"""A fogwind run folder as a tension record: both units' load cells plus the machine columns."""

from __future__ import annotations

from pathlib import Path
from typing import Iterator

import numpy as np

from fogwind.analysis.records import Chunk, RecordInfo, prefetch
from fogwind.runlog import RunReader
from fogwind.vocabulary import TENSION_STATES, UNIT_NAMES
from fogwind.runlog.layer_stats import set_point_g as run_set_point_g
from fogwind.runlog.layer_stats import state_column, tension_column, winding_mask

ACTIVE = TENSION_STATES.index("ACTIVE")
AUX = ("shaft_deg", "layer", "turn", "state_a", "state_b")
#: tension column -> the unit's state column (:func:`fogwind.runlog.layer_stats.tension_column`)
UNIT_CHANNELS = {tension_column(u): state_column(u) for u in UNIT_NAMES}


class RunRecord:
    """Signals of a run folder as chunks (one per Parquet part or tail batch).

    A unit's tension enters statistics only while that unit is ACTIVE (winding under
    load-cell control, thesis 3.4); other samples are ``excluded``, not errors. Per-layer
    statistics take only the samples of a unit winding the layer (ACTIVE and turns
    counting), as the wind summary does (:mod:`fogwind.runlog.layer_stats`). The set
    point is the program's ``set_tension`` kept in run.json unless given.
    A truncated folder (a kill cuts the tail and the last event line) is read up to
    where it ends; :attr:`info.notes` says so. A damaged one (a Parquet part missing or
    unreadable: parts are written whole, so no crash explains it) is an InputError
    naming the part, on opening or when the stream reaches it: a report of the rows
    before it would describe a shorter run than the one recorded.
    """

    def __init__(self, folder: str | Path, set_point_g: float | None = None) -> None:
        self.reader = RunReader(folder)
        params = self.reader.parameters
        sp = set_point_g if set_point_g is not None else run_set_point_g(params)
        self.info = RecordInfo(
            source=str(folder),
            kind="run",
            sample_rate_hz=self.reader.sample_rate_hz,
            channels=list(UNIT_CHANNELS),
            has_time_column=True,
            aux=list(AUX),
            set_point_g=float(sp) if sp is not None else None,
            notes=self.reader.notes,  # the reader appends to it while reading
            parameters=params,
            spec=self.reader.meta.get("spec"),
            layer_centers_g={c: run_set_point_g(params, s[-1].upper()) or 0.0 for c, s in UNIT_CHANNELS.items()},
            set_point_source="" if set_point_g is not None else self._profile_note(sp),
        )
        self._refuse_damage()

    def _profile_note(self, first_g: float | None) -> str:
        """Say so when the program changed the set point during the run (a tension profile):
        excursions are counted around the first; the wind summary's layer rows around each
        layer's own (:func:`fogwind.program.summary.layer_set_points_g`)."""
        values = sorted({round(float(e["set_tension_g"]), 3) for e in self.reader.events()
                         if e.get("kind") == "parameter" and "set_tension_g" in e})
        if first_g is None or len(values) < 2:
            return ""
        return (f"the program's first set_tension; it set {', '.join(f'{v:g}' for v in values)} g during the run "
                "(a tension profile): excursions are counted around the first, summary.json's layers "
                "around each layer's own")

    def _refuse_damage(self) -> None:
        from fogwind.errors import InputError

        if self.reader.damage:
            raise InputError(f"{self.reader.damage[0]}: the run folder is damaged "
                             "(parts are written whole; a crash cuts only the tail)")

    def estimated_samples(self) -> int:
        """Rows in the complete parts (the tail, if any, adds less than a part)."""
        return sum(self.reader.part_rows())

    def chunks(self) -> Iterator[Chunk]:
        """One chunk per Parquet part or tail batch, both units' tensions [g] with the machine columns."""
        start = 0
        for block in prefetch(self.reader.iter_blocks()):
            n = block["t_s"].size
            channels = {c: block[c].astype(np.float64) for c in UNIT_CHANNELS}
            excluded = {c: block[s] != ACTIVE for c, s in UNIT_CHANNELS.items()}
            aux = {c: block[c] for c in AUX}
            winding = {c: winding_mask(block[s], block["turn"]) for c, s in UNIT_CHANNELS.items()}
            yield Chunk(start=start, t_s=block["t_s"], channels=channels, excluded=excluded, aux=aux,
                        layer_samples=winding)
            start += n
        self._refuse_damage()

"""One streaming pass over a tension record: quality, statistics, block averages,
excursions, spectra, events, and per-layer / per-unit / per-phase statistics.

Memory is bounded by the chunk size plus what is kept on purpose: the 50 ms block
series (8 bytes x 4 per block, 9 MB for four hours), the first ``plot_s`` seconds of
raw samples for figures, the high-resolution stretch and the Welch accumulator.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from fogwind.analysis.averaging import Blocker, BlockSeries, block_size
from fogwind.analysis.events import TensionEvent, find_events
from fogwind.analysis.quality import ChannelQuality, TimingMonitor
from fogwind.analysis.records import Record, RecordInfo
from fogwind.analysis.runs import RunCollector
from fogwind.analysis.spectra import AmplitudeSpectrum, SpectralLine, WelchAccumulator, amplitude_spectrum, label_peaks
from fogwind.analysis.statistics import GroupedStats, StreamingStats
from fogwind.runlog.layer_stats import TensionByKey, average_rows

PHASES = ("stopped", "winding", "jog zone", "acceleration")
MAX_EVENTS_JSON = 200  # events listed in JSON (all are counted in event_counts)


def count_labels(events: list[TensionEvent]) -> dict[str, int]:
    """Event label -> how many events carry it."""
    counts: dict[str, int] = {}
    for e in events:
        counts[e.label] = counts.get(e.label, 0) + 1
    return counts


@dataclass
class AnalysisOptions:
    """Knobs of the analysis (defaults: the thesis's 4.3 view)."""

    block_s: float = 0.05  # 50 ms averages
    band_g: float = 1.0  # excursion band: +- 1 g of the set point
    set_point_g: float | None = None
    welch_segment_s: float = 4.0  # rounded to a power of two of samples
    hires_s: float = 10.0  # longest clean stretch for the high-resolution FFT
    peak_factor: float = 5.0
    max_peaks: int = 8
    plot_s: float = 10.0  # raw samples kept for figures
    accel_threshold_dps2: float = 30.0
    lines: tuple[SpectralLine, ...] = ()
    label_tolerance_hz: float = 0.15

    @staticmethod
    def with_calibration_lines(**kw) -> "AnalysisOptions":
        """Options that label peaks with the machine's known lines (:func:`machine_lines`)."""
        return AnalysisOptions(lines=tuple(machine_lines()), **kw)


MAINS_HZ = 60.0  # the thesis's lab: 60 Hz mains, next to the 59.62 Hz shaft line


def machine_lines() -> list[SpectralLine]:
    """The spectral lines of the machine the twin copies: the supply-unit model's two
    load-cell lines (thesis 4.3.1) and the mains."""
    from fogwind.tension.unit_model import load_unit_model

    lc = load_unit_model().disturbances.load_cell
    return [SpectralLine(lc.freq_17_hz, "positioning-system vibration (thesis 4.3.1)"),
            SpectralLine(lc.freq_59_hz, "main-shaft resonance (thesis 4.3.1)"),
            SpectralLine(MAINS_HZ, "mains 60 Hz")]


@dataclass
class ChannelAnalysis:
    name: str
    quality: dict
    raw: dict
    averaged: dict
    blocks_valid: int
    blocks_invalid: int
    excursions_raw: dict
    excursions_averaged: dict
    welch: dict
    hires: dict | None
    events: list[TensionEvent]
    per_layer: dict[int, dict] = field(default_factory=dict)
    per_phase: dict[str, dict] = field(default_factory=dict)
    # arrays for figures (not in JSON)
    block_t: np.ndarray | None = None
    block_mean: np.ndarray | None = None
    plot_t: np.ndarray | None = None
    plot_x: np.ndarray | None = None
    welch_f: np.ndarray | None = None
    welch_psd: np.ndarray | None = None
    spectrum: AmplitudeSpectrum | None = None

    def to_json(self) -> dict:
        return {
            "name": self.name,
            "quality": self.quality,
            "raw": self.raw,
            "averaged": {**self.averaged, "blocks_valid": self.blocks_valid, "blocks_invalid": self.blocks_invalid},
            "excursions": {"raw": self.excursions_raw, "averaged": self.excursions_averaged},
            "spectrum": {"welch": self.welch, "hires": self.hires},
            "events": [e.to_json() for e in self.events[:MAX_EVENTS_JSON]],
            "event_counts": count_labels(self.events),
            "per_layer": {str(k): v for k, v in self.per_layer.items()},
            "per_phase": self.per_phase,
        }


@dataclass
class RecordAnalysis:
    info: RecordInfo
    options: AnalysisOptions
    samples: int
    duration_s: float
    set_point_g: float
    set_point_source: str
    timing: dict
    channels: list[ChannelAnalysis]
    state_timeline: list[dict] = field(default_factory=list)
    layers: list[dict] = field(default_factory=list)
    logged_events: dict[str, int] = field(default_factory=dict)
    cross_section: dict | None = None  # set by report.write_report for a run folder (program.wound_coil)

    @property
    def truncated(self) -> bool:
        """A run folder that ends early (a kill or crash cut it; :attr:`info.notes` says where)."""
        return self.info.kind == "run" and bool(self.info.notes)

    def channel(self, name: str) -> ChannelAnalysis:
        """The analysis of the channel named ``name`` (``tension_a_g`` ...)."""
        return next(c for c in self.channels if c.name == name)

    def to_json(self) -> dict:
        return {
            "record": self.info.to_json(),
            "truncated": self.truncated,
            "samples": self.samples,
            "duration_s": self.duration_s,
            "set_point_g": self.set_point_g,
            "set_point_source": self.set_point_source,
            "block_s": self.options.block_s,
            "band_g": self.options.band_g,
            "timing": self.timing,
            "channels": [c.to_json() for c in self.channels],
            "state_timeline": self.state_timeline,
            "layers": self.layers,
            "logged_events": self.logged_events,
            "cross_section": self.cross_section,
        }


def _pow2(n: float) -> int:
    return 1 << max(4, int(round(np.log2(max(n, 16)))))


class _Channel:
    """Streaming state of one channel."""

    def __init__(self, name: str, rate: float, m: int, opts: AnalysisOptions, set_point: float,
                 layer_center_g: float | None = None) -> None:
        dt = 1.0 / rate
        self.name = name
        self.quality = ChannelQuality(dt)
        self.raw = StreamingStats()
        self.exc = RunCollector(dt)
        self.welch = WelchAccumulator(rate, _pow2(opts.welch_segment_s * rate))
        self.blocks = BlockSeries()
        # a run folder's layers: the wind summary's accumulator, centred on the run's set point
        self.layer = (TensionByKey(layer_center_g, average_rows(rate)) if layer_center_g is not None
                      else GroupedStats(set_point))
        self.phase = GroupedStats(set_point)
        self.hires_n = int(round(opts.hires_s * rate))
        self.hires: list[np.ndarray] = []
        self.hires_len = 0
        self.hires_start = None
        self.hires_done = False
        self.cur: list[np.ndarray] = []
        self.cur_len = 0
        self.cur_start = None
        self._last_usable = False
        self.plot_n = int(round(opts.plot_s * rate))
        self.plot_t: list[np.ndarray] = []
        self.plot_x: list[np.ndarray] = []
        self.plot_len = 0

    def collect_hires(self, x: np.ndarray, usable: np.ndarray, breaks: np.ndarray, t: np.ndarray) -> None:
        """Keep the first clean stretch (usable, no timing break) of ``hires_n`` samples, or
        the longest one if the record has none that long."""
        if self.hires_done:
            return
        n = x.size
        prev_u = np.concatenate(([self._last_usable], usable[:-1]))
        nxt_u = np.concatenate((usable[1:] & ~breaks[1:], [True]))
        starts = np.flatnonzero(usable & (~prev_u | breaks))
        ends = np.flatnonzero(usable & ~nxt_u)
        ends = np.concatenate((ends, [n - 1])) if usable[-1] else ends
        self._last_usable = bool(usable[-1])
        pieces = []
        if usable[0] and not (starts.size and starts[0] == 0):  # continues the current stretch
            pieces.append((0, int(ends[0]), False))
            ends = ends[1:]
        pieces += [(int(a), int(e), True) for a, e in zip(starts, ends)]
        for a, e, new in pieces:
            if new:
                self._close_stretch()
            if not self.cur:
                self.cur_start = float(t[a])
            take = min(e - a + 1, self.hires_n - self.cur_len)
            self.cur.append(x[a : a + take])
            self.cur_len += take
            if self.cur_len >= self.hires_n:
                self._close_stretch()
                self.hires_done = True
                return

    def _close_stretch(self) -> None:
        if self.cur_len > self.hires_len:
            self.hires, self.hires_len, self.hires_start = self.cur, self.cur_len, self.cur_start
        self.cur, self.cur_len, self.cur_start = [], 0, None


def _phase_codes(shaft_block: np.ndarray, t_block: np.ndarray, prev: list, accel_thr: float,
                 jog_zone: tuple[float, float] | None) -> np.ndarray:
    """Phase code per block from the block-mean shaft angle (backward differences)."""
    th = np.concatenate((prev[0], shaft_block))
    tt = np.concatenate((prev[1], t_block))
    speed = np.full(th.size, np.nan)
    speed[1:] = np.diff(th) / np.diff(tt)
    if prev[2].size:
        speed[0] = prev[2][-1]
    accel = np.full(th.size, 0.0)
    accel[1:] = np.diff(speed) / np.diff(tt)
    k = prev[0].size
    sp, ac = speed[k:], accel[k:]
    code = np.full(sp.size, PHASES.index("winding"), dtype=np.int64)
    if jog_zone is not None:
        o = shaft_block % 360.0
        a, b = jog_zone
        inside = (o >= a) & (o <= b) if a <= b else (o >= a) | (o <= b)
        code[inside] = PHASES.index("jog zone")
    code[np.abs(np.nan_to_num(ac)) > accel_thr] = PHASES.index("acceleration")
    code[np.abs(np.nan_to_num(sp, nan=0.0)) < 1.0] = PHASES.index("stopped")
    prev[0], prev[1], prev[2] = th[-1:], tt[-1:], sp[-1:] if sp.size else prev[2]
    return code


def analyze(record: Record, options: AnalysisOptions | None = None,
            progress: Callable[[int], Any] | None = None) -> RecordAnalysis:
    """Analyse ``record`` in one pass (see the module notes).

    ``progress(n)`` is called with the samples done after each chunk.
    """
    from fogwind.errors import InputError

    opts = options or AnalysisOptions()
    info = record.info
    rate = info.sample_rate_hz
    m = block_size(opts.block_s, rate)
    timing = TimingMonitor(rate)
    blocker = Blocker(m)
    channels: dict[str, _Channel] = {}
    set_point = opts.set_point_g if opts.set_point_g is not None else info.set_point_g
    sp_source = "option" if opts.set_point_g is not None else (
        (info.set_point_source or "record") if info.set_point_g is not None else "")
    jog = info.parameters.get("jog_zone_deg") if info.parameters else None
    jog_zone = (float(jog[0]), float(jog[1])) if jog else None
    have_shaft = "shaft_deg" in info.aux
    prev_phase = [np.zeros(0), np.zeros(0), np.zeros(0)]
    shaft_blocks: list[np.ndarray] = []
    states: dict[str, list] = {}
    layers: dict[int, list[float]] = {}
    last_state: dict[str, int] = {}
    n_total = 0
    t_first = t_last = None
    from fogwind import limits

    max_samples = limits.limit("daq_samples")

    for chunk in record.chunks():
        n = len(chunk)
        if n == 0:
            continue
        t = np.asarray(chunk.t_s, dtype=np.float64)
        if n_total + n > max_samples:
            raise InputError(f"{info.source}: more than {max_samples:.0f} samples, above the limit daq_samples "
                             f"({limits.LIMITS['daq_samples'].bounds}); analyse it in parts")
        for name, x in chunk.channels.items():   # before any sum: 1e308 would overflow them
            _refuse_out_of_range(info.source, name, x, chunk.usable(name), chunk.start)
        if set_point is None:
            finite = np.concatenate([v[chunk.usable(k)] for k, v in chunk.channels.items()])
            if finite.size == 0:
                continue
            set_point = round(float(np.median(finite)), 2)
            sp_source = "median of the first chunk (no set point given)"
        if not channels:
            channels = {name: _Channel(name, rate, m, opts, set_point, info.layer_centers_g.get(name))
                        for name in chunk.channels}
        breaks = timing.update(t, chunk.start)
        t_first = float(t[0]) if t_first is None else t_first
        t_last = float(t[-1])
        n_total += n
        for name, ch in channels.items():
            x = chunk.channels[name]
            usable = chunk.usable(name)
            ch.quality.update(x, chunk.saturated.get(name), chunk.excluded.get(name), t, chunk.start)
            xu = x[usable]
            ch.raw.update(xu)
            dev = x - set_point
            ch.exc.update(usable & (np.abs(dev) > opts.band_g), t, chunk.start, np.where(usable, dev, 0.0))
            ch.welch.update(x, usable, breaks)
            ch.collect_hires(x, usable, breaks, t)
            if ch.plot_len < ch.plot_n:  # raw samples for figures, from the channel's first usable one
                i0 = 0 if ch.plot_len else (int(np.argmax(usable)) if usable.any() else n)
                k = min(n - i0, ch.plot_n - ch.plot_len)
                if k > 0:
                    ch.plot_t.append(t[i0 : i0 + k])
                    ch.plot_x.append(np.where(usable[i0 : i0 + k], x[i0 : i0 + k], np.nan))
                    ch.plot_len += k
            if "layer" in chunk.aux and name in chunk.layer_samples:
                ch.layer.add(chunk.aux["layer"], np.where(chunk.layer_samples[name], x, np.nan))
            elif "layer" in chunk.aux:
                ch.layer.update(chunk.aux["layer"][usable], xu)
        if "layer" in chunk.aux:
            lay = chunk.aux["layer"]
            change = np.flatnonzero(np.diff(np.concatenate(([lay[0] - 1 if not layers else list(layers)[-1]], lay))) != 0)
            for i in change:
                layers.setdefault(int(lay[i]), [float(t[i]), float(t[i])])
            for lv in np.unique(lay):
                layers[int(lv)][1] = float(t[lay == lv][-1])
        for col in ("state_a", "state_b"):
            if col in chunk.aux:
                s = chunk.aux[col].astype(np.int64)
                prev = last_state.get(col)
                d = np.flatnonzero(np.diff(np.concatenate(([s[0] - 1 if prev is None else prev], s))) != 0)
                for i in d:
                    states.setdefault(col, []).append((float(t[i]), int(s[i])))
                last_state[col] = int(s[-1])
        # block-level analysis
        arrays = {"t": t, "breaks": breaks}
        for name in channels:
            arrays[name] = chunk.channels[name]
            arrays[name + "/ok"] = chunk.usable(name)
        if have_shaft:
            arrays["shaft"] = np.asarray(chunk.aux["shaft_deg"], dtype=np.float64)
        b = blocker.push(arrays)
        if b["t"].shape[0]:
            phase = None
            if have_shaft:
                sh = b["shaft"].mean(axis=1)
                shaft_blocks.append(sh)
                phase = _phase_codes(sh, b["t"].mean(axis=1), prev_phase, opts.accel_threshold_dps2, jog_zone)
            for name, ch in channels.items():
                ch.blocks.update(b["t"], b[name], b[name + "/ok"], b["breaks"])
                if phase is not None:
                    ok = b[name + "/ok"]
                    ch.phase.update(np.repeat(phase, m)[ok.ravel()], b[name].ravel()[ok.ravel()])
        if progress is not None:
            progress(n_total)

    if n_total == 0 or not channels:
        raise InputError(f"{info.source}: no samples to analyse" + (f" ({'; '.join(info.notes)})" if info.notes else ""))
    shaft_all = np.concatenate(shaft_blocks) if shaft_blocks else None
    results = []
    for name, ch in channels.items():
        ch.exc.finish()
        ch._close_stretch()
        bt, bmean, bstd, bvalid = ch.blocks.arrays()
        avg = StreamingStats()
        avg.update(bmean[bvalid])
        exc_avg = RunCollector(opts.block_s)
        exc_avg.update(bvalid & (np.abs(bmean - set_point) > opts.band_g), bt, 0, np.nan_to_num(bmean - set_point))
        exc_avg.finish()
        spectrum = None
        hires = None
        if ch.hires_len >= 64:
            spectrum = amplitude_spectrum(np.concatenate(ch.hires), rate, start_s=ch.hires_start,
                                          peak_factor=opts.peak_factor, max_peaks=opts.max_peaks)
            label_peaks(spectrum.peaks, opts.lines, opts.label_tolerance_hz)
            hires = spectrum.to_json()
        wpeaks = label_peaks(ch.welch.peaks(factor=opts.peak_factor, max_peaks=opts.max_peaks), opts.lines,
                             max(opts.label_tolerance_hz, 2 * rate / ch.welch.nperseg))
        welch = {"segment_samples": ch.welch.nperseg, "resolution_hz": rate / ch.welch.nperseg,
                 "segments": ch.welch.segments, "skipped_segments": ch.welch.skipped,
                 "peaks": [p.to_json() for p in wpeaks]}
        events = find_events(bt, bmean, bstd, set_point, shaft_deg=shaft_all,
                             accel_threshold_dps2=opts.accel_threshold_dps2) if bvalid.any() else []
        results.append(ChannelAnalysis(
            name=name,
            quality=ch.quality.to_json(),
            raw=ch.raw.to_json(),
            averaged=avg.to_json(),
            blocks_valid=int(bvalid.sum()),
            blocks_invalid=int((~bvalid).sum()),
            excursions_raw=ch.exc.to_json(),
            excursions_averaged=exc_avg.to_json(),
            welch=welch,
            hires=hires,
            events=events,
            per_layer=ch.layer.result(),
            per_phase={PHASES[k]: v for k, v in ch.phase.result().items()},
            block_t=bt, block_mean=bmean,
            plot_t=np.concatenate(ch.plot_t) if ch.plot_t else np.zeros(0),
            plot_x=np.concatenate(ch.plot_x) if ch.plot_x else np.zeros(0),
            welch_f=ch.welch.freq_hz, welch_psd=ch.welch.psd(), spectrum=spectrum,
        ))
    timeline = []
    for col, changes in states.items():
        for k, (t0, code) in enumerate(changes):
            t1 = changes[k + 1][0] if k + 1 < len(changes) else t_last
            timeline.append({"unit": col[-1].upper(), "state": _state_name(record, code), "start_s": t0, "end_s": t1})
    logged: dict[str, int] = {}
    if info.kind == "run":
        for ev in record.reader.events():
            logged[ev["kind"]] = logged.get(ev["kind"], 0) + 1
    return RecordAnalysis(
        info=info, options=opts, samples=n_total, duration_s=(t_last - t_first) + 1.0 / rate,
        set_point_g=float(set_point), set_point_source=sp_source, timing=timing.to_json(), channels=results,
        state_timeline=timeline,
        layers=[{"layer": k, "start_s": v[0], "end_s": v[1]} for k, v in sorted(layers.items())],
        logged_events=logged,
    )


def _refuse_out_of_range(source: str, name: str, x: np.ndarray, usable: np.ndarray, start: int) -> None:
    """One line naming the first sample beyond the limit ``tension_value_g`` (a DAQ file of 1e308
    would otherwise overflow every sum of squares and report nonsense)."""
    from fogwind import limits
    from fogwind.errors import InputError

    top = limits.limit("tension_value_g")
    bad = usable & (np.abs(np.where(usable, x, 0.0)) > top)
    if bad.any():
        i = int(np.argmax(bad))
        raise InputError(f"{source}: {name}: sample {start + i + 1} is {x[i]:g} g, "
                         + limits.LIMITS["tension_value_g"].message(f"|{x[i]:g}|").split(", ", 1)[1])


def _state_name(record: Record, code: int) -> str:
    reader = getattr(record, "reader", None)
    return reader.state_name(code) if reader is not None else str(code)

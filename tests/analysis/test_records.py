"""Reading DAQ CSV exports and run folders; quality defects found and located;
the streaming path against the in-memory path on the same data."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from fogwind.analysis.analyze import AnalysisOptions, analyze
from fogwind.analysis.calibration import CountsCalibration
from fogwind.analysis.daq_csv import DaqCsvRecord
from fogwind.analysis.inmemory import analyze_in_memory
from fogwind.analysis.record_files import open_record
from fogwind.analysis.runs import RunCollector

from .conftest import FS, tones


def test_streaming_equals_in_memory_on_the_same_file(write_csv):
    t, x = tones(duration_s=60.0, noise_g=0.5, seed=4)
    x = np.round(x, 4)
    path = write_csv("a.csv", {"t_s": np.round(t, 4), "tension_g": x}, comments={"set_point_g": 6})
    rec = DaqCsvRecord(path, block_size=1 << 14)  # ~ 1000 rows per chunk: many chunk boundaries
    a = analyze(rec)
    ch = a.channels[0]
    ref = analyze_in_memory(x, FS, 6.0, nperseg=ch.welch["segment_samples"])
    assert ch.raw["n"] == ref["n"] == x.size
    assert ch.raw["mean_g"] == pytest.approx(ref["mean_g"], rel=1e-12)
    assert ch.raw["std_g"] == pytest.approx(ref["std_g"], rel=1e-10)
    for k, v in ref["percentiles_g"].items():
        assert abs(ch.raw["percentiles_g"][k] - v) <= 5e-4  # histogram bin 0.5 mg
    assert ch.blocks_valid == ref["blocks"]
    assert ch.averaged["std_g"] == pytest.approx(ref["avg_std_g"], rel=1e-10)
    assert ch.excursions_raw["count"] == ref["excursions_raw"]
    assert ch.excursions_raw["samples"] == ref["excursion_samples_raw"]
    assert ch.excursions_averaged["count"] == ref["excursions_averaged"]
    np.testing.assert_allclose(ch.welch_psd, ref["welch_psd"], rtol=1e-8)
    assert a.timing["uniform"]


def test_block_averages_known_values():
    from fogwind.analysis.averaging import BlockSeries, Blocker

    x = np.repeat(np.arange(8, dtype=float), 25)  # block k is constant k
    x[30] = np.nan  # spoils block 1
    blk = Blocker(25)
    series = BlockSeries()
    for part in np.array_split(np.arange(x.size), 7):  # arbitrary chunking
        b = blk.push({"t": part / FS, "x": x[part], "ok": np.isfinite(x[part]), "br": np.zeros(part.size, bool)})
        series.update(b["t"], b["x"], b["ok"], b["br"])
    t, mean, std, valid = series.arrays()
    assert valid.tolist() == [True, False] + [True] * 6
    np.testing.assert_array_equal(mean[valid], [0, 2, 3, 4, 5, 6, 7])
    np.testing.assert_allclose(std[valid], 0.0, atol=1e-12)
    np.testing.assert_allclose(t[0], 12 / FS)


def test_excursions_counted_with_duration_and_where(write_csv):
    t = np.arange(5000) / FS
    x = np.full(t.size, 6.0)
    x[1000:1050] = 7.5  # 0.1 s above
    x[2000:2005] = 4.2  # 10 ms below (too short to move the 50 ms average outside)
    x[4000:4250] = 8.0  # 0.5 s above
    path = write_csv("e.csv", {"t_s": t, "tension_g": x}, comments={"set_point_g": 6})
    ch = analyze(open_record(path)).channels[0]
    e = ch.excursions_raw
    assert e["count"] == 3 and e["samples"] == 305
    assert e["duration_s"] == pytest.approx(305 / FS)
    assert [(r["start_s"], r["samples"]) for r in e["first"]] == [(2.0, 50), (4.0, 5), (8.0, 250)]
    assert e["largest"][0]["peak"] == pytest.approx(2.0)
    assert ch.excursions_averaged["count"] == 2


@settings(max_examples=60, deadline=None)
@given(mask=st.lists(st.booleans(), min_size=1, max_size=200), cuts=st.lists(st.integers(0, 200), max_size=6))
def test_run_collector_is_independent_of_chunking(mask, cuts):
    m = np.array(mask)
    t = np.arange(m.size) * 0.1
    v = np.sin(np.arange(m.size))
    whole = RunCollector(0.1, keep=1000).__class__(0.1, keep=1000)
    whole.update(m, t, 0, v)
    whole.finish()
    pieces = RunCollector(0.1, keep=1000)
    bounds = sorted({0, m.size, *[c for c in cuts if c < m.size]})
    for a, b in zip(bounds[:-1], bounds[1:]):
        pieces.update(m[a:b], t[a:b], a, v[a:b])
    pieces.finish()
    edges = np.diff(np.concatenate(([0], m.astype(int), [0])))
    assert whole.count == pieces.count == int((edges == 1).sum())
    assert [(r.start_row, r.n, round(r.peak, 12)) for r in pieces.first] == \
        [(r.start_row, r.n, round(r.peak, 12)) for r in whole.first]


def test_counts_calibration_and_saturation_located(write_csv):
    cal = CountsCalibration(gain_g_per_count=0.001, offset_counts=32768)
    t, x = tones(duration_s=4.0)
    counts = cal.to_counts(x)
    counts[500:520] = 65535  # saturated high: 20 samples at 1.0 s
    counts[1500] = 0
    path = write_csv("c.csv", {"adc_counts": counts})
    rec = open_record(path, sample_rate_hz=500, gain_g_per_count=0.001, offset_counts=32768)
    a = analyze(rec)
    ch = a.channels[0]
    sat = ch.quality["saturated"]
    assert sat["samples"] == 21 and sat["count"] == 2
    assert sat["first"][0]["start_s"] == pytest.approx(1.0) and sat["first"][0]["samples"] == 20
    ok = np.ones(x.size, bool)
    ok[500:520] = ok[1500] = False
    assert ch.raw["n"] == ok.sum()
    assert ch.raw["mean_g"] == pytest.approx(cal.to_grams(counts[ok]).mean(), rel=1e-12)
    assert ch.blocks_invalid == 2  # the saturated samples are never averaged in


def test_nan_gaps_and_jitter_reported(write_csv):
    t, x = tones(duration_s=4.0)
    x[100:103] = np.nan
    t = t.copy()
    t[1000:] += 0.1  # a 0.1 s gap after row 999: 50 missing samples
    t[1500] += 0.0005  # one sample 0.5 ms late: two irregular intervals
    path = write_csv("g.csv", {"time": t, "tension_g": x})
    a = analyze(open_record(path))
    tm = a.timing
    assert not tm["uniform"]
    assert tm["gaps"] == 1 and tm["missing_samples"] == 50
    assert tm["gaps_first"][0]["after_s"] == pytest.approx(999 / FS)
    assert tm["irregular_intervals"] == 2
    q = a.channels[0].quality["nan"]
    assert q["samples"] == 3 and q["first"][0]["start_row"] == 100
    assert a.channels[0].raw["n"] == x.size - 3


def test_two_channels_and_rate_without_time_column(write_csv):
    _, xa = tones(duration_s=2.0, seed=1)
    _, xb = tones(duration_s=2.0, seed=2, mean=4.0)
    path = write_csv("two.csv", {"tension_a_g": xa, "tension_b_g": xb})
    a = analyze(open_record(path, sample_rate_hz=500, set_point_g=5.0))
    assert [c.name for c in a.channels] == ["tension_a_g", "tension_b_g"]
    assert a.channels[1].raw["mean_g"] == pytest.approx(xb.mean())
    assert a.duration_s == pytest.approx(2.0)


@settings(max_examples=40, deadline=None)
@given(values=st.lists(st.floats(-50, 50, allow_nan=False), min_size=1, max_size=400),
       cuts=st.lists(st.integers(0, 400), max_size=8))
def test_streaming_stats_and_blocks_do_not_depend_on_chunking(values, cuts):
    from fogwind.analysis.averaging import BlockSeries, Blocker
    from fogwind.analysis.statistics import StreamingStats

    x = np.array(values)
    bounds = sorted({0, x.size, *[c for c in cuts if c < x.size]})
    stats, blk, series = StreamingStats(), Blocker(7), BlockSeries()
    for a, b in zip(bounds[:-1], bounds[1:]):
        stats.update(x[a:b])
        part = blk.push({"t": np.arange(a, b) * 0.002, "x": x[a:b], "ok": np.ones(b - a, bool), "br": np.zeros(b - a, bool)})
        series.update(part["t"], part["x"], part["ok"], part["br"])
    assert stats.n == x.size
    assert stats.mean == pytest.approx(x.mean(), abs=1e-9)
    assert stats.std == pytest.approx(x.std(), abs=1e-7)
    assert abs(stats.percentile(50) - np.percentile(x, 50, method="inverted_cdf")) <= stats.res
    _, mean, _, valid = series.arrays()
    nb = x.size // 7
    np.testing.assert_allclose(mean, x[: nb * 7].reshape(nb, 7).mean(axis=1), atol=1e-9)
    assert valid.all()

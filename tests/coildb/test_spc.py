"""The SPC view: an individuals / moving-range chart per machine, limits from the data with the
standard constants, a coil outside them flagged; the PNG and the JSON of ``fogwind coils spc``."""

from __future__ import annotations

import numpy as np
import pytest

from fogwind.coildb.location import resolve
from fogwind.coildb.spc import D2, D4, E2, charts, control_chart
from fogwind.coildb.store import CoilStore
from tests.coildb.rows import coil_row

MU, SIGMA = 0.35, 0.02   # a process's mean and short-term sigma [g]: the 50 ms std of a coil


def test_the_constants_are_the_published_ones_for_moving_ranges_of_two():
    # the range of two standard normal draws is sqrt(2)|Z|: its mean d2 = 2 / sqrt(pi), its standard
    # deviation d3 = sqrt(2 - 4 / pi); D4 = 1 + 3 d3 / d2 (the tables round to 3 decimals)
    d2, d3 = 2 / np.sqrt(np.pi), np.sqrt(2 - 4 / np.pi)
    assert D2 == pytest.approx(d2, abs=5e-4)
    assert D4 == pytest.approx(1 + 3 * d3 / d2, abs=1e-3)
    assert E2 == pytest.approx(2.660, abs=5e-4)


def test_limits_are_the_mean_plus_minus_e2_mrbar_and_estimate_the_known_process():
    n = 2000
    x = np.random.default_rng(7).normal(MU, SIGMA, n)
    c = control_chart(x.tolist())
    mr_bar = np.mean(np.abs(np.diff(x)))   # computed here by hand, not by the module
    assert c.center == pytest.approx(x.mean()) and c.mr_center == pytest.approx(mr_bar)
    assert (c.ucl, c.lcl) == (pytest.approx(x.mean() + 2.660 * mr_bar, rel=1e-4),
                              pytest.approx(x.mean() - 2.660 * mr_bar, rel=1e-4))
    assert c.mr_ucl == pytest.approx(3.267 * mr_bar)
    # the process is known: 2000 coils put its mean within 4 standard errors and MRbar / d2 within 10 %
    # of sigma (its relative standard error is about 2 % here), so the UCL near mu + 3 sigma
    assert abs(c.center - MU) < 4 * SIGMA / np.sqrt(n)
    assert c.sigma == pytest.approx(SIGMA, rel=0.10)
    assert c.ucl == pytest.approx(MU + 3 * SIGMA, abs=0.3 * SIGMA + 4 * SIGMA / np.sqrt(n))
    assert sum(c.outside) <= 20   # 3-sigma limits: 0.27 % of an in-control process, about 5 coils in 2000


def test_a_coil_outside_the_limits_is_flagged_and_only_it():
    x = np.random.default_rng(3).normal(MU, SIGMA, 60)
    x = np.clip(x, MU - 2.5 * SIGMA, MU + 2.5 * SIGMA)   # an in-control run, then one shifted coil
    x[41] = MU + 6 * SIGMA
    c = control_chart(x.tolist(), ids=list(range(101, 161)))
    assert c.flagged() == [142]
    assert c.outside[41] and x[41] > c.ucl
    assert c.mr_outside[40] and c.mr_outside[41]   # the jump up and back down are both out of the MR limit


def test_one_coil_has_a_centre_but_no_limits():
    c = control_chart([0.4])
    assert (c.center, c.ucl, c.lcl, c.sigma, c.outside) == (0.4, None, None, None, [False])


def test_each_machine_gets_its_own_chart_from_its_own_coils(tmp_path):
    rows = [dict(coil_row(k, machine="twin@a" if k < 30 else "opcua://10.0.0.5:4840"), id=k) for k in range(60)]
    for r in rows:
        r["avg_std_g_max"] = (0.30 if r["machine"] == "twin@a" else 0.50) + 0.01 * (r["id"] % 3)
    rows[5]["avg_std_g_max"] = None   # a coil without the figure (killed before its summary) is left out
    a, b = sorted(charts(rows, "avg_std_g_max"), key=lambda c: c.machine != "twin@a")
    assert (a.machine, len(a.values), b.machine, len(b.values)) == ("twin@a", 29, "opcua://10.0.0.5:4840", 30)
    assert a.center == pytest.approx(np.mean([r["avg_std_g_max"] for r in rows[:30] if r["avg_std_g_max"]]))
    assert b.center == pytest.approx(0.51)


def test_the_cli_draws_the_png_and_reports_the_flagged_coil(cli, tmp_path):
    url = f"sqlite:///{tmp_path / 'coils.sqlite'}"
    store = CoilStore.open(resolve(url))
    x = np.clip(np.random.default_rng(5).normal(MU, SIGMA, 30), MU - 2.5 * SIGMA, MU + 2.5 * SIGMA)
    x[20] = MU + 8 * SIGMA
    ids = [store.record(coil_row(k, avg_std_g_max=float(v))) for k, v in enumerate(x)]
    out = tmp_path / "chart.png"
    r = cli("coils", "spc", "--db", url, "--out", out)
    assert r.code == 0, r.err
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert f"outside the limits: {ids[20]}" in r.out and f"chart: {out}" in r.out
    (chart,) = cli("coils", "spc", "--db", url, "--json").json()
    assert chart["flagged"] == [ids[20]] and chart["n"] == 30 and chart["unit"] == "g"
    assert chart["ucl"] == pytest.approx(x.mean() + E2 * np.mean(np.abs(np.diff(x))))
    bad = cli("coils", "spc", "--db", url, "--figure", "colour")
    assert bad.code == 2 and "--figure 'colour': choose one of mean_g" in bad.err

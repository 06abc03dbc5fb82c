"""What the yield and sweep reports show: which coils failed which limit, limits with units, a 2-D
sweep drawn as its grid, no page wider than the window (constructed rows: no engine run)."""

from __future__ import annotations

import pytest

from fogwind.production import results
from fogwind.production.limits import YieldLimits

LIMITS = YieldLimits(max_defects=0, max_avg_std_g=0.45)


def _row(run: int, defects: int, avg: float, design: str = "") -> dict:
    row = {"run": run, "design": design, "defects": defects, "layer_level": [1, 2], "layer_std_g": [1.5, 1.5],
           "layer_avg_std_g": [0.3, avg], "shupe_worst_dph": 0.1, "shupe_radial_dph": 0.1, "shupe_axial_dph": 0.0,
           "shupe_one_sided_dph": 0.0, "diverged": False, "std_g_max": 1.5, "std_g_mean": 1.5,
           "avg_std_g_max": max(0.3, avg), "avg_std_g_mean": (0.3 + avg) / 2, "turns": 30,
           **{f"defects_{k}": 0 for k in results.DEFECT_KINDS}}
    row.update(LIMITS.check(row))
    return row


ROWS = [_row(0, 0, 0.40), _row(1, 2, 0.40), _row(2, 0, 0.52), _row(3, 1, 0.61)]


def test_the_report_names_the_coils_that_failed_each_limit_with_the_value_and_unit():
    group = results.summarize_group(ROWS, LIMITS)
    assert group["failures"] == {"max_defects": 2, "max_avg_std_g": 2}
    assert group["failed_coils"]["max_avg_std_g"] == [{"run": 2, "value": 0.52}, {"run": 3, "value": 0.61}]
    page = results.failures_html(group, LIMITS.given())
    assert "run 2 (0.52 g), run 3 (0.61 g)" in page and "run 1 (2), run 3 (1)" in page
    assert "{" not in page   # no raw dicts
    assert results.failures_text(group["failures"]) == "max_defects 2, max_avg_std_g 2"


def test_limits_carry_their_unit_in_legends():
    assert results.limit_label("max_avg_std_g", 0.45) == "limit max_avg_std_g = 0.45 g"
    assert results.limit_label("max_shupe_dph", 0.1) == "limit max_shupe_dph = 0.1 deg/h per 1 K/min"
    assert results.limit_label("max_defects", 0) == "limit max_defects = 0"


def _sweep_summary() -> dict:
    designs = []
    for t in (4.0, 6.0):
        for v in (45.0, 90.0):
            name = f"tension_g={t:g} speed_dps={v:g}"
            rows = [_row(k, 0, 0.3 + 0.002 * v, name) for k in range(3)]
            designs.append({"design": name, "parameters": {"tension_g": t, "speed_dps": v},
                            **results.summarize_group(rows, LIMITS)})
    return {"command": "sweep", "spec_name": "c", "runs_per_design": 3, "limits": LIMITS.given(), "designs": designs}


def test_a_2d_sweep_is_drawn_as_its_grid(tmp_path, monkeypatch):
    summary = _sweep_summary()
    assert results.sweep_axes(summary) == {"tension_g": [4.0, 6.0], "speed_dps": [45.0, 90.0]}
    drawn = []
    monkeypatch.setattr(results, "plot_sweep_points", lambda *a: drawn.append("points"))
    path = results.plot_sweep(summary, LIMITS, tmp_path / "grid.png")
    assert drawn == [] and path.stat().st_size > 10_000
    one_axis = {**summary, "designs": summary["designs"][:2]}   # one tension: not a grid
    results.plot_sweep(one_axis, LIMITS, tmp_path / "points.png")
    assert drawn == ["points"]


def test_the_report_has_no_pre_block_and_no_raw_json():
    summary = {**_sweep_summary(), "machine": "shipped", "where": "in-process", "files": {"table": "x"}}
    page = results.report_html(summary, "summary.png", "first thing left out\nsecond thing left out")
    assert "<pre>" not in page and "<li>second thing left out</li>" in page
    assert '{"' not in page


@pytest.mark.parametrize("limit", ["min_tension_g", "max_splices"])
def test_a_limit_the_fast_path_cannot_judge_is_refused(tmp_path, limit):
    from fogwind.errors import InputError
    from fogwind.production.limits import load_limits

    path = tmp_path / "limits.toml"
    path.write_text(f"[limits]\n{limit} = 1\n")
    with pytest.raises(InputError, match=f"{limit}: the fast path does not measure it"):
        load_limits(path, {})

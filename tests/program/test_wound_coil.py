"""One wound coil per run folder: `fogwind wind` and `fogwind report RUN` draw the same cross-section.

Both entry points go through :func:`fogwind.program.wound_coil.of_run_folder`; these
tests wind the small coil on the twin, then read its run folder (whole, and cut
short as a killed run leaves it) through both.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pyarrow.parquet as pq
import pytest

pytest.importorskip("fogwind.machine.twin")

from fogwind.program.summary import summarize  # noqa: E402
from fogwind.runlog import RunReader  # noqa: E402

SMALL_SPEC = Path(__file__).parent / "data" / "small_quadrupole.toml"  # ABBA, 8/7/8/7 turns
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture
def fixed_run(cli, tmp_path, monkeypatch):
    """The small coil wound with fixed pitch on fat fiber (seed 4): a run folder with defects."""
    monkeypatch.chdir(tmp_path)
    text = SMALL_SPEC.read_text().replace("layers = 4", 'layers = 4\n\n[placement]\nstrategy = "fixed"\nseed = 4')
    Path("fixed.toml").write_text(text)
    assert cli("program", "fixed.toml", "--out", "fixed.wind").code == 0
    res = cli("wind", "fixed.wind", "--out", "run", "--json", "--no-dry-run")
    assert res.code == 0, res.err
    return res.json()


def test_wind_and_report_give_the_same_wound_coil(cli, fixed_run):
    wound = fixed_run["coil"]
    assert wound["defects_total"] > 0 and wound["turns"] > 0 and wound["complete"]  # a coil worth comparing
    assert wound["layers_wound"] == [1, 2, 3, 4] and wound["layer_interrupted"] is None and wound["note"] is None
    res = cli("report", "run", "--out", "rep", "--json")
    assert res.code == 0, res.err
    reported = res.json()["cross_section"]
    assert reported == wound  # every key: turns, defects (kind, layer, turn, where), layers, file name
    assert Path("run", wound["cross_section"]).read_bytes()[:8] == PNG
    assert Path("rep", reported["cross_section"]).read_bytes()[:8] == PNG
    text = cli("report", "run", "--out", "rep2")
    assert text.code == 0 and f"{wound['defects_total']} defects" in text.out and "rep2/cross_section.png" in text.out


def _kill_during_layer(src: Path, dst: Path, layer: int) -> None:
    """``dst``: ``src`` as a killed run leaves it while winding ``layer``: no outcome in run.json,
    events up to a few after that layer's command (the last one torn), no signal part after it."""
    shutil.copytree(src, dst)
    meta = json.loads((dst / "run.json").read_text())
    meta["outcome"] = None
    (dst / "run.json").write_text(json.dumps(meta))
    lines = (dst / "events.jsonl").read_text().splitlines()
    at = next(i for i, line in enumerate(lines)
              if '"command": "layer"' in line and json.loads(line)["params"]["index"] == layer)
    t_cut = json.loads(lines[at])["t_s"]
    kept = lines[:at + 1] + [line for line in lines[at + 1:at + 4] if '"program.' not in line]
    (dst / "events.jsonl").write_text("\n".join(kept) + "\n" + lines[at + 4][: len(lines[at + 4]) // 2])
    for part in sorted((dst / "signals").glob("part-*.parquet")):
        if pq.read_table(part, columns=["t_s"]).column("t_s")[0].as_py() > t_cut:
            part.unlink()
    assert RunReader(dst).truncated


def test_a_truncated_run_folder_draws_only_what_was_wound_and_says_so(cli, fixed_run):
    _kill_during_layer(Path("run"), Path("killed"), layer=4)
    via_wind = summarize("killed", coil_folder="killed")["coil"]  # what fogwind wind's summary computes
    res = cli("report", "killed", "--out", "rep", "--json")
    assert res.code == 0, res.err
    via_report = res.json()["cross_section"]
    assert via_report["layers_wound"] == via_wind["layers_wound"] == [1, 2, 3]
    assert via_report["layer_interrupted"] == via_wind["layer_interrupted"] == 4
    assert not via_report["complete"] and via_report["plan_turns"] == 8 + 7 + 8
    assert via_report["turns"] == via_wind["turns"] and via_report["defects_total"] == via_wind["defects_total"]
    full = fixed_run["coil"]
    assert via_report["turns"] < full["turns"]
    wound_defects = [d for d in full["defects"] if d["layer"] <= 3]
    assert wound_defects and via_report["defects"] == wound_defects  # the same turns, placed alike
    for note in (via_report["note"], via_wind["note"]):
        assert note.startswith("run folder truncated (") and "run.json has no outcome" in note
        assert "torn last event line" in note
        assert "drawn only the 3 of 4 planned layers the run completed (1-3)" in note
        assert "layer 4 was started but not completed: not drawn" in note
    assert Path("rep", via_report["cross_section"]).read_bytes()[:8] == PNG
    page = Path("rep/report.html").read_text()
    assert "layer 4 was started but not completed" in page and "in 3 of 4 layers" in page


def test_a_faulted_run_names_the_layer_the_fault_struck(cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    Path("small.toml").write_text(SMALL_SPEC.read_text())
    assert cli("program", "small.toml", "--out", "small.wind").code == 0
    res = cli("wind", "small.wind", "--out", "run", "--fault", "fiber_break@130", "--json", "--no-dry-run")
    assert res.code == 4, res.err
    coil = res.json()["coil"]
    struck = coil["layer_interrupted"]
    assert struck == len(coil["layers_wound"]) + 1 and not coil["complete"]
    assert f"layer {struck} was started but not completed" in coil["note"] and "truncated" not in coil["note"]
    assert cli("report", "run", "--out", "rep", "--json").json()["cross_section"] == coil


@pytest.fixture
def fat_run(cli, tmp_path, monkeypatch):
    """The small coil on fat fiber (+-10 %, seed 3: 177 um on average) with adaptive pitch: the
    camera finds room for 7 turns where the plan has 8, on layers 1 and 3."""
    monkeypatch.chdir(tmp_path)
    text = SMALL_SPEC.read_text().replace("lead_length_m = 0.5", "lead_length_m = 0.5\ndiameter_tolerance_pct = 10.0")
    text = text.replace("layers = 4", 'layers = 4\n\n[placement]\nstrategy = "adaptive"\nseed = 3')
    Path("fat.toml").write_text(text)
    assert cli("program", "fat.toml", "--out", "fat.wind").code == 0
    res = cli("wind", "fat.wind", "--out", "run", "--json", "--no-dry-run")
    assert res.code == 0, res.err
    return res.json()


def _twin_winds(run: Path) -> list[float]:
    """The turns of every ``wind`` the twin made (its own events), in order."""
    events = [json.loads(line) for line in (run / "events.jsonl").read_text().splitlines()]
    return [e["turns"] for e in events if e.get("kind") == "wind"]


def test_a_wind_that_places_fewer_turns_than_planned_winds_the_rest(cli, fat_run):
    coil = fat_run["coil"]
    program = [int(line.split("turns=")[1].split()[0]) for line in Path("fat.wind").read_text().splitlines()
               if line.startswith("layer ")]
    assert program == [8, 7, 8, 7] and coil["plan_turns"] == 30
    # the twin wound what the placement placed: 7 turns where the fat fiber left no room for the
    # 8th, then (A ends the coil) A's rest in a rest layer over layer 4
    assert _twin_winds(Path("run")) == [7.0, 7.0, 7.0, 7.0, 1.0]
    assert coil["turns"] == 29 and coil["complete"] and coil["defects_total"] == 0 and coil["note"] is None
    assert coil["rest_layers"] == [{"index": 5, "level": 5, "half": "A", "direction": "+x", "turns": 1,
                                    "planned_turns": 0, "radius_m": pytest.approx(0.04815407676649773),
                                    "after_index": 4}]
    # the summary's fiber accounting: wound, leads, what is left on each supply spool
    f = coil["fiber"]
    assert f["length_m"] == 10.2 and f["leads_m"] == {"end1": 0.5, "end2": 0.5}
    assert f["wound_m"] + 1.0 + sum(f["left_on_spools_m"].values()) == pytest.approx(10.2)
    one_turn = 2 * math.pi * 0.0481  # a turn of the rest layer
    assert f["left_on_spools_m"]["A"] < one_turn  # A wound its rest
    # B's last layer (3) is full and lies under A's: the turn B saved there stays on spool B
    assert one_turn < f["left_on_spools_m"]["B"] < 2 * one_turn
    summary = json.loads(Path("run/summary.json").read_text())
    assert summary["coil"]["fiber"] == f
    assert cli("report", "run", "--out", "rep", "--json").json()["cross_section"]["fiber"] == f
    text = cli("report", "run", "--out", "rep2").out
    assert "+ 1 rest layers" in text and "left on the spools: A 0.09 m, B 0.39 m" in text


def test_a_resumed_wind_goes_on_with_the_placements_turns(cli, fat_run):
    res = cli("wind", "fat.wind", "--out", "faulted", "--fault", "fiber_break@200", "--json", "--no-dry-run")
    assert res.code == 4, res.err
    res = cli("wind", "--resume", "faulted", "--json", "--no-dry-run")
    assert res.code == 0, res.err
    assert res.json()["coil"]["fiber"] == fat_run["coil"]["fiber"]
    winds = _twin_winds(Path("faulted"))
    assert winds[-2:] == [7.0, 1.0] and set(winds) == {7.0, 1.0}  # layer 4 and the rest, never the plan's 8

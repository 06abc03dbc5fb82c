"""The malformed-input corpus: programs, coil specs, scenarios, DAQ files, damaged run folders, CLI misuse.

Each :class:`Case` is a small set of files (written into an empty folder), the
``fogwind`` arguments to run there, the exit code expected and the names its one
error line must contain (the file, line:col, key or option at fault). The cases are
generated here from a few valid inputs and the ways each can be broken;
``tests/errors/test_corpus.py`` runs every one in-process (and a representative
subset as real subprocesses) under a time bound.

    .venv/bin/python tests/errors/make_corpus.py            # counts per category
    .venv/bin/python tests/errors/make_corpus.py --list     # every case: name, argv, expected
    .venv/bin/python tests/errors/make_corpus.py --write DIR  # each case as DIR/<name>/ (files + case.json)
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from dataclasses import asdict, dataclass, field
from pathlib import Path

#: build each damaged run folder from this (see test_corpus.run_folder)
RUN = "run"


@dataclass
class Case:
    """One malformed input. ``files``: relative path -> text (str) or bytes; ``sparse``: path ->
    size of a file made sparse (a huge file that costs nothing); ``run_folder``: relative path of
    a valid run folder to create first (then damaged by ``files`` / ``delete``)."""

    name: str
    category: str
    argv: list[str]
    code: int = 2
    names: list[str] = field(default_factory=list)
    files: dict[str, str | bytes] = field(default_factory=dict)
    sparse: dict[str, int] = field(default_factory=dict)
    run_folder: str | None = None
    delete: list[str] = field(default_factory=list)
    subprocess: bool = False   # also run as a real `python -m fogwind` process
    lines: int = 1             # error lines expected (the names are looked for in the last)


SPEC = """name = "small"
[fiber]
diameter_um = 200.0
length_m = 25.0
lead_length_m = 0.5
diameter_tolerance_pct = 0.0
[mandrel]
inner_diameter_mm = 30.0
width_mm = 4.02
flange_height_mm = 3.0
[winding]
pattern = "quadrupole"
"""

PROGRAM_HEAD = "spool radius=47.5 mm flange=5 mm\nspeed 30 dps\nset_tension A 6 g\n"
GOOD_LAYER = ("layer index=1 unit=A configuration=a direction=+1 turns=5 radius=47.6 mm "
              "s_start=0 m s_end=-1.5 m pitch=0.165 mm")

SCENARIO = 'conditions = "chapter4"\nduration = "2 s"\n'

DAQ_HEAD = "t_s,tension_g\n"


def _spec(replace: dict[str, str] | None = None, drop: str | None = None, add: str = "") -> str:
    lines = []
    for line in SPEC.splitlines():
        key = line.split("=", 1)[0].strip()
        if drop is not None and key == drop:
            continue
        if replace and key in replace:
            line = f"{key} = {replace[key]}"
        lines.append(line)
    return "\n".join(lines) + "\n" + add


def program_cases() -> list[Case]:
    """Malformed programs, each with one error, run through ``fogwind check``."""
    bad_lines = {
        # name: (program line, expected column, words the message must name)
        "syntax_value_missing": ("move x=", 8, ["syntax error", "expected a value"]),
        "syntax_paren": ("tension (A)", 9, ["syntax error", "'('"]),
        "syntax_equal": ("speed = 3", 7, ["syntax error", "'='"]),
        "syntax_char": ("home @", 6, ["unexpected character '@'"]),
        "syntax_char_semicolon": ("home;", 5, ["unexpected character ';'"]),
        "syntax_string_first": ('"home"', 1, ["syntax error"]),
        "syntax_ref_first": ("$unit", 1, ["syntax error"]),
        "syntax_call_nothing": ("call", 5, ["expected a name, a quoted string"]),
        "syntax_call_number": ("call 3", 6, ["syntax error"]),
        "syntax_unclosed_string": ('message "hello', 9, ["unexpected character"]),
        "syntax_end_alone": ("end", 1, ["'end' closes no block"]),
        "syntax_bad_number": ("dwell 1..2 s", 7, ["syntax error"]),
        "unknown_command": ("hom", 1, ["unknown command 'hom'", "did you mean 'home'"]),
        "unknown_command_far": ("frobnicate", 1, ["unknown command 'frobnicate'"]),
        "unknown_parameter": ("move q=3 mm", 6, ["unknown parameter 'q'", "x, y, z, a, b"]),
        "missing_parameter": ("tension A", 1, ["missing state", "usage"]),
        "too_many_values": ("home all x", 10, ["too many values"]),
        "given_twice": ("move x=1 mm x=2 mm", 13, ["x is given twice"]),
        "unit_missing": ("dwell 3", 7, ["without a unit"]),
        "unit_uppercase": ("speed 90 DPS", 7, ["'DPS'", "did you mean 'dps'"]),
        "unit_uppercase_attached": ("speed 90DPS", 7, ["'DPS'", "did you mean 'dps'"]),
        "unit_kg": ("set_tension A 8 kg", 15, ["'kg'", "force"]),
        "unit_MM": ("move x=10 MM", 8, ["'MM'", "did you mean 'mm'"]),
        "unit_MN": ("set_tension A 8 MN", 15, ["'MN'", "did you mean 'mN'"]),
        "unit_wrong_dimension": ("dwell 3 mm", 7, ["'mm'", "a length", "a time"]),
        "unit_on_integer": ("wind turns=3 mm direction=+1", 12, ["without a unit"]),
        "below_minimum": ("speed 0.5 dps", 7, ["below the minimum 1 dps"]),
        "above_maximum": ("speed 900 dps", 7, ["above the maximum 360 dps"]),
        "not_whole": ("clamp A ride=1.5", 14, ["whole number"]),
        "bad_choice": ("tension A active", 11, ["must be one of", "did you mean ACTIVE"]),
        "bad_unit_choice": ("tension C ACTIVE", 9, ["unit is C"]),
        "bad_direction": ("wind turns=2 direction=2", 24, ["must be one of -1, +1"]),
        "move_no_axis": ("move", 1, ["names no axis"]),
        "fault_not_unit": ("fault emergency_stop unit=A", 1, ["not a unit fault"]),
        "text_as_number": ("dwell fast", 7, ["must be a number"]),
        "number_as_text": ("message 3", 9, ["must be text"]),
        "ref_outside_block": ("tension $u ACTIVE", 9, ["$u is not defined here"]),
        "call_unknown_block": ("call swapp from=A to=B", 1, ["no block named 'swapp'", "did you mean 'swap'"]),
        "call_missing_arg": ("call swap from=A", 1, ["needs argument to"]),
        "call_unknown_arg": ("call swap from=A to=B via=C", 23, ["has no parameter 'via'"]),
        "call_missing_file": ('call "nowhere.wind"', 1, ["not found"]),
        "call_arg_twice": ("call park unit=A unit=B", 18, ["given twice"]),
        "exponent_overflow": ("dwell 1e999 s", 7, ["1e999", "not a finite number"]),
        "negative_time": ("dwell -1 s", 7, ["below the minimum"]),
    }
    cases = []
    for name, (line, col, words) in bad_lines.items():
        text = PROGRAM_HEAD + "home\n" + line + "\n"
        cases.append(Case(f"program_{name}", "program", ["check", "p.wind", "--no-dry-run"], 2,
                          [f"p.wind:5:{col}:", *words], {"p.wind": text},
                          subprocess=name in ("syntax_paren", "unit_uppercase")))
    blocks = {
        "block_unclosed": ("sub a()\n    home\n", 4, 1, ["block has no 'end'"]),
        "block_nested": ("sub a()\nsub b()\nend\nend\n", 5, 1, ["'sub' inside block 'a'"]),
        "block_defined_twice": ("sub a()\n    home\nend\nsub a()\n    home\nend\n", 7, 1, ["already defined"]),
        "block_param_twice": ("sub a(u, u)\n    home\nend\n", 4, 10, ["listed twice"]),
        "block_unknown_ref": ("sub a(u)\n    tension $v ACTIVE\nend\n", 5, 13, ["unknown argument $v"]),
        "block_recursive": ("sub a()\n    call a\nend\ncall a\n", 5, 5, ["recursive call a -> a"]),
        "block_bad_header": ("sub a(\nend\n", 4, 7, ["syntax error"]),
        "block_default_ref": ("sub a(u=$x)\n    home\nend\n", 4, 9, ["default value cannot be a $reference"]),
        "block_bad_arg_value": ("sub a(t)\n    dwell $t\nend\ncall a t=3\n", 7, 10, ["argument t", "without a unit"]),
    }
    for name, (body, line, col, words) in blocks.items():
        cases.append(Case(f"program_{name}", "program", ["check", "p.wind", "--no-dry-run"], 2,
                          [f"p.wind:{line}:{col}:", *words], {"p.wind": PROGRAM_HEAD + body}))
    # the machine: layer radii on the spool, speeds the dry run refuses
    machine = {
        "layer_below_hub": (GOOD_LAYER.replace("radius=47.6 mm", "radius=40 mm"), ["layer 1", "below the hub", "47.5 mm"]),
        "layer_above_flange": (GOOD_LAYER.replace("radius=47.6 mm", "radius=60 mm"), ["layer 1", "above the flanges", "52.5 mm"]),
    }
    for name, (line, words) in machine.items():
        cases.append(Case(f"program_{name}", "program", ["check", "p.wind", "--no-dry-run"], 2,
                          ["p.wind:6:1:", *words], {"p.wind": PROGRAM_HEAD + "home\ncall start active=A\n" + line + "\n"},
                          subprocess=name == "layer_above_flange"))
    too_fast = PROGRAM_HEAD.replace("speed 30 dps", "speed 350 dps") + "home\ncall start active=A\n" + GOOD_LAYER + "\n"
    cases.append(Case("program_too_fast_for_the_shaft", "program", ["check", "p.wind", "--no-dry-run"], 2,
                      ["p.wind:2:1:", "350 dps", "main shaft's 300 dps"], {"p.wind": too_fast}))
    too_quick = PROGRAM_HEAD + "accel 600 deg/s2\nhome\ncall start active=A\n" + GOOD_LAYER + "\n"
    cases.append(Case("program_accel_for_the_shaft", "program", ["check", "p.wind", "--no-dry-run"], 2,
                      ["p.wind:4:1:", "600 deg/s2", "main shaft's 480 deg/s2"], {"p.wind": too_quick}))
    no_spool = "speed 30 dps\nhome\ncall start active=A\n" + GOOD_LAYER + "\n"
    cases.append(Case("program_layer_off_machine_spool", "program", ["check", "p.wind", "--no-dry-run"], 2,
                      ["p.wind:4:1:", "machine's spool", "spool radius="], {"p.wind": no_spool}))
    # files
    latin = (PROGRAM_HEAD + "home\n" * 5 + "message \"caf").encode() + b"\xe9\"\n"
    cases.append(Case("program_latin1_byte", "program", ["check", "p.wind", "--no-dry-run"], 2,
                      ["p.wind:9:13:", "0xe9", "UTF-8"], {"p.wind": latin}, subprocess=True))
    cases.append(Case("program_missing", "program", ["check", "nope.wind"], 2, ["nope.wind:1:1:", "file not found"]))
    cases.append(Case("program_is_folder", "program", ["check", "dir"], 2, ["dir:1:1:", "is a directory"],
                      {"dir/x": ""}))
    cases.append(Case("program_too_big", "program", ["check", "big.wind"], 2,
                      ["big.wind:1:1:", "program_size_bytes"], sparse={"big.wind": 65 * 2**20}))
    cases.append(Case("program_line_too_long", "program", ["check", "p.wind", "--no-dry-run"], 2,
                      ["p.wind:5:4097:", "program_line_chars"], {"p.wind": PROGRAM_HEAD + "home\n" + "#" * 5000 + "\n"}))
    many = PROGRAM_HEAD + "hom\n" * 500
    cases.append(Case("program_errors_capped", "program", ["check", "p.wind", "--no-dry-run"], 2,
                      ["p.wind:", "400 more errors not shown", "program_errors_shown"], {"p.wind": many},
                      subprocess=True, lines=101))
    cases.append(Case("program_nul_bytes", "program", ["check", "p.wind", "--no-dry-run"], 2,
                      ["p.wind:4:5:", "unexpected character"], {"p.wind": PROGRAM_HEAD + "home\x00\n"}))
    # a byte-order mark is not an error: the program checks
    cases.append(Case("program_bom_is_fine", "program", ["check", "p.wind", "--no-dry-run"], 0,
                      ["p.wind: ok"], {"p.wind": "\ufeff" + PROGRAM_HEAD + "home\n"}))
    cases.append(Case("program_crlf_is_fine", "program", ["check", "p.wind", "--no-dry-run"], 0,
                      ["p.wind: ok"], {"p.wind": (PROGRAM_HEAD + "home\n").replace("\n", "\r\n")}))
    return cases


def spec_cases() -> list[Case]:
    """Malformed coil specs, through ``fogwind coil plan`` (and ``design`` / ``program``)."""
    variants = {
        "length_inf": ({"length_m": "inf"}, None, "", ["fiber.length_m", "finite"]),
        "length_nan": ({"length_m": "nan"}, None, "", ["fiber.length_m", "finite"]),
        "length_huge": ({"length_m": "1e9"}, None, "", ["fiber.length_m", "fiber_length_m"]),
        "length_negative": ({"length_m": "-5"}, None, "", ["fiber.length_m", "greater than 0"]),
        "length_zero": ({"length_m": "0"}, None, "", ["fiber.length_m"]),
        "length_text": ({"length_m": '"long"'}, None, "", ["fiber.length_m", "number"]),
        "length_missing": (None, "length_m", "", ["fiber.length_m", "required key is missing"]),
        "diameter_missing": (None, "diameter_um", "", ["fiber.diameter_um", "missing"]),
        "diameter_negative": ({"diameter_um": "-200"}, None, "", ["fiber.diameter_um"]),
        "diameter_inf": ({"diameter_um": "inf"}, None, "", ["fiber.diameter_um", "finite"]),
        "tolerance_negative": ({"diameter_tolerance_pct": "-1"}, None, "", ["fiber.diameter_tolerance_pct"]),
        "lead_too_long": ({"lead_length_m": "20"}, None, "", ["fiber.lead_length_m"]),
        "mandrel_missing_width": (None, "width_mm", "", ["mandrel.width_mm", "missing"]),
        "mandrel_zero_diameter": ({"inner_diameter_mm": "0"}, None, "", ["mandrel.inner_diameter_mm"]),
        "mandrel_nan_flange": ({"flange_height_mm": "nan"}, None, "", ["mandrel.flange_height_mm", "finite"]),
        "mandrel_huge_flange": ({"flange_height_mm": "1e308"}, None, "", ["mandrel.flange_height_mm", "mandrel_mm"]),
        "mandrel_huge_width": ({"width_mm": "1e12"}, None, "", ["mandrel.width_mm", "mandrel_mm"]),
        "pattern_unknown": ({"pattern": '"spiral"'}, None, "", ["spiral"]),
        "pattern_number": ({"pattern": "3"}, None, "", ["winding.pattern"]),
        "unknown_key_fiber": (None, None, "", ["fiber.colour", "unknown key"]),
        "unknown_table": (None, None, "[paint]\ncolour = 1\n", ["paint", "unknown key"]),
        "name_number": ({"name": "3"}, None, "", ["name"]),
    }
    cases = []
    for name, (replace, drop, add, words) in variants.items():
        text = _spec(replace, drop, add)
        if name == "unknown_key_fiber":
            text = text.replace("[fiber]\n", "[fiber]\ncolour = \"red\"\n")
        cases.append(Case(f"spec_{name}", "spec", ["coil", "plan", "c.toml"], 2, ["c.toml", *words], {"c.toml": text},
                          subprocess=name in ("length_inf", "length_huge")))
    raw = {
        "toml_syntax": (b"[fiber\n", ["c.toml", "TOML syntax error"]),
        "not_utf8": (b"name = \"caf\xe9\"\n", ["c.toml:1:", "0xe9", "UTF-8"]),
        "utf16": ("name = 'x'\n".encode("utf-16"), ["c.toml:1:1:", "UTF-8"]),
        "empty": (b"", ["c.toml", "fiber", "missing"]),
        "binary": (bytes(range(256)), ["c.toml"]),
        "duplicate_key": ((SPEC + "[fiber]\n").encode(), ["c.toml", "TOML syntax error"]),
    }
    for name, (data, words) in raw.items():
        cases.append(Case(f"spec_{name}", "spec", ["coil", "plan", "c.toml"], 2, words, {"c.toml": data},
                          subprocess=name == "not_utf8"))
    cases.append(Case("spec_bom_is_fine", "spec", ["coil", "plan", "c.toml", "--json"], 0, [],
                      {"c.toml": "\ufeff" + SPEC}))
    cases.append(Case("spec_missing", "spec", ["coil", "plan", "nope.toml"], 2, ["nope.toml", "file not found"]))
    cases.append(Case("spec_is_folder", "spec", ["coil", "plan", "d"], 2, ["d", "is a directory"], {"d/x": ""}))
    for cmd in (["coil", "design"], ["coil", "thermal"], ["program"]):
        cases.append(Case(f"spec_inf_via_{'_'.join(cmd)}", "spec", [*cmd, "c.toml"], 2,
                          ["c.toml", "fiber.length_m", "finite"], {"c.toml": _spec({"length_m": "inf"})}))
    cases.append(Case("spec_bad_pattern_option", "spec", ["coil", "plan", "c.toml", "--pattern", "ABC"], 2,
                      ["ABC"], {"c.toml": SPEC}))
    cases.append(Case("spec_plan_json_broken", "spec", ["program", "p.json"], 2, ["p.json:1:", "JSON syntax error"],
                      {"p.json": "{not json"}))
    return cases


def scenario_cases() -> list[Case]:
    """Malformed tension scenarios, through ``fogwind simulate``."""
    variants = {
        "unknown_key": ('colour = "red"\n', ["s.toml", "colour", "unknown key"]),
        "duration_no_unit": ("duration = 10\n", ["s.toml", "duration", "unit"]),
        "duration_bad_unit": ('duration = "10 parsecs"\n', ["s.toml", "duration", "parsecs"]),
        "duration_upper_unit": ('duration = "10 S"\n', ["s.toml", "duration", "did you mean 's'"]),
        "tension_bad_unit": ('tension = "6 kg"\n', ["s.toml", "tension", "kg"]),
        "tension_nan": ('tension = "nan g"\n', ["s.toml", "tension"]),
        "record_rate_zero": ('record_rate = "0 Hz"\n', ["s.toml", "record_rate"]),
        "plant_negative_inertia": ("[plant]\nJ_s = -1.0\n", ["s.toml", "plant.J_s"]),
        "plant_inf": ("[plant]\nJ_s = inf\n", ["s.toml", "plant.J_s", "finite"]),
        "controller_zero_rate": ("[controller]\nsample_rate_hz = 0\n", ["s.toml", "controller.sample_rate_hz"]),
        "unknown_table": ("[gearbox]\nratio = 3\n", ["s.toml", "gearbox"]),
        "friction_text": ('friction = "maybe"\n', ["s.toml", "friction"]),
        "noise_seed_text": ('[noise]\nseed = "x"\n', ["s.toml", "noise.seed"]),
        "profile_unknown_key": ("[profile]\nwarp = 9\n", ["s.toml", "profile.warp"]),
        "unknown_conditions": ('conditions = "chapter9"\n', ["chapter9"]),
        "unknown_model": ('model = "thesis9"\n', ["thesis9"]),
        "unknown_model_profile": ('model_profile = "dreamy"\n', ["profiles.dreamy", "no such profile"]),
        "fiber_damping_negative": ("[plant]\nc1 = -0.1\n", ["s.toml", "plant.c1"]),
        "filter_above_nyquist": ("[controller.loop2]\nfilter_hz = 900.0\n", ["s.toml", "filter_hz"]),
        "disturbance_unknown_key": ("[disturbances.jog]\npeak_gram = 1\n", ["s.toml", "disturbances.jog.peak_gram"]),
    }
    cases = []
    for name, (extra, words) in variants.items():
        base = SCENARIO
        for key in ("duration", "conditions"):
            if extra.startswith(key):   # the variant replaces the base's line
                base = "".join(l + "\n" for l in base.splitlines() if not l.startswith(key))
        text = base + extra
        cases.append(Case(f"scenario_{name}", "scenario", ["simulate", "s.toml", "--out", "out"], 2, words,
                          {"s.toml": text}, subprocess=name == "duration_no_unit"))
    cases.append(Case("scenario_toml_syntax", "scenario", ["simulate", "s.toml"], 2, ["s.toml", "TOML syntax"],
                      {"s.toml": "duration = \n"}))
    cases.append(Case("scenario_not_utf8", "scenario", ["simulate", "s.toml"], 2, ["s.toml:1:", "UTF-8"],
                      {"s.toml": b"description = \"\xff\"\n"}))
    cases.append(Case("scenario_unknown_name", "scenario", ["simulate", "no_such_scenario"], 2,
                      ["no_such_scenario"]))
    cases.append(Case("scenario_grid_unknown_key", "scenario", ["tension", "batch", "g.toml", "--no-progress"], 2,
                      ["g.toml", "controller.loop9.kp"],
                      {"g.toml": 'scenario = "constant"\n[grid]\n"controller.loop9.kp" = [1.0, 2.0]\n'}))
    cases.append(Case("scenario_grid_empty_range", "scenario", ["tension", "batch", "g.toml", "--no-progress"], 2,
                      ["g.toml", "controller.loop1.kp"],
                      {"g.toml": 'scenario = "constant"\n[grid]\n"controller.loop1.kp" = []\n'}))
    return cases


def daq_cases() -> list[Case]:
    """Malformed DAQ CSV exports, through ``fogwind report``."""
    rows = "".join(f"{i * 0.002:.3f},{6.0 + 0.01 * (i % 7):.3f}\n" for i in range(50))
    variants = {
        "empty": ("", [], ["d.csv", "empty file"]),
        "header_only": (DAQ_HEAD, [], ["d.csv"]),
        "huge_values": (DAQ_HEAD + "0,1e308\n0.002,1e308\n", [], ["d.csv", "tension_value_g"]),
        "negative_huge": (DAQ_HEAD + rows + "0.1,-1e9\n", [], ["d.csv", "sample 51", "tension_value_g"]),
        "text_values": (DAQ_HEAD + "0,six\n0.002,seven\n", [], ["d.csv"]),
        "no_tension_column": ("t_s,speed\n0,1\n0.002,1\n", [], ["d.csv"]),
        "unknown_column_option": (DAQ_HEAD + rows, ["--column", "tension_x"], ["tension_x"]),
        "unknown_time_column": (DAQ_HEAD + rows, ["--time-column", "when"], ["when"]),
        "duplicate_header": ("t_s,tension_g,tension_g\n0,1,2\n", [], ["d.csv", "duplicate"]),
        "rate_zero": ("tension_g\n6\n6\n", ["--rate", "0"], ["--rate"]),
        "rate_nan": ("tension_g\n6\n6\n", ["--rate", "nan"], ["--rate", "finite"]),
        "rate_text": ("tension_g\n6\n6\n", ["--rate", "fast"], ["--rate", "fast"]),
        "set_point_nan": (DAQ_HEAD + rows, ["--set-point", "nan"], ["--set-point", "finite"]),
        "set_point_inf": (DAQ_HEAD + rows, ["--set-point", "inf"], ["--set-point", "finite"]),
        "set_point_huge": (DAQ_HEAD + rows, ["--set-point", "1e9"], ["--set-point", "tension_value_g"]),
        "band_zero": (DAQ_HEAD + rows, ["--band", "0"], ["--band"]),
        "band_nan": (DAQ_HEAD + rows, ["--band", "nan"], ["--band"]),
        "block_negative": (DAQ_HEAD + rows, ["--block-ms", "-5"], ["--block-ms"]),
        "gain_inf": ("counts\n100\n101\n", ["--counts", "--gain", "inf", "--rate", "500"], ["--gain", "finite"]),
        "binary": (bytes(range(256)) * 4, [], ["d.csv"]),
        "not_utf8": (b"t_s,tension_g\n0,6\n0.002,\xff\n", [], ["d.csv"]),
    }
    cases = []
    for name, (text, opts, words) in variants.items():
        cases.append(Case(f"daq_{name}", "daq", ["report", "d.csv", "--out", "out", *opts], 2, words,
                          {"d.csv": text}, subprocess=name in ("huge_values", "set_point_nan")))
    cases.append(Case("daq_missing", "daq", ["report", "nope.csv"], 2, ["nope.csv", "file not found"]))
    cases.append(Case("daq_folder_not_run", "daq", ["report", "d"], 2, ["d", "not a fogwind run folder"],
                      {"d/x.csv": DAQ_HEAD}))
    cases.append(Case("daq_too_big", "daq", ["report", "big.csv", "--out", "out"], 2, ["big.csv", "daq_file_bytes"],
                      sparse={"big.csv": 201 * 2**30}))
    return cases


def run_folder_cases() -> list[Case]:
    """Damaged run folders, through ``fogwind report`` and ``fogwind wind --resume``."""
    damage = {
        "no_run_json": ({}, ["run/run.json"], ["run", "run.json", "not a"]),
        "run_json_garbage": ({"run/run.json": "{not json"}, [], ["run/run.json", "not valid JSON"]),
        "run_json_not_utf8": ({"run/run.json": b"\xff\xfe"}, [], ["run/run.json"]),
        "run_json_wrong_format": ({"run/run.json": json.dumps({"format": "other", "sample_rate_hz": 500})}, [],
                                  ["run/run.json", "format"]),
        "run_json_zero_rate": ({"run/run.json": "RATE0"}, [], ["run/run.json", "sample_rate_hz"]),
        "run_json_list": ({"run/run.json": "[1, 2]"}, [], ["run/run.json", "format"]),
        "events_bad_line": ({"run/events.jsonl": 'EVENTS\n{"t_s": 1}\n{"t_s": 2, "kind": "x"}\n'}, [],
                            ["run/events.jsonl", "'t_s' and 'kind'"]),
        "events_garbage_middle": ({"run/events.jsonl": 'EVENTS\nnot json\n{"t_s": 2, "kind": "x"}\n'}, [],
                                  ["run/events.jsonl", "not a JSON object"]),
        "part_missing": ({}, ["run/signals/part-000000.parquet"], ["part 000000 is missing"]),
        "part_garbage": ({"run/signals/part-000000.parquet": b"not parquet"}, [], ["part-000000.parquet"]),
    }
    cases = []
    for name, (files, delete, words) in damage.items():
        cases.append(Case(f"run_{name}_report", "run_folder", ["report", "run", "--out", "out"], 2, words,
                          files, run_folder=RUN, delete=delete, subprocess=name == "part_garbage"))
    for name in ("no_run_json", "run_json_garbage", "run_json_wrong_format", "events_bad_line"):
        files, delete, words = damage[name]
        cases.append(Case(f"run_{name}_resume", "run_folder", ["wind", "--resume", "run"], 2,
                          ["--resume run" if name == "no_run_json" else words[0]],
                          files, run_folder=RUN, delete=delete))
    cases.append(Case("run_resume_not_a_folder", "run_folder", ["wind", "--resume", "nowhere"], 2,
                      ["--resume nowhere", "not a run folder"]))
    cases.append(Case("run_resume_no_checkpoint", "run_folder", ["wind", "--resume", "run"], 2,
                      ["--resume run", "no checkpoint"], {"run/run.json": "KILLED"}, run_folder=RUN))
    cases.append(Case("run_resume_complete", "run_folder", ["wind", "--resume", "run"], 2,
                      ["--resume run", "nothing to resume"], {"run/summary.json": "{}", "run/report.html": ""},
                      run_folder=RUN))
    cases.append(Case("run_resume_with_out", "run_folder", ["wind", "--resume", "run", "--out", "x"], 2,
                      ["--out is not used"], run_folder=RUN))
    return cases


def cli_cases() -> list[Case]:
    """Misuse of the command line: options, outputs that cannot be written, operator commands."""
    good_prog = PROGRAM_HEAD + "home\n# a comment\ndwell 1 s\n\n"
    cases = []
    # outputs that cannot be written: under /proc, a folder where a file goes, a file where a folder goes
    outputs = {
        "program": (["program", "c.toml", "--out"], "x.wind", {"c.toml": SPEC}),
        "coil_render": (["coil", "render", "c.toml", "--out"], "x.svg", {"c.toml": SPEC}),
        "coil_thermal_plot": (["coil", "thermal", "c.toml", "--plot"], "x.png", {"c.toml": SPEC}),
        "simulate": (["simulate", "constant", "--out"], None, {}),
        "report": (["report", "d.csv", "--out"], None, {"d.csv": DAQ_HEAD + "0,6\n0.002,6\n"}),
        "reproduce": (["reproduce", "chapter4", "--out"], None, {}),
        "calibrate_plot": (["calibrate", "ride", "--plot"], "x.png", {}),
        "wind_out": (["wind", "p.wind", "--out"], None, {"p.wind": good_prog}),
        "wind_events": (["wind", "p.wind", "--backend", "record", "--events"], "ev.jsonl", {"p.wind": good_prog}),
        "batch": (["tension", "batch", "g.toml", "--no-progress", "--out"], None,
                  {"g.toml": 'scenario = "constant"\n[grid]\n"controller.loop1.kp" = [1.0]\n'}),
    }
    for name, (argv, file_name, files) in outputs.items():
        option = next(a for a in reversed(argv) if a.startswith("--") and a not in ("--no-progress",))
        proc_target = "/proc/fogwind-corpus/" + (file_name or "out")
        cases.append(Case(f"cli_{name}_under_proc", "cli", [*argv, proc_target], 2, [option, proc_target, "cannot write"],
                          dict(files), subprocess=name in ("program", "wind_out")))
        blocker = {"afile": ""}
        cases.append(Case(f"cli_{name}_file_in_the_way", "cli", [*argv, "afile/" + (file_name or "out")], 2,
                          [option, "afile is a file"], {**files, **blocker}))
        if file_name:
            cases.append(Case(f"cli_{name}_folder_for_a_file", "cli", [*argv, "adir" + Path(file_name).suffix], 2,
                              [option, "adir", "is a folder"], {**files, f"adir{Path(file_name).suffix}/keep": ""}))
        else:
            cases.append(Case(f"cli_{name}_file_for_a_folder", "cli", [*argv, "afile"], 2,
                              [option, "afile", "is a file, not a folder"], {**files, **blocker}))
    cases.append(Case("cli_wind_out_existing_run", "cli", ["wind", "p.wind", "--out", "old"], 2,
                      ["--out old", "already exists"], {"p.wind": good_prog, "old/run.json": "{}"}, subprocess=True))
    # run-to-line and other wind options
    run_to = {
        "comment": ("5", ["--run-to 5", "p.wind:5 is a comment", "4 and 6"]),
        "blank": ("7", ["--run-to 7", "p.wind:7 is blank", "nearest command line is 6"]),
        "past_end": ("9999", ["--run-to 9999", "past the end of p.wind (7 lines)"]),
        "zero": ("0", ["--run-to '0'", "LINE >= 1"]),
        "text": ("here", ["--run-to 'here'"]),
        "other_file": ("x.wind:3", ["no file 'x.wind'"]),
        "spool_line_ok_is_refused_only_when_blank": ("1", []),
    }
    for name, (line, words) in run_to.items():
        code = 0 if not words else 2
        cases.append(Case(f"cli_run_to_{name}", "cli", ["wind", "p.wind", "--backend", "record", "--run-to", line],
                          code, words, {"p.wind": good_prog}, subprocess=name == "comment"))
    misuse = {
        "wind_no_program": (["wind"], ["give a PROGRAM"]),
        "wind_program_and_resume": (["wind", "p.wind", "--resume", "r"], ["not both"]),
        "wind_bad_backend": (["wind", "p.wind", "--backend", "robot"], ["--backend 'robot'"]),
        "wind_bad_fault": (["wind", "p.wind", "--fault", "meteor@3"], ["--fault 'meteor@3'"]),
        "wind_fault_bad_time": (["wind", "p.wind", "--fault", "fiber_break@soon"], ["--fault 'fiber_break@soon'"]),
        "wind_single_no_terminal": (["wind", "p.wind", "--backend", "record", "--single"], ["--single", "terminal"]),
        "wind_spec_missing": (["wind", "p.wind", "--spec", "none.toml", "--no-dry-run"], ["none.toml", "not found"]),
        "wind_spec_header_missing": (["wind", "h.wind", "--out", "r"], ["h.wind:1:", "gone.toml", "--spec"]),
        "check_bad_backend": (["check", "p.wind", "--backend", "robot"], ["--backend 'robot'"]),
        "program_speed_negative": (["program", "c.toml", "--speed", "-5"], ["--speed -5", "1..360 dps"]),
        "program_speed_nan": (["program", "c.toml", "--speed", "nan"], ["--speed nan", "finite"]),
        "program_slow_speed_huge": (["program", "c.toml", "--slow-speed", "1000"], ["--slow-speed 1000"]),
        "program_tension_zero": (["program", "c.toml", "--tension", "0"], ["--tension 0", "0.5..50 g"]),
        "program_pattern_with_plan": (["program", "p.json", "--pattern", "dipole"], ["--pattern"]),
        "field_division": (["coil", "thermal", "c.toml", "--field", "1/0"], ["--field", "'1/0'"]),
        "field_tower": (["coil", "thermal", "c.toml", "--field", "9**9**9**9"], ["--field", "9**9**9**9"]),
        "field_exponent": (["coil", "thermal", "c.toml", "--field", "r**1000"], ["--field", "expression_exponent"]),
        "field_long": (["coil", "thermal", "c.toml", "--field", "+".join(["r"] * 150)], ["--field", "expression_chars"]),
        "field_name": (["coil", "thermal", "c.toml", "--field", "__import__('os')"], ["--field"]),
        "field_attribute": (["coil", "thermal", "c.toml", "--field", "r.real"], ["--field", "Attribute"]),
        "field_syntax": (["coil", "thermal", "c.toml", "--field", "r +"], ["--field", "not an expression"]),
        "field_nul": (["coil", "thermal", "c.toml", "--field", "r\x01"], ["--field"]),
        "thermal_plot_suffix": (["coil", "thermal", "c.toml", "--plot", "x.jpg"], ["--plot x.jpg", ".png"]),
        "render_suffix": (["coil", "render", "c.toml", "--out", "x.bmp"], ["--out x.bmp", ".svg"]),
        "render_layers_range": (["coil", "render", "c.toml", "--layers", "5:2"], ["--layers"]),
        "render_layers_text": (["coil", "render", "c.toml", "--layers", "a:b"], ["--layers"]),
        "render_color": (["coil", "render", "c.toml", "--color", "purple"], ["purple"]),
        "place_strategy": (["coil", "place", "c.toml", "--strategy", "magic"], ["magic"]),
        "reproduce_unknown": (["reproduce", "chapter9"], ["chapter9"]),
        "unknown_command": (["frobnicate"], ["No such command 'frobnicate'"]),
        "unknown_option": (["check", "p.wind", "--fast"], ["fogwind check", "--fast"]),
        "missing_argument": (["check"], ["fogwind check", "Missing argument"]),
        "option_bad_float": (["report", "d.csv", "--rate", "abc"], ["--rate", "abc"]),
        "calibrate_unit": (["calibrate", "ride", "--unit", "C"], ["--unit", "'C'"]),
        "calibrate_plant": (["calibrate", "ride", "--plant", "magic"], ["--plant", "magic"]),
        "calibrate_machine_missing": (["calibrate", "ride", "--machine", "nope.toml"], ["nope.toml", "not found"]),
        "commands_unknown": (["commands", "frobnicate"], ["frobnicate"]),
    }
    hdr = "# fogwind program\n# coil spec: gone.toml\n" + good_prog
    for name, (argv, words) in misuse.items():
        files = {"p.wind": good_prog, "c.toml": SPEC, "h.wind": hdr, "p.json": "{}", "d.csv": DAQ_HEAD + "0,6\n"}
        code = 2
        words = [w.replace("h.wind:1:", "h.wind:2:") for w in words]
        cases.append(Case(f"cli_{name}", "cli", argv, code, words, files,
                          subprocess=name in ("field_tower", "unknown_option", "wind_single_no_terminal")))
    return cases


def all_cases() -> list[Case]:
    cases = program_cases() + spec_cases() + scenario_cases() + daq_cases() + run_folder_cases() + cli_cases()
    names = [c.name for c in cases]
    dup = [n for n, k in Counter(names).items() if k > 1]
    if dup:
        raise ValueError(f"duplicate case names: {dup}")
    return cases


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--list", action="store_true", help="print every case")
    ap.add_argument("--write", type=Path, help="write each case into DIR/<name>/")
    args = ap.parse_args()
    cases = all_cases()
    if args.write:
        for c in cases:
            folder = args.write / c.name
            for rel, data in c.files.items():
                p = folder / rel
                p.parent.mkdir(parents=True, exist_ok=True)
                p.write_bytes(data if isinstance(data, bytes) else data.encode("utf-8"))
            meta = {k: v for k, v in asdict(c).items() if k != "files"}
            (folder / "case.json").parent.mkdir(parents=True, exist_ok=True)
            (folder / "case.json").write_text(json.dumps(meta, indent=1))
    if args.list:
        for c in cases:
            print(f"{c.category:<11} {c.name:<48} exit {c.code}  fogwind {' '.join(c.argv)}  names {c.names}")
    counts = Counter(c.category for c in cases)
    print(", ".join(f"{k}: {v}" for k, v in counts.items()) + f"; total {len(cases)}; "
          f"as subprocesses too: {sum(c.subprocess for c in cases)}")


if __name__ == "__main__":
    main()

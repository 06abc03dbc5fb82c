"""Run the terminal sessions a docs page shows and compare what they print with the page.

    .venv/bin/python tools/guide_sessions.py [PAGE.md ...] [--show]

A page marks its sessions and files in plain markdown:

* a fenced block whose first line starts with ``$ `` is a session: each ``$ COMMAND``
  line is run (in order, in one scratch folder per page, stdout and stderr together, with
  this interpreter's ``fogwind`` first on PATH) and the lines after it, up to the next
  ``$``, are what it must print. ``$ echo $?`` prints the previous command's exit code;
* a line ``...`` stands for any number of lines, a line ending in ``...`` for any line
  starting with what precedes it;
* ``<!-- guide-file: NAME -->`` on the line before a fenced block writes the block to
  ``NAME`` in the scratch folder before the sessions after it run;
* ``<!-- guide-excerpt: NAME -->`` before a block says the block is an excerpt of the
  file ``NAME`` as the sessions above wrote it (lines in order, ``...`` for any lines).

Exit 1 with a diff of every mismatch, 0 when the page prints what it shows. ``--show``
prints what each command actually printed (to update a page by hand); ``--write`` puts it in
the page in place of each mismatching output (review the diff: the prose may need it too). The test suite runs
this on the README and the getting-started guide (``tests/test_guide_sessions.py``), and each guide's own tests on its page.
"""

from __future__ import annotations

import argparse
import difflib
import os
import re
import shlex
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", ROOT / "docs" / "guides" / "getting-started.md"]
MARKER = re.compile(r"<!--\s*guide-(file|excerpt):\s*(\S+)\s*-->")
FENCE = re.compile(r"^(```+|~~~+)")
COMMAND_TIMEOUT_S = 600


@dataclass
class Step:
    """One thing the page does, in page order: write a file, run a session, check an excerpt."""

    kind: str                       # "file" | "session" | "excerpt"
    line: int                       # 1-based line of the block's first content line
    lines: list[str]
    name: str = ""
    commands: list[tuple[str, list[str]]] = field(default_factory=list)


def parse(text: str) -> list[Step]:
    """The page's steps: its marked files and excerpts, and its ``$`` sessions."""
    out: list[Step] = []
    rows = text.splitlines()
    i, pending = 0, None
    while i < len(rows):
        m = MARKER.search(rows[i])
        if m:
            pending = (m.group(1), m.group(2))
            i += 1
            continue
        fence = FENCE.match(rows[i].strip())
        if not fence:
            i += 1
            continue
        j = i + 1
        while j < len(rows) and not rows[j].strip().startswith(fence.group(1)):
            j += 1
        body = rows[i + 1:j]
        if pending is not None:
            out.append(Step(pending[0], i + 2, body, name=pending[1]))
        elif body and body[0].startswith("$ "):
            step = Step("session", i + 2, body)
            for row in body:
                if row.startswith("$ "):
                    step.commands.append((row[2:], []))
                else:
                    step.commands[-1][1].append(row)
            out.append(step)
        pending = None
        i = j + 1
    return out


def matches(expected: list[str], actual: list[str]) -> bool:
    """``actual`` against ``expected`` with its ``...`` wildcards (module docstring)."""
    memo: dict[tuple[int, int], bool] = {}

    def go(e: int, a: int) -> bool:
        if (e, a) in memo:
            return memo[(e, a)]
        if e == len(expected):
            ok = a == len(actual)
        elif expected[e].strip() == "...":
            ok = any(go(e + 1, k) for k in range(a, len(actual) + 1))
        elif a < len(actual) and _line_matches(expected[e], actual[a]):
            ok = go(e + 1, a + 1)
        else:
            ok = False
        memo[(e, a)] = ok
        return ok

    return go(0, 0)


def _line_matches(expected: str, actual: str) -> bool:
    if expected.endswith("...") and expected.strip() != "...":
        return actual.startswith(expected[:-3])
    return expected.rstrip() == actual.rstrip()


def _environment() -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env.update(PYTHONUNBUFFERED="1", COLUMNS="200", NO_COLOR="1", TERM="dumb")
    return env


def _as_shown(actual: list[str], scratch: Path) -> list[str]:
    """Printed lines as a page shows them: a line naming the scratch folder, another temporary
    path or this checkout ends in ``...`` before it, so the page holds on any machine."""
    out = []
    for line in actual:
        cut = min((i for i in (line.find(str(scratch)), line.find("/tmp/"), line.find(str(ROOT))) if i >= 0),
                  default=-1)
        out.append(line if cut < 0 else line[:cut] + "...")
    return out


def run_page(page: Path, show: bool = False, write: bool = False) -> list[str]:
    """Run ``page``'s steps in a scratch folder; the mismatches as printable diffs. ``write``:
    replace each mismatching command's shown output in the page by what it printed."""
    problems: list[str] = []
    replacements: list[tuple[list[str], list[str]]] = []
    rel = page.relative_to(ROOT) if page.is_relative_to(ROOT) else page
    with tempfile.TemporaryDirectory(prefix="guide-") as tmp:
        cwd, env, last_code = Path(tmp), _environment(), 0
        for step in parse(page.read_text(encoding="utf-8")):
            where = f"{rel}:{step.line}"
            if step.kind == "file":
                (cwd / step.name).write_text("\n".join(step.lines) + "\n", encoding="utf-8")
            elif step.kind == "excerpt":
                target = cwd / step.name
                actual = target.read_text(encoding="utf-8").splitlines() if target.is_file() else []
                if not matches(["...", *step.lines, "..."], actual):
                    problems.append(f"{where}: the excerpt is not in {step.name} as the page's commands wrote it")
            else:
                for command, expected in step.commands:
                    if command.strip() == "echo $?":
                        actual = [str(last_code)]
                    else:
                        proc = subprocess.run(shlex.split(command), cwd=cwd, env=env, stdout=subprocess.PIPE,
                                              stderr=subprocess.STDOUT, text=True, timeout=COMMAND_TIMEOUT_S)
                        last_code, actual = proc.returncode, proc.stdout.splitlines()
                    if show:
                        print(f"$ {command}\n" + "\n".join(actual))
                    if not matches(expected, actual):
                        diff = "\n".join(difflib.unified_diff(expected, actual, "page", "printed", lineterm=""))
                        problems.append(f"{where}: `{command}` prints otherwise than the page shows:\n{diff}")
                        replacements.append(([f"$ {command}", *expected], [f"$ {command}", *_as_shown(actual, cwd)]))
    if write and replacements:
        text = page.read_text(encoding="utf-8")
        for old, new in replacements:
            text = text.replace("\n".join(old) + "\n", "\n".join(new) + "\n", 1)
        page.write_text(text, encoding="utf-8")
    return problems


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pages", nargs="*", type=Path, default=PAGES)
    ap.add_argument("--show", action="store_true", help="print what every command printed")
    ap.add_argument("--write", action="store_true", help="replace each mismatching output in the page by what "
                    "the command printed (temporary paths shown as ...); review the diff before committing")
    args = ap.parse_args()
    problems = [p for page in args.pages for p in run_page(page.resolve(), args.show, args.write)]
    for p in problems:
        print(p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
